//! Euler angles (essay §2.3): three turns about coordinate axes, in all 12 orders and both frames.
//!
//! # Convention (exact; the command line depends on it)
//!
//! The i-th angle turns about the axis of the i-th letter of the order.
//!
//! * **Intrinsic** `ZYX: A, B, C` turns about Z by A, then about the *new* (body) Y by B, then
//!   about the newest X by C. As a matrix: `Rz(A)·Ry(B)·Rx(C)`.
//! * **Extrinsic** `ZYX: A, B, C` turns about the *fixed* Z by A, then fixed Y by B, then fixed X
//!   by C. As a matrix (right to left): `Rx(C)·Ry(B)·Rz(A)`.
//!
//! So extrinsic `(a₀a₁a₂; t₀, t₁, t₂)` equals intrinsic `(a₂a₁a₀; t₂, t₁, t₀)`.
//!
//! The essay's `R(α, β, γ) = Rz(γ)·Ry(β)·Rx(α)` (§2.3.3) is intrinsic `ZYX: γ, β, α` — also
//! extrinsic `XYZ: α, β, γ` — see [`Euler::essay_zyx`].
//!
//! Angles are in radians.

use core::fmt;
use core::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::axis::Axis;
use crate::error::RotError;
use crate::mat::Mat3;
use crate::quat::Quat;
use crate::scalar::{euler_singular_threshold, Scalar};

/// Which frame the Euler turns are taken in (see [`Euler`] for the exact convention).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Frame {
    /// Each turn is about an axis of the body, as moved by the previous turns.
    #[default]
    Intrinsic,
    /// Each turn is about an axis of the fixed (world) frame.
    Extrinsic,
}

/// One of the 12 valid Euler orders: three axes with no axis twice in a row. 6 Tait–Bryan orders
/// (three different axes, e.g. `ZYX`) and 6 proper Euler orders (first = last, e.g. `ZXZ`).
///
/// Serialized as its name, `"ZYX"`.
///
/// ```
/// # use rotmath::EulerOrder;
/// assert_eq!(EulerOrder::parse("zyx").unwrap(), EulerOrder::ZYX);
/// assert!(EulerOrder::parse("ZZY").is_err());
/// assert_eq!(EulerOrder::ZXZ.to_string(), "ZXZ");
/// assert!(EulerOrder::ZXZ.is_proper());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct EulerOrder([Axis; 3]);

impl Default for EulerOrder {
    /// `ZYX`, the essay's order.
    fn default() -> Self {
        Self::ZYX
    }
}

macro_rules! orders {
    ($($name:ident = $a:ident $b:ident $c:ident;)*) => {
        impl EulerOrder {
            $(
                #[doc = concat!("The order ", stringify!($name), ".")]
                pub const $name: EulerOrder = EulerOrder([Axis::$a, Axis::$b, Axis::$c]);
            )*
        }
    };
}

orders! {
    XYZ = X Y Z; XZY = X Z Y; YXZ = Y X Z; YZX = Y Z X; ZXY = Z X Y; ZYX = Z Y X;
    XYX = X Y X; XZX = X Z X; YXY = Y X Y; YZY = Y Z Y; ZXZ = Z X Z; ZYZ = Z Y Z;
}

impl EulerOrder {
    /// All 12 orders: the 6 Tait–Bryan orders, then the 6 proper Euler orders.
    pub const ALL: [EulerOrder; 12] = [
        Self::XYZ,
        Self::XZY,
        Self::YXZ,
        Self::YZX,
        Self::ZXY,
        Self::ZYX,
        Self::XYX,
        Self::XZX,
        Self::YXY,
        Self::YZY,
        Self::ZXZ,
        Self::ZYZ,
    ];

    /// The order with these axes, if valid (no axis twice in a row).
    pub fn new(axes: [Axis; 3]) -> Result<Self, RotError> {
        if axes[0] == axes[1] || axes[1] == axes[2] {
            let s: String = axes.iter().map(|a| a.letter()).collect();
            Err(RotError::UnknownOrder(s))
        } else {
            Ok(Self(axes))
        }
    }

