//! The JSON contract, stated once in crates/rotlab/src/cli/json.md, holds: every `$ rotlab`
//! example there prints what the page shows (to 6 decimals), and every other input of the same
//! subcommand prints the same keys, nested the same way.

use serde_json::Value;

use super::json;

const CONTRACT: &str = include_str!("../../../src/cli/json.md");

/// The examples: each `$ rotlab …` line and the JSON block that follows it.
fn examples() -> Vec<(Vec<&'static str>, Value)> {
    let mut out = Vec::new();
    let mut lines = CONTRACT.lines();
    while let Some(line) = lines.next() {
        let Some(command) = line.strip_prefix("$ rotlab ") else {
            continue;
        };
        let block: String = lines
            .by_ref()
            .skip_while(|l| *l != "```json")
            .skip(1)
            .take_while(|l| *l != "```")
            .collect::<Vec<_>>()
            .join("\n");
        let shown = serde_json::from_str(&block)
            .unwrap_or_else(|e| panic!("json.md: the block after `$ rotlab {command}`: {e}"));
        out.push((command.split_whitespace().collect(), shown));
    }
    out
}

/// The keys of `v`, nested: `{"a": {"b": 1}, "c": [..]}` → `["a", "a.b", "c"]`.
fn shape(v: &Value) -> Vec<String> {
    fn walk(v: &Value, path: &str, out: &mut Vec<String>) {
        if let Value::Object(map) = v {
            for (k, child) in map {
                let here = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                out.push(here.clone());
                walk(child, &here, out);
            }
        }
    }
    let mut out = Vec::new();
    walk(v, "", &mut out);
    out.sort();
    out
}

/// `got` equals `want` with numbers to 6 decimals (the page rounds them).
fn assert_close(got: &Value, want: &Value, at: &str) {
    match (got, want) {
        (Value::Number(g), Value::Number(w)) => {
            let (g, w) = (g.as_f64().unwrap(), w.as_f64().unwrap());
            assert!((g - w).abs() <= 6e-7, "{at}: {g} where json.md shows {w}");
        }
        (Value::Array(g), Value::Array(w)) => {
            assert_eq!(g.len(), w.len(), "{at}: the length");
            for (i, (g, w)) in g.iter().zip(w).enumerate() {
                assert_close(g, w, &format!("{at}[{i}]"));
            }
        }
        (Value::Object(g), Value::Object(w)) => {
            for (k, w) in w {
                assert_close(&g[k], w, &format!("{at}.{k}"));
            }
        }
        (g, w) => assert_eq!(g, w, "{at}"),
    }
}

#[test]
fn every_example_in_the_contract_prints_what_it_shows() {
    let examples = examples();
    // Both convert examples (locked and not), slerp, and quat's two result types.
    assert_eq!(examples.len(), 5, "json.md's `$ rotlab` examples");
    for (args, shown) in &examples {
        let got = json(args);
        assert_eq!(
            shape(&got),
            shape(shown),
            "rotlab {}: the keys",
            args.join(" ")
        );
        assert_close(&got, shown, &format!("rotlab {}", args.join(" ")));
    }
}

#[test]
fn every_input_prints_the_keys_the_contract_shows() {
    let examples = examples();
    let documented = |subcommand: &str, result_is_number: bool| {
        let (_, shown) = examples
            .iter()
            .find(|(args, shown)| {
                args[0] == subcommand && shown["result"].is_number() == result_is_number
            })
            .unwrap_or_else(|| panic!("json.md has a `{subcommand}` example"));
        shape(shown)
    };
    let cases: &[(&[&str], &str, bool)] = &[
        (
            &["convert", "--quat", "-0.5,0.5,0.5,0.5", "--json"],
            "convert",
            false,
        ),
        (
            &[
                "convert",
                "--quat",
                "1,0,0,0",
                "--to-order",
                "ZXZ",
                "--json",
            ],
            "convert",
            false,
        ),
        (
            &[
                "convert",
                "--axis-angle",
                "0,0,1:90",
                "--extrinsic",
                "--json",
            ],
            "convert",
            false,
        ),
        (
            &["convert", "--matrix", "1,0,0,0,0,-1,0,1,0", "--json"],
            "convert",
            false,
        ),
        (
            &["convert", "--euler", "XZX:10,0,30", "--radians", "--json"],
            "convert",
            false,
        ),
        (
            &[
                "convert",
                "--euler",
                "YXZ:10,-90,30",
                "--extrinsic",
                "--json",
            ],
            "convert",
            false,
        ),
        (
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t", "-0.25", "--long", "--json",
            ],
            "slerp",
            false,
        ),
        (&["quat", "conj", "1,2,3,4", "--json"], "quat", false),
        (&["quat", "inv", "-1,2,-3,4", "--json"], "quat", false),
        (&["quat", "norm", "1e-3,0,0,0", "--json"], "quat", true),
    ];
    for (args, subcommand, number) in cases {
        assert_eq!(
            shape(&json(args)),
            documented(subcommand, *number),
            "rotlab {}: the keys json.md shows",
            args.join(" ")
        );
    }
}
