//! The app: every lesson and its state, links, what is remembered, and practice progress.
//! The shell drawn around the lessons (the lesson list, keys, themes, About) is `shell.rs`.

mod shell;

pub use shell::{adapter_name, backend_name};

use crate::lesson::AnyLesson;
use crate::lessons;
use crate::link;
use crate::practice::{self, Progress};
use egui::Ui;
use serde::{de::DeserializeOwned, Deserialize, Deserializer, Serialize};
use serde_json::{Map, Value};
use std::cell::OnceCell;
use std::collections::BTreeMap;

/// Below this width (points) the layout switches to the phone layout.
pub const NARROW_WIDTH: f32 = 760.0;

/// Below this width (points) of the lesson's own column, beside the sidebar or not, lessons
/// stack their figures and controls: two columns of less than about 400 points each leave
/// matrices and tables no room (a 760-point window leaves the lesson about 510).
pub const LESSON_NARROW_WIDTH: f32 = 820.0;

/// The key the app's remembered state is stored under (eframe's storage: the browser's local
/// storage, or a file natively).
pub const STORAGE_KEY: &str = "rotlab";

/// How the app starts.
#[derive(Clone, Debug, Default)]
pub struct StartOptions {
    /// What to open: a lesson id, a URL fragment or a whole link (`gimbal-lock`,
    /// `#gimbal-lock?v=1&order=XYZ`, `https://…/#slerp?v=1&t=0.3`; see [`crate::link`]). It wins
    /// over what is stored.
    pub link: Option<String>,
    /// The theme when none was chosen and stored (the system's preference, where known).
    pub dark: bool,
    /// What [`RotlabApp::stored`] returned in an earlier run, if anything.
    pub stored: Option<String>,
    /// Where the app is served (`https://host/path/`): "Copy link" puts this before the
    /// fragment. Natively there is none, and the link is the fragment for `rotlab --open`.
    pub link_base: Option<String>,
    /// The system asks for less motion (`prefers-reduced-motion` in a browser): egui's own
    /// animations (a section opening, a scroll to the focus) happen at once.
    pub reduced_motion: bool,
}

/// The GPU the figures are drawn with, as shown in the about box.
#[derive(Clone, Debug)]
pub struct GpuInfo {
    pub backend: String,
    pub adapter: String,
}

/// What the app remembers between runs (eframe's storage, as JSON: eframe's own `set_value`
/// writes RON, which the web build leaves out for its size). A part that no longer reads (a
/// lesson's state after an update, progress of another form) is dropped alone, not the rest.
#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
struct Stored {
    /// The form: 1. Anything else is not read.
    v: u32,
    /// The lesson shown.
    #[serde(deserialize_with = "or_default")]
    lesson: String,
    /// The state of every lesson that is not at its start, by id.
    #[serde(deserialize_with = "or_default")]
    lessons: Map<String, Value>,
    /// Practice done, by lesson id.
    #[serde(
        deserialize_with = "or_default",
        skip_serializing_if = "BTreeMap::is_empty"
    )]
    practice: BTreeMap<String, Progress>,
    /// The theme, when the learner chose one.
    #[serde(
        deserialize_with = "or_default",
        skip_serializing_if = "Option::is_none"
    )]
    dark: Option<bool>,
}

/// A stored part as its type reads it, or its default when it does not.
fn or_default<'de, D: Deserializer<'de>, T: DeserializeOwned + Default>(
    d: D,
) -> Result<T, D::Error> {
    let value = Value::deserialize(d)?;
    Ok(serde_json::from_value(value).unwrap_or_default())
}

pub struct RotlabApp {
    /// Every lesson, in the order of [`lessons::LESSONS`].
    lessons: Vec<Box<dyn AnyLesson>>,
    /// Each lesson's starting state, in the same order, worked out when first needed (see
    /// [`Self::start`]): links and storage name only what differs from it.
    starts: Vec<OnceCell<Value>>,
    /// Index of the current lesson in [`lessons::LESSONS`].
    current: usize,
    dark: bool,
    /// The theme the system prefers (where the learner has not chosen one).
    system_dark: bool,
    reduced_motion: bool,
    /// The assignment a student is working through, if any (not remembered between runs).
    walk: Option<crate::lessons::assignment::Walk>,
    /// The learner pressed the theme button: the theme is remembered.
    theme_chosen: bool,
    theme_applied: Option<bool>,
    link_base: Option<String>,
    /// When "Copy link" was last pressed (egui's time, seconds), to say "copied" for a moment.
    copied_at: Option<f64>,
    /// Practice done, per lesson id (remembered with the rest).
    progress: BTreeMap<String, Progress>,
    /// Each lesson with exercises, for the practice overview and Review.
    practised: Vec<practice::Practised>,
    /// The exercise the Practice part showed on the last frame (see [`crate::practice::Shown`]).
    exercise: Option<String>,
    /// The last exercise any Practice part showed: (lesson, kind, number), for the
    /// assignment page's "Add".
    last_exercise: Option<(String, usize, u64)>,
    notice: Option<String>,
    gpu: Option<GpuInfo>,
    show_about: bool,
    /// How much taller the window must be to show the whole lesson without scrolling
    /// (points; 0 when it fits), measured on the last frame.
    overflow: f32,
    /// The lesson being drawn, and the frame it was first drawn in (`None` before the first
    /// frame), to tell a lesson's first frame on screen: see
    /// [`crate::lesson::LessonContext::first_frame`].
    /// By frame, not by call: egui may run a frame's ui twice (a widget that sizes itself in
    /// a discarded pass; rotlab has none now, tests/app/layout.rs checks).
    drawn: Option<(usize, u64)>,
}

