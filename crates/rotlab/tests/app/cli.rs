//! CLI tests: run the real `rotlab` binary and check its answers against glam (an independent
//! implementation); that bad input exits 2 with a one-line `error: ` message and a usage error
//! with clap's message; `--help`, `--version`, `--flag=value`, suggestions, completions; and
//! status 1 for a runtime failure. Rendering for real is in `cli_headless.rs`.

use std::process::Command;

use glam::{DMat3, DQuat, DVec3, EulerRot};
use serde_json::Value;

struct Out {
    code: i32,
    stdout: String,
    stderr: String,
}

fn rotlab(args: &[&str]) -> Out {
    let o = Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(args)
        .output()
        .expect("run rotlab");
    Out {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    }
}

fn json(args: &[&str]) -> Value {
    let o = rotlab(args);
    assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
    assert_eq!(
        o.stdout.trim().lines().count(),
        1,
        "one JSON object on one line"
    );
    serde_json::from_str(o.stdout.trim()).unwrap_or_else(|e| panic!("{args:?}: {e}: {}", o.stdout))
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("not a number: {x}")))
        .collect()
}

fn matrix(v: &Value) -> DMat3 {
    let r: Vec<Vec<f64>> = v.as_array().unwrap().iter().map(nums).collect();
    assert_eq!(r.len(), 3);
    DMat3::from_cols_array_2d(&[
        [r[0][0], r[1][0], r[2][0]],
        [r[0][1], r[1][1], r[2][1]],
        [r[0][2], r[1][2], r[2][2]],
    ])
}

fn quat(v: &Value) -> DQuat {
    let q = nums(v);
    assert_eq!(q.len(), 4);
    DQuat::from_xyzw(q[1], q[2], q[3], q[0])
}

