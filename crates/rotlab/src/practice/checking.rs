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

/// The known mistake of typing radians where degrees are asked: `Some` when the angles `g`,
/// read as radians, give `target` within `tol_deg` (intrinsic `order`).
#[must_use]
pub fn radians_typed(
    order: rotmath::EulerOrder,
    target: Quat<f64>,
    g: &[f64],
    tol_deg: f64,
) -> Option<Verdict> {
    let as_deg: Vec<f64> = g.iter().map(|r| r.to_degrees()).collect();
    (off_deg(
        target,
        euler_quat(order, rotmath::Frame::Intrinsic, &as_deg),
    ) <= tol_deg)
        .then(|| {
            Verdict::wrong(format!(
                "Those are the angles in radians ({}); type degrees.",
                degrees(&as_deg)
            ))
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
    let mut made = mistakes.iter().filter(|m| same(given, &m.answer));
    let first = made.next()?;
    let others: Vec<&str> = made.map(|m| m.name).collect();
    Some(Verdict::wrong(match others.as_slice() {
        [] => first.message.clone(),
        [other] => format!(
            "{} At {at} {other} gives the same answer, so it may be that instead.",
            first.message
        ),
        [init @ .., last] => format!(
            "{} At {at} {} and {last} give the same answer, so it may be one of those instead.",
            first.message,
            init.join(", ")
        ),
    }))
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
