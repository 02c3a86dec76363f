//! Transformation matrices: 2×2 (essay §2.1) and 3×3 (§2.2, §2.3.2), column-major.
//!
//! Both types store their columns, which are the essay's "images of the basis vectors":
//! `M = [x⃗ y⃗ z⃗]`, where x⃗ = M·(1,0,0) and so on. `M·v = vₓ x⃗ + v_y y⃗ + v_z z⃗`.

use core::ops::Mul;

use serde::{Deserialize, Serialize};

use crate::axis::Axis;
use crate::error::RotError;
use crate::scalar::Scalar;
use crate::vec::{Vec2, Vec3};

/// Relative tolerance used by [`Mat2::classify`]: two lengths are "equal", a dot product is
/// "zero" and a determinant is "zero" when within `1e-6` of the scale of the matrix (products of
/// column lengths).
pub const CLASSIFY_TOLERANCE: f64 = 1e-6;

/// Tolerance of [`Mat3::check_rotation`] for `f64` (and [`Counted`](crate::Counted)):
/// every entry of MᵀM − I and the determinant's distance from +1 must be at most `1e-6`.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// Tolerance of [`Mat3::check_rotation`] for `f32` matrices: `1e-4` (f32 carries ~7 digits).
pub const ROTATION_TOLERANCE_F32: f64 = 1e-4;

/// What kind of linear map a [`Mat2`] is (see [`Mat2::classify`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Transform2Kind {
    /// Orthonormal columns, determinant +1.
    Rotation,
    /// Orthogonal columns of equal length ≠ 1, determinant > 0: a rotation times a uniform scale.
    RotationWithScale,
    /// Any other map with determinant > 0: shear or non-uniform stretch (the essay's
    /// "deformation" — the axes are turned by different angles or stretched by different
    /// amounts).
    Shear,
    /// Determinant < 0: the map flips orientation (contains a mirror).
    Reflection,
    /// Determinant 0 (within tolerance): the plane is squashed onto a line or a point.
    Singular,
}

/// A 2×2 matrix stored by columns: `M = [x⃗ y⃗]` with x⃗ = M·(1,0) and y⃗ = M·(0,1) (essay §2.1).
///
/// ```
/// # use rotmath::{Mat2, Vec2};
/// // The essay's 30° example: (1, 0) turns to (cos 30°, sin 30°) = (0.8660…, 0.5).
/// let r = Mat2::from_angle(30f64.to_radians());
/// let b = r.mul_vec2(Vec2::new(1.0, 0.0));
/// assert!((b.x - 0.8660254037844386).abs() < 1e-15 && (b.y - 0.5).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[repr(C)]
pub struct Mat2<S> {
    /// First column x⃗: the image of (1, 0).
    pub x_axis: Vec2<S>,
    /// Second column y⃗: the image of (0, 1).
    pub y_axis: Vec2<S>,
}

impl<S: Scalar> Mat2<S> {
    /// The identity `M₀ = [[1, 0], [0, 1]]`.
    pub const IDENTITY: Self = Self::from_cols(Vec2::X, Vec2::Y);

    /// `M = [x⃗ y⃗]` from the images of the basis vectors (any two vectors: this covers
    /// rotations, scales, shears and reflections).
    #[must_use]
    #[inline]
    pub const fn from_cols(x_image: Vec2<S>, y_image: Vec2<S>) -> Self {
        Self {
            x_axis: x_image,
            y_axis: y_image,
        }
    }

    /// From rows `[[m00, m01], [m10, m11]]`.
    #[must_use]
    #[inline]
    pub fn from_rows(rows: [[S; 2]; 2]) -> Self {
        Self::from_cols(
            Vec2::new(rows[0][0], rows[1][0]),
            Vec2::new(rows[0][1], rows[1][1]),
        )
    }

    /// `R(θ) = [[cos θ, −sin θ], [sin θ, cos θ]]`, anticlockwise by θ radians (essay §2.1).
    #[must_use]
    #[inline]
    pub fn from_angle(theta: S) -> Self {
        let (s, c) = theta.sin_cos();
        Self::from_cols(Vec2::new(c, s), Vec2::new(-s, c))
    }

