//! The math subcommands' answers, checked against glam.

use glam::{DMat3, DQuat, DVec3, EulerRot};
use serde_json::Value;

use super::{deg, json, matrix, nums, quat, rotlab, same_rotation};

#[test]
fn euler_zyx_intrinsic_is_rz_ry_rx() {
    let v = json(&["convert", "--euler", "ZYX:30,45,60", "--json"]);
    let want = DMat3::from_rotation_z(deg(30.0))
        * DMat3::from_rotation_y(deg(45.0))
        * DMat3::from_rotation_x(deg(60.0));
    assert!(
        matrix(&v["matrix"]).abs_diff_eq(want, 1e-12),
        "{}",
        v["matrix"]
    );
    let q = quat(&v["quat"]);
    assert!(same_rotation(q, DQuat::from_mat3(&want), 1e-12));
    assert!(v["quat"][0].as_f64().unwrap() >= 0.0, "canonical sign");
    assert!((q.length() - 1.0).abs() < 1e-12);
    assert_eq!(v["input"], "euler");
    assert_eq!(v["euler"]["order"], "ZYX");
    assert_eq!(v["euler"]["intrinsic"], true);
    let a = nums(&v["euler"]["angles_deg"]);
    assert!(
        (a[0] - 30.0).abs() < 1e-12 && (a[1] - 45.0).abs() < 1e-12 && (a[2] - 60.0).abs() < 1e-12
    );
    assert_eq!(v["gimbal_lock"]["locked"], false);
    assert_eq!(nums(&v["gimbal_lock"]["coupled"]).len(), 0);
    assert!((v["gimbal_lock"]["margin_deg"].as_f64().unwrap() - 45.0).abs() < 1e-9);
    // axis–angle agrees with glam
    let (axis, angle) = DQuat::from_mat3(&want).to_axis_angle();
    let aa = &v["axis_angle"];
    assert!((aa["angle_deg"].as_f64().unwrap() - angle.to_degrees()).abs() < 1e-9);
    let ax = nums(&aa["axis"]);
    assert!(DVec3::new(ax[0], ax[1], ax[2]).abs_diff_eq(axis, 1e-9));
}

#[test]
fn euler_extrinsic_is_the_reversed_product_and_matches_glam_ex() {
    let v = json(&[
        "convert",
        "--euler",
        "ZYX:30,45,60",
        "--extrinsic",
        "--json",
    ]);
    let want = DMat3::from_rotation_x(deg(60.0))
        * DMat3::from_rotation_y(deg(45.0))
        * DMat3::from_rotation_z(deg(30.0));
    assert!(matrix(&v["matrix"]).abs_diff_eq(want, 1e-12));
    let glam_ex = DMat3::from_euler(EulerRot::ZYXEx, deg(30.0), deg(45.0), deg(60.0));
    assert!(matrix(&v["matrix"]).abs_diff_eq(glam_ex, 1e-12));
    assert_eq!(v["euler"]["intrinsic"], false);
}

#[test]
fn every_order_and_frame_matches_glam() {
    let names = [
        ("XYZ", EulerRot::XYZ, EulerRot::XYZEx),
        ("XZY", EulerRot::XZY, EulerRot::XZYEx),
        ("YXZ", EulerRot::YXZ, EulerRot::YXZEx),
        ("YZX", EulerRot::YZX, EulerRot::YZXEx),
        ("ZXY", EulerRot::ZXY, EulerRot::ZXYEx),
        ("ZYX", EulerRot::ZYX, EulerRot::ZYXEx),
        ("XYX", EulerRot::XYX, EulerRot::XYXEx),
        ("XZX", EulerRot::XZX, EulerRot::XZXEx),
        ("YXY", EulerRot::YXY, EulerRot::YXYEx),
        ("YZY", EulerRot::YZY, EulerRot::YZYEx),
        ("ZXZ", EulerRot::ZXZ, EulerRot::ZXZEx),
        ("ZYZ", EulerRot::ZYZ, EulerRot::ZYZEx),
    ];
    for (name, intr, extr) in names {
        let spec = format!("{}:10,-35,120", name.to_lowercase());
        for (rot, extra) in [(intr, None), (extr, Some("--extrinsic"))] {
            let mut args = vec!["convert", "--euler", spec.as_str(), "--json"];
            args.extend(extra);
            let v = json(&args);
            let want = DMat3::from_euler(rot, deg(10.0), deg(-35.0), deg(120.0));
            assert!(
                matrix(&v["matrix"]).abs_diff_eq(want, 1e-12),
                "{name} {extra:?}"
            );
        }
    }
}

