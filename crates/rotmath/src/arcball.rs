//! Shoemake's Arcball ("ARCBALL: a user interface for specifying three-dimensional orientation
//! using a mouse", Graphics Interface 1992): a drag from p₀ to p₁ on a ball turns the object by
//! the quaternion p₁ p₀* of the two points as pure quaternions. Its angle is *twice* the arc
//! dragged: the half angle of q p q* (§3.4) seen from the other side.

use crate::quat::Quat;
use crate::vec::Vec3;

/// The point of the unit ball under `(x, y)` (the ball's centre at 0, its rim at radius 1, y
/// up): on the front hemisphere inside the rim, on the rim itself outside it.
#[must_use]
pub fn arcball_point(x: f64, y: f64) -> Vec3<f64> {
    let r2 = x * x + y * y;
    if !r2.is_finite() {
        return Vec3::new(0.0, 0.0, 1.0);
    }
    if r2 <= 1.0 {
        Vec3::new(x, y, (1.0 - r2).sqrt())
    } else {
        let r = r2.sqrt();
        Vec3::new(x / r, y / r, 0.0)
    }
}

/// The turn of a drag from `p0` to `p1` (unit vectors): `p1 p0*` as pure quaternions,
/// `(p0·p1, p0 × p1)`, a turn about `p0 × p1` by twice the angle between them.
///
/// ```
/// use rotmath::{arcball_turn, Vec3};
/// // A quarter of the rim dragged: a half turn.
/// let q = arcball_turn(Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// assert!((q.w).abs() < 1e-12 && (q.z - 1.0).abs() < 1e-12);
/// ```
#[must_use]
pub fn arcball_turn(p0: Vec3<f64>, p1: Vec3<f64>) -> Quat<f64> {
    Quat::pure(p1).mul_quat(Quat::pure(p0).conjugate())
}
