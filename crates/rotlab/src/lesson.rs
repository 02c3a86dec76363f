//! What a lesson is. As in egui_demo_lib, a lesson struct *is* its state: it derives `Default`
//! (the essay's starting figure), `Serialize` and `Deserialize` with `#[serde(default)]`, and
//! marks what is transient (error messages, caches, a running benchmark) `#[serde(skip)]`.
//! The trait itself is only metadata and `ui`; links and storage get the state from serde, for
//! every lesson at once, through [`AnyLesson`].
//!
//! A figure's camera is part of the state: a link reproduces the view as well as the numbers.

use serde::{de::DeserializeOwned, Serialize};
use serde_json::Value;

use crate::practice::{Kind, Practice};
use crate::widgets::MAX_MAGNITUDE;

/// What the app tells a lesson about the frame it is drawn in, and what the lesson asks back.
#[derive(Clone, Debug, Default)]
pub struct LessonContext {
    /// The lesson's column is narrow (a phone, or a small window beside the sidebar: see
    /// `app::LESSON_NARROW_WIDTH`): stack figures and controls vertically.
    pub narrow: bool,
    /// The lesson's first frame on screen (the app started, or the lesson was just opened):
    /// blocks below the visible part may wait for the next frame ([`crate::widgets::below_the_fold`]).
    pub first_frame: bool,
    /// A request from the lesson to open another lesson (by id), optionally in a given state:
    /// the errata page uses it to open the state that demonstrates a mistake.
    pub open_request: Option<(String, Option<Value>)>,
    /// Practice done, per lesson id (what the app remembers), for pages that show it.
    pub progress: std::collections::BTreeMap<String, crate::practice::Progress>,
    /// The exercise a Practice part showed last, in any lesson: (lesson, kind, number).
    pub last_exercise: Option<(String, usize, u64)>,
    /// A trial of an experiment the lesson finished this frame, for the app to keep with the
    /// lesson's progress.
    pub trial_done: Option<crate::practice::Trial>,
    /// The assignment page opened an item of its set: the student now works through it.
    pub walk: Option<crate::lessons::assignment::Walk>,
}

/// What the lesson list says about a lesson, and the states of it worth seeing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LessonInfo {
    /// Stable id, used in URLs (`#gimbal-lock`) and on the command line (`--lesson gimbal-lock`).
    pub id: &'static str,
    /// The title shown in the lesson list.
    pub title: &'static str,
    /// The essay section it covers, e.g. "§2.4", or "tool" / "notes".
    pub section: &'static str,
    /// States worth seeing besides the start, each different from it (see [`Example`]).
    pub examples: &'static [Example],
}

impl LessonInfo {
    #[must_use]
    pub const fn new(id: &'static str, title: &'static str, section: &'static str) -> Self {
        Self {
            id,
            title,
            section,
            examples: &[],
        }
    }

    /// The same, with `examples`.
    #[must_use]
    pub const fn examples(self, examples: &'static [Example]) -> Self {
        Self { examples, ..self }
    }
}

/// A state of a lesson worth seeing: the tests draw each one and compare it with its reference
/// image (`crates/rotlab/tests/snapshots/<name>.png`), and send it through a link and back.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Example {
    /// The reference image's name, `<lesson id>-<what it shows>`.
    pub name: &'static str,
    /// What differs from the lesson's start, as the JSON of its serialized state (missing keys
    /// take their start values).
    pub changes: &'static str,
}

impl Example {
    #[must_use]
    pub const fn new(name: &'static str, changes: &'static str) -> Self {
        Self { name, changes }
    }
}

/// One chapter of the essay made interactive.
pub trait Lesson {
    /// Its id, title and essay section.
    fn info(&self) -> LessonInfo;
    fn id(&self) -> &'static str {
        self.info().id
    }
    fn title(&self) -> &'static str {
        self.info().title
    }
    fn section(&self) -> &'static str {
        self.info().section
    }
    /// Draws the lesson (text, controls, figures) and handles its input. The app draws the
    /// Practice part below it.
    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut LessonContext);
    /// The lesson's Practice part (its exercise, what is typed, what is revealed) and its
    /// exercise kinds, easiest first; none for the tools and notes.
    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        None
    }
    /// Checks a state that came from outside (a link, storage, a test): serde checks the
    /// types, this checks what serde cannot (a zero axis, `t` outside [0, 1]).
    fn validate(&self) -> Result<(), String> {
        Ok(())
    }
}

/// A lesson together with its serde state, as the app holds it. Implemented for every
/// [`Lesson`] that is `Default + Serialize + DeserializeOwned`: nothing to write per lesson.
pub trait AnyLesson: Lesson {
    /// The lesson's state as JSON, for URLs and persistence.
    fn state(&self) -> Value;
    /// Restores a state produced by [`AnyLesson::state`] (missing keys take their defaults);
    /// on error the lesson is unchanged.
    fn set_state(&mut self, state: Value) -> Result<(), String>;
    /// Back to the essay's starting figure.
    fn reset(&mut self);
    /// The state [`AnyLesson::reset`] returns to, as JSON.
    fn start_state(&self) -> Value;
    /// The lesson's exercise kinds ([`Lesson::practice`]), easiest first.
    fn kinds(&self) -> &'static [Kind];
}

impl<T: Lesson + Default + Serialize + DeserializeOwned> AnyLesson for T {
    fn state(&self) -> Value {
        // Through text, not `to_value`: an `f32` then reads as its shortest form (0.41887903,
        // not 0.41887903213500977), which keeps links short and reads back to the same `f32`.
        serde_json::to_string(self)
            .ok()
            .and_then(|text| serde_json::from_str(&text).ok())
            .unwrap_or(Value::Null)
    }

    fn set_state(&mut self, state: Value) -> Result<(), String> {
        within_field_bounds(&state)?;
        let lesson: T = serde_json::from_value(state).map_err(|e| e.to_string())?;
        lesson.validate()?;
        *self = lesson;
        Ok(())
    }

    fn reset(&mut self) {
        *self = T::default();
    }

    fn start_state(&self) -> Value {
        T::default().state()
    }

    fn kinds(&self) -> &'static [Kind] {
        T::default().practice().map_or(&[], |(_, kinds)| kinds)
    }
}

/// Every number in a state from outside is within ±[`MAX_MAGNITUDE`], the bound of the number
/// fields: a link cannot hold what no field can be set to (a coordinate of 1e308 showed
/// det M = −∞), nor a number that turns into ∞ as an `f32` (a camera distance of 1e39), which
/// serializes as `null` and no longer reads back. Both found by tests/app/random_input.
fn within_field_bounds(v: &Value) -> Result<(), String> {
    match v {
        Value::Number(n) => match n.as_f64() {
            Some(x) if x.abs() <= MAX_MAGNITUDE => Ok(()),
            _ => Err(format!(
                "the number {n} is out of range (at most ±{MAX_MAGNITUDE:e})"
            )),
        },
        Value::Array(items) => items.iter().try_for_each(within_field_bounds),
        Value::Object(map) => map.values().try_for_each(within_field_bounds),
        _ => Ok(()),
    }
}
