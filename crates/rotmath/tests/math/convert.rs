//! The conversion pipeline shared by `rotlab convert` and the Converter page, and its strict
//! number parser, checked against independent sources only: glam's own operations (matrices
//! built as explicit products of glam's `from_rotation_x/y/z`, glam's quaternions and
//! axis–angle) and literals derived by hand in the comments.

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

use glam::{DMat3, DQuat, DVec3};
use rotmath::{
    convert, parse_list, parse_number, AngleUnit, Conversion, EulerOrder, EulerTarget, Frame,
    ListError, ListSyntax, Mat3, NumberError, Quat, RotationInput, Vec3,
};

// ---------------------------------------------------------------------------------------------
// helpers: rotmath values as glam values, and glam's rotations as explicit products

fn dmat(m: &Mat3<f64>) -> DMat3 {
    let r = m.to_rows();
    DMat3::from_cols_array_2d(&[
        [r[0][0], r[1][0], r[2][0]],
        [r[0][1], r[1][1], r[2][1]],
        [r[0][2], r[1][2], r[2][2]],
    ])
}

fn dquat(q: Quat<f64>) -> DQuat {
    DQuat::from_xyzw(q.x, q.y, q.z, q.w)
}

fn same_rotation(a: DQuat, b: DQuat, tol: f64) -> bool {
    a.abs_diff_eq(b, tol) || a.abs_diff_eq(-b, tol)
}

fn rot(axis: char, t: f64) -> DMat3 {
    match axis {
        'X' => DMat3::from_rotation_x(t),
        'Y' => DMat3::from_rotation_y(t),
        _ => DMat3::from_rotation_z(t),
    }
}

/// Intrinsic `ABC:a,b,c` is `R_A(a)·R_B(b)·R_C(c)`; extrinsic (fixed A by a, then fixed B by b,
/// then fixed C by c) is `R_C(c)·R_B(b)·R_A(a)`. Built from glam's single-axis rotations.
fn product(order: &str, frame: Frame, rad: [f64; 3]) -> DMat3 {
    let ax: Vec<char> = order.chars().collect();
    let r: Vec<DMat3> = (0..3).map(|i| rot(ax[i], rad[i])).collect();
    match frame {
        Frame::Intrinsic => r[0] * r[1] * r[2],
        Frame::Extrinsic => r[2] * r[1] * r[0],
    }
}

const ORDERS: [&str; 12] = [
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
];

fn order(s: &str) -> EulerOrder {
    EulerOrder::parse(s).unwrap()
}

fn euler(o: &str, frame: Frame, angles: [f64; 3], unit: AngleUnit) -> RotationInput {
    RotationInput::Euler {
        order: order(o),
        frame,
        angles,
        unit,
    }
}

fn intrinsic(o: &str, angles: [f64; 3], unit: AngleUnit) -> RotationInput {
    euler(o, Frame::Intrinsic, angles, unit)
}

fn axis_angle(axis: [f64; 3], angle: f64, unit: AngleUnit) -> RotationInput {
    RotationInput::AxisAngle {
        axis: Vec3::from_array(axis),
        angle,
        unit,
    }
}

const ZYX_IN: EulerTarget = EulerTarget::Extract(EulerOrder::ZYX, Frame::Intrinsic);
const ZYX_TYPED: EulerTarget = EulerTarget::PreferTyped(EulerOrder::ZYX, Frame::Intrinsic);

fn run(input: RotationInput, target: EulerTarget) -> Conversion {
    convert(&input, target).unwrap_or_else(|e| panic!("{input:?}: {}", e.message))
}

/// Intrinsic `o` angles in degrees, reported in the order and frame typed.
fn as_typed(o: &str, deg: [f64; 3]) -> Conversion {
    run(
        intrinsic(o, deg, AngleUnit::Degrees),
        EulerTarget::PreferTyped(order(o), Frame::Intrinsic),
    )
}

/// Whether the conversion is glam's quarter turn about z.
fn is_quarter_turn_about_z(c: &Conversion) -> bool {
    same_rotation(dquat(c.quat), DQuat::from_rotation_z(FRAC_PI_2), 1e-15)
}

