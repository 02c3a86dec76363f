//! The essay's formulas exactly as it writes them, including the ones that are wrong, so a lesson
//! or a test can show each mistake beside the truth. [`Quat`], [`Mat3`] and the interpolators at
//! the crate root hold only the correct forms; every function here says what the essay gets
//! wrong (or, for [`matrix_from_quat`], that its final form is right). See `docs/errata.md`.

use crate::error::{finite, RotError};
use crate::mat::Mat3;
use crate::quat::Quat;
use crate::scalar::Scalar;
use crate::vec::Vec3;

/// The essay's slerp exactly as written (§3.7): `q = sin((1−t)θ)/sin θ · q_a + sin(tθ)/sin θ · q_b`,
/// evaluated with `cos θ = q_a·q_b` (the essay never defines θ; this is the usual reading).
///
/// No sign check (so when `q_a·q_b < 0` it takes the long way, a turn of more than 180°) and a
/// division by `sin θ` (so `q_a = ±q_b` gives 0/0 = NaN). The correct form is [`crate::slerp`].
///
/// ```
/// # use rotmath::{essay, Quat};
/// let q = Quat::<f64>::IDENTITY;
/// assert!(essay::slerp(q, q, 0.5).w.is_nan());
/// ```
#[must_use]
pub fn slerp<S: Scalar>(a: Quat<S>, b: Quat<S>, t: S) -> Quat<S> {
    let theta = a.dot(b).acos();
    let sin_theta = theta.sin();
    a.scale(((S::ONE - t) * theta).sin() / sin_theta) + b.scale((t * theta).sin() / sin_theta)
}

/// **The mistake the half angle fixes**: `cos θ + (h/|h|) sin θ`, built with the *full* angle
/// (the essay's first attempt in §3.4). Used as `q p q*` it turns by **2θ**, because `q` acts
/// once from the left and once from the right. The correct form is [`Quat::from_axis_angle`].
///
/// ```
/// # use rotmath::{essay, Quat, Vec3};
/// let full = essay::quat_from_axis_full_angle(Vec3::Z, 0.5_f64).unwrap();
/// let half = Quat::from_axis_angle(Vec3::Z, 1.0_f64).unwrap();
/// assert!(full.is_same_rotation(half, 1e-12)); // θ = 0.5 turns by 1.0
/// ```
pub fn quat_from_axis_full_angle<S: Scalar>(axis: Vec3<S>, angle: S) -> Result<Quat<S>, RotError> {
    finite(angle, "the angle")?;
    let n = Quat::checked_axis(axis)?;
    let (s, c) = angle.sin_cos();
    Ok(Quat::new(c, n.x * s, n.y * s, n.z * s))
}

/// The rotation matrix of §3.4 in its final form, entry by entry from the essay's formula with
/// a, b, c, d = w, x, y, z. This one is right for a unit quaternion (a test checks it against
/// glam's `DMat3::from_quat`); it is here because it is the essay's own expression, unfactored.
#[must_use]
pub fn matrix_from_quat<S: Scalar>(q: Quat<S>) -> Mat3<S> {
    let (a, b, c, d) = (q.w, q.x, q.y, q.z);
    let one = S::ONE;
    let two = S::from_f64(2.0);
    Mat3::from_rows([
        [
            one - two * (c * c + d * d),
            two * (b * c - a * d),
            two * (a * c + b * d),
        ],
        [
            two * (a * d + b * c),
            one - two * (b * b + d * d),
            two * (c * d - a * b),
        ],
        [
            two * (b * d - a * c),
            two * (a * b + c * d),
            one - two * (b * b + c * c),
        ],
    ])
}
