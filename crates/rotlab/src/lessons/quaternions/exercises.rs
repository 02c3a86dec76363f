//! Practice for §3.1–3.3, Hamilton's quaternions: fill in a cell of the table of i, j and k,
//! multiply two quaternions by hand, and take a conjugate, a norm or an inverse.

use crate::practice::*;
use rotmath::{basis_product_table, Quat, Vec3};

pub const KINDS: &[Kind] = &[
    Kind {
        name: "fill the table",
        generate: fill_table,
    },
    Kind {
        name: "multiply",
        generate: multiply,
    },
    Kind {
        name: "conjugate, norm, inverse",
        generate: conjugate_norm_inverse,
    },
];

// ---------------------------------------------------------------------------------------------
// 1. Fill the table

const UNITS: [&str; 3] = ["i", "j", "k"];

/// The choices for a cell of the table, in this order.
const CELLS: [&str; 8] = ["1", "−1", "i", "−i", "j", "−j", "k", "−k"];

/// The choice of a cell of [`basis_product_table`].
fn cell_index((sign, symbol): (i8, char)) -> usize {
    let base = match symbol {
        'i' => 2,
        'j' => 4,
        'k' => 6,
        _ => 0,
    };
    base + usize::from(sign < 0)
}

fn fill_table(rng: &mut Rng) -> Exercise {
    if !rng.nice() {
        return three_units(rng);
    }
    let (r, c) = (rng.below(3), rng.below(3));
    let table = basis_product_table();
    let want = cell_index(table[r][c]);
    let swapped = cell_index(table[c][r]);
    let (a, b) = (UNITS[r], UNITS[c]);
    let third = if r == c { "" } else { UNITS[3 - r - c] };
    // The table with the asked cell (?) hidden, and what would give it away (its mirror off
    // the diagonal, the other squares on it) shown as "…".
    let hidden = |row: usize, col: usize| (row, col) == (c, r) || (r == c && row == col);
    let cell = |s: &str| format!(" {s:<3}");
    let mut header = "  · |".to_owned();
    for u in UNITS {
        header.push_str(&cell(u));
    }
    let mut given = vec![Given::Math(header)];
    for (row, unit) in UNITS.iter().enumerate() {
        let mut line = format!("  {unit} |");
        for col in 0..3 {
            let text = if (row, col) == (r, c) {
                "?"
            } else if hidden(row, col) {
                "…"
            } else {
                CELLS[cell_index(table[row][col])]
            };
            line.push_str(&cell(text));
        }
        given.push(Given::Math(line));
    }
    let rule = if r == c {
        format!(
            "{a}·{a} = {a}² = −1: each unit squared is −1 (Hamilton's i² = j² = k² = ijk = −1)."
        )
    } else if (c + 3 - r) % 3 == 1 {
        format!(
            "{a} → {b} is forwards round the cycle i → j → k → i, so {a}·{b} is the third unit, \
             +{third}."
        )
    } else {
        format!(
            "{a} → {b} is backwards round the cycle i → j → k → i, so {a}·{b} is minus the third \
             unit, −{third}."
        )
    };
    let answer = CELLS[want];
    Exercise {
        question: format!(
            "The multiplication table of i, j and k is read row × column: the row's unit is the \
             left factor. Fill in the cell marked ?: what is {a}·{b}?"
        ),
        given,
        inputs: vec![Input::Choice {
            label: format_label(a, b),
            options: CELLS.iter().map(|s| (*s).to_owned()).collect(),
        }],
        tolerance: "exactly one is right".to_owned(),
        hint: "Forwards round the cycle i → j → k → i gives the next unit (ij = k, jk = i, \
               ki = j); backwards gives minus it (ji = −k); each unit squared is −1."
            .to_owned(),
        solution: vec![rule.clone(), format!("So {a}·{b} = {answer}.")],
        check: Box::new(move |ans: &[Answer]| {
            let Some(pick) = ans[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            if pick == want {
                return Verdict::right(format!("{a}·{b} = {answer}. {rule}"));
            }
            let picked = CELLS.get(pick).copied().unwrap_or("?");
            if r != c && pick == swapped {
                return Verdict::wrong(format!(
                    "That is {b}·{a}: the table is read row × column and quaternions do not \
                     commute, so {a}·{b} = −({b}·{a})."
                ));
            }
            if r == c && pick == 0 {
                return Verdict::wrong(format!(
                    "{a}·{a} is not 1: each unit squared is −1 (i² = j² = k² = −1)."
                ));
            }
            if r == c {
                return Verdict::wrong(format!(
                    "A unit times itself is a real number: {a}·{a} is not {picked}."
                ));
            }
            if pick <= 1 {
                return Verdict::wrong(format!(
                    "The product of two different units is never real: {a}·{b} is ± the third \
                     unit."
                ));
            }
            Verdict::wrong(format!(
                "{a}·{b} is not {picked}: the product of two different units is ± the third one, \
                 {third}, not {a} or {b}."
            ))
        }),
        ghost: None,
        summary: format!("row={a} col={b}"),
    }
}

/// A signed unit, ±i, ±j or ±k, as a quaternion and as written: `(−j)`.
fn signed_unit(negative: bool, unit: usize) -> (Quat<f64>, String) {
    let q = [Quat::I, Quat::J, Quat::K][unit];
    if negative {
        (q.scale(-1.0), format!("(−{})", UNITS[unit]))
    } else {
        (q, UNITS[unit].to_owned())
    }
}

/// The choice (an index into [`CELLS`]) that is `q`, a product of units: ±1, ±i, ±j or ±k.
fn cell_of(q: Quat<f64>) -> usize {
    let a = q.to_array();
    let at = a.iter().position(|x| x.abs() > 0.5).unwrap_or(0);
    2 * at + usize::from(a[at] < 0.0)
}

/// Later exercises: a product of three signed units, as (−j)·k·i, worked left to right with
/// the table's rules.
fn three_units(rng: &mut Rng) -> Exercise {
    let factors: Vec<(bool, usize)> = (0..3).map(|_| (rng.below(2) == 1, rng.below(3))).collect();
    let (qs, names): (Vec<Quat<f64>>, Vec<String>) =
        factors.iter().map(|&(neg, u)| signed_unit(neg, u)).unzip();
    let written = names.join("·");
    let product = |qs: &[Quat<f64>]| qs.iter().fold(Quat::IDENTITY, |p, q| p.mul_quat(*q));
    let want = cell_of(product(&qs));
    let reversed: Vec<Quat<f64>> = qs.iter().rev().copied().collect();
    let backwards = cell_of(product(&reversed));
    let unsigned: Vec<Quat<f64>> = factors
        .iter()
        .map(|&(_, u)| signed_unit(false, u).0)
        .collect();
    let signless = cell_of(product(&unsigned));
    let negatives = factors.iter().filter(|(neg, _)| *neg).count();
    let first_two = product(&qs[..2]);
    let steps = vec![
        format!(
            "Left to right: {}·{} = {}.",
            names[0],
            names[1],
            CELLS[cell_of(first_two)]
        ),
        format!(
            "Then ({})·{} = {}.",
            CELLS[cell_of(first_two)],
            names[2],
            CELLS[want]
        ),
    ];
    let answer = CELLS[want];
    Exercise {
        question: format!(
            "Work out the product {written} with Hamilton's rules (ij = k, jk = i, ki = j, the \
             reverses negated, i² = j² = k² = −1). Which of ±1, ±i, ±j, ±k is it?"
        ),
        given: vec![],
        inputs: vec![Input::Choice {
            label: "the product is",
            options: CELLS.iter().map(|s| (*s).to_owned()).collect(),
        }],
        tolerance: "exactly one is right".to_owned(),
        hint: "Take the signs out first (each minus sign flips the result), then multiply the \
               units two at a time, keeping their order."
            .to_owned(),
        solution: steps,
        check: Box::new(move |ans: &[Answer]| {
            let Some(pick) = ans[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            if pick == want {
                return Verdict::right(format!("{written} = {answer}."));
            }
            let mut why = Vec::new();
            if pick == backwards {
                why.push("that is the product in the reverse order: quaternions do not commute, so keep the factors' order".to_owned());
            }
            if pick == signless && negatives > 0 {
                why.push(format!(
                    "that leaves out the {negatives} minus sign{}: each one flips the result",
                    if negatives == 1 { "" } else { "s" }
                ));
            }
            if why.is_empty() {
                let picked = CELLS.get(pick).copied().unwrap_or("?");
                return Verdict::wrong(format!(
                    "{written} is not {picked}: work it left to right, two factors at a time."
                ));
            }
            let mut text = why.join("; or ");
            text[..1].make_ascii_uppercase();
            Verdict::wrong(format!("{text}."))
        }),
        ghost: None,
        summary: format!("product={}", names.join(",").replace(['(', ')'], "")),
    }
}

/// "i·j =" for the choice's label (a `&'static str`: one of nine).
fn format_label(a: &str, b: &str) -> &'static str {
    const LABELS: [[&str; 3]; 3] = [
        ["i·i =", "i·j =", "i·k ="],
        ["j·i =", "j·j =", "j·k ="],
        ["k·i =", "k·j =", "k·k ="],
    ];
    let at = |u: &str| UNITS.iter().position(|x| *x == u).unwrap_or(0);
    LABELS[at(a)][at(b)]
}

// ---------------------------------------------------------------------------------------------
// 2. Multiply

fn vec3(v: Vec3<f64>) -> [f64; 3] {
    v.to_array()
}

fn multiply(rng: &mut Rng) -> Exercise {
    // The order must matter: v1 × v2 ≠ 0.
    let (q1, q2) = loop {
        let (q1, q2) = (small_quat(rng, 2), small_quat(rng, 2));
        let (a, b) = (Quat::from_array(q1), Quat::from_array(q2));
        if a.vector().cross(b.vector()).length_squared() > 0.0 {
            break (q1, q2);
        }
    };
    let (a, b) = (Quat::from_array(q1), Quat::from_array(q2));
    let want = a.mul_quat(b).to_array();
    let reversed = b.mul_quat(a).to_array();
    let (v1, v2) = (a.vector(), b.vector());
    let dot = v1.dot(v2);
    let cross = v1.cross(v2);
    let no_cross = vec3(v2.scale(a.w) + v1.scale(b.w));
    let plus_dot = [a.w * b.w + dot, want[1], want[2], want[3]];
    let no_cross_q = [want[0], no_cross[0], no_cross[1], no_cross[2]];
    let by_component = [a.w * b.w, a.x * b.x, a.y * b.y, a.z * b.z];
    let tol = 0.001;
    Exercise {
        question: "Multiply these two quaternions: what is q1 q2 (q1 on the left)? Type its \
                   w, x, y, z."
            .to_owned(),
        given: vec![
            Given::Math(format!("q1 = {}", quat_text(q1))),
            Given::Math(format!("q2 = {}", quat_text(q2))),
        ],
        inputs: vec![Input::Numbers {
            label: "q1 q2 as w, x, y, z",
            count: 4,
        }],
        tolerance: "exact: whole numbers (within 0.001 per entry)".to_owned(),
        hint: "Write q = (w, v): (w1, v1)(w2, v2) = (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1×v2). Or \
               expand term by term with ij = k, ji = −k and i² = −1."
            .to_owned(),
        solution: vec![
            format!(
                "q1 = (w1, v1) = ({}, ({})), q2 = (w2, v2) = ({}, ({})).",
                exact(a.w),
                exact_list(&vec3(v1)),
                exact(b.w),
                exact_list(&vec3(v2))
            ),
            format!(
                "Real part: w1 w2 − v1·v2 = {} − ({}) = {}.",
                exact(a.w * b.w),
                exact(dot),
                exact(want[0])
            ),
            format!(
                "Vector part: w1 v2 + w2 v1 = ({}) and v1×v2 = ({}) add to ({}).",
                exact_list(&no_cross),
                exact_list(&vec3(cross)),
                exact_list(&want[1..])
            ),
            format!("q1 q2 = {}.", quat_text(want)),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            if close(g, &want, tol) {
                return Verdict::right(format!("q1 q2 = {}.", quat_text(want)));
            }
            // What each known slip gives for these two: where two give the same numbers, the
            // verdict names both.
            let mistakes = [
                Mistake {
                    name: "the wrong order",
                    answer: reversed.to_vec(),
                    message: "That is q2 q1: the wrong order, which is the same as taking the \
                              cross-product term v1×v2 with the wrong sign. Quaternions do not \
                              commute: q1 q2 − q2 q1 = 2 v1×v2."
                        .to_owned(),
                },
                Mistake {
                    name: "leaving out v1×v2",
                    answer: no_cross_q.to_vec(),
                    message: "The cross-product term v1×v2 is missing from the vector part: \
                              ij = k, not 0."
                        .to_owned(),
                },
                Mistake {
                    name: "adding the dot product",
                    answer: plus_dot.to_vec(),
                    message: "The real part is w1 w2 − v1·v2: the dot product counts \
                              negatively, because i² = j² = k² = −1."
                        .to_owned(),
                },
                Mistake {
                    name: "multiplying part by part",
                    answer: by_component.to_vec(),
                    message: "Multiplying component by component is not the Hamilton product: \
                              every part of q1 meets every part of q2 (16 products)."
                        .to_owned(),
                },
                Mistake {
                    name: "writing x, y, z, w",
                    answer: vec![want[1], want[2], want[3], want[0]],
                    message: "Those are the right numbers in the order x, y, z, w: the answer \
                              is asked as w, x, y, z, the real part first."
                        .to_owned(),
                },
            ];
            let same = |g: &[f64], m: &[f64]| close(g, m, tol);
            if let Some(v) = mistake_made(g, &mistakes, same, "these two") {
                return v;
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, tol)))
        }),
        ghost: None,
        summary: format!("q1={} q2={}", plain(&q1), plain(&q2)),
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Conjugate, norm, inverse

