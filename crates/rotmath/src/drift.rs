//! Drift (essay §3.5): composing many small rotations in f32 lets a matrix stop being
//! orthonormal and a quaternion stop being unit; renormalizing after each step keeps both.

use crate::mat::Mat3;
use crate::quat::Quat;
use crate::vec::Vec3;

/// The drift of composing `steps` small rotations in f32: samples of `[step, error]`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drift {
    /// The matrix product's orthonormality error.
    pub matrix: Vec<[f64; 2]>,
    /// The quaternion product's | |q| − 1 |.
    pub quat: Vec<[f64; 2]>,
    /// The same, re-orthonormalized after every step (empty unless asked for).
    pub matrix_renorm: Vec<[f64; 2]>,
    /// The same, re-normalized after every step (empty unless asked for).
    pub quat_renorm: Vec<[f64; 2]>,
}

impl Drift {
    /// Composes `steps` rotations by `step_deg` about a fixed generic axis, in f32, as a matrix
    /// product and as a quaternion product; records the matrix's orthonormality error (largest
    /// |MᵀM − I| entry) and the quaternion's | |q| − 1 | about 400 times, plain and (if
    /// `renormalize`) re-orthonormalized / re-normalized after every step. Deterministic.
    #[must_use]
    pub fn compose(steps: usize, step_deg: f64, renormalize: bool) -> Drift {
        let axis = Vec3::new(0.36f32, 0.48, 0.8);
        let dq =
            Quat::from_axis_angle(axis, (step_deg as f32).to_radians()).unwrap_or(Quat::IDENTITY);
        let dm = dq.to_mat3();
        let every = (steps / 400).max(1);
        let mut out = Drift::default();
        let runs: &[bool] = if renormalize {
            &[false, true]
        } else {
            &[false]
        };
        for &renorm in runs {
            let mut m = Mat3::<f32>::IDENTITY;
            let mut q = Quat::<f32>::IDENTITY;
            let (mut ms, mut qs) = (Vec::new(), Vec::new());
            for k in 1..=steps {
                m = dm.mul_mat3(&m);
                q = dq.mul_quat(q);
                if renorm {
                    m = m.orthonormalize().unwrap_or(m);
                    q = q.normalize().unwrap_or(q);
                }
                if k % every == 0 || k == steps {
                    ms.push([k as f64, m.cast::<f64>().orthonormality_error()]);
                    qs.push([k as f64, (q.cast::<f64>().norm() - 1.0).abs()]);
                }
            }
            if renorm {
                out.matrix_renorm = ms;
                out.quat_renorm = qs;
            } else {
                out.matrix = ms;
                out.quat = qs;
            }
        }
        out
    }
}
