//! §3.6, usability, as an experiment the reader runs on themselves: match a target orientation
//! with one of four handles (Euler sliders, an axis and an angle, the quaternion's components,
//! Shoemake's Arcball), one handle per trial, timed, with the adjustments counted and the error
//! left measured. The reader's own table, kept with their practice, is set beside what Hinckley
//! et al. (1997) found.

mod exercises;

use egui::{RichText, Ui};
use rotmath::{Euler, EulerOrder, Frame, Quat, Vec3};
use rotrender::{colors, OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice, Rng, Trial};
use crate::widgets::{self as w, Figure};

/// Matched: within this angle of the target (the angle of the rotation between them).
pub const TOLERANCE_DEG: f64 = 5.0;

/// The four handles, in the order the trials take them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Handle {
    #[default]
    Euler,
    AxisAngle,
    Quaternion,
    Arcball,
}

impl Handle {
    pub const ALL: [Handle; 4] = [
        Handle::Euler,
        Handle::AxisAngle,
        Handle::Quaternion,
        Handle::Arcball,
    ];

    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Handle::Euler => "Euler sliders",
            Handle::AxisAngle => "axis and angle",
            Handle::Quaternion => "quaternion sliders",
            Handle::Arcball => "Arcball",
        }
    }

    /// The handle of trial `n`: the four in turn.
    #[must_use]
    pub fn of_trial(n: u64) -> Handle {
        Handle::ALL[(n % 4) as usize]
    }
}

/// The target of trial `n`, the same for everyone: a turn of 60° to 150° about a direction
/// drawn from the trial's number.
#[must_use]
pub fn target(n: u64) -> Quat<f64> {
    let mut rng = Rng::for_exercise("usability", 99, n);
    let axis = loop {
        let v = Vec3::new(
            rng.int(-9, 9) as f64,
            rng.int(-9, 9) as f64,
            rng.int(-9, 9) as f64,
        );
        if v.length() > 3.0 {
            break v;
        }
    };
    let angle = rng.int(60, 150) as f64;
    Quat::from_axis_angle(axis, angle.to_radians()).unwrap_or(Quat::IDENTITY)
}

/// A trial under way: when it began, the adjustments so far, and whether the last frame moved.
#[derive(Clone, Debug, PartialEq)]
struct Run {
    started: f64,
    adjustments: u32,
    moving: bool,
    last: [f64; 4],
}

/// The lesson's state: the trial, each handle's setting, the view.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Usability {
    /// Which trial: its target and its handle.
    pub trial: u64,
    /// Euler sliders: yaw, pitch, roll (intrinsic Z, Y, X, as §2.3), degrees.
    pub euler_deg: [f64; 3],
    /// Axis and angle.
    pub axis: [f64; 3],
    pub angle_deg: f64,
    /// Quaternion sliders: w, x, y, z, kept unit.
    pub quat: [f64; 4],
    /// The orientation the Arcball has turned to (w, x, y, z).
    pub ball: [f64; 4],
    pub camera: OrbitCamera,
    pub practice: Practice,
    #[serde(skip)]
    run: Option<Run>,
    /// What the last trial came to, until the next starts.
    #[serde(skip)]
    said: Option<String>,
}

impl Default for Usability {
    fn default() -> Self {
        Self {
            trial: 0,
            euler_deg: [0.0; 3],
            axis: [0.0, 0.0, 1.0],
            angle_deg: 0.0,
            quat: [1.0, 0.0, 0.0, 0.0],
            ball: [1.0, 0.0, 0.0, 0.0],
            camera: OrbitCamera::with_distance(6.0),
            practice: Practice::default(),
            run: None,
            said: None,
        }
    }
}

const EXAMPLES: &[Example] = &[Example::new("usability-arcball-trial", r#"{"trial": 3}"#)];

/// Sets component `i` of the unit quaternion `q` to `value` and scales the other three so that
/// |q| stays 1 (all three alike, keeping their proportions; equally, when they were all 0).
#[must_use]
pub fn renormalize_others(q: [f64; 4], i: usize, value: f64) -> [f64; 4] {
    let value = value.clamp(-1.0, 1.0);
    let rest: f64 = (0..4).filter(|&k| k != i).map(|k| q[k] * q[k]).sum();
    let room = (1.0 - value * value).max(0.0);
    let mut out = q;
    out[i] = value;
    for k in (0..4).filter(|&k| k != i) {
        out[k] = if rest > 1e-12 {
            q[k] * (room / rest).sqrt()
        } else {
            (room / 3.0).sqrt()
        };
    }
    out
}

/// The view's right, up and out-of-screen directions in the world, from the camera.
fn view_axes(camera: &OrbitCamera) -> [Vec3<f64>; 3] {
    let eye = camera.eye();
    let target = glam::Vec3::from(camera.target);
    let out = (eye - target).normalize_or_zero();
    let right = glam::Vec3::Z.cross(out).normalize_or(glam::Vec3::X);
    let up = out.cross(right);
    [right, up, out].map(|v| Vec3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z)))
}

