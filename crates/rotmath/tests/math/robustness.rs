//! No panics on any input, and clear errors from the fallible constructors.

use proptest::prelude::*;
use rotmath::{analyze_gimbal, Euler, EulerOrder, Frame, Mat2, Mat3, Quat, RotError, Vec3};
use rotmath::{angular_distance, euler_lerp, lerp, nlerp, slerp, Arc};

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(1e-300),
        1 => Just(f64::MIN_POSITIVE / 4.0),
        1 => any::<f64>(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn nothing_panics(v in proptest::array::uniform9(any_f64()), i in 0usize..12, t in any_f64()) {
        let q = Quat::new(v[0], v[1], v[2], v[3]);
        let p = Quat::new(v[4], v[5], v[6], v[7]);
        let a = Vec3::new(v[0], v[1], v[2]);
        let m = Mat3::from_rows([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]);
        let order = EulerOrder::ALL[i];
        let _ = (q.normalize(), q.inverse(), q.norm(), q.to_mat3(), q.to_mat3_general());
        let _ = (q.to_axis_angle(), q.canonical(), q.angle_to(p), q * p, q.mul_vec3(a));
        let _ = (q.rotate_literal(a), q.is_same_rotation(p, t));
        let _ = (Quat::from_axis_angle(a, t), rotmath::essay::quat_from_axis_full_angle(a, t));
        let _ = (Quat::from_mat3(&m), Quat::from_mat3_unchecked(&m));
        let _ = (a.normalize(), m.check_rotation(), m.orthonormalize(), m.determinant(), m.col(i), m.row(i), m.get(i, i));
        let _ = Mat2::from_rows([[v[0], v[1]], [v[2], v[3]]]).classify();
        for frame in [Frame::Intrinsic, Frame::Extrinsic] {
            let e = Euler::new(order, frame, [v[0], v[1], t]);
            let _ = (e.to_mat3(), e.to_mat3_by_products(), e.to_quat());
            let _ = (Euler::from_mat3(&m, order, frame), Euler::from_quat(q, order, frame));
            let g = analyze_gimbal(&e);
            let _ = (g.dof(), g.column(i));
            let _ = euler_lerp(&e, &Euler::new(EulerOrder::ALL[(i + 3) % 12], frame, [v[3], v[4], v[5]]), t);
        }
        let _ = (slerp(q, p, t, Arc::Shortest), slerp(q, p, t, Arc::Long), rotmath::essay::slerp(q, p, t));
        let _ = (nlerp(q, p, t), lerp(q, p, t), angular_distance(q, p));
        let mut pts = rotmath::PointsSoa { x: vec![v[0] as f32; i], y: vec![v[1] as f32; i / 2], z: vec![v[2] as f32; i + 1] };
        rotmath::rotate_soa(&m.cast(), &mut pts);
        let mut dst = rotmath::PointsSoa::default();
        rotmath::rotate_soa_into(&m.cast(), &pts, &mut dst);
        prop_assert_eq!(dst.len(), i / 2);
    }

    #[test]
    fn normalize_and_inverse_work_for_tiny_and_huge_values(s in prop_oneof![Just(1e-300), Just(1e-170), Just(1e170), Just(1e300)],
            w in -1.0..1.0f64, x in -1.0..1.0f64) {
        prop_assume!(w.abs() + x.abs() > 1e-3);
        let q = Quat::new(w * s, x * s, 0.5 * s, -0.25 * s);
        let n = q.normalize().unwrap();
        prop_assert!((n.norm() - 1.0).abs() < 1e-15);
        let inv = q.inverse().unwrap();
        prop_assert!(inv.is_finite());
        let one = q.scale(1.0 / s) * inv.scale(s);
        prop_assert!((one - Quat::IDENTITY).norm() < 1e-14);
        prop_assert!(Vec3::new(w * s, x * s, s).normalize().is_ok());
    }
}