    /// Entry in row `r`, column `c`. Indices above 1 are read as 1 (this never panics).
    #[must_use]
    #[inline]
    pub fn get(&self, r: usize, c: usize) -> S {
        let col = if c == 0 { self.x_axis } else { self.y_axis };
        if r == 0 {
            col.x
        } else {
            col.y
        }
    }

    /// `M v = [x_x v_x + y_x v_y, x_y v_x + y_y v_y]` (4 mul, 2 add).
    #[must_use]
    #[inline]
    pub fn mul_vec2(&self, v: Vec2<S>) -> Vec2<S> {
        self.x_axis * v.x + self.y_axis * v.y
    }

    /// The product `self · rhs`, the map that applies `rhs` **first**, then `self` (right to
    /// left, essay §2.1: T₁ then T₂ is `T₂·T₁`).
    #[must_use]
    #[inline]
    pub fn mul_mat2(&self, rhs: &Self) -> Self {
        Self::from_cols(self.mul_vec2(rhs.x_axis), self.mul_vec2(rhs.y_axis))
    }

    /// `det M = x_x y_y − y_x x_y` (the signed area of the image of the unit square).
    #[must_use]
    #[inline]
    pub fn determinant(&self) -> S {
        self.x_axis.perp_dot(self.y_axis)
    }

    /// The transpose.
    #[must_use]
    #[inline]
    pub fn transpose(&self) -> Self {
        Self::from_cols(
            Vec2::new(self.x_axis.x, self.y_axis.x),
            Vec2::new(self.x_axis.y, self.y_axis.y),
        )
    }

    /// Classifies the map, with the relative tolerance [`CLASSIFY_TOLERANCE`]: with
    /// `lx = |x⃗|`, `ly = |y⃗|` and `s = lx·ly`,
    /// * `|det| ≤ tol·s` (or a zero column) → [`Singular`](Transform2Kind::Singular);
    /// * `det < 0` → [`Reflection`](Transform2Kind::Reflection);
    /// * `|x⃗·y⃗| ≤ tol·s` and `|lx − ly| ≤ tol·max(lx, ly)`: if also `|lx − 1| ≤ tol` →
    ///   [`Rotation`](Transform2Kind::Rotation), else
    ///   [`RotationWithScale`](Transform2Kind::RotationWithScale);
    /// * otherwise [`Shear`](Transform2Kind::Shear).
    ///
    /// NaN or infinite entries give `Singular`.
    ///
    /// ```
    /// # use rotmath::{Mat2, Transform2Kind, Vec2};
    /// let r = |d: f64| Vec2::new(d.to_radians().cos(), d.to_radians().sin());
    /// // Essay Figure 3: x' turned 30°, y' turned 45° → a shear.
    /// let m = Mat2::from_cols(r(30.0), r(90.0 + 45.0));
    /// assert_eq!(m.classify(), Transform2Kind::Shear);
    /// assert_eq!(Mat2::from_angle(0.3_f64).classify(), Transform2Kind::Rotation);
    /// ```
    #[must_use]
    pub fn classify(&self) -> Transform2Kind {
        let tol = S::from_f64(CLASSIFY_TOLERANCE);
        let finite = [self.x_axis.x, self.x_axis.y, self.y_axis.x, self.y_axis.y]
            .iter()
            .all(|v| v.is_finite());
        if !finite {
            return Transform2Kind::Singular;
        }
        let lx = self.x_axis.length();
        let ly = self.y_axis.length();
        let scale = lx * ly;
        let det = self.determinant();
        if !(scale > S::ZERO) || det.abs() <= tol * scale {
            return Transform2Kind::Singular;
        }
        if det < S::ZERO {
            return Transform2Kind::Reflection;
        }
        let orthogonal = self.x_axis.dot(self.y_axis).abs() <= tol * scale;
        let equal = (lx - ly).abs() <= tol * lx.max(ly);
        if orthogonal && equal {
            if (lx - S::ONE).abs() <= tol {
                Transform2Kind::Rotation
            } else {
                Transform2Kind::RotationWithScale
            }
        } else {
            Transform2Kind::Shear
        }
    }
}

impl<S: Scalar> Mul for Mat2<S> {
    type Output = Self;
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.mul_mat2(&rhs)
    }
}

