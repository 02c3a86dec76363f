//! `cargo bench -p rotmath -- --noplot`
//!
//! Rotating N points by each method (rotmath vs glam, and a plain copy of the same bytes as the
//! memory-bandwidth limit), and the single operations of the cost lesson. Results are written up
//! in docs/benchmarks.md (and how they were found in docs/benchmarks-history.md).

use std::hint::black_box;
use std::time::Duration;

use criterion::measurement::WallTime;
use criterion::{
    criterion_group, criterion_main, BenchmarkGroup, BenchmarkId, Criterion, Throughput,
};
use rotmath::{
    rotate_aos_matrix, rotate_aos_quat_literal, rotate_aos_quat_optimized, rotate_soa,
    rotate_soa_into, rotate_soa_portable, soa_kernel_name, PointsSoa,
};
use rotmath::{Euler, EulerOrder, Frame, Mat3, Quat, Vec3};

fn rotation() -> Quat<f32> {
    Quat::from_axis_angle(Vec3::new(0.3, -0.5, 0.8), 1.1).unwrap_or(Quat::IDENTITY)
}

/// Deterministic pseudo-random points in [−1, 1]³.
fn points(n: usize) -> Vec<[f32; 3]> {
    let mut s: u32 = 0x1234_5678;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 17;
        s ^= s << 5;
        (s as f32 / u32::MAX as f32) * 2.0 - 1.0
    };
    (0..n).map(|_| [next(), next(), next()]).collect()
}

fn per_point(c: &mut Criterion) {
    eprintln!(
        "rotmath batch kernel on this machine: {}",
        soa_kernel_name()
    );
    let q = rotation();
    let m = q.to_mat3();
    let gq: glam::Quat = q.into();
    let gm: glam::Mat3 = m.into();
    let mut g = c.benchmark_group("rotate_points");
    for n in [1_000usize, 1_000_000] {
        g.throughput(Throughput::Elements(n as u64));
        let aos = points(n);
        let mut buf = aos.clone();
        bench_n(&mut g, "rotmath_matrix_aos", n, || {
            rotate_aos_matrix(black_box(&m), black_box(&mut buf))
        });
        bench_n(&mut g, "rotmath_quat_literal_aos", n, || {
            rotate_aos_quat_literal(black_box(&q), black_box(&mut buf))
        });
        bench_n(&mut g, "rotmath_quat_optimized_aos", n, || {
            rotate_aos_quat_optimized(black_box(&q), black_box(&mut buf))
        });
        let mut soa = PointsSoa::from_aos(&aos);
        bench_n(&mut g, "rotmath_batch_soa", n, || {
            rotate_soa(black_box(&m), black_box(&mut soa))
        });
        bench_n(&mut g, "rotmath_batch_soa_portable", n, || {
            rotate_soa_portable(black_box(&m), black_box(&mut soa))
        });
        let mut gpts: Vec<glam::Vec3> = aos.iter().map(|p| glam::Vec3::from_array(*p)).collect();
        bench_n(&mut g, "glam_mat3_per_point", n, || {
            glam_mat3_aos(black_box(gm), black_box(&mut gpts))
        });
        // Like for like with rotmath's batch, which picks an AVX2+FMA build at run time: the
        // same glam loops compiled for AVX2+FMA, in both layouts.
        if glam_avx2::available() {
            bench_n(&mut g, "glam_mat3_aos_avx2", n, || {
                glam_avx2::mat3_aos(black_box(gm), black_box(&mut gpts))
            });
            let mut gsoa = PointsSoa::from_aos(&aos);
            bench_n(&mut g, "glam_mat3_soa_avx2", n, || {
                glam_avx2::mat3_soa(black_box(gm), black_box(&mut gsoa))
            });
        }
        let mut gsoa = PointsSoa::from_aos(&aos);
        bench_n(&mut g, "glam_mat3_soa", n, || {
            glam_mat3_soa(black_box(gm), black_box(&mut gsoa))
        });
        bench_n(&mut g, "glam_quat_per_point", n, || {
            let gq = black_box(gq);
            for p in black_box(&mut gpts).iter_mut() {
                *p = gq * *p;
            }
        });
        let src = aos.clone();
        let mut dst = aos.clone();
        bench_n(&mut g, "copy_same_bytes", n, || {
            black_box(&mut dst).copy_from_slice(black_box(&src))
        });
    }
    g.finish();
}

