//! Cost — counted, then measured (essay §3.5): operation counts from running rotmath's
//! formulas on a counting number type, a live benchmark on the reader's machine (split across
//! frames so the page stays responsive), and f32 drift of matrices and quaternions.

use crate::lesson::{Lesson, LessonContext};
use crate::widgets::{self as w, fmt, fmt_sci, Edit};
use egui::{Color32, RichText, Ui};
use rotmath::{cost_table, CostRow, OpCounts};
use rotmath::{
    rotate_aos_matrix, rotate_aos_quat_literal, rotate_aos_quat_optimized, rotate_soa, PointsSoa,
};
use rotmath::{Mat3, Quat, Vec3};
use serde::{Deserialize, Serialize};
use std::time::Duration;
use web_time::Instant;

/// The lesson's state (serialized for links and the errata page).
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct Cost {
    /// How many points the benchmark rotates.
    pub bench_n: f64,
    /// Drift: how many small rotations are composed.
    pub drift_steps: f64,
    /// Drift: the angle of each small rotation, degrees.
    pub drift_step_deg: f64,
    /// Drift: also show the runs renormalized after every step.
    pub renormalize: bool,
    #[serde(skip)]
    table: Vec<CostRow>,
    #[serde(skip)]
    bench: Bench,
    #[serde(skip)]
    drift: Option<((usize, u64, bool), Drift)>,
    #[serde(skip)]
    n_error: Option<String>,
    #[serde(skip)]
    drift_error: Option<String>,
}

impl Default for Cost {
    fn default() -> Self {
        Self {
            bench_n: 100_000.0,
            drift_steps: 10_000.0,
            drift_step_deg: 1.0,
            renormalize: false,
            table: cost_table(),
            bench: Bench::Idle,
            drift: None,
            n_error: None,
            drift_error: None,
        }
    }
}

/// Bounds of the inputs.
pub const BENCH_N: std::ops::RangeInclusive<f64> = 1_000.0..=10_000_000.0;
pub const DRIFT_STEPS: std::ops::RangeInclusive<f64> = 100.0..=100_000.0;

impl Cost {}

// ---------------------------------------------------------------------------------------------
// The benchmark

/// One way of rotating many points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    SoaMatrix,
    AosMatrix,
    QuatLiteral,
    QuatOptimized,
    GlamMat3,
    GlamQuat,
}

impl Method {
    pub const ALL: [Method; 6] = [
        Method::SoaMatrix,
        Method::AosMatrix,
        Method::QuatLiteral,
        Method::QuatOptimized,
        Method::GlamMat3,
        Method::GlamQuat,
    ];

    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Method::SoaMatrix => "matrix, SoA (rotmath batch)",
            Method::AosMatrix => "matrix, AoS (rotmath)",
            Method::QuatLiteral => "q p q* literal (rotmath)",
            Method::QuatOptimized => "quaternion, optimized (rotmath)",
            Method::GlamMat3 => "glam Mat3 × Vec3 (anchor)",
            Method::GlamQuat => "glam Quat × Vec3 (anchor)",
        }
    }

    fn color(self) -> Color32 {
        match self {
            Method::SoaMatrix | Method::AosMatrix => w::palette::ORANGE,
            Method::QuatLiteral | Method::QuatOptimized => w::palette::PURPLE,
            Method::GlamMat3 | Method::GlamQuat => w::palette::GRAY,
        }
    }

    fn soa(self) -> bool {
        self == Method::SoaMatrix
    }
}

