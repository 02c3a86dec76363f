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

/// How far a typed count is from `want`: "400 too many", "3 too few".
fn how_far(g: f64, want: u64) -> String {
    let by = crate::widgets::fmt((g - want as f64).abs());
    if g > want as f64 {
        format!("{by} too many")
    } else {
        format!("{by} too few")
    }
}

/// A typed count and a mistake's count are the same whole number.
fn same_count(g: &[f64], m: &[f64]) -> bool {
    g.len() == 1 && m.len() == 1 && is(g[0], m[0] as u64)
}

/// A known mistake, the count it gives, and what to say.
fn slip(name: &'static str, count: u64, message: impl Into<String>) -> Mistake {
    Mistake {
        name,
        answer: vec![count as f64],
        message: message.into(),
    }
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
    // What each known slip gives: where two give the same count, both are named.
    let per_number = if f64s { 8 } else { 4 };
    let mut mistakes = vec![
        slip(
            "counting numbers",
            numbers,
            format!(
                "That counts numbers ({n} × {}); each is {per_number} bytes.",
                form.numbers
            ),
        ),
        slip(
            "the other precision",
            n * other,
            format!("That is in {other_precision}; these are {precision}."),
        ),
        slip(
            "one orientation",
            bytes,
            format!("That is one orientation: there are {n}."),
        ),
    ];
    if k == 0 {
        mistakes.push(slip(
            "the matrix's size",
            n * forms()[1].bytes[usize::from(f64s)] as u64,
            "That is the matrix's size: Euler angles keep three numbers, and their matrix is \
             built when it is needed, not kept.",
        ));
    }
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
            if let Some(v) = mistake_made(&[g], &mistakes, same_count, &format!("n = {n}")) {
                return v;
            }
            Verdict::wrong(format!(
                "That is {}. Count one orientation's numbers, then its bytes.",
                how_far(g, want)
            ))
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
    let mistakes = [
        slip(
            "leaving out building M",
            n * per,
            format!("That leaves out building M once: + {build} ×."),
        ),
        slip(
            "building M for every point",
            n * (build + per),
            "That builds M for every point: it is built once.",
        ),
        slip(
            "one point",
            build + per,
            format!("That is one point: there are {n}."),
        ),
    ];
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
            if let Some(v) = mistake_made(&[g], &mistakes, same_count, &format!("n = {n}")) {
                return v;
            }
            Verdict::wrong(format!(
                "That is {}. M is built once, then M v for each point.",
                how_far(g, want)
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
    let mut mistakes = vec![slip(
        "K products",
        turns * per,
        format!(
            "That is {turns} products: {turns} rotations take {} (each joins two into one).",
            turns - 1
        ),
    )];
    // At K = 2 one product is the answer, not a slip.
    if turns > 2 {
        mistakes.push(slip(
            "one product",
            per,
            format!("That is one product: {turns} rotations take {}.", turns - 1),
        ));
    }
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
            if let Some(v) = mistake_made(&[g], &mistakes, same_count, &format!("K = {turns}")) {
                return v;
            }
            Verdict::wrong(format!(
                "That is {}. Each product joins two rotations into one.",
                how_far(g, want)
            ))
        }),
        ghost: None,
        summary: format!("form={k} turns={turns}"),
    }
}
