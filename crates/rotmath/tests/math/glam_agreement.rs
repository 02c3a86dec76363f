//! Every formula checked against glam 0.34's independent implementation.

use glam::{DMat3, DQuat, DVec3, EulerRot};
use rotmath::{slerp, Arc};
use rotmath::{Euler, EulerOrder, Frame, Mat3, Quat, Vec3};

const ANGLES: [[f64; 3]; 6] = [
    [0.3, -0.7, 1.1],
    [2.5, 0.4, -2.9],
    [-1.0, 1.2, 0.05],
    [0.0, 0.0, 0.0],
    [3.0, -1.5, 2.0],
    [-2.2, 2.8, -0.6],
];

fn rot(axis: char, t: f64) -> DMat3 {
    match axis {
        'X' => DMat3::from_rotation_x(t),
        'Y' => DMat3::from_rotation_y(t),
        _ => DMat3::from_rotation_z(t),
    }
}

/// glam's name for our (order, frame), by spelling: `ZYX` intrinsic → `EulerRot::ZYX`,
/// extrinsic → `EulerRot::ZYXEx`. (`glam_names_mean_these_products` proves what they mean.)
fn glam_rot(order: EulerOrder, frame: Frame) -> EulerRot {
    use EulerRot::*;
    let intrinsic = frame == Frame::Intrinsic;
    match (order.to_string().as_str(), intrinsic) {
        ("XYZ", true) => XYZ,
        ("XZY", true) => XZY,
        ("YXZ", true) => YXZ,
        ("YZX", true) => YZX,
        ("ZXY", true) => ZXY,
        ("ZYX", true) => ZYX,
        ("XYX", true) => XYX,
        ("XZX", true) => XZX,
        ("YXY", true) => YXY,
        ("YZY", true) => YZY,
        ("ZXZ", true) => ZXZ,
        ("ZYZ", true) => ZYZ,
        ("XYZ", false) => XYZEx,
        ("XZY", false) => XZYEx,
        ("YXZ", false) => YXZEx,
        ("YZX", false) => YZXEx,
        ("ZXY", false) => ZXYEx,
        ("ZYX", false) => ZYXEx,
        ("XYX", false) => XYXEx,
        ("XZX", false) => XZXEx,
        ("YXY", false) => YXYEx,
        ("YZY", false) => YZYEx,
        ("ZXZ", false) => ZXZEx,
        ("ZYZ", false) => ZYZEx,
        _ => unreachable!(),
    }
}

fn close_m(a: &Mat3<f64>, b: DMat3, tol: f64) -> bool {
    a.max_abs_diff(&Mat3::from(b)) <= tol
}

fn same_rotation(a: Quat<f64>, b: DQuat, tol: f64) -> bool {
    let b = Quat::from(b);
    a.is_same_rotation(b, tol) && ((a - b).norm() <= tol || (a + b).norm() <= tol)
}

#[test]
fn axis_rotations_match_glam() {
    for t in [-3.0, -1.2, 0.0, 0.4, 1.0, 2.9, std::f64::consts::FRAC_PI_2] {
        assert!(close_m(
            &Mat3::from_rotation_x(t),
            DMat3::from_rotation_x(t),
            1e-15
        ));
        assert!(close_m(
            &Mat3::from_rotation_y(t),
            DMat3::from_rotation_y(t),
            1e-15
        ));
        assert!(close_m(
            &Mat3::from_rotation_z(t),
            DMat3::from_rotation_z(t),
            1e-15
        ));
    }
}

/// Proves, in the pinned glam (0.34.3), which matrix product each `EulerRot` name means:
/// `EulerRot::ABC` with (a, b, c) is `R_A(a)·R_B(b)·R_C(c)` (intrinsic) and `EulerRot::ABCEx`
/// is `R_C(c)·R_B(b)·R_A(a)` (extrinsic: A first about the fixed axis). Only glam is used here.
#[test]
fn glam_names_mean_these_products() {
    for order in EulerOrder::ALL {
        let letters: Vec<char> = order.to_string().chars().collect();
        let [l0, l1, l2] = [letters[0], letters[1], letters[2]];
        for [a, b, c] in ANGLES {
            for (frame, product, spelled) in [
                (
                    Frame::Intrinsic,
                    rot(l0, a) * rot(l1, b) * rot(l2, c),
                    [l0, l1, l2],
                ),
                (
                    Frame::Extrinsic,
                    rot(l2, c) * rot(l1, b) * rot(l0, a),
                    [l2, l1, l0],
                ),
            ] {
                let name = glam_rot(order, frame);
                let [p, q, r] = spelled;
                assert!(
                    DMat3::from_euler(name, a, b, c).abs_diff_eq(product, 1e-14),
                    "glam {name:?} is not R{p}·R{q}·R{r}"
                );
                let via_quat = DMat3::from_quat(DQuat::from_euler(name, a, b, c));
                assert!(via_quat.abs_diff_eq(product, 1e-14), "glam {name:?} quat");
            }
        }
    }
    // The two the command line relies on, spelled out:
    let (a, b, c) = (0.5, -0.25, 1.25);
    let zyx = DMat3::from_rotation_z(a) * DMat3::from_rotation_y(b) * DMat3::from_rotation_x(c);
    assert!(DMat3::from_euler(EulerRot::ZYX, a, b, c).abs_diff_eq(zyx, 1e-15));
    let zyx_ex = DMat3::from_rotation_x(c) * DMat3::from_rotation_y(b) * DMat3::from_rotation_z(a);
    assert!(DMat3::from_euler(EulerRot::ZYXEx, a, b, c).abs_diff_eq(zyx_ex, 1e-15));
}