/// Checks everything that must hold for any conversion against glam: unit quaternion with
/// canonical sign, the matrix of that quaternion, axis–angle of that quaternion, and Euler
/// angles that rebuild the same matrix.
fn check_consistent(c: &Conversion) {
    let q = dquat(c.quat);
    assert!((q.length() - 1.0).abs() < 1e-14, "{q:?}");
    assert!(
        c.quat.w > 0.0
            || (c.quat.w == 0.0
                && [c.quat.x, c.quat.y, c.quat.z]
                    .iter()
                    .find(|v| **v != 0.0)
                    .is_some_and(|v| *v > 0.0)),
        "canonical sign: {q:?}"
    );
    assert!(dmat(&c.matrix).abs_diff_eq(DMat3::from_quat(q), 1e-14));
    let (axis, angle) = q.to_axis_angle();
    let axis = if angle > PI { -axis } else { axis };
    let angle = if angle > PI { 2.0 * PI - angle } else { angle };
    assert!((c.angle - angle).abs() < 1e-9, "{} vs {angle}", c.angle);
    if angle > 1e-9 {
        let a = DVec3::new(c.axis.x, c.axis.y, c.axis.z);
        assert!(a.abs_diff_eq(axis, 1e-9), "{a:?} vs {axis:?}");
    }
    let rv = c.rotvec;
    assert!(DVec3::new(rv.x, rv.y, rv.z)
        .abs_diff_eq(DVec3::new(c.axis.x, c.axis.y, c.axis.z) * c.angle, 1e-15));
    let e = c.euler;
    let rebuilt = product(&e.order.to_string(), e.frame, e.angles);
    assert!(rebuilt.abs_diff_eq(DMat3::from_quat(q), 1e-12), "{e:?}");
    for i in 0..3 {
        assert!((c.euler_deg[i] - e.angles[i].to_degrees()).abs() < 1e-9);
    }
}

// ---------------------------------------------------------------------------------------------
// numbers

#[test]
fn numbers_in_every_usual_form() {
    for (text, want) in [
        ("-0.5", -0.5),
        ("+1", 1.0),
        ("1e-17", 1e-17),
        (" 90 ", 90.0),
        ("\t.5\n", 0.5),
        ("2.", 2.0),
        ("-1E3", -1000.0),
        ("1e308", 1e308),
    ] {
        assert_eq!(parse_number(text), Ok(want), "{text:?}");
    }
    assert!(parse_number("-0").unwrap().is_sign_negative());
}

#[test]
fn nan_infinity_overflow_and_junk_are_refused_with_clear_messages() {
    for t in ["nan", "NaN", "-nan", " NAN "] {
        assert_eq!(parse_number(t), Err(NumberError::NaN), "{t}");
    }
    for t in ["inf", "-inf", "+Infinity", "INF"] {
        assert_eq!(parse_number(t), Err(NumberError::Infinite), "{t}");
    }
    assert_eq!(
        parse_number(" 1e999 "),
        Err(NumberError::Overflow("1e999".into()))
    );
    assert_eq!(
        parse_number("-1e999"),
        Err(NumberError::Overflow("-1e999".into()))
    );
    assert_eq!(parse_number(""), Err(NumberError::Empty));
    assert_eq!(parse_number("   "), Err(NumberError::Empty));
    for t in ["thirty", "1,5", "0x10", "1 2", "−1", "1e", "--1"] {
        assert_eq!(
            parse_number(t),
            Err(NumberError::NotANumber(t.trim().into())),
            "{t}"
        );
    }
    // the messages, word for word (they are what `rotlab convert` prints after `--flag: `)
    assert_eq!(NumberError::NaN.to_string(), "NaN is not allowed");
    assert_eq!(NumberError::Infinite.to_string(), "infinity is not allowed");
    let long = "9".repeat(70) + "x";
    for (text, message) in [
        (
            "1e999",
            "'1e999' overflows (too large for a 64-bit float)".to_owned(),
        ),
        ("", "a number is missing (empty value)".to_owned()),
        ("two", "'two' is not a number".to_owned()),
        // what was typed is quoted on one line and at most 60 characters
        ("a\u{7}b", "'a b' is not a number".to_owned()),
        (&long, format!("'{}…' is not a number", "9".repeat(60))),
    ] {
        assert_eq!(parse_number(text).unwrap_err().to_string(), message);
    }
}

