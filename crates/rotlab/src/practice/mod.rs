//! Practice: exercises with feedback at the end of each essay lesson, generated from a seed and
//! checked by rotmath.
//!
//! A lesson lists its exercise kinds, easiest first (`practice::rotation_2d::KINDS`, …). An
//! exercise is `(kind.generate)(&mut Rng::for_exercise(lesson, kind, number))`: the same lesson,
//! kind and number give the same exercise on the web, natively and in tests, because the
//! generator only makes integer choices (angles from a small set, signs, indices) and everything
//! else is computed from them. The kind and number are part of the lesson's state, so a link
//! (a teacher's "class link") gives everyone the same exercise.
//!
//! The learner types numbers (as the Converter reads them, plus `1/2`, `√2/2` and `sqrt(3)/2`)
//! or picks a choice; `check` answers right or wrong and, for a known mistake (the full angle
//! for the half angle, a product in the wrong order, a row for a column, radians for degrees…),
//! says which one. "Hint" gives one step, "Show solution" the worked steps; where an exercise is
//! about an orientation, a figure shows the target and the learner's answer side by side.

mod answer;
pub mod basis_3d;
pub mod cost;
pub mod euler_angles;
pub mod gimbal_lock;
pub mod quaternions;
pub mod rotating_vectors;
pub mod rotation_2d;
pub mod slerp;
mod tips;

use std::collections::BTreeMap;

