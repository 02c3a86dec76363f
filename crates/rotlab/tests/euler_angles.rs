//! The Euler angles lesson (§2.3): presets and proper orders, checked against glam.

mod common;

use common::*;
use rotmath::Mat3;

#[test]
fn euler_order_change_shows_rotmaths_matrix() {
    let mut h = app("euler-angles", DESKTOP, false);
    click_on_screen(&mut h, "three.js");
    let s = state(&h);
    assert_eq!(s["order"], serde_json::json!("XYZ"));
    let a = &s["attitude"];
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
fn euler_lesson_takes_proper_euler_orders_too() {
    let mut h = app("euler-angles", DESKTOP, false);
    set_state(
        &mut h,
        serde_json::json!({"order": "ZXZ", "frame": "Intrinsic", "proper_deg": [30.0, 40.0, -20.0]}),
    )
    .unwrap();
    assert!(has_label_containing(&h, "R = Rz(1st) · Rx(2nd) · Rz(3rd)"));
    let glam_m = glam::DMat3::from_euler(
        glam::EulerRot::ZXZ,
        30f64.to_radians(),
        40f64.to_radians(),
        (-20f64).to_radians(),
    );
    assert!(shows_matrix(&h, &Mat3::from(glam_m)));
}