#[test]
fn to_order_converts_in_the_same_frame() {
    let v = json(&[
        "convert",
        "--euler",
        "ZYX:30,45,60",
        "--to-order",
        "XYZ",
        "--json",
    ]);
    assert_eq!(v["euler"]["order"], "XYZ");
    assert_eq!(v["euler"]["intrinsic"], true);
    let a = nums(&v["euler"]["angles_deg"]);
    let got = DMat3::from_euler(EulerRot::XYZ, deg(a[0]), deg(a[1]), deg(a[2]));
    let want = DMat3::from_euler(EulerRot::ZYX, deg(30.0), deg(45.0), deg(60.0));
    assert!(got.abs_diff_eq(want, 1e-12));
    // extrinsic input → extrinsic output
    let v = json(&[
        "convert",
        "--euler",
        "ZYX:30,45,60",
        "--extrinsic",
        "--to-order",
        "zxz",
        "--json",
    ]);
    assert_eq!(v["euler"]["order"], "ZXZ");
    assert_eq!(v["euler"]["intrinsic"], false);
    let a = nums(&v["euler"]["angles_deg"]);
    let got = DMat3::from_euler(EulerRot::ZXZEx, deg(a[0]), deg(a[1]), deg(a[2]));
    let want = DMat3::from_euler(EulerRot::ZYXEx, deg(30.0), deg(45.0), deg(60.0));
    assert!(got.abs_diff_eq(want, 1e-12));
    assert!(
        a[1] >= 0.0 && a[1] <= 180.0,
        "proper Euler middle angle in [0, 180]"
    );
}

#[test]
fn quat_to_euler_with_negative_values_after_flags() {
    // a non-unit, negative-leading quaternion: normalized and sign-canonicalized
    let v = json(&["convert", "--quat", "-0.5,0.5,0.5,0.5", "--json"]);
    let q = quat(&v["quat"]);
    assert!(same_rotation(
        q,
        DQuat::from_xyzw(0.5, 0.5, 0.5, -0.5),
        1e-15
    ));
    assert!(v["quat"][0].as_f64().unwrap() >= 0.0);
    assert_eq!(v["euler"]["order"], "ZYX");
    // this one is gimbal-locked in ZYX (it maps x→z, y→x, z→y): the angles must still rebuild
    // the rotation (checked with glam), with the third angle 0 by convention
    let a = nums(&v["euler"]["angles_deg"]);
    let rebuilt = DMat3::from_euler(EulerRot::ZYX, deg(a[0]), deg(a[1]), deg(a[2]));
    assert!(
        rebuilt.abs_diff_eq(
            DMat3::from_quat(DQuat::from_xyzw(0.5, 0.5, 0.5, -0.5)),
            1e-12
        ),
        "{a:?}"
    );
    assert!((a[1] + 90.0).abs() < 1e-9 && a[2] == 0.0, "{a:?}");
    assert_eq!(v["gimbal_lock"]["locked"], true);
    assert_eq!(v["gimbal_lock"]["coupling"], "sum");
    // a generic one: the same angles as glam's to_euler
    let g = DQuat::from_xyzw(0.1, -0.7, 0.3, 0.6).normalize();
    let spec = format!("{},{},{},{}", g.w, g.x, g.y, g.z);
    let v = json(&["convert", "--quat", &spec, "--json"]);
    let a = nums(&v["euler"]["angles_deg"]);
    let (z, y, x) = g.to_euler(EulerRot::ZYX);
    for (ours, theirs) in a.iter().zip([z, y, x]) {
        assert!((ours - theirs.to_degrees()).abs() < 1e-9, "{a:?}");
    }
    // not unit: normalized
    let v = json(&["convert", "--quat", "2,0,0,2", "--json"]);
    assert!(same_rotation(
        quat(&v["quat"]),
        DQuat::from_rotation_z(deg(90.0)),
        1e-15
    ));
    let a = nums(&v["euler"]["angles_deg"]);
    assert!((a[0] - 90.0).abs() < 1e-12 && a[1].abs() < 1e-12 && a[2].abs() < 1e-12);
}