/// glam's `Mat3 * Vec3` over points stored as `Vec3`s (array of structures).
#[inline(always)]
fn glam_mat3_aos(m: glam::Mat3, pts: &mut [glam::Vec3]) {
    for p in pts.iter_mut() {
        *p = m * *p;
    }
}

/// glam's `Mat3 * Vec3` over points stored as three arrays (structure of arrays), the layout
/// rotmath's batch uses.
#[inline(always)]
fn glam_mat3_soa(m: glam::Mat3, pts: &mut PointsSoa) {
    let (xs, ys, zs) = (&mut pts.x, &mut pts.y, &mut pts.z);
    for ((x, y), z) in xs.iter_mut().zip(ys.iter_mut()).zip(zs.iter_mut()) {
        let p = m * glam::Vec3::new(*x, *y, *z);
        (*x, *y, *z) = (p.x, p.y, p.z);
    }
}

/// The glam anchor loops compiled for AVX2 and FMA, as rotmath's batch kernel is on CPUs that
/// have them, so a ratio measures the code and not the compiler flags.
mod glam_avx2 {
    use rotmath::PointsSoa;

    pub fn available() -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            false
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn mat3_aos_impl(m: glam::Mat3, pts: &mut [glam::Vec3]) {
        super::glam_mat3_aos(m, pts)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn mat3_soa_impl(m: glam::Mat3, pts: &mut PointsSoa) {
        super::glam_mat3_soa(m, pts)
    }

    pub fn mat3_aos(m: glam::Mat3, pts: &mut [glam::Vec3]) {
        assert!(available());
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        unsafe {
            mat3_aos_impl(m, pts);
        }
    }

    pub fn mat3_soa(m: glam::Mat3, pts: &mut PointsSoa) {
        assert!(available());
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        unsafe {
            mat3_soa_impl(m, pts);
        }
    }
}

/// One benchmark of `g` with parameter `n`, timing `routine`.
fn bench_n<R>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    n: usize,
    mut routine: impl FnMut() -> R,
) {
    g.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| b.iter(&mut routine));
}

fn batch_vs_copy(c: &mut Criterion) {
    let m = rotation().to_mat3();
    let n = 10_000_000usize;
    let src = PointsSoa::from_aos(&points(n));
    let mut dst = PointsSoa::zeros(n);
    let mut g = c.benchmark_group("batch_vs_copy_1e7");
    g.throughput(Throughput::Elements(n as u64));
    g.sample_size(10);
    g.bench_function("rotate_soa_into", |b| {
        b.iter(|| rotate_soa_into(black_box(&m), black_box(&src), black_box(&mut dst)))
    });
    g.bench_function("copy_same_bytes", |b| {
        b.iter(|| {
            let d = black_box(&mut dst);
            d.x.copy_from_slice(&src.x);
            d.y.copy_from_slice(&src.y);
            d.z.copy_from_slice(&src.z);
        })
    });
    // In place against in place: the same three arrays read and written back, with the least
    // work that still touches every value (a sign flip, which is memory-bound like a copy).
    let mut inplace = src.clone();
    g.bench_function("rotate_soa_in_place", |b| {
        b.iter(|| rotate_soa(black_box(&m), black_box(&mut inplace)))
    });
    g.bench_function("negate_in_place", |b| {
        b.iter(|| {
            let d = black_box(&mut inplace);
            for a in [&mut d.x, &mut d.y, &mut d.z] {
                for v in a.iter_mut() {
                    *v = -*v;
                }
            }
        })
    });
    g.finish();
}

