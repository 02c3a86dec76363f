//! The §2 lessons driven through their controls; what they show is checked against rotmath.

mod common;

use common::{app, DESKTOP};
use egui_kittest::kittest::Queryable;
use rotlab::widgets::num;
use rotmath::{gimbal, Euler, EulerOrder, Frame, Mat3};

/// True if every entry of `m` is shown somewhere as a label (as the lesson formats numbers).
fn shows_matrix(h: &egui_kittest::Harness<'_, rotlab::RotlabApp>, m: &Mat3<f64>) -> bool {
    (0..3).all(|r| (0..3).all(|c| h.query_all_by_label(&num(m.get(r, c))).next().is_some()))
}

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
    assert!(gimbal::analyze_gimbal(&e).locked);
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

#[test]
fn euler_order_change_shows_rotmaths_matrix() {
    let mut h = app("euler-angles", DESKTOP, false);
    h.get_by_label("three.js").click();
    h.run();
    let state = h.state().current_lesson().state();
    assert_eq!(state["order"], serde_json::json!("XYZ"));
    let a = &state["attitude"];
    let (yaw, pitch, roll) = (
        a["yaw_deg"].as_f64().unwrap(),
        a["pitch_deg"].as_f64().unwrap(),
        a["roll_deg"].as_f64().unwrap(),
    );
    // three.js 'XYZ' is intrinsic: R = Rx(pitch)·Ry(roll)·Rz(yaw), checked against glam independently.
    let glam_m = glam::DMat3::from_rotation_x(pitch.to_radians())
        * glam::DMat3::from_rotation_y(roll.to_radians())
        * glam::DMat3::from_rotation_z(yaw.to_radians());
    assert!(shows_matrix(&h, &Mat3::from(glam_m)));
}

#[test]
fn rotation_2d_classifies_what_the_learner_builds() {
    let mut h = app("rotation-2d", DESKTOP, false);
    assert!(
        h.query_by_label("a shear (or uneven stretch)").is_some(),
        "the essay's 30°/45° axes are a shear"
    );
    h.get_by_label("Make it a rotation (30°)").scroll_to_me();
    h.run();
    h.get_by_label("Make it a rotation (30°)").click();
    h.run();
    assert!(h.query_by_label("a rotation").is_some());
    let s = h.state().current_lesson().state();
    let x = s["x_image"][0].as_f64().unwrap();
    assert!((x - 30f64.to_radians().cos()).abs() < 1e-12);
}

#[test]
fn bad_state_is_rejected_and_the_lesson_keeps_its_state() {
    let mut h = app("basis-3d", DESKTOP, false);
    let before = h.state().current_lesson().state();
    let err = h
        .state_mut()
        .current_lesson_mut()
        .set_state(serde_json::json!({"theta_deg": "ninety"}));
    assert!(err.is_err());
    assert_eq!(h.state().current_lesson().state(), before);
}

#[test]
fn euler_lesson_takes_proper_euler_orders_too() {
    let mut h = app("euler-angles", DESKTOP, false);
    h.state_mut()
        .current_lesson_mut()
        .set_state(serde_json::json!({"order": "ZXZ", "frame": "Intrinsic", "proper_deg": [30.0, 40.0, -20.0]}))
        .unwrap();
    h.run();
    assert!(h
        .query_by_label_contains("R = Rz(1st) · Rx(2nd) · Rz(3rd)")
        .is_some());
    let glam_m = glam::DMat3::from_euler(
        glam::EulerRot::ZXZ,
        30f64.to_radians(),
        40f64.to_radians(),
        (-20f64).to_radians(),
    );
    assert!(shows_matrix(&h, &Mat3::from(glam_m)));
}

#[test]
fn typed_nan_is_refused_and_the_last_good_value_stays() {
    let mut h = app("basis-3d", DESKTOP, false);
    let point = |h: &egui_kittest::Harness<'_, rotlab::RotlabApp>| {
        h.state().current_lesson().state()["point"][0]
            .as_f64()
            .unwrap()
    };
    let theta = |h: &egui_kittest::Harness<'_, rotlab::RotlabApp>| {
        h.state().current_lesson().state()["theta_deg"]
            .as_f64()
            .unwrap()
    };
    let (x0, t0) = (point(&h), theta(&h));
    // The real typing path into the point's x field.
    let field = || egui::accesskit::Role::SpinButton;
    h.get_by_role_and_label(field(), "x").click();
    h.run();
    h.get_by_role_and_label(field(), "x").type_text("nan");
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    assert_eq!(point(&h), x0, "x kept after typing nan");
    // And through accessibility, on the angle field.
    h.get_by_role_and_label(field(), "θ")
        .set_value_accesskit(f64::INFINITY);
    h.run();
    assert_eq!(theta(&h), t0, "θ kept after ∞");
    h.get_by_role_and_label(field(), "θ")
        .set_value_accesskit(12.5);
    h.run();
    assert_eq!(theta(&h), 12.5, "a good value is taken");
}