#[test]
fn comma_lists_check_the_count_first_and_refuse_empty_items() {
    let c = ListSyntax::Commas;
    assert_eq!(parse_list("1,-2, 3 ", 3, c), Ok(vec![1.0, -2.0, 3.0]));
    assert_eq!(
        parse_list("-0.5,0.5,0.5,0.5", 4, c),
        Ok(vec![-0.5, 0.5, 0.5, 0.5])
    );
    // spaces do not separate ("1 2 3" is one item), and the count comes before any number
    // is read ("x,y")
    for (text, found) in [("1,2", 2), ("1 2 3", 1), ("x,y", 2)] {
        let want = ListError::Count { expected: 3, found };
        assert_eq!(parse_list(text, 3, c), Err(want), "{text}");
    }
    for (text, count, error) in [
        ("1,,3", 3, NumberError::Empty),
        ("1,nan,3", 3, NumberError::NaN),
        ("1,1e999,inf", 3, NumberError::Overflow("1e999".into())),
        ("", 1, NumberError::Empty),
    ] {
        let want = ListError::Number(error);
        assert_eq!(parse_list(text, count, c), Err(want), "{text}");
    }
}

#[test]
fn free_lists_take_pasted_vectors_and_check_every_number_first() {
    let f = ListSyntax::Free;
    for t in [
        "1, 2, 3",
        "1 2 3",
        "[1,2,3]",
        "(1; 2; 3)",
        "{1}\n{2}\n{3}",
        "1e0 2.0e0 +3",
    ] {
        assert_eq!(parse_list(t, 3, f), Ok(vec![1.0, 2.0, 3.0]), "{t}");
    }
    assert_eq!(parse_list("−1, 0, -0.5", 3, f), Ok(vec![-1.0, 0.0, -0.5]));
    assert_eq!(
        parse_list(" [ ] ", 3, f),
        Err(ListError::Nothing { expected: 3 })
    );
    assert_eq!(
        parse_list("1 2", 3, f),
        Err(ListError::Count {
            expected: 3,
            found: 2
        })
    );
    // a bad number is reported even when the count is wrong too
    assert_eq!(
        parse_list("1 x", 3, f),
        Err(ListError::Number(NumberError::NotANumber("x".into())))
    );
    assert_eq!(
        parse_list("inf 0 0 0", 4, f),
        Err(ListError::Number(NumberError::Infinite))
    );
    assert_eq!(
        ListError::Nothing { expected: 1 }.to_string(),
        "type 1 number"
    );
    assert_eq!(
        ListError::Nothing { expected: 3 }.to_string(),
        "type 3 numbers"
    );
    assert_eq!(
        parse_list("1 2 3", 4, f).unwrap_err().to_string(),
        "expected 4 numbers, found 3"
    );
    assert_eq!(
        parse_list("1 NaN 3", 3, f).unwrap_err().to_string(),
        "NaN is not allowed"
    );
}

// ---------------------------------------------------------------------------------------------
// Euler input

#[test]
fn every_order_and_frame_gives_the_product_of_its_turns() {
    let deg = [10.0, -35.0, 120.0];
    for o in ORDERS {
        for frame in [Frame::Intrinsic, Frame::Extrinsic] {
            let c = run(
                euler(o, frame, deg, AngleUnit::Degrees),
                EulerTarget::PreferTyped(order(o), frame),
            );
            let want = product(o, frame, deg.map(f64::to_radians));
            assert!(dmat(&c.matrix).abs_diff_eq(want, 1e-12), "{o} {frame:?}");
            assert!(same_rotation(dquat(c.quat), DQuat::from_mat3(&want), 1e-12));
            check_consistent(&c);
            // typed in the target's order and frame: reported as typed
            assert_eq!(c.euler_deg, deg, "{o} {frame:?}");
            assert_eq!(c.euler.order, order(o));
            assert_eq!(c.euler.frame, frame);
            assert_eq!(c.euler.angles, deg.map(f64::to_radians));
        }
    }
}

#[test]
fn radians_are_read_as_radians() {
    let radians = intrinsic("ZYX", [0.5, 0.25, -0.75], AngleUnit::Radians);
    let c = run(radians, ZYX_TYPED);
    let want = rot('Z', 0.5) * rot('Y', 0.25) * rot('X', -0.75);
    assert!(dmat(&c.matrix).abs_diff_eq(want, 1e-12));
    assert_eq!(c.euler.angles, [0.5, 0.25, -0.75]);
    assert_eq!(c.euler_deg, [0.5, 0.25, -0.75].map(f64::to_degrees));
    let c = run(
        axis_angle([1.0, 2.0, 3.0], 1.25, AngleUnit::Radians),
        ZYX_IN,
    );
    let want = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 1.25);
    assert!(same_rotation(dquat(c.quat), want, 1e-15));
    assert!((c.angle - 1.25).abs() < 1e-14);
}

