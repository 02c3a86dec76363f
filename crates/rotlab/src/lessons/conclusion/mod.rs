//! §4, the essay's conclusion, as a table where every cell is measured: storage from the
//! types' sizes, costs counted by running rotmath's formulas on a counting number type, drift
//! composed in f32, interpolation speed measured on the slerp lesson's curve, singularities
//! from the gimbal analysis and the double cover. Each row opens the lesson that shows it;
//! the conclusion's two claims are checked against the table below it.

mod exercises;

use std::sync::OnceLock;

use egui::{RichText, Ui};
use rotmath::{Drift, OpCounts, Representation};
use serde::{Deserialize, Serialize};

use super::cost::counts_text;
use super::slerp::{self, Interpolation};
use super::usability::Handle;
use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice, Trial};
use crate::widgets as w;

/// The composing run the drift row measures, as the §3.5 lesson starts.
const DRIFT_STEPS: usize = 10_000;
const DRIFT_STEP_DEG: f64 = 1.0;

/// Its Practice part on the many-points kind.
const EXAMPLES: &[Example] = &[Example::new(
    "conclusion-many-points",
    r#"{"practice": {"kind": 1, "number": 3}}"#,
)];

/// The page: its only state is its Practice part.
#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Conclusion {
    pub practice: Practice,
}

/// What the table shows, measured once per run.
pub struct Measured {
    pub forms: [Representation; 4],
    /// The last matrix and quaternion drift of the composing run, f32.
    pub drift: [f64; 2],
    /// Fastest over slowest angular speed along the slerp lesson's start: slerp, nlerp, Euler
    /// lerp.
    pub speed_ratio: [f64; 3],
    /// σ_min with the middle angle at 90° (ZYX), and at 45°.
    pub sigma_at_lock: f64,
    pub sigma_off_lock: f64,
    /// The largest entry of M(q) − M(−q): the double cover, measured.
    pub double_cover: f64,
}

/// The measurements, made the first time they are asked for.
pub fn measured() -> &'static Measured {
    static MEASURED: OnceLock<Measured> = OnceLock::new();
    MEASURED.get_or_init(|| {
        let drift = Drift::compose(DRIFT_STEPS, DRIFT_STEP_DEG, false);
        let last = |v: &[[f64; 2]]| v.last().map_or(f64::NAN, |p| p[1]);
        let curve = slerp::Slerp::default();
        let ratio = |m: Interpolation| {
            let speeds: Vec<f64> = slerp::angular_speed(&curve, m, 200)
                .into_iter()
                .map(|[_, v]| v)
                .collect();
            let (lo, hi) = speeds.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
            hi / lo
        };
        let sigma = |middle: f64| {
            let e = rotmath::Euler::new(
                rotmath::EulerOrder::ZYX,
                rotmath::Frame::Intrinsic,
                [0.4, middle.to_radians(), -1.1],
            );
            rotmath::analyze_gimbal(&e).min_singular_value
        };
        let q =
            rotmath::Quat::<f64>::from_unit_axis_angle(rotmath::Vec3::new(0.36, 0.48, 0.8), 0.9);
        let (m, minus) = (q.to_mat3(), q.scale(-1.0).to_mat3());
        let double_cover = (0..3)
            .flat_map(|r| (0..3).map(move |c| (r, c)))
            .map(|(r, c)| (m.get(r, c) - minus.get(r, c)).abs())
            .fold(0.0, f64::max);
        Measured {
            forms: rotmath::representations(),
            drift: [last(&drift.matrix), last(&drift.quat)],
            speed_ratio: [
                ratio(Interpolation::Slerp),
                ratio(Interpolation::Nlerp),
                ratio(Interpolation::EulerLerp),
            ],
            sigma_at_lock: sigma(90.0),
            sigma_off_lock: sigma(45.0),
            double_cover,
        }
    })
}

/// "n ×, n +" or, with nothing to do, "none".
fn cost_cell(c: &OpCounts) -> String {
    if c.total() == 0 {
        "none: it is one".to_owned()
    } else {
        counts_text(c)
    }
}

/// The reader's §3.6 trials with the handle called `name`: the mean time of those matched.
fn trials_cell(trials: &[Trial], names: &[&str]) -> String {
    let parts: Vec<String> = names
        .iter()
        .map(|name| {
            let matched: Vec<f64> = trials
                .iter()
                .filter(|t| t.handle == *name && t.matched)
                .map(|t| t.seconds)
                .collect();
            if matched.is_empty() {
                format!("{name}: not run yet")
            } else {
                format!(
                    "{name}: {} s ({} matched)",
                    super::usability::mean_spread(&matched),
                    matched.len()
                )
            }
        })
        .collect();
    parts.join("; ")
}

