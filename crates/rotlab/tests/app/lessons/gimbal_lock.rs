//! The gimbal lock lesson (§2.4): locking, the essay's one-angle form, escaping with a quaternion.

use crate::common::*;
use egui_kittest::kittest::Queryable;
use rotmath::{Euler, EulerOrder, Frame, Mat3};

#[test]
fn gimbal_lock_button_locks_and_the_matrix_collapses_to_one_angle() {
    let mut h = app("gimbal-lock", DESKTOP, false);
    assert!(
        !has_label(&h, "LOCKED"),
        "not locked at the start (β = 60°)"
    );
    click_on_screen(&mut h, "Middle angle to 90°");
    assert!(has_label(&h, "LOCKED"), "locked at β = 90°");
    let angles = f64s(&state(&h)["angles_deg"]);
    assert_eq!(angles[1], 90.0);
    // The matrix shown is intrinsic ZYX, Rz(1st)·Ry(2nd)·Rx(3rd), computed here by glam.
    let [a, b, c] = [angles[0], angles[1], angles[2]].map(f64::to_radians);
    let glam_m = glam::DMat3::from_rotation_z(a)
        * glam::DMat3::from_rotation_y(b)
        * glam::DMat3::from_rotation_x(c);
    assert!(shows_matrix(&h, &Mat3::from(glam_m)));
    let e = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [a, b, c]);
    let theta = angles[2] - angles[0];
    assert!(has_label_containing(
        &h,
        &format!("θ = α − γ = {theta:.1}°")
    ));
    assert!(rotmath::analyze_gimbal(&e).locked);
}

#[test]
fn escaping_the_lock_needs_a_quaternion() {
    let mut h = app("gimbal-lock", DESKTOP, false);
    click_on_screen(&mut h, "Middle angle to 90°");
    assert_shows(&h, "Distance from lock: σ_min (0 = locked)");
    assert_shows(&h, "(the others stay at 25°, 50°, \u{2212}40°)");
    assert!(has_label(&h, "Try to escape: turn 5° about the lost axis"));
    h.get_by_label_contains("Try to escape").click_accesskit();
    h.run();
    assert!(has_label_containing(
        &h,
        "can do is 0.0% of it: the gimbal is locked, and no small change of the angles produces this turn"
    ));
    click(&mut h, "Do it with a quaternion");
    assert!(
        !has_label(&h, "LOCKED"),
        "the quaternion turn left the lock"
    );
}

/// "Locked" is decided in one place: at an exact lock in the extrinsic frame too, the badge
/// and "Try to escape" agree (the escape check once used 1e-9 against the lock's 1e-6, and
/// said 100% reachable beside LOCKED). Off the lock, the escape says what it costs: 1/σ_min
/// times the turn's rate, 81 at 1° from the lock (√2 sin(0.5°) = 0.01234).
#[test]
fn the_lock_badge_and_the_escape_agree_in_both_frames() {
    for frame in ["Intrinsic", "Extrinsic"] {
        let mut h = app(
            &format!("#gimbal-lock?v=1&frame={frame}&angles_deg=25,90,-40"),
            DESKTOP,
            false,
        );
        assert!(has_label(&h, "LOCKED"), "{frame}: locked at 90°");
        h.get_by_label_contains("Try to escape").click_accesskit();
        h.run();
        assert!(
            has_label_containing(&h, "can do is 0.0% of it: the gimbal is locked"),
            "{frame}: the escape agrees"
        );
        let mut h = app(
            &format!("#gimbal-lock?v=1&frame={frame}&angles_deg=25,89,-40"),
            DESKTOP,
            false,
        );
        assert!(!has_label(&h, "LOCKED"), "{frame}: 1° off is not locked");
        h.get_by_label_contains("Try to escape").click_accesskit();
        h.run();
        assert!(
            has_label_containing(&h, "but at up to 81 times the turn's own rate (1/σ_min"),
            "{frame}: the escape's price"
        );
    }
}