#[test]
fn extract_reextracts_even_in_the_typed_order_and_prefer_typed_only_in_it() {
    // ZYX (10°, 90°, 20°): Rz(10)·Ry(90)·Rx(20). At β = 90° Ry(90)·Rx(c) = Rz(−c)·Ry(90)
    // (turning about x after the y quarter turn is turning about −z before it), so the
    // rotation is Rz(10 − 20)·Ry(90): extracted, with the third angle 0 by convention, it is
    // (−10°, 90°, 0°).
    let input = intrinsic("ZYX", [10.0, 90.0, 20.0], AngleUnit::Degrees);
    let c = run(input, ZYX_IN);
    check_consistent(&c);
    assert!((c.euler_deg[0] + 10.0).abs() < 1e-9, "{:?}", c.euler_deg);
    assert!((c.euler_deg[1] - 90.0).abs() < 1e-9);
    assert_eq!(c.euler_deg[2], 0.0);
    let kept = run(input, ZYX_TYPED);
    assert_eq!(kept.euler_deg, [10.0, 90.0, 20.0]);
    assert_eq!(kept.quat, c.quat);
    // same order, other frame: not the typed triple, extracted
    let other = run(
        input,
        EulerTarget::PreferTyped(EulerOrder::ZYX, Frame::Extrinsic),
    );
    assert_eq!(other.euler.frame, Frame::Extrinsic);
    check_consistent(&other);
    // the typed angles and their analysis are always there for Euler input
    let (ie, ig) = other.input_euler.unwrap();
    assert_eq!(ie.angles, [10.0, 90.0, 20.0].map(f64::to_radians));
    assert!(ig.locked);
}

#[test]
fn extracting_for_another_order_and_frame_rebuilds_the_rotation() {
    let deg = [30.0, 45.0, 60.0];
    let input = intrinsic("ZYX", deg, AngleUnit::Degrees);
    let want = product("ZYX", Frame::Intrinsic, deg.map(f64::to_radians));
    for o in ORDERS {
        for frame in [Frame::Intrinsic, Frame::Extrinsic] {
            if o == "ZYX" && frame == Frame::Intrinsic {
                continue; // the typed order and frame: see the test above
            }
            for target in [
                EulerTarget::Extract(order(o), frame),
                EulerTarget::PreferTyped(order(o), frame),
            ] {
                let c = run(input, target);
                let e = c.euler;
                assert_eq!((e.order, e.frame), (order(o), frame));
                assert!(
                    product(o, frame, e.angles).abs_diff_eq(want, 1e-12),
                    "{o} {frame:?}"
                );
                // middle angle in its principal range
                let mid = c.euler_deg[1];
                if o.as_bytes()[0] == o.as_bytes()[2] {
                    assert!((0.0..=180.0).contains(&mid), "{o}: {mid}");
                } else {
                    assert!((-90.0..=90.0).contains(&mid), "{o}: {mid}");
                }
            }
        }
    }
}

#[test]
fn gimbal_lock_of_the_reported_angles() {
    // ZYX at β = 90°: z and x line up the same way round only after the turn; from the
    // comment above, only a − c matters → "difference".
    let c = as_typed("ZYX", [10.0, 90.0, 20.0]);
    assert!(c.gimbal.locked);
    assert_eq!(c.gimbal.coupled, Some([0, 2]));
    assert_eq!(c.gimbal.coupled_sum, Some(false));
    assert!(c.gimbal.margin_deg < 1e-9);
    // ZXZ at β = 0: Rz(a)·Rx(0)·Rz(c) = Rz(a + c) → only the sum matters
    let c = as_typed("ZXZ", [10.0, 0.0, 20.0]);
    assert!(c.gimbal.locked);
    assert_eq!(c.gimbal.coupled_sum, Some(true));
    // ZYX (30°, 45°, 60°): the middle angle is 45° from ±90°
    let c = as_typed("ZYX", [30.0, 45.0, 60.0]);
    assert!(!c.gimbal.locked);
    assert_eq!(c.gimbal.coupled, None);
    assert!((c.gimbal.margin_deg - 45.0).abs() < 1e-9);
}

