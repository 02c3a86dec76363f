//! Gimbal lock, measured (essay §2.4): the Jacobian from Euler-angle rates to angular velocity,
//! its singular values, and which angles couple.
//!
//! Write the rotation intrinsically as `R = R₀(t₀)·R₁(t₁)·R₂(t₂)` (axes a₀, a₁, a₂). Turning
//! angle tᵢ at unit rate spins the body with angular velocity (in the fixed frame)
//!
//! * t₀: `a₀`,
//! * t₁: `R₀(t₀)·a₁`,
//! * t₂: `R₀(t₀)·R₁(t₁)·a₂`.
//!
//! Those three vectors are the columns of the Jacobian J. While J has rank 3 the three angles
//! can produce any small rotation; when two columns line up (rank 2) one direction of rotation
//! is lost: **gimbal lock**. The smallest singular value of J measures how close that is.
//!
//! The columns are unit vectors and the middle one is always perpendicular to the other two,
//! so the singular values are `√(1 + |c|)`, `1`, `√(1 − |c|)` with `c` the cosine between the
//! first and third columns: the lock happens only when the **middle** angle makes the outer axes
//! parallel (±90° for Tait–Bryan orders, 0° or 180° for proper Euler orders) — the analysis below
//! computes this numerically rather than assuming it.

use serde::{Deserialize, Serialize};

use crate::euler::{Euler, Frame};
use crate::mat::Mat3;
use crate::vec::Vec3;

/// `locked` is true when the smallest singular value of the Jacobian is below this (`1e-6`),
/// and this is the only place "locked" is decided. Near a lock the smallest singular value is
/// `√2·sin(δ/2)` ≈ `δ/√2`, δ the middle angle's distance in radians from the lock value, so
/// this flags |δ| below about 1.4e-6 rad (8e-5°). It is computed in closed form, as
/// `|c₀ ∓ c₂|/√2` of the outer columns, which is accurate to about 1e-16 even at the lock
/// (from the eigenvalues of JᵀJ it was only good to about 1e-8: 15 % off at 1e-6° from it).
pub const LOCK_TOLERANCE: f64 = 1e-6;

/// The result of [`analyze_gimbal`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GimbalAnalysis {
    /// `jacobian[r][c]`: component r (x, y, z) of the angular velocity, in the fixed frame,
    /// produced by turning angle c (in the order the angles are listed) at 1 rad/s.
    pub jacobian: [[f64; 3]; 3],
    /// Singular values of the Jacobian, largest first.
    pub singular_values: [f64; 3],
    /// The smallest singular value (0 at gimbal lock, at most 1).
    pub min_singular_value: f64,
    /// `min_singular_value < LOCK_TOLERANCE`.
    pub locked: bool,
    /// When locked: the indices (ascending) of the two angles whose axes line up, found from the
    /// null vector of J. For every order these turn out to be the first and third, `[0, 2]`.
    pub coupled: Option<[usize; 2]>,
    /// When locked: `Some(true)` if the two coupled axes point the same way (only the **sum**
    /// of the two angles matters), `Some(false)` if opposite ways (only the **difference**).
    pub coupled_sum: Option<bool>,
    /// The unit combination of angle rates that produces the least rotation (the right singular
    /// vector of the smallest singular value). At lock, e.g. `(1, 0, ±1)/√2`: turning the
    /// coupled angles against each other does nothing.
    pub null_direction: [f64; 3],
    /// How far, in degrees, the middle angle is from the nearest lock value (±90° for
    /// Tait–Bryan, 0° or 180° for proper Euler orders); 0 at lock, at most 90.
    pub margin_deg: f64,
}

impl GimbalAnalysis {
    /// Degrees of freedom: a whole number, 3, or 2 when [`locked`](Self::locked) (the Jacobian
    /// then has rank 2: one direction of turning cannot be reached by any small change of the
    /// angles). How close to the lock a triple is, is
    /// [`min_singular_value`](Self::min_singular_value).
    #[must_use]
    pub fn dof(&self) -> u8 {
        if self.locked {
            2
        } else {
            3
        }
    }

    /// Column `c` of the Jacobian (the angular velocity of angle `c`); `c` above 2 reads as 2.
    #[must_use]
    pub fn column(&self, c: usize) -> [f64; 3] {
        let c = c.min(2);
        [
            self.jacobian[0][c],
            self.jacobian[1][c],
            self.jacobian[2][c],
        ]
    }
}

/// Eigen-decomposition of a symmetric 3×3 matrix by cyclic Jacobi rotations.
/// Returns eigenvalues and the matrix whose **columns** are the eigenvectors.
#[must_use]
pub fn symmetric_eigen3(m: [[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut a = m;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..64 {
        let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        let scale = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if !off.is_finite() || off <= 1e-36 * scale || off == 0.0 {
            break;
        }
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            let apq = a[p][q];
            if apq == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
            let t = if theta.is_finite() {
                let sign = if theta >= 0.0 { 1.0 } else { -1.0 };
                sign / (theta.abs() + theta.hypot(1.0))
            } else {
                0.0
            };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            let r = 3 - p - q;
            let (arp, arq) = (a[r][p], a[r][q]);
            a[p][p] -= t * apq;
            a[q][q] += t * apq;
            a[p][q] = 0.0;
            a[q][p] = 0.0;
            a[r][p] = c * arp - s * arq;
            a[p][r] = a[r][p];
            a[r][q] = s * arp + c * arq;
            a[q][r] = a[r][q];
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2]], v)
}

