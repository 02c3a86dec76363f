//! An operation-counting scalar, so the cost lesson's numbers come from running the code.
//!
//! [`Counted`] wraps an `f64` and bumps a thread-local tally on every arithmetic operation.
//! Run any generic formula on it inside [`count_ops`] to get the [`OpCounts`]:
//!
//! ```
//! use rotmath::{count_ops, Counted};
//! use rotmath::{Mat3, Vec3};
//! let m = Mat3::<Counted>::IDENTITY;
//! let v = Vec3::new(Counted(1.0), Counted(2.0), Counted(3.0));
//! let (r, ops) = count_ops(|| m.mul_vec3(v));
//! assert_eq!(r.y.0, 2.0);
//! assert_eq!((ops.mul, ops.add), (9, 6));
//! ```
//!
//! What is counted: `a * b` → `mul`; `a + b`, `a - b` → `add` (subtraction is an addition);
//! `a / b` → `div`; [`Scalar::sqrt`] → `sqrt`; `sin`, `cos`, `atan2`, `asin`, `acos` → one `trig`
//! each, `sin_cos` → two. **Negation, `abs`, comparisons and constants are not counted**: they are a
//! sign-bit flip, a branch or a load, not arithmetic.

use core::cell::Cell;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use serde::{Deserialize, Serialize};

use crate::euler::{Euler, EulerOrder, Frame};
use crate::interp::{slerp, Arc};
use crate::mat::Mat3;
use crate::quat::Quat;
use crate::scalar::Scalar;
use crate::vec::Vec3;

/// Tallies of arithmetic operations.
///
/// What is counted: `a * b` → `mul`; `a + b`, `a - b` → `add` (subtraction is an addition);
/// `a / b` → `div`; [`Scalar::sqrt`] → `sqrt`; `sin`, `cos`, `atan2`, `asin`, `acos` → one `trig`
/// each, `sin_cos` → two. **Negation, `abs`, comparisons and constants are not counted**: they are a
/// sign-bit flip, a branch or a load, not arithmetic.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct OpCounts {
    /// Multiplications.
    pub mul: u64,
    /// Additions and subtractions.
    pub add: u64,
    /// Divisions.
    pub div: u64,
    /// Square roots.
    pub sqrt: u64,
    /// Trigonometric calls (sin, cos, atan2, asin, acos; sin_cos = 2).
    pub trig: u64,
}

impl OpCounts {
    /// All zero.
    pub const ZERO: Self = Self {
        mul: 0,
        add: 0,
        div: 0,
        sqrt: 0,
        trig: 0,
    };

    /// Sum of all fields, a trig call counting as one operation. Only meaningful between
    /// formulas without trig: a sine costs tens of multiplications, so the cost lesson shows no
    /// such total beside trig counts.
    #[must_use]
    pub fn total(&self) -> u64 {
        self.mul + self.add + self.div + self.sqrt + self.trig
    }
}

impl Add for OpCounts {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self {
            mul: self.mul + o.mul,
            add: self.add + o.add,
            div: self.div + o.div,
            sqrt: self.sqrt + o.sqrt,
            trig: self.trig + o.trig,
        }
    }
}

thread_local! {
    static TALLY: Cell<OpCounts> = const { Cell::new(OpCounts::ZERO) };
}

#[inline]
fn bump(f: impl FnOnce(&mut OpCounts)) {
    TALLY.with(|t| {
        let mut c = t.get();
        f(&mut c);
        t.set(c);
    });
}

/// Runs `f` and returns its result with the operations [`Counted`] values performed inside it
/// (on this thread). Nested calls work: the outer call also sees the inner call's operations.
#[must_use]
pub fn count_ops<R>(f: impl FnOnce() -> R) -> (R, OpCounts) {
    let before = TALLY.with(|t| t.replace(OpCounts::ZERO));
    let r = f();
    let counted = TALLY.with(|t| t.get());
    TALLY.with(|t| t.set(before + counted));
    (r, counted)
}

/// An `f64` that counts the arithmetic done with it: run a generic formula on it inside
/// [`count_ops`] to get the [`OpCounts`] (which says what is counted).
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Counted(pub f64);

/// `impl Op for Counted` (tallying one `field`, then the `f64` operation) and its `OpAssign`.
macro_rules! counted_binary_ops {
    ($($Op:ident::$op:ident, $OpAssign:ident::$op_assign:ident => $field:ident;)*) => {
        $(
            #[allow(clippy::suspicious_arithmetic_impl)] // the `+= 1` is the tally
            impl $Op for Counted {
                type Output = Self;
                #[inline]
                fn $op(self, o: Self) -> Self {
                    bump(|c| c.$field += 1);
                    Counted($Op::$op(self.0, o.0))
                }
            }
            impl $OpAssign for Counted {
                #[inline]
                fn $op_assign(&mut self, o: Self) {
                    *self = $Op::$op(*self, o);
                }
            }
        )*
    };
}

