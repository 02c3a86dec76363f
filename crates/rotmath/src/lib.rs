//! # rotmath
//!
//! The mathematics of 3D rotation as derived in the essay *Applications of Quaternions in 3D
//! Rotation* (`shared/essay.md`), written the way the essay derives it — and corrected where the
//! essay is wrong (see `docs/errata.md`).
//!
//! * [`scalar`]: the [`Scalar`] trait; every formula is generic over it, so the same code runs in
//!   `f32`, `f64` and the counting scalar [`count::Counted`].
//! * [`count`]: operation counting ([`count::count_ops`], [`count::cost_table`]).
//! * [`vec`], [`mat`]: [`Vec2`], [`Vec3`], [`Mat2`] (§2.1), [`Mat3`] (§2.2, §2.3.2).
//! * [`euler`]: [`Axis`], [`EulerOrder`] (all 12), [`Frame`], [`Euler`] (§2.3).
//! * [`gimbal`]: gimbal-lock analysis from the Jacobian (§2.4).
//! * [`quat`]: [`Quat`] (§3): Hamilton product, conjugate, norm, inverse, rotation, matrices.
//! * [`interp`]: slerp, the essay's slerp, nlerp, lerp, Euler lerp (§3.7).
//! * [`batch`]: rotating many points (SoA and AoS) for the cost lesson's benchmark.
//! * [`glam_interop`]: `From` conversions to and from glam.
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

pub mod batch;
mod convert;
pub mod count;
pub mod error;
pub mod euler;
pub mod gimbal;
pub mod glam_interop;
pub mod interp;
pub mod mat;
pub mod quat;
pub mod scalar;
pub mod vec;

pub use convert::{
    convert, parse_list, parse_number, AngleUnit, Conversion, ConvertError, EulerTarget, ListError,
    ListSyntax, NumberError, RotationInput,
};
pub use count::{count_ops, CostRow, Counted, OpCounts};
pub use error::RotError;
pub use euler::{Axis, Euler, EulerOrder, Frame};
pub use gimbal::{analyze, GimbalAnalysis, LOCK_TOLERANCE};
pub use interp::{angular_distance, euler_lerp, lerp, nlerp, slerp, slerp_essay, Arc};
pub use mat::{Mat2, Mat3, Transform2Kind};
pub use quat::{LiteralRotation, Quat};
pub use scalar::Scalar;
pub use vec::{Vec2, Vec3};