/// The table's rows: a label, then one cell per representation; the last row is the reader's
/// own §3.6 result, from `trials`.
#[must_use]
pub fn rows(trials: &[Trial]) -> Vec<(&'static str, [String; 4])> {
    let m = measured();
    let f = &m.forms;
    let each = |cell: &dyn Fn(&Representation) -> String| {
        [cell(&f[0]), cell(&f[1]), cell(&f[2]), cell(&f[3])]
    };
    vec![
        ("numbers kept", each(&|r| r.numbers.to_string())),
        (
            "bytes, f32 / f64",
            each(&|r| format!("{} / {}", r.bytes[0], r.bytes[1])),
        ),
        (
            "rotate one vector",
            each(&|r| format!("{} ({})", counts_text(&r.rotate_vector), r.rotate_how)),
        ),
        (
            "compose two rotations",
            each(&|r| format!("{} ({})", counts_text(&r.compose), r.compose_how)),
        ),
        ("build the matrix", each(&|r| cost_cell(&r.to_matrix))),
        (
            "renormalize",
            each(&|r| match &r.renormalize {
                Some(c) => counts_text(c),
                None => "never needed: any three angles are a rotation".to_owned(),
            }),
        ),
        (
            "drift, 10,000 turns of 1° composed in f32",
            [
                "— (composed through another form)".to_owned(),
                format!("{} off orthonormal", w::fmt_sci(m.drift[0])),
                "— (composed through another form)".to_owned(),
                format!("{} off unit length", w::fmt_sci(m.drift[1])),
            ],
        ),
        (
            "interpolate: fastest ÷ slowest speed",
            [
                format!("Euler lerp ×{}", w::fmt_dec(m.speed_ratio[2], 2)),
                "— (a lerp of matrices is not a rotation)".to_owned(),
                "— (not interpolated in rotlab)".to_owned(),
                format!(
                    "slerp ×{}, nlerp ×{}",
                    w::fmt_dec(m.speed_ratio[0], 2),
                    w::fmt_dec(m.speed_ratio[1], 2)
                ),
            ],
        ),
        (
            "singularities",
            [
                format!(
                    "gimbal lock: σ_min {} with the middle angle at 90° ({} at 45°)",
                    if m.sigma_at_lock < 1e-12 {
                        "0 (to rounding)".to_owned()
                    } else {
                        w::fmt_sci(m.sigma_at_lock)
                    },
                    w::fmt_dec(m.sigma_off_lock, 3)
                ),
                "none".to_owned(),
                "at θ = 0 any axis will do; (û, θ) and (−û, −θ) are one turn, and at θ = 180° so are û and −û"
                    .to_owned(),
                format!(
                    "none; q and −q are one rotation (their matrices differ by {})",
                    w::fmt_sci(m.double_cover)
                ),
            ],
        ),
        (
            "your §3.6 result: time to match",
            [
                trials_cell(trials, &[Handle::Euler.name()]),
                "— (no handle sets a matrix)".to_owned(),
                trials_cell(trials, &[Handle::AxisAngle.name()]),
                format!(
                    "{}; and the Arcball, which builds a quaternion but shows none: {}",
                    trials_cell(trials, &[Handle::Quaternion.name()]),
                    trials_cell(trials, &[Handle::Arcball.name()])
                ),
            ],
        ),
    ]
}

/// The representations' names, as the table heads its columns.
#[must_use]
pub fn columns() -> [&'static str; 4] {
    measured().forms.each_ref().map(|r| r.name)
}

