//! Each mistake in the essay, demonstrated. See docs/errata.md for the write-up of each.

use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, PI};

use rotmath::analyze_gimbal;
use rotmath::basis_product_table;
use rotmath::{angular_distance, euler_lerp, lerp, nlerp, slerp, Arc};
use rotmath::{cost_table, OpCounts};
use rotmath::{Euler, EulerOrder, Frame, Mat2, Mat3, Quat, Vec2, Vec3};

/// §2.1: a 2×2 matrix always fixes the origin, so it can neither translate nor rotate about
/// another point; that needs a homogeneous 3×3 matrix T(c)·R·T(−c).
#[test]
fn essay_erratum_2_1_a_2x2_matrix_cannot_rotate_about_another_point() {
    let matrices = [
        Mat2::from_angle(0.5),
        Mat2::from_rows([[1.0, 0.7], [0.0, 1.0]]),
        Mat2::from_rows([[3.0, -1.0], [2.0, 5.0]]),
    ];
    for m in matrices {
        assert_eq!(
            m.mul_vec2(Vec2::new(0.0, 0.0)),
            Vec2::new(0.0, 0.0),
            "M·0 = 0 for every M"
        );
    }
    // Rotating by 90° about c = (2, 1) must move the origin — no 2×2 matrix can do that.
    let c = Vec2::new(2.0, 1.0);
    let about_c = Mat3::rotation_2d_about(FRAC_PI_2, c);
    let origin_image = about_c.transform_point_2d(Vec2::new(0.0, 0.0));
    assert!(
        (origin_image - Vec2::new(3.0, -1.0)).length() < 1e-15,
        "{origin_image:?}"
    );
    assert!(
        (about_c.transform_point_2d(c) - c).length() < 1e-15,
        "c stays fixed"
    );
    // and it is p ↦ c + R(p − c), i.e. T(c)·R·T(−c)
    let p = Vec2::new(-0.5, 4.0);
    let want = c + Mat2::from_angle(FRAC_PI_2).mul_vec2(p - c);
    assert!((about_c.transform_point_2d(p) - want).length() < 1e-14);
    // "translate the axes with the matrix": translation is not linear either: T(0) ≠ 0
    let t = Mat3::translation_2d(Vec2::new(1.0, 2.0));
    assert_eq!(
        t.transform_point_2d(Vec2::new(0.0, 0.0)),
        Vec2::new(1.0, 2.0)
    );
}

