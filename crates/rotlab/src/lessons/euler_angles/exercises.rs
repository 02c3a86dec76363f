//! Practice for §2.3, Euler angles: match a target orientation with yaw, roll and pitch (the
//! lesson's intrinsic ZYX, essay axes: z up, y the nose, x the right wing), read the angles of
//! a matrix in a given order, and tell two orders of the same three turns apart.

use crate::practice::*;
use crate::widgets::fmt;
use rotmath::{Euler, EulerOrder, Frame, Mat3};

pub const KINDS: &[Kind] = &[
    Kind {
        name: "match the ghost",
        generate: match_ghost,
    },
    Kind {
        name: "matrix to angles",
        generate: matrix_to_angles,
    },
    Kind {
        name: "which order is which?",
        generate: which_order,
    },
];

/// Three angles drawn from `lists` (one each, in order), drawn again until reading them on
/// moving and on fixed axes gives rotations more than 5° apart.
fn frames_differ(rng: &mut Rng, order: EulerOrder, lists: [&[i64]; 3]) -> [f64; 3] {
    loop {
        let t = lists.map(|l| rng.pick(l) as f64);
        let fixed = euler_quat(order, Frame::Extrinsic, &t);
        if off_deg(euler_quat(order, Frame::Intrinsic, &t), fixed) > 5.0 {
            return t;
        }
    }
}

/// Outer angles (yaw and the like): whole-turn-friendly values.
const OUTER: [i64; 13] = [0, 30, 45, 60, 90, 120, 150, 180, -30, -45, -60, -90, -120];
/// Middle angles, kept away from the lock at ±90°.
const MIDDLE: [i64; 6] = [-60, -45, -30, 30, 45, 60];
/// Small turns (pitch in the first kind).
const SMALL: [i64; 7] = [-60, -45, -30, 0, 30, 45, 60];

fn matrix(order: EulerOrder, frame: Frame, deg: &[f64]) -> Mat3<f64> {
    let t = [deg[0], deg[1], deg[2]].map(f64::to_radians);
    Euler::new(order, frame, t).to_mat3()
}

/// The angles of the first kind, named as the aircraft turns.
const YAW_ROLL_PITCH: [&str; 3] = ["yaw", "roll", "pitch"];

/// The same three angles, each to `tol` degrees (whole turns aside).
fn same_triple(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| wrap_deg(x - y).abs() <= tol)
}

/// The field's label for the angles of `order` (a label must be `'static`).
fn angles_label(order: EulerOrder) -> &'static str {
    match order.to_string().as_str() {
        "ZYX" => "angles about Z, Y, X (degrees)",
        "XYZ" => "angles about X, Y, Z (degrees)",
        "YXZ" => "angles about Y, X, Z (degrees)",
        "ZXY" => "angles about Z, X, Y (degrees)",
        _ => "the three angles (degrees)",
    }
}

fn match_ghost(rng: &mut Rng) -> Exercise {
    let order = EulerOrder::ZYX;
    // yaw about z, roll about y (the nose), pitch about x (the wing): ZYX's letter order.
    // Two turns at least, so that the order and the frame matter.
    let want = frames_differ(rng, order, [&OUTER, &SMALL, &SMALL]);
    let target = euler_quat(order, Frame::Intrinsic, &want);
    let m = target.to_mat3();
    let (nose, wing) = (m.col(1).to_array(), m.col(0).to_array());
    // No matrix is shown: the transpose is no slip here.
    let slips = EulerSlip::for_answer(order, false);
    Exercise {
        question: "The figure's left frame is the target: the aircraft after yaw (about z, up), \
                   then roll (about its own y, the nose), then pitch (about its own x, the wing): \
                   intrinsic ZYX, R = Rz(yaw)·Ry(roll)·Rx(pitch). Type angles until your frame, on \
                   the right, matches it."
            .to_owned(),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "yaw (Z), roll (Y), pitch (X), degrees",
            count: 3,
        }],
        tolerance: "within 2° of the target orientation (the angle between the two rotations)"
            .to_owned(),
        hint: format!(
            "The target's nose (its y axis) points along ({}) and its right wing (x axis) along \
             ({}). Yaw sets where the nose heads round z; roll and pitch then tilt it.",
            list(&nose),
            list(&wing)
        ),
        solution: vec![
            format!(
                "The target was made from yaw, roll, pitch = {}.",
                degrees(&want)
            ),
            format!(
                "R = Rz({0}°)·Ry({1}°)·Rx({2}°): first the yaw about z, then the roll about the \
                 turned nose, then the pitch about the twice-turned wing.",
                fmt(want[0]),
                fmt(want[1]),
                fmt(want[2])
            ),
            "Any other triple that gives the same R is right too, e.g. yaw + 180°, 180° − roll, \
             pitch + 180°."
                .to_owned(),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers();
            let off = off_deg(target, euler_quat(order, Frame::Intrinsic, g));
            if off <= 2.0 {
                if same_triple(g, &want, 2.0) {
                    return Verdict::right(format!(
                        "Yaw, roll, pitch = {}: {off:.1}° from the target.",
                        degrees(&want)
                    ));
                }
                return Verdict::right(format!(
                    "Right — a different triple for the same rotation: {} gives it, and so does \
                     {} (the one it was made from).",
                    degrees(g),
                    degrees(&want)
                ));
            }
            if let Some(v) = euler_slip_made(order, target, g, 2.0, &slips, YAW_ROLL_PITCH) {
                return v;
            }
            Verdict::wrong(format!(
                "Your angles give an orientation {off:.1}° away from the target: {}.",
                wrong_angles(g, &euler_triples(order, want), 2.0, YAW_ROLL_PITCH)
            ))
        }),
        ghost: Some(euler_ghost(order, target)),
        summary: format!("order=ZYX angles={},{},{}", want[0], want[1], want[2]),
    }
}

