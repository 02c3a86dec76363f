//! The Practice part below each essay lesson, and the practice overview under the lesson list.

use std::collections::BTreeMap;

use egui::{Color32, RichText, Ui};
use rotmath::Quat;
use rotrender::{colors, OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

use super::{
    read_answers, tips, Attempt, Given, Input, Kind, Mastery, Progress, Verdict, MASTERED_AFTER,
};
use crate::widgets::{self, Figure};

/// What the Practice part did in one frame.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Shown {
    /// The exercise shown, as `"<lesson> <kind> <number>: <summary>"` (the web page publishes
    /// it for the browser tests); `None` when the part waited for the next frame.
    pub exercise: Option<String>,
    /// The exercise's first check, when this frame made it.
    pub attempt: Option<Attempt>,
}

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
    /// Whether the hint and the solution are open. Not part of links or storage either: a
    /// link copied with the solution open must not hand the solution to a class.
    #[serde(skip)]
    pub hint: bool,
    #[serde(skip)]
    pub solution: bool,
    pub camera: OrbitCamera,
    /// The verdict of the last check, for these answers.
    #[serde(skip)]
    pub verdict: Option<Verdict>,
    /// This exercise was checked at least once since it was shown.
    #[serde(skip)]
    checked: bool,
    /// The hint or the solution was open at some time since this exercise was shown: a right
    /// first check then is not right the first time.
    #[serde(skip)]
    revealed: bool,
    /// Where the last worksheet was saved, or why it was not (or, in the browser, why it could
    /// not be printed).
    #[serde(skip)]
    worksheet_saved: Option<String>,
}

impl Practice {
    /// Shows the lesson's Practice part: the kinds, the exercise, the inputs, Check, Hint and
    /// Show solution, and the figure where the exercise has one. It ends every lesson, so on a
    /// lesson's first frame it is usually below the visible part and waits a frame
    /// ([`widgets::below_the_fold`]).
    pub fn show(
        &mut self,
        ui: &mut Ui,
        first_frame: bool,
        lesson: &'static str,
        kinds: &[Kind],
        progress: Option<&Progress>,
    ) -> Shown {
        let mut shown = Shown::default();
        if kinds.is_empty() {
            return shown;
        }
        widgets::below_the_fold(ui, first_frame, "practice", |ui| {
            shown = self.draw(ui, lesson, kinds, progress);
        });
        shown
    }

    /// Goes to a new exercise of kind `kind` for Review: the first after the last one checked
    /// that `progress` has no check of (the first exercise for a kind not started).
    pub fn go_to(&mut self, lesson: &str, kinds: &[Kind], kind: usize, progress: &Progress) {
        let Some(k) = kinds.get(kind) else { return };
        let mut number = progress.kinds.get(&kind).map_or(0, |p| p.last);
        for _ in 0..64 {
            if !progress.was_tried(kind, number) {
                break;
            }
            number = k.next_after(lesson, kind, number);
        }
        self.kind = kind;
        self.number = number;
        self.fresh();
    }

    fn draw(
        &mut self,
        ui: &mut Ui,
        lesson: &'static str,
        kinds: &[Kind],
        progress: Option<&Progress>,
    ) -> Shown {
        self.kind = self.kind.min(kinds.len() - 1);
        ui.add_space(16.0);
        ui.separator();
        crate::widgets::heading(ui, RichText::new("Practice").strong().size(20.0), 2);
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
                .button("Next exercise")
                .on_hover_text("Another exercise of this kind")
                .clicked()
            {
                self.number = kinds[self.kind].next_after(lesson, self.kind, self.number);
                self.fresh();
            }
            ui.label(
                RichText::new("(Copy link gives this exercise to a whole class.)")
                    .weak()
                    .small(),
            );
            #[cfg(not(target_arch = "wasm32"))]
            if ui
                .button("Worksheet (PDF)")
                .on_hover_text(
                    "Save a printable sheet of this lesson's exercises, with an answer key",
                )
                .clicked()
            {
                let folder = crate::worksheet::default_folder();
                self.worksheet_saved = Some(match crate::worksheet::save(lesson, &folder) {
                    Ok(path) => format!(
                        "Saved {} (the same as: rotlab worksheet --lesson {lesson} --out FILE.pdf).",
                        path.display()
                    ),
                    Err(why) => format!("The worksheet could not be saved: {why}."),
                });
            }
            #[cfg(target_arch = "wasm32")]
            if ui
                .button("Worksheet (print)")
                .on_hover_text(
                    "Print this lesson's exercises with an answer key, or save them as a PDF",
                )
                .clicked()
            {
                self.worksheet_saved = crate::worksheet::print(lesson)
                    .err()
                    .map(|why| format!("The worksheet could not be printed: {why}."));
            }
        });
        if let Some(saved) = &self.worksheet_saved {
            widgets::note(ui, saved);
        }
        let mastery = progress.map_or(Mastery::NotStarted, |p| p.mastery(self.kind));
        ui.label(RichText::new(mastery_text(mastery)).weak());
        let exercise = kinds[self.kind].exercise(lesson, self.kind, self.number);
        let mut shown = Shown {
            exercise: Some(format!(
                "{lesson} {} {}: {}",
                self.kind, self.number, exercise.summary
            )),
            attempt: None,
        };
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
                                    .char_limit(200) // an answer is a few numbers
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
                // Tips not moved yet are no answer: a Check then is not a first try.
                let untouched = exercise.inputs.iter().enumerate().any(|(i, input)| {
                    matches!(input, Input::Tips { .. }) && typed(&self.answers, i).is_empty()
                });
                let read = read_answers(&exercise.inputs, &self.answers);
                let counts = read.is_ok() && !untouched;
                let verdict = match read {
                    _ if untouched => Verdict::wrong(
                        "Drag the tips (or move them with the arrow keys) to your answer first.",
                    ),
                    Ok(answers) => (exercise.check)(&answers),
                    Err(why) => Verdict::wrong(format!("Cannot read the answer: {why}.")),
                };
                if counts && !self.checked {
                    self.checked = true;
                    shown.attempt = Some(Attempt {
                        lesson,
                        kind: self.kind,
                        number: self.number,
                        right: verdict.correct && !self.revealed,
                    });
                }
                self.verdict = Some(verdict);
            }
            ui.toggle_value(&mut self.hint, "Hint");
            ui.toggle_value(&mut self.solution, "Show solution");
        });
        self.revealed |= self.hint || self.solution;
        // Said where the learner is (on Check), as a status message: a live region.
        let verdict = self.verdict.as_ref().map(|v| {
            let (mark, color) = if v.correct {
                ("Right.", color32_ok(ui))
            } else {
                ("Not yet.", ui.visuals().error_fg_color)
            };
            RichText::new(format!("{mark} {}", v.message)).color(color)
        });
        widgets::live_label(ui, ui.scope_id().with("verdict"), verdict);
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
            // Yours shows once checked, for the answers checked: while typing, a figure that
            // says how far off the answer is would do the checking before Check.
            let checked = self.verdict.as_ref().map(|v| v.correct);
            ghost_figure(ui, target, yours, checked, &mut self.camera);
        }
        shown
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
        self.revealed = false;
    }
}