#[test]
fn matrix_to_quat_for_a_half_turn() {
    // 180° about (1, 1, 0)/√2: R = 2nnᵀ − I
    let v = json(&["convert", "--matrix", "0,1,0,1,0,0,0,0,-1", "--json"]);
    let q = quat(&v["quat"]);
    let want = DQuat::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), std::f64::consts::PI);
    assert!(same_rotation(q, want, 1e-15), "{q:?}");
    assert!(q.w.abs() < 1e-15);
    assert!(q.x > 0.0, "w = 0: first nonzero component positive");
    assert!((v["axis_angle"]["angle_deg"].as_f64().unwrap() - 180.0).abs() < 1e-12);
    // and the half turn about x, given with 1e-17 noise and +1 written with a plus sign
    let v = json(&[
        "convert",
        "--matrix",
        "+1,0,0,0,-1,1e-17,0,-1e-17,-1",
        "--json",
    ]);
    assert!(same_rotation(
        quat(&v["quat"]),
        DQuat::from_rotation_x(std::f64::consts::PI),
        1e-15
    ));
    assert_eq!(v["input"], "matrix");
}

#[test]
fn axis_angle_input_and_radians() {
    let v = json(&["convert", "--axis-angle", "0,0,2:90", "--json"]);
    assert!(same_rotation(
        quat(&v["quat"]),
        DQuat::from_rotation_z(deg(90.0)),
        1e-15
    ));
    let v = json(&[
        "convert",
        "--axis-angle",
        "1,2,3:1.25",
        "--radians",
        "--json",
    ]);
    let want = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 1.25);
    assert!(same_rotation(quat(&v["quat"]), want, 1e-15));
    assert!(
        (v["axis_angle"]["angle_deg"].as_f64().unwrap() - 1.25f64.to_degrees()).abs() < 1e-12,
        "degrees even with --radians"
    );
    assert!((v["axis_angle"]["angle_rad"].as_f64().unwrap() - 1.25).abs() < 1e-14);
    let v = json(&[
        "convert",
        "--euler",
        "ZYX:0.5,0.25,-0.75",
        "--radians",
        "--json",
    ]);
    let want = DMat3::from_euler(EulerRot::ZYX, 0.5, 0.25, -0.75);
    assert!(matrix(&v["matrix"]).abs_diff_eq(want, 1e-12));
    let a = nums(&v["euler"]["angles_deg"]);
    assert!((a[0] - 0.5f64.to_degrees()).abs() < 1e-12);
    let r = nums(&v["euler"]["angles_rad"]);
    assert!((r[2] + 0.75).abs() < 1e-15);
}

#[test]
fn gimbal_lock_is_reported_for_the_middle_angle_only() {
    let v = json(&["convert", "--euler", "ZYX:10,90,20", "--json"]);
    let g = &v["gimbal_lock"];
    assert_eq!(g["locked"], true);
    assert_eq!(nums(&g["coupled"]), vec![0.0, 2.0]);
    assert_eq!(g["coupled_axes"], serde_json::json!(["Z", "X"]));
    assert_eq!(g["coupling"], "difference");
    assert!(g["margin_deg"].as_f64().unwrap() < 1e-9);
    let v = json(&["convert", "--euler", "ZYX:90,0,90", "--json"]);
    assert_eq!(v["gimbal_lock"]["locked"], false);
    let v = json(&["convert", "--euler", "ZXZ:10,0,20", "--json"]);
    assert_eq!(v["gimbal_lock"]["locked"], true);
    // converting a locked rotation: third angle 0, the coupled turn in the first
    let v = json(&[
        "convert",
        "--euler",
        "ZYX:10,90,20",
        "--to-order",
        "ZYX",
        "--json",
    ]);
    let a = nums(&v["euler"]["angles_deg"]);
    assert!(
        (a[0] - (10.0 - 20.0)).abs() < 1e-9 && (a[1] - 90.0).abs() < 1e-9 && a[2] == 0.0,
        "{a:?}"
    );
}