counted_binary_ops! {
    Add::add, AddAssign::add_assign => add;
    Sub::sub, SubAssign::sub_assign => add; // subtraction is an addition
    Mul::mul, MulAssign::mul_assign => mul;
    Div::div, DivAssign::div_assign => div;
}

impl Neg for Counted {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Counted(-self.0)
    }
}

/// `Scalar` methods that tally `trig` (or `sqrt`) once and call the `f64` method of that name.
macro_rules! counted_unary {
    ($($name:ident($($arg:ident),*) => $field:ident),* $(,)?) => {
        $(
            fn $name(self $(, $arg: Self)*) -> Self {
                bump(|c| c.$field += 1);
                Counted(self.0.$name($($arg.0),*))
            }
        )*
    };
}

impl Scalar for Counted {
    const ZERO: Self = Counted(0.0);
    const ONE: Self = Counted(1.0);
    fn from_f64(v: f64) -> Self {
        Counted(v)
    }
    fn to_f64(self) -> f64 {
        self.0
    }
    counted_unary!(
        sqrt() => sqrt,
        sin() => trig,
        cos() => trig,
        atan2(other) => trig,
        asin() => trig,
        acos() => trig,
    );
    fn sin_cos(self) -> (Self, Self) {
        bump(|c| c.trig += 2);
        let (s, co) = self.0.sin_cos();
        (Counted(s), Counted(co))
    }
    fn abs(self) -> Self {
        Counted(self.0.abs())
    }
    fn is_finite(self) -> bool {
        self.0.is_finite()
    }
    fn epsilon() -> Self {
        Counted(f64::EPSILON)
    }
}

/// One row of the cost lesson's table: an operation, how many numbers its rotation
/// representation stores, and what it costs — counted by running the generic code on
/// [`Counted`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CostRow {
    /// What is being computed.
    pub name: &'static str,
    /// How many numbers the rotation it works with stores (matrix 9, quaternion 4, Euler 3;
    /// axis–angle 4).
    pub storage: usize,
    /// Operations counted while running it once.
    pub counts: OpCounts,
}

/// The unit quaternion's matrix evaluated as glam's `Mat3::from_quat` does: the doubled
/// components `2x, 2y, 2z` first (3 +), then nine products (9 ×), then the entries (12 +).
/// For the cost table only; [`Quat::to_mat3`] is the crate's one name for this matrix.
fn quat_to_mat3_factored<S: Scalar>(q: Quat<S>) -> Mat3<S> {
    let (x2, y2, z2) = (q.x + q.x, q.y + q.y, q.z + q.z);
    let (xx, xy, xz) = (q.x * x2, q.x * y2, q.x * z2);
    let (yy, yz, zz) = (q.y * y2, q.y * z2, q.z * z2);
    let (wx, wy, wz) = (q.w * x2, q.w * y2, q.w * z2);
    Mat3::from_cols(
        Vec3::new(S::ONE - (yy + zz), xy + wz, xz - wy),
        Vec3::new(xy - wz, S::ONE - (xx + zz), yz + wx),
        Vec3::new(xz + wy, yz - wx, S::ONE - (xx + yy)),
    )
}

fn c(v: f64) -> Counted {
    Counted(v)
}