/// A turn in the view's axes (x right, y up, z out of the screen) as the same turn in the world.
fn to_world(camera: &OrbitCamera, q: Quat<f64>) -> Quat<f64> {
    let [r, u, o] = view_axes(camera);
    let v = r * q.x + u * q.y + o * q.z;
    Quat::new(q.w, v.x, v.y, v.z)
}

impl Usability {
    fn handle(&self) -> Handle {
        Handle::of_trial(self.trial)
    }

    /// The orientation the current handle gives.
    #[must_use]
    pub fn yours(&self) -> Quat<f64> {
        let q = match self.handle() {
            Handle::Euler => Euler::new(
                EulerOrder::ZYX,
                Frame::Intrinsic,
                self.euler_deg.map(f64::to_radians),
            )
            .to_quat(),
            Handle::AxisAngle => {
                Quat::from_axis_angle(Vec3::from_array(self.axis), self.angle_deg.to_radians())
                    .unwrap_or(Quat::IDENTITY)
            }
            Handle::Quaternion => Quat::from_array(self.quat),
            Handle::Arcball => Quat::from_array(self.ball),
        };
        q.normalize().unwrap_or(Quat::IDENTITY)
    }

    /// Every handle back at no turn.
    fn reset_handles(&mut self) {
        let d = Self::default();
        (
            self.euler_deg,
            self.axis,
            self.angle_deg,
            self.quat,
            self.ball,
        ) = (d.euler_deg, d.axis, d.angle_deg, d.quat, d.ball);
    }

    fn figure(&mut self, ui: &mut Ui, off_deg: f64) {
        let dark = ui.visuals().dark_mode;
        let mut scene = Scene::themed(dark);
        let to_glam = |q: Quat<f64>| glam::Mat3::from(q.to_mat3().cast::<f32>());
        let (left, right) = (
            glam::Vec3::new(0.0, -1.2, 0.0),
            glam::Vec3::new(0.0, 1.2, 0.0),
        );
        scene.axis_triad(
            left,
            to_glam(target(self.trial)),
            1.0,
            colors::AXES,
            ["x", "y", "z"],
        );
        scene.label(
            left + glam::Vec3::new(0.0, 0.0, -1.1),
            "target",
            colors::VECTOR,
        );
        scene.axis_triad(
            right,
            to_glam(self.yours()),
            1.0,
            colors::AXES,
            ["x", "y", "z"],
        );
        scene.label(
            right + glam::Vec3::new(0.0, 0.0, -1.1),
            "yours",
            colors::VECTOR_RESULT,
        );
        Figure::new(scene, "The target orientation (left) and yours (right)")
            .describe(format!(
                "Trial {}: the target on the left, yours on the right, {}° apart",
                self.trial + 1,
                w::fmt_dec(off_deg, 1)
            ))
            .max_height(320.0)
            .show(ui, &mut self.camera);
    }

