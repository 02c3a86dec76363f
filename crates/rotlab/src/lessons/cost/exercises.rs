//! Practice for §3.5, what rotating points costs: count one point's multiplications and
//! additions, total them for N points by two routes, and find where building the matrix first
//! starts to pay. The counts are rotmath's `cost_table()`, measured by running the formulas.

use crate::practice::*;
use rotmath::{cost_table, CostRow, OpCounts};
use std::sync::OnceLock;

pub const KINDS: &[Kind] = &[
    Kind {
        name: "count per point",
        generate: per_point,
    },
    Kind {
        name: "N points",
        generate: n_points,
    },
    Kind {
        name: "break-even",
        generate: break_even,
    },
];

/// The rows of `cost_table()` these exercises read, by name.
const MATRIX_VECTOR: &str = "matrix × vector";
const LITERAL: &str = "q p q* literal (two Hamilton products)";
const OPTIMIZED: &str = "optimized quaternion rotation (v + w·t + u×t, t = 2 u×v)";
const TO_MATRIX: &str = "quaternion → matrix";
const TO_MATRIX_FACTORED: &str = "quaternion → matrix, factored (2x, 2y, 2z first, as glam does)";
const HAMILTON: &str = "quat × quat";
const MAT_MAT: &str = "mat × mat";

/// The counts of the row `name` of `cost_table()` (all zero if there is none). The table is
/// counted once: the practice part makes its exercise every frame.
fn counts(name: &str) -> OpCounts {
    static TABLE: OnceLock<Vec<CostRow>> = OnceLock::new();
    TABLE
        .get_or_init(cost_table)
        .iter()
        .find(|r| r.name == name)
        .map_or(OpCounts::ZERO, |r| r.counts)
}

/// Whole numbers: `g` is `want` (answers are typed, so allow for `3.0000001`).
fn is(g: f64, want: u64) -> bool {
    (g - want as f64).abs() < 0.01
}

fn is_pair(g: &[f64], mul: u64, add: u64) -> bool {
    g.len() == 2 && is(g[0], mul) && is(g[1], add)
}

/// One count of a pair, and how far off it is: "× right", "+ 3 too few".
fn count_off(what: &str, got: f64, want: u64) -> String {
    let by = crate::widgets::fmt((got - want as f64).abs());
    if is(got, want) {
        format!("{what} right")
    } else if got < want as f64 {
        format!("{what} {by} too few")
    } else {
        format!("{what} {by} too many")
    }
}

/// Typed counts and a mistake's counts are the same: whole numbers, entry by entry.
fn same_counts(g: &[f64], m: &[f64]) -> bool {
    g.len() == m.len() && g.iter().zip(m).all(|(x, y)| (x - y).abs() < 0.01)
}

/// A mistake whose answer is a count of × and +.
fn slip(name: &'static str, (mul, add): (u64, u64), message: impl Into<String>) -> Mistake {
    Mistake {
        name,
        answer: vec![mul as f64, add as f64],
        message: message.into(),
    }
}

/// A mistake whose answer is one whole number.
fn slip_one(name: &'static str, n: u64, message: impl Into<String>) -> Mistake {
    Mistake {
        name,
        answer: vec![n as f64],
        message: message.into(),
    }
}

const SWAPPED: &str = "The two counts are swapped: × first, then +.";

// ---------------------------------------------------------------------------------------------
// 1. Count per point