// ---------------------------------------------------------------------------------------------
// quaternion, axis–angle, rotation vector and matrix input

#[test]
fn quaternions_are_normalized_and_given_the_canonical_sign() {
    // −0.5 + 0.5i + 0.5j + 0.5k has w < 0: reported as its negative
    let c = run(RotationInput::Quat(Quat::new(-0.5, 0.5, 0.5, 0.5)), ZYX_IN);
    assert_eq!(c.quat, Quat::new(0.5, -0.5, -0.5, -0.5));
    assert_eq!(c.typed_quat, Some(Quat::new(-0.5, 0.5, 0.5, 0.5)));
    assert_eq!(c.typed_norm, Some(1.0));
    assert!(same_rotation(
        dquat(c.quat),
        DQuat::from_xyzw(0.5, 0.5, 0.5, -0.5),
        1e-15
    ));
    check_consistent(&c);
    // 2 + 2k: |q| = 2√2, q/|q| = (√½, 0, 0, √½), 90° about z
    let c = run(RotationInput::Quat(Quat::new(2.0, 0.0, 0.0, 2.0)), ZYX_IN);
    assert!((c.typed_norm.unwrap() - 2.0 * 2f64.sqrt()).abs() < 1e-15);
    assert!(is_quarter_turn_about_z(&c));
    assert!((c.euler_deg[0] - 90.0).abs() < 1e-12);
    assert!(c.euler_deg[1].abs() < 1e-12 && c.euler_deg[2].abs() < 1e-12);
    // w = 0: the first nonzero of x, y, z is made positive: −k → k
    let c = run(RotationInput::Quat(Quat::new(0.0, 0.0, 0.0, -1.0)), ZYX_IN);
    assert_eq!(c.quat, Quat::new(0.0, 0.0, 0.0, 1.0));
    // a generic one: the same ZYX angles as glam's to_euler
    let g = DQuat::from_xyzw(0.1, -0.7, 0.3, 0.6).normalize();
    let c = run(RotationInput::Quat(Quat::new(g.w, g.x, g.y, g.z)), ZYX_IN);
    let (z, y, x) = g.to_euler(glam::EulerRot::ZYX);
    for (ours, theirs) in c.euler_deg.iter().zip([z, y, x]) {
        assert!((ours - theirs.to_degrees()).abs() < 1e-9);
    }
    check_consistent(&c);
}

#[test]
fn axis_angle_and_rotation_vector() {
    // any axis length; degrees by default
    let c = run(
        axis_angle([0.0, 0.0, 2.0], 90.0, AngleUnit::Degrees),
        ZYX_IN,
    );
    assert!(is_quarter_turn_about_z(&c));
    assert_eq!(c.axis, Vec3::new(0.0, 0.0, 1.0));
    assert!((c.angle - FRAC_PI_2).abs() < 1e-15);
    // 120° about (1, 1, 1): the cyclic permutation x → y → z → x
    let c = run(
        axis_angle([1.0, 1.0, 1.0], 120.0, AngleUnit::Degrees),
        ZYX_IN,
    );
    let cyclic = DMat3::from_cols(DVec3::Y, DVec3::Z, DVec3::X);
    assert!(dmat(&c.matrix).abs_diff_eq(cyclic, 1e-15));
    check_consistent(&c);
    // −90° about x is reported as +90° about −x (angle in [0, π])
    let c = run(
        axis_angle([1.0, 0.0, 0.0], -90.0, AngleUnit::Degrees),
        ZYX_IN,
    );
    assert!((c.angle - FRAC_PI_2).abs() < 1e-15);
    assert!((c.axis.x + 1.0).abs() < 1e-15);
    // a rotation vector is axis × angle
    let c = run(
        RotationInput::RotationVector(Vec3::new(0.0, 0.0, FRAC_PI_2)),
        ZYX_IN,
    );
    assert!(is_quarter_turn_about_z(&c));
    assert!((c.rotvec.z - FRAC_PI_2).abs() < 1e-15);
    let c = run(
        RotationInput::RotationVector(Vec3::new(0.0, 0.0, 0.0)),
        ZYX_IN,
    );
    assert_eq!(c.quat, Quat::new(1.0, 0.0, 0.0, 0.0));
    assert_eq!((c.axis, c.angle), (Vec3::new(1.0, 0.0, 0.0), 0.0));
}