    /// The current handle's controls; whether they changed the orientation.
    fn controls(&mut self, ui: &mut Ui) {
        match self.handle() {
            Handle::Euler => {
                for (k, name) in ["Yaw (about z)", "Pitch (about y)", "Roll (about x)"]
                    .iter()
                    .enumerate()
                {
                    let range = if k == 1 { -90.0..=90.0 } else { -180.0..=180.0 };
                    w::AngleField::new(&mut self.euler_deg[k], name, range).show(ui);
                }
            }
            Handle::AxisAngle => {
                ui.label("Drag on the disc to point the axis (seen as the view shows it), or give it the arrow keys:");
                let (response, turn) = w::BallPad::new("Axis disc").show(ui);
                if response.dragged() {
                    if let Some(p) = response.interact_pointer_pos() {
                        let d = (p - response.rect.center()) / (response.rect.width() / 2.0 - 4.0);
                        let v = rotmath::arcball_point(f64::from(d.x), f64::from(-d.y));
                        let [r, u, o] = view_axes(&self.camera);
                        self.axis = (r * v.x + u * v.y + o * v.z).to_array();
                    }
                } else if let Some(turn) = turn {
                    let axis = to_world(&self.camera, turn).mul_vec3(Vec3::from_array(self.axis));
                    self.axis = axis.to_array();
                }
                ui.label(format!("axis û = {}", w::fmt_point(self.axis)));
                w::AngleField::new(&mut self.angle_deg, "Angle θ", -180.0..=180.0).show(ui);
            }
            Handle::Quaternion => {
                ui.label(
                    "Each slider sets one component; the other three are scaled to keep |q| = 1:",
                );
                for (i, name) in ["w", "x", "y", "z"].iter().enumerate() {
                    let mut value = self.quat[i];
                    let changed = ui
                        .add(
                            egui::Slider::new(&mut value, -1.0..=1.0)
                                .text(*name)
                                .step_by(0.01),
                        )
                        .changed();
                    if changed {
                        self.quat = renormalize_others(self.quat, i, value);
                    }
                }
            }
            Handle::Arcball => {
                ui.label("Drag on the ball (or give it the arrow keys): the object turns by twice the arc you drag.");
                let (_, turn) = w::BallPad::new("Arcball").show(ui);
                if let Some(turn) = turn {
                    let q = to_world(&self.camera, turn).mul_quat(Quat::from_array(self.ball));
                    self.ball = q.normalize().unwrap_or(Quat::IDENTITY).to_array();
                }
            }
        }
    }

    /// The reader's table: per handle, the trials, and the mean and spread of the time, the
    /// adjustments and the error.
    fn table(ui: &mut Ui, trials: &[Trial]) {
        if trials.is_empty() {
            w::note(ui, "No trials yet: your table fills in as you run them.");
            return;
        }
        let mut rows: Vec<Vec<egui::WidgetText>> = vec![[
            "handle",
            "trials (matched)",
            "seconds",
            "adjustments",
            "error",
        ]
        .map(|t| RichText::new(t).strong().into())
        .to_vec()];
        for handle in Handle::ALL {
            let mine: Vec<&Trial> = trials
                .iter()
                .filter(|t| t.handle == handle.name())
                .collect();
            if mine.is_empty() {
                continue;
            }
            let stat = |f: &dyn Fn(&Trial) -> f64| {
                mean_spread(&mine.iter().map(|t| f(t)).collect::<Vec<_>>())
            };
            rows.push(
                [
                    handle.name().to_owned(),
                    format!(
                        "{} ({})",
                        mine.len(),
                        mine.iter().filter(|t| t.matched).count()
                    ),
                    stat(&|t| t.seconds),
                    stat(&|t| f64::from(t.adjustments)),
                    format!("{}°", stat(&|t| t.error_deg)),
                ]
                .map(Into::into)
                .to_vec(),
            );
        }
        ui.add(w::TextTable::new(rows).striped(true));
    }
}

/// "12.3 ± 4.5": the mean and the sample standard deviation (± only with two or more).
#[must_use]
pub fn mean_spread(values: &[f64]) -> String {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    if values.len() < 2 {
        return w::fmt_dec(mean, 1);
    }
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    format!("{} ± {}", w::fmt_dec(mean, 1), w::fmt_dec(var.sqrt(), 1))
}

/// The trials as CSV, one line a trial.
#[must_use]
pub fn csv(trials: &[Trial]) -> String {
    let mut out = "trial,handle,target,seconds,adjustments,error_deg,matched\n".to_owned();
    for (i, t) in trials.iter().enumerate() {
        out.push_str(&format!(
            "{},{},{},{:.2},{},{:.2},{}\n",
            i + 1,
            t.handle,
            t.target,
            t.seconds,
            t.adjustments,
            t.error_deg,
            t.matched
        ));
    }
    out
}

