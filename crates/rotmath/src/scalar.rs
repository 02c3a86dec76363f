//! The scalar trait every formula in this crate is written against.
//!
//! The formulas are generic so that exactly the same code runs in `f32` (what a GPU or game uses),
//! `f64` (what the command line and the tests use) and [`Counted`](crate::Counted)
//! (an `f64` that tallies the arithmetic it performs, for the cost lesson).

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real number type the rotation formulas can run on.
///
/// Implemented for `f32`, `f64` and [`Counted`](crate::Counted).
///
/// What [`Counted`](crate::Counted) counts: `*` (mul), `+`/`-` (add), `/` (div),
/// [`sqrt`](Scalar::sqrt) (sqrt) and each of `sin`, `cos`, `atan2`, `asin`, `acos` (trig; `sin_cos`
/// counts 2). Negation, [`abs`](Scalar::abs), comparisons and [`from_f64`](Scalar::from_f64)
/// constants are free (a sign flip or a load, not arithmetic).
///
/// ```
/// use rotmath::Scalar;
/// fn hypot<S: Scalar>(a: S, b: S) -> S { (a * a + b * b).sqrt() }
/// assert_eq!(hypot(3.0_f64, 4.0), 5.0);
/// assert_eq!(hypot(3.0_f32, 4.0), 5.0);
/// ```
pub trait Scalar:
    Copy
    + Debug
    + Default
    + PartialOrd
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Send
    + Sync
    + 'static
{
    /// 0 as this type.
    const ZERO: Self;
    /// 1 as this type.
    const ONE: Self;

    /// Converts from `f64` (rounding for `f32`). Not counted.
    #[must_use]
    fn from_f64(v: f64) -> Self;
    /// Converts to `f64`. Not counted.
    #[must_use]
    fn to_f64(self) -> f64;
    /// 0.
    #[must_use]
    #[inline]
    fn zero() -> Self {
        Self::ZERO
    }
    /// 1.
    #[must_use]
    #[inline]
    fn one() -> Self {
        Self::ONE
    }
    /// Square root.
    #[must_use]
    fn sqrt(self) -> Self;
    /// Sine (radians).
    #[must_use]
    fn sin(self) -> Self;
    /// Cosine (radians).
    #[must_use]
    fn cos(self) -> Self;
    /// `(sin, cos)` together; counts as two trig calls.
    #[must_use]
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// Four-quadrant arctangent of `self / other` (`self` is y, `other` is x), in (−π, π].
    #[must_use]
    fn atan2(self, other: Self) -> Self;
    /// Arcsine, in [−π/2, π/2]; NaN outside [−1, 1].
    #[must_use]
    fn asin(self) -> Self;
    /// Arccosine, in [0, π]; NaN outside [−1, 1].
    #[must_use]
    fn acos(self) -> Self;
    /// Absolute value. Not counted.
    #[must_use]
    fn abs(self) -> Self;
    /// Whether the value is neither infinite nor NaN.
    #[must_use]
    fn is_finite(self) -> bool;
    /// Machine epsilon of the underlying float (`f32::EPSILON` or `f64::EPSILON`).
    #[must_use]
    fn epsilon() -> Self;

    /// The larger of two values (NaN-ignoring like `f64::max`). Not counted.
    #[must_use]
    #[inline]
    fn max(self, other: Self) -> Self {
        if self >= other || other.to_f64().is_nan() {
            self
        } else {
            other
        }
    }
    /// The smaller of two values (NaN-ignoring like `f64::min`). Not counted.
    #[must_use]
    #[inline]
    fn min(self, other: Self) -> Self {
        if self <= other || other.to_f64().is_nan() {
            self
        } else {
            other
        }
    }
    /// `self` limited to `[lo, hi]` (NaN stays NaN). Not counted.
    #[must_use]
    #[inline]
    fn clamp_to(self, lo: Self, hi: Self) -> Self {
        if self < lo {
            lo
        } else if self > hi {
            hi
        } else {
            self
        }
    }
}

/// Methods of `Scalar` that are the float type's own method of the same name.
macro_rules! forward_to_float {
    ($t:ty: $($name:ident($($arg:ident),*) -> $ret:ty),* $(,)?) => {
        $(
            #[inline]
            fn $name(self $(, $arg: Self)*) -> $ret {
                <$t>::$name(self $(, $arg)*)
            }
        )*
    };
}

macro_rules! impl_float {
    ($t:ty) => {
        impl Scalar for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            #[inline]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            forward_to_float!($t:
                sqrt() -> Self,
                sin() -> Self,
                cos() -> Self,
                sin_cos() -> (Self, Self),
                atan2(other) -> Self,
                asin() -> Self,
                acos() -> Self,
                abs() -> Self,
                is_finite() -> bool,
            );
            #[inline]
            fn epsilon() -> Self {
                <$t>::EPSILON
            }
        }
    };
}

impl_float!(f32);
impl_float!(f64);

/// `x` as another scalar type, via `f64`: what each `cast` method does to every component.
#[must_use]
#[inline]
pub(crate) fn cast_scalar<S: Scalar, T: Scalar>(x: S) -> T {
    T::from_f64(x.to_f64())
}

/// Below this value of |cos(middle)| (Tait–Bryan) or |sin(middle)| (proper Euler), the Euler
/// extraction treats the matrix as gimbal-locked: 16ε of the scalar type (3.6e-15 for `f64`,
/// 1.9e-6 for `f32`) — just above the rounding noise of a matrix computed at an exact lock.
/// Forcing the third angle to 0 changes the matrix by O(|cos middle|), so the threshold has to
/// be this small for `from_mat3(m).to_mat3() == m` to hold to rounding.
#[must_use]
#[inline]
pub(crate) fn euler_singular_threshold<S: Scalar>() -> S {
    S::epsilon() * S::from_f64(16.0)
}
