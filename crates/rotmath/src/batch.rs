//! Rotating many points by one rotation (the cost lesson's live benchmark).
//!
//! * [`PointsSoa`] + [`rotate_soa`] / [`rotate_soa_into`]: structure of arrays (all x, then all
//!   y, then all z) and a loop over fixed-width chunks that LLVM auto-vectorizes (plain Rust,
//!   no intrinsics, so it also runs on wasm32).
//! * [`rotate_aos_matrix`], [`rotate_aos_quat_literal`], [`rotate_aos_quat_optimized`]: one
//!   point at a time on `[x, y, z]` arrays, for the per-method comparison.
//!
//! None of these panic: lengths that disagree are handled as documented on each function.

use serde::{Deserialize, Serialize};

use crate::mat::Mat3;
use crate::quat::Quat;
use crate::vec::Vec3;

/// Points stored as three arrays of coordinates (structure of arrays).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PointsSoa {
    /// All x coordinates.
    pub x: Vec<f32>,
    /// All y coordinates.
    pub y: Vec<f32>,
    /// All z coordinates.
    pub z: Vec<f32>,
}

impl PointsSoa {
    /// `n` points at the origin.
    #[must_use]
    pub fn zeros(n: usize) -> Self {
        Self {
            x: vec![0.0; n],
            y: vec![0.0; n],
            z: vec![0.0; n],
        }
    }

    /// From `[x, y, z]` points.
    #[must_use]
    pub fn from_aos(points: &[[f32; 3]]) -> Self {
        Self {
            x: points.iter().map(|p| p[0]).collect(),
            y: points.iter().map(|p| p[1]).collect(),
            z: points.iter().map(|p| p[2]).collect(),
        }
    }

    /// As `[x, y, z]` points (the first [`len`](Self::len) of them).
    #[must_use]
    pub fn to_aos(&self) -> Vec<[f32; 3]> {
        let n = self.len();
        (0..n).map(|i| [self.x[i], self.y[i], self.z[i]]).collect()
    }

    /// The number of complete points: the shortest of the three arrays.
    #[must_use]
    pub fn len(&self) -> usize {
        self.x.len().min(self.y.len()).min(self.z.len())
    }

    /// Whether there are no complete points.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Lanes per chunk: 16 f32 = 64 bytes, a cache line per coordinate array, and a whole number of
/// SIMD registers at every width LLVM may pick (SSE 4, AVX 8, AVX-512 16, wasm simd128 4).
const LANES: usize = 16;

/// One row of `M p`: `a·x + b·y + c·z`. With `FUSED` the two additions are fused multiply-adds
/// (one rounding each); only the build compiled for FMA hardware uses that, because elsewhere
/// `mul_add` is a slow library call.
#[inline(always)]
fn row<const FUSED: bool>(a: f32, b: f32, c: f32, x: f32, y: f32, z: f32) -> f32 {
    if FUSED {
        c.mul_add(z, b.mul_add(y, a * x))
    } else {
        a * x + b * y + c * z
    }
}

#[inline(always)]
fn rotate_lanes<const FUSED: bool>(m: &[f32; 9], x: &mut [f32], y: &mut [f32], z: &mut [f32]) {
    let [m00, m10, m20, m01, m11, m21, m02, m12, m22] = *m;
    for ((px, py), pz) in x.iter_mut().zip(y.iter_mut()).zip(z.iter_mut()) {
        let (vx, vy, vz) = (*px, *py, *pz);
        *px = row::<FUSED>(m00, m01, m02, vx, vy, vz);
        *py = row::<FUSED>(m10, m11, m12, vx, vy, vz);
        *pz = row::<FUSED>(m20, m21, m22, vx, vy, vz);
    }
}

#[inline(always)]
fn rotate_lanes_into<const FUSED: bool>(
    m: &[f32; 9],
    (sx, sy, sz): Src<'_>,
    (dx, dy, dz): Dst<'_>,
) {
    let [m00, m10, m20, m01, m11, m21, m02, m12, m22] = *m;
    let src = sx.iter().zip(sy).zip(sz);
    let dst = dx.iter_mut().zip(dy.iter_mut()).zip(dz.iter_mut());
    for (((vx, vy), vz), ((ox, oy), oz)) in src.zip(dst) {
        let (vx, vy, vz) = (*vx, *vy, *vz);
        *ox = row::<FUSED>(m00, m01, m02, vx, vy, vz);
        *oy = row::<FUSED>(m10, m11, m12, vx, vy, vz);
        *oz = row::<FUSED>(m20, m21, m22, vx, vy, vz);
    }
}

fn cols_array(m: &Mat3<f32>) -> [f32; 9] {
    [
        m.x_axis.x, m.x_axis.y, m.x_axis.z, m.y_axis.x, m.y_axis.y, m.y_axis.z, m.z_axis.x,
        m.z_axis.y, m.z_axis.z,
    ]
}

/// Whether this CPU can run the AVX2 + FMA build of the batch kernels (checked once, cached by
/// the standard library).
#[cfg(target_arch = "x86_64")]
#[inline]
fn has_avx2_fma() -> bool {
    std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
}

/// Which build of the SoA kernel [`rotate_soa`] and [`rotate_soa_into`] run on this machine:
/// `"avx2+fma"` or `"portable"` (for the benchmark lesson's caption).
#[must_use]
pub fn soa_kernel_name() -> &'static str {
    #[cfg(target_arch = "x86_64")]
    if has_avx2_fma() {
        return "avx2+fma";
    }
    "portable"
}

