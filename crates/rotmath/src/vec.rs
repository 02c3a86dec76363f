//! 2D and 3D vectors (essay §2.1 and §2.2: points as column vectors).

use serde::{Deserialize, Serialize};

use crate::error::RotError;
use crate::scalar::{cast_scalar, Scalar};

/// `+`, binary and unary `−` on `$T<S>` component by component (`$T::new` takes the components
/// in the order listed); with `scale`, also `v * k` as `v.scale(k)`.
macro_rules! componentwise_ops {
    ($T:ident { $($c:ident),+ } $(, $scale:ident)?) => {
        impl<S: $crate::scalar::Scalar> core::ops::Add for $T<S> {
            type Output = Self;
            #[inline]
            fn add(self, o: Self) -> Self {
                Self::new($(self.$c + o.$c),+)
            }
        }
        impl<S: $crate::scalar::Scalar> core::ops::Sub for $T<S> {
            type Output = Self;
            #[inline]
            fn sub(self, o: Self) -> Self {
                Self::new($(self.$c - o.$c),+)
            }
        }
        impl<S: $crate::scalar::Scalar> core::ops::Neg for $T<S> {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self::new($(-self.$c),+)
            }
        }
        $(
            impl<S: $crate::scalar::Scalar> core::ops::Mul<S> for $T<S> {
                type Output = Self;
                #[inline]
                fn mul(self, k: S) -> Self {
                    self.$scale(k)
                }
            }
        )?
    };
}
pub(crate) use componentwise_ops;

/// A 2D column vector `[x, y]ᵀ` (essay §2.1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[repr(C)]
pub struct Vec2<S> {
    /// x coordinate.
    pub x: S,
    /// y coordinate.
    pub y: S,
}

impl<S: Scalar> Vec2<S> {
    /// (0, 0).
    pub const ZERO: Self = Self::new(S::ZERO, S::ZERO);
    /// The basis vector (1, 0).
    pub const X: Self = Self::new(S::ONE, S::ZERO);
    /// The basis vector (0, 1).
    pub const Y: Self = Self::new(S::ZERO, S::ONE);

    /// `(x, y)`.
    #[must_use]
    #[inline]
    pub const fn new(x: S, y: S) -> Self {
        Self { x, y }
    }
    /// `a·b = aₓbₓ + a_y b_y`.
    #[must_use]
    #[inline]
    pub fn dot(self, o: Self) -> S {
        self.x * o.x + self.y * o.y
    }
    /// The 2D cross product (z of the 3D one): `aₓb_y − a_y bₓ`.
    #[must_use]
    #[inline]
    pub fn perp_dot(self, o: Self) -> S {
        self.x * o.y - self.y * o.x
    }
    /// `|v| = √(x² + y²)`.
    #[must_use]
    #[inline]
    pub fn length(self) -> S {
        self.dot(self).sqrt()
    }
    /// `v / |v|`; errors on the zero vector or on NaN/∞.
    ///
    /// ```
    /// # use rotmath::Vec2;
    /// assert_eq!(Vec2::new(3.0, 4.0).normalize().unwrap(), Vec2::new(0.6, 0.8));
    /// assert!(Vec2::new(0.0, 0.0).normalize().is_err());
    /// ```
    pub fn normalize(self) -> Result<Self, RotError> {
        if !(self.x.is_finite() && self.y.is_finite()) {
            return Err(RotError::NonFinite { what: "the vector" });
        }
        let l = self.length();
        if !(l > S::ZERO) || !l.is_finite() {
            return Err(RotError::ZeroVector);
        }
        Ok(Self::new(self.x / l, self.y / l))
    }
    /// `k v`.
    #[must_use]
    #[inline]
    pub fn scale(self, k: S) -> Self {
        Self::new(self.x * k, self.y * k)
    }
    /// As `[x, y]`.
    #[must_use]
    #[inline]
    pub fn to_array(self) -> [S; 2] {
        [self.x, self.y]
    }
}

componentwise_ops!(Vec2 { x, y }, scale);

/// A 3D column vector `[x, y, z]ᵀ` (essay §2.2; x left↔right, y forward↔back, z up↔down).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[repr(C)]
pub struct Vec3<S> {
    /// x coordinate.
    pub x: S,
    /// y coordinate.
    pub y: S,
    /// z coordinate.
    pub z: S,
}

