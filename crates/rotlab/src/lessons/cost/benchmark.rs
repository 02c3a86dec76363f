//! The cost lesson's live benchmark: every way of rotating many points, timed on the reader's
//! machine. A state machine ([`BenchRun`]) that does a few milliseconds of work per call, so
//! the page keeps drawing while it runs; the same code runs natively and in WebAssembly.

use std::time::Duration;

use rotmath::{
    rotate_aos_matrix, rotate_aos_quat_literal, rotate_aos_quat_optimized, rotate_soa, Mat3,
    PointsSoa, Quat, Vec3,
};
use web_time::Instant;

/// One way of rotating many points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BatchMethod {
    SoaMatrix,
    AosMatrix,
    QuatLiteral,
    QuatOptimized,
    GlamMat3,
    GlamQuat,
}

impl BatchMethod {
    pub const ALL: [BatchMethod; 6] = [
        BatchMethod::SoaMatrix,
        BatchMethod::AosMatrix,
        BatchMethod::QuatLiteral,
        BatchMethod::QuatOptimized,
        BatchMethod::GlamMat3,
        BatchMethod::GlamQuat,
    ];

    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            BatchMethod::SoaMatrix => "matrix, SoA (rotmath batch)",
            BatchMethod::AosMatrix => "matrix, AoS (rotmath)",
            BatchMethod::QuatLiteral => "q p q* literal (rotmath)",
            BatchMethod::QuatOptimized => "quaternion, optimized (rotmath)",
            BatchMethod::GlamMat3 => "glam Mat3 × Vec3 (anchor)",
            BatchMethod::GlamQuat => "glam Quat × Vec3 (anchor)",
        }
    }

    fn soa(self) -> bool {
        self == BatchMethod::SoaMatrix
    }
}

/// A measured method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BenchResult {
    pub method: BatchMethod,
    /// Nanoseconds per point.
    pub ns_per_point: f64,
    /// Points rotated while timing.
    pub points: u64,
}

/// Points per block: 16 384 points (192 KiB as three f32 arrays).
const BLOCK: usize = 16_384;
/// Each method is timed for at least this long (and at least one pass over all points).
const MIN_TIME: Duration = Duration::from_millis(60);

/// A benchmark in progress: a state machine advanced a few milliseconds per frame.
pub struct BenchRun {
    n: usize,
    method: usize,
    soa: Vec<PointsSoa>,
    aos: Vec<[f32; 3]>,
    soa_filled: usize,
    aos_filled: usize,
    cursor: usize,
    passes: u64,
    elapsed: Duration,
    points: u64,
    results: Vec<BenchResult>,
    m: Mat3<f32>,
    q: Quat<f32>,
    gm: glam::Mat3,
    gq: glam::Quat,
    rng: u64,
}

impl BenchRun {
    /// A run over `n` points (at least 1).
    #[must_use]
    pub fn new(n: usize) -> Self {
        let q = Quat::from_axis_angle(Vec3::new(0.3f32, -0.5, 0.8), 0.7).unwrap_or(Quat::IDENTITY);
        let m = q.to_mat3();
        Self {
            n: n.max(1),
            method: 0,
            soa: Vec::new(),
            aos: Vec::new(),
            soa_filled: 0,
            aos_filled: 0,
            cursor: 0,
            passes: 0,
            elapsed: Duration::ZERO,
            points: 0,
            results: Vec::new(),
            m,
            q,
            gm: m.into(),
            gq: q.into(),
            rng: 0x9E37_79B9_7F4A_7C15,
        }
    }