impl RotlabApp {
    /// Builds the app; installs the 3D renderer into egui_wgpu's resources when there is a
    /// render state (there is none when no GPU could be started: figures then explain that).
    #[must_use]
    pub fn new(render_state: Option<&egui_wgpu::RenderState>, options: StartOptions) -> Self {
        let gpu = render_state.map(|rs| {
            rotrender::install(rs);
            let info = rs.adapter.get_info();
            GpuInfo {
                backend: format!("{:?}", info.backend),
                adapter: info.name,
            }
        });
        let mut lessons = lessons::all();
        let starts = lessons.iter().map(|_| OnceCell::new()).collect();
        // From the lessons just made: AnyLesson::kinds would make each one again.
        let practised = lessons
            .iter_mut()
            .filter_map(|l| {
                let (id, section) = (l.id(), l.section());
                l.practice().map(|(_, kinds)| practice::Practised {
                    id,
                    section,
                    kinds: kinds.len(),
                })
            })
            .collect();
        let mut app = Self {
            lessons,
            starts,
            current: 0,
            dark: options.dark,
            system_dark: options.dark,
            reduced_motion: options.reduced_motion,
            walk: None,
            theme_chosen: false,
            theme_applied: None,
            link_base: options.link_base,
            copied_at: None,
            progress: BTreeMap::new(),
            practised,
            exercise: None,
            last_exercise: None,
            notice: None,
            gpu,
            show_about: false,
            overflow: 0.0,
            drawn: None,
        };
        if let Some(stored) = &options.stored {
            app.restore(stored);
        }
        if let Some(link) = options.link {
            app.open_fragment(link::fragment_of(&link));
        }
        app
    }

    /// For eframe: takes the render state from the creation context, reads what eframe's
    /// storage remembers (unless `options` already says), and installs the fonts and the style.
    #[must_use]
    pub fn from_creation_context(
        cc: &eframe::CreationContext<'_>,
        mut options: StartOptions,
    ) -> Self {
        crate::fonts::install(&cc.egui_ctx);
        if options.stored.is_none() {
            options.stored = cc.storage.and_then(|s| s.get_string(STORAGE_KEY));
        }
        let mut app = Self::new(cc.wgpu_render_state.as_ref(), options);
        app.apply_style(&cc.egui_ctx);
        app
    }

