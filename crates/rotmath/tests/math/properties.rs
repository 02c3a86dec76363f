//! Property tests (proptest, 256 cases each).

use proptest::prelude::*;
use rotmath::{angular_distance, slerp, Arc};
use rotmath::{count_ops, Counted};
use rotmath::{Euler, EulerOrder, Frame, Quat, Vec3};

fn cfg() -> ProptestConfig {
    ProptestConfig {
        cases: 256,
        ..ProptestConfig::default()
    }
}

prop_compose! {
    fn unit_quat()(w in -1.0..1.0f64, x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64)
        -> Quat<f64> {
        Quat::new(w, x, y, z).normalize().unwrap_or(Quat::IDENTITY)
    }
}

prop_compose! {
    fn vec3()(x in -10.0..10.0f64, y in -10.0..10.0f64, z in -10.0..10.0f64) -> Vec3<f64> {
        Vec3::new(x, y, z)
    }
}

fn order() -> impl Strategy<Value = EulerOrder> {
    (0usize..12).prop_map(|i| EulerOrder::ALL[i])
}

fn frame() -> impl Strategy<Value = Frame> {
    prop_oneof![Just(Frame::Intrinsic), Just(Frame::Extrinsic)]
}

/// Euler angles whose middle angle keeps at least `margin` radians from every lock value.
fn euler_away_from_lock(margin: f64) -> impl Strategy<Value = Euler<f64>> {
    (order(), frame(), -3.1..3.1f64, 0.0..1.0f64, -3.1..3.1f64).prop_map(move |(o, f, a, u, c)| {
        let b = if o.is_proper() {
            margin + u * (std::f64::consts::PI - 2.0 * margin)
        } else {
            -std::f64::consts::FRAC_PI_2 + margin + u * (std::f64::consts::PI - 2.0 * margin)
        };
        Euler::new(o, f, [a, b, c])
    })
}