    /// Parses `"ZYX"`, `"zxz"`, … (case-insensitive; surrounding spaces ignored). Rejects
    /// anything that is not three of X/Y/Z with no letter twice in a row (`"ZZY"`, `"XYY"`).
    pub fn parse(s: &str) -> Result<Self, RotError> {
        let t = s.trim();
        let bad = || RotError::UnknownOrder(s.to_string());
        let mut axes = [Axis::X; 3];
        let mut n = 0;
        for ch in t.chars() {
            if n == 3 {
                return Err(bad());
            }
            axes[n] = match ch.to_ascii_uppercase() {
                'X' => Axis::X,
                'Y' => Axis::Y,
                'Z' => Axis::Z,
                _ => return Err(bad()),
            };
            n += 1;
        }
        if n != 3 {
            return Err(bad());
        }
        Self::new(axes).map_err(|_| bad())
    }

    /// The three axes, in the order of the angles.
    #[must_use]
    #[inline]
    pub const fn axes(self) -> [Axis; 3] {
        self.0
    }

    /// Proper Euler (first axis = last axis, e.g. `ZXZ`) rather than Tait–Bryan.
    #[must_use]
    #[inline]
    pub fn is_proper(self) -> bool {
        self.0[0] == self.0[2]
    }

    /// The same axes backwards (`ZYX` → `XYZ`): extrinsic in one is intrinsic in the other.
    #[must_use]
    #[inline]
    pub const fn reversed(self) -> Self {
        Self([self.0[2], self.0[1], self.0[0]])
    }

    /// The permutation `P` that maps the reference order (`XYZ`, or `XYX` for proper orders) onto
    /// this one: `perm[p]` is the axis playing the role of reference axis p; `odd` tells whether
    /// that permutation is odd (det P = −1), which flips the sense of every turn.
    fn frame_perm(self) -> ([usize; 3], bool) {
        let [a, b, c] = self.0;
        let third = if self.is_proper() {
            Axis::third(a, b)
        } else {
            c
        };
        let perm = [a.index(), b.index(), third.index()];
        let odd = perm[1] != (perm[0] + 1) % 3;
        (perm, odd)
    }
}

impl fmt::Display for EulerOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}{}", self.0[0], self.0[1], self.0[2])
    }
}

impl FromStr for EulerOrder {
    type Err = RotError;
    fn from_str(s: &str) -> Result<Self, RotError> {
        Self::parse(s)
    }
}

impl TryFrom<String> for EulerOrder {
    type Error = RotError;
    fn try_from(s: String) -> Result<Self, RotError> {
        Self::parse(&s)
    }
}

impl From<EulerOrder> for String {
    fn from(o: EulerOrder) -> String {
        o.to_string()
    }
}

/// Three Euler angles (radians) with their order and frame.
///
/// # Convention (exact; the command line depends on it)
///
/// The i-th angle turns about the axis of the i-th letter of the order.
///
/// * **Intrinsic** `ZYX: A, B, C` turns about Z by A, then about the *new* (body) Y by B, then
///   about the newest X by C. As a matrix: `Rz(A)·Ry(B)·Rx(C)`.
/// * **Extrinsic** `ZYX: A, B, C` turns about the *fixed* Z by A, then fixed Y by B, then fixed X
///   by C. As a matrix (right to left): `Rx(C)·Ry(B)·Rz(A)`.
///
/// So extrinsic `(a₀a₁a₂; t₀, t₁, t₂)` equals intrinsic `(a₂a₁a₀; t₂, t₁, t₀)`.
///
/// The essay's `R(α, β, γ) = Rz(γ)·Ry(β)·Rx(α)` (§2.3.3) is intrinsic `ZYX: γ, β, α` — also
/// extrinsic `XYZ: α, β, γ` — see [`Euler::essay_zyx`].
///
/// Angles are in radians.
///
/// ```
/// # use rotmath::{Euler, EulerOrder, Frame, Mat3};
/// let (a, b, c) = (0.1_f64, 0.2, 0.3);
/// let m = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, [a, b, c]).to_mat3();
/// let want = Mat3::from_rotation_z(a) * Mat3::from_rotation_y(b) * Mat3::from_rotation_x(c);
/// assert!(m.max_abs_diff(&want) < 1e-15);
/// let m = Euler::new(EulerOrder::ZYX, Frame::Extrinsic, [a, b, c]).to_mat3();
/// let want = Mat3::from_rotation_x(c) * Mat3::from_rotation_y(b) * Mat3::from_rotation_z(a);
/// assert!(m.max_abs_diff(&want) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Euler<S> {
    /// The axes, in the order of `angles`.
    pub order: EulerOrder,
    /// Intrinsic (body axes) or extrinsic (fixed axes).
    pub frame: Frame,
    /// The angles in radians; `angles[i]` turns about `order.axes()[i]`.
    pub angles: [S; 3],
}