/// Rotates every point in place: `p ← M p` (9 mul, 6 add per point), processing
/// [`len`](PointsSoa::len) points (extra entries of a longer array are left alone).
///
/// The loop is plain Rust over fixed-width chunks, which LLVM auto-vectorizes (and which runs
/// unchanged on wasm32). On x86-64 CPUs with AVX2 and FMA the same loop is also compiled with
/// 256-bit vectors and fused multiply-adds and chosen at run time ([`soa_kernel_name`]); fused
/// rounding can change the last bit of a result compared with the portable build.
///
/// ```
/// # use rotmath::{rotate_soa, Mat3, PointsSoa};
/// let mut pts = PointsSoa::from_aos(&[[1.0, 0.0, 0.0]; 5]);
/// rotate_soa(&Mat3::from_rotation_z(std::f32::consts::FRAC_PI_2), &mut pts);
/// assert!((pts.y[4] - 1.0).abs() < 1e-6);
/// ```
pub fn rotate_soa(m: &Mat3<f32>, pts: &mut PointsSoa) {
    let n = pts.len();
    let mm = cols_array(m);
    let (x, y, z) = (&mut pts.x[..n], &mut pts.y[..n], &mut pts.z[..n]);
    #[cfg(target_arch = "x86_64")]
    if has_avx2_fma() {
        // SAFETY: the only requirement of a `#[target_feature(enable = "avx2,fma")]` function
        // is that the CPU supports AVX2 and FMA, which `has_avx2_fma` just checked.
        #[allow(unsafe_code)]
        unsafe {
            simd_x86::rotate_soa_avx2_fma(&mm, x, y, z)
        };
        return;
    }
    rotate_soa_chunks::<false>(&mm, x, y, z);
}

/// [`rotate_soa`] always on the portable build (what wasm32 runs), skipping the run-time choice
/// of the AVX2 + FMA build; for comparing the two in the benchmark.
pub fn rotate_soa_portable(m: &Mat3<f32>, pts: &mut PointsSoa) {
    let n = pts.len();
    let mm = cols_array(m);
    rotate_soa_chunks::<false>(&mm, &mut pts.x[..n], &mut pts.y[..n], &mut pts.z[..n]);
}

/// The kernel: fixed-width chunks (no bounds checks inside), then the remainder.
#[inline(always)]
fn rotate_soa_chunks<const FUSED: bool>(
    mm: &[f32; 9],
    x: &mut [f32],
    y: &mut [f32],
    z: &mut [f32],
) {
    let mut xc = x.chunks_exact_mut(LANES);
    let mut yc = y.chunks_exact_mut(LANES);
    let mut zc = z.chunks_exact_mut(LANES);
    for ((cx, cy), cz) in (&mut xc).zip(&mut yc).zip(&mut zc) {
        rotate_lanes::<FUSED>(mm, cx, cy, cz);
    }
    rotate_lanes::<FUSED>(
        mm,
        xc.into_remainder(),
        yc.into_remainder(),
        zc.into_remainder(),
    );
}