/// A measured method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BenchResult {
    pub method: Method,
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
        self.method >= Method::ALL.len()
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
        let method = Method::ALL[self.method];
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
        ((self.method as f64 + current.min(1.0)) / Method::ALL.len() as f64) as f32
    }

    /// The method being measured now.
    #[must_use]
    pub fn current(&self) -> Option<Method> {
        Method::ALL.get(self.method).copied()
    }

    /// Does about `budget` of work (filling buffers or timing the current method).
    pub fn step(&mut self, budget: Duration) {
        let start = Instant::now();
        while !self.done() && start.elapsed() < budget {
            let method = Method::ALL[self.method];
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
    fn run_block(&mut self, method: Method) -> usize {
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
                Method::AosMatrix => rotate_aos_matrix(&self.m, pts),
                Method::QuatLiteral => rotate_aos_quat_literal(&self.q, pts),
                Method::QuatOptimized => rotate_aos_quat_optimized(&self.q, pts),
                Method::GlamMat3 => {
                    let m = self.gm;
                    for p in pts.iter_mut() {
                        *p = (m * glam::Vec3::from_array(*p)).to_array();
                    }
                }
                Method::GlamQuat => {
                    let q = self.gq;
                    for p in pts.iter_mut() {
                        *p = (q * glam::Vec3::from_array(*p)).to_array();
                    }
                }
                Method::SoaMatrix => {}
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

    /// Runs to the end (for tests and the command line).
    pub fn run_to_completion(&mut self) {
        while !self.done() {
            self.step(Duration::from_millis(50));
        }
    }
}

enum Bench {
    Idle,
    Running(Box<BenchRun>),
    Finished {
        n: usize,
        results: Vec<BenchResult>,
        cancelled: bool,
    },
}

// ---------------------------------------------------------------------------------------------
// Drift

/// The drift of composing `steps` small rotations in f32: samples of `[step, error]`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drift {
    pub matrix: Vec<[f64; 2]>,
    pub quat: Vec<[f64; 2]>,
    pub matrix_renorm: Vec<[f64; 2]>,
    pub quat_renorm: Vec<[f64; 2]>,
}

/// Composes `steps` rotations by `step_deg` about a fixed generic axis, in f32, as a matrix
/// product and as a quaternion product; records the matrix's orthonormality error (largest
/// |MᵀM − I| entry) and the quaternion's | |q| − 1 | about 400 times, plain and (if
/// `renormalize`) re-orthonormalized / re-normalized after every step. Deterministic.
#[must_use]
pub fn drift(steps: usize, step_deg: f64, renormalize: bool) -> Drift {
    let axis = Vec3::new(0.36f32, 0.48, 0.8);
    let dq = Quat::from_axis_angle(axis, (step_deg as f32).to_radians()).unwrap_or(Quat::IDENTITY);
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
            q = dq.mul(q);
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

// ---------------------------------------------------------------------------------------------
// The lesson

fn row<'a>(table: &'a [CostRow], name: &str) -> Option<&'a CostRow> {
    table.iter().find(|r| r.name == name)
}

fn counts_text(c: &OpCounts) -> String {
    let mut parts = vec![format!("{} ×", c.mul), format!("{} +", c.add)];
    if c.div > 0 {
        parts.push(format!("{} ÷", c.div));
    }
    if c.sqrt > 0 {
        parts.push(format!("{} √", c.sqrt));
    }
    if c.trig > 0 {
        parts.push(format!("{} trig", c.trig));
    }
    parts.join(", ")
}

impl Cost {
    fn counts(&mut self, ui: &mut Ui, narrow: bool) {
        w::section(ui, "Counted: what each formula costs");
        ui.label(
            RichText::new(
                "Counted by running rotmath's own formulas once on a number type that tallies every operation \
                 (rotmath::Counted) — not typed in.",
            )
            .strong(),
        );
        ui.label(
            RichText::new("× multiplications, + additions and subtractions, ÷ divisions, √ square roots, trig = sin/cos/atan2/acos calls; negation is free.")
                .weak(),
        );
        if narrow {
            for r in &self.table {
                ui.horizontal_wrapped(|ui| {
                    ui.label(RichText::new(r.name).strong());
                    ui.label(RichText::new(format!("stores {}", r.storage)).weak());
                    ui.label(RichText::new(counts_text(&r.counts)).monospace());
                });
            }
        } else {
            egui::Grid::new("cost-table")
                .striped(true)
                .spacing([14.0, 4.0])
                .show(ui, |ui| {
                    for h in ["operation", "stores", "×", "+", "÷", "√", "trig", "total"] {
                        ui.label(RichText::new(h).strong());
                    }
                    ui.end_row();
                    for r in &self.table {
                        ui.label(r.name);
                        ui.label(r.storage.to_string());
                        let c = r.counts;
                        for v in [c.mul, c.add, c.div, c.sqrt, c.trig, c.total()] {
                            ui.label(RichText::new(v.to_string()).monospace());
                        }
                        ui.end_row();
                    }
                });
        }
        ui.label("Storage: Euler angles 3 numbers, a quaternion 4, a rotation matrix 9.");
    }