fn same_rotation(a: DQuat, b: DQuat, tol: f64) -> bool {
    a.abs_diff_eq(b, tol) || a.abs_diff_eq(-b, tol)
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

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

/// Bad numbers and impossible rotations: rotmath's strict parser and checks run after clap, so
/// the message is one line `error: ...` naming the flag, exit status 2, nothing on stdout.
#[test]
fn bad_input_exits_2_with_a_one_line_error() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["convert", "--euler", "ZYX:30,45", "--json"],
            "--euler needs 3 comma-separated numbers (ORDER:A,B,C), got 2",
        ),
        (
            &["convert", "--euler", "ZYX:30,45,60,1"],
            "--euler needs 3 comma-separated numbers (ORDER:A,B,C), got 4",
        ),
        (
            &["convert", "--euler", "ZYX:30,NaN,60"],
            "--euler: NaN is not allowed",
        ),
        (
            &["convert", "--euler", "ZYX:30,inf,60"],
            "--euler: infinity is not allowed",
        ),
        (
            &["convert", "--euler", "ZYX:30,1e999,60"],
            "--euler: '1e999' overflows",
        ),
        (
            &["convert", "--euler", "ZZY:30,45,60"],
            "--euler: unknown Euler order 'ZZY'",
        ),
        (
            &["convert", "--euler", "ABC:30,45,60"],
            "--euler: unknown Euler order 'ABC'",
        ),
        (
            &["convert", "--euler", "30,45,60"],
            "--euler expects ORDER:A,B,C (e.g. ZYX:30,45,60), got '30,45,60'",
        ),
        (
            &["convert", "--euler", "ZYX:30,,60"],
            "--euler: a number is missing",
        ),
        (
            &["convert", "--euler", "ZYX:thirty,45,60"],
            "--euler: 'thirty' is not a number",
        ),
        (
            &["convert", "--euler=ZYX:1,2,3\n4"],
            "--euler: '3 4' is not a number",
        ),
        (
            &["convert", "--axis-angle", "0,0,0:90"],
            "--axis-angle: the rotation axis is the zero vector",
        ),
        (
            &["convert", "--axis-angle", "0,0,1"],
            "--axis-angle expects X,Y,Z:ANGLE",
        ),
        (&["convert", "--quat", "0,0,0,0"], "--quat: the quaternion is zero"),
        (
            &["convert", "--quat", "1,0,0"],
            "--quat needs 4 comma-separated numbers (W,X,Y,Z), got 3",
        ),
        (
            &["convert", "--quat", "1,0,0,-inf"],
            "--quat: infinity is not allowed",
        ),
        (
            &["convert", "--quat", "--json"],
            "--quat needs 4 comma-separated numbers (W,X,Y,Z), got 1",
        ),
        (
            &["convert", "--matrix", "2,0,0,0,2,0,0,0,2"],
            "--matrix: the matrix is not a rotation: its columns are not orthonormal",
        ),
        (
            &["convert", "--matrix", "-1,0,0,0,1,0,0,0,1"],
            "--matrix: the matrix is not a rotation: its determinant is -1.000000",
        ),
        (
            &["convert", "--matrix", "1,0,0,0,1,0,0,0"],
            "--matrix needs 9 comma-separated numbers (M00,M01,M02,M10,M11,M12,M20,M21,M22, row by row), got 8",
        ),
        (
            &["convert", "--euler", "ZYX:1,2,3", "--to-order", "XX"],
            "--to-order: unknown Euler order 'XX'",
        ),
        (
            &[
                "slerp", "--from", "0,0,0,0", "--to", "0,1,0,0", "--t", "0.5",
            ],
            "--from: the quaternion is zero",
        ),
        (
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t", "nan",
            ],
            "--t: NaN is not allowed",
        ),
        (
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t", "-inf",
            ],
            "--t: infinity is not allowed",
        ),
        (
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t", "--json",
            ],
            "--t: '--json' is not a number",
        ),
        (&["quat", "inv", "0,0,0,0"], "inv: the quaternion is zero"),
        (
            &["quat", "mul", "1e300,0,0,0", "1e300,0,0,0"],
            "the result overflows (too large for a 64-bit float)",
        ),
        (
            &["quat", "norm", "1,2,3"],
            "P needs 4 comma-separated numbers (W,X,Y,Z), got 3",
        ),
        (
            &["quat", "mul", "1,0,0,0", "-1,0,0"],
            "Q needs 4 comma-separated numbers (W,X,Y,Z), got 3",
        ),
    ];
    for (args, want) in cases {
        let o = rotlab(args);
        assert_eq!(
            o.code, 2,
            "{args:?} should exit 2; stdout {} stderr {}",
            o.stdout, o.stderr
        );
        let lines: Vec<&str> = o.stderr.trim_end().lines().collect();
        assert_eq!(lines.len(), 1, "{args:?}: one line: {}", o.stderr);
        assert!(
            lines[0].starts_with(&format!("error: {want}")),
            "{args:?}: the line should start with 'error: {want}': {}",
            lines[0]
        );
        assert!(o.stdout.is_empty(), "{args:?}");
    }
}