/// A 3×3 matrix stored by columns: `M = [x⃗ y⃗ z⃗]`, where x⃗ = M·x⃗₀ etc. are the images of the
/// basis vectors (essay §2.2).
///
/// ```
/// # use rotmath::{Mat3, Vec3};
/// let m = Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
/// assert_eq!(m.col(0), Vec3::new(1.0, 4.0, 7.0)); // x⃗ = M·(1,0,0) is the first COLUMN
/// assert_eq!(m.get(0, 2), 3.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[repr(C)]
pub struct Mat3<S> {
    /// First column x⃗ = M·(1, 0, 0).
    pub x_axis: Vec3<S>,
    /// Second column y⃗ = M·(0, 1, 0).
    pub y_axis: Vec3<S>,
    /// Third column z⃗ = M·(0, 0, 1).
    pub z_axis: Vec3<S>,
}

impl<S: Scalar> Mat3<S> {
    /// The identity `M₀`.
    pub const IDENTITY: Self = Self::from_cols(Vec3::X, Vec3::Y, Vec3::Z);

    /// `M = [x⃗ y⃗ z⃗]` from the images of the three basis vectors.
    #[must_use]
    #[inline]
    pub const fn from_cols(x_image: Vec3<S>, y_image: Vec3<S>, z_image: Vec3<S>) -> Self {
        Self {
            x_axis: x_image,
            y_axis: y_image,
            z_axis: z_image,
        }
    }

    /// From rows, as a matrix is written on paper: `rows[r][c]` is the entry in row r, column c.
    #[must_use]
    #[inline]
    pub fn from_rows(rows: [[S; 3]; 3]) -> Self {
        Self::from_cols(
            Vec3::new(rows[0][0], rows[1][0], rows[2][0]),
            Vec3::new(rows[0][1], rows[1][1], rows[2][1]),
            Vec3::new(rows[0][2], rows[1][2], rows[2][2]),
        )
    }

    /// The rows, as written on paper: `[[m00, m01, m02], [m10, ...], [...]]`.
    #[must_use]
    #[inline]
    pub fn to_rows(&self) -> [[S; 3]; 3] {
        [
            self.row(0).to_array(),
            self.row(1).to_array(),
            self.row(2).to_array(),
        ]
    }

    /// Column `i` (0, 1 or 2; larger values give column 2 — this never panics).
    #[must_use]
    #[inline]
    pub fn col(&self, i: usize) -> Vec3<S> {
        match i {
            0 => self.x_axis,
            1 => self.y_axis,
            _ => self.z_axis,
        }
    }

    /// Row `i` (0, 1 or 2; larger values give row 2 — this never panics).
    #[must_use]
    #[inline]
    pub fn row(&self, i: usize) -> Vec3<S> {
        let pick = |v: Vec3<S>| match i {
            0 => v.x,
            1 => v.y,
            _ => v.z,
        };
        Vec3::new(pick(self.x_axis), pick(self.y_axis), pick(self.z_axis))
    }

    /// The entry in row `r`, column `c` (indices above 2 are read as 2).
    #[must_use]
    #[inline]
    pub fn get(&self, r: usize, c: usize) -> S {
        let col = self.col(c);
        match r {
            0 => col.x,
            1 => col.y,
            _ => col.z,
        }
    }

    /// `M v = vₓ x⃗ + v_y y⃗ + v_z z⃗` (essay §2.2; 9 mul, 6 add).
    #[must_use]
    #[inline]
    pub fn mul_vec3(&self, v: Vec3<S>) -> Vec3<S> {
        Vec3::new(
            self.x_axis.x * v.x + self.y_axis.x * v.y + self.z_axis.x * v.z,
            self.x_axis.y * v.x + self.y_axis.y * v.y + self.z_axis.y * v.z,
            self.x_axis.z * v.x + self.y_axis.z * v.y + self.z_axis.z * v.z,
        )
    }

    /// `self · rhs`: applies `rhs` first, then `self` (27 mul, 18 add).
    #[must_use]
    #[inline]
    pub fn mul_mat3(&self, rhs: &Self) -> Self {
        Self::from_cols(
            self.mul_vec3(rhs.x_axis),
            self.mul_vec3(rhs.y_axis),
            self.mul_vec3(rhs.z_axis),
        )
    }