    fn claims(&mut self, ui: &mut Ui, narrow: bool) {
        w::section(ui, "The essay's claims, checked against the counts");
        let t = &self.table;
        let q2m = row(t, "quaternion → matrix").map(|r| r.counts);
        let e2m = row(t, "Euler → matrix (closed form)").map(|r| r.counts);
        let e2m3 = row(t, "Euler → matrix (three matrix products)").map(|r| r.counts);
        let mv = row(t, "matrix × vector").map(|r| r.counts);
        let qv = row(
            t,
            "optimized quaternion rotation (v + w·t + u×t, t = 2 u×v)",
        )
        .map(|r| r.counts);
        let qlit = row(t, "q p q* literal (two Hamilton products)").map(|r| r.counts);
        let show =
            |c: Option<OpCounts>| c.map_or_else(|| "(not counted)".to_owned(), |c| counts_text(&c));
        w::kv_rows(
            ui,
            "cost-claims",
            narrow,
            &[
                ("quaternion → matrix (§3.4)".into(), show(q2m)),
                ("Euler → matrix, closed form".into(), show(e2m)),
                ("Euler → matrix, three products (§2.3.3)".into(), show(e2m3)),
            ],
        );
        crate::widgets::erratum(
            ui,
            "\"compared to constructing a rotation matrix from Euler angles, it comprises of the same number of \
             multiplications and additions\"",
            &format!(
                "Counted: the quaternion's matrix takes {}; from Euler angles it takes {} in closed form, or {} \
                 multiplying the three matrices. The counts differ, and only the Euler route needs trigonometry.",
                show(q2m),
                show(e2m),
                show(e2m3)
            ),
        );
        ui.add_space(6.0);
        ui.label(RichText::new("Per point, the matrix is cheaper").strong());
        w::kv_rows(
            ui,
            "cost-per-point",
            narrow,
            &[
                ("matrix × vector".into(), show(mv)),
                ("quaternion, optimized".into(), show(qv)),
                ("quaternion, q p q* literally".into(), show(qlit)),
            ],
        );
        if let (Some(q2m), Some(mv), Some(qv)) = (q2m, mv, qv) {
            let saving = qv.total() as f64 - mv.total() as f64;
            let points = if saving > 0.0 {
                (q2m.total() as f64 / saving).ceil()
            } else {
                f64::INFINITY
            };
            ui.label(format!(
                "Converting q to a matrix costs {} operations once and saves {} per point, so it pays off from \
                 about {} points on. That is why engines store quaternions (4 numbers, easy to interpolate and \
                 renormalize) but convert them to matrices to transform many vertices.",
                q2m.total(),
                fmt(saving),
                fmt(points)
            ));
        }
    }

