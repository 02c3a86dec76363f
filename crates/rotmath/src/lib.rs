//! # rotmath
//!
//! The mathematics of 3D rotation as derived in the essay *Applications of Quaternions in 3D
//! Rotation* (`shared/essay.md`), written the way the essay derives it — and corrected where the
//! essay is wrong (see `docs/errata.md`).
//!
//! Every name is at the crate root (`rotmath::Quat`, `rotmath::slerp`), as in glam; the modules
//! are private. The essay's own formulas, wrong ones included, are in the one public module
//! [`essay`], so [`Quat`] and [`Mat3`] hold only the truth.
//!
//! * [`Scalar`]: every formula is generic over it, so the same code runs in `f32`, `f64` and the
//!   operation-counting [`Counted`] ([`count_ops`], [`cost_table`]).
//! * [`Vec2`], [`Vec3`], [`Mat2`] (§2.1), [`Mat3`] (§2.2, §2.3.2), [`Axis`].
//! * [`EulerOrder`] (all 12), [`Frame`], [`Euler`] (§2.3); [`analyze_gimbal`] (§2.4, from the
//!   Jacobian).
//! * [`Quat`] (§3): Hamilton product, conjugate, norm, inverse, rotation, matrices.
//! * [`slerp`], [`nlerp`], [`lerp`], [`euler_lerp`] (§3.7).
//! * [`rotate_soa`] and friends: rotating many points for the cost lesson's benchmark.
//! * `From` conversions to and from glam.
//! * [`convert`]: the one conversion pipeline of `rotlab convert` and the Converter page — a
//!   strict number parser ([`parse_number`], [`parse_list`]) and one representation in
//!   ([`RotationInput`]), every representation out ([`Conversion`]).
//!
//! Conventions: column vectors, column-major matrices (`M = [x⃗ y⃗ z⃗]`, columns are the images of
//! the basis vectors), right-handed rotations (positive angle = anticlockwise looking down the
//! axis), angles in radians, quaternions `w + xi + yj + zk`.
//!
//! Nothing here panics on any input: fallible constructors return `Result<_, RotError>`.
//!
//! ```
//! use rotmath::{Euler, EulerOrder, Frame, Quat};
//! let e = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [0.5_f64, 0.25, -0.75]);
//! let q = e.to_quat();
//! let back = Euler::from_quat(q, EulerOrder::ZYX, Frame::Intrinsic);
//! assert!(back.to_mat3().max_abs_diff(&e.to_mat3()) < 1e-14);
//! assert!(Quat::from_mat3(&e.to_mat3()).unwrap().is_same_rotation(q, 1e-12));
//! ```

// The only `unsafe` is calling the AVX2+FMA build of the batch loop after checking that the
// CPU has AVX2 and FMA (batch.rs); everything else is safe code.
#![deny(unsafe_code)]
#![warn(missing_docs)]
// `!(x > 0)` is deliberate throughout: unlike `x <= 0` it is also true for NaN, which is how
// bad input is rejected without a panic.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod arcball;
mod axis;
mod batch;
mod compare;
mod convert;
mod count;
mod drift;
mod error;
pub mod essay;
mod euler;
mod gimbal;
mod glam_interop;
mod interp;
mod mat;
mod quat;
mod scalar;
mod vec;

pub use arcball::{arcball_point, arcball_turn};
pub use axis::Axis;
pub use batch::{
    rotate_aos_matrix, rotate_aos_quat_literal, rotate_aos_quat_optimized, rotate_soa,
    rotate_soa_into, rotate_soa_portable, soa_kernel_name, PointsSoa,
};
pub use compare::{representations, rotate_axis_angle, Representation};
pub use convert::{
    convert, parse_list, parse_number, quote_input, AngleUnit, Conversion, ConvertError,
    EulerTarget, ListError, ListSyntax, NumberError, RotationInput,
};
pub use count::{cost_table, count_ops, CostRow, Counted, OpCounts};
pub use drift::Drift;
pub use error::RotError;
pub use euler::{Euler, EulerOrder, Frame};
pub use gimbal::{analyze_gimbal, symmetric_eigen3, GimbalAnalysis, LOCK_TOLERANCE};
pub use interp::{angular_distance, angular_speed, euler_lerp, lerp, nlerp, slerp, Arc};
pub use mat::{
    Mat2, Mat3, Transform2Kind, CLASSIFY_TOLERANCE, ROTATION_TOLERANCE, ROTATION_TOLERANCE_F32,
};
pub use quat::{basis_product_table, LiteralRotation, Quat};
pub use scalar::Scalar;
pub use vec::{Vec2, Vec3};