impl<S: Scalar> Vec3<S> {
    /// (0, 0, 0).
    pub const ZERO: Self = Self::new(S::ZERO, S::ZERO, S::ZERO);
    /// The basis vector x⃗₀ = (1, 0, 0).
    pub const X: Self = Self::new(S::ONE, S::ZERO, S::ZERO);
    /// The basis vector y⃗₀ = (0, 1, 0).
    pub const Y: Self = Self::new(S::ZERO, S::ONE, S::ZERO);
    /// The basis vector z⃗₀ = (0, 0, 1).
    pub const Z: Self = Self::new(S::ZERO, S::ZERO, S::ONE);

    /// `(x, y, z)`.
    #[must_use]
    #[inline]
    pub const fn new(x: S, y: S, z: S) -> Self {
        Self { x, y, z }
    }
    /// From `[x, y, z]`.
    #[must_use]
    #[inline]
    pub const fn from_array(a: [S; 3]) -> Self {
        Self {
            x: a[0],
            y: a[1],
            z: a[2],
        }
    }
    /// As `[x, y, z]`.
    #[must_use]
    #[inline]
    pub fn to_array(self) -> [S; 3] {
        [self.x, self.y, self.z]
    }
    /// `a·b = aₓbₓ + a_y b_y + a_z b_z` (3 mul, 2 add).
    #[must_use]
    #[inline]
    pub fn dot(self, o: Self) -> S {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    /// `a×b = (a_y b_z − a_z b_y, a_z bₓ − aₓb_z, aₓb_y − a_y bₓ)` (6 mul, 3 add).
    ///
    /// ```
    /// # use rotmath::Vec3;
    /// assert_eq!(Vec3::<f64>::X.cross(Vec3::Y), Vec3::Z);
    /// ```
    #[must_use]
    #[inline]
    pub fn cross(self, o: Self) -> Self {
        Self::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }
    /// `|v|² = v·v`.
    #[must_use]
    #[inline]
    pub fn length_squared(self) -> S {
        self.dot(self)
    }
    /// `|v| = √(x² + y² + z²)`.
    #[must_use]
    #[inline]
    pub fn length(self) -> S {
        self.dot(self).sqrt()
    }
    /// `v / |v|`; errors on the zero vector or NaN/∞. When |v|² would under- or overflow it scales
    /// by the largest component first, so tiny (1e-200) or huge (1e200) vectors still normalize.
    ///
    /// ```
    /// # use rotmath::Vec3;
    /// assert_eq!(Vec3::new(0.0, 3.0, 4.0).normalize().unwrap(), Vec3::new(0.0, 0.6, 0.8));
    /// assert!(Vec3::new(0.0, 0.0, 0.0).normalize().is_err());
    /// ```
    pub fn normalize(self) -> Result<Self, RotError> {
        if !(self.x.is_finite() && self.y.is_finite() && self.z.is_finite()) {
            return Err(RotError::NonFinite { what: "the vector" });
        }
        let l2 = self.length_squared();
        if l2.is_finite() && l2 >= S::from_f64(1e-30) {
            // The usual path (and the one the cost table counts): v / |v|, 1 sqrt, 3 div.
            let l = l2.sqrt();
            return Ok(Self::new(self.x / l, self.y / l, self.z / l));
        }
        let m = self.x.abs().max(self.y.abs()).max(self.z.abs());
        if !(m > S::ZERO) {
            return Err(RotError::ZeroVector);
        }
        // v / m component by component: 1/m is ∞ for a subnormal m, and 0·∞ is NaN.
        let s = Self::new(self.x / m, self.y / m, self.z / m);
        let l = s.length();
        Ok(Self::new(s.x / l, s.y / l, s.z / l))
    }
    /// `k v`.
    #[must_use]
    #[inline]
    pub fn scale(self, k: S) -> Self {
        Self::new(self.x * k, self.y * k, self.z * k)
    }
    /// Whether every component is finite.
    #[must_use]
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
    /// Converts the component type (via `f64`).
    #[must_use]
    #[inline]
    pub fn cast<T: Scalar>(self) -> Vec3<T> {
        Vec3::from_array(self.to_array().map(cast_scalar))
    }
}

componentwise_ops!(Vec3 { x, y, z }, scale);
