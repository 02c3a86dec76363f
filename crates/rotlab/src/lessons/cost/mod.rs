//! Cost — counted, then measured (essay §3.5): operation counts from running rotmath's
//! formulas on a counting number type, a live benchmark on the reader's machine (split across
//! frames so the page stays responsive), and f32 drift of matrices and quaternions.

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice};
use crate::widgets::{self as w, fmt, fmt_sci, Edit};
use benchmark::{BatchMethod, BenchResult, BenchRun};
use egui::{Color32, RichText, Ui};
use rotmath::Drift;
use rotmath::{cost_table, CostRow, OpCounts};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;
use std::time::Duration;

pub mod benchmark;
pub mod exercises;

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
    pub practice: crate::practice::Practice,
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
            practice: Practice::default(),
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

/// The benchmark as the page shows it.
enum Bench {
    Idle,
    Running(Box<BenchRun>),
    Finished {
        n: usize,
        results: Vec<BenchResult>,
        cancelled: bool,
    },
}

/// Matrices orange, quaternions purple, glam grey.
fn method_color(m: BatchMethod) -> Color32 {
    match m {
        BatchMethod::SoaMatrix | BatchMethod::AosMatrix => w::palette::ORANGE,
        BatchMethod::QuatLiteral | BatchMethod::QuatOptimized => w::palette::PURPLE,
        BatchMethod::GlamMat3 | BatchMethod::GlamQuat => w::palette::GRAY,
    }
}

// ---------------------------------------------------------------------------------------------
// The lesson

/// rotmath's counted table, made the first time the lesson is drawn and kept for the run (a
/// reset does not count again): counting runs every formula, and the app makes every lesson at
/// start (docs/decisions.md, "Work on the first frame").
fn counted_table() -> &'static [CostRow] {
    static TABLE: OnceLock<Vec<CostRow>> = OnceLock::new();
    TABLE.get_or_init(cost_table)
}

fn row<'a>(table: &'a [CostRow], name: &str) -> Option<&'a CostRow> {
    table.iter().find(|r| r.name == name)
}