    /// Every lesson id, in order.
    #[must_use]
    pub fn lesson_ids() -> Vec<&'static str> {
        lessons::all().iter().map(|l| l.id()).collect()
    }

    /// Lesson `index`'s state at its start. Worked out on first use rather than when the app
    /// is made: serializing all ten was a few milliseconds of the web app's start, where a
    /// link or the address needs only the lesson shown.
    fn start(&self, index: usize) -> &Value {
        self.starts[index].get_or_init(|| self.lessons[index].start_state())
    }

    #[must_use]
    pub fn current_lesson(&self) -> &dyn AnyLesson {
        self.lessons[self.current].as_ref()
    }

    pub fn current_lesson_mut(&mut self) -> &mut dyn AnyLesson {
        self.lessons[self.current].as_mut()
    }

    /// The exercise the current lesson's Practice part showed on the last frame, as
    /// `"<lesson> <kind> <number>: <its parameters>"`.
    #[must_use]
    pub fn exercise(&self) -> Option<&str> {
        self.exercise.as_deref()
    }

    /// How many points taller the window would have to be for the current lesson to fit without
    /// scrolling, as measured on the last frame (the image tests and `rotlab render` use it to
    /// show a whole lesson).
    #[must_use]
    pub fn overflow(&self) -> f32 {
        self.overflow
    }

    #[must_use]
    pub fn gpu(&self) -> Option<&GpuInfo> {
        self.gpu.as_ref()
    }

    #[must_use]
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    pub fn set_dark(&mut self, dark: bool) {
        self.dark = dark;
    }

    /// Opens a lesson by id. Unknown ids change nothing and return an error.
    pub fn select(&mut self, id: &str) -> Result<(), String> {
        let index = self
            .lessons
            .iter()
            .position(|l| l.id() == id)
            .ok_or_else(|| format!("there is no lesson called {}", link::quote(id)))?;
        self.current = index;
        Ok(())
    }

    /// Opens what a link names (see [`crate::link`]): the lesson, in the state the link gives
    /// (what it does not name is the lesson's start). A link that names no lesson opens the
    /// first one; a part that cannot be read is left out. Either way a one-line notice says
    /// what was not followed; this never fails.
    pub fn open_fragment(&mut self, fragment: &str) {
        let parts = link::split(fragment);
        if parts.id.is_empty() && parts.state.is_none() {
            return;
        }
        self.notice = None;
        if let Err(e) = self.select(parts.id) {
            self.current = 0;
            self.notice = Some(format!(
                "The link named no lesson ({e}), so here is the first one."
            ));
            return;
        }
        let Some(state) = parts.state else {
            return;
        };
        let start = self.start(self.current).clone();
        let problems = link::apply(self.current_lesson_mut(), state, &start);
        if let Some(first) = problems.first() {
            let more = match problems.len() {
                1 => String::new(),
                n => format!(" (and {} more)", n - 1),
            };
            self.notice = Some(format!(
                "Part of the link was not followed: {first}{more}. The rest is shown."
            ));
        }
    }

    /// The URL fragment for the current lesson and its state (see [`crate::link`]).
    #[must_use]
    pub fn fragment(&self) -> String {
        let lesson = self.current_lesson();
        link::encode(lesson.id(), &lesson.state(), self.start(self.current))
    }

    /// The link "Copy link" copies: the page's address and the fragment on the web; natively
    /// the fragment, which `rotlab --open` takes.
    #[must_use]
    pub fn share_link(&self) -> String {
        format!(
            "{}{}",
            self.link_base.as_deref().unwrap_or_default(),
            self.fragment()
        )
    }

    /// What to remember between runs, as JSON: the lesson shown, the theme if the learner chose
    /// one, and the state of every lesson that is not at its start.
    #[must_use]
    pub fn stored(&self) -> String {
        let mut lessons = Map::new();
        for (index, lesson) in self.lessons.iter().enumerate() {
            let state = lesson.state();
            if &state != self.start(index) {
                lessons.insert(lesson.id().to_owned(), state);
            }
        }
        let stored = Stored {
            v: 1,
            lesson: self.current_lesson().id().to_owned(),
            lessons,
            practice: self.progress.clone(),
            dark: self.theme_chosen.then_some(self.dark),
        };
        serde_json::to_string(&stored).unwrap_or_default()
    }

    /// Restores what [`RotlabApp::stored`] wrote. Whatever no longer reads (a lesson's state
    /// after an update, a lesson that is gone, storage that is not JSON) is dropped quietly,
    /// for that part alone: the learner sees that lesson at its start.
    pub fn restore(&mut self, stored: &str) {
        let Ok(stored) = serde_json::from_str::<Stored>(stored) else {
            return;
        };
        if stored.v != 1 {
            return;
        }
        for lesson in &mut self.lessons {
            if let Some(state) = stored.lessons.get(lesson.id()) {
                if lesson.set_state(state.clone()).is_err() {
                    lesson.reset();
                }
            }
        }
        let _ = self.select(&stored.lesson);
        if let Some(dark) = stored.dark {
            self.dark = dark;
            self.theme_chosen = true;
        }
        self.progress = stored.practice;
    }

    /// Practice done, per lesson id.
    #[must_use]
    pub fn progress(&self) -> &BTreeMap<String, Progress> {
        &self.progress
    }

    /// Review: opens a new exercise of the kind [`practice::review`] serves, in its lesson.
    pub fn review(&mut self) {
        let lessons: Vec<_> = self.practised.iter().map(|p| (p.id, p.kinds)).collect();
        let Some((id, kind)) = practice::review(&lessons, &self.progress) else {
            return;
        };
        if self.select(id).is_err() {
            return;
        }
        let progress = self.progress.get(id).cloned().unwrap_or_default();
        if let Some((part, kinds)) = self.lessons[self.current].practice() {
            part.go_to(id, kinds, kind, &progress);
        }
    }

    /// "Start over": every lesson back at its start, the first lesson, the system's theme, and
    /// nothing remembered (the next save stores exactly that).
    pub fn start_over(&mut self) {
        for lesson in &mut self.lessons {
            lesson.reset();
        }
        self.current = 0;
        self.dark = self.system_dark;
        self.theme_chosen = false;
        self.notice = None;
        self.progress.clear();
    }
}

impl eframe::App for RotlabApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(STORAGE_KEY, self.stored());
    }

    /// Window positions and widget memory are not worth remembering; the lessons' state is.
    fn persist_egui_memory(&self) -> bool {
        false
    }

    /// eframe saves on closing (and the browser's `beforeunload`), and this often besides, so a
    /// crash or a killed tab loses little.
    fn auto_save_interval(&self) -> std::time::Duration {
        std::time::Duration::from_secs(5)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_fragment_opens_the_first_lesson_with_a_notice() {
        let mut app = RotlabApp::new(None, StartOptions::default());
        app.open_fragment("#no-such-lesson");
        assert_eq!(app.current, 0);
        assert!(app.notice().unwrap().contains("no-such-lesson"));
    }

    #[test]
    fn fragments_name_every_lesson() {
        for id in RotlabApp::lesson_ids() {
            let mut app = RotlabApp::new(None, StartOptions::default());
            app.open_fragment(&format!("#{id}"));
            assert_eq!(app.current_lesson().id(), id);
            assert!(app.notice().is_none());
            assert_eq!(app.fragment(), format!("#{id}"));
        }
    }
}
