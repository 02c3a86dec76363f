//! Quaternions `q = a + bi + cj + dk` (essay §3), stored as `w, x, y, z` = `a, b, c, d`.

use core::ops::Mul;

use serde::{Deserialize, Serialize};

use crate::error::{finite, RotError};
use crate::mat::Mat3;
use crate::scalar::{cast_scalar, Scalar};
use crate::vec::{componentwise_ops, Vec3};

/// A quaternion `w + x i + y j + z k` (the essay's `a + bi + cj + dk`).
///
/// Rotation quaternions are unit quaternions `cos(θ/2) + sin(θ/2)(n_x i + n_y j + n_z k)`;
/// `q` and `−q` are the same rotation.
///
/// ```
/// # use rotmath::{Quat, Vec3};
/// let q = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 90f64.to_radians()).unwrap();
/// let r = q.mul_vec3(Vec3::new(1.0, 0.0, 0.0));
/// assert!((r.x).abs() < 1e-15 && (r.y - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[repr(C)]
pub struct Quat<S> {
    /// Real part (the essay's a).
    pub w: S,
    /// Coefficient of i (b).
    pub x: S,
    /// Coefficient of j (c).
    pub y: S,
    /// Coefficient of k (d).
    pub z: S,
}

/// The steps of rotating `v` literally as `r = q p q*` (essay §3.4), for the lesson that shows the
/// intermediate quaternion leaving the pure quaternions.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LiteralRotation<S> {
    /// `p = 0 + xi + yj + zk`, the pure quaternion of `v`.
    pub p: Quat<S>,
    /// `q p`. Its real part is `−(bx + cy + dz) = −sin(θ/2)(n̂·v)`: zero exactly when `v` is
    /// perpendicular to the axis.
    pub qp: Quat<S>,
    /// `(q p) q*`: a pure quaternion again (to rounding) when `q` is a unit quaternion.
    pub qpq_conj: Quat<S>,
    /// The imaginary part of `q p q*`: the rotated vector.
    pub result: Vec3<S>,
}

/// The products of the basic quaternions, `table[r][c] = e_r · e_c` with `e = [i, j, k]`, read
/// **row × column** (row factor on the left), as `(sign, symbol)` where symbol is one of
/// `'1'`, `'i'`, `'j'`, `'k'`. Computed with the Hamilton product, not typed in.
///
/// ```
/// let t = rotmath::basis_product_table();
/// assert_eq!(t[0][1], (1, 'k'));  // i·j = k
/// assert_eq!(t[1][0], (-1, 'k')); // j·i = −k
/// assert_eq!(t[0][0], (-1, '1')); // i·i = −1
/// ```
#[must_use]
pub fn basis_product_table() -> [[(i8, char); 3]; 3] {
    let e = [Quat::<f64>::I, Quat::<f64>::J, Quat::<f64>::K];
    let mut t = [[(0i8, '?'); 3]; 3];
    for (r, row) in t.iter_mut().enumerate() {
        for (c, cell) in row.iter_mut().enumerate() {
            let p = e[r].mul_quat(e[c]);
            let comps = [(p.w, '1'), (p.x, 'i'), (p.y, 'j'), (p.z, 'k')];
            for (v, sym) in comps {
                if v != 0.0 {
                    *cell = (if v > 0.0 { 1 } else { -1 }, sym);
                }
            }
        }
    }
    t
}

impl<S: Scalar> Quat<S> {
    /// The real quaternion 1: the identity rotation.
    pub const IDENTITY: Self = Self::new(S::ONE, S::ZERO, S::ZERO, S::ZERO);
    /// The zero quaternion (not a rotation).
    pub const ZERO: Self = Self::new(S::ZERO, S::ZERO, S::ZERO, S::ZERO);
    /// The basic quaternion i.
    pub const I: Self = Self::new(S::ZERO, S::ONE, S::ZERO, S::ZERO);
    /// The basic quaternion j.
    pub const J: Self = Self::new(S::ZERO, S::ZERO, S::ONE, S::ZERO);
    /// The basic quaternion k.
    pub const K: Self = Self::new(S::ZERO, S::ZERO, S::ZERO, S::ONE);