fn conjugate_norm_inverse(rng: &mut Rng) -> Exercise {
    let ask = rng.below(3);
    // Two nonzero components at least, so |q|² ≥ 2 and q* ≠ q⁻¹, |q| ≠ |q|².
    let q = small_quat(rng, 2);
    let qq = Quat::from_array(q);
    let n2 = qq.norm_squared();
    let norm = n2.sqrt();
    let conj = qq.conjugate().to_array();
    let inverse = qq.conjugate().scale(1.0 / n2).to_array();
    let neg = (-qq).to_array();
    let tol = 0.001;
    let given = vec![Given::Math(format!("q = {}", quat_text(q)))];
    let norm_text = if (norm - norm.round()).abs() < 1e-12 {
        exact(norm)
    } else {
        format!("√{n2}")
    };
    let squares = q
        .iter()
        .map(|v| format!("{}²", factor(exact(*v))))
        .collect::<Vec<_>>()
        .join(" + ");
    let norm_line = format!("|q|² = q q* = {squares} = {n2}.");
    let (question, label, count, hint, solution, summary_ask) = match ask {
        0 => (
            "What is the conjugate q* of this quaternion? Type its w, x, y, z.",
            "q* as w, x, y, z",
            4,
            "The conjugate of a + bi + cj + dk is a − bi − cj − dk.",
            vec![
                "q* keeps the real part and negates the i, j and k parts.".to_owned(),
                format!("q* = {}.", quat_text(conj)),
            ],
            "conjugate",
        ),
        1 => (
            "What is the norm |q| of this quaternion? (A root may be typed as √n or sqrt(n).)",
            "|q|",
            1,
            "|q|² = q q* is the sum of the squares of the four components.",
            vec![
                norm_line.clone(),
                if norm_text.starts_with('√') {
                    format!("|q| = √{n2}, about {}.", list(&[norm]))
                } else {
                    format!("|q| = √{n2} = {norm_text}.")
                },
            ],
            "norm",
        ),
        _ => (
            "What is the inverse q⁻¹ of this quaternion? Type its w, x, y, z (fractions such as \
             1/7 may be typed as they are).",
            "q⁻¹ as w, x, y, z",
            4,
            "q q* = |q|², a real number; so q⁻¹ = q*/|q|².",
            vec![
                format!("q* = {}.", quat_text(conj)),
                norm_line.clone(),
                format!(
                    "q⁻¹ = q*/|q|² = ({})/{n2} = [{}] (check: q q⁻¹ = 1).",
                    quat_text(conj),
                    fractions(&conj, n2)
                ),
            ],
            "inverse",
        ),
    };
    Exercise {
        question: question.to_owned(),
        given,
        inputs: vec![Input::Numbers { label, count }],
        tolerance: "within 0.001 per entry".to_owned(),
        hint: hint.to_owned(),
        solution,
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            let slip = |name, answer: &[f64], message: String| Mistake {
                name,
                answer: answer.to_vec(),
                message,
            };
            let (want, right, mistakes) = match ask {
                0 => (
                    conj.to_vec(),
                    format!("q* = {}.", quat_text(conj)),
                    vec![
                        slip(
                            "negating every part",
                            &neg,
                            "That is −q: the conjugate keeps the real part and negates only the \
                             i, j and k parts."
                                .to_owned(),
                        ),
                        slip(
                            "leaving q as it is",
                            &q,
                            "That is q itself: the conjugate negates the i, j and k parts."
                                .to_owned(),
                        ),
                        slip(
                            "negating the real part",
                            &[-q[0], q[1], q[2], q[3]],
                            "The other way round: the conjugate keeps the real part and negates \
                             the i, j and k parts."
                                .to_owned(),
                        ),
                    ],
                ),
                1 => {
                    let sum_message = "|q| is the square root of the sum of the squares of the \
                                       components, not their sum."
                        .to_owned();
                    let (sum_abs, sum): (f64, f64) =
                        (q.iter().map(|x| x.abs()).sum(), q.iter().sum());
                    let mut slips = vec![
                        slip(
                            "leaving out the root",
                            &[n2],
                            format!("That is |q|² = {n2}: |q| is its square root, √{n2}."),
                        ),
                        slip("adding the sizes", &[sum_abs], sum_message.clone()),
                    ];
                    // With no negative part the two sums are one slip.
                    if sum != sum_abs {
                        slips.push(slip("adding the parts", &[sum], sum_message));
                    }
                    (
                        vec![norm],
                        format!("|q| = {norm_text} = {}.", list(&[norm])),
                        slips,
                    )
                }
                _ => (
                    inverse.to_vec(),
                    format!("q⁻¹ = q*/{n2}: q q⁻¹ = 1."),
                    vec![
                        slip(
                            "leaving out the division",
                            &conj,
                            format!(
                                "That is the conjugate q*: you forgot to divide by |q|² = {n2} \
                                 (q⁻¹ = q*/|q|²)."
                            ),
                        ),
                        slip(
                            "dividing by |q|",
                            &qq.conjugate().scale(1.0 / norm).to_array(),
                            format!("That is q*/|q|: divide by the square, |q|² = {n2}."),
                        ),
                        slip(
                            "leaving out the conjugate",
                            &qq.scale(1.0 / n2).to_array(),
                            "That is q/|q|²: take the conjugate too (negate the i, j and k \
                             parts)."
                                .to_owned(),
                        ),
                    ],
                ),
            };
            if close(g, &want, tol) {
                return Verdict::right(right);
            }
            let same = |g: &[f64], m: &[f64]| close(g, m, tol);
            if let Some(v) = mistake_made(g, &mistakes, same, "this q") {
                return v;
            }
            if ask == 1 {
                let v = g.first().copied().unwrap_or(f64::NAN);
                return Verdict::wrong(format!(
                    "{} is {} away from |q|.",
                    list(&[v]),
                    list(&[(v - norm).abs()])
                ));
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, tol)))
        }),
        ghost: None,
        summary: format!("ask={summary_ask} q={}", plain(&q)),
    }
}

/// Whole numbers over `den`, as typed: `1/7, −2/7, 0, 3/7`.
fn fractions(values: &[f64], den: f64) -> String {
    values
        .iter()
        .map(|v| {
            if *v == 0.0 {
                "0".to_owned()
            } else {
                let (num, d) = reduce(*v as i64, den as i64);
                let sign = if num < 0 { "−" } else { "" };
                if d == 1 {
                    format!("{sign}{}", num.abs())
                } else {
                    format!("{sign}{}/{d}", num.abs())
                }
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn reduce(num: i64, den: i64) -> (i64, i64) {
    let (mut a, mut b) = (num.abs(), den.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    let g = a.max(1);
    (num / g, den / g)
}
