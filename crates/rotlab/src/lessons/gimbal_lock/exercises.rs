//! Practice for §2.4, gimbal lock: find a triple that locks an order, say which two angles
//! couple at a lock (and whether by their sum or their difference), and leave a lock for a
//! target orientation. Every check asks rotmath's [`analyze_gimbal`] or compares rotations.

use crate::practice::*;
use crate::widgets::fmt;
use rotmath::{analyze_gimbal, Euler, EulerOrder, Frame, GimbalAnalysis};

pub const KINDS: &[Kind] = &[
    Kind {
        name: "lock it",
        generate: lock_it,
    },
    Kind {
        name: "which angles couple?",
        generate: coupled_pair,
    },
    Kind {
        name: "leave the lock",
        generate: leave_lock,
    },
    Kind {
        name: "angles at a lock",
        generate: angles_at_lock,
    },
];

/// Outer angles.
const OUTER: [i64; 12] = [0, 10, 20, 30, 40, 45, 60, -10, -20, -30, -45, -60];

fn euler(order: EulerOrder, deg: &[f64]) -> Euler<f64> {
    let t = [deg[0], deg[1], deg[2]].map(f64::to_radians);
    Euler::new(order, Frame::Intrinsic, t)
}

fn analyze(order: EulerOrder, deg: &[f64]) -> GimbalAnalysis {
    analyze_gimbal(&euler(order, deg))
}

/// Locked, as the page counts it: rotmath's `locked`, or the middle angle within 0.5° of a
/// lock value.
fn counts_as_locked(g: &GimbalAnalysis) -> bool {
    g.locked || g.margin_deg < 0.5
}

/// The middle angle's lock values, as the page says them.
fn lock_values(order: EulerOrder) -> &'static str {
    if order.is_proper() {
        "0° or 180°"
    } else {
        "±90°"
    }
}

/// How far `deg` is from the nearest lock value of `order` (degrees, 0..=90).
fn lock_margin(order: EulerOrder, deg: f64) -> f64 {
    let off = if order.is_proper() { deg } else { deg - 90.0 };
    let d = off.rem_euclid(180.0);
    d.min(180.0 - d)
}

/// The lock value of `order` nearest to `deg`.
fn nearest_lock(order: EulerOrder, deg: f64) -> f64 {
    let values: &[f64] = if order.is_proper() {
        &[0.0, 180.0]
    } else {
        &[90.0, -90.0]
    };
    values
        .iter()
        .copied()
        .min_by(|a, b| wrap_deg(deg - a).abs().total_cmp(&wrap_deg(deg - b).abs()))
        .unwrap_or(0.0)
}

fn kind_of(order: EulerOrder) -> &'static str {
    if order.is_proper() {
        "proper Euler"
    } else {
        "Tait–Bryan"
    }
}

/// "sum" when the coupled axes point the same way, else "difference".
fn sum_or_difference(sum: bool) -> &'static str {
    if sum {
        "sum"
    } else {
        "difference"
    }
}