fn matrix_to_angles(rng: &mut Rng) -> Exercise {
    let order = rng.pick(&[
        EulerOrder::ZYX,
        EulerOrder::XYZ,
        EulerOrder::YXZ,
        EulerOrder::ZXY,
    ]);
    // The extrinsic reading must give another rotation, or it is no mistake.
    let want = frames_differ(rng, order, [&OUTER, &MIDDLE, &OUTER]);
    let m = matrix(order, Frame::Intrinsic, &want);
    let target = euler_quat(order, Frame::Intrinsic, &want);
    let [a0, a1, a2] = order.axes();
    let (i, k) = (a0.index(), a2.index());
    // Even orders (XYZ, YZX, ZXY) have +sin t2 at row a0, column a2; odd ones −sin t2.
    let even = a1.index() == (i + 1) % 3;
    let sign = if even { "" } else { "−" };
    let (l0, l1, l2) = (a0.letter(), a1.letter(), a2.letter());
    let slips = EulerSlip::for_answer(order, true);
    Exercise {
        question: format!(
            "This matrix is intrinsic {order}: R_{l0}(t1)·R_{l1}(t2)·R_{l2}(t3). Find t1, t2, t3 \
             in degrees."
        ),
        given: vec![Given::Matrix3(m)],
        inputs: vec![Input::Numbers {
            label: angles_label(order),
            count: 3,
        }],
        tolerance: "any three angles whose rotation is within 0.5° of the matrix's".to_owned(),
        hint: format!(
            "R_{l0} leaves its own row alone, so row {l0} of M is row {l0} of R_{l1}(t2)·R_{l2}(t3): \
             its {l2} entry is {sign}sin t2."
        ),
        solution: vec![
            format!(
                "Row {l0}, column {l2} of M is {sign}sin t2 = {}: t2 = {}°.",
                list(&[m.get(i, k)]),
                fmt(want[1])
            ),
            format!(
                "The other two entries of row {l0} are cos t2 times the cosine and the sine of \
                 t3 (up to sign): t3 = {}°.",
                fmt(want[2])
            ),
            format!(
                "The other two entries of column {l2} give t1 the same way: t1 = {}°.",
                fmt(want[0])
            ),
            format!(
                "Check: R_{l0}({})·R_{l1}({})·R_{l2}({}) multiplies back to M. (Extrinsic {order} \
                 would be R_{l2}·R_{l1}·R_{l0}, another matrix.)",
                fmt(want[0]),
                fmt(want[1]),
                fmt(want[2])
            ),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers();
            let off = off_deg(target, euler_quat(order, Frame::Intrinsic, g));
            if off <= 0.5 {
                if same_triple(g, &want, 0.5) {
                    return Verdict::right(format!("t1, t2, t3 = {}.", degrees(&want)));
                }
                return Verdict::right(format!(
                    "Right — a different triple for the same rotation: {} gives M, and so does \
                     {}.",
                    degrees(g),
                    degrees(&want)
                ));
            }
            if let Some(v) = euler_slip_made(order, target, g, 0.5, &slips, T1_T2_T3) {
                return v;
            }
            Verdict::wrong(format!(
                "Your angles give a rotation {off:.1}° away from M: {}.",
                wrong_angles(g, &euler_triples(order, want), 0.5, T1_T2_T3)
            ))
        }),
        ghost: Some(euler_ghost(order, target)),
        summary: format!(
            "order={order} angles={},{},{}",
            want[0], want[1], want[2]
        ),
    }
}