fn color32_ok(ui: &Ui) -> Color32 {
    if ui.visuals().dark_mode {
        Color32::from_rgb(120, 210, 130)
    } else {
        Color32::from_rgb(20, 130, 40)
    }
}

/// The target orientation (solid axes x, y, z) and, once Check has judged them (`checked`: the
/// verdict's rightness), the learner's answers' (faint axes, beside it).
fn ghost_figure(
    ui: &mut Ui,
    target: Quat<f64>,
    yours: Option<Quat<f64>>,
    checked: Option<bool>,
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
    let status = match (checked, yours) {
        (None, _) => "yours: shown after Check".to_owned(),
        (Some(_), None) => "yours: none".to_owned(),
        (Some(correct), Some(q)) => {
            scene.axis_triad(right, to_glam(q), 1.0, colors::AXES_FAINT, ["x", "y", "z"]);
            let off = q.angle_to(target).to_degrees();
            // The figure turns by the answer made unit; a refused 2q still turns as q does.
            if !correct && off < 0.5 {
                "yours: the target's turn, yet not right (see why above)".to_owned()
            } else {
                format!("yours ({}° off)", widgets::fmt_fixed(off, 1))
            }
        }
    };
    scene.label(
        right + glam::Vec3::new(0.0, 0.0, -1.15),
        status.clone(),
        colors::VECTOR_RESULT,
    );
    Figure::new(
        scene,
        "The target orientation (left) and the one your answer gives (right)",
    )
    .describe(format!("Target on the left; {status}"))
    .max_height(280.0)
    .show(ui, camera);
}

/// A lesson with exercises, as the practice overview and Review list it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Practised {
    pub id: &'static str,
    /// Its essay section, e.g. "§2.1".
    pub section: &'static str,
    /// How many kinds of exercise it has.
    pub kinds: usize,
}

/// What the learner picked in the practice overview.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Picked {
    /// A lesson's line: open its practice.
    Lesson(&'static str),
    /// Review: the exercise [`super::review`] serves.
    Review,
}

/// The practice overview under the lesson list: Review, then for each lesson with exercises
/// the exercises tried, those solved first time and the kinds mastered.
pub fn overview(
    ui: &mut Ui,
    lessons: &[Practised],
    progress: &BTreeMap<String, Progress>,
) -> Option<Picked> {
    let mut picked = None;
    ui.add_space(6.0);
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("PRACTICE").weak().small());
        if ui
            .button("Review")
            .on_hover_text(
                "A new exercise of the kind most due: kinds answered right come back after \
                 longer and longer gaps, a mistake brings one back next",
            )
            .clicked()
        {
            picked = Some(Picked::Review);
        }
    });
    for lesson in lessons {
        let p = progress.get(lesson.id).cloned().unwrap_or_default();
        let text = format!(
            "{}  {} tried, {} first time, {} of {} mastered",
            lesson.section,
            p.attempted(),
            p.first_time(),
            p.mastered(lesson.kinds),
            lesson.kinds
        );
        // A row 24 points high: a pointer target of WCAG's size (2.5.8), not a line of text.
        let row = egui::Button::new(RichText::new(text).small())
            .frame(false)
            .min_size(egui::vec2(0.0, 24.0));
        if ui
            .add(row)
            .on_hover_text("Open this lesson's practice")
            .clicked()
        {
            picked = Some(Picked::Lesson(lesson.id));
        }
    }
    picked
}

/// What the Practice part says of the kind shown: mastered, practising or not started.
fn mastery_text(mastery: Mastery) -> String {
    match mastery {
        Mastery::NotStarted => format!(
            "Not started. {MASTERED_AFTER} right in a row at the first check, without Hint or \
             Show solution, master a kind."
        ),
        Mastery::Practising(streak) => format!(
            "Practising: {streak} right in a row of the {MASTERED_AFTER} that master this kind."
        ),
        Mastery::Mastered => format!(
            "Mastered: the last {MASTERED_AFTER} right at the first check. Review brings it \
             back now and then."
        ),
    }
}
