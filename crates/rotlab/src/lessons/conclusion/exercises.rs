//! Practice for §4, the table's numbers at work: the memory of many rotations, the cost of
//! rotating many points from each form, and of composing many rotations. Every count is the
//! table's own (rotmath's `representations()`).

use crate::practice::*;
use rotmath::Representation;

pub const KINDS: &[Kind] = &[
    Kind {
        name: "memory",
        generate: memory,
    },
    Kind {
        name: "many points",
        generate: many_points,
    },
    Kind {
        name: "many turns",
        generate: many_turns,
    },
];

fn forms() -> &'static [Representation; 4] {
    &super::measured().forms
}

/// Whole numbers: `g` is `want`.
fn is(g: f64, want: u64) -> bool {
    (g - want as f64).abs() < 0.01
}

fn memory(rng: &mut Rng) -> Exercise {
    let k = rng.below(4);
    let f64s = rng.below(2) == 1;
    let n = if rng.nice() {
        rng.pick(&[10u64, 100, 1000])
    } else {
        rng.int(2, 5000) as u64
    };
    let form = &forms()[k];
    let bytes = form.bytes[usize::from(f64s)] as u64;
    let other = form.bytes[usize::from(!f64s)] as u64;
    let (precision, other_precision) = if f64s { ("f64", "f32") } else { ("f32", "f64") };
    let want = n * bytes;
    let numbers = n * form.numbers as u64;
    let name = form.name;
    Exercise {
        question: format!(
            "An animation keeps {n} orientations, each as {} in {precision} (a {precision} is {} \
             bytes). How many bytes do they take?",
            article(name),
            if f64s { 8 } else { 4 }
        ),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "bytes",
            count: 1,
        }],
        tolerance: "exact (a whole number)".to_owned(),
        hint: "How many numbers does one keep? Then bytes per number, then how many there are."
            .to_owned(),
        solution: vec![
            format!(
                "{} keeps {} numbers: {} bytes in {precision}.",
                capital(&article(name)),
                form.numbers,
                bytes
            ),
            format!("{n} × {bytes} = {want} bytes."),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers()[0];
            if is(g, want) {
                return Verdict::right(format!("{n} × {bytes} = {want} bytes."));
            }
            if is(g, numbers) {
                return Verdict::wrong(format!(
                    "That counts numbers ({n} × {}); each is {} bytes.",
                    numbers / n,
                    bytes / (numbers / n)
                ));
            }
            if is(g, n * other) {
                return Verdict::wrong(format!(
                    "That is in {other_precision}; these are {precision}."
                ));
            }
            if k == 0 && is(g, n * forms()[1].bytes[usize::from(f64s)] as u64) {
                return Verdict::wrong(
                    "That is the matrix's size: Euler angles keep three numbers, and their matrix \
                     is built when it is needed, not kept.",
                );
            }
            Verdict::wrong(format!("Not {}: {n} orientations of {bytes} bytes.", g))
        }),
        ghost: None,
        summary: format!("form={k} n={n} precision={precision}"),
    }
}

/// "a unit quaternion", "an axis–angle".
fn article(name: &str) -> String {
    // "an axis–angle", "a unit quaternion" (a "you" sound), "a rotation matrix".
    let an = name.starts_with(['a', 'e', 'i', 'o', 'E']);
    if name == "Euler angles" {
        "three Euler angles".to_owned()
    } else {
        format!("{} {name}", if an { "an" } else { "a" })
    }
}

fn capital(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().collect::<String>() + c.as_str())
        .unwrap_or_default()
}

fn many_points(rng: &mut Rng) -> Exercise {
    // Kept as Euler angles or as a quaternion; the matrix built once, then M v per point.
    let k = rng.pick(&[0usize, 3]);
    let n = if rng.nice() {
        rng.pick(&[10u64, 100, 1000])
    } else {
        rng.int(2, 5000) as u64
    };
    let form = &forms()[k];
    let build = form.to_matrix.mul;
    let per = forms()[1].rotate_vector.mul;
    let want = build + n * per;
    let name = form.name;
    Exercise {
        question: format!(
            "{n} points are turned by one rotation kept as {}. Its matrix M is built once, then \
             each point is M v. How many multiplications (×) in all?",
            article(name)
        ),
        given: vec![Given::Math(format!(
            "building M: {} ×;  M v: {per} × per point",
            build
        ))],
        inputs: vec![Input::Numbers {
            label: "×",
            count: 1,
        }],
        tolerance: "exact (a whole number)".to_owned(),
        hint: "The matrix is paid for once; M v is paid for every point.".to_owned(),
        solution: vec![format!("{build} + {n} × {per} = {want} multiplications.")],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers()[0];
            if is(g, want) {
                return Verdict::right(format!("{build} + {n} × {per} = {want} ×."));
            }
            if is(g, n * per) {
                return Verdict::wrong(format!("That leaves out building M once: + {build} ×."));
            }
            if is(g, n * (build + per)) {
                return Verdict::wrong("That builds M for every point: it is built once.");
            }
            if is(g, build + per) {
                return Verdict::wrong(format!("That is one point: there are {n}."));
            }
            Verdict::wrong(format!(
                "Not {g}: once {build}, then {per} for each of {n} points."
            ))
        }),
        ghost: None,
        summary: format!("form={k} n={n}"),
    }
}

fn many_turns(rng: &mut Rng) -> Exercise {
    // Composed as matrices or as quaternions: K rotations take K − 1 products.
    let k = rng.pick(&[1usize, 3]);
    let turns = if rng.nice() {
        rng.pick(&[10u64, 60, 100])
    } else {
        rng.int(2, 3000) as u64
    };
    let form = &forms()[k];
    let per = form.compose.mul;
    let want = (turns - 1) * per;
    let name = form.name;
    Exercise {
        question: format!(
            "{turns} rotations R₁ … R_K (K = {turns}), each kept as {}, are multiplied \
             together into one product (no starting orientation besides them). How many \
             multiplications (×) does that take?",
            article(name)
        ),
        given: vec![Given::Math(format!("composing two: {per} ×"))],
        inputs: vec![Input::Numbers {
            label: "×",
            count: 1,
        }],
        tolerance: "exact (a whole number)".to_owned(),
        hint: "Each product joins two into one: how many products make one of K?".to_owned(),
        solution: vec![
            format!("{turns} rotations need {} products.", turns - 1),
            format!("{} × {per} = {want} multiplications.", turns - 1),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers()[0];
            if is(g, want) {
                return Verdict::right(format!("{} × {per} = {want} ×.", turns - 1));
            }
            if is(g, turns * per) {
                return Verdict::wrong(format!(
                    "That is {turns} products: {turns} rotations take {} (each joins two into one).",
                    turns - 1
                ));
            }
            Verdict::wrong(format!("Not {g}: {} products of {per} ×.", turns - 1))
        }),
        ghost: None,
        summary: format!("form={k} turns={turns}"),
    }
}