use egui::{Color32, RichText, Ui};
use rotmath::{Mat2, Mat3, Quat};
use rotrender::{colors, OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

pub use answer::{parse_exact, parse_numbers, read_answers};

use crate::lesson::LessonContext;
use crate::widgets::{self, Figure};

// ---------------------------------------------------------------------------------------------
// Generation

/// splitmix64, seeded from the lesson, the kind and the exercise's number: small, the same on
/// every platform, and good enough to pick exercises with.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// The generator for exercise `number` of kind `kind` in lesson `lesson` (FNV-1a of the
    /// three, so neighbouring numbers give unrelated exercises).
    #[must_use]
    pub fn for_exercise(lesson: &str, kind: usize, number: u64) -> Self {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let bytes = lesson
            .bytes()
            .chain((kind as u64).to_le_bytes())
            .chain(number.to_le_bytes());
        for b in bytes {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        Self(h)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A whole number in `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// One of `items` (not empty).
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// A whole number in `lo..=hi`.
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below((hi - lo + 1) as usize) as i64
    }

    /// A whole number in `lo..=hi` that is not 0.
    pub fn nonzero(&mut self, lo: i64, hi: i64) -> i64 {
        loop {
            let v = self.int(lo, hi);
            if v != 0 {
                return v;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Exercises

/// Something the question shows besides its text.
pub enum Given {
    /// A formula or a line of numbers, in the math font.
    Math(String),
    Matrix2(Mat2<f64>),
    Matrix3(Mat3<f64>),
}

/// What the learner gives.
pub enum Input {
    /// `count` numbers in one text field.
    Numbers { label: &'static str, count: usize },
    /// One of `options`.
    Choice {
        label: &'static str,
        options: Vec<String>,
    },
    /// The images of (1, 0) and (0, 1), dragged on a plot: four numbers, `x₁, y₁, x₂, y₂`.
    Tips { label: &'static str },
}

/// One answer, as read from its input.
#[derive(Clone, Debug, PartialEq)]
pub enum Answer {
    Numbers(Vec<f64>),
    Choice(usize),
}

impl Answer {
    /// The numbers of a numeric answer (empty for a choice).
    #[must_use]
    pub fn numbers(&self) -> &[f64] {
        match self {
            Answer::Numbers(v) => v,
            Answer::Choice(_) => &[],
        }
    }

    /// The index of a choice (`usize::MAX` for numbers).
    #[must_use]
    pub fn choice(&self) -> usize {
        match self {
            Answer::Choice(i) => *i,
            Answer::Numbers(_) => usize::MAX,
        }
    }
}

/// Right or wrong, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub correct: bool,
    pub message: String,
}

impl Verdict {
    #[must_use]
    pub fn right(message: impl Into<String>) -> Self {
        Self {
            correct: true,
            message: message.into(),
        }
    }

    #[must_use]
    pub fn wrong(message: impl Into<String>) -> Self {
        Self {
            correct: false,
            message: message.into(),
        }
    }
}

/// Checks the answers (one per input, already read).
pub type Check = Box<dyn Fn(&[Answer]) -> Verdict>;
/// The target orientation and, when the answers give one, the learner's.
pub type Ghost = Box<dyn Fn(&[Answer]) -> (Quat<f64>, Option<Quat<f64>>)>;

/// One exercise, ready to show.
pub struct Exercise {
    pub question: String,
    pub given: Vec<Given>,
    pub inputs: Vec<Input>,
    /// How close counts as right, as the page says it ("within 0.005 per entry").
    pub tolerance: String,
    pub hint: String,
    /// The worked solution, a line per step.
    pub solution: Vec<String>,
    pub check: Check,
    pub ghost: Option<Ghost>,
    /// The generated parameters in one line: what tests/practice_instances.txt records.
    pub summary: String,
}

/// One kind of exercise in a lesson.
pub struct Kind {
    pub name: &'static str,
    pub generate: fn(&mut Rng) -> Exercise,
}

impl Kind {
    /// Exercise `number` of this kind, kind `index` of `lesson`.
    #[must_use]
    pub fn exercise(&self, lesson: &str, index: usize, number: u64) -> Exercise {
        (self.generate)(&mut Rng::for_exercise(lesson, index, number))
    }
}

/// The practice kinds of a lesson, by its id (empty for the tools and notes).
#[must_use]
pub fn kinds(lesson: &str) -> &'static [Kind] {
    match lesson {
        "rotation-2d" => rotation_2d::KINDS,
        "basis-3d" => basis_3d::KINDS,
        "euler-angles" => euler_angles::KINDS,
        "gimbal-lock" => gimbal_lock::KINDS,
        "quaternions" => quaternions::KINDS,
        "rotating-vectors" => rotating_vectors::KINDS,
        "cost" => cost::KINDS,
        "slerp" => slerp::KINDS,
        _ => &[],
    }
}

// ---------------------------------------------------------------------------------------------
// Progress

/// What the learner has done in one lesson's practice: for each exercise tried
/// (`"kind-number"`), whether the first check was right.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct Progress {
    pub tried: BTreeMap<String, bool>,
}

impl Progress {
    #[must_use]
    pub fn attempted(&self) -> usize {
        self.tried.len()
    }

    #[must_use]
    pub fn first_time(&self) -> usize {
        self.tried.values().filter(|&&ok| ok).count()
    }
}

/// A first check of an exercise, reported to the app (which keeps [`Progress`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attempt {
    pub lesson: &'static str,
    pub kind: usize,
    pub number: u64,
    pub right: bool,
}

// ---------------------------------------------------------------------------------------------
// The lesson's Practice part

/// Where `show` leaves the shown exercise's summary in egui's memory (`String`).
pub const EXERCISE_SUMMARY: &str = "rotlab-exercise";

/// A lesson's practice state: which exercise, what the learner typed, what is revealed. Part
/// of the lesson's state, so a link names the exercise.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Practice {
    /// Which kind (an index into the lesson's kinds).
    pub kind: usize,
    /// Which exercise of that kind: 0 is the first.
    pub number: u64,
    /// The text of each input (a choice as its index). Not part of links or storage: a class
    /// link gives the exercise, not the sender's answers.
    #[serde(skip)]
    pub answers: Vec<String>,
    pub hint: bool,
    pub solution: bool,
    pub camera: OrbitCamera,
    /// The verdict of the last check, for these answers.
    #[serde(skip)]
    pub verdict: Option<Verdict>,
    /// This exercise was checked at least once since it was shown.
    #[serde(skip)]
    checked: bool,
}

impl Practice {
    /// Shows the lesson's Practice part: the kinds, the exercise, the inputs, Check, Hint and
    /// Show solution, and the figure where the exercise has one. It ends every lesson, so on a
    /// lesson's first frame it is usually below the visible part and waits a frame
    /// ([`widgets::below_the_fold`]).
    pub fn show(
        &mut self,
        ui: &mut Ui,
        cx: &mut LessonContext,
        lesson: &'static str,
        kinds: &[Kind],
    ) {
        if kinds.is_empty() {
            return;
        }
        let first_frame = cx.first_frame;
        widgets::below_the_fold(ui, first_frame, "practice", |ui| {
            self.draw(ui, cx, lesson, kinds);
        });
    }

    fn draw(&mut self, ui: &mut Ui, cx: &mut LessonContext, lesson: &'static str, kinds: &[Kind]) {
        self.kind = self.kind.min(kinds.len() - 1);
        ui.add_space(16.0);
        ui.separator();
        ui.label(RichText::new("Practice").strong().size(20.0));
        ui.horizontal_wrapped(|ui| {
            for (i, kind) in kinds.iter().enumerate() {
                let label = format!("{}. {}", i + 1, kind.name);
                if ui.selectable_label(self.kind == i, label).clicked() && self.kind != i {
                    self.kind = i;
                    self.number = 0;
                    self.fresh();
                }
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(format!("Exercise {}", self.number + 1)).strong());
            if ui
                .small_button("Next exercise")
                .on_hover_text("Another exercise of this kind")
                .clicked()
            {
                self.number = self.number.wrapping_add(1);
                self.fresh();
            }
            ui.label(
                RichText::new("(Copy link gives this exercise to a whole class.)")
                    .weak()
                    .small(),
            );
        });
        let exercise = kinds[self.kind].exercise(lesson, self.kind, self.number);
        // For the browser tests (web.rs puts it on the page): which exercise is shown.
        ui.ctx().data_mut(|d| {
            d.insert_temp(
                egui::Id::unique(EXERCISE_SUMMARY),
                format!(
                    "{lesson} {} {}: {}",
                    self.kind, self.number, exercise.summary
                ),
            );
        });
        ui.label(&exercise.question);
        for (g, given) in exercise.given.iter().enumerate() {
            match given {
                Given::Math(text) => {
                    widgets::math(ui, text);
                }
                Given::Matrix2(m) => widgets::matrix2(ui, &format!("practice-given-{g}"), m),
                Given::Matrix3(m) => widgets::matrix3(ui, &format!("practice-given-{g}"), m),
            }
        }
        // What was typed is resized only when something is typed: showing changes nothing.
        let typed = |answers: &[String], i: usize| answers.get(i).cloned().unwrap_or_default();
        let mut edited = false;
        for (i, input) in exercise.inputs.iter().enumerate() {
            match input {
                Input::Numbers { label, count } => {
                    ui.horizontal_wrapped(|ui| {
                        let name = ui.label(format!("{label}:")).id;
                        let hint = match count {
                            1 => "a number".to_owned(),
                            n => format!("{n} numbers, e.g. 1, -1/2, √2/2"),
                        };
                        let mut text = typed(&self.answers, i);
                        let r = ui
                            .add(
                                egui::TextEdit::singleline(&mut text)
                                    .hint_text(hint)
                                    .desired_width(230.0),
                            )
                            .labelled_by(name);
                        if r.changed() {
                            self.set_answer(exercise.inputs.len(), i, text);
                            edited = true;
                        }
                    });
                }
                Input::Tips { label } => {
                    if let Some(text) = tips::tips(ui, label, &typed(&self.answers, i)) {
                        self.set_answer(exercise.inputs.len(), i, text);
                        edited = true;
                    }
                }
                Input::Choice { label, options } => {
                    ui.horizontal_wrapped(|ui| {
                        ui.label(format!("{label}:"));
                        for (k, option) in options.iter().enumerate() {
                            let on = typed(&self.answers, i) == k.to_string();
                            if ui.selectable_label(on, option).clicked() {
                                self.set_answer(exercise.inputs.len(), i, k.to_string());
                                edited = true;
                            }
                        }
                    });
                }
            }
        }
        if edited {
            self.verdict = None;
        }
        ui.label(RichText::new(format!("Counted right: {}.", exercise.tolerance)).weak());
        ui.horizontal_wrapped(|ui| {
            if ui.button("Check").clicked() {
                let verdict = match read_answers(&exercise.inputs, &self.answers) {
                    Ok(answers) => (exercise.check)(&answers),
                    Err(why) => Verdict::wrong(format!("Cannot read the answer: {why}.")),
                };
                let readable = read_answers(&exercise.inputs, &self.answers).is_ok();
                if readable && !self.checked {
                    self.checked = true;
                    cx.attempts.push(Attempt {
                        lesson,
                        kind: self.kind,
                        number: self.number,
                        right: verdict.correct,
                    });
                }
                self.verdict = Some(verdict);
            }
            ui.toggle_value(&mut self.hint, "Hint");
            ui.toggle_value(&mut self.solution, "Show solution");
        });
        if let Some(v) = &self.verdict {
            let (mark, color) = if v.correct {
                ("Right.", color32_ok(ui))
            } else {
                ("Not yet.", ui.visuals().error_fg_color)
            };
            ui.label(RichText::new(format!("{mark} {}", v.message)).color(color));
        }
        if self.hint {
            widgets::note(ui, &format!("Hint: {}", exercise.hint));
        }
        if self.solution {
            ui.label(RichText::new("Solution").strong());
            for step in &exercise.solution {
                ui.label(step);
            }
        }
        if let Some(ghost) = &exercise.ghost {
            let answers = read_answers(&exercise.inputs, &self.answers).ok();
            let (target, yours) = ghost(answers.as_deref().unwrap_or(&[]));
            let yours = if answers.is_some() { yours } else { None };
            ghost_figure(ui, target, yours, &mut self.camera);
        }
    }

    /// Sets answer `i` of `count`.
    fn set_answer(&mut self, count: usize, i: usize, text: String) {
        self.answers.resize(count.max(i + 1), String::new());
        self.answers[i] = text;
    }

    /// A new exercise: nothing typed, nothing revealed.
    fn fresh(&mut self) {
        self.answers.clear();
        self.hint = false;
        self.solution = false;
        self.verdict = None;
        self.checked = false;
    }
}

fn color32_ok(ui: &Ui) -> Color32 {
    if ui.visuals().dark_mode {
        Color32::from_rgb(120, 210, 130)
    } else {
        Color32::from_rgb(20, 130, 40)
    }
}

/// The target orientation (solid axes x, y, z) and the learner's (faint axes, beside it).
fn ghost_figure(
    ui: &mut Ui,
    target: Quat<f64>,
    yours: Option<Quat<f64>>,
    camera: &mut OrbitCamera,
) {
    let dark = ui.visuals().dark_mode;
    let mut scene = Scene::themed(dark);
    let left = glam::Vec3::new(-1.1, 0.0, 0.0);
    let right = glam::Vec3::new(1.1, 0.0, 0.0);
    let to_glam = |q: Quat<f64>| glam::Mat3::from(q.to_mat3().cast::<f32>());
    scene.axis_triad(left, to_glam(target), 1.0, colors::AXES, ["x", "y", "z"]);
    scene.label(
        left + glam::Vec3::new(0.0, 0.0, -1.15),
        "target",
        colors::VECTOR,
    );
    match yours {
        Some(q) => {
            scene.axis_triad(right, to_glam(q), 1.0, colors::AXES_FAINT, ["x", "y", "z"]);
            let off = q.angle_to(target).to_degrees();
            scene.label(
                right + glam::Vec3::new(0.0, 0.0, -1.15),
                format!("yours ({}° off)", widgets::fmt_fixed(off, 1)),
                colors::VECTOR_RESULT,
            );
        }
        None => scene.label(
            right + glam::Vec3::new(0.0, 0.0, -1.15),
            "yours: none yet",
            colors::VECTOR_RESULT,
        ),
    }
    Figure::new(
        scene,
        "The target orientation (left) and the one your answer gives (right)",
    )
    .max_height(280.0)
    .show(ui, camera);
}

/// The practice overview under the lesson list: per lesson, exercises tried and solved first
/// time. Returns the lesson clicked, if any.
pub fn overview(
    ui: &mut Ui,
    lessons: &[(&'static str, &'static str)],
    progress: &BTreeMap<String, Progress>,
) -> Option<&'static str> {
    let mut clicked = None;
    ui.add_space(6.0);
    ui.label(RichText::new("PRACTICE").weak().small());
    for (id, section) in lessons {
        if kinds(id).is_empty() {
            continue;
        }
        let p = progress.get(*id).cloned().unwrap_or_default();
        let text = format!(
            "{section}  {} tried, {} first time",
            p.attempted(),
            p.first_time()
        );
        if ui
            .add(egui::Label::new(RichText::new(text).small()).sense(egui::Sense::click()))
            .on_hover_text("Open this lesson's practice")
            .clicked()
        {
            clicked = Some(*id);
        }
    }
    clicked
}

// ---------------------------------------------------------------------------------------------
// Helpers for the kinds

/// An angle difference brought into (−180°, 180°].
#[must_use]
pub fn wrap_deg(d: f64) -> f64 {
    let r = (d + 180.0).rem_euclid(360.0) - 180.0;
    if r <= -180.0 {
        r + 360.0
    } else {
        r
    }
}

/// The rotation of three Euler angles in degrees.
#[must_use]
pub fn euler_quat(order: rotmath::EulerOrder, frame: rotmath::Frame, deg: &[f64]) -> Quat<f64> {
    let t = [deg[0], deg[1], deg[2]].map(f64::to_radians);
    rotmath::Euler::new(order, frame, t).to_quat()
}

/// The angle between two rotations, in degrees.
#[must_use]
pub fn off_deg(a: Quat<f64>, b: Quat<f64>) -> f64 {
    a.angle_to(b).to_degrees()
}

/// The figure for an Euler-angle answer: the target, and the intrinsic `order` rotation of the
/// three angles typed (degrees).
#[must_use]
pub fn euler_ghost(order: rotmath::EulerOrder, target: Quat<f64>) -> Ghost {
    Box::new(move |a: &[Answer]| {
        let yours = a
            .first()
            .map(Answer::numbers)
            .filter(|g| g.len() == 3)
            .map(|g| euler_quat(order, rotmath::Frame::Intrinsic, g));
        (target, yours)
    })
}

/// The known mistake of typing radians where degrees are asked: `Some` when the angles `g`,
/// read as radians, give `target` within `tol_deg` (intrinsic `order`).
#[must_use]
pub fn radians_typed(
    order: rotmath::EulerOrder,
    target: Quat<f64>,
    g: &[f64],
    tol_deg: f64,
) -> Option<Verdict> {
    let as_deg: Vec<f64> = g.iter().map(|r| r.to_degrees()).collect();
    (off_deg(
        target,
        euler_quat(order, rotmath::Frame::Intrinsic, &as_deg),
    ) <= tol_deg)
        .then(|| {
            Verdict::wrong(format!(
                "Those are the angles in radians ({}); type degrees.",
                degrees(&as_deg)
            ))
        })
}

/// Angles as the page writes them: `30°, −45°, 0°`.
#[must_use]
pub fn degrees(deg: &[f64]) -> String {
    deg.iter()
        .map(|d| format!("{}°", widgets::fmt(*d)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `a` and `b` agree to `tol` entry by entry.
#[must_use]
pub fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// The indices (1-based, for people) of the entries of `a` that differ from `b` by more than
/// `tol`.
#[must_use]
pub fn wrong_entries(a: &[f64], b: &[f64], tol: f64) -> String {
    let bad: Vec<String> = a
        .iter()
        .zip(b)
        .enumerate()
        .filter(|(_, (x, y))| (*x - *y).abs() > tol)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    match bad.len() {
        0 => "none".to_owned(),
        1 => format!("entry {}", bad[0]),
        _ => format!("entries {}", bad.join(", ")),
    }
}

/// Numbers as the lessons print them, three decimals, joined with ", ".
#[must_use]
pub fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| widgets::fmt_fixed(*v, 3))
        .collect::<Vec<_>>()
        .join(", ")
}