fn per_point(rng: &mut Rng) -> Exercise {
    if !rng.nice() {
        return through_a_chain(rng);
    }
    // The matrix most often: it is the case the lesson ends on.
    let method = rng.pick(&[0usize, 0, 1, 2]);
    let mv = counts(MATRIX_VECTOR);
    let lit = counts(LITERAL);
    let opt = counts(OPTIMIZED);
    let to_m = counts(TO_MATRIX);
    let hamilton = counts(HAMILTON);
    let c = [mv, lit, opt][method];
    let (question, solution, name) = match method {
        0 => (
            "A rotation kept as a unit quaternion q is turned into its matrix M once, for many \
             points. Rotating one point v is then M v: how many multiplications (×) and \
             additions (+, subtractions included) does M v take, not counting building M?",
            vec![
                "Each of the 3 entries of M v is a row of M dotted with v: 3 × and 2 +.".to_owned(),
                format!("3 entries: {} × and {} +.", mv.mul, mv.add),
                format!(
                    "Building M from q ({} ×, {} +) is paid once, not per point.",
                    to_m.mul, to_m.add
                ),
            ],
            "matrix",
        ),
        1 => (
            "Rotating one point v with its quaternion literally, r = q p q* (two full Hamilton \
             products, p = 0 + v, its zero real part multiplied like any other): how many \
             multiplications (×) and additions (+, subtractions included)?",
            vec![
                format!(
                    "One Hamilton product: each of its 4 parts has 4 products and 3 sums: {} ×, \
                     {} +.",
                    hamilton.mul, hamilton.add
                ),
                format!(
                    "q p q* is two of them (p's zero real part not exploited): {} ×, {} +.",
                    lit.mul, lit.add
                ),
            ],
            "literal",
        ),
        _ => (
            "Rotating one point v with the optimized quaternion formula, t = 2 u×v, \
             v' = v + w t + u×t (q = w + u): how many multiplications (×) and additions (+, \
             subtractions included)?",
            vec![
                "A cross product is 6 × and 3 +.".to_owned(),
                "t = 2 u×v: 6 × and 3 +, then 3 × for the doubling; w t: 3 ×; u×t: 6 × and 3 +; \
                 v + w t + u×t: 6 +."
                    .to_owned(),
                format!("Together: {} ×, {} +.", opt.mul, opt.add),
            ],
            "optimized",
        ),
    };
    // What each known slip counts for this method: where two count the same, both are named.
    let mut mistakes = vec![slip("swapping the counts", (c.add, c.mul), SWAPPED)];
    match method {
        0 => mistakes.extend([
            slip(
                "counting building M",
                (mv.mul + to_m.mul, mv.add + to_m.add),
                format!(
                    "That counts building M from q too ({} ×, {} +): it is paid once for all the \
                     points, so it is not part of rotating one more point.",
                    to_m.mul, to_m.add
                ),
            ),
            slip(
                "three additions a row",
                (mv.mul, mv.mul),
                "A row of M dotted with v adds three products: that is 2 additions, not 3.",
            ),
        ]),
        1 => mistakes.extend([
            slip(
                "one Hamilton product",
                (hamilton.mul, hamilton.add),
                "That is one Hamilton product: q p q* takes two, (q p) then (q p) q*.",
            ),
            slip(
                "p's zero part left out",
                (hamilton.mul + 12, hamilton.add + 8),
                "That leaves out p's zero real part in q p; the question counts it like any \
                 other part: two full Hamilton products.",
            ),
        ]),
        _ => mistakes.extend([
            slip(
                "q p q* done literally",
                (lit.mul, lit.add),
                "That is q p q* done literally, two Hamilton products: the optimized formula \
                 is cheaper.",
            ),
            slip(
                "the doubling left out",
                (c.mul.saturating_sub(3), c.add),
                "Doubling u×v is 3 more multiplications (one per entry).",
            ),
        ]),
    }
    Exercise {
        question: question.to_owned(),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "× and +",
            count: 2,
        }],
        tolerance: "exact (whole numbers)".to_owned(),
        hint: match method {
            0 => "One entry of M v is a row of M dotted with v.",
            1 => "Count one Hamilton product (four parts of four products each), then double it.",
            _ => "Count the two cross products, the doubling, w t and the final sum separately.",
        }
        .to_owned(),
        solution,
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            if is_pair(g, c.mul, c.add) {
                return Verdict::right(format!("{} × and {} + per point.", c.mul, c.add));
            }
            // Doubling u×v as u×v + u×v is as correct as 2·(u×v): 3 + for 3 ×.
            if method == 2 && is_pair(g, c.mul.saturating_sub(3), c.add + 3) {
                return Verdict::right(format!(
                    "{} × and {} + per point, the doubling done as three additions ({} × and \
                     {} + with it as three multiplications).",
                    c.mul.saturating_sub(3),
                    c.add + 3,
                    c.mul,
                    c.add
                ));
            }
            if let Some(v) = mistake_made(g, &mistakes, same_counts, "these counts") {
                return v;
            }
            Verdict::wrong(format!(
                "{}; {}.",
                count_off("×", g[0], c.mul),
                count_off("+", g[1], c.add)
            ))
        }),
        ghost: None,
        summary: format!("method={name}"),
    }
}

