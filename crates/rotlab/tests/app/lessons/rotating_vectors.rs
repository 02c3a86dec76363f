//! The q p q* lesson (§3.4): steps, the half angle, −q, the draggable axis.

use crate::common::*;
use egui_kittest::kittest::Queryable;
use rotmath::{Mat3, Quat, Vec3};
use serde_json::json;

// ---------------------------------------------------------------------------------------------
// rotating vectors

#[test]
fn rotating_vectors_steps_are_rotate_literal() {
    let h = app("rotating-vectors", DESKTOP, false);
    // Hand-derived for the start: axis (1, 1, 1), θ = 120°, v = (0.8, 0, 0.6).
    // q = cos 60° + sin 60° (1, 1, 1)/√3 = ½ + ½i + ½j + ½k; p = 0.8i + 0.6k;
    // q p = −0.7 + 0.7i + 0.1j − 0.1k; a turn of 120° about (1, 1, 1) sends x → y → z → x,
    // so q p q* = 0.6i + 0.8j.
    assert_shows(&h, "p = 0 + xi + yj + zk = 0 + 0.8i + 0j + 0.6k");
    assert_shows(&h, "q = 0.5 + 0.5i + 0.5j + 0.5k");
    assert_shows(&h, "q p = \u{2212}0.7 + 0.7i + 0.1j \u{2212} 0.1k");
    assert_shows(&h, "= \u{2212}0.7: not zero");
    assert_shows(&h, "q p q* = 0 + 0.6i + 0.8j + 0k");
    assert_shows(&h, "r = Im(q p q*) = (0.6, 0.8, 0)");
    // The matrix shown is glam's for that quaternion (the permutation matrix).
    assert_shows(&h, "against glam's DMat3::from_quat");
    let g = glam::DMat3::from_quat(glam::DQuat::from_xyzw(0.5, 0.5, 0.5, 0.5));
    assert!(shows_matrix(&h, &Mat3::from(g)));
}

#[test]
fn rotating_vectors_perpendicular_vector_keeps_qp_pure() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    assert!(!shows(&h, "inevitably"));
    click(&mut h, "Make v perpendicular to the axis");
    let s = state(&h);
    let v = Vec3::from_array(f64s(&s["v"]).try_into().unwrap());
    let n = Vec3::from_array(f64s(&s["axis"]).try_into().unwrap());
    assert!(v.dot(n).abs() < 1e-12, "v ⊥ axis");
    let q = Quat::from_axis_angle(n, 120f64.to_radians()).unwrap();
    assert!(q.rotate_literal(v).qp.w.abs() < 1e-12);
    assert_shows(
        &h,
        "(to rounding): v is perpendicular to the axis, so q p is still a pure quaternion.",
    );
    assert_shows(&h, "inevitably");
    assert_shows(
        &h,
        "perpendicular to the axis (as here), or θ is a multiple of 360° (q = ±1).",
    );
}

/// The other reasons Re(q p) = 0: q = ±1 (a whole turn) and v = 0. Neither is "v ⊥ axis".
#[test]
fn rotating_vectors_qp_is_pure_for_a_whole_turn_and_for_v_zero() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    // θ = 360°: q = cos 180° + û sin 180° = −1 (to rounding), so q p = −p, with v not ⊥ axis.
    set_state(&mut h, json!({"angle_deg": 360.0})).unwrap();
    let q = Quat::from_axis_angle(Vec3::new(1.0, 1.0, 1.0), 360f64.to_radians()).unwrap();
    assert!((q.w + 1.0).abs() < 1e-12);
    assert_shows(
        &h,
        "q = ±1 here (θ is a multiple of 360°), so q p = ±p is pure.",
    );
    assert!(!shows(&h, "v is perpendicular to the axis, so"));
    assert_shows(&h, "or θ is a multiple of 360° (q = ±1) (as here).");
    // With the full angle, q = cos θ + û sin θ is −1 already at θ = 180°.
    set_state(&mut h, json!({"angle_deg": 180.0, "full_angle": true})).unwrap();
    assert_shows(&h, "θ is a multiple of 180°, with the full angle");
    // v = 0: p = 0.
    set_state(
        &mut h,
        json!({"angle_deg": 120.0, "full_angle": false, "v": [0.0, 0.0, 0.0]}),
    )
    .unwrap();
    assert_shows(&h, "v = 0, so p = 0 and q p = 0");
    assert!(!shows(&h, "(as here)"));
    // back to the start: Re(q p) = −0.7, not zero, no erratum
    set_state(&mut h, json!({"v": [0.8, 0.0, 0.6]})).unwrap();
    assert_shows(&h, "= \u{2212}0.7: not zero");
    assert!(!shows(&h, "inevitably"));
}