#[test]
fn errors_are_the_right_kind_and_read_well() {
    let zero = Vec3::new(0.0, 0.0, 0.0);
    assert_eq!(Quat::from_axis_angle(zero, 1.0), Err(RotError::ZeroAxis));
    assert!(matches!(
        Quat::from_axis_angle(Vec3::new(f64::NAN, 0.0, 1.0), 1.0),
        Err(RotError::NonFinite { .. })
    ));
    assert!(matches!(
        Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), f64::INFINITY),
        Err(RotError::NonFinite { .. })
    ));
    assert_eq!(Quat::<f64>::ZERO.normalize(), Err(RotError::ZeroQuaternion));
    assert_eq!(Quat::<f64>::ZERO.inverse(), Err(RotError::ZeroQuaternion));
    assert_eq!(
        Quat::<f64>::ZERO.to_mat3_general(),
        Err(RotError::ZeroQuaternion)
    );
    assert!(matches!(EulerOrder::parse("ZZY"), Err(RotError::UnknownOrder(s)) if s == "ZZY"));
    for bad in ["XYY", "XY", "XYZX", "ABC", "", "Z Y X"] {
        assert!(EulerOrder::parse(bad).is_err(), "{bad}");
    }
    let scaled = Mat3::<f64>::IDENTITY.scale(2.0);
    match Quat::from_mat3(&scaled) {
        Err(RotError::NotOrthonormal {
            max_deviation,
            tolerance,
        }) => {
            assert!((max_deviation - 3.0).abs() < 1e-12);
            assert_eq!(tolerance, 1e-6);
        }
        other => panic!("{other:?}"),
    }
    let mirror = Mat3::from_rows([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let e = Quat::from_mat3(&mirror).unwrap_err();
    assert_eq!(e, RotError::NotProperRotation { determinant: -1.0 });
    let msg = e.to_string();
    assert!(
        msg.contains("determinant") && msg.contains("+1") && !msg.contains('\n'),
        "{msg}"
    );
    for e in [
        RotError::ZeroAxis,
        RotError::ZeroVector,
        RotError::ZeroQuaternion,
        RotError::NonFinite { what: "the matrix" },
        RotError::NotOrthonormal {
            max_deviation: 0.1,
            tolerance: 1e-6,
        },
        RotError::SingularMatrix,
        RotError::UnknownOrder("Q".into()),
    ] {
        let s = e.to_string();
        assert!(!s.is_empty() && !s.contains('\n'));
        let _: &dyn std::error::Error = &e;
    }
    assert!(
        Mat3::from_rows([[1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            .orthonormalize()
            .is_err()
    );
    let nearly = Mat3::from_rotation_x(0.4_f64).add_mat3(&Mat3::from_rows([
        [1e-4, 0.0, 0.0],
        [0.0, 0.0, 2e-4],
        [0.0, 0.0, 0.0],
    ]));
    let fixed = nearly.orthonormalize().unwrap();
    assert!(fixed.check_rotation_with_tolerance(1e-14).is_ok());
}

#[test]
fn serde_round_trips_the_lesson_state_types() {
    let e = Euler::new(EulerOrder::ZXZ, Frame::Extrinsic, [0.1, 0.2, 0.3]);
    let s = serde_json::to_string(&e).unwrap();
    assert_eq!(
        s,
        r#"{"order":"ZXZ","frame":"Extrinsic","angles":[0.1,0.2,0.3]}"#
    );
    assert_eq!(serde_json::from_str::<Euler<f64>>(&s).unwrap(), e);
    assert!(
        serde_json::from_str::<EulerOrder>(r#""ZZY""#).is_err(),
        "invalid orders are rejected"
    );
    assert_eq!(
        serde_json::from_str::<EulerOrder>(r#""zyx""#).unwrap(),
        EulerOrder::ZYX
    );
    let q = Quat::new(0.5_f64, -0.5, 0.5, 0.5);
    assert_eq!(
        serde_json::to_string(&q).unwrap(),
        r#"{"w":0.5,"x":-0.5,"y":0.5,"z":0.5}"#
    );
    let m = Mat3::from_rotation_z(0.3_f64);
    assert_eq!(
        serde_json::from_str::<Mat3<f64>>(&serde_json::to_string(&m).unwrap()).unwrap(),
        m
    );
    let v = Vec3::new(1.0_f32, 2.0, 3.0);
    assert_eq!(
        serde_json::from_str::<Vec3<f32>>(&serde_json::to_string(&v).unwrap()).unwrap(),
        v
    );
    assert_eq!(serde_json::to_string(&rotmath::Axis::Y).unwrap(), r#""Y""#);
    let costs = serde_json::to_value(rotmath::cost_table()).unwrap();
    assert_eq!(costs[0]["counts"]["mul"], 9);
}

/// Subnormal components (below 1/f64::MAX ≈ 5.6e-309): 1/m is ∞ there, and scaling by it
/// turned zero components into NaN (found by crates/rotlab/tests/random_input.rs: slerp on the
/// long arc at t = 5e-324 showed "NaN° from A").
#[test]
fn the_smallest_numbers_give_no_nan() {
    for tiny in [5e-324, 1e-320, 1e-310] {
        let q = Quat::new(tiny, 0.0, 0.0, 0.0);
        assert_eq!(q.norm(), tiny, "|q| of {tiny:e}");
        assert_eq!(q.normalize(), Ok(Quat::IDENTITY), "q/|q| of {tiny:e}");
        assert_eq!(
            Quat::IDENTITY.angle_to(Quat::new(1.0, tiny, 0.0, 0.0)),
            2.0 * tiny
        );
        assert_eq!(
            Vec3::new(0.0, tiny, 0.0).normalize(),
            Ok(Vec3::new(0.0, 1.0, 0.0)),
            "v/|v| of {tiny:e}"
        );
        // 1/tiny is above f64::MAX: no finite inverse, and an error says so.
        assert_eq!(
            q.inverse(),
            Err(RotError::NonFinite {
                what: "the inverse"
            })
        );
    }
    // Just above the threshold the inverse still exists.
    let q = Quat::new(1e-300_f64, 0.0, 0.0, 0.0);
    let w = q.inverse().unwrap().w;
    assert!((w / 1e300 - 1.0).abs() < 1e-15, "{w:e}");
}