    /// `w + xi + yj + zk`.
    #[must_use]
    #[inline]
    pub const fn new(w: S, x: S, y: S, z: S) -> Self {
        Self { w, x, y, z }
    }

    /// From `[w, x, y, z]`.
    #[must_use]
    #[inline]
    pub const fn from_array(a: [S; 4]) -> Self {
        Self::new(a[0], a[1], a[2], a[3])
    }

    /// As `[w, x, y, z]`.
    #[must_use]
    #[inline]
    pub fn to_array(self) -> [S; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// The pure quaternion `0 + v_x i + v_y j + v_z k` of a vector (essay §3.4's `p`).
    #[must_use]
    #[inline]
    pub fn pure(v: Vec3<S>) -> Self {
        Self::new(S::ZERO, v.x, v.y, v.z)
    }

    /// The imaginary (vector) part `(x, y, z)`.
    #[must_use]
    #[inline]
    pub fn vector(self) -> Vec3<S> {
        Vec3::new(self.x, self.y, self.z)
    }

    /// The Hamilton product `self · rhs` (essay §3.3.1; 16 mul, 12 add):
    ///
    /// ```text
    /// (a₁a₂ − b₁b₂ − c₁c₂ − d₁d₂)
    /// + (a₁b₂ + b₁a₂ + c₁d₂ − d₁c₂) i
    /// + (a₁c₂ − b₁d₂ + c₁a₂ + d₁b₂) j
    /// + (a₁d₂ + b₁c₂ − c₁b₂ + d₁a₂) k
    /// ```
    ///
    /// As rotations: `self · rhs` applies `rhs` first.
    ///
    /// ```
    /// # use rotmath::Quat;
    /// assert_eq!(Quat::<f64>::I.mul_quat(Quat::J), Quat::K);   // ij = k
    /// assert_eq!(Quat::<f64>::J.mul_quat(Quat::I), -Quat::K);  // ji = −k
    /// ```
    #[must_use]
    #[inline]
    pub fn mul_quat(self, rhs: Self) -> Self {
        let (a1, b1, c1, d1) = (self.w, self.x, self.y, self.z);
        let (a2, b2, c2, d2) = (rhs.w, rhs.x, rhs.y, rhs.z);
        // Written column by column — a₁·(a₂, b₂, c₂, d₂) + b₁·(−b₂, a₂, −d₂, c₂) + … — so the
        // optimizer can keep the four lanes in one SIMD register. `x − y` and `x + (−y)` are the
        // same IEEE operation, so this is exactly the formula above.
        Self::new(
            a1 * a2 + b1 * (-b2) + c1 * (-c2) + d1 * (-d2),
            a1 * b2 + b1 * a2 + c1 * d2 + d1 * (-c2),
            a1 * c2 + b1 * (-d2) + c1 * a2 + d1 * b2,
            a1 * d2 + b1 * c2 + c1 * (-b2) + d1 * a2,
        )
    }

    /// The conjugate `q* = a − bi − cj − dk` (essay §3.3.2).
    #[must_use]
    #[inline]
    pub fn conjugate(self) -> Self {
        Self::new(self.w, -self.x, -self.y, -self.z)
    }

    /// `q q* = a² + b² + c² + d²` (essay §3.3.3).
    #[must_use]
    #[inline]
    pub fn norm_squared(self) -> S {
        self.dot(self)
    }

    /// `|q| = √(a² + b² + c² + d²)` (essay §3.3.4). Does not overflow for huge components.
    #[must_use]
    pub fn norm(self) -> S {
        let n2 = self.norm_squared();
        if n2.is_finite() && n2 >= S::from_f64(1e-30) {
            return n2.sqrt();
        }
        let m = self.max_abs();
        if !(m > S::ZERO) || !m.is_finite() {
            return if m.is_finite() { S::ZERO } else { m };
        }
        self.unscale(m).norm_squared().sqrt() * m
    }

    /// `q / m`, component by component: for a subnormal `m` (below 1/f64::MAX), `1/m` is ∞ and
    /// `q·(1/m)` would turn zero components into NaN.
    fn unscale(self, m: S) -> Self {
        Self::new(self.w / m, self.x / m, self.y / m, self.z / m)
    }

    fn max_abs(self) -> S {
        self.w
            .abs()
            .max(self.x.abs())
            .max(self.y.abs())
            .max(self.z.abs())
    }

    /// The 4D dot product `a₁a₂ + b₁b₂ + c₁c₂ + d₁d₂` (cos of the angle between unit quaternions).
    #[must_use]
    #[inline]
    pub fn dot(self, o: Self) -> S {
        self.w * o.w + self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// `k q`.
    #[must_use]
    #[inline]
    pub fn scale(self, k: S) -> Self {
        Self::new(self.w * k, self.x * k, self.y * k, self.z * k)
    }

    /// Whether all four components are finite.
    #[must_use]
    #[inline]
    pub fn is_finite(self) -> bool {
        self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// `q / |q|` (essay §3.3.4). Errors on the zero quaternion or NaN/∞; works for tiny
    /// (1e-300) and huge (1e300) components.
    pub fn normalize(self) -> Result<Self, RotError> {
        Ok(match self.checked_norm_squared()? {
            NormSquared::Direct(n2) => {
                let n = n2.sqrt();
                Self::new(self.w / n, self.x / n, self.y / n, self.z / n)
            }
            NormSquared::Scaled { s, .. } => s.scale(S::ONE / s.norm_squared().sqrt()),
        })
    }

    /// The inverse `q⁻¹ = q* / |q|²` (essay §3.3.5), for any nonzero `q` (not only unit ones).
    /// Errors on the zero quaternion or NaN/∞, and when `q` is so small (|q| below about
    /// 1/f64::MAX, e.g. 1e-320) that `q⁻¹` would overflow.
    ///
    /// ```
    /// # use rotmath::Quat;
    /// let q = Quat::new(1.0_f64, 2.0, 3.0, 4.0);
    /// let p = q.mul_quat(q.inverse().unwrap());
    /// assert!((p.w - 1.0).abs() < 1e-14 && p.x.abs() < 1e-14);
    /// assert!(Quat::<f64>::ZERO.inverse().is_err());
    /// ```
    pub fn inverse(self) -> Result<Self, RotError> {
        Ok(match self.checked_norm_squared()? {
            NormSquared::Direct(n2) => self.conjugate().scale(S::ONE / n2),
            // q⁻¹ = (q/m)* / |q/m|² / m, which overflows when |q| is below about 1/f64::MAX.
            NormSquared::Scaled { m, s } => {
                let inverse = s.conjugate().scale(S::ONE / s.norm_squared()).unscale(m);
                if !inverse.is_finite() {
                    return Err(RotError::NonFinite {
                        what: "the inverse",
                    });
                }
                inverse
            }
        })
    }

    /// How [`normalize`](Self::normalize) and [`inverse`](Self::inverse) take `|q|²` without
    /// under- or overflow: directly when it is finite and at least 1e-30 (the usual path, and
    /// the one the cost table counts), else from `q / m`, `m` the largest |component|, so tiny
    /// (1e-300) and huge (1e300) components work. Errors on NaN/∞ and on the zero quaternion.
    fn checked_norm_squared(self) -> Result<NormSquared<S>, RotError> {
        if !self.is_finite() {
            return Err(RotError::NonFinite {
                what: "the quaternion",
            });
        }
        let n2 = self.norm_squared();
        if n2.is_finite() && n2 >= S::from_f64(1e-30) {
            return Ok(NormSquared::Direct(n2));
        }
        let m = self.max_abs();
        if !(m > S::ZERO) {
            return Err(RotError::ZeroQuaternion);
        }
        // Divide by m rather than multiply by 1/m: for a subnormal m, 1/m is ∞ and 0·∞ is NaN.
        Ok(NormSquared::Scaled {
            m,
            s: self.unscale(m),
        })
    }

    /// `cos(θ/2) + sin(θ/2)(n_x i + n_y j + n_z k)` for an axis already of unit length
    /// (not checked). 1 mul + 2 trig + 3 mul.
    #[must_use]
    #[inline]
    pub fn from_unit_axis_angle(unit_axis: Vec3<S>, angle: S) -> Self {
        let (s, c) = (angle * S::from_f64(0.5)).sin_cos();
        Self::new(c, unit_axis.x * s, unit_axis.y * s, unit_axis.z * s)
    }

    /// The rotation by `angle` radians about `axis` (any length; normalized here), built with
    /// the **half** angle (essay §3.4): `q = cos(θ/2) + (h/|h|) sin(θ/2)`. Errors on a zero axis
    /// ([`RotError::ZeroAxis`]) or NaN/∞.
    pub fn from_axis_angle(axis: Vec3<S>, angle: S) -> Result<Self, RotError> {
        finite(angle, "the angle")?;
        let n = Self::checked_axis(axis)?;
        Ok(Self::from_unit_axis_angle(n, angle))
    }

    pub(crate) fn checked_axis(axis: Vec3<S>) -> Result<Vec3<S>, RotError> {
        if !axis.is_finite() {
            return Err(RotError::NonFinite { what: "the axis" });
        }
        axis.normalize().map_err(|_| RotError::ZeroAxis)
    }

    /// Rotates `v` literally as `r = q p q*` with `p = 0 + v` (two full Hamilton products,
    /// 32 mul, 24 add), returning every step. Assumes `q` is a unit quaternion (for other `q`
    /// the result is also scaled by |q|²).
    ///
    /// ```
    /// # use rotmath::{Quat, Vec3};
    /// let q = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 1.0_f64).unwrap();
    /// let lit = q.rotate_literal(Vec3::new(1.0, 0.0, 0.0));
    /// assert_eq!(lit.qp.w, 0.0); // v ⊥ axis: q p is still pure
    /// ```
    #[must_use]
    pub fn rotate_literal(self, v: Vec3<S>) -> LiteralRotation<S> {
        let p = Self::pure(v);
        let qp = self.mul_quat(p);
        let qpq_conj = qp.mul_quat(self.conjugate());
        LiteralRotation {
            p,
            qp,
            qpq_conj,
            result: qpq_conj.vector(),
        }
    }

    /// Rotates `v` by the unit quaternion `q = (w, u)` in the optimized form
    /// `t = 2 u×v`, `v' = v + w t + u×t` (= v + 2w(u×v) + 2u×(u×v); 18 mul, 12 add).
    #[must_use]
    #[inline]
    pub fn mul_vec3(self, v: Vec3<S>) -> Vec3<S> {
        let u = self.vector();
        let t = u.cross(v) * S::from_f64(2.0);
        v + t * self.w + u.cross(t)
    }

    /// The rotation matrix of a **unit** quaternion (essay §3.4, final form; 18 mul, 12 add):
    ///
    /// ```text
    /// [ 1 − 2(c² + d²)   2(bc − ad)       2(ac + bd)     ]
    /// [ 2(ad + bc)       1 − 2(b² + d²)   2(cd − ab)     ]
    /// [ 2(bd − ac)       2(ab + cd)       1 − 2(b² + c²) ]
    /// ```
    #[must_use]
    pub fn to_mat3(self) -> Mat3<S> {
        let (a, b, c, d) = (self.w, self.x, self.y, self.z);
        let two = S::from_f64(2.0);
        let (bb, cc, dd) = (b * b, c * c, d * d);
        let (bc, bd, cd) = (b * c, b * d, c * d);
        let (ab, ac, ad) = (a * b, a * c, a * d);
        Mat3::from_rows([
            [S::ONE - two * (cc + dd), two * (bc - ad), two * (ac + bd)],
            [two * (ad + bc), S::ONE - two * (bb + dd), two * (cd - ab)],
            [two * (bd - ac), two * (ab + cd), S::ONE - two * (bb + cc)],
        ])
    }

    /// The rotation matrix of **any nonzero** quaternion: the essay's §3.4 form before using
    /// |q| = 1 (`a² + b² − c² − d²` on the diagonal), divided by |q|². Equals
    /// `normalize(q).to_mat3()`. Errors on zero or NaN/∞.
    pub fn to_mat3_general(self) -> Result<Mat3<S>, RotError> {
        let q = if self.norm_squared().is_finite() {
            self
        } else {
            self.normalize()?
        };
        if !q.is_finite() {
            return Err(RotError::NonFinite {
                what: "the quaternion",
            });
        }
        let n = q.norm_squared();
        if !(n > S::ZERO) {
            return Err(RotError::ZeroQuaternion);
        }
        let (a, b, c, d) = (q.w, q.x, q.y, q.z);
        let inv = S::ONE / n;
        let two = S::from_f64(2.0) * inv;
        let (aa, bb, cc, dd) = (a * a, b * b, c * c, d * d);
        let (bc, bd, cd) = (b * c, b * d, c * d);
        let (ab, ac, ad) = (a * b, a * c, a * d);
        Ok(Mat3::from_rows([
            [(aa + bb - cc - dd) * inv, two * (bc - ad), two * (ac + bd)],
            [two * (ad + bc), (aa - bb + cc - dd) * inv, two * (cd - ab)],
            [two * (bd - ac), two * (ab + cd), (aa - bb - cc + dd) * inv],
        ]))
    }

    /// The unit quaternion of a rotation matrix, by Shepperd's method: of `4w² = 1 + tr`,
    /// `4x² = 1 + m00 − m11 − m22`, … take the square root of the **largest** and get the other
    /// three from sums/differences of off-diagonal entries divided by it — accurate for every
    /// rotation, including 180° turns where `w = 0`. The matrix is validated first
    /// ([`Mat3::check_rotation`]). The result is normalized and [`canonical`](Self::canonical)
    /// (w ≥ 0).
    ///
    /// ```
    /// # use rotmath::{Mat3, Quat};
    /// let half_turn_about_x = Mat3::from_rows([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]);
    /// assert_eq!(Quat::from_mat3(&half_turn_about_x).unwrap(), Quat::new(0.0, 1.0, 0.0, 0.0));
    /// ```
    pub fn from_mat3(m: &Mat3<S>) -> Result<Self, RotError> {
        m.check_rotation()?;
        Ok(Self::from_mat3_unchecked(m))
    }

    /// [`from_mat3`](Self::from_mat3) without the validation (the input is assumed to be a
    /// rotation; anything else gives some unit quaternion, or the identity if nothing sensible can
    /// be computed — never a panic).
    #[must_use]
    pub fn from_mat3_unchecked(m: &Mat3<S>) -> Self {
        let g = |r, c| m.get(r, c);
        let (m00, m11, m22) = (g(0, 0), g(1, 1), g(2, 2));
        let tr = m00 + m11 + m22;
        let one = S::ONE;
        let half = S::from_f64(0.5);
        let q = if tr >= m00 && tr >= m11 && tr >= m22 {
            let r = (one + tr).sqrt();
            let f = half / r;
            Self::new(
                half * r,
                (g(2, 1) - g(1, 2)) * f,
                (g(0, 2) - g(2, 0)) * f,
                (g(1, 0) - g(0, 1)) * f,
            )
        } else if m00 >= m11 && m00 >= m22 {
            let r = (one + m00 - m11 - m22).sqrt();
            let f = half / r;
            Self::new(
                (g(2, 1) - g(1, 2)) * f,
                half * r,
                (g(0, 1) + g(1, 0)) * f,
                (g(0, 2) + g(2, 0)) * f,
            )
        } else if m11 >= m22 {
            let r = (one - m00 + m11 - m22).sqrt();
            let f = half / r;
            Self::new(
                (g(0, 2) - g(2, 0)) * f,
                (g(0, 1) + g(1, 0)) * f,
                half * r,
                (g(1, 2) + g(2, 1)) * f,
            )
        } else {
            let r = (one - m00 - m11 + m22).sqrt();
            let f = half / r;
            Self::new(
                (g(1, 0) - g(0, 1)) * f,
                (g(0, 2) + g(2, 0)) * f,
                (g(1, 2) + g(2, 1)) * f,
                half * r,
            )
        };
        q.normalize().map(Self::canonical).unwrap_or(Self::IDENTITY)
    }

    /// Axis and angle (radians, in [0, π]) of the rotation. The quaternion need not be unit. The
    /// sign is made canonical first, so the angle never exceeds π. For the identity (and the zero
    /// quaternion) the axis is defined as `(1, 0, 0)` and the angle 0.
    ///
    /// ```
    /// # use rotmath::{Quat, Vec3};
    /// let (axis, angle) = Quat::<f64>::IDENTITY.to_axis_angle();
    /// assert_eq!((axis, angle), (Vec3::new(1.0, 0.0, 0.0), 0.0));
    /// ```
    #[must_use]
    pub fn to_axis_angle(self) -> (Vec3<S>, S) {
        let q = self.canonical();
        let v = q.vector();
        match v.normalize() {
            Ok(axis) => {
                // |v| without under/overflow
                let s = Quat::pure(v).norm();
                (axis, S::from_f64(2.0) * s.atan2(q.w))
            }
            Err(_) => (Vec3::X, S::ZERO),
        }
    }

    /// The representative with `w ≥ 0` (and, if `w == 0`, the first nonzero of x, y, z
    /// positive). `q` and `−q` are the same rotation; this picks one.
    #[must_use]
    pub fn canonical(self) -> Self {
        let flip = if self.w != S::ZERO {
            self.w < S::ZERO
        } else if self.x != S::ZERO {
            self.x < S::ZERO
        } else if self.y != S::ZERO {
            self.y < S::ZERO
        } else {
            self.z < S::ZERO
        };
        if flip {
            -self
        } else {
            self
        }
    }

    /// The rotation angle (radians, 0..π) between two rotations: the angle of `a* b`,
    /// `2·atan2(|vec(a* b)|, |w(a* b)|)`. Does not need unit inputs; `q` and `−q` are at
    /// distance 0.
    #[must_use]
    pub fn angle_to(self, other: Self) -> S {
        let r = self.conjugate().mul_quat(other);
        let v = r.vector();
        let vl = Quat::new(S::ZERO, v.x, v.y, v.z).norm();
        S::from_f64(2.0) * vl.atan2(r.w.abs())
    }

    /// Whether `self` and `other` are the same rotation to within `tol` radians
    /// (`angle_to ≤ tol`; `q` and `−q` count as the same).
    #[must_use]
    pub fn is_same_rotation(self, other: Self, tol: S) -> bool {
        self.angle_to(other) <= tol
    }

    /// Converts the component type (via `f64`).
    #[must_use]
    pub fn cast<T: Scalar>(self) -> Quat<T> {
        Quat::from_array(self.to_array().map(cast_scalar))
    }
}

/// See [`Quat::checked_norm_squared`].
enum NormSquared<S> {
    /// `|q|²`, safe to use as it is.
    Direct(S),
    /// `s = q / m`, with `m` the largest |component| of `q`.
    Scaled { m: S, s: Quat<S> },
}

impl<S: Scalar> Mul for Quat<S> {
    type Output = Self;
    /// The Hamilton product (see [`Quat::mul_quat`]).
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.mul_quat(rhs)
    }
}

impl<S: Scalar> Mul<Vec3<S>> for Quat<S> {
    type Output = Vec3<S>;
    /// Rotates the vector ([`Quat::mul_vec3`]).
    #[inline]
    fn mul(self, v: Vec3<S>) -> Vec3<S> {
        self.mul_vec3(v)
    }
}

componentwise_ops!(Quat { w, x, y, z });