    fn next_point(&mut self) -> [f32; 3] {
        let mut f = || {
            self.rng = self
                .rng
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((self.rng >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
        };
        [f(), f(), f()]
    }

    /// Whether every method has been measured.
    #[must_use]
    pub fn done(&self) -> bool {
        self.method >= BatchMethod::ALL.len()
    }

    /// Results so far.
    #[must_use]
    pub fn results(&self) -> &[BenchResult] {
        &self.results
    }

    /// Progress in [0, 1].
    #[must_use]
    pub fn progress(&self) -> f32 {
        if self.done() {
            return 1.0;
        }
        let method = BatchMethod::ALL[self.method];
        let filled = if method.soa() {
            self.soa_filled
        } else {
            self.aos_filled
        };
        let current = if filled < self.n {
            0.1 * filled as f64 / self.n as f64
        } else {
            let by_points = self.points as f64 / self.n as f64;
            let by_time = self.elapsed.as_secs_f64() / MIN_TIME.as_secs_f64();
            0.1 + 0.9 * by_points.min(by_time).min(1.0)
        };
        ((self.method as f64 + current.min(1.0)) / BatchMethod::ALL.len() as f64) as f32
    }

    /// The method being measured now.
    #[must_use]
    pub fn current(&self) -> Option<BatchMethod> {
        BatchMethod::ALL.get(self.method).copied()
    }

    /// Does about `budget` of work (filling buffers or timing the current method).
    pub fn step(&mut self, budget: Duration) {
        let start = Instant::now();
        while !self.done() && start.elapsed() < budget {
            let method = BatchMethod::ALL[self.method];
            if method.soa() && self.soa_filled < self.n {
                self.fill_soa(start, budget);
                continue;
            }
            if !method.soa() && self.aos_filled < self.n {
                self.fill_aos(start, budget);
                continue;
            }
            // Time a batch of blocks, as one interval (the browser's timer is coarse).
            let t0 = Instant::now();
            let mut pts = 0u64;
            loop {
                pts += self.run_block(method) as u64;
                if start.elapsed() >= budget {
                    break;
                }
                if self.passes >= 1 && self.elapsed + t0.elapsed() >= MIN_TIME {
                    break;
                }
            }
            self.elapsed += t0.elapsed();
            self.points += pts;
            if self.passes >= 1 && self.elapsed >= MIN_TIME {
                let ns = self.elapsed.as_secs_f64() * 1e9 / self.points.max(1) as f64;
                self.results.push(BenchResult {
                    method,
                    ns_per_point: ns,
                    points: self.points,
                });
                self.method += 1;
                if self.current().is_some_and(|m| !m.soa()) {
                    // Only one layout in memory at a time (N = 10⁷ is 120 MB per layout).
                    self.soa = Vec::new();
                }
                self.cursor = 0;
                self.passes = 0;
                self.elapsed = Duration::ZERO;
                self.points = 0;
            }
        }
        if self.done() {
            self.soa = Vec::new();
            self.aos = Vec::new();
        }
    }

    fn fill_soa(&mut self, start: Instant, budget: Duration) {
        while self.soa_filled < self.n && start.elapsed() < budget {
            let len = BLOCK.min(self.n - self.soa_filled);
            let pts: Vec<[f32; 3]> = (0..len).map(|_| self.next_point()).collect();
            self.soa.push(PointsSoa::from_aos(&pts));
            self.soa_filled += len;
        }
    }

    fn fill_aos(&mut self, start: Instant, budget: Duration) {
        if self.aos.capacity() < self.n {
            self.aos.reserve_exact(self.n - self.aos.len());
        }
        while self.aos_filled < self.n && start.elapsed() < budget {
            let len = BLOCK.min(self.n - self.aos_filled);
            for _ in 0..len {
                let p = self.next_point();
                self.aos.push(p);
            }
            self.aos_filled += len;
        }
    }

    /// Rotates one block of points (in place) and returns how many.
    fn run_block(&mut self, method: BatchMethod) -> usize {
        let done;
        if method.soa() {
            let last = self.soa.len().saturating_sub(1);
            let i = (self.cursor / BLOCK).min(last);
            let Some(block) = self.soa.get_mut(i) else {
                return 0;
            };
            rotate_soa(&self.m, block);
            done = block.len();
        } else {
            let a = self.cursor;
            let b = (a + BLOCK).min(self.n);
            let pts = &mut self.aos[a..b];
            match method {
                BatchMethod::AosMatrix => rotate_aos_matrix(&self.m, pts),
                BatchMethod::QuatLiteral => rotate_aos_quat_literal(&self.q, pts),
                BatchMethod::QuatOptimized => rotate_aos_quat_optimized(&self.q, pts),
                BatchMethod::GlamMat3 => {
                    let m = self.gm;
                    for p in pts.iter_mut() {
                        *p = (m * glam::Vec3::from_array(*p)).to_array();
                    }
                }
                BatchMethod::GlamQuat => {
                    let q = self.gq;
                    for p in pts.iter_mut() {
                        *p = (q * glam::Vec3::from_array(*p)).to_array();
                    }
                }
                BatchMethod::SoaMatrix => {}
            }
            done = b - a;
        }
        self.cursor += done;
        if self.cursor >= self.n || done == 0 {
            self.cursor = 0;
            self.passes += 1;
        }
        done
    }

    /// How many points each method rotates.
    #[must_use]
    pub fn points(&self) -> usize {
        self.n
    }

    /// Runs to the end (for tests and the command line).
    pub fn run_to_completion(&mut self) {
        while !self.done() {
            self.step(Duration::from_millis(50));
        }
    }
}