fn lock_it(rng: &mut Rng) -> Exercise {
    let order = EulerOrder::ALL[rng.below(EulerOrder::ALL.len())];
    let [l0, l1, l2] = order.axes().map(|a| a.letter());
    let locks = lock_values(order);
    let kind = kind_of(order);
    // Later exercises give the outer angles: which angle locks is then the whole question.
    let outer = (!rng.nice()).then(|| [rng.pick(&OUTER) as f64, rng.pick(&OUTER) as f64]);
    let keep = outer.map_or(String::new(), |[a, b]| {
        format!(
            " Keep t1 = {}° and t3 = {}°: only t2 is yours to choose.",
            fmt(a),
            fmt(b)
        )
    });
    let [e1, e3] = outer.unwrap_or([30.0, 20.0]);
    Exercise {
        question: format!(
            "Give three angles that put intrinsic {order} (R_{l0}(t1)·R_{l1}(t2)·R_{l2}(t3)) in \
             gimbal lock.{keep}"
        ),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "t1, t2, t3 in degrees",
            count: 3,
        }],
        tolerance: format!(
            "locked by rotmath's analysis, or the middle angle within 0.5° of {locks}"
        ),
        hint: "Lock is when the first and third turns spin about the same line. The middle turn \
               is the one that can carry the third axis onto the first."
            .to_owned(),
        solution: vec![
            format!(
                "{order} is a {kind} order: the lock is at t2 = {locks}, whatever t1 and t3 are."
            ),
            format!(
                "For example t1, t2, t3 = {}°, {}°, {}°: the {l2} axis, carried by the turn \
                 about {l1}, lies along {l0}.",
                fmt(e1),
                if order.is_proper() { 0 } else { 90 },
                fmt(e3)
            ),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers();
            if let Some([a, b]) = outer {
                if (g[0] - a).abs() > 0.5 || (g[2] - b).abs() > 0.5 {
                    return Verdict::wrong(format!(
                        "Keep t1 = {}° and t3 = {}° as given: the lock is for t2 to make.",
                        fmt(a),
                        fmt(b)
                    ));
                }
            }
            let an = analyze(order, g);
            if counts_as_locked(&an) {
                let snapped = [g[0], nearest_lock(order, g[1]), g[2]];
                let sum = analyze(order, &snapped).coupled_sum.unwrap_or(true);
                let (op, family) = if sum {
                    ("sum t1 + t3", "(t1 + s, t2, t3 − s)")
                } else {
                    ("difference t1 − t3", "(t1 + s, t2, t3 + s)")
                };
                let exact = nearest_lock(order, g[1]);
                if an.margin_deg > 1e-9 {
                    return Verdict::right(format!(
                        "Counted as locked: t2 = {}° is within 0.5° of the lock at {}°. There \
                         exactly, the axes of t1 and t3 line up and only their {op} matters (a \
                         whole family, {family} for every s, gives one orientation); at your t2 \
                         they are still {:.2}° apart.",
                        fmt(g[1]),
                        fmt(exact),
                        an.margin_deg
                    ));
                }
                return Verdict::right(format!(
                    "Locked: t2 = {}° lines up the axes of t1 and t3, so only their {op} \
                     matters. A whole family of triples, {family} for every s, gives this one \
                     orientation.",
                    fmt(g[1])
                ));
            }
            let margin = an.margin_deg;
            // Read as radians (|t2| up to about 2π), t2 locks: degrees were meant.
            if g[1].abs() <= 7.0 && lock_margin(order, g[1].to_degrees()) < 0.5 {
                return Verdict::wrong(format!(
                    "t2 = {} reads as radians: in degrees it is {}°, which does lock, but the \
                     answer is in degrees.",
                    fmt(g[1]),
                    fmt(g[1].to_degrees())
                ));
            }
            let outer_at_lock =
                !order.is_proper() && [g[0], g[2]].iter().any(|t| lock_margin(order, *t) < 0.5);
            if outer_at_lock {
                return Verdict::wrong(format!(
                    "An outer angle at {locks} does not lock {order}: t1 and t3 only turn the \
                     whole gimbal or the innermost ring. Only the middle angle, t2, can line up \
                     the axes of t1 and t3 (the essay's §2.4 says any angle at ±90° locks: see the \
                     errata). \
                     Your t2 is {:.1}° from the lock.",
                    margin
                ));
            }
            let other = if order.is_proper() {
                EulerOrder::ZYX
            } else {
                EulerOrder::ZXZ
            };
            if lock_margin(other, g[1]) < 0.5 {
                return Verdict::wrong(format!(
                    "t2 = {}° locks the {} orders ({}), not this one: {order} is {kind}, so t2 \
                     must reach {locks}.",
                    fmt(g[1]),
                    kind_of(other),
                    lock_values(other)
                ));
            }
            Verdict::wrong(format!(
                "Not locked: the middle angle t2 = {}° is {margin:.1}° from the lock value \
                 ({locks}); t1 and t3 do not affect the lock.",
                fmt(g[1])
            ))
        }),
        ghost: None,
        summary: match outer {
            Some([a, b]) => format!("order={order} t1={a} t3={b}"),
            None => format!("order={order}"),
        },
    }
}

