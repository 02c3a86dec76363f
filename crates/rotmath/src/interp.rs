//! Interpolating rotations (essay §3.7): slerp, the essay's slerp formula as written, nlerp,
//! component-wise lerp and Euler-angle lerp.

use serde::{Deserialize, Serialize};

use crate::euler::Euler;
use crate::quat::Quat;
use crate::scalar::Scalar;

/// Which of the two great-circle arcs between `a` and `±b` to follow.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Arc {
    /// The short way: a rotation of at most 180° (`b` is negated if `a·b < 0`).
    #[default]
    Shortest,
    /// The long way round: a rotation of at least 180° (`b` is negated if `a·b > 0`).
    Long,
}

/// Spherical linear interpolation between unit quaternions `a` (t = 0) and `b` (t = 1), at
/// constant angular speed along a great circle.
///
/// With `d = a·b` (after choosing the sign of `b` for the arc), `p = b − d a` is the part of `b`
/// perpendicular to `a`, `|p| = sin θ`, `θ = atan2(|p|, d)`, and
/// `slerp = a cos(tθ) + (p/|p|) sin(tθ)` — the same curve as Shoemake's
/// `(sin((1−t)θ) a + sin(tθ) b) / sin θ`, but without dividing by sin θ of the *whole* formula,
/// so it stays accurate when θ is tiny or near π. When `a` and `±b` are equal to within
/// rounding (|p| ≤ ε) it falls back to [`nlerp`]; when `a = −b` exactly on the long arc (any
/// great circle through `a` and `−a` will do) it uses the circle towards `(−x, w, −z, y)`.
///
/// `t` outside [0, 1] extrapolates along the same circle. Inputs are assumed to be unit
/// quaternions (normalize first).
///
/// ```
/// # use rotmath::{slerp, Arc, Quat, Vec3};
/// let a = Quat::<f64>::IDENTITY;
/// let b = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 1.0).unwrap();
/// let h = slerp(a, b, 0.5, Arc::Shortest);
/// assert!((a.angle_to(h) - 0.5).abs() < 1e-15);
/// ```
#[must_use]
pub fn slerp<S: Scalar>(a: Quat<S>, b: Quat<S>, t: S, arc: Arc) -> Quat<S> {
    let mut b = b;
    let mut d = a.dot(b);
    let flip = match arc {
        Arc::Shortest => d < S::ZERO,
        Arc::Long => d > S::ZERO,
    };
    if flip {
        b = -b;
        d = -d;
    }
    let p = b - a.scale(d);
    let sin_theta = p.norm();
    if !(sin_theta > S::epsilon()) {
        if d >= S::ZERO || !sin_theta.is_finite() {
            return nlerp_same_side(a, b, t);
        }
        // a = −b: a half-circle through any unit quaternion perpendicular to a.
        let perp = Quat::new(-a.x, a.w, -a.z, a.y);
        let theta = sin_theta.atan2(d);
        let (s, c) = (t * theta).sin_cos();
        return a.scale(c) + perp.scale(s);
    }
    let theta = sin_theta.atan2(d);
    let p_hat = p.scale(S::ONE / sin_theta);
    let (s, c) = (t * theta).sin_cos();
    a.scale(c) + p_hat.scale(s)
}

/// Component-wise linear interpolation `(1 − t) a + t b`, **not** normalized and with no sign
/// check: the raw coefficient lerp the essay warns about.
#[must_use]
#[inline]
pub fn lerp<S: Scalar>(a: Quat<S>, b: Quat<S>, t: S) -> Quat<S> {
    a.scale(S::ONE - t) + b.scale(t)
}

/// Normalized lerp: `normalize((1 − t) a + t b)` after negating `b` if `a·b < 0` (shortest arc).
///
/// It follows the **same great-circle path** as [`slerp`] — smoothly, with no jumps — but not
/// at constant angular speed (faster in the middle). For unit inputs the lerp is never zero
/// (its length is at least 1/√2); for other inputs a zero lerp returns `a`.
#[must_use]
pub fn nlerp<S: Scalar>(a: Quat<S>, b: Quat<S>, t: S) -> Quat<S> {
    let b = if a.dot(b) < S::ZERO { -b } else { b };
    nlerp_same_side(a, b, t)
}

fn nlerp_same_side<S: Scalar>(a: Quat<S>, b: Quat<S>, t: S) -> Quat<S> {
    lerp(a, b, t).normalize().unwrap_or(a)
}

/// Interpolates Euler angles component by component: `(1 − t) e₀ + t e₁`, in `e0`'s order and
/// frame (`e1` is first converted to them if they differ). Smooth, but not along the shortest
/// path and not at constant speed; for the comparison lesson.
#[must_use]
pub fn euler_lerp<S: Scalar>(e0: &Euler<S>, e1: &Euler<S>, t: S) -> Euler<S> {
    let e1 = if e1.order == e0.order && e1.frame == e0.frame {
        *e1
    } else {
        e1.convert(e0.order, e0.frame)
    };
    let mut angles = e0.angles;
    for (a, b) in angles.iter_mut().zip(e1.angles) {
        *a = *a * (S::ONE - t) + b * t;
    }
    Euler::new(e0.order, e0.frame, angles)
}

/// The rotation angle (radians, in [0, π]) that takes rotation `a` to rotation `b`
/// (see [`Quat::angle_to`]). `q` and `−q` are at distance 0.
#[must_use]
pub fn angular_distance<S: Scalar>(a: Quat<S>, b: Quat<S>) -> S {
    a.angle_to(b)
}

/// The angular speed of a path of rotations `q(t)`, `t` from 0 to 1, by finite differences
/// over `samples` equal steps: `[t, radians per unit t]` at each step's midpoint. Each `q(t)` is
/// normalized first (so lerp's unnormalized values measure the rotation they stand for; a zero
/// stands for the identity).
///
/// ```
/// # use rotmath::{angular_speed, slerp, Arc, Quat, Vec3};
/// let a = Quat::<f64>::IDENTITY;
/// let b = Quat::from_axis_angle(Vec3::Z, 1.0).unwrap();
/// let speed = angular_speed(|t| slerp(a, b, t, Arc::Shortest), 50);
/// assert!(speed.iter().all(|p| (p[1] - 1.0).abs() < 1e-9)); // slerp: constant speed
/// ```
#[must_use]
pub fn angular_speed(path: impl Fn(f64) -> Quat<f64>, samples: usize) -> Vec<[f64; 2]> {
    let n = samples.max(2);
    let qs: Vec<Quat<f64>> = (0..=n)
        .map(|i| {
            path(i as f64 / n as f64)
                .normalize()
                .unwrap_or(Quat::IDENTITY)
        })
        .collect();
    qs.windows(2)
        .enumerate()
        .map(|(i, p)| {
            let t = (i as f64 + 0.5) / n as f64;
            [t, p[0].angle_to(p[1]) * n as f64]
        })
        .collect()
}