#[test]
fn rotating_vectors_full_angle_turns_twice_and_minus_q_is_the_same() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    click(&mut h, "Build q with the full angle θ (the mistake)");
    assert_eq!(state(&h)["full_angle"], json!(true));
    let n = Vec3::new(1.0, 1.0, 1.0);
    let wrong = rotmath::essay::quat_from_axis_full_angle(n, 120f64.to_radians()).unwrap();
    let twice = Quat::from_axis_angle(n, 240f64.to_radians()).unwrap();
    let v = Vec3::new(0.8, 0.0, 0.6);
    assert!((wrong.rotate_literal(v).result - twice.mul_vec3(v)).length() < 1e-12);
    assert_shows(&h, "v turned by 240° (= 2θ mod 360°)");
    // The r printed is the pink arrow; the figure draws pink only in this mode.
    assert_shows(
        &h,
        "The pink arrow in the figure (orange is the correct turn by θ).",
    );
    assert_shows(&h, "Pink: q p q* built with the full angle.");
    click(&mut h, "Build q with the full angle θ (the mistake)");
    assert!(!shows(&h, "Pink:"));
    assert!(!shows(&h, "The pink arrow"));
    assert_shows(&h, "The orange arrow in the figure.");
    click(&mut h, "Use −q");
    assert_eq!(state(&h)["negate"], json!(true));
    assert_shows(
        &h,
        "q = \u{2212}0.5 \u{2212} 0.5i \u{2212} 0.5j \u{2212} 0.5k",
    );
    assert_shows(&h, "r = Im(q p q*) = (0.6, 0.8, 0)");
}

#[test]
fn rotating_vectors_zero_axis_and_nan_are_refused() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    assert!(set_state(&mut h, json!({"axis": [0.0, 0.0, 0.0]})).is_err());
    set_state(
        &mut h,
        json!({"axis": [0.0, 0.0, 1.0], "angle_deg": 90.0, "v": [1.0, 0.0, 0.0]}),
    )
    .unwrap();
    set_number(&mut h, "Axis z", 0.0);
    assert_eq!(
        f64s(&state(&h)["axis"]),
        vec![0.0, 0.0, 1.0],
        "kept the last good axis"
    );
    assert_shows(&h, "The zero vector has no direction");
    set_number(&mut h, "Angle θ", f64::NAN);
    assert_eq!(state(&h)["angle_deg"], json!(90.0));
    assert_shows(&h, "not a finite number");
    set_number(&mut h, "Vector v y", f64::INFINITY);
    assert_eq!(f64s(&state(&h)["v"]), vec![1.0, 0.0, 0.0]);
    // a good axis clears the message and is used
    click(&mut h, "x axis");
    assert_eq!(f64s(&state(&h)["axis"]), vec![1.0, 0.0, 0.0]);
    assert!(!shows(&h, "The zero vector has no direction"));
}

#[test]
fn rotating_vectors_dragging_the_handle_turns_the_axis_not_the_view() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    let rect = h
        .get_by_label_contains("The unit sphere with the axis")
        .rect();
    let camera = rotrender::OrbitCamera::with_distance(3.6);
    let n = glam::Vec3::ONE.normalize();
    let [hx, hy] = camera.project(n, rect.width(), rect.height()).unwrap();
    let handle = rect.min + egui::vec2(hx, hy);
    let target = rect.center();
    h.hover_at(handle);
    h.run();
    h.drag_at(handle);
    h.run();
    for i in 1..=5 {
        h.hover_at(handle + (target - handle) * (i as f32 / 5.0));
        h.run();
    }
    h.drop_at(target);
    h.run();
    let axis = f64s(&state(&h)["axis"]);
    assert_ne!(axis, vec![1.0, 1.0, 1.0], "the axis moved");
    let len = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    assert!(
        (len - 1.0).abs() < 0.01,
        "the handle stays on the sphere: {axis:?}"
    );
    // the centre of the view is the front of the sphere, towards the camera
    let eye = camera.eye().normalize();
    let a = glam::Vec3::new(axis[0] as f32, axis[1] as f32, axis[2] as f32);
    assert!(
        a.dot(eye) > 0.95,
        "axis {a:?} should point at the eye {eye:?}"
    );
    // and a drag elsewhere leaves the axis alone
    let before = state(&h)["axis"].clone();
    let start = rect.min + egui::vec2(20.0, 20.0);
    h.drag_at(start);
    h.run();
    h.hover_at(start + egui::vec2(60.0, 0.0));
    h.run();
    h.drop_at(start + egui::vec2(60.0, 0.0));
    h.run();
    assert_eq!(state(&h)["axis"], before);
}