impl Lesson for Usability {
    fn info(&self) -> LessonInfo {
        LessonInfo::new(
            "usability",
            "Usability: which handle do you manage?",
            "§3.6",
        )
        .examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label(
            "The essay says quaternions are \"harder to interpret\" and \"cumbersome to construct by hand\", that Euler \
             angles are \"far easier to understand\", and that software gives users a handle on an axis and an angle \
             instead. Try it on yourself: match the target orientation with each of four handles, one per trial, in an \
             orientation-matching task like the one Hinckley, Tullio, Pausch, Proffitt and Kassell used (UIST 1997, \
             which compared the Arcball, the Virtual Sphere and two 3D input devices). Here a trial ends when yours \
             is within 5° of the target (the angle of the rotation between them).",
        );
        let handle = self.handle();
        let now = ui.input(|i| i.time);
        let off = self.yours().angle_to(target(self.trial)).to_degrees();
        self.figure(ui, off);
        ui.horizontal_wrapped(|ui| {
            ui.label(
                RichText::new(format!("Trial {}: {}", self.trial + 1, handle.name())).strong(),
            );
            match &self.run {
                None => {
                    if ui.button("Start the trial").clicked() {
                        self.reset_handles();
                        self.said = None;
                        self.run = Some(Run {
                            started: now,
                            adjustments: 0,
                            moving: false,
                            last: self.yours().to_array(),
                        });
                    }
                }
                Some(_) => {
                    ui.label(format!("{}° from the target", w::fmt_dec(off, 1)));
                    if ui.button("Give up").clicked() {
                        self.finish(cx, now, off, false);
                    }
                }
            }
        });
        if self.run.is_some() {
            self.controls(ui);
            let yours = self.yours().to_array();
            if let Some(run) = &mut self.run {
                let moved = yours != run.last;
                if moved && !run.moving {
                    run.adjustments += 1;
                }
                run.moving = moved;
                run.last = yours;
            }
            if off <= TOLERANCE_DEG {
                self.finish(cx, now, off, true);
            }
        } else {
            ui.label(
                RichText::new("Press Start: the handle's controls appear, and the clock runs until you match.")
                    .weak(),
            );
        }
        if let Some(said) = &self.said {
            w::note(ui, said);
        }

        ui.add_space(8.0);
        w::section(ui, "Your table");
        let trials = cx
            .progress
            .get("usability")
            .map(|p| p.trials.clone())
            .unwrap_or_default();
        Self::table(ui, &trials);
        if !trials.is_empty() && ui.button("Copy as CSV").clicked() {
            ui.ctx().copy_text(csv(&trials));
        }
        ui.label(
            RichText::new(
                "Kept with your practice, and cleared with it by Start over. What Hinckley et al. found with 24 \
                 people: the Arcball and the Virtual Sphere did not differ significantly, and 3D input devices \
                 were up to 36% faster without a detectable loss of accuracy (sources: docs/sources.md §6).",
            )
            .weak(),
        );

        ui.add_space(8.0);
        w::section(ui, "What the essay says, against what you measured");
        let (_, counts) = rotmath::count_ops(|| {
            Quat::from_unit_axis_angle(
                Vec3::new(
                    rotmath::Counted(0.36),
                    rotmath::Counted(0.48),
                    rotmath::Counted(0.8),
                ),
                rotmath::Counted(0.9),
            )
        });
        w::erratum(
            ui,
            "§3.6: quaternions \"could prove cumbersome to construct by hand, due to the numerous operations \
             required to do so\"",
            &format!(
                "Every handle but the quaternion sliders builds q for you. From a unit axis and an angle that takes \
                 {} trig calls (one sine, one cosine of θ/2) and {} multiplications (the half angle and û sin(θ/2)), \
                 counted by running rotmath's from_unit_axis_angle; an axis that must first be made unit adds a square \
                 root and three divisions. The quaternion sliders, the one handle that exposes the components, show \
                 the constraint instead: moving one moves the other three.",
                counts.trig, counts.mul
            ),
        );
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}

impl Usability {
    /// Ends the trial: its record to the app, what it came to on the page, the next trial.
    fn finish(&mut self, cx: &mut LessonContext, now: f64, off: f64, matched: bool) {
        let Some(run) = self.run.take() else { return };
        let trial = Trial {
            handle: self.handle().name().to_owned(),
            target: self.trial,
            seconds: (now - run.started).max(0.0),
            adjustments: run.adjustments,
            error_deg: off,
            matched,
        };
        self.said = Some(format!(
            "Trial {} with {}: {} in {} s, {} adjustments, {}° off. Next: trial {} with {}.",
            self.trial + 1,
            trial.handle,
            if matched { "matched" } else { "given up" },
            w::fmt_dec(trial.seconds, 1),
            trial.adjustments,
            w::fmt_dec(off, 1),
            self.trial + 2,
            Handle::of_trial(self.trial + 1).name()
        ));
        cx.trial_done = Some(trial);
        self.trial += 1;
        self.reset_handles();
    }
}