/// §2.2: the essay writes x⃗ = (x_x, y_x, z_x) but builds M = [[x_x, y_x, z_x], …], whose
/// first column is (x_x, x_y, x_z). With the vectors as written, x⃗ would be M's first *row*.
#[test]
fn essay_erratum_2_2_basis_vectors_are_transposed_relative_to_the_matrix() {
    let m = Euler::essay_zyx(0.3, -0.6, 1.1).to_mat3(); // any non-symmetric rotation
                                                        // Name the entries the way the essay's matrix M does: row r, column c.
    let (x_x, y_x, z_x) = (m.get(0, 0), m.get(0, 1), m.get(0, 2));
    let (x_y, x_z) = (m.get(1, 0), m.get(2, 0));
    let image_of_x0 = m.mul_vec3(Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(
        image_of_x0,
        Vec3::new(x_x, x_y, x_z),
        "M·x⃗₀ is M's first column"
    );
    let essay_x = Vec3::new(x_x, y_x, z_x); // "x⃗ = [x_x, y_x, z_x]"
    assert_eq!(essay_x, m.row(0), "the essay's x⃗ is the first ROW");
    assert!(
        (essay_x - image_of_x0).length() > 0.1,
        "and that is not where x⃗₀ goes"
    );
}

/// §2.3.2: "x⃗_r = (0, −sin θ, cos θ)" — that vector is z⃗_r = Rx(θ)·z⃗₀; x⃗_r = (1, 0, 0).
#[test]
fn essay_erratum_2_3_2_z_r_is_mislabelled_x_r() {
    let t = 0.8_f64;
    let m = Mat3::from_rotation_x(t);
    let labelled_x_r = Vec3::new(0.0, -t.sin(), t.cos());
    assert_eq!(
        m.mul_vec3(Vec3::Z),
        labelled_x_r,
        "(0, −sin θ, cos θ) is z⃗_r"
    );
    assert_eq!(m.mul_vec3(Vec3::X), Vec3::new(1.0, 0.0, 0.0), "x⃗_r = x⃗₀");
    assert_ne!(m.mul_vec3(Vec3::X), labelled_x_r);
}

/// §2.3.3: "α, β and γ representing yaw, pitch and roll respectively" with R = Rz(γ)Ry(β)Rx(α).
/// With the essay's axes (x left↔right, y forward, z up), the nose is y⃗₀: a turn about z swings
/// it horizontally (yaw), about x tilts it up (pitch), about y leaves it fixed (roll). So α
/// (about x) is pitch, β (about y) is roll and γ (about z) is yaw.
#[test]
fn essay_erratum_2_3_3_alpha_is_pitch_beta_is_roll_gamma_is_yaw() {
    let nose = Vec3::new(0.0, 1.0, 0.0);
    let up = Vec3::new(0.0, 0.0, 1.0);
    let t = 0.4_f64;
    // γ alone (Rz): nose stays horizontal but changes heading → yaw
    let n = Euler::essay_zyx(0.0, 0.0, t).to_mat3().mul_vec3(nose);
    assert!(n.z.abs() < 1e-15 && n.x.abs() > 0.3, "γ is yaw: {n:?}");
    // α alone (Rx): nose rises out of the horizontal plane, heading unchanged → pitch
    let n = Euler::essay_zyx(t, 0.0, 0.0).to_mat3().mul_vec3(nose);
    assert!(
        n.x.abs() < 1e-15 && (n.z - t.sin()).abs() < 1e-15,
        "α is pitch: {n:?}"
    );
    // β alone (Ry): nose does not move, the wings bank (up vector tilts) → roll
    let m = Euler::essay_zyx(0.0, t, 0.0).to_mat3();
    assert!((m.mul_vec3(nose) - nose).length() < 1e-15, "β is roll");
    assert!((m.mul_vec3(up) - up).length() > 0.3);
}

/// §2.4: "the same can be shown for the case where one of α, β or γ is equal to aπ/2 (a odd)" —
/// only the middle angle locks. With α or γ at ±π/2 the Jacobian keeps full rank (smallest
/// singular value 1 when β = 0). β = −π/2 locks too, with α and γ coupled as α + γ.
#[test]
fn essay_erratum_2_4_only_the_middle_angle_locks() {
    for odd in [-3.0, -1.0, 1.0, 3.0] {
        let q = odd * FRAC_PI_2;
        let alpha = analyze_gimbal(&Euler::essay_zyx(q, 0.0, 0.4));
        assert!(
            !alpha.locked && (alpha.min_singular_value - 1.0).abs() < 1e-12,
            "α = {odd}π/2"
        );
        let gamma = analyze_gimbal(&Euler::essay_zyx(0.4, 0.0, q));
        assert!(
            !gamma.locked && (gamma.min_singular_value - 1.0).abs() < 1e-12,
            "γ = {odd}π/2"
        );
        let beta = analyze_gimbal(&Euler::essay_zyx(0.4, q, 0.2));
        assert!(
            beta.locked && beta.min_singular_value < 1e-7,
            "β = {odd}π/2"
        );
        // stored as intrinsic ZYX: [γ, β, α], so the coupled pair is indices 0 and 2
        assert_eq!(beta.coupled, Some([0, 2]));
    }
    // β = +π/2: only α − γ matters; β = −π/2: only α + γ matters.
    let plus = analyze_gimbal(&Euler::essay_zyx(0.4, FRAC_PI_2, 0.2));
    assert_eq!(plus.coupled_sum, Some(false));
    let minus = analyze_gimbal(&Euler::essay_zyx(0.4, -FRAC_PI_2, 0.2));
    assert_eq!(minus.coupled_sum, Some(true));
    let m = |a, g| Euler::essay_zyx(a, -FRAC_PI_2, g).to_mat3();
    assert!(
        m(0.4, 0.2).max_abs_diff(&m(0.5, 0.1)) < 1e-15,
        "same α + γ, same matrix"
    );
    assert!(m(0.4, 0.2).max_abs_diff(&m(0.5, 0.3)) > 0.1);
}

/// §2.4: "the system … may even be unable to escape the gimbal lock" — mathematically the lock
/// is always escapable: at the lock the Jacobian still has rank 2 and the middle angle's column
/// is nonzero and perpendicular to the locked axis; any change of the middle angle restores rank
/// 3 (smallest singular value ≈ δ/√2).
#[test]
fn essay_erratum_2_4_gimbal_lock_can_always_be_left_by_turning_the_middle_angle() {
    let at = analyze_gimbal(&Euler::essay_zyx(0.4, FRAC_PI_2, 0.2));
    assert!(at.locked);
    assert!(
        (at.singular_values[1] - 1.0).abs() < 1e-12,
        "rank 2, not less"
    );
    let mid = at.column(1);
    let outer = at.column(0);
    let dot: f64 = mid.iter().zip(outer).map(|(a, b)| a * b).sum();
    assert!(dot.abs() < 1e-15);
    for delta in [1e-3, 1e-2, 0.1] {
        let g = analyze_gimbal(&Euler::essay_zyx(0.4, FRAC_PI_2 - delta, 0.2));
        assert!(!g.locked);
        assert!((g.min_singular_value - delta / 2f64.sqrt()).abs() < 1e-2 * delta);
    }
}

/// §2.3.1: "A set of Euler angles is a 3D vector" — Euler triples do not behave like vectors:
/// adding two triples is not composing the rotations, in either order.
#[test]
fn essay_erratum_2_3_1_euler_angles_are_not_a_vector() {
    let e1 = Euler::essay_zyx(0.5, 0.3, -0.2);
    let e2 = Euler::essay_zyx(-0.1, 0.7, 0.9);
    let mut sum = e1;
    for (s, b) in sum.angles.iter_mut().zip(e2.angles) {
        *s += b;
    }
    let r_sum = sum.to_mat3();
    let r12 = e1.to_mat3() * e2.to_mat3();
    let r21 = e2.to_mat3() * e1.to_mat3();
    assert!(r_sum.max_abs_diff(&r12) > 0.05 && r_sum.max_abs_diff(&r21) > 0.05);
}

/// §3.2.2 Table 1: read row × column (as the essay's own ij = k is), the table is transposed:
/// it lists i×j = −k and i×k = j, but ij = k and ik = −j. Read column × row it would be right.
#[test]
fn essay_erratum_3_2_2_multiplication_table_is_transposed() {
    // Table 1 as printed (row label × column label).
    let essay = [
        [(-1, '1'), (-1, 'k'), (1, 'j')],
        [(1, 'k'), (-1, '1'), (-1, 'i')],
        [(-1, 'j'), (1, 'i'), (-1, '1')],
    ];
    let truth = basis_product_table(); // computed by Hamilton products, row × column
    assert_ne!(essay, truth);
    assert_eq!(truth[0][1], (1, 'k'), "ij = k");
    assert_eq!(essay[0][1], (-1, 'k'), "the table says i × j = −k");
    assert_eq!(truth[0][2], (-1, 'j'), "ik = −j");
    assert_eq!(essay[0][2], (1, 'j'));
    // transposed, it matches exactly (i.e. read column × row)
    let mut transposed = essay;
    for r in 0..3 {
        for c in 0..3 {
            transposed[r][c] = essay[c][r];
        }
    }
    assert_eq!(transposed, truth);
}

/// §3.2.3: "This associativity allows for application of useful algebraic techniques like the
/// distributive law." — distributivity does not follow from associativity; it is a separate
/// property (which quaternions do have). Ordinary addition is associative yet does not
/// distribute over itself.
#[test]
fn essay_erratum_3_2_3_distributivity_is_not_a_consequence_of_associativity() {
    let (p, q, r) = (
        Quat::new(1.0, 2.0, -1.0, 0.5),
        Quat::new(0.5, -3.0, 2.0, 1.0),
        Quat::new(-2.0, 0.25, 1.0, 4.0),
    );
    assert!(
        (p * (q + r) - (p * q + p * r)).norm() < 1e-13,
        "quaternions do distribute"
    );
    assert!(((p * q) * r - p * (q * r)).norm() < 1e-13, "and associate");
    // An associative operation that does not distribute over +: "+" itself.
    let (a, b, c) = (1.0_f64, 2.0, 3.0);
    assert_eq!((a + b) + c, a + (b + c));
    assert_ne!(a + (b + c), (a + b) + (a + c));
}

/// §3.4: "whenever a pure quaternion p is multiplied by a rotation quaternion q from the left …
/// inevitably … Re(qp) ≠ 0" — Re(qp) = −(bx + cy + dz) = −sin(θ/2)(n̂·v), zero whenever v is
/// perpendicular to the rotation axis.
#[test]
fn essay_erratum_3_4_re_qp_is_zero_for_vectors_perpendicular_to_the_axis() {
    let axis = Vec3::<f64>::new(1.0, 2.0, 2.0);
    let q = Quat::from_axis_angle(axis, 1.3).unwrap();
    let v = Vec3::new(2.0, -1.0, 0.0); // n̂·v = 0
    assert_eq!(axis.dot(v), 0.0);
    let lit = q.rotate_literal(v);
    assert!(lit.qp.w.abs() < 1e-16, "Re(qp) = {}", lit.qp.w);
    // in general Re(qp) = −sin(θ/2) n̂·v
    let u = Vec3::new(0.3, 1.0, -2.0);
    let n = axis.normalize().unwrap();
    assert!((q.rotate_literal(u).qp.w + (0.65f64).sin() * n.dot(u)).abs() < 1e-15);
}

/// §3.5: "compared to constructing a rotation matrix from Euler angles, it comprises of the same
/// number of multiplications and additions" — the counts, from running the code, differ; Euler
/// angles also need 6 trig calls (axis–angle → quaternion 2, quaternion → matrix none). And for
/// rotating many points the matrix (9 mul, 6 add) beats q p q* (32 mul, 24 add) and even the
/// optimized quaternion form (18 mul, 12 add).
#[test]
fn essay_erratum_3_5_operation_counts_are_not_the_same() {
    let counts: HashMap<_, _> = cost_table()
        .into_iter()
        .map(|r| (r.name, r.counts))
        .collect();
    let q_to_m = counts["quaternion → matrix"];
    let e_closed = counts["Euler → matrix (closed form)"];
    let e_products = counts["Euler → matrix (three matrix products)"];
    for (got, [mul, add, trig]) in [
        (q_to_m, [18, 12, 0]),
        (e_closed, [14, 4, 6]),
        (e_products, [54, 36, 6]),
    ] {
        let want = OpCounts {
            mul,
            add,
            div: 0,
            sqrt: 0,
            trig,
        };
        assert_eq!(got, want);
    }
    assert_ne!((q_to_m.mul, q_to_m.add), (e_closed.mul, e_closed.add));
    assert_ne!((q_to_m.mul, q_to_m.add), (e_products.mul, e_products.add));
    assert_eq!(counts["axis–angle → quaternion"].trig, 2);
    let mv = counts["matrix × vector"];
    let lit = counts["q p q* literal (two Hamilton products)"];
    let opt = counts["optimized quaternion rotation (v + w·t + u×t, t = 2 u×v)"];
    assert_eq!((mv.mul, mv.add), (9, 6));
    assert_eq!((lit.mul, lit.add), (32, 24));
    assert_eq!((opt.mul, opt.add), (18, 12));
    assert!(mv.total() < opt.total() && opt.total() < lit.total());
}

/// §3.7: the slerp formula as written (cos θ = q_a·q_b, no sign check) takes the long way —
/// a turn of more than 180° — when q_a·q_b < 0, and divides by sin θ, which is 0/0 when
/// q_a = ±q_b.
#[test]
fn essay_erratum_3_7_essay_slerp_goes_the_long_way_and_fails_for_equal_inputs() {
    let z = Vec3::<f64>::new(0.0, 0.0, 1.0);
    let a = Quat::from_axis_angle(z, 0.0).unwrap();
    let b = -Quat::from_axis_angle(z, 0.5).unwrap(); // the same rotation as +0.5 rad, a·b < 0
    assert!(a.dot(b) < 0.0);
    assert!(
        (angular_distance(a, b) - 0.5).abs() < 1e-15,
        "the rotations are 0.5 rad apart"
    );
    let mid_essay = rotmath::essay::slerp(a, b, 0.5);
    let mid_right = slerp(a, b, 0.5, Arc::Shortest);
    assert!((angular_distance(a, mid_right) - 0.25).abs() < 1e-12);
    // halfway along the essay's path it has turned (2π − 0.5)/2 = 2.89 rad the other way
    let (axis, angle) = mid_essay.to_axis_angle();
    assert!((angle - (PI - 0.25)).abs() < 1e-12, "{angle}");
    assert!(
        (axis - Vec3::new(0.0, 0.0, -1.0)).length() < 1e-12,
        "turning backwards about z"
    );
    // q_a = q_b: θ = 0, sin θ = 0 → 0/0 = NaN
    for q in [
        Quat::<f64>::IDENTITY,
        Quat::I,
        Quat::new(0.6, 0.0, 0.8, 0.0),
    ] {
        assert_eq!(q.dot(q), 1.0);
        assert!(rotmath::essay::slerp(q, q, 0.3).w.is_nan());
    }
    // q_a = −q_b (the same rotation): θ = π, sin θ ≈ 1.2e-16: the result is rounding noise
    let q = Quat::from_axis_angle(Vec3::new(1.0, 1.0, 0.0), 0.7_f64).unwrap();
    let bad = rotmath::essay::slerp(q, -q, 0.3);
    assert!(
        !(bad.is_finite() && (bad.norm() - 1.0).abs() < 1e-3),
        "{bad:?}"
    );
    assert!((slerp(q, q, 0.3, Arc::Shortest) - q).norm() < 1e-15);
}

/// §3.7: "one cannot naively use linear interpolation with the coefficients of quaternions, as
/// that will result in non-smooth and unexpected jumps" — there are no jumps: the normalized
/// lerp traces the same great-circle arc as slerp, continuously; only its angular speed varies.
#[test]
fn essay_erratum_3_7_coefficient_lerp_is_smooth_just_not_constant_speed() {
    let a = Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), 0.2).unwrap();
    let b = Quat::from_axis_angle(Vec3::new(0.0, 1.0, 1.0), 2.6).unwrap();
    let total = angular_distance(a, b);
    let n = 1000;
    let mut prev = a;
    let mut max_step: f64 = 0.0;
    let mut min_step = f64::INFINITY;
    for i in 1..=n {
        let t = i as f64 / n as f64;
        let q = nlerp(a, b, t);
        let step = angular_distance(prev, q);
        max_step = max_step.max(step);
        min_step = min_step.min(step);
        // on slerp's path: q = slerp(a, b, s) for s = its angle from a / total
        let s = angular_distance(a, q) / total;
        assert!(
            slerp(a, b, s, Arc::Shortest).is_same_rotation(q, 1e-9),
            "off the great circle at t = {t}"
        );
        // raw lerp is the same direction, just not unit length
        let l = lerp(a, b, t);
        assert!(l.normalize().unwrap().is_same_rotation(q, 1e-12));
        prev = q;
    }
    assert!(
        max_step < 3.0 * total / n as f64,
        "no jumps: largest step {max_step}"
    );
    assert!(
        max_step / min_step > 1.2,
        "but the speed is not constant: {}",
        max_step / min_step
    );
}