    fn benchmark(&mut self, ui: &mut Ui, narrow: bool) {
        w::section(ui, "Measured: rotating N points on this machine");
        ui.horizontal_wrapped(|ui| {
            ui.label("N =");
            let old = self.bench_n;
            let slider = egui::Slider::new(&mut self.bench_n, BENCH_N)
                .logarithmic(true)
                .show_value(false)
                .smart_aim(false);
            ui.add(slider).accessible_name("Number of points slider");
            let f = w::NumberField::new(&mut self.bench_n, "Number of points")
                .speed(1000.0)
                .range(BENCH_N)
                .show(ui);
            self.bench_n = self.bench_n.round().clamp(*BENCH_N.start(), *BENCH_N.end());
            if f == Edit::Rejected {
                self.n_error = Some(w::NOT_A_NUMBER.to_owned());
            } else if self.bench_n != old {
                self.n_error = None;
            }
            for (label, n) in [("1e3", 1e3), ("1e5", 1e5), ("1e6", 1e6), ("1e7", 1e7)] {
                if ui
                    .button(label)
                    .on_hover_text(format!("N = {label}"))
                    .clicked()
                {
                    self.bench_n = n;
                    self.n_error = None;
                }
            }
        });
        if let Some(e) = &self.n_error {
            w::inline_error(ui, e);
        }
        let running = matches!(self.bench, Bench::Running(_));
        ui.horizontal(|ui| {
            if !running {
                if ui.button("Run benchmark").clicked() {
                    self.bench = Bench::Running(Box::new(BenchRun::new(self.bench_n as usize)));
                }
            } else if ui.button("Cancel benchmark").clicked() {
                if let Bench::Running(run) = &self.bench {
                    self.bench = Bench::Finished {
                        n: run.n,
                        results: run.results().to_vec(),
                        cancelled: true,
                    };
                }
            }
        });
        if cfg!(debug_assertions) {
            ui.label(
                RichText::new("This is a debug build: every method is many times slower than in a release build.")
                    .color(ui.visuals().warn_fg_color),
            );
        }
        // Advance the run by at most ~8 ms this frame.
        if let Bench::Running(run) = &mut self.bench {
            run.step(Duration::from_millis(8));
            let p = run.progress();
            let what = run.current().map_or("finishing", Method::name);
            ui.add(
                egui::ProgressBar::new(p)
                    .show_percentage()
                    .text(format!("{:.0}% — {what}", p * 100.0)),
            );
            if run.done() {
                self.bench = Bench::Finished {
                    n: run.n,
                    results: run.results().to_vec(),
                    cancelled: false,
                };
            } else {
                ui.ctx().request_repaint();
            }
        }
        let (n, results, cancelled) = match &self.bench {
            Bench::Running(run) => (run.n, run.results().to_vec(), false),
            Bench::Finished {
                n,
                results,
                cancelled,
            } => (*n, results.clone(), *cancelled),
            Bench::Idle => (0, Vec::new(), false),
        };
        if results.is_empty() && !running {
            w::note(
                ui,
                "Nothing measured yet: press Run benchmark (it never starts by itself).",
            );
        }
        if !results.is_empty() {
            let status = if cancelled { " (cancelled)" } else { "" };
            ui.label(format!("Time per point, N = {}{status}:", fmt(n as f64)));
            let bars: Vec<w::Bar> = results
                .iter()
                .map(|r| w::Bar {
                    name: r.method.name().to_owned(),
                    value: r.ns_per_point,
                    color: r.method.color(),
                    value_text: format!("{} ns", w::fmt_dec(r.ns_per_point, 2)),
                })
                .collect();
            let width = ui.available_width().min(640.0);
            w::bar_chart(
                ui,
                "Benchmark: nanoseconds per point for each method",
                width,
                &bars,
            );
            for r in &results {
                ui.label(
                    RichText::new(format!(
                        "{}: {} ns per point ({} points timed)",
                        r.method.name(),
                        w::fmt_dec(r.ns_per_point, 2),
                        r.points
                    ))
                    .size(12.5)
                    .weak(),
                );
            }
        }
        let _ = narrow;
        ui.add_space(4.0);
        ui.label(RichText::new("What this does and does not show").strong());
        ui.label(
            "Each method rotates the same N random f32 points in place, on one thread, and is timed for at least \
             60 ms and one full pass; time per point includes reading and writing memory (for large N the points do \
             not fit in cache, so memory speed dominates). Only the page's own work is measured, in slices of about \
             8 ms per frame so the page stays responsive. In a browser the timer is coarse (often 0.1 ms or worse) \
             and the code runs as WebAssembly, which may not use the same SIMD instructions; natively it is \
             compiled ahead of time. Results vary from run to run: compare the bars with each other, not with \
             another machine.",
        );
    }