/// Usage errors are clap's: status 2, nothing on stdout, the first line `error: ...` says what
/// is wrong, a later line names what is missing where clap lists it, then clap's usage line.
#[test]
fn usage_errors_exit_2_with_claps_message() {
    let all_inputs =
        "<--euler <ORDER:A,B,C>|--quat <W,X,Y,Z>|--axis-angle <X,Y,Z:ANGLE>|--matrix <M00,...,M22>>";
    let missing = "error: the following required arguments were not provided:";
    let cases: Vec<(&[&str], &str, Option<String>)> = vec![
        (
            &["convert", "--euler", "ZYX:1,2,3", "--quat", "1,0,0,0"],
            "error: the argument '--euler <ORDER:A,B,C>' cannot be used with '--quat <W,X,Y,Z>'",
            None,
        ),
        (&["convert"], missing, Some(format!("  {all_inputs}"))),
        (&["convert", "--json"], missing, Some(format!("  {all_inputs}"))),
        (
            &["convert", "--euler"],
            "error: a value is required for '--euler <ORDER:A,B,C>' but none was supplied",
            None,
        ),
        (
            &["convert", "--euler", "ZYX:1,2,3", "--frobnicate"],
            "error: unexpected argument '--frobnicate' found",
            None,
        ),
        (
            &["convert", "--euler", "ZYX:1,2,3", "--euler", "ZYX:1,2,3"],
            "error: the argument '--euler <ORDER:A,B,C>' cannot be used multiple times",
            None,
        ),
        (
            &["convert", "stray"],
            "error: unexpected argument 'stray' found",
            None,
        ),
        (
            &["slerp", "--from", "1,0,0,0", "--to", "0,1,0,0"],
            missing,
            Some("  --t <T>".into()),
        ),
        (
            &["slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t"],
            "error: a value is required for '--t <T>' but none was supplied",
            None,
        ),
        (&["quat", "mul", "1,0,0,0"], missing, Some("  <Q>".into())),
        (
            &["quat", "conj", "1,0,0,0", "1,0,0,0"],
            "error: unexpected argument '1,0,0,0' found",
            None,
        ),
        (
            &["quat", "pow", "1,0,0,0"],
            "error: unrecognized subcommand 'pow'",
            None,
        ),
        (
            &["quat"],
            "error: 'rotlab quat' requires a subcommand but one was not provided",
            Some("  [subcommands: mul, conj, inv, norm]".into()),
        ),
        (
            &["render", "--lesson", "slerp"],
            missing,
            Some("  --out <FILE.png>".into()),
        ),
        (
            &["render", "--lesson", "slerp", "--out", "x.txt"],
            "error: invalid value 'x.txt' for '--out <FILE.png>': must name a .png file",
            None,
        ),
        (
            &["render", "--lesson", "slerp", "--size", "10x10", "--out", "x.png"],
            "error: invalid value '10x10' for '--size <WxH>': must be WIDTHxHEIGHT with each from 200 to 8192, e.g. 1280x800",
            None,
        ),
        (
            &["--theme", "blue"],
            "error: invalid value 'blue' for '--theme <THEME>'",
            Some("  [possible values: light, dark]".into()),
        ),
        (
            &["frobnicate"],
            "error: unrecognized subcommand 'frobnicate'",
            None,
        ),
        (
            &["--lesson", "slerp", "convert", "--quat", "1,0,0,0"],
            "error: the subcommand 'convert' cannot be used with '--lesson <NAME>'",
            None,
        ),
        (
            &["completions", "tcsh"],
            "error: invalid value 'tcsh' for '<SHELL>'",
            None,
        ),
        (
            &["convert", "--t=1"],
            "error: unexpected argument '--t' found",
            None,
        ),
    ];
    for (args, first, line) in &cases {
        let o = rotlab(args);
        assert_eq!(o.code, 2, "{args:?}: stderr {}", o.stderr);
        assert!(o.stdout.is_empty(), "{args:?}: {}", o.stdout);
        let lines: Vec<&str> = o.stderr.lines().collect();
        assert_eq!(lines.first(), Some(first), "{args:?}: {}", o.stderr);
        if let Some(line) = line {
            assert!(
                lines.contains(&line.as_str()),
                "{args:?}: no line '{line}' in {}",
                o.stderr
            );
        }
        assert!(
            o.stderr.contains("For more information, try '--help'."),
            "{args:?}: {}",
            o.stderr
        );
        assert!(!o.stderr.contains("panicked"), "{args:?}: {}", o.stderr);
    }
}