impl Lesson for Conclusion {
    fn info(&self) -> LessonInfo {
        LessonInfo::new("conclusion", "Conclusion, measured", "§4").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label(
            "The essay's conclusion weighs Euler angles against quaternions. Here are the four \
             representations side by side, and no cell is typed in: storage comes from the sizes \
             of rotmath's types, every cost from running its formulas once on a number type that \
             counts (× multiplications, + additions and subtractions, ÷, √, trig = sin, cos, atan2, \
             acos; a count includes the checks a formula makes on its input, such as orthonormalize's test for a \
             degenerate matrix), the drift from composing in f32, the speeds from the slerp lesson's curve.",
        );
        ui.add_space(6.0);
        let trials = cx
            .progress
            .get("usability")
            .map(|p| p.trials.clone())
            .unwrap_or_default();
        let rows = rows(&trials);
        let names = columns();
        if cx.narrow {
            for (k, name) in names.iter().enumerate() {
                ui.add_space(6.0);
                ui.label(RichText::new(*name).strong());
                let cells: Vec<(String, String)> = rows
                    .iter()
                    .map(|(label, cells)| ((*label).to_owned(), cells[k].clone()))
                    .collect();
                w::kv_rows(ui, true, &cells);
            }
        } else {
            let mut table: Vec<Vec<egui::WidgetText>> = vec![std::iter::once(String::new())
                .chain(names.iter().map(|n| (*n).to_owned()))
                .map(|t| RichText::new(t).strong().into())
                .collect()];
            for (label, cells) in &rows {
                table.push(
                    std::iter::once((*label).to_owned())
                        .chain(cells.iter().cloned())
                        .map(Into::into)
                        .collect(),
                );
            }
            // Five columns, each cell wrapping within its own: the labels' column, then a
            // quarter each of what is left. No Grid: it draws itself twice on its first frame.
            let label_width = 150.0;
            let spacing = ui.spacing().item_spacing.x;
            let width = ((ui.available_width() - label_width) / 4.0 - spacing).max(70.0);
            for (i, row) in table.into_iter().enumerate() {
                if i > 0 {
                    ui.separator();
                }
                ui.horizontal_top(|ui| {
                    for (k, cell) in row.into_iter().enumerate() {
                        let w = if k == 0 { label_width } else { width };
                        ui.allocate_ui(egui::vec2(w, 0.0), |ui| {
                            ui.set_width(w);
                            ui.add(egui::Label::new(cell).wrap());
                        });
                    }
                });
            }
        }
        ui.add_space(6.0);
        ui.horizontal_wrapped(|ui| {
            ui.label("Where each is shown:");
            // Each in the state that shows the row: §3.5 with its renormalized runs drawn, the
            // gimbal at its lock; §3.7 and §3.4 start on the curve and on −q's matrix.
            let states = [
                (
                    "the counts and the drift (§3.5)",
                    "cost",
                    Some(serde_json::json!({"renormalize": true})),
                ),
                ("the speeds (§3.7)", "slerp", None),
                (
                    "the lock (§2.4)",
                    "gimbal-lock",
                    Some(serde_json::json!({"angles_deg": [30.0, 90.0, 20.0]})),
                ),
                ("q and −q (§3.4)", "rotating-vectors", None),
            ];
            for (label, id, state) in states {
                if ui.button(label).clicked() {
                    cx.open_request = Some((id.to_owned(), state));
                }
            }
        });
        ui.add_space(8.0);
        w::section(ui, "The conclusion's claims, against the table");
        let [storage, computing] = claims();
        w::erratum(ui, storage.0, &storage.1);
        ui.add_space(4.0);
        w::erratum(ui, computing.0, &computing.1);
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}

/// The two claims of §4 the table decides, each as (the essay says, in fact), from the measured
/// numbers.
#[must_use]
pub fn claims() -> [(&'static str, String); 2] {
    let f = &measured().forms;
    let (euler, matrix, quat) = (&f[0], &f[1], &f[3]);
    [
        (
            "§4: \"quaternions are slightly more efficient in terms of storage space as Euler angles, despite being \
             smaller on their own, require a 3×3 matrix to actually be useful\"",
            format!(
                "Stored, Euler angles are the smallest: {} numbers ({} bytes in f32) against a quaternion's {} ({}) and a \
                 matrix's {} ({}). The matrix they need is built when points are rotated ({}), and then dropped: that is \
                 a cost in computing, not in storage. A quaternion too is turned into a matrix for many points ({}).",
                euler.numbers,
                euler.bytes[0],
                quat.numbers,
                quat.bytes[0],
                matrix.numbers,
                matrix.bytes[0],
                counts_text(&euler.to_matrix),
                counts_text(&quat.to_matrix)
            ),
        ),
        (
            "§4: \"In terms of performance in computing, both are on a similar level\"",
            format!(
                "Per operation they are not. Rotating a vector costs {} from Euler angles, {} from a quaternion and {} \
                 from a matrix; composing two rotations costs {} through Euler angles against {} for quaternions, more \
                 than eight times as much. Of the Euler, matrix and quaternion routes only the Euler ones call trig, \
                 each call tens of multiplications. For many points both end the same way: the matrix is built once, \
                 then each point costs the same M v.",
                counts_text(&euler.rotate_vector),
                counts_text(&quat.rotate_vector),
                counts_text(&matrix.rotate_vector),
                counts_text(&euler.compose),
                counts_text(&quat.compose)
            ),
        ),
    ]
}
