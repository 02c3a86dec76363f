//! The gimbal lock lesson (§2.4): locking, the essay's one-angle form, escaping with a quaternion.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;
use rotmath::{Euler, EulerOrder, Frame};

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
    // The matrix shown is rotmath's, and it is the essay's single-angle form with θ = α − γ.
    let e = Euler::new(
        EulerOrder::ZYX,
        Frame::Intrinsic,
        [angles[0], angles[1], angles[2]].map(f64::to_radians),
    );
    assert!(shows_matrix(&h, &e.to_mat3()));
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
    h.get_by_label_contains("Try to escape").click();
    h.run();
    assert!(has_label_containing(
        &h,
        "No small change of the three angles produces it"
    ));
    click_on_screen(&mut h, "Do it with a quaternion");
    assert!(
        !has_label(&h, "LOCKED"),
        "the quaternion turn left the lock"
    );
}