/// Analyzes an Euler triple for gimbal lock.
///
/// Gimbal lock, measured (essay §2.4): the Jacobian from Euler-angle rates to angular velocity,
/// its singular values, and which angles couple.
///
/// Write the rotation intrinsically as `R = R₀(t₀)·R₁(t₁)·R₂(t₂)` (axes a₀, a₁, a₂). Turning
/// angle tᵢ at unit rate spins the body with angular velocity (in the fixed frame)
///
/// * t₀: `a₀`,
/// * t₁: `R₀(t₀)·a₁`,
/// * t₂: `R₀(t₀)·R₁(t₁)·a₂`.
///
/// Those three vectors are the columns of the Jacobian J. While J has rank 3 the three angles
/// can produce any small rotation; when two columns line up (rank 2) one direction of rotation
/// is lost: **gimbal lock**. The smallest singular value of J measures how close that is.
///
/// The columns are unit vectors and the middle one is always perpendicular to the other two,
/// so the singular values are `√(1 + |c|)`, `1`, `√(1 − |c|)` with `c` the cosine between the
/// first and third columns: the lock happens only when the **middle** angle makes the outer axes
/// parallel (±90° for Tait–Bryan orders, 0° or 180° for proper Euler orders) — this function
/// computes it numerically rather than assuming it.
///
///
/// ```
/// # use rotmath::{analyze_gimbal, Euler};
/// use std::f64::consts::FRAC_PI_2;
/// // The essay's R(α, β, γ) = Rz(γ)Ry(β)Rx(α) with β = π/2: locked, α and γ coupled.
/// let g = analyze_gimbal(&Euler::essay_zyx(0.3, FRAC_PI_2, 0.2));
/// assert!(g.locked);
/// assert_eq!(g.coupled, Some([0, 2]));
/// // ... but α = π/2 does not lock (contrary to the essay): all three freedoms remain.
/// let g = analyze_gimbal(&Euler::essay_zyx(FRAC_PI_2, 0.0, 0.2));
/// assert!(!g.locked && (g.min_singular_value - 1.0).abs() < 1e-12);
/// ```
#[must_use]
pub fn analyze_gimbal(euler: &Euler<f64>) -> GimbalAnalysis {
    let (order, t) = euler.intrinsic_form();
    let [a0, a1, a2] = order.axes();
    let r0 = Mat3::from_rotation(a0, t[0]);
    let r01 = r0.mul_mat3(&Mat3::from_rotation(a1, t[1]));
    let intrinsic_cols: [Vec3<f64>; 3] =
        [a0.unit(), r0.mul_vec3(a1.unit()), r01.mul_vec3(a2.unit())];
    // Column i belongs to the i-th listed angle; extrinsic lists the intrinsic angles backwards.
    let cols = match euler.frame {
        Frame::Intrinsic => intrinsic_cols,
        Frame::Extrinsic => [intrinsic_cols[2], intrinsic_cols[1], intrinsic_cols[0]],
    };
    let mut jacobian = [[0.0; 3]; 3];
    for (c, col) in cols.iter().enumerate() {
        let a = col.to_array();
        for r in 0..3 {
            jacobian[r][c] = a[r];
        }
    }
    // The columns are unit vectors and the middle one is perpendicular to the outer two, so
    // JᵀJ = [[1, 0, c], [0, 1, 0], [c, 0, 1]] with c = c₀·c₂: singular values √(1 ± |c|) and 1,
    // right singular vectors (1, 0, ±1)/√2 and (0, 1, 0). √(1 − |c|) = |c₀ ∓ c₂|/√2, the sign
    // that brings them together: a difference of unit vectors, accurate where 1 − |c| is not.
    let (outer0, outer2) = (cols[0], cols[2]);
    let same_way = outer0.dot(outer2) >= 0.0;
    let (near, far) = if same_way {
        (outer0 - outer2, outer0 + outer2)
    } else {
        (outer0 + outer2, outer0 - outer2)
    };
    let min_singular_value = near.length() / core::f64::consts::SQRT_2;
    let singular_values = [
        far.length() / core::f64::consts::SQRT_2,
        1.0,
        min_singular_value,
    ];
    let half = core::f64::consts::FRAC_1_SQRT_2;
    // Turning t₀ and t₂ against each other as their axes point: least rotation.
    let null_direction = if same_way {
        [half, 0.0, -half]
    } else {
        [half, 0.0, half]
    };
    let locked = min_singular_value < LOCK_TOLERANCE;
    let (coupled, coupled_sum) = if locked {
        (Some([0, 2]), Some(same_way))
    } else {
        (None, None)
    };
    let mid = t[1].to_degrees();
    let off = if order.is_proper() { mid } else { mid - 90.0 };
    let d = off.rem_euclid(180.0);
    let margin_deg = d.min(180.0 - d);
    GimbalAnalysis {
        jacobian,
        singular_values,
        min_singular_value,
        locked,
        coupled,
        coupled_sum,
        null_direction,
        margin_deg,
    }
}