/// The angle between two directions, in degrees.
fn angle_between(a: [f64; 3], b: [f64; 3]) -> f64 {
    let dot: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
    let len = |v: [f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    (dot / (len(a) * len(b)))
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees()
}

/// Any order, and one of its middle angle's lock values (degrees).
fn order_and_lock(rng: &mut Rng) -> (EulerOrder, f64) {
    let order = EulerOrder::ALL[rng.below(EulerOrder::ALL.len())];
    let lock = if order.is_proper() {
        rng.pick(&[0i64, 180])
    } else {
        rng.pick(&[90i64, -90])
    } as f64;
    (order, lock)
}

fn coupled_pair(rng: &mut Rng) -> Exercise {
    let (order, lock) = order_and_lock(rng);
    let mut t = [rng.pick(&OUTER) as f64, lock, rng.pick(&OUTER) as f64];
    // Later exercises are not always locked: a third of them have the middle angle off the
    // lock, and then often an outer angle at the other orders' lock (the essay's "any angle at
    // ±90°", see the errata), which locks nothing.
    if !rng.nice() && rng.below(3) == 0 {
        t[1] = loop {
            let middle = rng.int(-17, 17) as f64 * 10.0;
            if lock_margin(order, middle) >= 20.0 {
                break middle;
            }
        };
        if rng.below(2) == 0 {
            t[2 * rng.below(2)] = rng.pick(&[90.0, -90.0]);
        }
    }
    let an = analyze(order, &t);
    let locked = counts_as_locked(&an);
    let sum = an.coupled_sum.unwrap_or(true);
    let right = if locked { usize::from(!sum) } else { 2 };
    let (c0, c2) = (an.column(0), an.column(2));
    let [l0, l1, l2] = order.axes().map(|a| a.letter());
    let way = if sum { "the same way" } else { "opposite ways" };
    let op = sum_or_difference(sum);
    let family = if sum {
        "(t1 + s, t2, t3 − s)"
    } else {
        "(t1 + s, t2, t3 + s)"
    };
    let why = if locked {
        format!(
            "Turning t1 spins the body about ({}); turning t3 spins it about ({}), the {l2} \
             axis carried there by the turns about {l0} and {l1}. They point {way}, so only the \
             {op} of t1 and t3 matters.",
            list(&c0),
            list(&c2)
        )
    } else {
        format!(
            "Turning t1 spins the body about ({}); turning t3 spins it about ({}), the {l2} \
             axis carried there by the turns about {l0} and {l1}. They are {:.1}° apart: three \
             different directions of turning, no lock. Only the middle angle locks {order}, at \
             {}.",
            list(&c0),
            list(&c2),
            angle_between(c0, c2),
            lock_values(order)
        )
    };
    let why_check = why.clone();
    Exercise {
        question: format!(
            "Intrinsic {order}, R_{l0}(t1)·R_{l1}(t2)·R_{l2}(t3), at the triple below: is it in \
             gimbal lock, and if so, which two angles now make the same motion, and how?"
        ),
        given: vec![Given::Math(format!("t = ({})", degrees(&t)))],
        inputs: vec![Input::Choice {
            label: "coupled",
            options: vec![
                "1st and 3rd, by their sum".to_owned(),
                "1st and 3rd, by their difference".to_owned(),
                "none: it is not locked".to_owned(),
            ],
        }],
        tolerance: "exactly one is right".to_owned(),
        hint: "Work out where the third axis points after the first two turns, and compare it \
               with the first axis: the same way, or opposite?"
            .to_owned(),
        solution: vec![
            why,
            format!(
                "So {family} gives one orientation for every s: a whole family of triples, \
                 and one direction of turning is lost."
            ),
        ],
        check: Box::new(move |a: &[Answer]| {
            let Some(pick) = a[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            match (pick == right, locked) {
                (true, true) => Verdict::right(format!(
                    "The 1st and 3rd, by their {op}: their axes point {way}."
                )),
                (true, false) => Verdict::right(format!("Not locked. {why_check}")),
                (false, false) => Verdict::wrong(format!(
                    "This triple is not locked: the middle angle t2 = {}° is not at {}. \
                     {why_check}",
                    fmt(t[1]),
                    lock_values(order)
                )),
                (false, true) if pick == 2 => Verdict::wrong(format!(
                    "It is locked: t2 = {}° is a lock value of {order}. {why_check}",
                    fmt(t[1])
                )),
                (false, true) => {
                    Verdict::wrong(format!("Not the {}. {why_check}", sum_or_difference(!sum)))
                }
            }
        }),
        ghost: None,
        summary: format!("order={order} angles={},{},{}", t[0], t[1], t[2]),
    }
}

fn leave_lock(rng: &mut Rng) -> Exercise {
    let order = rng.pick(&[
        EulerOrder::ZYX,
        EulerOrder::XYZ,
        EulerOrder::YXZ,
        EulerOrder::ZXZ,
        EulerOrder::ZYZ,
    ]);
    let (locks, middles): (&[i64], &[i64]) = if order.is_proper() {
        (&[0, 180], &[45, 60, 90, 120, 135])
    } else {
        (&[90, -90], &[-60, -45, -30, 30, 45, 60])
    };
    let start = [
        rng.pick(&OUTER) as f64,
        rng.pick(locks) as f64,
        rng.pick(&OUTER) as f64,
    ];
    let want = loop {
        let t = [
            rng.pick(&OUTER) as f64,
            rng.pick(middles) as f64,
            rng.pick(&OUTER) as f64,
        ];
        // The extrinsic reading must be another rotation, or it is no mistake.
        let fixed = euler_quat(order, Frame::Extrinsic, &t);
        if off_deg(euler_quat(order, Frame::Intrinsic, &t), fixed) > 5.0 {
            break t;
        }
    };
    let target = euler_quat(order, Frame::Intrinsic, &want);
    let m = target.to_mat3();
    let [a0, _, a2] = order.axes();
    let [l0, l1, l2] = order.axes().map(|a| a.letter());
    let (i, k) = (a0.index(), a2.index());
    let entry = m.get(i, k);
    let read_middle = if order.is_proper() {
        format!(
            "row {l0}, column {l0} of the target is cos t2 = {}",
            list(&[entry])
        )
    } else {
        format!(
            "row {l0}, column {l2} of the target is ±sin t2 = {}",
            list(&[entry])
        )
    };
    let start_middle = fmt(start[1]);
    let read_middle_cap = format!("R{}", &read_middle[1..]);
    let slips = EulerSlip::for_answer(order, true);
    Exercise {
        question: format!(
            "Intrinsic {order}, R_{l0}(t1)·R_{l1}(t2)·R_{l2}(t3), starts locked at the first triple \
             below. Give a triple that reaches the target: its matrix is below, and the figure's \
             left frame."
        ),
        given: vec![
            Given::Math(format!("start: {}", degrees(&start))),
            Given::Math("target:".to_owned()),
            Given::Matrix3(m),
        ],
        inputs: vec![Input::Numbers {
            label: "t1, t2, t3 in degrees",
            count: 3,
        }],
        tolerance: "any triple within 2° of the target orientation (the angle between the two \
                    rotations)"
            .to_owned(),
        hint: format!(
            "While t2 stays at {}, t1 and t3 only turn about one line. Move t2 first: {read_middle}.",
            lock_values(order)
        ),
        solution: vec![
            format!("{read_middle_cap}: t2 = {}°.", fmt(want[1])),
            format!(
                "With t2 off the lock the three axes are independent again; t1 and t3 follow \
                 from the rest of row {l0} and column {l2}: t1 = {}°, t3 = {}°.",
                fmt(want[0]),
                fmt(want[2])
            ),
            format!("So ({}) reaches the target.", degrees(&want)),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers();
            let off = off_deg(target, euler_quat(order, Frame::Intrinsic, g));
            if off <= 2.0 {
                let same = g
                    .iter()
                    .zip(&want)
                    .all(|(x, y)| wrap_deg(x - y).abs() <= 2.0);
                let other = if same {
                    String::new()
                } else {
                    format!(
                        " (A different triple for the same rotation: ({}) gives it too.)",
                        degrees(&want)
                    )
                };
                return Verdict::right(format!(
                    "You left the lock by changing the middle angle from {start_middle}° to \
                     {}°: with the outer axes apart again, all three directions of turning are \
                     back.{other}",
                    fmt(g[1])
                ));
            }
            if counts_as_locked(&analyze(order, g)) {
                return Verdict::wrong(format!(
                    "Your middle angle is still {}°, at the lock: there t1 and t3 only add (or \
                     subtract), and no change of them reaches the target. Change the middle \
                     angle.",
                    fmt(g[1])
                ));
            }
            if let Some(v) = euler_slip_made(order, target, g, 2.0, &slips, T1_T2_T3) {
                return v;
            }
            Verdict::wrong(format!(
                "Your triple gives an orientation {off:.1}° away from the target: {}.",
                wrong_angles(g, &euler_triples(order, want), 2.0, T1_T2_T3)
            ))
        }),
        ghost: Some(euler_ghost(order, target)),
        summary: format!(
            "order={order} start={},{},{} target={},{},{}",
            start[0], start[1], start[2], want[0], want[1], want[2]
        ),
    }
}

/// Read angles back from a matrix at a lock: any triple of the family is right, since every
/// one of them gives this matrix.
fn angles_at_lock(rng: &mut Rng) -> Exercise {
    let (order, lock) = order_and_lock(rng);
    let made = [rng.pick(&OUTER) as f64, lock, rng.pick(&OUTER) as f64];
    let target = euler_quat(order, Frame::Intrinsic, &made);
    let m = target.to_mat3();
    let an = analyze(order, &made);
    let sum = an.coupled_sum.unwrap_or(true);
    let (op, coupled) = if sum {
        ("t1 + t3", made[0] + made[2])
    } else {
        ("t1 − t3", made[0] - made[2])
    };
    let [l0, l1, l2] = order.axes().map(|a| a.letter());
    let family = if sum {
        "(t1 + s, t2, t3 − s)"
    } else {
        "(t1 + s, t2, t3 + s)"
    };
    Exercise {
        question: format!(
            "This matrix is intrinsic {order}, R_{l0}(t1)·R_{l1}(t2)·R_{l2}(t3), at a gimbal \
             lock. Give angles t1, t2, t3 (degrees) that make it. (Any that make it count.)"
        ),
        given: vec![Given::Matrix3(m)],
        inputs: vec![Input::Numbers {
            label: "t1, t2, t3 in degrees",
            count: 3,
        }],
        tolerance: "the same rotation within 0.5°".to_owned(),
        hint: format!(
            "The middle angle is at a lock value ({}); there only {op} shows in the matrix, so \
             choose t3 = 0 and read t1 from the entries that are left.",
            lock_values(order)
        ),
        solution: vec![
            format!(
                "At the lock the axes of t1 and t3 line up: only {op} matters, and it is {}°.",
                fmt(wrap_deg(coupled))
            ),
            format!(
                "t2 = {}°; with t3 = 0, t1 = {}°. Every {family} gives the same matrix.",
                fmt(lock),
                fmt(wrap_deg(coupled))
            ),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers();
            let yours = euler_quat(order, Frame::Intrinsic, g);
            let off = off_deg(yours, target);
            if off <= 0.5 {
                return Verdict::right(format!(
                    "It makes this matrix. So does every {family}: at the lock only {op} = {}° \
                     shows.",
                    fmt(wrap_deg(coupled))
                ));
            }
            // Off the lock a triple has its own slips; at it, t1 and t3 only count through
            // their sum or difference, so the other slips are the op's, named below.
            let slips = [
                EulerSlip::Radians,
                EulerSlip::Transposed,
                EulerSlip::FixedAxes,
            ];
            if let Some(v) = euler_slip_made(order, target, g, 0.5, &slips, T1_T2_T3) {
                return v;
            }
            if lock_margin(order, g[1]) >= 0.5 {
                return Verdict::wrong(format!(
                    "t2 = {}° is not a lock value of {order} ({}), and the matrix is at a lock.",
                    fmt(g[1]),
                    lock_values(order)
                ));
            }
            let theirs = if sum { g[0] + g[2] } else { g[0] - g[2] };
            if (nearest_lock(order, g[1]) - lock).abs() < 0.5 {
                return Verdict::wrong(format!(
                    "t2 is right, but {op} = {}° in yours and {}° in the matrix: at the lock only \
                     {op} shows.",
                    fmt(wrap_deg(theirs)),
                    fmt(wrap_deg(coupled))
                ));
            }
            Verdict::wrong(format!(
                "A lock, but the other one: t2 = {}° here. Your angles give a rotation {off:.1}° \
                 away.",
                fmt(lock)
            ))
        }),
        ghost: None,
        summary: format!("order={order} angles={},{},{}", made[0], made[1], made[2]),
    }
}
