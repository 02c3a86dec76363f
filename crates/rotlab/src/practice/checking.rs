//! Helpers the kinds check and explain answers with.

use rotmath::{Mat3, Quat};

use super::{Answer, Ghost, Input, Verdict};
use crate::widgets;

/// An angle difference brought into (−180°, 180°].
#[must_use]
pub fn wrap_deg(d: f64) -> f64 {
    let r = (d + 180.0).rem_euclid(360.0) - 180.0;
    if r <= -180.0 {
        r + 360.0
    } else {
        r
    }
}

/// The rotation of three Euler angles in degrees.
#[must_use]
pub fn euler_quat(order: rotmath::EulerOrder, frame: rotmath::Frame, deg: &[f64]) -> Quat<f64> {
    let t = [deg[0], deg[1], deg[2]].map(f64::to_radians);
    rotmath::Euler::new(order, frame, t).to_quat()
}

/// The angle between two rotations, in degrees.
#[must_use]
pub fn off_deg(a: Quat<f64>, b: Quat<f64>) -> f64 {
    a.angle_to(b).to_degrees()
}

/// The figure for an Euler-angle answer: the target, and the intrinsic `order` rotation of the
/// three angles typed (degrees).
#[must_use]
pub fn euler_ghost(order: rotmath::EulerOrder, target: Quat<f64>) -> Ghost {
    Box::new(move |a: &[Answer]| {
        let yours = a
            .first()
            .map(Answer::numbers)
            .filter(|g| g.len() == 3)
            .map(|g| euler_quat(order, rotmath::Frame::Intrinsic, g));
        (target, yours)
    })
}