#[test]
fn euler_all_orders_and_frames_match_glam() {
    for order in EulerOrder::ALL {
        for frame in [Frame::Intrinsic, Frame::Extrinsic] {
            for angles in ANGLES {
                let e = Euler::new(order, frame, angles);
                let [a, b, c] = angles;
                let gm = DMat3::from_euler(glam_rot(order, frame), a, b, c);
                let gq = DQuat::from_euler(glam_rot(order, frame), a, b, c);
                assert!(
                    close_m(&e.to_mat3(), gm, 1e-14),
                    "{order} {frame:?} closed form"
                );
                assert!(
                    close_m(&e.to_mat3_by_products(), gm, 1e-14),
                    "{order} {frame:?} products"
                );
                assert!(
                    same_rotation(e.to_quat(), gq, 1e-14),
                    "{order} {frame:?} quat"
                );
                // and back: our angles reproduce glam's matrix
                let back = Euler::from_mat3(&Mat3::from(gm), order, frame);
                assert!(
                    close_m(&back.to_mat3(), gm, 1e-13),
                    "{order} {frame:?} from_mat3"
                );
                let back = Euler::from_quat(Quat::from(gq), order, frame);
                assert!(
                    close_m(&back.to_mat3(), gm, 1e-13),
                    "{order} {frame:?} from_quat"
                );
            }
        }
    }
}

#[test]
fn euler_extraction_agrees_with_glam_angles_for_tait_bryan() {
    // Away from lock, Tait–Bryan angles with the middle one in (−π/2, π/2) are unique.
    for order in &EulerOrder::ALL[..6] {
        for frame in [Frame::Intrinsic, Frame::Extrinsic] {
            let angles = [0.4, -0.9, 2.1];
            let m = Euler::new(*order, frame, angles).to_mat3();
            let ours = Euler::from_mat3(&m, *order, frame).angles;
            let (a, b, c) = DMat3::from(m).to_euler(glam_rot(*order, frame));
            for (x, y) in ours.iter().zip([a, b, c]) {
                assert!(
                    (x - y).abs() < 1e-12,
                    "{order} {frame:?}: {ours:?} vs {:?}",
                    (a, b, c)
                );
            }
            for (x, y) in ours.iter().zip(angles) {
                assert!((x - y).abs() < 1e-12);
            }
        }
    }
}

fn quats() -> Vec<Quat<f64>> {
    let axes = [
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::new(-0.3, 0.1, 0.9),
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(1.0, -1.0, 0.0),
    ];
    let mut v = Vec::new();
    for (i, a) in axes.iter().enumerate() {
        for angle in [0.0, 0.3, 1.7, 3.0, std::f64::consts::PI, 4.0 + i as f64] {
            v.push(Quat::from_axis_angle(*a, angle).unwrap());
        }
    }
    v
}

#[test]
fn hamilton_product_matches_glam() {
    for p in quats() {
        for q in quats() {
            let ours = p * q;
            let theirs = DQuat::from(p) * DQuat::from(q);
            assert!((Quat::from(theirs) - ours).norm() < 1e-15);
        }
    }
    // not only unit quaternions
    let (p, q) = (
        Quat::new(1.0, 2.0, 3.0, 4.0),
        Quat::new(-0.5, 6.0, 0.25, -2.0),
    );
    assert!((Quat::from(DQuat::from(p) * DQuat::from(q)) - p * q).norm() < 1e-13);
}

#[test]
fn quat_to_matrix_matches_glam() {
    for q in quats() {
        assert!(close_m(&q.to_mat3(), DMat3::from_quat(q.into()), 1e-15));
        let scaled = q.scale(3.7);
        assert!(close_m(
            &scaled.to_mat3_general().unwrap(),
            DMat3::from_quat(q.into()),
            1e-15
        ));
    }
}