#[test]
fn slerp_matches_glam() {
    let v = json(&[
        "slerp",
        "--from",
        "1,0,0,0",
        "--to",
        "0.7071067811865476,0,0.7071067811865476,0",
        "--t",
        "0.25",
        "--json",
    ]);
    let want = DQuat::IDENTITY.slerp(DQuat::from_rotation_y(deg(90.0)), 0.25);
    assert!(quat(&v["quat"]).abs_diff_eq(want, 1e-15));
    // shortest path even when the second is given with the other sign; --t -0 is a value
    let a = DQuat::from_rotation_x(0.3);
    let b = -DQuat::from_rotation_z(2.0);
    let s = |q: DQuat| format!("{},{},{},{}", q.w, q.x, q.y, q.z);
    for t in ["0.6", "-0", "1"] {
        let v = json(&["slerp", "--from", &s(a), "--to", &s(b), "--t", t, "--json"]);
        let want = a.slerp(b, t.parse().unwrap());
        assert!(same_rotation(quat(&v["quat"]), want, 1e-12), "t = {t}");
    }
    // --long goes the other way round
    let quarter = "0.7071067811865476,0,0,0.7071067811865476"; // +90° about z
    let v = json(&[
        "slerp", "--from", "1,0,0,0", "--to", quarter, "--t", "0.5", "--long", "--json",
    ]);
    let q = quat(&v["quat"]);
    assert!(
        same_rotation(q, DQuat::from_rotation_z(deg(-135.0)), 1e-12),
        "{q:?}"
    );
    assert_eq!(v["arc"], "long");
    let v = json(&[
        "slerp", "--from", "1,0,0,0", "--to", quarter, "--t", "0.5", "--json",
    ]);
    assert!(same_rotation(
        quat(&v["quat"]),
        DQuat::from_rotation_z(deg(45.0)),
        1e-12
    ));
    // inputs are normalized
    let v = json(&[
        "slerp", "--from", "2,0,0,0", "--to", "0,0,0,3", "--t", "0.5", "--json",
    ]);
    assert!(same_rotation(
        quat(&v["quat"]),
        DQuat::from_rotation_z(deg(90.0)),
        1e-12
    ));
}

#[test]
fn quat_algebra_is_raw() {
    let v = json(&["quat", "mul", "1,2,3,4", "-0.5,0.5,-1,2", "--json"]);
    let want = DQuat::from_xyzw(2.0, 3.0, 4.0, 1.0) * DQuat::from_xyzw(0.5, -1.0, 2.0, -0.5);
    assert!(quat(&v["result"]).abs_diff_eq(want, 1e-12));
    let v = json(&["quat", "mul", "0,1,0,0", "0,0,1,0", "--json"]);
    assert_eq!(nums(&v["result"]), vec![0.0, 0.0, 0.0, 1.0], "ij = k");
    let v = json(&["quat", "conj", "1,2,3,4", "--json"]);
    assert_eq!(nums(&v["result"]), vec![1.0, -2.0, -3.0, -4.0]);
    let v = json(&["quat", "inv", "1,2,3,4", "--json"]);
    // (glam's `inverse` assumes a unit quaternion, so build q*/|q|² from glam's parts)
    let g = DQuat::from_xyzw(2.0, 3.0, 4.0, 1.0);
    let want = g.conjugate() * (1.0 / g.length_squared());
    assert!(quat(&v["result"]).abs_diff_eq(want, 1e-15));
    let v = json(&["quat", "norm", "1,2,3,4", "--json"]);
    assert!((v["result"].as_f64().unwrap() - 30f64.sqrt()).abs() < 1e-15);
    let v = json(&["quat", "mul", "--json", "-1,0,0,0", "-1,0,0,0"]);
    assert_eq!(nums(&v["result"]), vec![1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn readable_output_without_json() {
    let o = rotlab(&["convert", "--euler", "ZYX:30,45,60"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(
        o.stdout.contains("quaternion")
            && o.stdout.contains("matrix")
            && o.stdout.contains("gimbal lock")
    );
    assert!(serde_json::from_str::<Value>(o.stdout.trim()).is_err());
    let o = rotlab(&["quat", "norm", "3,4,0,0"]);
    assert_eq!(o.code, 0);
    assert!(o.stdout.contains('5'));
    let o = rotlab(&[
        "slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t", "0.5",
    ]);
    assert_eq!(o.code, 0);
}