/// "Did you mean": clap's tip line for a misspelt flag, subcommand, and lesson name.
#[test]
fn misspellings_get_a_suggestion() {
    let cases: &[(&[&str], &str, &str)] = &[
        (
            &["convert", "--jsn", "--euler", "ZYX:1,2,3"],
            "error: unexpected argument '--jsn' found",
            "  tip: a similar argument exists: '--json'",
        ),
        (
            &["slerp", "--form", "1,0,0,0", "--to", "0,1,0,0", "--t", "1"],
            "error: unexpected argument '--form' found",
            "  tip: a similar argument exists: '--from'",
        ),
        (
            &["render", "--lesson", "gimbal-lock", "--sise", "640x400"],
            "error: unexpected argument '--sise' found",
            "  tip: a similar argument exists: '--size'",
        ),
        (
            &["conver", "--euler", "ZYX:1,2,3"],
            "error: unrecognized subcommand 'conver'",
            "  tip: a similar subcommand exists: 'convert'",
        ),
        (
            &["render", "--lesson", "gimbal-lok", "--out", "x.png"],
            "error: invalid value 'gimbal-lok' for '--lesson <NAME>'",
            "  tip: a similar value exists: 'gimbal-lock'",
        ),
        (
            &["--lesson", "gimbal-lok"],
            "error: invalid value 'gimbal-lok' for '--lesson <NAME>'",
            "  tip: a similar value exists: 'gimbal-lock'",
        ),
    ];
    for (args, first, tip) in cases {
        let o = rotlab(args);
        assert_eq!(o.code, 2, "{args:?}: {}", o.stderr);
        let lines: Vec<&str> = o.stderr.lines().collect();
        assert_eq!(lines.first(), Some(first), "{args:?}: {}", o.stderr);
        assert!(lines.contains(tip), "{args:?}: no '{tip}' in {}", o.stderr);
    }
    // the lesson list comes from the app's registry
    let o = rotlab(&["--lesson", "nope"]);
    for id in rotlab::RotlabApp::lesson_ids() {
        assert!(o.stderr.contains(id), "{id} not offered: {}", o.stderr);
    }
}

/// `--help` of every subcommand: status 0, on stdout, names the subcommand's flags and shows
/// its example.
#[test]
fn every_subcommand_has_help_with_its_flags_and_an_example() {
    let cases: &[(&[&str], &[&str], &str)] = &[
        (
            &[],
            &[
                "--lesson <NAME>",
                "--theme <THEME>",
                "--version",
                "render",
                "convert",
                "slerp",
                "quat",
                "completions",
            ],
            "rotlab render --lesson slerp --out slerp.png",
        ),
        (
            &["render"],
            &[
                "--lesson <NAME>",
                "--size <WxH>",
                "--theme <THEME>",
                "--out <FILE.png>",
                "gimbal-lock",
            ],
            "rotlab render --lesson gimbal-lock --out gimbal.png",
        ),
        (
            &["convert"],
            &[
                "--euler <ORDER:A,B,C>",
                "--quat <W,X,Y,Z>",
                "--axis-angle <X,Y,Z:ANGLE>",
                "--matrix <M00,...,M22>",
                "--to-order <ORDER>",
                "--extrinsic",
                "--radians",
                "--json",
            ],
            "rotlab convert --euler ZYX:30,45,60 --json",
        ),
        (
            &["slerp"],
            &[
                "--from <W,X,Y,Z>",
                "--to <W,X,Y,Z>",
                "--t <T>",
                "--long",
                "--json",
            ],
            "rotlab slerp --from 1,0,0,0 --to 0,0,0,1 --t 0.5 --json",
        ),
        (
            &["quat"],
            &["mul", "conj", "inv", "norm", "--json"],
            "rotlab quat mul 0,1,0,0 0,0,1,0 --json",
        ),
        (
            &["quat", "mul"],
            &["<P>", "<Q>", "--json"],
            "rotlab quat mul 0,1,0,0 0,0,1,0",
        ),
        (
            &["quat", "conj"],
            &["<P>", "--json"],
            "rotlab quat conj 1,2,3,4 --json",
        ),
        (
            &["quat", "inv"],
            &["<P>", "--json"],
            "rotlab quat inv -1,2,-3,4",
        ),
        (
            &["quat", "norm"],
            &["<P>", "--json"],
            "rotlab quat norm 3,4,0,0",
        ),
        (
            &["completions"],
            &["<SHELL>", "bash", "zsh", "fish"],
            "rotlab completions bash >",
        ),
    ];
    for (sub, flags, example) in cases {
        for help in ["--help", "-h"] {
            let mut args = sub.to_vec();
            args.push(help);
            let o = rotlab(&args);
            assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
            assert!(o.stderr.is_empty(), "{args:?}: {}", o.stderr);
            let usage = format!("Usage: rotlab {}", sub.join(" "));
            assert!(
                o.stdout.contains(usage.trim_end()),
                "{args:?}: {}",
                o.stdout
            );
            for flag in *flags {
                assert!(
                    o.stdout.contains(flag),
                    "{args:?}: no {flag} in {}",
                    o.stdout
                );
            }
            assert!(o.stdout.contains("Example"), "{args:?}: {}", o.stdout);
            assert!(
                o.stdout.contains(example),
                "{args:?}: no '{example}' in {}",
                o.stdout
            );
        }
    }
    // `rotlab help SUB` is the same page as `rotlab SUB --help`
    assert_eq!(
        rotlab(&["help", "convert"]).stdout,
        rotlab(&["convert", "--help"]).stdout
    );
}

