//! The practice kinds of §2.2 (basis-3d), §2.3 (euler-angles) and §2.4 (gimbal-lock), checked
//! against glam: for every kind and exercises 0..200, the answer worked out here with glam alone
//! (from the parameters in the exercise's summary, or from the matrix it shows) is counted
//! right, a known mistake is refused with its own reason, and the same exercise comes out the
//! same every time.
//!
//! glam's Euler names, proved in `glam_euler_names_mean_these_products` below (and in
//! rotmath's tests/glam_agreement.rs): `EulerRot::ABC` with (a, b, c) is R_A(a)·R_B(b)·R_C(c),
//! rotmath's intrinsic ABC; `EulerRot::ABCEx` is R_C(c)·R_B(b)·R_A(a), rotmath's extrinsic ABC.

use std::collections::HashMap;

use crate::common::{between, given_matrix, kinds, parse_shown, printed_rows};
use egui_kittest::kittest::Queryable;
use glam::{DMat3, DQuat, DVec3, EulerRot};
use rotlab::practice::{Answer, Exercise, NICE_FIRST};

const NUMBERS: u64 = 200;

// ---------------------------------------------------------------------------------------------
// Reading an exercise

/// `key=value` pairs of a summary.
fn params(ex: &Exercise) -> HashMap<String, String> {
    ex.summary
        .split_whitespace()
        .filter_map(|p| p.split_once('='))
        .map(|(k, v)| (k.to_owned(), v.to_owned()))
        .collect()
}

fn num(p: &HashMap<String, String>, key: &str) -> f64 {
    p[key]
        .parse()
        .unwrap_or_else(|_| panic!("{key}={} is a number", p[key]))
}

fn nums(p: &HashMap<String, String>, key: &str) -> Vec<f64> {
    p[key]
        .split(',')
        .map(|s| s.parse().expect("a number"))
        .collect()
}

/// The `n`-th matrix the exercise prints as three `[ a b c ]` lines of math, as glam (to the
/// three decimals printed).
pub(crate) fn printed_matrix(ex: &Exercise, n: usize) -> DMat3 {
    let r = printed_rows(ex, n);
    DMat3::from_cols_array_2d(&[
        [r[0][0], r[1][0], r[2][0]],
        [r[0][1], r[1][1], r[2][1]],
        [r[0][2], r[1][2], r[2][2]],
    ])
}

fn check(ex: &Exercise, answers: &[Answer]) -> (bool, String) {
    let v = (ex.check)(answers);
    (v.correct, v.message)
}

fn numbers(v: &[f64]) -> Answer {
    Answer::Numbers(v.to_vec())
}

/// Asserts the answer is right.
fn assert_right(ex: &Exercise, answers: &[Answer]) -> String {
    let (ok, msg) = check(ex, answers);
    assert!(
        ok,
        "[{}] {answers:?} should be right, got: {msg}",
        ex.summary
    );
    msg
}

/// Asserts the answer is refused with a message containing `phrase`.
fn assert_refused(ex: &Exercise, answers: &[Answer], phrase: &str) -> String {
    let (ok, msg) = check(ex, answers);
    assert!(
        !ok,
        "[{}] {answers:?} should be refused, got right: {msg}",
        ex.summary
    );
    assert!(
        msg.contains(phrase),
        "[{}] {answers:?}: the message should say \"{phrase}\": {msg}",
        ex.summary
    );
    msg
}

// ---------------------------------------------------------------------------------------------
// glam, on its own

pub(crate) fn unit(letter: char) -> DVec3 {
    match letter {
        'x' | 'X' => DVec3::X,
        'y' | 'Y' => DVec3::Y,
        _ => DVec3::Z,
    }
}

pub(crate) fn glam_rot_axis(letter: char, deg: f64) -> DMat3 {
    let t = deg.to_radians();
    match letter {
        'x' | 'X' => DMat3::from_rotation_x(t),
        'y' | 'Y' => DMat3::from_rotation_y(t),
        _ => DMat3::from_rotation_z(t),
    }
}

/// glam's name for an order, intrinsic or extrinsic.
fn euler_rot(order: &str, intrinsic: bool) -> EulerRot {
    use EulerRot::*;
    match (order, intrinsic) {
        ("XYZ", true) => XYZ,
        ("XZY", true) => XZY,
        ("YXZ", true) => YXZ,
        ("YZX", true) => YZX,
        ("ZXY", true) => ZXY,
        ("ZYX", true) => ZYX,
        ("XYX", true) => XYX,
        ("XZX", true) => XZX,
        ("YXY", true) => YXY,
        ("YZY", true) => YZY,
        ("ZXZ", true) => ZXZ,
        ("ZYZ", true) => ZYZ,
        ("XYZ", false) => XYZEx,
        ("XZY", false) => XZYEx,
        ("YXZ", false) => YXZEx,
        ("YZX", false) => YZXEx,
        ("ZXY", false) => ZXYEx,
        ("ZYX", false) => ZYXEx,
        ("XYX", false) => XYXEx,
        ("XZX", false) => XZXEx,
        ("YXY", false) => YXYEx,
        ("YZY", false) => YZYEx,
        ("ZXZ", false) => ZXZEx,
        ("ZYZ", false) => ZYZEx,
        _ => panic!("no order {order}"),
    }
}

