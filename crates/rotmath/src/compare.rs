//! The four representations side by side (essay §4): what each stores and what each operation
//! costs, measured by running this crate's own formulas once on [`Counted`] and by the sizes of
//! its types. Nothing here is typed in: a change to a formula changes the table.

use core::mem::size_of;

use crate::count::{count_ops, Counted, OpCounts};
use crate::euler::{Euler, EulerOrder, Frame};
use crate::mat::Mat3;
use crate::quat::Quat;
use crate::vec::Vec3;

/// One representation's row of measurements.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Representation {
    /// What it is called on the page.
    pub name: &'static str,
    /// How many numbers it keeps.
    pub numbers: usize,
    /// Its size in bytes with f32 and with f64 numbers.
    pub bytes: [usize; 2],
    /// Rotating one vector, from the representation as kept.
    pub rotate_vector: OpCounts,
    /// How `rotate_vector` is done.
    pub rotate_how: &'static str,
    /// Composing two rotations into one of the same representation.
    pub compose: OpCounts,
    /// How `compose` is done.
    pub compose_how: &'static str,
    /// Building the rotation matrix from it.
    pub to_matrix: OpCounts,
    /// Bringing a drifted one back to a rotation; `None` where every value is one.
    pub renormalize: Option<OpCounts>,
}

fn c(v: f64) -> Counted {
    Counted(v)
}

/// The counts of running `f` once.
fn cost<R>(f: impl FnOnce() -> R) -> OpCounts {
    count_ops(f).1
}

/// Rodrigues' rotation of `v` by `angle` about the unit `axis`:
/// `v cos θ + (û × v) sin θ + û (û·v)(1 − cos θ)`.
#[must_use]
pub fn rotate_axis_angle(axis: Vec3<Counted>, angle: Counted, v: Vec3<Counted>) -> Vec3<Counted> {
    use crate::scalar::Scalar;
    let (s, co) = (angle.sin(), angle.cos());
    let along = axis.dot(v) * (Counted::ONE - co);
    v * co + axis.cross(v) * s + axis * along
}

/// Euler angles (ZYX intrinsic), the matrix, axis–angle and the unit quaternion, in that order,
/// each measured on one generic rotation ([`Counted`] tallies every operation a formula runs,
/// the checks it makes on its input included).
#[must_use]
pub fn representations() -> [Representation; 4] {
    let v = Vec3::new(c(0.3), c(-1.2), c(0.7));
    let e1 = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [c(0.4), c(-0.3), c(1.1)]);
    let e2 = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [c(-0.9), c(0.2), c(0.5)]);
    let axis = Vec3::new(c(0.36), c(0.48), c(0.8));
    let axis2 = Vec3::new(c(0.6), c(0.0), c(0.8));
    let (angle, angle2) = (c(0.9), c(-1.3));
    let q1 = Quat::from_unit_axis_angle(axis, angle);
    let q2 = Quat::from_unit_axis_angle(axis2, angle2);
    let (m1, m2) = (q1.to_mat3(), q2.to_mat3());
    let f32s = size_of::<f32>();
    let f64s = size_of::<f64>();
    [
        Representation {
            name: "Euler angles",
            numbers: size_of::<[f32; 3]>() / f32s,
            bytes: [size_of::<[f32; 3]>(), size_of::<[f64; 3]>()],
            rotate_vector: cost(|| e1.to_mat3().mul_vec3(v)),
            rotate_how: "build the matrix (closed form), then M v",
            compose: cost(|| {
                let q = e1.to_quat().mul_quat(e2.to_quat());
                Euler::from_quat(q, EulerOrder::ZYX, Frame::Intrinsic)
            }),
            compose_how: "to quaternions, multiply, and back to angles",
            to_matrix: cost(|| e1.to_mat3()),
            renormalize: None,
        },
        Representation {
            name: "rotation matrix",
            numbers: size_of::<Mat3<f32>>() / f32s,
            bytes: [size_of::<Mat3<f32>>(), size_of::<Mat3<f64>>()],
            rotate_vector: cost(|| m1.mul_vec3(v)),
            rotate_how: "M v",
            compose: cost(|| m1.mul_mat3(&m2)),
            compose_how: "one matrix product",
            to_matrix: OpCounts::ZERO,
            renormalize: Some(cost(|| m1.orthonormalize())),
        },
        Representation {
            name: "axis–angle",
            numbers: (size_of::<Vec3<f32>>() + f32s) / f32s,
            bytes: [size_of::<Vec3<f32>>() + f32s, size_of::<Vec3<f64>>() + f64s],
            rotate_vector: cost(|| rotate_axis_angle(axis, angle, v)),
            rotate_how: "Rodrigues' formula on the vector",
            compose: cost(|| {
                let q = Quat::from_unit_axis_angle(axis, angle)
                    .mul_quat(Quat::from_unit_axis_angle(axis2, angle2));
                q.to_axis_angle()
            }),
            compose_how: "to quaternions, multiply, and back to an axis and an angle",
            to_matrix: cost(|| Quat::from_unit_axis_angle(axis, angle).to_mat3()),
            renormalize: Some(cost(|| axis.normalize())),
        },
        Representation {
            name: "unit quaternion",
            numbers: size_of::<Quat<f32>>() / f32s,
            bytes: [size_of::<Quat<f32>>(), size_of::<Quat<f64>>()],
            rotate_vector: cost(|| q1.mul_vec3(v)),
            rotate_how: "the optimized q p q* (t = 2 u×v)",
            compose: cost(|| q1.mul_quat(q2)),
            compose_how: "one Hamilton product",
            to_matrix: cost(|| q1.to_mat3()),
            renormalize: Some(cost(|| q1.normalize())),
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rodrigues_turns_a_vector_as_the_quaternion_does() {
        let (axis, angle, v) = (
            Vec3::new(c(0.36), c(0.48), c(0.8)),
            c(0.9),
            Vec3::new(c(0.3), c(-1.2), c(0.7)),
        );
        let by_hand = rotate_axis_angle(axis, angle, v).to_array();
        let q = glam::DQuat::from_axis_angle(glam::DVec3::new(0.36, 0.48, 0.8), 0.9);
        let want = q * glam::DVec3::new(0.3, -1.2, 0.7);
        for (got, want) in by_hand.iter().zip(want.to_array()) {
            assert!((got.0 - want).abs() < 1e-12);
        }
    }
}