/// The cost lesson's table, measured by running this crate's generic formulas once on
/// [`Counted`] with a fixed, generic rotation (no zero or unit entries, so no special case is
/// taken). Rows, in order:
///
/// 1. matrix × vector, 2. q p q* literally (two Hamilton products), 3. optimized quaternion
///    rotation (t = 2 u×v, v + w t + u×t), 4. quaternion → matrix (§3.4, unit form, as this
///    crate evaluates it), 4b. the same matrix factored as glam evaluates it, 5. Euler → matrix by three matrix products (with the trig), 6. Euler → matrix closed form
///    (with the trig), 7. axis–angle → quaternion (with normalizing the axis), 8. quat × quat,
/// 9. mat × mat, 10. slerp (this crate's robust one), and extra rows: slerp as the essay writes
///    it, Euler → quaternion, matrix → quaternion (Shepperd).
///
/// ```
/// let t = rotmath::cost_table();
/// assert_eq!(t[0].name, "matrix × vector");
/// assert_eq!((t[0].counts.mul, t[0].counts.add), (9, 6));
/// ```
#[must_use]
pub fn cost_table() -> Vec<CostRow> {
    let v = Vec3::new(c(0.3), c(-1.2), c(0.7));
    let axis = Vec3::new(c(0.2), c(0.5), c(-0.8));
    let (q, _) =
        count_ops(|| Quat::from_axis_angle(axis, c(0.9)).unwrap_or(Quat::<Counted>::IDENTITY));
    let (q2, _) = count_ops(|| {
        Quat::from_axis_angle(Vec3::new(c(-0.6), c(0.1), c(0.3)), c(1.7))
            .unwrap_or(Quat::<Counted>::IDENTITY)
    });
    let (m, _) = count_ops(|| q.to_mat3());
    let (m2, _) = count_ops(|| q2.to_mat3());
    let e = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [c(0.4), c(-0.3), c(1.1)]);

    let mut rows = Vec::new();
    let mut push = |name, storage, counts| {
        rows.push(CostRow {
            name,
            storage,
            counts,
        })
    };
    push("matrix × vector", 9, count_ops(|| m.mul_vec3(v)).1);
    push(
        "q p q* literal (two Hamilton products)",
        4,
        count_ops(|| q.rotate_literal(v)).1,
    );
    push(
        "optimized quaternion rotation (v + w·t + u×t, t = 2 u×v)",
        4,
        count_ops(|| q.mul_vec3(v)).1,
    );
    push("quaternion → matrix", 4, count_ops(|| q.to_mat3()).1);
    push(
        "quaternion → matrix, factored (2x, 2y, 2z first, as glam does)",
        4,
        count_ops(|| quat_to_mat3_factored(q)).1,
    );
    push(
        "Euler → matrix (three matrix products)",
        3,
        count_ops(|| e.to_mat3_by_products()).1,
    );
    push(
        "Euler → matrix (closed form)",
        3,
        count_ops(|| e.to_mat3()).1,
    );
    push(
        "axis–angle → quaternion",
        4,
        count_ops(|| Quat::from_axis_angle(axis, c(0.9))).1,
    );
    push("quat × quat", 4, count_ops(|| q.mul_quat(q2)).1);
    push("mat × mat", 9, count_ops(|| m.mul_mat3(&m2)).1);
    push(
        "slerp",
        4,
        count_ops(|| slerp(q, q2, c(0.3), Arc::Shortest)).1,
    );
    push(
        "slerp (the essay's formula)",
        4,
        count_ops(|| crate::essay::slerp(q, q2, c(0.3))).1,
    );
    push("Euler → quaternion", 3, count_ops(|| e.to_quat()).1);
    push(
        "matrix → quaternion (Shepperd)",
        9,
        count_ops(|| Quat::from_mat3_unchecked(&m)).1,
    );
    rows
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    #[test]
    fn the_factored_quaternion_matrix_is_glams_and_costs_9_mul_15_add() {
        let q = Quat::from_axis_angle(Vec3::new(0.2, 0.5, -0.8), 0.9_f64).unwrap();
        let want = glam::DMat3::from_quat(glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w));
        let got = quat_to_mat3_factored(q);
        for c in 0..3 {
            for r in 0..3 {
                assert!((got.get(r, c) - want.col(c)[r]).abs() < 1e-15);
            }
        }
        // By hand: 3 doublings (+), 9 products (×), 3 entries of 1 − (a + b) (2 + each) and 6
        // of a ± b (1 + each): 9 ×, 3 + 6 + 6 = 15 +.
        let counts =
            count_ops(|| quat_to_mat3_factored(Quat::new(c(0.5), c(0.5), c(0.5), c(0.5)))).1;
        assert_eq!((counts.mul, counts.add, counts.trig), (9, 15, 0));
    }

    #[test]
    fn counts_basic_ops() {
        let (_, ops) = count_ops(|| {
            let a = Counted(2.0);
            let b = Counted(3.0);
            let _ = -(a * b + a - b) / a;
            let _ = a.sqrt();
            let _ = a.sin_cos();
            let _ = a.atan2(b).abs();
        });
        assert_eq!(
            ops,
            OpCounts {
                mul: 1,
                add: 2,
                div: 1,
                sqrt: 1,
                trig: 3
            }
        );
    }

    #[test]
    fn nested_counts_add_up() {
        let (_, outer) = count_ops(|| {
            let _ = Counted(1.0) + Counted(1.0);
            let (_, inner) = count_ops(|| Counted(1.0) * Counted(2.0));
            assert_eq!(inner.mul, 1);
            assert_eq!(inner.add, 0);
        });
        assert_eq!((outer.add, outer.mul), (1, 1));
    }

    #[test]
    fn cost_table_has_the_rows_the_lesson_needs() {
        let t = cost_table();
        let counts: HashMap<_, _> = t.iter().map(|r| (r.name, r.counts)).collect();
        // rows with no division, square root or trig: (name, mul, add) is the whole count
        for (name, mul, add) in [
            ("matrix × vector", 9, 6),
            ("quat × quat", 16, 12),
            ("mat × mat", 27, 18),
            ("q p q* literal (two Hamilton products)", 32, 24),
        ] {
            let want = OpCounts {
                mul,
                add,
                ..OpCounts::ZERO
            };
            assert_eq!(counts[name], want, "{name}");
        }
        assert_eq!(counts["Euler → matrix (three matrix products)"].trig, 6);
        assert_eq!(counts["Euler → matrix (three matrix products)"].mul, 54);
        assert_eq!(counts["Euler → matrix (closed form)"].trig, 6);
        assert_eq!(counts["axis–angle → quaternion"].trig, 2);
        assert_eq!(counts["quaternion → matrix"].trig, 0);
        assert!(t.len() >= 10);
    }
}