#[test]
fn matrix_to_quat_matches_glam_up_to_sign() {
    for q in quats() {
        let m = q.to_mat3();
        let ours = Quat::from_mat3(&m).unwrap();
        let theirs = DQuat::from_mat3(&DMat3::from(m));
        assert!(same_rotation(ours, theirs, 1e-14), "{q:?}");
        assert!(ours.w >= 0.0);
    }
}

#[test]
fn vector_rotation_matches_glam() {
    let vs = [
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(0.3, -2.0, 5.0),
        DVec3::new(-1.0, 1.0, 1.0),
    ];
    for q in quats() {
        let g = DQuat::from(q);
        for v in vs {
            let want = Vec3::from(g * v);
            let r1 = q.mul_vec3(v.into());
            let r2 = q.rotate_literal(v.into()).result;
            let r3 = q.to_mat3().mul_vec3(v.into());
            for r in [r1, r2, r3] {
                assert!((r - want).length() < 1e-14, "{q:?} {v:?}");
            }
        }
    }
}

#[test]
fn slerp_matches_glam_shortest_path() {
    // glam's slerp negates `end` when the dot product is negative: compare with Arc::Shortest.
    let qs = quats();
    for a in &qs {
        for b in &qs {
            if a.dot(*b).abs() > 0.9999 {
                continue; // glam switches to lerp there; both are fine, they just differ slightly
            }
            for t in [0.0, 0.1, 0.5, 0.77, 1.0] {
                let ours = slerp(*a, *b, t, Arc::Shortest);
                let theirs = DQuat::from(*a).slerp(DQuat::from(*b), t);
                assert!(
                    (Quat::from(theirs) - ours).norm() < 1e-12,
                    "{a:?} {b:?} {t}"
                );
            }
        }
    }
}

#[test]
fn long_slerp_matches_glam_slerp_long_when_dot_is_negative() {
    // glam's `slerp_long` keeps `end` as given; ours negates it to force the long arc. They
    // agree when a·b < 0 already.
    let a = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 0.0).unwrap();
    let b = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 4.0).unwrap(); // w = cos 2 < 0
    assert!(a.dot(b) < 0.0);
    for t in [0.0, 0.25, 0.5, 1.0] {
        let ours = slerp(a, b, t, Arc::Long);
        let theirs = DQuat::from(a).slerp_long(DQuat::from(b), t);
        assert!((Quat::from(theirs) - ours).norm() < 1e-12);
    }
}

#[test]
fn axis_angle_matches_glam() {
    for (axis, angle) in [
        (DVec3::new(1.0, 2.0, 2.0), 0.7),
        (DVec3::new(0.0, -1.0, 0.0), 3.0),
    ] {
        let ours = Quat::from_axis_angle(axis.into(), angle).unwrap();
        let theirs = DQuat::from_axis_angle(axis.normalize(), angle);
        assert!((Quat::from(theirs) - ours).norm() < 1e-15);
        let (ax, an) = ours.to_axis_angle();
        let (gax, gan) = theirs.to_axis_angle();
        assert!((an - gan).abs() < 1e-14);
        assert!((ax - Vec3::from(gax)).length() < 1e-14);
    }
}

/// Arcball's turn of a drag is glam's shortest-arc rotation between the two ball points, done
/// twice: the object turns by twice the arc dragged (Shoemake 1992).
#[test]
fn an_arcball_drag_turns_by_twice_the_arc() {
    for (a, b) in [
        ((0.1, 0.2), (0.5, -0.3)),
        ((-0.7, 0.0), (0.2, 0.6)),
        ((0.0, 0.0), (0.9, 0.1)),
    ] {
        let (p0, p1) = (
            rotmath::arcball_point(a.0, a.1),
            rotmath::arcball_point(b.0, b.1),
        );
        let (g0, g1) = (
            glam::DVec3::new(p0.x, p0.y, p0.z),
            glam::DVec3::new(p1.x, p1.y, p1.z),
        );
        assert!((g0.length() - 1.0).abs() < 1e-12 && (g1.length() - 1.0).abs() < 1e-12);
        let arc = glam::DQuat::from_rotation_arc(g0, g1);
        let want = arc * arc;
        let q = rotmath::arcball_turn(p0, p1);
        let got = glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w);
        assert!(
            got.abs_diff_eq(want, 1e-12) || got.abs_diff_eq(-want, 1e-12),
            "{got:?} {want:?}"
        );
        let (_, angle) = got.to_axis_angle();
        assert!((angle - 2.0 * g0.angle_between(g1)).abs() < 1e-9);
    }
    // Outside the rim: on the rim.
    let p = rotmath::arcball_point(3.0, 4.0);
    assert!((p.x - 0.6).abs() < 1e-15 && (p.y - 0.8).abs() < 1e-15 && p.z == 0.0);
}