#[test]
fn matrices_and_half_turns() {
    // 180° about (1, 1, 0)/√2: R = 2nnᵀ − I = [[0,1,0],[1,0,0],[0,0,−1]]; q = (0, √½, √½, 0)
    let m = Mat3::from_rows([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]);
    let c = run(RotationInput::Matrix(m), ZYX_IN);
    assert!((c.quat.x - FRAC_1_SQRT_2).abs() < 1e-15 && (c.quat.y - FRAC_1_SQRT_2).abs() < 1e-15);
    assert!(c.quat.w.abs() < 1e-15 && c.quat.z.abs() < 1e-15);
    assert!((c.angle - PI).abs() < 1e-15);
    check_consistent(&c);
    // 90° about z written as a matrix: columns are the images of x, y, z
    let m = Mat3::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    let c = run(RotationInput::Matrix(m), ZYX_IN);
    assert!(is_quarter_turn_about_z(&c));
    check_consistent(&c);
}

// ---------------------------------------------------------------------------------------------
// what is not a rotation

#[test]
fn non_rotations_are_errors_with_the_nearest_rotation_when_close() {
    let err = |i: RotationInput| convert(&i, ZYX_IN).unwrap_err();
    let e = err(RotationInput::Quat(Quat::new(0.0, 0.0, 0.0, 0.0)));
    assert!(e.message.contains("zero"), "{}", e.message);
    let e = err(axis_angle([0.0, 0.0, 0.0], 90.0, AngleUnit::Degrees));
    assert!(e.message.contains("zero"), "{}", e.message);
    let e = err(RotationInput::RotationVector(Vec3::new(1e308, 1e308, 0.0)));
    assert_eq!(e.message, "too large");
    // 2·I: far from orthonormal, no suggestion
    let e = err(RotationInput::Matrix(Mat3::from_rows([
        [2.0, 0.0, 0.0],
        [0.0, 2.0, 0.0],
        [0.0, 0.0, 2.0],
    ])));
    assert!(e.message.contains("not orthonormal"), "{}", e.message);
    assert_eq!(e.near_rotation, None);
    // diag(1, 1, 1.01): close; Gram–Schmidt gives the identity
    let e = err(RotationInput::Matrix(Mat3::from_rows([
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.01],
    ])));
    assert!(e.message.contains("not orthonormal"));
    let near = e.near_rotation.expect("a nearby rotation");
    assert!(dmat(&near).abs_diff_eq(DMat3::IDENTITY, 1e-15));
    // a mirror is orthonormal but not a rotation, and has no nearby rotation
    let e = err(RotationInput::Matrix(Mat3::from_rows([
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, -1.0],
    ])));
    assert!(e.message.contains("determinant"), "{}", e.message);
    assert_eq!(e.near_rotation, None);
    // messages never name the input: the caller does
    assert!(!e.message.starts_with("Matrix") && !e.message.starts_with("--"));
}

#[test]
fn huge_and_tiny_values_never_panic() {
    for input in [
        intrinsic("ZYX", [1e308; 3], AngleUnit::Degrees),
        intrinsic("ZYX", [1e308, 0.0, 0.0], AngleUnit::Radians),
        RotationInput::Quat(Quat::new(1e-320, 0.0, 0.0, 0.0)),
        RotationInput::Quat(Quat::new(1e308, 1e308, 1e308, 1e308)),
        axis_angle([1e-320, 0.0, 0.0], 1e308, AngleUnit::Degrees),
        RotationInput::RotationVector(Vec3::new(1e-320, 0.0, 0.0)),
    ] {
        if let Ok(c) = convert(&input, ZYX_IN) {
            assert!(c.quat.is_finite() && c.matrix.is_finite(), "{input:?}");
            assert!((dquat(c.quat).length() - 1.0).abs() < 1e-12, "{input:?}");
        }
    }
    // 1e308 degrees is finite in radians: converted, not refused
    let c = as_typed("ZYX", [1e308, 0.0, 0.0]);
    assert_eq!(c.euler_deg, [1e308, 0.0, 0.0]);
}