    /// Mᵀ (for a rotation, its inverse).
    #[must_use]
    #[inline]
    pub fn transpose(&self) -> Self {
        Self::from_cols(self.row(0), self.row(1), self.row(2))
    }

    /// `det M = x⃗ · (y⃗ × z⃗)` (+1 for a rotation, −1 for a rotation with a mirror).
    #[must_use]
    #[inline]
    pub fn determinant(&self) -> S {
        self.x_axis.dot(self.y_axis.cross(self.z_axis))
    }

    /// `k M`.
    #[must_use]
    #[inline]
    pub fn scale(&self, k: S) -> Self {
        Self::from_cols(self.x_axis * k, self.y_axis * k, self.z_axis * k)
    }

    /// `M + N`, entry by entry.
    #[must_use]
    #[inline]
    pub fn add_mat3(&self, o: &Self) -> Self {
        Self::from_cols(
            self.x_axis + o.x_axis,
            self.y_axis + o.y_axis,
            self.z_axis + o.z_axis,
        )
    }

    /// Largest |entry| of `self − o`.
    #[must_use]
    pub fn max_abs_diff(&self, o: &Self) -> S {
        let mut m = S::ZERO;
        for c in 0..3 {
            let d = self.col(c) - o.col(c);
            m = m.max(d.x.abs()).max(d.y.abs()).max(d.z.abs());
        }
        m
    }