/// §3.7: "linearly interpolating between each individual Euler angle also results in non-smooth
/// movement and unexpected jumps" — it is smooth (no jumps); what goes wrong is that it leaves
/// the shortest path and its speed varies.
#[test]
fn essay_erratum_3_7_euler_lerp_is_smooth_but_not_the_shortest_path() {
    let e0 = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [0.0, 1.2, 0.0]);
    let e1 = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [2.0, 1.2, -1.5]);
    let (q0, q1) = (e0.to_quat(), e1.to_quat());
    let total = angular_distance(q0, q1);
    let n = 1000;
    let mut prev = q0;
    let mut path = 0.0;
    let mut max_step: f64 = 0.0;
    for i in 1..=n {
        let q = euler_lerp(&e0, &e1, i as f64 / n as f64).to_quat();
        let step = angular_distance(prev, q);
        max_step = max_step.max(step);
        path += step;
        prev = q;
    }
    assert!(max_step < 0.01, "smooth: no jumps ({max_step})");
    assert!(
        path > 1.05 * total,
        "longer than the geodesic: {path} vs {total}"
    );
}

/// §2.4: at β = π/2 the essay reads "x₀ → −z₀, hence −z₀ is the rotation axis". The
/// conclusion holds, but because R(θ) = R₋z(θ)·R(0), not because of where x₀ lands: R(0) also
/// sends x₀ to −z₀ and turns about y.
#[test]
fn essay_erratum_2_4_minus_z_is_the_axis_for_another_reason() {
    // The essay's matrix at β = π/2, θ = α − γ (hand-copied from §2.4).
    let essay_r = |t: f64| {
        glam::DMat3::from_cols(
            glam::DVec3::new(0.0, 0.0, -1.0),
            glam::DVec3::new(t.sin(), t.cos(), 0.0),
            glam::DVec3::new(t.cos(), -t.sin(), 0.0),
        )
    };
    let r0 = essay_r(0.0);
    for k in -12..=12 {
        let t = f64::from(k) * 0.27;
        let about_minus_z = glam::DMat3::from_axis_angle(glam::DVec3::NEG_Z, t) * r0;
        assert!(
            (essay_r(t) - about_minus_z)
                .abs()
                .to_cols_array()
                .iter()
                .all(|d| *d < 1e-12),
            "R({t}) = R₋z({t})·R(0)"
        );
    }
    // R(0) sends x₀ to −z₀, yet its own axis is ±y: an image is not an axis.
    assert!((r0 * glam::DVec3::X - glam::DVec3::NEG_Z).length() < 1e-15);
    let (axis, angle) = glam::DQuat::from_mat3(&r0).to_axis_angle();
    assert!((axis.abs() - glam::DVec3::Y).length() < 1e-12, "{axis:?}");
    assert!((angle - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
}

/// σ_min in closed form against nalgebra's SVD of the same Jacobian, for every order in both
/// frames, from 10° down to 1e-9° from the lock: within a part in a million (the eigenvalues of
/// JᵀJ were 15 % off at 1e-6°), and "locked" exactly where σ_min < LOCK_TOLERANCE.
#[test]
fn the_smallest_singular_value_is_accurate_up_to_the_lock() {
    use nalgebra::Matrix3;
    for order in EulerOrder::ALL {
        let lock: f64 = if order.is_proper() { 0.0 } else { 90.0 };
        for frame in [Frame::Intrinsic, Frame::Extrinsic] {
            for delta_deg in [10.0f64, 1.0, 1e-3, 1e-6, 1e-9] {
                // The middle angle, as listed: the same in both frames.
                let t = [0.4, (lock - delta_deg).to_radians(), -1.1];
                let g = analyze_gimbal(&Euler::new(order, frame, t));
                let j = Matrix3::from_fn(|r, c| g.jacobian[r][c]);
                let svd = j.svd(false, false).singular_values;
                let smallest = svd.min();
                let by_hand = 2f64.sqrt() * (delta_deg.to_radians() / 2.0).sin();
                assert!(
                    (g.min_singular_value - smallest).abs() <= 1e-6 * smallest + 1e-15,
                    "{order:?} {frame:?} {delta_deg}°: {} against the SVD's {smallest}",
                    g.min_singular_value
                );
                assert!(
                    (g.min_singular_value - by_hand).abs() <= 1e-6 * by_hand + 1e-15,
                    "{order:?} {frame:?} {delta_deg}°: {} against √2 sin(δ/2) = {by_hand}",
                    g.min_singular_value
                );
                assert_eq!(g.locked, g.min_singular_value < rotmath::LOCK_TOLERANCE);
                assert_eq!(
                    g.locked,
                    delta_deg < 1e-4,
                    "{order:?} {frame:?} {delta_deg}°"
                );
            }
        }
    }
}

/// §3.5: storing floats is "computationally expensive". Holding a rotation costs memory, not
/// arithmetic: 4 numbers for a quaternion (16 bytes in f32, 32 in f64), 9 for a matrix (36,
/// 72), 3 angles for Euler; making and copying one counts no operation at all.
#[test]
fn essay_erratum_3_5_storage_costs_memory_not_computation() {
    use rotmath::{count_ops, Counted};
    use std::mem::size_of;
    assert_eq!(size_of::<Quat<f32>>(), 16);
    assert_eq!(size_of::<Quat<f64>>(), 32);
    assert_eq!(size_of::<Mat3<f32>>(), 36);
    assert_eq!(size_of::<Mat3<f64>>(), 72);
    assert_eq!(size_of::<[f32; 3]>(), 12);
    let (kept, ops) = count_ops(|| {
        let q = Quat::new(Counted(0.5), Counted(0.5), Counted(0.5), Counted(0.5));
        let copies = [q; 64];
        copies[63]
    });
    assert_eq!(ops, OpCounts::ZERO, "holding a quaternion is no arithmetic");
    assert_eq!(kept.w.0, 0.5);
}

/// §4: "quaternions are slightly more efficient in terms of storage space as Euler angles …
/// require a 3×3 matrix to actually be useful". Stored, Euler angles are the smallest.
#[test]
fn essay_erratum_4_euler_angles_are_the_smaller_to_store() {
    let [euler, matrix, axis_angle, quat] = rotmath::representations();
    // By hand: 3, 9, 3 + 1 and 4 numbers of 4 and 8 bytes.
    for (r, numbers) in [(&euler, 3), (&matrix, 9), (&axis_angle, 4), (&quat, 4)] {
        assert_eq!(r.numbers, numbers, "{}", r.name);
        assert_eq!(r.bytes, [4 * numbers, 8 * numbers], "{}", r.name);
    }
    assert!(euler.bytes[0] < quat.bytes[0] && quat.bytes[0] < matrix.bytes[0]);
    // The matrix Euler angles need is built (a cost), not stored.
    assert_eq!(
        (
            euler.to_matrix.mul,
            euler.to_matrix.add,
            euler.to_matrix.trig
        ),
        (14, 4, 6)
    );
    assert_eq!(matrix.to_matrix, OpCounts::ZERO);
}

/// §4: "In terms of performance in computing, both are on a similar level". Per operation the
/// forms differ by up to about eight times, and only the Euler routes call trig.
#[test]
fn essay_erratum_4_the_costs_differ_per_operation() {
    let [euler, matrix, axis_angle, quat] = rotmath::representations();
    // By hand: M v is 9 ×, 6 +; the Hamilton product 16 ×, 12 +; the optimized rotation
    // 18 ×, 12 + (docs/errata.md, erratum 13); Euler: its closed-form matrix, then M v.
    assert_eq!((matrix.rotate_vector.mul, matrix.rotate_vector.add), (9, 6));
    assert_eq!((quat.compose.mul, quat.compose.add), (16, 12));
    assert_eq!((quat.rotate_vector.mul, quat.rotate_vector.add), (18, 12));
    assert_eq!(euler.rotate_vector, euler.to_matrix + matrix.rotate_vector);
    assert_eq!((matrix.compose.mul, matrix.compose.add), (27, 18));
    assert!(euler.compose.total() > 8 * quat.compose.total());
    assert!(euler.rotate_vector.trig > 0 && euler.compose.trig > 0);
    for r in [&matrix, &quat] {
        assert_eq!(
            r.rotate_vector.trig + r.compose.trig + r.to_matrix.trig,
            0,
            "{}",
            r.name
        );
    }
    // Rodrigues on the vector turns it as the quaternion does (the count is of real work).
    assert!(axis_angle.rotate_vector.trig == 2);
}

/// §3.6: quaternions are "cumbersome to construct by hand, due to the numerous operations
/// required". From an axis and an angle: 2 trig calls and 4 multiplications, no more.
#[test]
fn essay_erratum_3_6_building_q_takes_two_trig_calls_and_four_products() {
    use rotmath::{count_ops, Counted};
    let (q, ops) = count_ops(|| {
        Quat::from_unit_axis_angle(
            Vec3::new(Counted(0.36), Counted(0.48), Counted(0.8)),
            Counted(0.9),
        )
    });
    // By hand: θ/2 (1 ×), sin and cos of it (2 trig), û sin(θ/2) (3 ×).
    assert_eq!(
        (ops.trig, ops.mul, ops.add, ops.div, ops.sqrt),
        (2, 4, 0, 0, 0)
    );
    let want = glam::DQuat::from_axis_angle(glam::DVec3::new(0.36, 0.48, 0.8), 0.9);
    for (got, want) in [q.w, q.x, q.y, q.z]
        .iter()
        .zip([want.w, want.x, want.y, want.z])
    {
        assert!((got.0 - want).abs() < 1e-15);
    }
}