/// The single operations, each run over 256 different inputs per iteration (throughput per
/// operation), so what is timed is the math inlined in a loop — not call, `black_box` or
/// struct-return overhead, which differs between rotmath's plain structs and glam's SIMD types.
fn single_ops(c: &mut Criterion) {
    const K: usize = 256;
    let angle = |i: usize, s: f32| ((i as f32 * 0.618_034 + s).fract() - 0.5) * 6.0;
    let eulers: Vec<Euler<f32>> = (0..K)
        .map(|i| {
            Euler::new(
                EulerOrder::ZYX,
                Frame::Intrinsic,
                [angle(i, 0.1), angle(i, 0.2) * 0.5, angle(i, 0.3)],
            )
        })
        .collect();
    let quats: Vec<Quat<f32>> = eulers.iter().map(|e| e.to_quat()).collect();
    let quats2: Vec<Quat<f32>> = quats.iter().rev().copied().collect();
    let mats: Vec<Mat3<f32>> = quats.iter().map(|q| q.to_mat3()).collect();
    let mats2: Vec<Mat3<f32>> = mats.iter().rev().copied().collect();
    let gquats: Vec<glam::Quat> = quats.iter().map(|&q| q.into()).collect();
    let gquats2: Vec<glam::Quat> = quats2.iter().map(|&q| q.into()).collect();
    let gmats: Vec<glam::Mat3> = mats.iter().map(|&m| m.into()).collect();
    let gmats2: Vec<glam::Mat3> = mats2.iter().map(|&m| m.into()).collect();

    let mut ops = PerElement(c.benchmark_group("ops_f32"));
    ops.0.throughput(Throughput::Elements(K as u64));
    ops.map("euler_to_mat3/rotmath_closed_form", &eulers, |e| {
        e.to_mat3()
    });
    ops.map("euler_to_mat3/rotmath_three_products", &eulers, |e| {
        e.to_mat3_by_products()
    });
    // the order is a run-time value for rotmath too (inside each Euler)
    let rot = black_box(glam::EulerRot::ZYX);
    ops.map("euler_to_mat3/glam", &eulers, |e| {
        let [x, y, z] = e.angles;
        glam::Mat3::from_euler(rot, x, y, z)
    });
    ops.map("quat_to_mat3/rotmath", &quats, |q| q.to_mat3());
    ops.map("quat_to_mat3/glam", &gquats, |q| glam::Mat3::from_quat(*q));
    ops.zip("quat_mul/rotmath", &quats, &quats2, |p, q| *p * *q);
    ops.zip("quat_mul/glam", &gquats, &gquats2, |p, q| *p * *q);
    ops.zip("mat_mul/rotmath", &mats, &mats2, |p, q| p.mul_mat3(q));
    ops.zip("mat_mul/glam", &gmats, &gmats2, |p, q| *p * *q);
    ops.0.finish();
}

/// A group of benchmarks that each apply one operation to every element of their inputs per
/// iteration, writing the results to an output buffer made before timing starts.
struct PerElement<'a>(BenchmarkGroup<'a, WallTime>);

impl PerElement<'_> {
    /// `out[i] = f(&inputs[i])`.
    fn map<I, O>(&mut self, name: &str, inputs: &[I], f: impl Fn(&I) -> O) {
        let mut out: Vec<O> = inputs.iter().map(&f).collect();
        self.0.bench_function(name, |b| {
            b.iter(|| {
                for (o, x) in out.iter_mut().zip(black_box(inputs)) {
                    *o = f(x);
                }
                black_box(&mut out);
            })
        });
    }

    /// `out[i] = f(&a[i], &b[i])`.
    fn zip<A, B, O>(&mut self, name: &str, a: &[A], b: &[B], f: impl Fn(&A, &B) -> O) {
        let mut out: Vec<O> = a.iter().zip(b).map(|(p, q)| f(p, q)).collect();
        self.0.bench_function(name, |bencher| {
            bencher.iter(|| {
                for ((o, p), q) in out.iter_mut().zip(black_box(a)).zip(black_box(b)) {
                    *o = f(p, q);
                }
                black_box(&mut out);
            })
        });
    }
}

fn config() -> Criterion {
    Criterion::default()
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500))
        .sample_size(20)
}

criterion_group! {
    name = benches;
    config = config();
    targets = per_point, batch_vs_copy, single_ops
}
criterion_main!(benches);
