//! The gimbal lock lesson (§2.4): locking, the essay's one-angle form, escaping with a quaternion.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;
use rotmath::{Euler, EulerOrder, Frame, Mat3};

#[test]
fn gimbal_lock_button_locks_and_the_matrix_collapses_to_one_angle() {
    let mut h = app("gimbal-lock", DESKTOP, false);
    assert!(
        h.query_by_label("LOCKED").is_none(),
        "not locked at the start (β = 60°)"
    );
    h.get_by_label("Middle angle to 90°").click();
    h.run();
    assert!(h.query_by_label("LOCKED").is_some(), "locked at β = 90°");
    let state = h.state().current_lesson().state();
    let angles: Vec<f64> = state["angles_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(angles[1], 90.0);
    // The matrix shown is intrinsic ZYX, Rz(1st)·Ry(2nd)·Rx(3rd), computed here by glam.
    let [a, b, c] = [angles[0], angles[1], angles[2]].map(f64::to_radians);
    let glam_m = glam::DMat3::from_rotation_z(a)
        * glam::DMat3::from_rotation_y(b)
        * glam::DMat3::from_rotation_x(c);
    assert!(shows_matrix(&h, &Mat3::from(glam_m)));
    let e = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [a, b, c]);
    let theta = angles[2] - angles[0];
    assert!(h
        .query_by_label_contains(&format!("θ = α − γ = {theta:.1}°"))
        .is_some());
    assert!(rotmath::analyze_gimbal(&e).locked);
}

#[test]
fn escaping_the_lock_needs_a_quaternion() {
    let mut h = app("gimbal-lock", DESKTOP, false);
    h.get_by_label("Middle angle to 90°").click();
    h.run();
    h.get_by_label_contains("Try to escape").click_accesskit();
    h.run();
    assert!(h
        .query_by_label_contains("No small change of the three angles produces it")
        .is_some());
    h.get_by_label("Do it with a quaternion").click_accesskit();
    h.run();
    assert!(
        h.query_by_label("LOCKED").is_none(),
        "the quaternion turn left the lock"
    );
}