proptest! {
    #![proptest_config(cfg())]

    #[test]
    fn rotation_preserves_length_and_handedness(q in unit_quat(), a in vec3(), b in vec3()) {
        let m = q.to_mat3();
        prop_assert!((m.determinant() - 1.0).abs() < 1e-12);
        prop_assert!(m.check_rotation().is_ok());
        for r in [q.mul_vec3(a), q.rotate_literal(a).result, m.mul_vec3(a)] {
            prop_assert!((r.length() - a.length()).abs() < 1e-12);
        }
        // cross products are preserved: R(a × b) = Ra × Rb
        let lhs = q.mul_vec3(a.cross(b));
        let rhs = q.mul_vec3(a).cross(q.mul_vec3(b));
        prop_assert!((lhs - rhs).length() < 1e-10);
    }

    #[test]
    fn q_and_minus_q_give_the_same_matrix(q in unit_quat()) {
        prop_assert!(q.to_mat3().max_abs_diff(&(-q).to_mat3()) < 1e-15);
        prop_assert!(q.is_same_rotation(-q, 1e-12));
        prop_assert_eq!(q.canonical(), (-q).canonical());
    }

    #[test]
    fn euler_matrix_euler_matrix_round_trips(e in euler_away_from_lock(1e-3)) {
        let m = e.to_mat3();
        let back = Euler::from_mat3(&m, e.order, e.frame);
        prop_assert!(back.to_mat3().max_abs_diff(&m) < 1e-12, "{:?} -> {:?}", e, back);
        // away from the lock the angles themselves come back (the ranges hold them uniquely,
        // outer angles up to a full turn)
        let wrap = |x: f64| (x + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        for (x, y) in back.angles.iter().zip(e.angles) {
            prop_assert!(wrap(x - y).abs() < 1e-9, "{:?} -> {:?}", e, back);
        }
        let via_quat = Euler::from_quat(e.to_quat(), e.order, e.frame);
        prop_assert!(via_quat.to_mat3().max_abs_diff(&m) < 1e-12);
    }

    #[test]
    fn euler_round_trip_holds_at_and_near_the_lock_too(o in order(), f in frame(), a in -3.0..3.0f64,
            c in -3.0..3.0f64, k in 0usize..2, eps_exp in -17.0..-1.0f64) {
        let lock = if o.is_proper() { [0.0, std::f64::consts::PI][k] } else { [1.0, -1.0][k] * std::f64::consts::FRAC_PI_2 };
        let b = lock + 10f64.powf(eps_exp);
        let e = Euler::new(o, f, [a, b, c]);
        let m = e.to_mat3();
        let back = Euler::from_mat3(&m, o, f);
        prop_assert!(back.to_mat3().max_abs_diff(&m) < 1e-12, "{:?} -> {:?}", e, back);
    }

    #[test]
    fn euler_closed_form_equals_products_and_quat(e in euler_away_from_lock(0.0)) {
        let m = e.to_mat3();
        prop_assert!(m.max_abs_diff(&e.to_mat3_by_products()) < 1e-14);
        prop_assert!(m.max_abs_diff(&e.to_quat().to_mat3()) < 1e-14);
    }

    #[test]
    fn slerp_hits_endpoints_and_moves_at_constant_speed(a in unit_quat(), b in unit_quat(),
            t0 in 0.0..1.0f64, t1 in 0.0..1.0f64) {
        let s0 = slerp(a, b, 0.0, Arc::Shortest);
        let s1 = slerp(a, b, 1.0, Arc::Shortest);
        prop_assert!((s0 - a).norm() < 1e-12);
        prop_assert!(s1.is_same_rotation(b, 1e-9));
        let total = angular_distance(a, b);
        let d = angular_distance(slerp(a, b, t0, Arc::Shortest), slerp(a, b, t1, Arc::Shortest));
        prop_assert!((d - total * (t1 - t0).abs()).abs() < 1e-9, "d={} total={} t0={} t1={}", d, total, t0, t1);
        prop_assert!(total <= std::f64::consts::PI + 1e-12);
    }

    #[test]
    fn long_slerp_turns_the_other_way_round(a in unit_quat(), b in unit_quat(), t in 0.0..1.0f64) {
        let short = angular_distance(a, b);
        let q = slerp(a, b, t, Arc::Long);
        prop_assert!((q.norm() - 1.0).abs() < 1e-12);
        // along the long arc the total turn is 2π − short; the distance travelled so far is
        // t (2π − short), and angular_distance folds that into [0, π]
        let travelled = t * (std::f64::consts::TAU - short);
        let folded = if travelled > std::f64::consts::PI { std::f64::consts::TAU - travelled } else { travelled };
        prop_assert!((angular_distance(a, q) - folded).abs() < 1e-7);
        prop_assert!(slerp(a, b, 1.0, Arc::Long).is_same_rotation(b, 1e-7));
    }

    #[test]
    fn composition_agrees_between_quaternions_and_matrices(q1 in unit_quat(), q2 in unit_quat(), v in vec3()) {
        let lhs = (q1 * q2).to_mat3();
        let rhs = q1.to_mat3() * q2.to_mat3();
        prop_assert!(lhs.max_abs_diff(&rhs) < 1e-14);
        // q1 q2 applies q2 first
        prop_assert!(((q1 * q2).mul_vec3(v) - q1.mul_vec3(q2.mul_vec3(v))).length() < 1e-12);
    }

    #[test]
    fn matrix_quat_matrix_round_trip(q in unit_quat()) {
        let m = q.to_mat3();
        let back = Quat::from_mat3(&m).unwrap();
        prop_assert!(back.to_mat3().max_abs_diff(&m) < 1e-14);
        prop_assert!(back.is_same_rotation(q, 1e-12));
        prop_assert!(back.w >= 0.0);
    }

    #[test]
    fn matrix_quat_round_trip_near_half_turns(ax in vec3(), eps_exp in -16.0..-2.0f64, sign in prop_oneof![Just(-1.0), Just(1.0)]) {
        prop_assume!(ax.length() > 1e-3);
        let angle = std::f64::consts::PI + sign * 10f64.powf(eps_exp);
        let q = Quat::from_axis_angle(ax, angle).unwrap();
        let m = q.to_mat3();
        let back = Quat::from_mat3(&m).unwrap();
        prop_assert!(back.to_mat3().max_abs_diff(&m) < 1e-14);
        prop_assert!(back.is_same_rotation(q, 1e-12));
        prop_assert!((back.norm() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn counting_scalar_gives_the_same_numbers_as_f64(q in unit_quat(), v in vec3(), e in euler_away_from_lock(0.0), t in 0.0..1.0f64) {
        let c = |x: f64| Counted(x);
        let qc = Quat::new(c(q.w), c(q.x), c(q.y), c(q.z));
        let vc = Vec3::new(c(v.x), c(v.y), c(v.z));
        let ec = Euler::new(e.order, e.frame, e.angles.map(c));
        let (out, _) = count_ops(|| (qc.mul_vec3(vc), qc.to_mat3(), ec.to_mat3(), ec.to_quat(),
            Quat::from_mat3_unchecked(&qc.to_mat3()), slerp(qc, ec.to_quat(), c(t), Arc::Shortest)));
        let (r, m, em, eq, back, s) = out;
        prop_assert_eq!(r.to_array().map(|x| x.0), q.mul_vec3(v).to_array());
        prop_assert_eq!(m.to_rows().map(|row| row.map(|x| x.0)), q.to_mat3().to_rows());
        prop_assert_eq!(em.to_rows().map(|row| row.map(|x| x.0)), e.to_mat3().to_rows());
        prop_assert_eq!(eq.to_array().map(|x| x.0), e.to_quat().to_array());
        prop_assert_eq!(back.to_array().map(|x| x.0), Quat::from_mat3_unchecked(&q.to_mat3()).to_array());
        prop_assert_eq!(s.to_array().map(|x| x.0), slerp(q, e.to_quat(), t, Arc::Shortest).to_array());
    }

    #[test]
    fn gimbal_lock_only_from_the_middle_angle(e in euler_away_from_lock(1e-2)) {
        let g = rotmath::analyze_gimbal(&e);
        prop_assert!(!g.locked);
        prop_assert!(g.min_singular_value > 1e-3);
        prop_assert!(g.margin_deg >= 1e-2f64.to_degrees() - 1e-9);
        // the singular values are √(1+|c|), 1, √(1−|c|)
        prop_assert!((g.singular_values[1] - 1.0).abs() < 1e-9);
        let sum_sq: f64 = g.singular_values.iter().map(|s| s * s).sum();
        prop_assert!((sum_sq - 3.0).abs() < 1e-9);
    }

    #[test]
    fn gimbal_lock_at_the_middle_angle_couples_first_and_third(o in order(), f in frame(), a in -3.0..3.0f64, c in -3.0..3.0f64, k in 0usize..2) {
        let lock = if o.is_proper() { [0.0, std::f64::consts::PI][k] } else { [1.0, -1.0][k] * std::f64::consts::FRAC_PI_2 };
        let g = rotmath::analyze_gimbal(&Euler::new(o, f, [a, lock, c]));
        prop_assert!(g.locked);
        prop_assert_eq!(g.coupled, Some([0, 2]));
        prop_assert!(g.margin_deg < 1e-9);
        prop_assert_eq!(g.dof(), 2);
    }

    #[test]
    fn batch_paths_agree_with_the_matrix(q in unit_quat(), pts in proptest::collection::vec((-5.0..5.0f32, -5.0..5.0f32, -5.0..5.0f32), 0..70)) {
        use rotmath::*;
        let aos: Vec<[f32; 3]> = pts.iter().map(|&(x, y, z)| [x, y, z]).collect();
        let qf: Quat<f32> = q.cast();
        let m = qf.to_mat3();
        let mut a = aos.clone();
        rotate_aos_matrix(&m, &mut a);
        let mut b = aos.clone();
        rotate_aos_quat_literal(&qf, &mut b);
        let mut c = aos.clone();
        rotate_aos_quat_optimized(&qf, &mut c);
        let mut soa = PointsSoa::from_aos(&aos);
        rotate_soa(&m, &mut soa);
        let mut portable = PointsSoa::from_aos(&aos);
        rotate_soa_portable(&m, &mut portable);
        let mut dst = PointsSoa::default();
        rotate_soa_into(&m, &PointsSoa::from_aos(&aos), &mut dst);
        for i in 0..aos.len() {
            // The expected point comes from glam's own quaternion rotation, not from rotmath.
            let gq = glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w);
            let p = gq * glam::DVec3::new(aos[i][0] as f64, aos[i][1] as f64, aos[i][2] as f64);
            let want = Vec3::new(p.x, p.y, p.z);
            for got in [a[i], b[i], c[i], soa.to_aos()[i], dst.to_aos()[i], portable.to_aos()[i]] {
                let d = Vec3::new(got[0] as f64, got[1] as f64, got[2] as f64) - want;
                prop_assert!(d.length() < 1e-4, "{:?} vs {:?}", got, want);
            }
        }
    }
}