    fn drift_section(&mut self, ui: &mut Ui) {
        w::section(ui, "Drift: composing many small rotations in f32");
        ui.label(
            "Games update an orientation by multiplying it by a small rotation every frame. In f32 each product \
             rounds a little, and the result slowly stops being a rotation: the matrix's columns stop being \
             orthonormal, and the quaternion's length drifts from 1.",
        );
        w::math(
            ui,
            "matrix error = largest entry of |M^{T}M − I|     quaternion error = | |q| − 1 |",
        );
        ui.horizontal_wrapped(|ui| {
            ui.label("steps");
            let old = self.drift_steps;
            let f = w::NumberField::new(&mut self.drift_steps, "Drift steps")
                .speed(100.0)
                .range(DRIFT_STEPS)
                .show(ui);
            self.drift_steps = self.drift_steps.round();
            ui.label("angle per step");
            let f2 = w::NumberField::new(&mut self.drift_step_deg, "Drift step angle")
                .speed(0.05)
                .range(0.001..=90.0)
                .show(ui);
            ui.label("°");
            if f.or(f2) == Edit::Rejected {
                self.drift_error = Some(w::NOT_A_NUMBER.to_owned());
            } else if self.drift_steps != old || f2 == Edit::Changed {
                self.drift_error = None;
            }
            ui.checkbox(&mut self.renormalize, "Renormalize after every step");
        });
        if let Some(e) = &self.drift_error {
            w::inline_error(ui, e);
        }
        let key = (
            self.drift_steps as usize,
            self.drift_step_deg.to_bits(),
            self.renormalize,
        );
        if self.drift.as_ref().map(|(k, _)| *k) != Some(key) {
            self.drift = Some((key, drift(key.0, self.drift_step_deg, key.2)));
        }
        let Some((_, d)) = &self.drift else { return };
        let faded = |c: Color32| c.gamma_multiply(0.55);
        let mut series = vec![
            w::Series {
                name: "matrix",
                color: w::palette::ORANGE,
                points: &d.matrix,
                width: 2.0,
            },
            w::Series {
                name: "quaternion",
                color: w::palette::PURPLE,
                points: &d.quat,
                width: 2.0,
            },
        ];
        if self.renormalize {
            series.push(w::Series {
                name: "matrix, renormalized",
                color: faded(w::palette::ORANGE),
                points: &d.matrix_renorm,
                width: 1.5,
            });
            series.push(w::Series {
                name: "quaternion, renormalized",
                color: faded(w::palette::PURPLE),
                points: &d.quat_renorm,
                width: 1.5,
            });
        }
        let width = ui.available_width().min(760.0);
        w::line_chart(
            ui,
            "Drift of f32 matrices and quaternions against the number of steps",
            egui::vec2(width, 260.0),
            &series,
            &w::ChartAxes {
                x_label: "steps composed",
                y_label: "error (log scale)",
                log_y: true,
                x_range: [0.0, self.drift_steps],
                y_range: None,
                marker_x: None,
            },
        );
        let last = |v: &[[f64; 2]]| v.last().map_or(f64::NAN, |p| p[1]);
        let mut lines = vec![format!(
            "After {} steps: matrix error {}, quaternion error {}.",
            fmt(self.drift_steps),
            fmt_sci(last(&d.matrix)),
            fmt_sci(last(&d.quat))
        )];
        if self.renormalize {
            lines.push(format!(
                "Renormalized every step: matrix {}, quaternion {}. Renormalizing a quaternion takes a square root and a few \
                 multiplications; a matrix needs Gram–Schmidt (normalize, subtract projections, a cross \
                 product).",
                fmt_sci(last(&d.matrix_renorm)),
                fmt_sci(last(&d.quat_renorm))
            ));
        }
        for l in lines {
            ui.label(l);
        }
    }
}

impl Lesson for Cost {
    fn validate(&self) -> Result<(), String> {
        for (v, what) in [
            (self.bench_n, "bench_n"),
            (self.drift_steps, "drift_steps"),
            (self.drift_step_deg, "drift_step_deg"),
        ] {
            if !v.is_finite() {
                return Err(format!("{what} must be a finite number"));
            }
        }
        if !BENCH_N.contains(&self.bench_n) {
            return Err("bench_n must be from 1000 to 10 000 000".into());
        }
        if !DRIFT_STEPS.contains(&self.drift_steps) {
            return Err("drift_steps must be from 100 to 100 000".into());
        }
        if !(self.drift_step_deg > 0.0 && self.drift_step_deg <= 90.0) {
            return Err("drift_step_deg must be above 0 and at most 90".into());
        }
        Ok(())
    }
    fn id(&self) -> &'static str {
        "cost"
    }
    fn title(&self) -> &'static str {
        "Cost: counted, then measured"
    }
    fn section(&self) -> &'static str {
        "§3.5"
    }
    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label(
            "The essay compares quaternions and Euler-angle matrices by how much work they take. Here the work is \
             counted by running the formulas, then measured on your machine.",
        );
        self.counts(ui, cx.narrow);
        self.claims(ui, cx.narrow);
        self.benchmark(ui, cx.narrow);
        self.drift_section(ui);
    }
}