#[test]
fn version_prints_the_crate_version() {
    for flag in ["--version", "-V"] {
        let o = rotlab(&[flag]);
        assert_eq!(o.code, 0, "{}", o.stderr);
        assert_eq!(
            o.stdout,
            format!("rotlab {}\n", env!("CARGO_PKG_VERSION")),
            "{flag}"
        );
    }
}

/// `--flag=value` means `--flag value`, also for values that start with a minus sign.
#[test]
fn flag_equals_value_is_the_same_as_two_arguments() {
    let pairs: &[(&[&str], &[&str])] = &[
        (
            &[
                "convert",
                "--euler=ZYX:30,45,60",
                "--to-order=zxz",
                "--json",
            ],
            &[
                "convert",
                "--euler",
                "ZYX:30,45,60",
                "--to-order",
                "zxz",
                "--json",
            ],
        ),
        (
            &["convert", "--quat=-0.5,0.5,0.5,0.5", "--json"],
            &["convert", "--quat", "-0.5,0.5,0.5,0.5", "--json"],
        ),
        (
            &["convert", "--axis-angle=0,0,1:-90"],
            &["convert", "--axis-angle", "0,0,1:-90"],
        ),
        (
            &["convert", "--matrix=1,0,0,0,0,-1,0,1,0"],
            &["convert", "--matrix", "1,0,0,0,0,-1,0,1,0"],
        ),
        (
            &[
                "slerp",
                "--from=1,0,0,0",
                "--to=0,0,0,-1",
                "--t=-0",
                "--json",
            ],
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,0,0,-1", "--t", "-0", "--json",
            ],
        ),
        (
            &["slerp", "--from=1,0,0,0", "--to=0,0,0,1", "--t=-0.25"],
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,0,0,1", "--t", "-0.25",
            ],
        ),
    ];
    for (eq, apart) in pairs {
        let (a, b) = (rotlab(eq), rotlab(apart));
        assert_eq!(a.code, 0, "{eq:?}: {}", a.stderr);
        assert!(!a.stdout.is_empty());
        assert_eq!(a.stdout, b.stdout, "{eq:?} vs {apart:?}");
    }
    let v = json(&[
        "slerp",
        "--from=1,0,0,0",
        "--to=0,0,0,1",
        "--t=-0.25",
        "--json",
    ]);
    assert_eq!(v["t"], -0.25);
    // and for render's flags: a bad value is named as clap saw it
    let o = rotlab(&["render", "--lesson=slerp", "--size=9x9", "--out=x.png"]);
    assert_eq!(o.code, 2);
    assert!(
        o.stderr
            .starts_with("error: invalid value '9x9' for '--size <WxH>'"),
        "{}",
        o.stderr
    );
}

#[test]
fn completions_for_bash_zsh_and_fish() {
    for shell in ["bash", "zsh", "fish"] {
        let o = rotlab(&["completions", shell]);
        assert_eq!(o.code, 0, "{shell}: {}", o.stderr);
        assert!(o.stdout.len() > 500, "{shell}: {}", o.stdout);
        for word in ["rotlab", "convert", "render", "axis-angle"] {
            assert!(o.stdout.contains(word), "{shell}: no {word}");
        }
    }
    let bash = rotlab(&["completions", "bash"]).stdout;
    assert!(
        bash.contains("complete -F _rotlab"),
        "a bash completion: {bash}"
    );
    let zsh = rotlab(&["completions", "zsh"]).stdout;
    assert!(zsh.starts_with("#compdef rotlab"), "a zsh completion");
    let fish = rotlab(&["completions", "fish"]).stdout;
    assert!(fish.contains("complete -c rotlab"), "a fish completion");
}