/// Angles as the page writes them: `30°, −45°, 0°`.
#[must_use]
pub fn degrees(deg: &[f64]) -> String {
    deg.iter()
        .map(|d| format!("{}°", widgets::fmt(*d)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `a` and `b` agree to `tol` entry by entry.
#[must_use]
pub fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// The indices (1-based, for people) of the entries of `a` that differ from `b` by more than
/// `tol`.
#[must_use]
pub fn wrong_entries(a: &[f64], b: &[f64], tol: f64) -> String {
    let bad: Vec<String> = a
        .iter()
        .zip(b)
        .enumerate()
        .filter(|(_, (x, y))| (*x - *y).abs() > tol)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    match bad.len() {
        0 => "none".to_owned(),
        1 => format!("entry {}", bad[0]),
        _ => format!("entries {}", bad.join(", ")),
    }
}

/// Numbers as the lessons print them, three decimals, joined with ", ".
#[must_use]
pub fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| widgets::fmt_fixed(*v, 3))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Numbers as a question gives them, trailing zeros trimmed, joined with ", ": `−1, 0.5, 2`
/// (with the minus sign, as everywhere on the page; `{}` would write `-1`).
#[must_use]
pub fn trimmed_list(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| widgets::fmt(*v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A known mistake: its short name, the answer it gives, and what to tell a learner who made
/// it. A kind lists its mistakes and [`mistake_made`] names the one an answer shows.
pub struct Mistake {
    pub name: &'static str,
    pub answer: Vec<f64>,
    pub message: String,
}

/// The verdict for `given` when it is what one or more of `mistakes` give (`same` says when two
/// answers are the same): the first one's message, and when others give the same answer at
/// this `at` ("θ = 120°"), a sentence naming them, since the answer cannot tell them apart.
#[must_use]
pub fn mistake_made(
    given: &[f64],
    mistakes: &[Mistake],
    same: impl Fn(&[f64], &[f64]) -> bool,
    at: &str,
) -> Option<Verdict> {
    let made: Vec<&Mistake> = mistakes.iter().filter(|m| same(given, &m.answer)).collect();
    let (first, others) = made.split_first()?;
    let others: Vec<&str> = others.iter().map(|m| m.name).collect();
    Some(all_named(&first.message, &others, at))
}

/// A wrong verdict: `message`, then the `others` that give the same answer at `at`.
fn all_named(message: &str, others: &[&str], at: &str) -> Verdict {
    Verdict::wrong(match others {
        [] => message.to_owned(),
        [other] => {
            format!("{message} At {at} {other} gives the same answer, so it may be that instead.")
        }
        [init @ .., last] => format!(
            "{message} At {at} {} and {last} give the same answer, so it may be one of those \
             instead.",
            init.join(", ")
        ),
    })
}

/// A known slip in giving Euler angles for a target orientation. Each is how a learner who made
/// it reads the angles typed, [`EulerSlip::meant`]: an answer shows the slip when, read that
/// way, it reaches the target ([`euler_slip_made`]). The answer a slip gives is then every
/// triple that reaches the target its way, all the triples of one rotation at once.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EulerSlip {
    /// Every turn about the fixed axes: extrinsic for intrinsic.
    FixedAxes,
    /// The first and the last angle swapped.
    OuterSwapped,
    /// Radians typed where degrees are asked.
    Radians,
    /// One angle (0, 1 or 2) with its sign turned round.
    Sign(usize),
    /// A Tait–Bryan middle angle on asin's other branch, 180° − t2, with the outer angles left
    /// as they were (that branch needs them moved by 180° too).
    OtherAsinBranch,
    /// The angles of the matrix's transpose, a row read for a column: the inverse rotation.
    Transposed,
}

/// The three angles as the lessons name them in a verdict.
pub const T1_T2_T3: [&str; 3] = ["t1", "t2", "t3"];

impl EulerSlip {
    /// The slips an answer of angles for intrinsic `order` can show: asin's other branch only
    /// for a Tait–Bryan order (a proper order's middle angle is an acos, whose other branch is
    /// its sign), the transpose only where a matrix is shown.
    #[must_use]
    pub fn for_answer(order: rotmath::EulerOrder, matrix_shown: bool) -> Vec<Self> {
        let mut slips = vec![Self::FixedAxes, Self::OuterSwapped, Self::Radians];
        if matrix_shown {
            slips.push(Self::Transposed);
        }
        slips.extend([Self::Sign(0), Self::Sign(1), Self::Sign(2)]);
        if !order.is_proper() {
            slips.push(Self::OtherAsinBranch);
        }
        slips
    }

    /// The rotation a learner with this slip means by the angles `g` (degrees) of intrinsic
    /// `order`.
    #[must_use]
    pub fn meant(self, order: rotmath::EulerOrder, g: &[f64]) -> Quat<f64> {
        use rotmath::Frame::{Extrinsic, Intrinsic};
        let g = [g[0], g[1], g[2]];
        match self {
            Self::FixedAxes => euler_quat(order, Extrinsic, &g),
            Self::OuterSwapped => euler_quat(order, Intrinsic, &[g[2], g[1], g[0]]),
            Self::Radians => euler_quat(order, Intrinsic, &g.map(f64::to_degrees)),
            Self::Sign(i) => {
                let mut t = g;
                t[i] = -t[i];
                euler_quat(order, Intrinsic, &t)
            }
            Self::OtherAsinBranch => euler_quat(order, Intrinsic, &[g[0], 180.0 - g[1], g[2]]),
            Self::Transposed => euler_quat(order, Intrinsic, &g).conjugate(),
        }
    }

    /// The slip's name, for a sentence that names several (`names`: the three angles').
    fn name(self, names: [&str; 3]) -> String {
        match self {
            Self::FixedAxes => "turning about the fixed axes".to_owned(),
            Self::OuterSwapped => format!("swapping {} and {}", names[0], names[2]),
            Self::Radians => "radians".to_owned(),
            Self::Sign(i) => format!("the sign of {}", names[i]),
            Self::OtherAsinBranch => "asin's other branch".to_owned(),
            Self::Transposed => "reading the transpose".to_owned(),
        }
    }

    /// What to tell a learner whose angles `g` show this slip.
    fn message(self, order: rotmath::EulerOrder, g: &[f64], names: [&str; 3]) -> String {
        let [l0, l1, l2] = order.axes().map(|a| a.letter());
        let [n0, n1, n2] = names;
        match self {
            Self::FixedAxes => format!(
                "Those angles reach the target if every turn is about the fixed axes (extrinsic \
                 {order}, R_{l2}({n2})·R_{l1}({n1})·R_{l0}({n0})): the turns in reverse. Here each \
                 turn is about the already-turned axes, R_{l0}({n0})·R_{l1}({n1})·R_{l2}({n2})."
            ),
            Self::OuterSwapped => format!(
                "The first and the last angle are swapped: {n0}, the first number, turns about \
                 {l0}; {n2}, the last, about {l2}."
            ),
            Self::Radians => format!(
                "Those are the angles in radians ({}); type degrees.",
                degrees(&g.iter().map(|r| r.to_degrees()).collect::<Vec<_>>())
            ),
            Self::Sign(i) => format!(
                "The sign of {} is turned round: the turn about {} goes the other way.",
                names[i],
                [l0, l1, l2][i]
            ),
            Self::OtherAsinBranch => format!(
                "{n1} = {} has the right sine but is asin's other branch: with it, {n0} and {n2} \
                 must move by 180° too. Keep {n1} between −90° and 90°, or move all three.",
                degrees(&g[1..2])
            ),
            Self::Transposed => "Those angles make the matrix's transpose, the inverse \
                                 rotation: a row read for a column."
                .to_owned(),
        }
    }
}

/// The verdict for Euler angles `g` (intrinsic `order`, degrees, `names` the three angles')
/// that miss `target` when one or more of `slips` would read them as the target, to `tol_deg`:
/// the first slip's message, and every other slip that explains the same answer named too.
#[must_use]
pub fn euler_slip_made(
    order: rotmath::EulerOrder,
    target: Quat<f64>,
    g: &[f64],
    tol_deg: f64,
    slips: &[EulerSlip],
    names: [&str; 3],
) -> Option<Verdict> {
    let made: Vec<EulerSlip> = slips
        .iter()
        .copied()
        .filter(|s| off_deg(target, s.meant(order, g)) <= tol_deg)
        .collect();
    let (first, others) = made.split_first()?;
    let others: Vec<String> = others.iter().map(|s| s.name(names)).collect();
    let others: Vec<&str> = others.iter().map(String::as_str).collect();
    Some(all_named(
        &first.message(order, g, names),
        &others,
        "this target",
    ))
}

/// Which of the angles `g` (degrees) are off the nearest of the `right` triples, by more than
/// `tol`, whole turns aside: "pitch is off; yaw and roll are right", "all three are off".
#[must_use]
pub fn wrong_angles(g: &[f64], right: &[[f64; 3]], tol: f64, names: [&str; 3]) -> String {
    let off =
        |r: &[f64; 3]| -> Vec<bool> { (0..3).map(|i| wrap_deg(g[i] - r[i]).abs() > tol).collect() };
    let Some(bad) = right
        .iter()
        .map(off)
        .min_by_key(|b| b.iter().filter(|x| **x).count())
    else {
        return String::new();
    };
    let pick = |wrong: bool| -> Vec<&str> {
        (0..3)
            .filter(|&i| bad[i] == wrong)
            .map(|i| names[i])
            .collect()
    };
    let (wrong, fine) = (pick(true), pick(false));
    let and = |v: &[&str]| match v {
        [a] => (*a).to_owned(),
        [a, b] => format!("{a} and {b}"),
        _ => v.join(", "),
    };
    match (wrong.len(), fine.len()) {
        (0, _) => "each angle is close, yet together they miss".to_owned(),
        (_, 0) => "all three angles are off".to_owned(),
        (1, _) => format!("{} is off; {} are right", and(&wrong), and(&fine)),
        _ => format!("{} are off; {} is right", and(&wrong), and(&fine)),
    }
}

/// The two triples of intrinsic `order` for the rotation of `t` (degrees) off the lock: `t`
/// and (t1 + 180°, 180° − t2, t3 + 180°), or (t1 + 180°, −t2, t3 + 180°) for a proper order.
#[must_use]
pub fn euler_triples(order: rotmath::EulerOrder, t: [f64; 3]) -> [[f64; 3]; 2] {
    let middle = if order.is_proper() {
        -t[1]
    } else {
        180.0 - t[1]
    };
    [t, [t[0] + 180.0, middle, t[2] + 180.0]]
}

/// The three inputs of a 3×3 matrix typed row by row.
#[must_use]
pub fn matrix_inputs() -> Vec<Input> {
    ["row 1", "row 2", "row 3"]
        .into_iter()
        .map(|label| Input::Numbers { label, count: 3 })
        .collect()
}

/// A matrix typed in [`matrix_inputs`], row by row: nine numbers.
#[must_use]
pub fn typed_matrix(ans: &[Answer]) -> Vec<f64> {
    ans.iter()
        .take(3)
        .flat_map(|a| a.numbers().to_vec())
        .collect()
}

/// `m`'s nine entries, row by row, as [`typed_matrix`] reads an answer.
#[must_use]
pub fn row_major(m: &Mat3<f64>) -> Vec<f64> {
    (0..3)
        .flat_map(|r| (0..3).map(move |c| m.get(r, c)))
        .collect()
}

/// Which entries of the typed matrix `typed` differ from `want` (both row by row) by more than
/// `tol`: "row 2, column 3", or "rows 1 and 2" style when whole rows are wrong.
#[must_use]
pub fn wrong_cells(typed: &[f64], want: &[f64], tol: f64) -> String {
    let bad: Vec<(usize, usize)> = (0..9)
        .filter(|&i| (typed[i] - want[i]).abs() > tol)
        .map(|i| (i / 3 + 1, i % 3 + 1))
        .collect();
    match bad.as_slice() {
        [] => "none".to_owned(),
        [(r, c)] => format!("the entry in row {r}, column {c}"),
        _ => format!(
            "the entries at {}",
            bad.iter()
                .map(|(r, c)| format!("({r}, {c})"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}