pub(crate) fn glam_quat(order: &str, intrinsic: bool, deg: &[f64]) -> DQuat {
    let [a, b, c] = [deg[0], deg[1], deg[2]].map(f64::to_radians);
    DQuat::from_euler(euler_rot(order, intrinsic), a, b, c)
}

/// The angles (degrees) glam reads from `q` for an order.
pub(crate) fn glam_angles(q: DQuat, order: &str, intrinsic: bool) -> [f64; 3] {
    let (a, b, c) = q.to_euler(euler_rot(order, intrinsic));
    [a, b, c].map(f64::to_degrees)
}

/// The angle between two rotations in degrees: that of a^-1 b, by atan2 (acos loses the
/// small angles).
pub(crate) fn off_deg(a: DQuat, b: DQuat) -> f64 {
    let r = a.conjugate() * b;
    (2.0 * r.xyz().length().atan2(r.w.abs())).to_degrees()
}

#[test]
fn glam_euler_names_mean_these_products() {
    let (a, b, c) = (37.0, -21.0, 113.0);
    for order in ["ZYX", "XYZ", "YXZ", "ZXY", "ZXZ", "ZYZ", "XYX", "YZY"] {
        let l: Vec<char> = order.chars().collect();
        let intrinsic = glam_rot_axis(l[0], a) * glam_rot_axis(l[1], b) * glam_rot_axis(l[2], c);
        let extrinsic = glam_rot_axis(l[2], c) * glam_rot_axis(l[1], b) * glam_rot_axis(l[0], a);
        let [ra, rb, rc] = [a, b, c].map(f64::to_radians);
        assert!(
            DMat3::from_euler(euler_rot(order, true), ra, rb, rc).abs_diff_eq(intrinsic, 1e-14),
            "{order}"
        );
        assert!(
            DMat3::from_euler(euler_rot(order, false), ra, rb, rc).abs_diff_eq(extrinsic, 1e-14),
            "{order} extrinsic"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Every kind: determinism and variety

#[test]
fn the_same_exercise_every_time() {
    for lesson in ["basis-3d", "euler-angles", "gimbal-lock"] {
        let ks = kinds(lesson);
        assert!(ks.len() >= 3, "{lesson} has at least three kinds");
        for (i, kind) in ks.iter().enumerate() {
            let mut seen = std::collections::BTreeSet::new();
            for n in 0..NUMBERS {
                let a = kind.exercise(lesson, i, n);
                let b = kind.exercise(lesson, i, n);
                assert_eq!(a.summary, b.summary, "{lesson} kind {i} number {n}");
                assert_eq!(a.question, b.question, "{lesson} kind {i} number {n}");
                assert_eq!(a.solution, b.solution, "{lesson} kind {i} number {n}");
                assert!(!a.tolerance.is_empty() && !a.hint.is_empty());
                assert!(!a.solution.is_empty());
                seen.insert(a.summary);
            }
            assert!(
                seen.len() >= 8,
                "{lesson} kind {i}: only {} different exercises in {NUMBERS}",
                seen.len()
            );
        }
    }
}

/// Exercises `0..NUMBERS` of kind `index` of `lesson`.
fn each(lesson: &str, index: usize) -> impl Iterator<Item = Exercise> + '_ {
    let kind = &kinds(lesson)[index];
    (0..NUMBERS).map(move |n| kind.exercise(lesson, index, n))
}

// ---------------------------------------------------------------------------------------------
// §2.2 basis vectors

#[test]
fn basis_missing_column() {
    for ex in each("basis-3d", 0) {
        let p = params(&ex);
        let axis = p["axis"].chars().next().unwrap();
        let (theta, col) = (num(&p, "theta"), num(&p, "col") as usize - 1);
        let m = glam_rot_axis(axis, theta);
        let want = m.col(col).to_array();
        assert_right(&ex, &[numbers(&want)]);
        // The row for the column: R^T's column, i.e. R(−θ)'s.
        let row = m.row(col).to_array();
        assert_refused(&ex, &[numbers(&row)], "row");
        let back = glam_rot_axis(axis, -theta).col(col).to_array();
        assert_refused(&ex, &[numbers(&back)], "sign of sin");
        // Off by a little, anywhere: the entry is named.
        let mut near = want;
        near[(col + 1) % 3] += 0.1;
        assert_refused(&ex, &[numbers(&near)], "Wrong entry");
    }
}

#[test]
fn basis_send_vector() {
    for ex in each("basis-3d", 1) {
        let p = params(&ex);
        let axis = p["axis"].chars().next().unwrap();
        let theta = num(&p, "theta");
        let v = DVec3::from_slice(&nums(&p, "v"));
        let m = glam_rot_axis(axis, theta);
        assert!(
            given_matrix(&ex, 0).abs_diff_eq(m, 1e-12),
            "[{}] shows R_{axis}({theta})",
            ex.summary
        );
        let want = (m * v).to_array();
        assert_right(&ex, &[numbers(&want)]);
        assert_refused(&ex, &[numbers(&(m.transpose() * v).to_array())], "M^T v");
        // The same numbers in other places (when that is neither M v nor M^T v).
        let back = (m.transpose() * v).to_array();
        let close = |a: &[f64; 3], b: &[f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 0.01);
        for perm in [[1, 0, 2], [0, 2, 1], [2, 1, 0], [1, 2, 0], [2, 0, 1]] {
            let g = perm.map(|i| want[i]);
            if !close(&g, &want) && !close(&g, &back) && !close(&g, &v.to_array()) {
                assert_refused(&ex, &[numbers(&g)], "wrong places");
                break;
            }
        }
    }
}

#[test]
fn basis_axis_and_angle() {
    for ex in each("basis-3d", 2) {
        let p = params(&ex);
        // Read the axis and the angle from the matrix shown, with glam.
        let m = given_matrix(&ex, 0);
        let (axis, angle) = DQuat::from_mat3(&m).to_axis_angle();
        let (i, sign) = (0..3)
            .map(|i| (i, axis[i]))
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .unwrap();
        let deg = angle.to_degrees() * sign.signum();
        assert_eq!(
            ["x", "y", "z"][i],
            p["axis"],
            "[{}] glam reads the axis",
            ex.summary
        );
        let msg = assert_right(&ex, &[Answer::Choice(i), numbers(&[deg])]);
        assert!(msg.contains("R_"), "{msg}");
        // Whole turns do not matter.
        assert_right(&ex, &[Answer::Choice(i), numbers(&[deg + 360.0])]);
        assert_refused(&ex, &[Answer::Choice(i), numbers(&[-deg])], "transposed");
        assert_refused(
            &ex,
            &[Answer::Choice(i), numbers(&[deg.to_radians()])],
            "radians",
        );
        assert_refused(
            &ex,
            &[Answer::Choice((i + 1) % 3), numbers(&[deg])],
            "leaves alone",
        );
        // The figure: the target is the matrix's rotation; yours follows the answer.
        let ghost = ex.ghost.as_ref().expect("an orientation kind has a figure");
        let (target, yours) = ghost(&[Answer::Choice(i), numbers(&[deg])]);
        let target = DQuat::from(target);
        assert!(off_deg(target, DQuat::from_mat3(&m)) < 1e-6);
        assert!(yours.is_some());
        assert!(ghost(&[]).1.is_none());
    }
}

// ---------------------------------------------------------------------------------------------
// The slips of an Euler-angle answer, modelled here with glam alone

/// The known slips in giving Euler angles: the fixed axes for the turned ones, the outer angles
/// swapped, radians, one angle's sign (0, 1, 2), asin's other branch (180° − t2, the outer
/// angles left), the transpose's angles.
#[derive(Clone, Copy, Debug)]
enum Slip {
    FixedAxes,
    Swapped,
    Radians,
    Sign(usize),
    OtherBranch,
    Transposed,
}

const TAIT_BRYAN_SLIPS: [Slip; 7] = [
    Slip::FixedAxes,
    Slip::Swapped,
    Slip::Radians,
    Slip::Sign(0),
    Slip::Sign(1),
    Slip::Sign(2),
    Slip::OtherBranch,
];

impl Slip {
    /// What a learner with this slip means by the angles `g` of intrinsic `order`.
    fn reading(self, order: &str, g: [f64; 3]) -> DQuat {
        match self {
            Slip::FixedAxes => glam_quat(order, false, &g),
            Slip::Swapped => glam_quat(order, true, &[g[2], g[1], g[0]]),
            Slip::Radians => glam_quat(order, true, &g.map(f64::to_degrees)),
            Slip::Sign(i) => {
                let mut t = g;
                t[i] = -t[i];
                glam_quat(order, true, &t)
            }
            Slip::OtherBranch => glam_quat(order, true, &[g[0], 180.0 - g[1], g[2]]),
            Slip::Transposed => glam_quat(order, true, &g).conjugate(),
        }
    }

    /// The triple such a learner types for the rotation `q`: glam's angles, slipped by hand.
    fn answer(self, order: &str, q: DQuat) -> [f64; 3] {
        let r = glam_angles(q, order, true);
        match self {
            Slip::FixedAxes => glam_angles(q, order, false),
            Slip::Swapped => [r[2], r[1], r[0]],
            Slip::Radians => r.map(f64::to_radians),
            Slip::Sign(i) => {
                let mut t = r;
                t[i] = -t[i];
                t
            }
            Slip::OtherBranch => [r[0], 180.0 - r[1], r[2]],
            Slip::Transposed => glam_angles(q.conjugate(), order, true),
        }
    }

    /// A phrase the verdict has when it names this slip (`names`: the three angles').
    fn phrase(self, names: [&str; 3]) -> String {
        match self {
            Slip::FixedAxes => "fixed axes".to_owned(),
            Slip::Swapped => "swap".to_owned(),
            Slip::Radians => "radians".to_owned(),
            Slip::Sign(i) => format!("sign of {}", names[i]),
            Slip::OtherBranch => "other branch".to_owned(),
            Slip::Transposed => "transpose".to_owned(),
        }
    }
}

/// For each of the kind's `slips`: the answer it gives for the target `q` is refused, and the
/// verdict names exactly the slips under which that answer reaches `q` within `tol` degrees
/// (each is named; none other; "may be" only when there are two or more). Returns how many
/// slips gave a wrong answer (an answer one slip gives may be right, as a sign of 0°).
fn assert_slips_named(
    ex: &Exercise,
    order: &str,
    q: DQuat,
    tol: f64,
    slips: &[Slip],
    names: [&str; 3],
) -> usize {
    let mut wrong = 0;
    for slip in slips {
        let g = slip.answer(order, q);
        if off_deg(glam_quat(order, true, &g), q) <= tol {
            continue;
        }
        wrong += 1;
        let (ok, msg) = check(ex, &[numbers(&g)]);
        assert!(!ok, "[{}] {slip:?} {g:?} accepted: {msg}", ex.summary);
        let lower = msg.to_lowercase();
        let mut named = 0;
        for other in slips {
            let explains = off_deg(other.reading(order, g), q) <= tol;
            let says = lower.contains(&other.phrase(names));
            assert_eq!(
                explains, says,
                "[{}] {slip:?} {g:?}: {other:?} explains it: {explains}, named: {says}: {msg}",
                ex.summary
            );
            named += usize::from(explains);
        }
        assert_eq!(
            named > 1,
            msg.contains("may be"),
            "[{}] {slip:?}: {named} slips explain {g:?}: {msg}",
            ex.summary
        );
    }
    wrong
}

// ---------------------------------------------------------------------------------------------
// §2.3 Euler angles

#[test]
fn euler_match_the_ghost() {
    let mut extrinsic_seen = 0;
    let mut slips_wrong = 0;
    for ex in each("euler-angles", 0) {
        let p = params(&ex);
        assert_eq!(p["order"], "ZYX");
        let t = nums(&p, "angles");
        let q = glam_quat("ZYX", true, &t);
        // glam's own reading of the target: Rz(yaw)·Ry(roll)·Rx(pitch).
        let mine = glam_angles(q, "ZYX", true);
        assert_right(&ex, &[numbers(&mine)]);
        // Another triple for the same rotation.
        let other = [mine[0] + 180.0, 180.0 - mine[1], mine[2] + 180.0];
        assert!(off_deg(glam_quat("ZYX", true, &other), q) < 1e-6);
        let msg = assert_right(&ex, &[numbers(&other)]);
        assert!(msg.contains("different triple"), "{msg}");
        // 1.5° off is still right; 3° off is not.
        let mut near = mine;
        near[0] += 1.5;
        assert_right(&ex, &[numbers(&near)]);
        near[0] += 1.5;
        assert_refused(&ex, &[numbers(&near)], "away from the target");
        let msg = check(&ex, &[numbers(&near)]).1;
        assert!(
            msg.contains("yaw is off; roll and pitch are right"),
            "{msg}"
        );
        // Radians typed for degrees.
        assert_refused(&ex, &[numbers(&mine.map(f64::to_radians))], "radians");
        // Angles that work about the fixed axes.
        let fixed = glam_angles(q, "ZYX", false);
        if off_deg(glam_quat("ZYX", true, &fixed), q) > 2.5 {
            assert_refused(&ex, &[numbers(&fixed)], "fixed axes");
            extrinsic_seen += 1;
        }
        slips_wrong += assert_slips_named(
            &ex,
            "ZYX",
            q,
            2.0,
            &TAIT_BRYAN_SLIPS,
            ["yaw", "roll", "pitch"],
        );
        // The figure shows the target and the answer's rotation.
        let ghost = ex.ghost.as_ref().expect("a figure");
        let (target, yours) = ghost(&[numbers(&mine)]);
        let target = DQuat::from(target);
        let yours = DQuat::from(yours.unwrap());
        assert!(off_deg(target, q) < 1e-9 && off_deg(yours, q) < 1e-9);
    }
    assert!(
        extrinsic_seen >= 15,
        "only {extrinsic_seen} extrinsic mistakes"
    );
    assert!(
        slips_wrong >= 5 * NUMBERS as usize,
        "{slips_wrong} slips tried"
    );
}

#[test]
fn euler_matrix_to_angles() {
    let mut extrinsic_seen = 0;
    let mut slips_wrong = 0;
    let mut orders = std::collections::BTreeSet::new();
    for ex in each("euler-angles", 1) {
        let p = params(&ex);
        let order = p["order"].clone();
        orders.insert(order.clone());
        let t = nums(&p, "angles");
        let [a, b, c] = [t[0], t[1], t[2]].map(f64::to_radians);
        let m = DMat3::from_euler(euler_rot(&order, true), a, b, c);
        assert!(
            given_matrix(&ex, 0).abs_diff_eq(m, 1e-12),
            "[{}] shows intrinsic {order}",
            ex.summary
        );
        let q = DQuat::from_mat3(&m);
        let mine = glam_angles(q, &order, true);
        assert_right(&ex, &[numbers(&mine)]);
        // The triple it was made from is named as that, not as another.
        let msg = assert_right(&ex, &[numbers(&t)]);
        assert!(!msg.contains("different triple"), "{msg}");
        let other = [mine[0] + 180.0, 180.0 - mine[1], mine[2] + 180.0];
        let msg = assert_right(&ex, &[numbers(&other)]);
        assert!(msg.contains("different triple"), "{msg}");
        let mut near = mine;
        near[2] += 1.0;
        assert_refused(&ex, &[numbers(&near)], "away from M");
        let msg = check(&ex, &[numbers(&near)]).1;
        assert!(msg.contains("t3 is off; t1 and t2 are right"), "{msg}");
        assert_refused(&ex, &[numbers(&mine.map(f64::to_radians))], "radians");
        let fixed = glam_angles(q, &order, false);
        if off_deg(glam_quat(&order, true, &fixed), q) > 1.0 {
            assert_refused(&ex, &[numbers(&fixed)], "fixed axes");
            extrinsic_seen += 1;
        }
        let slips = [&TAIT_BRYAN_SLIPS[..], &[Slip::Transposed]].concat();
        slips_wrong += assert_slips_named(&ex, &order, q, 0.5, &slips, ["t1", "t2", "t3"]);
    }
    assert!(
        extrinsic_seen >= 15,
        "only {extrinsic_seen} extrinsic mistakes"
    );
    assert!(
        slips_wrong >= 6 * NUMBERS as usize,
        "{slips_wrong} slips tried"
    );
    assert!(orders.len() >= 3, "orders used: {orders:?}");
}

#[test]
fn euler_which_order() {
    for ex in each("euler-angles", 2) {
        let p = params(&ex);
        let (z, y, x) = (num(&p, "z"), num(&p, "y"), num(&p, "x"));
        let [rz, ry, rx] = [z, y, x].map(f64::to_radians);
        let zyx = DMat3::from_euler(EulerRot::ZYX, rz, ry, rx);
        let xyz = DMat3::from_euler(EulerRot::XYZ, rx, ry, rz);
        let (a, b) = (printed_matrix(&ex, 0), printed_matrix(&ex, 1));
        let right = if a.abs_diff_eq(zyx, 6e-4) && b.abs_diff_eq(xyz, 6e-4) {
            0
        } else {
            assert!(
                a.abs_diff_eq(xyz, 6e-4) && b.abs_diff_eq(zyx, 6e-4),
                "[{}] A and B are the two orders",
                ex.summary
            );
            1
        };
        assert_eq!(p["a"], ["ZYX", "XYZ"][right]);
        assert_right(&ex, &[Answer::Choice(right)]);
        assert_refused(&ex, &[Answer::Choice(1 - right)], "third row");
    }
}

// ---------------------------------------------------------------------------------------------
// §2.4 gimbal lock

/// The axes of the first and (carried) third turn of intrinsic `order` at `deg`, by glam.
fn outer_axes(order: &str, deg: &[f64]) -> (DVec3, DVec3) {
    let l: Vec<char> = order.chars().collect();
    let q0 = DQuat::from_axis_angle(unit(l[0]), deg[0].to_radians());
    let q1 = DQuat::from_axis_angle(unit(l[1]), deg[1].to_radians());
    (unit(l[0]), (q0 * q1) * unit(l[2]))
}

#[test]
fn gimbal_lock_it() {
    for ex in each("gimbal-lock", 0) {
        let p = params(&ex);
        let order = p["order"].clone();
        let l: Vec<char> = order.chars().collect();
        let proper = l[0] == l[2];
        // The outer angles the exercise gives, where it gives them.
        let outer = |key: &str, default: f64| p.get(key).map_or(default, |v| v.parse().unwrap());
        let (t1, t3) = (outer("t1", 25.0), outer("t3", -40.0));
        let t = [t1, if proper { 180.0 } else { -90.0 }, t3];
        let (u0, u2) = outer_axes(&order, &t);
        assert!(u0.cross(u2).length() < 1e-12, "glam: locked at {t:?}");
        let msg = assert_right(&ex, &[numbers(&t)]);
        assert!(
            msg.starts_with("Locked:") && msg.contains("family"),
            "{msg}"
        );
        // Within 0.5° of either lock value counts, and is told which lock it is near, how far
        // the outer axes still are apart there (glam's angle), and the family at the lock.
        let locks = if proper { [0.0, 180.0] } else { [90.0, -90.0] };
        for lock in locks {
            for near in [lock + 0.4, lock - 0.4] {
                let at = [t[0], near, t[2]];
                let msg = assert_right(&ex, &[numbers(&at)]);
                let (u0, u2) = outer_axes(&order, &at);
                // Apart from lying along one line, pointing either way.
                let angle = u0.angle_between(u2).to_degrees();
                let apart = angle.min(180.0 - angle);
                let (u0, u2) = outer_axes(&order, &[t[0], lock, t[2]]);
                let family = if u0.dot(u2) > 0.0 {
                    "(t1 + s, t2, t3 − s)"
                } else {
                    "(t1 + s, t2, t3 + s)"
                };
                for said in [
                    "Counted as locked".to_owned(),
                    format!("lock at {}°", format!("{lock}").replace('-', "−")),
                    format!("still {apart:.2}° apart"),
                    family.to_owned(),
                ] {
                    assert!(msg.contains(&said), "[{}] t2 = {near}: {msg}", ex.summary);
                }
            }
        }
        let (u0, u2) = outer_axes(&order, &[t[0], t[1] + 1.0, t[2]]);
        assert!(u0.cross(u2).length() > 0.01);
        assert_refused(&ex, &[numbers(&[t[0], t[1] + 1.0, t[2]])], "from the lock");
        assert_refused(&ex, &[numbers(&[t[0], t[1].to_radians(), t[2]])], "radians");
        if p.contains_key("t1") {
            // Given outer angles must stay, each of them, within 0.5°.
            assert_refused(&ex, &[numbers(&[t1 + 5.0, t[1], t3])], "Keep t1");
            assert_refused(&ex, &[numbers(&[t1, t[1], t3 - 5.0])], "Keep t1");
            assert_right(&ex, &[numbers(&[t1 + 0.5, t[1], t3 - 0.5])]);
        } else if proper {
            assert_refused(&ex, &[numbers(&[10.0, 90.0, 20.0])], "Tait–Bryan orders");
        } else {
            assert_refused(&ex, &[numbers(&[10.0, 0.0, 20.0])], "proper Euler orders");
            assert_refused(&ex, &[numbers(&[90.0, 30.0, 20.0])], "outer angle");
        }
    }
}

#[test]
fn gimbal_coupled_pair() {
    // Sum, difference, not locked.
    let mut seen = [0, 0, 0];
    // Of the later exercises, about a third are not locked, and of those about half have an
    // outer angle at the other orders' lock, +90° or −90°.
    let (mut later_unlocked, mut outer_at) = (0, [0u64, 0]);
    for (number, ex) in (0..).zip(each("gimbal-lock", 1)) {
        let p = params(&ex);
        let order = p["order"].clone();
        let t = nums(&p, "angles");
        let (u0, u2) = outer_axes(&order, &t);
        if u0.cross(u2).length() > 1e-9 {
            if number >= NICE_FIRST {
                later_unlocked += 1;
                for side in [0, 1] {
                    outer_at[side] += u64::from([t[0], t[2]].contains(&[90.0, -90.0][side]));
                }
            }
            // Not locked: the outer axes, worked by glam, are far from parallel.
            assert!(
                u0.cross(u2).length() > 0.3,
                "[{}] far from a lock",
                ex.summary
            );
            seen[2] += 1;
            // The solution says how far apart the outer axes are: glam's angle.
            let said = format!("They are {:.1}° apart", u0.angle_between(u2).to_degrees());
            assert!(ex.solution[0].contains(&said), "[{}] {said}", ex.summary);
            assert_right(&ex, &[Answer::Choice(2)]);
            assert_refused(&ex, &[Answer::Choice(0)], "not locked");
            assert_refused(&ex, &[Answer::Choice(1)], "not locked");
            continue;
        }
        let right = usize::from(u0.dot(u2) < 0.0);
        seen[right] += 1;
        assert_right(&ex, &[Answer::Choice(right)]);
        let wrong = if right == 0 { "difference" } else { "sum" };
        assert_refused(
            &ex,
            &[Answer::Choice(1 - right)],
            &format!("Not the {wrong}"),
        );
        assert_refused(&ex, &[Answer::Choice(2)], "It is locked");
    }
    assert!(
        seen.iter().all(|&n| n > 0),
        "sums, differences, not locked: {seen:?}"
    );
    let later = NUMBERS - NICE_FIRST;
    assert!(
        (later / 5..later / 2).contains(&later_unlocked),
        "{later_unlocked} of {later} later exercises not locked"
    );
    assert!(
        outer_at.iter().all(|&n| n >= later_unlocked / 8),
        "outer angles at +90°, −90°: {outer_at:?} of {later_unlocked}"
    );
}

#[test]
fn gimbal_leave_the_lock() {
    for ex in each("gimbal-lock", 2) {
        let p = params(&ex);
        let order = p["order"].clone();
        let (start, target) = (nums(&p, "start"), nums(&p, "target"));
        let (u0, u2) = outer_axes(&order, &start);
        assert!(
            u0.cross(u2).length() < 1e-12,
            "[{}] starts locked",
            ex.summary
        );
        let q = glam_quat(&order, true, &target);
        assert!(
            given_matrix(&ex, 0).abs_diff_eq(DMat3::from_quat(q), 1e-12),
            "[{}] shows the target",
            ex.summary
        );
        let mine = glam_angles(q, &order, true);
        let msg = assert_right(&ex, &[numbers(&mine)]);
        assert!(msg.contains("changing the middle angle"), "{msg}");
        // The triple it was made from is not "a different triple"; the other triple of the
        // same rotation (t1 + 180°, 180° − t2 or −t2, t3 + 180°) is, and is told the made one.
        let msg = assert_right(&ex, &[numbers(&target)]);
        assert!(!msg.contains("different triple"), "[{}] {msg}", ex.summary);
        let proper = order[..1] == order[2..];
        let middle = if proper {
            -target[1]
        } else {
            180.0 - target[1]
        };
        let other = [target[0] + 180.0, middle, target[2] + 180.0];
        assert!(off_deg(glam_quat(&order, true, &other), q) < 1e-9);
        let msg = assert_right(&ex, &[numbers(&other)]);
        let told: Vec<f64> = between(&msg, "the same rotation: (", ") gives it too")
            .split(',')
            .map(parse_shown)
            .collect();
        assert_eq!(told, target, "[{}] {msg}", ex.summary);
        // Only the outer angles moved: still locked.
        let stuck = [mine[0], start[1], mine[2]];
        assert_refused(&ex, &[numbers(&stuck)], "still");
        assert_refused(&ex, &[numbers(&mine.map(f64::to_radians))], "radians");
        let mut near = mine;
        near[0] += 3.0;
        assert_refused(&ex, &[numbers(&near)], "away from the target");
        let msg = check(&ex, &[numbers(&near)]).1;
        assert!(msg.contains("t1 is off; t2 and t3 are right"), "{msg}");
        let fixed = glam_angles(q, &order, false);
        if off_deg(glam_quat(&order, true, &fixed), q) > 2.5 {
            assert_refused(&ex, &[numbers(&fixed)], "fixed axes");
        }
        // A proper order's middle angle is an acos: its other branch is its sign.
        let proper = order[..1] == order[2..];
        let slips = [
            &TAIT_BRYAN_SLIPS[..if proper { 6 } else { 7 }],
            &[Slip::Transposed],
        ]
        .concat();
        assert_slips_named(&ex, &order, q, 2.0, &slips, ["t1", "t2", "t3"]);
        let ghost = ex.ghost.as_ref().expect("a figure");
        let (t, yours) = ghost(&[numbers(&mine)]);
        assert!(off_deg(DQuat::from(t), q) < 1e-9);
        assert!(off_deg(DQuat::from(yours.unwrap()), q) < 1e-6);
    }
}

// ---------------------------------------------------------------------------------------------
// On a phone: every kind, with its hint and solution open, stays inside the window

/// A matrix typed row by row, as three answers.
fn rows(m: DMat3) -> Vec<Answer> {
    (0..3).map(|r| numbers(&m.row(r).to_array())).collect()
}

fn kind_named(lesson: &str, name: &str) -> usize {
    kinds(lesson)
        .iter()
        .position(|k| k.name == name)
        .unwrap_or_else(|| panic!("{lesson} has no kind {name:?}"))
}

#[test]
fn basis_a_then_b() {
    for ex in each("basis-3d", kind_named("basis-3d", "A then B")) {
        let p = params(&ex);
        let a = glam_rot_axis(p["a"].chars().next().unwrap(), num(&p, "alpha"));
        let b = glam_rot_axis(p["b"].chars().next().unwrap(), num(&p, "beta"));
        // What is shown is what is composed.
        assert!(
            given_matrix(&ex, 0).abs_diff_eq(a, 1e-12),
            "[{}] A",
            ex.summary
        );
        assert!(
            given_matrix(&ex, 1).abs_diff_eq(b, 1e-12),
            "[{}] B",
            ex.summary
        );
        assert_right(&ex, &rows(b * a));
        assert_refused(&ex, &rows(a * b), "That is A B");
        assert_refused(&ex, &rows((b * a).transpose()), "(B A)^T");
        let mut near = b * a;
        near.z_axis.x += 0.1;
        assert_refused(&ex, &rows(near), "row 1, column 3");
    }
}

#[test]
fn basis_the_inverse() {
    for ex in each("basis-3d", kind_named("basis-3d", "the inverse")) {
        let p = params(&ex);
        let (ax, bx) = (
            p["a"].chars().next().unwrap(),
            p["b"].chars().next().unwrap(),
        );
        let (alpha, beta) = (num(&p, "alpha"), num(&p, "beta"));
        let r = glam_rot_axis(ax, alpha) * glam_rot_axis(bx, beta);
        assert!(
            given_matrix(&ex, 0).abs_diff_eq(r, 1e-12),
            "[{}] R",
            ex.summary
        );
        assert_right(&ex, &rows(r.inverse()));
        assert_refused(&ex, &rows(r), "R itself");
        assert_refused(&ex, &rows(-r), "−R");
        let same_order = glam_rot_axis(ax, -alpha) * glam_rot_axis(bx, -beta);
        assert_refused(&ex, &rows(same_order), "backwards");
    }
}

#[test]
fn rotation_2d_coordinates_in_turned_axes() {
    for ex in each(
        "rotation-2d",
        kind_named("rotation-2d", "coordinates in turned axes"),
    ) {
        let p = params(&ex);
        let theta = num(&p, "theta").to_radians();
        let w = nums(&p, "w");
        let w = glam::DVec2::new(w[0], w[1]);
        // The turned axes, and w's components along them: dot products, by hand.
        let (x1, y1) = (
            glam::DVec2::new(theta.cos(), theta.sin()),
            glam::DVec2::new(-theta.sin(), theta.cos()),
        );
        let want = [w.dot(x1), w.dot(y1)];
        assert_right(&ex, &[numbers(&want)]);
        let active = glam::DMat2::from_angle(theta) * w;
        if (active - glam::DVec2::from(want)).length() > 0.01 {
            assert_refused(&ex, &[numbers(&active.to_array())], "active reading");
        }
        assert_refused(&ex, &[numbers(&w.to_array())], "old axes");
    }
}

#[test]
fn gimbal_angles_at_a_lock() {
    for ex in each("gimbal-lock", kind_named("gimbal-lock", "angles at a lock")) {
        let p = params(&ex);
        let order = p["order"].clone();
        let t = nums(&p, "angles");
        let q = glam_quat(&order, true, &t);
        assert!(
            given_matrix(&ex, 0).abs_diff_eq(DMat3::from_quat(q), 1e-12),
            "[{}] shows the locked matrix",
            ex.summary
        );
        let (u0, u2) = outer_axes(&order, &t);
        assert!(u0.cross(u2).length() < 1e-12, "[{}] locked", ex.summary);
        // Any triple of the family: t1 moved by s, t3 by ∓s as the axes point.
        let s = if u0.dot(u2) > 0.0 { -1.0 } else { 1.0 };
        for shift in [0.0, 25.0, -70.0] {
            assert_right(&ex, &[numbers(&[t[0] + shift, t[1], t[2] + s * shift])]);
        }
        // Only the sum or the difference shows: the verdict and the solution give its value,
        // by hand from the angles made, and the solution's triple (t3 = 0) makes the matrix.
        let (op, coupled) = if s < 0.0 {
            ("t1 + t3", t[0] + t[2])
        } else {
            ("t1 − t3", t[0] - t[2])
        };
        let same_angle = |said: f64, want: f64| (said - want).rem_euclid(360.0) < 1e-9;
        let msg = assert_right(&ex, &[numbers(&t)]);
        let said = parse_shown(between(&msg, &format!("only {op} = "), "°"));
        assert!(same_angle(said, coupled), "[{}] {msg}", ex.summary);
        let t1 = parse_shown(between(&ex.solution[1], "with t3 = 0, t1 = ", "°"));
        assert!(
            same_angle(t1, coupled),
            "[{}] {:?}",
            ex.summary,
            ex.solution
        );
        assert!(off_deg(glam_quat(&order, true, &[t1, t[1], 0.0]), q) < 1e-9);
        // The same t2, but the coupled angle 10° off: unless that is the transpose (a
        // coupled angle of ±5°), told that only the sum or difference shows, and both values.
        let shifted = [t[0] + 10.0, t[1], t[2]];
        let transposed = off_deg(glam_quat(&order, true, &shifted), q.conjugate()) < 0.5;
        let msg = assert_refused(
            &ex,
            &[numbers(&shifted)],
            if transposed { "transpose" } else { "only" },
        );
        if !transposed {
            let yours = parse_shown(between(&msg, &format!("but {op} = "), "° in yours"));
            let theirs = parse_shown(between(&msg, "in yours and ", "° in the matrix"));
            assert!(same_angle(yours, coupled + 10.0), "[{}] {msg}", ex.summary);
            assert!(same_angle(theirs, coupled), "[{}] {msg}", ex.summary);
        }
        // Off the lock altogether.
        assert_refused(
            &ex,
            &[numbers(&[t[0], t[1] + 30.0, t[2]])],
            "not a lock value",
        );
        assert_slips_named(
            &ex,
            &order,
            q,
            0.5,
            &[Slip::Radians, Slip::Transposed, Slip::FixedAxes],
            ["t1", "t2", "t3"],
        );
    }
}

#[test]
fn every_kind_fits_a_phone() {
    let width = 320.0;
    let mut problems = Vec::new();
    for lesson in ["basis-3d", "euler-angles", "gimbal-lock"] {
        for kind in 0..kinds(lesson).len() {
            for number in 0..2 {
                let link = format!("{lesson}?v=1&practice.kind={kind}&practice.number={number}");
                let mut h = crate::common::app(&link, [width, 800.0], false);
                // Opened on the page: links carry neither.
                for toggle in ["Hint", "Show solution"] {
                    h.get_by_label(toggle).scroll_to_me();
                    h.run();
                    h.get_by_label(toggle).click();
                    h.run();
                }
                crate::common::show_whole_lesson(&mut h);
                let state = crate::common::state(&h);
                assert_eq!(state["practice"]["kind"], kind, "{link} opens the kind");
                let ex = kinds(lesson)[kind].exercise(lesson, kind, number);
                let first_step = ex.solution[0].clone();
                assert!(
                    h.query_by_label(&first_step).is_some(),
                    "{link}: the solution is shown"
                );
                assert!(
                    h.query_by_label_contains("Hint:").is_some(),
                    "{link}: the hint is shown"
                );
                for problem in crate::common::labels_past_the_edges(&h, width) {
                    problems.push(format!("{link}: {problem}"));
                }
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