/// Status 1 for what the machine cannot do, 2 for what the user typed: checked without a GPU.
#[test]
fn runtime_failures_exit_1_usage_errors_exit_2() {
    let o = rotlab(&[
        "render",
        "--lesson",
        "gimbal-lock",
        "--out",
        "/nonexistent-dir/x.png",
    ]);
    assert_eq!(o.code, 1, "{}", o.stderr);
    assert_eq!(
        o.stderr,
        "error: could not write /nonexistent-dir/x.png: the folder /nonexistent-dir does not exist\n"
    );
    // no adapter: a backend this build has none of (Metal on Linux/Windows, DX12 elsewhere)
    let none = if cfg!(target_os = "macos") {
        "dx12"
    } else {
        "metal"
    };
    let o = Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(["render", "--lesson", "slerp", "--out"])
        .arg(std::env::temp_dir().join("rotlab-no-adapter.png"))
        .env("WGPU_BACKEND", none)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with("error: could not start a GPU device for offscreen rendering: "),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    // the same render with a usage error is 2, before any GPU work
    let o = rotlab(&[
        "render",
        "--lesson",
        "gimbal-lock",
        "--out",
        "/nonexistent-dir/x.jpg",
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
}

/// Odd arguments never panic: each one succeeds or fails with status 2 and an `error: ` line.
#[test]
fn odd_arguments_never_panic() {
    let odd: &[&[&str]] = &[
        &["convert", "--euler", ":"],
        &["convert", "--euler", "ZYX:"],
        &["convert", "--euler", "ZYX:1,2,3:4"],
        &["convert", "--matrix", ",,,,,,,,"],
        &["convert", "--axis-angle", ":"],
        &["convert", "--euler", "ZYX:1e308,1e308,1e308"],
        &["convert", "--euler", "ZYX:1e308,0,0", "--radians"],
        &["convert", "--quat", "1e-320,0,0,0", "--json"],
        &["convert", "--quat", "1e308,1e308,1e308,1e308", "--json"],
        &[
            "slerp", "--from", "1,0,0,0", "--to", "-1,0,0,0", "--t", "0.5", "--long",
        ],
        &[
            "slerp", "--from", "1,0,0,0", "--to", "1,0,0,0", "--t", "1e308",
        ],
        &["quat", "inv", "1e-320,0,0,0"],
        &["quat", "norm", "1e308,1e308,1e308,1e308"],
        &["quat", "mul", "--", "-1,0,0,0", "-1,0,0,0"],
        &["convert", "--t=1"],
        &["convert", "--euler", "ZYX:1,2,3\n4"],
        &["convert", "--", "--euler", "ZYX:1,2,3"],
        &["--", "convert"],
        &["-"],
    ];
    for args in odd {
        let o = rotlab(args);
        assert!(
            o.code == 0 || o.code == 2,
            "{args:?}: status {} {}",
            o.code,
            o.stderr
        );
        assert!(!o.stderr.contains("panicked"), "{args:?}: {}", o.stderr);
        if o.code == 2 {
            assert!(o.stderr.starts_with("error: "), "{args:?}: {}", o.stderr);
        }
    }
}

/// `render --open`: a link that cannot be followed in full is bad input (status 2, one line
/// naming the part), found before any GPU starts; `--lesson` and `--open` are one or the other.
#[test]
fn render_open_refuses_a_link_it_cannot_follow() {
    let o = rotlab(&["render", "--open", "#slerp?v=1&t=7", "--out", "x.png"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr
            .starts_with("error: --open #slerp?v=1&t=7: Part of the link was not followed: t: "),
        "{}",
        o.stderr
    );
    let o = rotlab(&[
        "render",
        "--open",
        "https://example.org/#no-such-lesson",
        "--out",
        "x.png",
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(o.stderr.contains("no-such-lesson"), "{}", o.stderr);
    let o = rotlab(&["render", "--out", "x.png"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr.contains("--lesson") && o.stderr.contains("--open"),
        "{}",
        o.stderr
    );
    assert!(!std::path::Path::new("x.png").exists(), "nothing written");
}
