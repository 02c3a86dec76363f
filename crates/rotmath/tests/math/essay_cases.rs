//! The essay's hand-worked cases, section by section, evaluated.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use rotmath::basis_product_table;
use rotmath::{Euler, Mat2, Mat3, Quat, Transform2Kind, Vec2, Vec3};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

// §2.1 ------------------------------------------------------------------------------------

#[test]
fn s2_1_rotating_1_0_by_45_degrees_is_cos_sin() {
    let b = Mat2::from_angle(FRAC_PI_4).mul_vec2(Vec2::new(1.0, 0.0));
    assert!(close(b.x, FRAC_PI_4.cos(), 1e-16) && close(b.y, FRAC_PI_4.sin(), 1e-16));
}

#[test]
fn s2_1_thirty_degree_example_gives_0_866_and_0_5() {
    let b = Mat2::from_angle(30f64.to_radians()).mul_vec2(Vec2::new(1.0, 0.0));
    assert!(close(b.x, 0.8660254037844386, 1e-15), "{b:?}");
    assert!(close(b.y, 0.5, 1e-15));
    assert!(close(b.x, 3f64.sqrt() / 2.0, 1e-15));
}

#[test]
fn s2_1_matrix_is_built_from_basis_images_and_identity_does_nothing() {
    let (x, y) = (Vec2::new(2.0, 1.0), Vec2::new(-0.5, 3.0));
    let m = Mat2::from_cols(x, y);
    assert_eq!(m.mul_vec2(Vec2::new(1.0, 0.0)), x);
    assert_eq!(m.mul_vec2(Vec2::new(0.0, 1.0)), y);
    // T_M(v) = [x_x v_x + y_x v_y, x_y v_x + y_y v_y]
    let v = Vec2::new(0.7, -1.3);
    let want = Vec2::new(x.x * v.x + y.x * v.y, x.y * v.x + y.y * v.y);
    assert_eq!(m.mul_vec2(v), want);
    assert_eq!(Mat2::IDENTITY.mul_vec2(v), v);
    // R(θ) = [[cos, −sin], [sin, cos]]
    let t = 0.6_f64;
    let r = Mat2::from_angle(t);
    assert_eq!(
        r,
        Mat2::from_rows([[t.cos(), -t.sin()], [t.sin(), t.cos()]])
    );
    assert_eq!(r.classify(), Transform2Kind::Rotation);
}

#[test]
fn s2_1_figure_3_axes_turned_by_30_and_45_degrees_is_a_shear() {
    let d = |deg: f64| Vec2::new(deg.to_radians().cos(), deg.to_radians().sin());
    let m = Mat2::from_cols(d(30.0), d(90.0 + 45.0));
    assert_eq!(m.classify(), Transform2Kind::Shear);
    assert_eq!(
        Mat2::from_angle(0.5).scale_for_test(2.0).classify(),
        Transform2Kind::RotationWithScale
    );
    assert_eq!(
        Mat2::from_rows([[1.0, 0.0], [0.0, -1.0]]).classify(),
        Transform2Kind::Reflection
    );
    assert_eq!(
        Mat2::from_rows([[1.0, 2.0], [2.0, 4.0]]).classify(),
        Transform2Kind::Singular
    );
}

trait ScaleForTest {
    fn scale_for_test(self, k: f64) -> Self;
}
impl ScaleForTest for Mat2<f64> {
    fn scale_for_test(self, k: f64) -> Self {
        Mat2::from_cols(self.x_axis.scale(k), self.y_axis.scale(k))
    }
}

#[test]
fn s2_1_composition_is_right_to_left_and_does_not_commute() {
    let shear = Mat2::from_rows([[1.0, 1.0], [0.0, 1.0]]);
    let rot = Mat2::from_angle(FRAC_PI_2);
    let v = Vec2::new(0.0, 1.0);
    // T1 = shear, then T2 = rot: T2·T1·v
    let composed = rot.mul_mat2(&shear).mul_vec2(v);
    let step = rot.mul_vec2(shear.mul_vec2(v));
    assert!((composed - step).length() < 1e-15);
    let other = shear.mul_mat2(&rot).mul_vec2(v);
    assert!((composed - other).length() > 0.5);
}

// §2.3.2 ----------------------------------------------------------------------------------