/// Writes `M p` for every point of `src` into `dst`, which is resized to `src.len()` points
/// (allocating only if it is too small). Same kernels and dispatch as [`rotate_soa`].
pub fn rotate_soa_into(m: &Mat3<f32>, src: &PointsSoa, dst: &mut PointsSoa) {
    let n = src.len();
    for d in [&mut dst.x, &mut dst.y, &mut dst.z] {
        d.resize(n, 0.0);
    }
    let mm = cols_array(m);
    let s = (&src.x[..n], &src.y[..n], &src.z[..n]);
    let d = (&mut dst.x[..n], &mut dst.y[..n], &mut dst.z[..n]);
    #[cfg(target_arch = "x86_64")]
    if has_avx2_fma() {
        // SAFETY: as in `rotate_soa`: AVX2 and FMA support was just checked.
        #[allow(unsafe_code)]
        unsafe {
            simd_x86::rotate_soa_into_avx2_fma(&mm, s, d)
        };
        return;
    }
    rotate_soa_into_chunks::<false>(&mm, s, d);
}

type Src<'a> = (&'a [f32], &'a [f32], &'a [f32]);
type Dst<'a> = (&'a mut [f32], &'a mut [f32], &'a mut [f32]);

#[inline(always)]
fn rotate_soa_into_chunks<const FUSED: bool>(
    mm: &[f32; 9],
    (sx, sy, sz): Src<'_>,
    (dx, dy, dz): Dst<'_>,
) {
    let mut dxc = dx.chunks_exact_mut(LANES);
    let mut dyc = dy.chunks_exact_mut(LANES);
    let mut dzc = dz.chunks_exact_mut(LANES);
    let mut sxc = sx.chunks_exact(LANES);
    let mut syc = sy.chunks_exact(LANES);
    let mut szc = sz.chunks_exact(LANES);
    for (((a, b), c), ((o, p), q)) in (&mut sxc)
        .zip(&mut syc)
        .zip(&mut szc)
        .zip((&mut dxc).zip(&mut dyc).zip(&mut dzc))
    {
        rotate_lanes_into::<FUSED>(mm, (a, b, c), (o, p, q));
    }
    rotate_lanes_into::<FUSED>(
        mm,
        (sxc.remainder(), syc.remainder(), szc.remainder()),
        (
            dxc.into_remainder(),
            dyc.into_remainder(),
            dzc.into_remainder(),
        ),
    );
}

/// The same kernels compiled for AVX2 + FMA (256-bit vectors, fused multiply-adds). Plain Rust,
/// no intrinsics: the attribute only lets LLVM use the wider registers and the FMA instruction
/// for the identical loop.
#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
mod simd_x86 {
    use super::{rotate_soa_chunks, rotate_soa_into_chunks, Dst, Src};

    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn rotate_soa_avx2_fma(
        mm: &[f32; 9],
        x: &mut [f32],
        y: &mut [f32],
        z: &mut [f32],
    ) {
        rotate_soa_chunks::<true>(mm, x, y, z);
    }

    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn rotate_soa_into_avx2_fma(mm: &[f32; 9], s: Src<'_>, d: Dst<'_>) {
        rotate_soa_into_chunks::<true>(mm, s, d);
    }
}

/// Rotates `[x, y, z]` points in place by the matrix, one at a time ([`Mat3::mul_vec3`]).
pub fn rotate_aos_matrix(m: &Mat3<f32>, pts: &mut [[f32; 3]]) {
    let m = *m;
    for p in pts {
        *p = m.mul_vec3(Vec3::from_array(*p)).to_array();
    }
}

/// Rotates `[x, y, z]` points in place literally as `q p q*` (two Hamilton products per point,
/// [`Quat::rotate_literal`]). `q` should be a unit quaternion.
pub fn rotate_aos_quat_literal(q: &Quat<f32>, pts: &mut [[f32; 3]]) {
    let q = *q;
    for p in pts {
        *p = q.rotate_literal(Vec3::from_array(*p)).result.to_array();
    }
}

/// Rotates `[x, y, z]` points in place with the optimized quaternion form ([`Quat::mul_vec3`]).
/// `q` should be a unit quaternion.
pub fn rotate_aos_quat_optimized(q: &Quat<f32>, pts: &mut [[f32; 3]]) {
    let q = *q;
    for p in pts {
        *p = q.mul_vec3(Vec3::from_array(*p)).to_array();
    }
}
