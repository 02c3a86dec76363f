//! Prints the cost lesson's table: `cargo run -p rotmath --example cost_table`.
//! Every number is counted by running rotmath's generic code on the counting scalar.

fn main() {
    println!(
        "{:<58} {:>7} {:>5} {:>5} {:>5} {:>5} {:>5}",
        "operation", "storage", "mul", "add", "div", "sqrt", "trig"
    );
    for r in rotmath::cost_table() {
        let c = r.counts;
        println!(
            "{:<58} {:>7} {:>5} {:>5} {:>5} {:>5} {:>5}",
            r.name, r.storage, c.mul, c.add, c.div, c.sqrt, c.trig
        );
    }
}