/// The ways a point can go through a chain of rotations, for [`through_a_chain`].
#[derive(Clone, Copy, PartialEq, Eq)]
enum Chain {
    MatricesInTurn,
    LiteralInTurn,
    OptimizedInTurn,
    MatricesComposed,
    QuaternionsComposed,
}

/// One point through k rotations, one after the other: applied in turn, or composed first
/// (k − 1 products) and applied once.
fn through_a_chain(rng: &mut Rng) -> Exercise {
    use Chain::*;
    let chain = rng.pick(&[
        MatricesInTurn,
        LiteralInTurn,
        OptimizedInTurn,
        MatricesComposed,
        QuaternionsComposed,
    ]);
    let k = rng.int(2, 30) as u64;
    let (mv, lit, opt) = (counts(MATRIX_VECTOR), counts(LITERAL), counts(OPTIMIZED));
    let (mm, qq) = (counts(MAT_MAT), counts(HAMILTON));
    let times = |c: OpCounts, n: u64| (c.mul * n, c.add * n);
    let plus = |a: (u64, u64), b: (u64, u64)| (a.0 + b.0, a.1 + b.1);
    let (how, steps, right, optimized_uses) = match chain {
        MatricesInTurn => (
            "as k matrices, each applied to the point in turn (M v, k times)",
            format!("k M v: {k} × ({} ×, {} +).", mv.mul, mv.add),
            times(mv, k),
            0,
        ),
        LiteralInTurn => (
            "as k unit quaternions, each applied in turn literally (q p q*, two Hamilton \
             products, k times)",
            format!("k q p q*: {k} × ({} ×, {} +).", lit.mul, lit.add),
            times(lit, k),
            0,
        ),
        OptimizedInTurn => (
            "as k unit quaternions, each applied in turn with the optimized formula (t = 2 u×v, \
             v + w t + u×t, k times)",
            format!(
                "k optimized rotations: {k} × ({} ×, {} +).",
                opt.mul, opt.add
            ),
            times(opt, k),
            k,
        ),
        MatricesComposed => (
            "as k matrices multiplied together first (k − 1 matrix products), then one M v",
            format!(
                "k − 1 = {} matrix products of {} ×, {} +, then one M v ({} ×, {} +).",
                k - 1,
                mm.mul,
                mm.add,
                mv.mul,
                mv.add
            ),
            plus(times(mm, k - 1), times(mv, 1)),
            0,
        ),
        QuaternionsComposed => (
            "as k unit quaternions multiplied together first (k − 1 Hamilton products), then \
             the optimized formula once",
            format!(
                "k − 1 = {} Hamilton products of {} ×, {} +, then one optimized rotation ({} ×, \
                 {} +).",
                k - 1,
                qq.mul,
                qq.add,
                opt.mul,
                opt.add
            ),
            plus(times(qq, k - 1), times(opt, 1)),
            1,
        ),
    };
    // 2·(u×v) as three additions instead of three multiplications, in each optimized rotation.
    let doubled_by_adding = (right.0 - 3 * optimized_uses, right.1 + 3 * optimized_uses);
    let composed = matches!(chain, MatricesComposed | QuaternionsComposed);
    let (product, apply) = match chain {
        MatricesComposed => (mm, mv),
        _ => (qq, opt),
    };
    let mut mistakes = vec![slip("swapping the counts", (right.1, right.0), SWAPPED)];
    if composed {
        mistakes.extend([
            slip(
                "k products",
                plus(times(product, k), times(apply, 1)),
                format!(
                    "That counts k = {k} products: k rotations need k − 1 = {} to compose.",
                    k - 1
                ),
            ),
            slip(
                "leaving the point out",
                times(product, k - 1),
                "That composes the chain but does not apply it to the point: one more rotation \
                 of v.",
            ),
        ]);
    } else {
        let per = match chain {
            MatricesInTurn => mv,
            LiteralInTurn => lit,
            _ => opt,
        };
        mistakes.push(slip(
            "one rotation",
            times(per, 1),
            format!("That is one rotation: the point goes through k = {k}."),
        ));
        // At k = 2, k − 1 rotations is one rotation: the same slip, said once.
        if k > 2 {
            mistakes.push(slip(
                "k − 1 rotations",
                times(per, k - 1),
                format!(
                    "That is k − 1 = {} rotations: each of the k = {k} is applied.",
                    k - 1
                ),
            ));
        }
    }
    Exercise {
        question: format!(
            "One point v goes through k = {k} rotations, one after the other, kept {how}. How \
             many multiplications (×) and additions (+, subtractions included) in all?"
        ),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "× and +",
            count: 2,
        }],
        tolerance: "exact (whole numbers)".to_owned(),
        hint: "Count one of each step (one M v, one q p q*, one product), then how many of each \
               the chain needs."
            .to_owned(),
        solution: vec![steps, format!("Together: {} ×, {} +.", right.0, right.1)],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            if is_pair(g, right.0, right.1) {
                return Verdict::right(format!("{} × and {} + in all.", right.0, right.1));
            }
            if optimized_uses > 0 && is_pair(g, doubled_by_adding.0, doubled_by_adding.1) {
                return Verdict::right(format!(
                    "{} × and {} + in all, each doubling 2·(u×v) done as three additions.",
                    doubled_by_adding.0, doubled_by_adding.1
                ));
            }
            if let Some(v) = mistake_made(g, &mistakes, same_counts, &format!("k = {k}")) {
                return v;
            }
            Verdict::wrong(format!(
                "{}; {}: count one step of each sort, then how many the chain needs.",
                count_off("×", g[0], right.0),
                count_off("+", g[1], right.1)
            ))
        }),
        ghost: None,
        summary: format!("chain={} k={k}", chain_name(chain)),
    }
}