    /// Whether every entry is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.x_axis.is_finite() && self.y_axis.is_finite() && self.z_axis.is_finite()
    }

    /// Converts the entry type (via `f64`).
    #[must_use]
    pub fn cast<T: Scalar>(&self) -> Mat3<T> {
        Mat3::from_cols(self.x_axis.cast(), self.y_axis.cast(), self.z_axis.cast())
    }

    /// Rotation by θ about the X axis (essay §2.3.2):
    /// `Rx(θ) = [[1, 0, 0], [0, cos θ, −sin θ], [0, sin θ, cos θ]]`;
    /// its columns are x⃗_r = (1,0,0), y⃗_r = (0, cos θ, sin θ), z⃗_r = (0, −sin θ, cos θ).
    #[must_use]
    #[inline]
    pub fn from_rotation_x(theta: S) -> Self {
        let (s, c) = theta.sin_cos();
        let (o, l) = (S::ZERO, S::ONE);
        Self::from_cols(Vec3::new(l, o, o), Vec3::new(o, c, s), Vec3::new(o, -s, c))
    }

    /// Rotation by θ about the Y axis: `Ry(θ) = [[cos θ, 0, sin θ], [0, 1, 0], [−sin θ, 0, cos θ]]`.
    #[must_use]
    #[inline]
    pub fn from_rotation_y(theta: S) -> Self {
        let (s, c) = theta.sin_cos();
        let (o, l) = (S::ZERO, S::ONE);
        Self::from_cols(Vec3::new(c, o, -s), Vec3::new(o, l, o), Vec3::new(s, o, c))
    }

    /// Rotation by θ about the Z axis: `Rz(θ) = [[cos θ, −sin θ, 0], [sin θ, cos θ, 0], [0, 0, 1]]`.
    #[must_use]
    #[inline]
    pub fn from_rotation_z(theta: S) -> Self {
        let (s, c) = theta.sin_cos();
        let (o, l) = (S::ZERO, S::ONE);
        Self::from_cols(Vec3::new(c, s, o), Vec3::new(-s, c, o), Vec3::new(o, o, l))
    }

    /// [`from_rotation_x`](Self::from_rotation_x), [`from_rotation_y`](Self::from_rotation_y) or
    /// [`from_rotation_z`](Self::from_rotation_z) by axis.
    #[must_use]
    #[inline]
    pub fn from_rotation(axis: Axis, theta: S) -> Self {
        match axis {
            Axis::X => Self::from_rotation_x(theta),
            Axis::Y => Self::from_rotation_y(theta),
            Axis::Z => Self::from_rotation_z(theta),
        }
    }

    /// Largest |entry| of MᵀM − I: 0 for orthonormal columns.
    #[must_use]
    pub fn orthonormality_error(&self) -> S {
        let mut worst = S::ZERO;
        for i in 0..3 {
            for j in 0..3 {
                let d = self.col(i).dot(self.col(j)) - if i == j { S::ONE } else { S::ZERO };
                worst = worst.max(d.abs());
            }
        }
        worst
    }

    /// Checks that this is a rotation: finite, orthonormal columns (largest |MᵀM − I| entry at most
    /// [`ROTATION_TOLERANCE`] = 1e-6, or [`ROTATION_TOLERANCE_F32`] = 1e-4 for `f32`), and
    /// determinant +1 (within 3× the tolerance). A mirror (det −1) is reported as
    /// [`RotError::NotProperRotation`].
    ///
    /// ```
    /// # use rotmath::{Mat3, RotError};
    /// assert!(Mat3::from_rotation_x(0.5_f64).check_rotation().is_ok());
    /// let mirror = Mat3::from_rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]);
    /// assert!(matches!(mirror.check_rotation(), Err(RotError::NotProperRotation { .. })));
    /// let scaled = Mat3::from_rotation_x(0.5_f64).scale(2.0);
    /// assert!(matches!(scaled.check_rotation(), Err(RotError::NotOrthonormal { .. })));
    /// ```
    pub fn check_rotation(&self) -> Result<(), RotError> {
        let tol = if S::epsilon().to_f64() > 1e-10 {
            ROTATION_TOLERANCE_F32
        } else {
            ROTATION_TOLERANCE
        };
        self.check_rotation_with_tolerance(tol)
    }

    /// [`check_rotation`](Self::check_rotation) with a tolerance of your choice.
    pub fn check_rotation_with_tolerance(&self, tolerance: f64) -> Result<(), RotError> {
        if !self.is_finite() {
            return Err(RotError::NonFinite { what: "the matrix" });
        }
        let dev = self.orthonormality_error().to_f64();
        if dev.is_nan() || dev > tolerance {
            return Err(RotError::NotOrthonormal {
                max_deviation: dev,
                tolerance,
            });
        }
        let det = self.determinant().to_f64();
        if (det - 1.0).abs() > 3.0 * tolerance {
            return Err(RotError::NotProperRotation { determinant: det });
        }
        Ok(())
    }

    /// The rotation nearest to this matrix (in the Frobenius norm): the orthogonal factor `R` of
    /// the polar decomposition `M = R·S` (`S` symmetric positive definite), found by Newton's
    /// iteration `R ← (R + R⁻ᵀ)/2`, which converges quadratically. This is what "make it a
    /// rotation" should mean; [`orthonormalize`](Self::orthonormalize) (Gram–Schmidt) instead
    /// keeps the direction of the first column, which is not the nearest rotation in general.
    ///
    /// Errors: a NaN/∞ entry, a singular matrix, or a determinant ≤ 0 (the nearest orthogonal
    /// matrix is then a reflection, not a rotation: [`RotError::NotProperRotation`]).
    ///
    /// ```
    /// # use rotmath::Mat3;
    /// let m = Mat3::from_rows([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0_f64]]);
    /// let r = m.nearest_rotation().unwrap();
    /// assert!(r.orthonormality_error() < 1e-12 && (r.determinant() - 1.0).abs() < 1e-12);
    /// // a shear in the xy-plane: the nearest rotation turns about z by atan(0.1/2)
    /// assert!((r.get(0, 1) - (0.05_f64).atan().sin()).abs() < 1e-12);
    /// ```
    pub fn nearest_rotation(&self) -> Result<Self, RotError> {
        if !self.is_finite() {
            return Err(RotError::NonFinite { what: "the matrix" });
        }
        let det = self.determinant();
        if !(det.abs() > S::epsilon() * S::from_f64(1e3)) {
            return Err(RotError::SingularMatrix);
        }
        if !(det > S::ZERO) {
            return Err(RotError::NotProperRotation {
                determinant: det.to_f64(),
            });
        }
        let half = S::from_f64(0.5);
        let mut r = *self;
        for _ in 0..64 {
            let inv_t = r.inverse_transpose().ok_or(RotError::SingularMatrix)?;
            let next = r.add_mat3(&inv_t).scale(half);
            let change = next.max_abs_diff(&r);
            r = next;
            if !(change > S::epsilon() * S::from_f64(8.0)) {
                break;
            }
        }
        Ok(r)
    }

    /// `M⁻ᵀ`, from the cofactor matrix: `cof(M) / det M`. `None` when singular.
    fn inverse_transpose(&self) -> Option<Self> {
        let (a, b, c) = (self.x_axis, self.y_axis, self.z_axis);
        // For M = [a b c] (columns), the cofactor matrix has columns b×c, c×a, a×b.
        let det = a.dot(b.cross(c));
        if !(det.abs() > S::ZERO) {
            return None;
        }
        let k = S::ONE / det;
        Some(Self::from_cols(
            b.cross(c).scale(k),
            c.cross(a).scale(k),
            a.cross(b).scale(k),
        ))
    }

    /// The rotation nearest in spirit to a nearly-orthonormal matrix, by Gram–Schmidt: x⃗ keeps
    /// its direction, y⃗ keeps the plane of x⃗ and y⃗, and z⃗ becomes x⃗ × y⃗ (so the result
    /// always has determinant +1, even if the input had a mirror). Errors if x⃗ or y⃗ are (nearly)
    /// zero or parallel, or on NaN/∞.
    pub fn orthonormalize(&self) -> Result<Self, RotError> {
        if !self.is_finite() {
            return Err(RotError::NonFinite { what: "the matrix" });
        }
        let x = self
            .x_axis
            .normalize()
            .map_err(|_| RotError::SingularMatrix)?;
        let y = self.y_axis - x * x.dot(self.y_axis);
        let ylen = y.length();
        let tiny = S::from_f64(1e3) * S::epsilon() * self.y_axis.length();
        if !(ylen > tiny) {
            return Err(RotError::SingularMatrix);
        }
        let y = y * (S::ONE / ylen);
        Ok(Self::from_cols(x, y, x.cross(y)))
    }

    /// The 2D translation by `t` as a 3×3 homogeneous matrix `[[1, 0, tₓ], [0, 1, t_y], [0, 0, 1]]`,
    /// acting on points `(x, y, 1)`. (A 2×2 matrix cannot translate: `M·0 = 0` always.)
    #[must_use]
    pub fn translation_2d(t: Vec2<S>) -> Self {
        let (o, l) = (S::ZERO, S::ONE);
        Self::from_cols(
            Vec3::new(l, o, o),
            Vec3::new(o, l, o),
            Vec3::new(t.x, t.y, l),
        )
    }

    /// A 2×2 linear map as a 3×3 homogeneous matrix `[[M, 0], [0, 1]]`.
    #[must_use]
    pub fn from_mat2_homogeneous(m: &Mat2<S>) -> Self {
        let o = S::ZERO;
        Self::from_cols(
            Vec3::new(m.x_axis.x, m.x_axis.y, o),
            Vec3::new(m.y_axis.x, m.y_axis.y, o),
            Vec3::new(o, o, S::ONE),
        )
    }

    /// Rotation by θ about the point `c` in 2D, as a homogeneous matrix `T(c)·R(θ)·T(−c)`:
    /// move `c` to the origin, rotate, move back. `p ↦ c + R(θ)(p − c)`.
    #[must_use]
    pub fn rotation_2d_about(theta: S, c: Vec2<S>) -> Self {
        Self::translation_2d(c)
            .mul_mat3(&Self::from_mat2_homogeneous(&Mat2::from_angle(theta)))
            .mul_mat3(&Self::translation_2d(-c))
    }

    /// Applies a homogeneous 2D matrix to the point `p` (as `(pₓ, p_y, 1)`).
    #[must_use]
    pub fn transform_point_2d(&self, p: Vec2<S>) -> Vec2<S> {
        let r = self.mul_vec3(Vec3::new(p.x, p.y, S::ONE));
        Vec2::new(r.x, r.y)
    }
}

impl<S: Scalar> Mul for Mat3<S> {
    type Output = Self;
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.mul_mat3(&rhs)
    }
}

impl<S: Scalar> Mul<Vec3<S>> for Mat3<S> {
    type Output = Vec3<S>;
    #[inline]
    fn mul(self, v: Vec3<S>) -> Vec3<S> {
        self.mul_vec3(v)
    }
}