/// The counts as the lessons write them: `18 ×, 12 +`, then ÷, √ and trig where nonzero.
pub(crate) fn counts_text(c: &OpCounts) -> String {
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

/// Who needs trigonometry, from the counted rows.
fn trig_text(
    q2m: Option<OpCounts>,
    e2m: Option<OpCounts>,
    e2m3: Option<OpCounts>,
    e2q: Option<OpCounts>,
) -> String {
    let (Some(q2m), Some(e2m), Some(e2m3), Some(e2q)) = (q2m, e2m, e2m3, e2q) else {
        return "The counts differ.".to_owned();
    };
    let euler = if e2m.trig == e2m3.trig {
        format!("{} times", e2m.trig)
    } else {
        format!(
            "{} times in closed form, {} by the products",
            e2m.trig, e2m3.trig
        )
    };
    let in_hand = if q2m.trig == 0 {
        "none".to_owned()
    } else {
        format!("{} trig calls", q2m.trig)
    };
    format!(
        "The counts differ. The Euler route calls sin/cos {euler}; a quaternion already in hand needs {in_hand}, \
         but building it from Euler angles costs {} trig calls too (Euler → quaternion, above).",
        e2q.trig
    )
}

/// How long the benchmark may run in one frame.
const BENCH_SLICE: Duration = Duration::from_millis(8);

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
            RichText::new("× multiplications, + additions and subtractions, ÷ divisions, √ square roots, trig = sin/cos/atan2/acos calls; negation is free. No total: a trig call costs tens of multiplications, so adding it as one would make the Euler rows look cheap.")
                .weak(),
        );
        if narrow {
            for r in counted_table() {
                ui.horizontal_wrapped(|ui| {
                    ui.label(RichText::new(r.name).strong());
                    ui.label(RichText::new(format!("stores {}", r.storage)).weak());
                    ui.label(RichText::new(counts_text(&r.counts)).monospace());
                });
            }
        } else {
            let header = ["operation", "stores", "×", "+", "÷", "√", "trig"];
            let mut rows = vec![header.map(|h| RichText::new(h).strong().into()).to_vec()];
            rows.extend(counted_table().iter().map(|r| {
                let c = r.counts;
                let mut row = vec![r.name.into(), r.storage.to_string().into()];
                row.extend(
                    [c.mul, c.add, c.div, c.sqrt, c.trig]
                        .map(|v| RichText::new(v.to_string()).monospace().into()),
                );
                row
            }));
            ui.add(w::TextTable::new(rows).striped(true).spacing([14.0, 4.0]));
        }
        ui.label("Storage: Euler angles 3 numbers, a quaternion 4, a rotation matrix 9.");
    }

    fn claims(&mut self, ui: &mut Ui, narrow: bool) {
        w::section(ui, "The essay's claims, checked against the counts");
        let t = counted_table();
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
        let e2q = row(t, "Euler → quaternion").map(|r| r.counts);
        let show =
            |c: Option<OpCounts>| c.map_or_else(|| "(not counted)".to_owned(), |c| counts_text(&c));
        let rows =
            |items: [(&str, Option<OpCounts>); 3]| items.map(|(k, c)| (k.to_owned(), show(c)));
        let claims = rows([
            ("quaternion → matrix (§3.4)", q2m),
            ("Euler → matrix, closed form", e2m),
            ("Euler → matrix, three products (§2.3.3)", e2m3),
        ]);
        w::kv_rows(ui, narrow, &claims);
        crate::widgets::erratum(
            ui,
            "\"compared to constructing a rotation matrix from Euler angles, it comprises of the same number of \
             multiplications and additions\"",
            &format!(
                "Counted: the quaternion's matrix takes {}; from Euler angles it takes {} in closed form, or {} \
                 multiplying the three matrices. {}",
                show(q2m),
                show(e2m),
                show(e2m3),
                trig_text(q2m, e2m, e2m3, e2q)
            ),
        );
        ui.add_space(6.0);
        ui.label(RichText::new("Per point, the matrix is cheaper").strong());
        let per_point = rows([
            ("matrix × vector", mv),
            ("quaternion, optimized", qv),
            ("quaternion, q p q* literally", qlit),
        ]);
        w::kv_rows(ui, narrow, &per_point);
        if let (Some(q2m), Some(mv), Some(qv)) = (q2m, mv, qv) {
            let saving = qv.total().saturating_sub(mv.total());
            // The matrix route costs k + N m against N q: fewer once N (q − m) > k. Where k is a
            // whole number of savings, the two tie at N = k/(q − m) and the matrix wins from the
            // next point on (30/15: a tie at 2, cheaper from 3, as Practice's break-even says).
            let when = match saving {
                0 => "so it never pays off".to_owned(),
                s if q2m.total() % s == 0 => format!(
                    "so the two routes tie at {} points and the matrix is cheaper from {} on",
                    q2m.total() / s,
                    q2m.total() / s + 1
                ),
                s => format!("so it is cheaper from {} points on", q2m.total() / s + 1),
            };
            ui.label(format!(
                "Converting q to a matrix costs {} multiplications and additions once (fewer factored, as \
                 glam does) and saves {saving} per point, {when}. Hence the usual design: keep an \
                 orientation as a quaternion (4 numbers, easy to interpolate and renormalize) and convert \
                 it to a matrix once to transform many vertices. (What three engines store: erratum 14.)",
                q2m.total(),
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
        w::field_message(ui, &self.n_error);
        let running = matches!(self.bench, Bench::Running(_));
        ui.horizontal(|ui| {
            if !running {
                if ui.button("Run benchmark").clicked() {
                    self.bench = Bench::Running(Box::new(BenchRun::new(self.bench_n as usize)));
                }
            } else if ui.button("Cancel benchmark").clicked() {
                if let Bench::Running(run) = &self.bench {
                    self.bench = Bench::Finished {
                        n: run.points(),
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
        // Advance the run by at most about BENCH_SLICE this frame.
        if let Bench::Running(run) = &mut self.bench {
            run.step(BENCH_SLICE);
            let p = run.progress();
            let what = run.current().map_or("finishing", BatchMethod::name);
            ui.add(
                egui::ProgressBar::new(p)
                    .show_percentage()
                    .text(format!("{:.0}% — {what}", p * 100.0)),
            );
            if run.done() {
                self.bench = Bench::Finished {
                    n: run.points(),
                    results: run.results().to_vec(),
                    cancelled: false,
                };
            } else {
                ui.ctx().request_repaint();
            }
        }
        let (n, results, cancelled) = match &self.bench {
            Bench::Running(run) => (run.points(), run.results().to_vec(), false),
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
                    color: method_color(r.method),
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
        ui.label(format!(
            "Each method rotates the same N random f32 points in place, on one thread, and is timed for at least \
             60 ms and one full pass; time per point includes reading and writing memory (for large N the points do \
             not fit in cache, so memory speed dominates). Only the page's own work is measured, in slices of about \
             {} ms per frame so the page stays responsive. In a browser the timer is coarse (often 0.1 ms or worse) \
             and the code runs as WebAssembly, which may not use the same SIMD instructions; natively it is \
             compiled ahead of time. Results vary from run to run: compare the bars with each other, not with \
             another machine.",
            BENCH_SLICE.as_millis()
        ));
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
        ui.label(
            RichText::new(
                "The two are not on one scale: |q| = 1 + ε makes q p q* stretch vectors by (1 + ε)^2, a matrix error \
                 of about 4ε, while a matrix (1 + ε)R has error about 2ε. Compare how each curve grows, not their \
                 heights.",
            )
            .weak(),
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
        w::field_message(ui, &self.drift_error);
        let key = (
            self.drift_steps as usize,
            self.drift_step_deg.to_bits(),
            self.renormalize,
        );
        if self.drift.as_ref().map(|(k, _)| *k) != Some(key) {
            self.drift = Some((key, Drift::compose(key.0, self.drift_step_deg, key.2)));
        }
        let Some((_, d)) = &self.drift else { return };
        // The renormalized runs: the same hue, greyed toward the text colour, which keeps them
        // visible in both themes (a see-through orange was 1.8:1 on white).
        let text = ui.visuals().text_color();
        let faded = |c: Color32| c.lerp_to_gamma(text, 0.45);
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

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "cost-drift-renormalized",
    r#"{"renormalize": true}"#,
)];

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
    fn info(&self) -> LessonInfo {
        LessonInfo::new("cost", "Cost: counted, then measured", "§3.5").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label(
            "The essay compares quaternions and Euler-angle matrices by how much work they take. Here the work is \
             counted by running the formulas, then measured on your machine.",
        );
        let (narrow, first_frame) = (cx.narrow, cx.first_frame);
        self.counts(ui, narrow);
        w::below_the_fold(ui, first_frame, "claims", |ui| self.claims(ui, narrow));
        w::below_the_fold(ui, first_frame, "benchmark", |ui| {
            self.benchmark(ui, narrow);
        });
        w::below_the_fold(ui, first_frame, "drift", |ui| self.drift_section(ui));
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}