/// Closed form of `Rx(a)·Ry(b)·Rz(c)`, rows, from `(sin, cos)` of a, b and c (14 mul, 4 add).
fn closed_xyz<S: Scalar>([(sa, ca), (sb, cb), (sc, cc)]: [(S, S); 3]) -> [[S; 3]; 3] {
    let sbcc = sb * cc;
    let sbsc = sb * sc;
    [
        [cb * cc, -(cb * sc), sb],
        [ca * sc + sa * sbcc, ca * cc - sa * sbsc, -(sa * cb)],
        [sa * sc - ca * sbcc, sa * cc + ca * sbsc, ca * cb],
    ]
}

/// Closed form of `Rx(a)·Ry(b)·Rx(c)`, rows, from `(sin, cos)` of a, b and c (14 mul, 4 add).
fn closed_xyx<S: Scalar>([(sa, ca), (sb, cb), (sc, cc)]: [(S, S); 3]) -> [[S; 3]; 3] {
    let cbsc = cb * sc;
    let cbcc = cb * cc;
    [
        [cb, sb * sc, sb * cc],
        [sa * sb, ca * cc - sa * cbsc, -(ca * sc + sa * cbcc)],
        [-(ca * sb), sa * cc + ca * cbsc, ca * cbcc - sa * sc],
    ]
}

/// Angles (a, b, c) with `m = Rx(a)·Ry(b)·Rz(c)`, b ∈ [−π/2, π/2]. At the lock (|cos b| below
/// the threshold) the angle listed third (`zero_last`) or first is set to 0 and the coupled turn
/// goes into the other one. The non-zeroed outer angle is always solved *after* the other, from
/// the matrix with that turn removed, so the result reproduces `m` even near the lock.
fn extract_xyz<S: Scalar>(m: &[[S; 3]; 3], zero_last: bool) -> [S; 3] {
    if !zero_last {
        // With P swapping x and z (a reflection, so P·R_x(θ)·P = R_z(−θ) and so on),
        // P·mᵀ·P = Rx(c)·Ry(b)·Rz(a): zeroing a is zeroing the last angle of that matrix, whose
        // entries are m's own (the same products and sums, so the same bits).
        let n = core::array::from_fn(|i| core::array::from_fn(|j| m[2 - j][2 - i]));
        let [c, b, a] = extract_xyz(&n, true);
        return [a, b, c];
    }
    let thr = euler_singular_threshold::<S>();
    let cb = (m[0][0] * m[0][0] + m[0][1] * m[0][1]).sqrt();
    let b = m[0][2].atan2(cb);
    let c = if cb < thr {
        S::ZERO
    } else {
        (-m[0][1]).atan2(m[0][0])
    };
    let (sc, cc) = c.sin_cos();
    // Column 1 of M·Rz(−c) is Rx(a)·(0,1,0) = (0, cos a, sin a).
    let a = (sc * m[2][0] + cc * m[2][1]).atan2(sc * m[1][0] + cc * m[1][1]);
    [a, b, c]
}

/// Angles (a, b, c) with `m = Rx(a)·Ry(b)·Rx(c)`; `sigma` = ±1 picks the sign of sin b (so b ∈
/// [0, π] for +1 and [−π, 0] for −1). Lock handling as in [`extract_xyz`].
fn extract_xyx<S: Scalar>(m: &[[S; 3]; 3], zero_last: bool, sigma: S) -> [S; 3] {
    let thr = euler_singular_threshold::<S>();
    if zero_last {
        let sb_abs = (m[0][1] * m[0][1] + m[0][2] * m[0][2]).sqrt();
        let b = (sigma * sb_abs).atan2(m[0][0]);
        let c = if sb_abs < thr {
            S::ZERO
        } else {
            (sigma * m[0][1]).atan2(sigma * m[0][2])
        };
        let (sc, cc) = c.sin_cos();
        // Column 1 of M·Rx(−c) is Rx(a)·(0,1,0) = (0, cos a, sin a).
        let a = (cc * m[2][1] - sc * m[2][2]).atan2(cc * m[1][1] - sc * m[1][2]);
        [a, b, c]
    } else {
        let sb_abs = (m[1][0] * m[1][0] + m[2][0] * m[2][0]).sqrt();
        let b = (sigma * sb_abs).atan2(m[0][0]);
        let a = if sb_abs < thr {
            S::ZERO
        } else {
            (sigma * m[1][0]).atan2(-(sigma * m[2][0]))
        };
        let (sa, ca) = a.sin_cos();
        // Row 1 of Rx(−a)·M is row 1 of Ry(b)·Rx(c) = (0, cos c, −sin c).
        let c = (-(ca * m[1][2] + sa * m[2][2])).atan2(ca * m[1][1] + sa * m[2][1]);
        [a, b, c]
    }
}