#[test]
fn s2_3_2_elementary_matrices_are_the_essays() {
    let t = 0.9_f64;
    let (s, c) = t.sin_cos();
    assert_eq!(
        Mat3::from_rotation_x(t),
        Mat3::from_rows([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    );
    assert_eq!(
        Mat3::from_rotation_y(t),
        Mat3::from_rows([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    );
    assert_eq!(
        Mat3::from_rotation_z(t),
        Mat3::from_rows([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    );
    // Rx's columns: x_r = (1,0,0), y_r = (0, cos, sin), z_r = (0, −sin, cos)
    let m = Mat3::from_rotation_x(t);
    assert_eq!(m.col(0), Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(m.col(1), Vec3::new(0.0, c, s));
    assert_eq!(m.col(2), Vec3::new(0.0, -s, c));
}

// §2.3.3 ----------------------------------------------------------------------------------

/// The essay's composed matrix R(α, β, γ) = Rz(γ)Ry(β)Rx(α), written out symbolically.
fn essay_r(a: f64, b: f64, g: f64) -> Mat3<f64> {
    let (sa, ca) = a.sin_cos();
    let (sb, cb) = b.sin_cos();
    let (sg, cg) = g.sin_cos();
    Mat3::from_rows([
        [cb * cg, sa * sb * cg - ca * sg, ca * sb * cg + sa * sg],
        [cb * sg, sa * sb * sg + ca * cg, ca * sb * sg - sa * cg],
        [-sb, sa * cb, ca * cb],
    ])
}

#[test]
fn s2_3_3_composed_matrix_written_out_equals_the_product() {
    for (a, b, g) in [(0.3, -0.4, 1.2), (2.0, 1.0, -3.0), (0.0, FRAC_PI_2, 0.7)] {
        let e = Euler::essay_zyx(a, b, g);
        let want = essay_r(a, b, g);
        assert!(e.to_mat3().max_abs_diff(&want) < 1e-15);
        assert!(e.to_mat3_by_products().max_abs_diff(&want) < 1e-15);
        let product =
            Mat3::from_rotation_z(g) * Mat3::from_rotation_y(b) * Mat3::from_rotation_x(a);
        assert!(product.max_abs_diff(&want) < 1e-15);
    }
}

// §2.4 ------------------------------------------------------------------------------------

#[test]
fn s2_4_locked_matrix_depends_only_on_alpha_minus_gamma() {
    let locked = |theta: f64| {
        let (s, c) = theta.sin_cos();
        Mat3::from_rows([[0.0, s, c], [0.0, c, -s], [-1.0, 0.0, 0.0]])
    };
    for (a, g) in [(0.3, 0.1), (1.5, -0.7), (-2.0, 2.5)] {
        let m = Euler::essay_zyx(a, FRAC_PI_2, g).to_mat3();
        assert!(m.max_abs_diff(&locked(a - g)) < 1e-15);
        // same difference, different angles: the same matrix
        let m2 = Euler::essay_zyx(a + 0.4, FRAC_PI_2, g + 0.4).to_mat3();
        assert!(m.max_abs_diff(&m2) < 1e-15);
    }
    // x⃗₀ always goes to −z⃗₀; y⃗ and z⃗ stay in the XY plane
    let m = Euler::essay_zyx(0.8, FRAC_PI_2, 0.1).to_mat3();
    assert!((m.col(0) - Vec3::new(0.0, 0.0, -1.0)).length() < 1e-15);
    assert!(m.col(1).z.abs() < 1e-15 && m.col(2).z.abs() < 1e-15);
}

// §3.2.2 ----------------------------------------------------------------------------------

#[test]
fn s3_2_2_basic_quaternion_derivations() {
    let (one, i, j, k) = (
        Quat::<f64>::IDENTITY,
        Quat::<f64>::I,
        Quat::<f64>::J,
        Quat::<f64>::K,
    );
    let m1 = -one;
    assert_eq!(i * i, m1);
    assert_eq!(j * j, m1);
    assert_eq!(k * k, m1);
    assert_eq!(i * j * k, m1);
    assert_eq!(i * j, k);
    assert_eq!(j * k, i);
    assert_eq!(k * i, j);
    assert_eq!(j * i, -k);
    assert_eq!(k * j, -i);
    assert_eq!(i * k, -j);
    // the table, read row × column, agrees with the derivations
    let t = basis_product_table();
    assert_eq!(
        t,
        [
            [(-1, '1'), (1, 'k'), (-1, 'j')],
            [(-1, 'k'), (-1, '1'), (1, 'i')],
            [(1, 'j'), (-1, 'i'), (-1, '1')]
        ]
    );
}

// §3.3 ------------------------------------------------------------------------------------

#[test]
fn s3_3_1_product_formula_as_written() {
    let (a1, b1, c1, d1) = (0.5, -1.0, 2.0, 0.25);
    let (a2, b2, c2, d2) = (-0.75, 0.5, 1.5, -2.0);
    let p = Quat::new(a1, b1, c1, d1) * Quat::new(a2, b2, c2, d2);
    assert_eq!(p.w, a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2);
    assert_eq!(p.x, a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2);
    assert_eq!(p.y, a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2);
    assert_eq!(p.z, a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2);
}

#[test]
fn s3_3_3_q_times_conjugate_is_the_sum_of_squares() {
    let q = Quat::new(1.5, -2.0, 0.5, 3.0);
    let p = q * q.conjugate();
    assert_eq!(
        p,
        Quat::new(1.5f64.powi(2) + 4.0 + 0.25 + 9.0, 0.0, 0.0, 0.0)
    );
    assert_eq!(q.norm_squared(), p.w);
    assert!(close(q.norm(), p.w.sqrt(), 1e-15));
    assert_eq!(q.conjugate(), Quat::new(1.5, 2.0, -0.5, -3.0));
}

#[test]
fn s3_3_5_inverse_is_conjugate_over_norm_squared() {
    let q = Quat::new(1.5, -2.0, 0.5, 3.0);
    let inv = q.inverse().unwrap();
    assert_eq!(inv, q.conjugate().scale(1.0 / q.norm_squared()));
    let one = q * inv;
    assert!((one - Quat::IDENTITY).norm() < 1e-15);
    let one = inv * q;
    assert!((one - Quat::IDENTITY).norm() < 1e-15);
}

// §3.4 ------------------------------------------------------------------------------------

#[test]
fn s3_4_qp_and_qpq_star_expansions_as_written() {
    let q = Quat::from_axis_angle(Vec3::new(1.0, 2.0, -0.5), 1.1_f64).unwrap();
    let (aq, bq, cq, dq) = (q.w, q.x, q.y, q.z);
    let (x, y, z) = (0.3, -1.7, 2.2);
    let lit = q.rotate_literal(Vec3::new(x, y, z));
    let a_qp = -bq * x - cq * y - dq * z;
    let b_qp = aq * x + cq * z - dq * y;
    let c_qp = aq * y - bq * z + dq * x;
    let d_qp = aq * z + bq * y - cq * x;
    assert!((lit.qp - Quat::new(a_qp, b_qp, c_qp, d_qp)).norm() < 1e-15);
    let r = Quat::new(
        a_qp * aq + b_qp * bq + c_qp * cq + d_qp * dq,
        -a_qp * bq + b_qp * aq - c_qp * dq + d_qp * cq,
        -a_qp * cq + b_qp * dq + c_qp * aq - d_qp * bq,
        -a_qp * dq - b_qp * cq + c_qp * bq + d_qp * aq,
    );
    assert!((lit.qpq_conj - r).norm() < 1e-15);
    assert!(lit.qpq_conj.w.abs() < 1e-15, "q p q* is pure");
    // the collected matrix (a² + b² − c² − d² form) and the unit form agree
    let general = Mat3::from_rows([
        [
            aq * aq + bq * bq - cq * cq - dq * dq,
            2.0 * (bq * cq - aq * dq),
            2.0 * (aq * cq + bq * dq),
        ],
        [
            2.0 * (aq * dq + bq * cq),
            aq * aq - bq * bq + cq * cq - dq * dq,
            2.0 * (cq * dq - aq * bq),
        ],
        [
            2.0 * (bq * dq - aq * cq),
            2.0 * (aq * bq + cq * dq),
            aq * aq - bq * bq - cq * cq + dq * dq,
        ],
    ]);
    assert!(q.to_mat3().max_abs_diff(&general) < 1e-15);
    assert!(q.to_mat3_general().unwrap().max_abs_diff(&general) < 1e-15);
    assert!((general.mul_vec3(Vec3::new(x, y, z)) - lit.result).length() < 1e-14);
}

#[test]
fn s3_4_half_angle_is_needed() {
    let axis = Vec3::new(0.0, 0.0, 1.0);
    let theta = 0.7_f64;
    let v = Vec3::new(1.0, 0.0, 0.0);
    let right = Quat::from_axis_angle(axis, theta)
        .unwrap()
        .rotate_literal(v)
        .result;
    let wrong = rotmath::essay::quat_from_axis_full_angle(axis, theta)
        .unwrap()
        .rotate_literal(v)
        .result;
    assert!((right - Vec3::new(theta.cos(), theta.sin(), 0.0)).length() < 1e-15);
    // the full-angle quaternion turns by 2θ
    assert!((wrong - Vec3::new((2.0 * theta).cos(), (2.0 * theta).sin(), 0.0)).length() < 1e-15);
}

// §3.5 ------------------------------------------------------------------------------------

#[test]
fn s3_5_storage_counts() {
    let rows = rotmath::cost_table();
    let storage = |n: &str| rows.iter().find(|r| r.name == n).map(|r| r.storage);
    assert_eq!(storage("matrix × vector"), Some(9));
    assert_eq!(storage("quat × quat"), Some(4));
    assert_eq!(storage("Euler → matrix (closed form)"), Some(3));
}