/// A matrix as three lines of the math font, `[ 0.500  −0.866   0.000 ]`.
fn rows(m: &Mat3<f64>) -> Vec<Given> {
    (0..3)
        .map(|r| {
            let cells: Vec<String> = (0..3)
                .map(|c| format!("{:>6}", crate::widgets::fmt_fixed(m.get(r, c), 3)))
                .collect();
            Given::Math(format!("[{} ]", cells.join(" ")))
        })
        .collect()
}

fn which_order(rng: &mut Rng) -> Exercise {
    let per_axis = [30i64, 45, 60, 90, -30, -45, -60, -90];
    // Angles about z, y and x; the same turns in ZYX and in XYZ.
    let (az, ay, ax, zyx, xyz) = loop {
        let (az, ay, ax) = (
            rng.pick(&per_axis) as f64,
            rng.pick(&per_axis) as f64,
            rng.pick(&per_axis) as f64,
        );
        let zyx = matrix(EulerOrder::ZYX, Frame::Intrinsic, &[az, ay, ax]);
        let xyz = matrix(EulerOrder::XYZ, Frame::Intrinsic, &[ax, ay, az]);
        // The third rows must tell them apart (the solution reads them).
        let apart = (0..3).any(|c| (zyx.get(2, c) - xyz.get(2, c)).abs() > 0.05);
        if apart {
            break (az, ay, ax, zyx, xyz);
        }
    };
    let (z, y, x) = (fmt(az), fmt(ay), fmt(ax));
    let a_is_zyx = rng.below(2) == 0;
    let (ma, mb) = if a_is_zyx { (zyx, xyz) } else { (xyz, zyx) };
    let right = usize::from(!a_is_zyx);
    let zyx_name = if a_is_zyx { "A" } else { "B" };
    let row3 = [zyx.get(2, 0), zyx.get(2, 1), zyx.get(2, 2)];
    let row1 = [xyz.get(0, 0), xyz.get(0, 1), xyz.get(0, 2)];
    let angles = format!("z by {z}°, y by {y}°, x by {x}°");
    let answer = if a_is_zyx {
        "A is ZYX, B is XYZ"
    } else {
        "A is XYZ, B is ZYX"
    };
    let why_row3 = format!(
        "Rz's third row is (0, 0, 1), so ZYX = Rz·(Ry·Rx) has the third row of Ry({y}°)·Rx({x}°): \
         (−sin y, cos y sin x, cos y cos x) = ({}). That is {zyx_name}'s third row.",
        list(&row3)
    );
    let why_row3_check = why_row3.clone();
    Exercise {
        question: format!(
            "The same three turns, {angles}, applied in two orders (intrinsic): ZYX is \
             Rz·Ry·Rx and XYZ is Rx·Ry·Rz. Which matrix is which?"
        ),
        // Two matrices as rows of the math font: two Given::Matrix3 in one exercise would be
        // two matrices with one id.
        given: std::iter::once(Given::Math("A =".to_owned()))
            .chain(rows(&ma))
            .chain(std::iter::once(Given::Math("B =".to_owned())))
            .chain(rows(&mb))
            .collect(),
        inputs: vec![Input::Choice {
            label: "answer",
            options: vec![
                "A is ZYX, B is XYZ".to_owned(),
                "A is XYZ, B is ZYX".to_owned(),
            ],
        }],
        tolerance: "exactly one is right".to_owned(),
        hint: "You need not multiply everything: a matrix on the left leaves alone the row of \
               its own axis. Find one row of ZYX and compare."
            .to_owned(),
        solution: vec![
            format!("ZYX = Rz({z}°)·Ry({y}°)·Rx({x}°); XYZ = Rx({x}°)·Ry({y}°)·Rz({z}°)."),
            why_row3,
            format!(
                "Likewise Rx's first row is (1, 0, 0), so XYZ's first row is that of \
                 Ry({y}°)·Rz({z}°): (cos y cos z, −cos y sin z, sin y) = ({}).",
                list(&row1)
            ),
            format!("So {answer}."),
        ],
        check: Box::new(move |a: &[Answer]| {
            if a[0].choice() == Some(right) {
                Verdict::right(format!(
                    "{answer}: the order of the turns changes the result."
                ))
            } else {
                Verdict::wrong(format!("Swapped. {why_row3_check}"))
            }
        }),
        ghost: None,
        summary: format!(
            "a={} b={} z={az} y={ay} x={ax}",
            if a_is_zyx { "ZYX" } else { "XYZ" },
            if a_is_zyx { "XYZ" } else { "ZYX" }
        ),
    }
}