impl<S: Scalar> Euler<S> {
    /// Angles (radians) with their order and frame.
    #[must_use]
    #[inline]
    pub const fn new(order: EulerOrder, frame: Frame, angles: [S; 3]) -> Self {
        Self {
            order,
            frame,
            angles,
        }
    }

    /// Intrinsic (body-axis) angles.
    #[must_use]
    #[inline]
    pub const fn intrinsic(order: EulerOrder, angles: [S; 3]) -> Self {
        Self::new(order, Frame::Intrinsic, angles)
    }

    /// Extrinsic (fixed-axis) angles.
    #[must_use]
    #[inline]
    pub const fn extrinsic(order: EulerOrder, angles: [S; 3]) -> Self {
        Self::new(order, Frame::Extrinsic, angles)
    }

    /// The essay's `R(α, β, γ) = Rz(γ)·Ry(β)·Rx(α)` (§2.3.3): α about x, then β about y, then γ
    /// about z, all fixed axes. Stored as intrinsic `ZYX: γ, β, α`.
    ///
    /// (The essay calls α, β, γ yaw, pitch and roll; with its own axes — y forward, z up — a turn
    /// about x is pitch, about y roll, about z yaw. See docs/errata.md.)
    #[must_use]
    #[inline]
    pub const fn essay_zyx(alpha: S, beta: S, gamma: S) -> Self {
        Self::intrinsic(EulerOrder::ZYX, [gamma, beta, alpha])
    }

    /// The angles in degrees.
    #[must_use]
    pub fn angles_deg(&self) -> [f64; 3] {
        self.angles.map(|a| a.to_f64().to_degrees())
    }