fn chain_name(chain: Chain) -> &'static str {
    match chain {
        Chain::MatricesInTurn => "matrices-in-turn",
        Chain::LiteralInTurn => "literal-in-turn",
        Chain::OptimizedInTurn => "optimized-in-turn",
        Chain::MatricesComposed => "matrices-composed",
        Chain::QuaternionsComposed => "quaternions-composed",
    }
}

// ---------------------------------------------------------------------------------------------
// 2. N points

fn n_points(rng: &mut Rng) -> Exercise {
    let n = if rng.nice() {
        rng.pick(&[10u64, 50, 100, 500, 1000])
    } else {
        rng.int(2, 2000) as u64
    };
    let mv = counts(MATRIX_VECTOR);
    let opt = counts(OPTIMIZED);
    let lit = counts(LITERAL);
    let to_m = counts(TO_MATRIX);
    let a = n * opt.mul;
    let b = to_m.mul + n * mv.mul;
    // What each known slip gives in each part; where two give the same number, both are named.
    let quaternion_slips = [
        slip_one(
            "q p q* done literally",
            n * lit.mul,
            format!(
                "(a) is q p q* done literally ({} × per point); the optimized formula takes {}.",
                lit.mul, opt.mul
            ),
        ),
        slip_one("one point", opt.mul, "(a) is one point: multiply by N."),
    ];
    let matrix_slips = [
        slip_one(
            "leaving out building M",
            n * mv.mul,
            format!("(b) leaves out building M once: + {} ×.", to_m.mul),
        ),
        slip_one(
            "building M for every point",
            n * (mv.mul + to_m.mul),
            "(b) builds M for every point: it is built once.",
        ),
        slip_one(
            "one point",
            to_m.mul + mv.mul,
            "(b) is one point: M is built once, then M v for each of the N.",
        ),
    ];
    Exercise {
        question: format!(
            "Rotate N = {n} points by the same rotation, kept as a unit quaternion q. How many \
             multiplications in all (a) with the optimized quaternion formula for every point, \
             (b) building q's matrix M once and then M v for every point?"
        ),
        given: vec![
            Given::Math(format!("optimized q: {} × per point", opt.mul)),
            Given::Math(format!("M v: {} × per point", mv.mul)),
            Given::Math(format!("q → M: {} ×, once", to_m.mul)),
        ],
        inputs: vec![
            Input::Numbers {
                label: "(a) quaternion ×",
                count: 1,
            },
            Input::Numbers {
                label: "(b) matrix ×",
                count: 1,
            },
        ],
        tolerance: "exact (whole numbers)".to_owned(),
        hint: "(a) is N times the per-point count; (b) pays for building M once, then N times \
               the per-point count of M v."
            .to_owned(),
        solution: vec![
            format!("(a) N × {} = {n} × {} = {a}.", opt.mul, opt.mul),
            format!(
                "(b) {} + N × {} = {} + {n} × {} = {b}.",
                to_m.mul, mv.mul, to_m.mul, mv.mul
            ),
            format!(
                "The matrix route saves {} multiplications: per point it is the cheaper one.",
                a.saturating_sub(b)
            ),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let (ga, gb) = (ans[0].numbers()[0], ans[1].numbers()[0]);
            if is(ga, a) && is(gb, b) {
                return Verdict::right(format!(
                    "(a) {a} ×, (b) {b} ×: the matrix route saves {}.",
                    a.saturating_sub(b)
                ));
            }
            if is(ga, b) && is(gb, a) {
                return Verdict::wrong("(a) and (b) are swapped: (a) is the quaternion route.");
            }
            let at = format!("N = {n}");
            let part = |g: f64, want: u64, mistakes: &[Mistake], name: &str| {
                if is(g, want) {
                    format!("{name} is right.")
                } else if let Some(v) = mistake_made(&[g], mistakes, same_counts, &at) {
                    v.message
                } else {
                    format!(
                        "{name} is off by {}.",
                        crate::widgets::fmt((g - want as f64).abs())
                    )
                }
            };
            let why = [
                part(ga, a, &quaternion_slips, "(a)"),
                part(gb, b, &matrix_slips, "(b)"),
            ];
            Verdict::wrong(why.join(" "))
        }),
        ghost: None,
        summary: format!("n={n}"),
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Break-even

fn break_even(rng: &mut Rng) -> Exercise {
    let factored = rng.below(2) == 1;
    let measure = rng.below(3);
    // Later exercises price the two operations: a multiplication w cycles, an addition a.
    let prices = (!rng.nice()).then(|| (rng.int(1, 12) as u64, rng.int(1, 6) as u64));
    let mv = counts(MATRIX_VECTOR);
    let opt = counts(OPTIMIZED);
    let conv = counts(if factored {
        TO_MATRIX_FACTORED
    } else {
        TO_MATRIX
    });
    // What an operation costs: w per multiplication, a per addition.
    let weights = match (prices, measure) {
        (Some(wa), _) => wa,
        (None, 0) => (1, 1),
        (None, 1) => (1, 0),
        (None, _) => (0, 1),
    };
    let priced = |c: OpCounts, (w, a): (u64, u64)| w * c.mul + a * c.add;
    let of = |c: OpCounts| priced(c, weights);
    let (q, m, k) = (of(opt), of(mv), of(conv));
    let (measure_text, measure_name) = match (prices, measure) {
        (Some((w, a)), _) => (
            format!("a multiplication as {w} cycles and an addition as {a}"),
            format!("cycles mul={w} add={a}"),
        ),
        (None, 0) => (
            "multiplications and additions together".to_owned(),
            "both".to_owned(),
        ),
        (None, 1) => ("multiplications only".to_owned(), "mul".to_owned()),
        (None, _) => ("additions only".to_owned(), "add".to_owned()),
    };
    let conv_text = if factored {
        "in the factored form glam uses, 2x, 2y, 2z first"
    } else {
        "the §3.4 unit form"
    };
    // Fewer for the matrix route: k + N m < N q, i.e. N (q − m) > k.
    let gain = q.saturating_sub(m).max(1);
    let answer = k / gain + 1;
    let ties = k % gain == 0;
    let cost_of = |counts: OpCounts| format!("{} ×, {} +", counts.mul, counts.add);
    // The smallest N for conversion k, quaternion q and matrix m per point (none if the matrix
    // route never pays).
    let smallest = |k: u64, q: u64, m: u64| (q > m).then(|| k / (q - m) + 1);
    // What each known slip gives: where two give the same N, both are named.
    let mut mistakes = Vec::new();
    let mut push = |name, n: Option<u64>, message: String| {
        if let Some(n) = n {
            mistakes.push(slip_one(name, n, message));
        }
    };
    push(
        if ties { "the tie" } else { "rounding down" },
        answer.checked_sub(1).filter(|n| *n > 0),
        if ties {
            format!(
                "At N = {} the two routes cost the same ({}): fewer needs one more point.",
                answer - 1,
                (answer - 1) * q
            )
        } else {
            format!(
                "N must be a whole number above {k}/{} = {}: round up.",
                q.saturating_sub(m),
                crate::widgets::fmt(k as f64 / gain as f64)
            )
        },
    );
    push(
        "building M for free",
        Some(1),
        format!("N = 1 would be right if building M were free; it costs {k} once."),
    );
    push(
        "leaving out M v",
        smallest(k, q, 0),
        format!(
            "That weighs building M against the quaternion route alone: the matrix route pays M v \
             ({m}) for every point as well."
        ),
    );
    let other_conv = counts(if factored {
        TO_MATRIX
    } else {
        TO_MATRIX_FACTORED
    });
    push(
        "the other conversion",
        smallest(of(other_conv), q, m),
        format!(
            "That builds M {} ({}); here it is built {conv_text} ({}).",
            if factored {
                "in the §3.4 unit form"
            } else {
                "in the factored form, 2x, 2y, 2z first"
            },
            cost_of(other_conv),
            cost_of(conv)
        ),
    );
    let measures: [((u64, u64), &str, &'static str); 3] = [
        ((1, 1), "every operation as one", "counting both"),
        ((1, 0), "multiplications only", "counting × only"),
        ((0, 1), "additions only", "counting + only"),
    ];
    for (w, text, name) in measures.into_iter().filter(|(w, ..)| *w != weights) {
        push(
            name,
            smallest(priced(conv, w), priced(opt, w), priced(mv, w)),
            format!("That counts {text}; the question counts {measure_text}."),
        );
    }
    if let Some((w, a)) = prices.filter(|(w, a)| w != a) {
        push(
            "swapping the prices",
            smallest(
                priced(conv, (a, w)),
                priced(opt, (a, w)),
                priced(mv, (a, w)),
            ),
            format!(
                "That prices a multiplication at {a} and an addition at {w}: the other way round."
            ),
        );
    }
    Exercise {
        question: format!(
            "N points, one rotation kept as a unit quaternion: rotate each with the optimized \
             quaternion formula, or build the matrix M once ({conv_text}) and rotate each with \
             M v. Counting {measure_text}, what is the smallest N for which the matrix route \
             costs fewer?"
        ),
        given: vec![
            Given::Math(format!("optimized q: {} per point", cost_of(opt))),
            Given::Math(format!("M v: {} per point", cost_of(mv))),
            Given::Math(format!("q → M: {}, once", cost_of(conv))),
        ],
        inputs: vec![Input::Numbers {
            label: "smallest N",
            count: 1,
        }],
        tolerance: "exact (a whole number)".to_owned(),
        hint: "Write both totals for N points and ask when the matrix route's is smaller: the \
               conversion is paid once, the difference per point N times."
            .to_owned(),
        solution: vec![
            format!("Quaternion route: N · {q}. Matrix route: {k} + N · {m}."),
            format!(
                "Fewer when {k} + N · {m} < N · {q}, i.e. N · ({q} − {m}) > {k}, N > {k}/{} = \
                 {}.",
                q.saturating_sub(m),
                crate::widgets::fmt(k as f64 / gain as f64)
            ),
            format!(
                "The smallest whole N is {answer}: from {answer} points on, build the matrix \
                 first{}.",
                if ties {
                    format!(" (at N = {} the two cost the same)", answer - 1)
                } else {
                    String::new()
                }
            ),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers()[0];
            let quat_route = |n: u64| n * q;
            let matrix_route = |n: u64| k + n * m;
            if is(g, answer) {
                return Verdict::right(format!(
                    "N = {answer}: {} against {} for the quaternion route.",
                    matrix_route(answer),
                    quat_route(answer)
                ));
            }
            if (g - g.round()).abs() > 0.01 || g < 0.5 {
                return Verdict::wrong("N is a whole number of points, at least 1.");
            }
            if let Some(v) = mistake_made(&[g], &mistakes, same_counts, "these counts") {
                return v;
            }
            let n = g.round() as u64;
            if n < answer {
                Verdict::wrong(format!(
                    "At N = {n} the quaternion route is still cheaper ({} against {}).",
                    quat_route(n),
                    matrix_route(n)
                ))
            } else {
                Verdict::wrong(format!(
                    "At N = {n} the matrix route is cheaper ({} against {}), but it already is \
                     for fewer points.",
                    matrix_route(n),
                    quat_route(n)
                ))
            }
        }),
        ghost: None,
        summary: format!(
            "conversion={} measure={measure_name}",
            if factored { "factored" } else { "essay" }
        ),
    }
}
