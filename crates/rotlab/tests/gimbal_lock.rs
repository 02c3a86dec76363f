//! The gimbal lock lesson (§2.4): locking, the essay's one-angle form, escaping with a quaternion.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;
use rotmath::{Euler, EulerOrder, Frame};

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
    // The matrix shown is rotmath's, and it is the essay's single-angle form with θ = α − γ.
    let e = Euler::new(
        EulerOrder::ZYX,
        Frame::Intrinsic,
        [angles[0], angles[1], angles[2]].map(f64::to_radians),
    );
    assert!(shows_matrix(&h, &e.to_mat3()));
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
    h.get_by_label_contains("Try to escape").click();
    h.run();
    assert!(h
        .query_by_label_contains("No small change of the three angles produces it")
        .is_some());
    h.get_by_label("Do it with a quaternion").click();
    h.run();
    assert!(
        h.query_by_label("LOCKED").is_none(),
        "the quaternion turn left the lock"
    );
}