    /// Whether all three angles are finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.angles.iter().all(|a| a.is_finite())
    }

    /// The same rotation written intrinsically: `(order, angles)` such that the matrix is
    /// `R_{order[0]}(angles[0])·R_{order[1]}(angles[1])·R_{order[2]}(angles[2])`.
    #[must_use]
    pub fn intrinsic_form(&self) -> (EulerOrder, [S; 3]) {
        match self.frame {
            Frame::Intrinsic => (self.order, self.angles),
            Frame::Extrinsic => {
                let [a, b, c] = self.angles;
                (self.order.reversed(), [c, b, a])
            }
        }
    }

    /// The rotation matrix, by a closed form (no matrix products): the axes of the order are a
    /// permutation P of X, Y, Z (of X, Y, X for proper orders), and
    /// `R_{a₀}(t₀)R_{a₁}(t₁)R_{a₂}(t₂) = P·Rx(s t₀)Ry(s t₁)Rz(s t₂)·Pᵀ` (or `…Rx(s t₂)…`) with
    /// `s = det P = ±1`; the product in the reference order is written out once, like the
    /// essay's §2.3.3 matrix, and its entries are moved by P. Cost: 6 trig, 14 mul, 4 add.
    ///
    /// ```
    /// # use rotmath::{Euler, Mat3};
    /// let (a, b, g) = (0.3_f64, -0.4, 1.2);
    /// let e = Euler::essay_zyx(a, b, g);
    /// // the essay's closed form, entry (0, 1): sin α sin β cos γ − cos α sin γ
    /// let m01 = a.sin() * b.sin() * g.cos() - a.cos() * g.sin();
    /// assert!((e.to_mat3().get(0, 1) - m01).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn to_mat3(&self) -> Mat3<S> {
        let (order, t) = self.intrinsic_form();
        let (perm, odd) = order.frame_perm();
        let trig = t.map(|x| (if odd { -x } else { x }).sin_cos());
        let m = if order.is_proper() {
            closed_xyx(trig)
        } else {
            closed_xyz(trig)
        };
        // 4×4 scratch indexed with `& 3`: the indices are axis numbers 0..=2, and the mask lets
        // the compiler drop the bounds checks (there is no panic path at all).
        let mut r = [[S::ZERO; 4]; 4];
        for (p, row) in m.iter().enumerate() {
            for (q, &v) in row.iter().enumerate() {
                r[perm[p] & 3][perm[q] & 3] = v;
            }
        }
        Mat3::from_rows([
            [r[0][0], r[0][1], r[0][2]],
            [r[1][0], r[1][1], r[1][2]],
            [r[2][0], r[2][1], r[2][2]],
        ])
    }

    /// The rotation matrix the essay's way (§2.3.3): build the three elementary matrices
    /// `R_axis(angle)` and multiply them — intrinsic `R₀·R₁·R₂`, extrinsic `R₂·R₁·R₀`.
    /// Cost: 6 trig and two full 3×3 products (54 mul, 36 add).
    #[must_use]
    pub fn to_mat3_by_products(&self) -> Mat3<S> {
        let (order, t) = self.intrinsic_form();
        let [a0, a1, a2] = order.axes();
        let r0 = Mat3::from_rotation(a0, t[0]);
        let r1 = Mat3::from_rotation(a1, t[1]);
        let r2 = Mat3::from_rotation(a2, t[2]);
        r0.mul_mat3(&r1).mul_mat3(&r2)
    }

    /// The rotation as a unit quaternion: the product of the three axis quaternions
    /// `q_axis(t) = cos(t/2) + sin(t/2)·axis`, in the same order as the matrix product.
    /// Not sign-normalized (w may be negative).
    #[must_use]
    pub fn to_quat(&self) -> Quat<S> {
        let (order, t) = self.intrinsic_form();
        let [a0, a1, a2] = order.axes();
        let q = |ax: Axis, angle: S| Quat::from_unit_axis_angle(ax.unit(), angle);
        q(a0, t[0]).mul_quat(q(a1, t[1])).mul_quat(q(a2, t[2]))
    }

    /// Euler angles of a rotation matrix, for any of the 12 orders and both frames.
    ///
    /// Ranges: the middle angle is in [−π/2, π/2] for Tait–Bryan orders and [0, π] for proper
    /// orders; the outer angles in [−π, π].
    ///
    /// **At the singularity** (gimbal lock: |cos middle| for Tait–Bryan, |sin middle| for proper
    /// Euler, below 16ε ≈ 3.6e-15 in `f64`, i.e. to rounding) the first and third angles turn about the same axis
    /// and only their sum or difference is defined: the **third angle is set to 0 and all of the
    /// coupled rotation goes into the first**. Away from it, the first angle is still solved
    /// from the matrix with the third turn removed, so `from_mat3(m).to_mat3() == m` to rounding
    /// everywhere.
    ///
    /// The matrix is assumed to be a rotation (see [`Mat3::check_rotation`]); for any other
    /// input the result is some triple of numbers (never a panic).
    #[must_use]
    pub fn from_mat3(m: &Mat3<S>, order: EulerOrder, frame: Frame) -> Self {
        let (iorder, zero_last) = match frame {
            Frame::Intrinsic => (order, true),
            // extrinsic (a0 a1 a2; t0 t1 t2) = intrinsic (a2 a1 a0; t2 t1 t0): the listed third
            // angle is the intrinsic first.
            Frame::Extrinsic => (order.reversed(), false),
        };
        let (perm, odd) = iorder.frame_perm();
        let mut r = [[S::ZERO; 3]; 3];
        for (p, row) in r.iter_mut().enumerate() {
            for (q, v) in row.iter_mut().enumerate() {
                *v = m.get(perm[p], perm[q]);
            }
        }
        let sign = if odd { -S::ONE } else { S::ONE };
        let u = if iorder.is_proper() {
            extract_xyx(&r, zero_last, sign)
        } else {
            extract_xyz(&r, zero_last)
        };
        let mut t = if odd { [-u[0], -u[1], -u[2]] } else { u };
        if frame == Frame::Extrinsic {
            t.reverse();
        }
        // Tidy the sign of zeros produced by negation.
        for a in &mut t {
            if *a == S::ZERO {
                *a = S::ZERO;
            }
        }
        Self::new(order, frame, t)
    }

    /// Euler angles of a quaternion (normalized first; the zero quaternion gives zero angles),
    /// via [`Quat::to_mat3`] and [`from_mat3`](Self::from_mat3) — same ranges and the same rule at
    /// the singularity.
    #[must_use]
    pub fn from_quat(q: Quat<S>, order: EulerOrder, frame: Frame) -> Self {
        match q.normalize() {
            Ok(u) => Self::from_mat3(&u.to_mat3(), order, frame),
            Err(_) => Self::new(order, frame, [S::ZERO; 3]),
        }
    }

    /// The same rotation in another order and/or frame (via the matrix).
    #[must_use]
    pub fn convert(&self, order: EulerOrder, frame: Frame) -> Self {
        Self::from_mat3(&self.to_mat3(), order, frame)
    }
}
