//! The Converter: agrees with `rotlab convert`, refuses bad text, orthonormalizes.

use crate::common::*;
use rotlab::lessons::converter;
use rotmath::{Mat3, Quat};
use serde_json::{json, Value};

// ---------------------------------------------------------------------------------------------
// converter

fn run_cli(args: &[&str]) -> Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(args)
        .output()
        .expect("run rotlab");
    assert!(
        out.status.success(),
        "rotlab {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

fn cli_quat_and_matrix(v: &Value) -> (Quat<f64>, Mat3<f64>) {
    let q = f64s(&v["quat"]);
    let rows: Vec<Vec<f64>> = v["matrix"].as_array().unwrap().iter().map(f64s).collect();
    let m = Mat3::from_rows([
        [rows[0][0], rows[0][1], rows[0][2]],
        [rows[1][0], rows[1][1], rows[1][2]],
        [rows[2][0], rows[2][1], rows[2][2]],
    ]);
    (Quat::new(q[0], q[1], q[2], q[3]), m)
}

#[test]
fn converter_agrees_with_rotlab_convert() {
    use converter::{convert_input, ConverterInput, InputKind, QuatOrder};
    let cases: Vec<(Vec<&str>, ConverterInput)> = vec![
        (
            vec!["convert", "--euler", "ZYX:30,45,60", "--json"],
            ConverterInput::default(),
        ),
        (
            vec![
                "convert",
                "--euler",
                "XZX:10,-120,200",
                "--extrinsic",
                "--json",
            ],
            ConverterInput {
                euler_text: "10 -120 200".into(),
                euler_order: rotmath::EulerOrder::XZX,
                euler_frame: rotmath::Frame::Extrinsic,
                out_order: rotmath::EulerOrder::XZX,
                out_frame: rotmath::Frame::Extrinsic,
                ..ConverterInput::default()
            },
        ),
        (
            vec!["convert", "--quat", "-0.5,0.5,0.5,0.5", "--json"],
            ConverterInput {
                kind: InputKind::Quaternion,
                quat_text: "[0.5, 0.5, 0.5, -0.5]".into(),
                quat_order: QuatOrder::WLast,
                ..ConverterInput::default()
            },
        ),
        (
            vec!["convert", "--axis-angle", "1,1,1:120", "--json"],
            ConverterInput {
                kind: InputKind::AxisAngle,
                ..ConverterInput::default()
            },
        ),
        (
            vec!["convert", "--matrix", "0,-1,0,1,0,0,0,0,1", "--json"],
            ConverterInput {
                kind: InputKind::Matrix,
                ..ConverterInput::default()
            },
        ),
    ];
    for (args, input) in cases {
        let cli = run_cli(&args);
        let (q, m) = cli_quat_and_matrix(&cli);
        let conv = convert_input(&input).unwrap();
        for (a, b) in q.to_array().iter().zip(conv.quat.to_array()) {
            assert!(
                (a - b).abs() < 1e-12,
                "{args:?}: quat {q:?} vs {:?}",
                conv.quat
            );
        }
        assert!(m.max_abs_diff(&conv.matrix) < 1e-12, "{args:?}: matrix");
        let angles = f64s(&cli["euler"]["angles_deg"]);
        if input.kind == InputKind::Euler {
            for (a, b) in angles.iter().zip(conv.euler.angles_deg()) {
                assert!((a - b).abs() < 1e-9, "{args:?}: euler");
            }
        }
    }
}

#[test]
fn converter_shows_every_form_of_the_default_rotation() {
    let h = app("converter", DESKTOP, false);
    // The default input, intrinsic ZYX (30°, 45°, 60°) = Rz(30°)·Ry(45°)·Rx(60°), built by glam.
    let deg = f64::to_radians;
    let q = glam::DQuat::from_rotation_z(deg(30.0))
        * glam::DQuat::from_rotation_y(deg(45.0))
        * glam::DQuat::from_rotation_x(deg(60.0));
    let q = if q.w < 0.0 { -q } else { q };
    let f = |v: f64| fixed(v, 6);
    assert_shows(
        &h,
        &format!("({}, {}, {}, {})", f(q.w), f(q.x), f(q.y), f(q.z)),
    );
    assert_shows(
        &h,
        &format!("({}, {}, {}, {})", f(q.x), f(q.y), f(q.z), f(q.w)),
    );
    assert_shows(&h, &format!("angle {}°", f(2.0 * q.w.acos().to_degrees())));
    let m = glam::DMat3::from_quat(q);
    for r in 0..3 {
        for c in 0..3 {
            assert_shows(&h, &f(m.col(c)[r]));
        }
    }
    let conv = converter::convert_input(&converter::ConverterInput::default()).unwrap();
    let q = conv.quat;
    assert_shows(&h, "ZYX intrinsic: (30.000000°, 45.000000°, 60.000000°)");
    let texts = converter::copy_texts(&conv);
    let three = &texts.iter().find(|(l, _)| *l == "Copy three.js").unwrap().1;
    assert_eq!(
        three,
        &format!("new THREE.Quaternion({}, {}, {}, {})", q.x, q.y, q.z, q.w)
    );
    let scipy = &texts.iter().find(|(l, _)| *l == "Copy scipy").unwrap().1;
    assert!(scipy.starts_with("Rotation.from_quat([") && scipy.ends_with(&format!("{}])", q.w)));
}

#[test]
fn converter_rejects_bad_text_and_keeps_the_last_good_result() {
    let mut h = app("converter", DESKTOP, false);
    let good = converter::convert_input(&converter::ConverterInput {
        kind: converter::InputKind::Quaternion,
        ..Default::default()
    })
    .unwrap()
    .quat;
    assert_eq!((good.w, good.x, good.y, good.z), (0.5, 0.5, 0.5, 0.5));
    let w_first = "(0.500000, 0.500000, 0.500000, 0.500000)";
    click(&mut h, "Quaternion");
    assert_eq!(state(&h)["kind"], json!("Quaternion"));
    for (text, message) in [
        ("nan, 0, 0, 0", "Quaternion: NaN is not allowed"),
        ("0, 0, 0, 0", "the quaternion is zero"),
        ("1 2 3", "expected 4 numbers, found 3"),
        ("1, 2, x, 4", "'x' is not a number"),
        ("inf 0 0 0", "Quaternion: infinity is not allowed"),
        (
            "1e999 0 0 0",
            "'1e999' overflows (too large for a 64-bit float)",
        ),
    ] {
        set_text(&mut h, "Quaternion text", text);
        assert_eq!(state(&h)["quat_text"], json!(text));
        assert_shows(&h, message);
        assert_shows(&h, "showing the last valid one");
        assert_shows(&h, w_first);
    }
    set_text(&mut h, "Quaternion text", "[0, 0, 0, 2]");
    assert_shows(&h, "(0.000000, 0.000000, 0.000000, 1.000000)");
    assert_shows(&h, "You typed |q| = 2");
}

#[test]
fn converter_orthonormalizes_a_nearly_orthonormal_matrix() {
    let mut h = app("converter", DESKTOP, false);
    click(&mut h, "Matrix");
    set_text(&mut h, "Matrix text", "1 0 0\n0 1 0\n0 0 1.01");
    assert_shows(&h, "not orthonormal");
    assert_shows(
        &h,
        "It is close to a rotation (orthonormality error below 0.1 and det > 0).",
    );
    click(&mut h, "Orthonormalize");
    let text = state(&h)["matrix_text"].as_str().unwrap().to_owned();
    let input = converter::ConverterInput {
        kind: converter::InputKind::Matrix,
        matrix_text: text,
        ..Default::default()
    };
    let conv = converter::convert_input(&input).expect("orthonormalized matrix is a rotation");
    assert!(conv.matrix.max_abs_diff(&Mat3::IDENTITY) < 1e-12);
    assert!(!shows(&h, "not orthonormal"));
    // A shear is snapped to its nearest rotation, not to Gram–Schmidt's (which would give the
    // identity): for [[1, s], [0, 1]] the polar factor turns by θ with tan θ = s/2 (by hand).
    set_text(&mut h, "Matrix text", "1 0.05 0\n0 1 0\n0 0 1");
    click(&mut h, "Orthonormalize");
    let text = state(&h)["matrix_text"].as_str().unwrap().to_owned();
    let conv = converter::convert_input(&converter::ConverterInput {
        kind: converter::InputKind::Matrix,
        matrix_text: text,
        ..Default::default()
    })
    .expect("the nearest rotation is a rotation");
    let theta = (0.05f64 / 2.0).atan();
    let want = Mat3::from_rows([
        [theta.cos(), theta.sin(), 0.0],
        [-theta.sin(), theta.cos(), 0.0],
        [0.0, 0.0, 1.0],
    ]);
    assert!(conv.matrix.max_abs_diff(&want) < 1e-12, "{:?}", conv.matrix);
    // a mirror gets no such button
    set_text(&mut h, "Matrix text", "1 0 0 0 1 0 0 0 -1");
    assert_shows(&h, "determinant");
    assert!(!has_label(&h, "Orthonormalize"));
}

#[test]
fn converter_warns_at_gimbal_lock_and_explains_minus_q() {
    let mut h = app("converter", DESKTOP, false);
    set_state(
        &mut h,
        serde_json::to_value(converter::ConverterInput::gimbal_lock()).unwrap(),
    )
    .unwrap();
    assert_shows(&h, "Gimbal lock in these angles");
    click(&mut h, "Copy three.js");
    assert_shows(&h, "Copied: three.js");
    assert_shows(&h, "−q (all four signs flipped) is the same rotation");
}
