//! The app shell: the essay's chapters as a list (sidebar on wide screens, a menu on
//! narrow ones), keyboard navigation, light and dark themes, an about box.

use crate::lesson::{AnyLesson, LessonContext};
use crate::lessons::{self, LESSONS};
use crate::link;
use crate::practice::{self, Progress};
use egui::{RichText, Ui};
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
    /// Every lesson, in the order of [`LESSONS`].
    lessons: Vec<Box<dyn AnyLesson>>,
    /// Each lesson's starting state, in the same order, worked out when first needed (see
    /// [`Self::start`]): links and storage name only what differs from it.
    starts: Vec<OnceCell<Value>>,
    /// Index of the current lesson in [`LESSONS`].
    current: usize,
    dark: bool,
    /// The theme the system prefers (where the learner has not chosen one).
    system_dark: bool,
    /// The learner pressed the theme button: the theme is remembered.
    theme_chosen: bool,
    theme_applied: Option<bool>,
    link_base: Option<String>,
    /// When "Copy link" was last pressed (egui's time, seconds), to say "copied" for a moment.
    copied_at: Option<f64>,
    /// Practice done, per lesson id (remembered with the rest).
    progress: BTreeMap<String, Progress>,
    /// The exercise the Practice part showed on the last frame (see [`practice::Shown`]).
    exercise: Option<String>,
    notice: Option<String>,
    gpu: Option<GpuInfo>,
    show_about: bool,
    /// How much taller the window must be to show the whole lesson without scrolling
    /// (points; 0 when it fits), measured on the last frame.
    overflow: f32,
    /// The lesson being drawn, and the frame it was first drawn in (`None` before the first
    /// frame), to tell a lesson's first frame on screen: see [`LessonContext::first_frame`].
    /// By frame, not by call: egui may run a frame's ui twice (a widget that sizes itself in
    /// a discarded pass; rotlab has none now, tests/layout.rs checks).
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
        let lessons = lessons::all();
        let starts = lessons.iter().map(|_| OnceCell::new()).collect();
        let mut app = Self {
            lessons,
            starts,
            current: 0,
            dark: options.dark,
            system_dark: options.dark,
            theme_chosen: false,
            theme_applied: None,
            link_base: options.link_base,
            copied_at: None,
            progress: BTreeMap::new(),
            exercise: None,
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
            .ok_or_else(|| format!("there is no lesson called '{id}'"))?;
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

    fn step(&mut self, delta: isize) {
        let n = self.lessons.len() as isize;
        self.current = (self.current as isize + delta).rem_euclid(n) as usize;
    }

    /// Sets the theme (light or dark, as the app's state says) and rotlab's type sizes on `ctx`.
    /// [`Self::show`] does it when they change; a host calls it before the first frame too,
    /// because egui draws a pass's glyphs with the text options of the style it had when the
    /// pass began: a first frame that applied the light theme itself would draw its text with
    /// the dark theme's glyph coverage.
    pub fn apply_style(&mut self, ctx: &egui::Context) {
        ctx.set_theme(if self.dark {
            egui::Theme::Dark
        } else {
            egui::Theme::Light
        });
        ctx.all_styles_mut(|s| {
            s.text_styles
                .insert(egui::TextStyle::Body, egui::FontId::proportional(15.0));
            s.text_styles
                .insert(egui::TextStyle::Button, egui::FontId::proportional(15.0));
            s.text_styles
                .insert(egui::TextStyle::Monospace, egui::FontId::monospace(14.0));
            s.text_styles
                .insert(egui::TextStyle::Heading, egui::FontId::proportional(24.0));
        });
        self.theme_applied = Some(self.dark);
    }

    /// The whole frame.
    pub fn show(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        if self.theme_applied != Some(self.dark) {
            self.apply_style(&ctx);
            // A Ui copies the style when it is made, so without this the frame that applies
            // the style would still be drawn, and its text laid out, in the style before.
            ui.set_style(ctx.global_style());
        }
        crate::widgets::set_gpu_available(&ctx, self.gpu.is_some());
        self.handle_keys(&ctx);

        let narrow = ui.available_width() < NARROW_WIDTH;
        egui::Panel::top("rotlab-top").show(ui, |ui| self.top_bar(ui, narrow));
        if !narrow {
            egui::Panel::left("rotlab-lessons")
                .resizable(false)
                .exact_size(230.0)
                .show(ui, |ui| self.lesson_list(ui));
        }
        egui::CentralPanel::default().show(ui, |ui| {
            if let Some(notice) = self.notice.clone() {
                ui.horizontal_wrapped(|ui| {
                    ui.label(RichText::new(notice).color(ui.visuals().warn_fg_color));
                    if ui.button("Dismiss").clicked() {
                        self.notice = None;
                    }
                });
                ui.separator();
            }
            let frame = ui.ctx().cumulative_frame_nr();
            if self.drawn.is_none_or(|(lesson, _)| lesson != self.current) {
                self.drawn = Some((self.current, frame));
            }
            let mut cx = LessonContext {
                narrow: narrow || ui.available_width() < LESSON_NARROW_WIDTH,
                first_frame: self.drawn == Some((self.current, frame)),
                open_request: None,
            };
            let mut copy_link = false;
            let copied = self
                .copied_at
                .is_some_and(|t| ui.input(|i| i.time) - t < 2.0);
            let scrolled = egui::ScrollArea::vertical()
                .auto_shrink([false, false])
                .show(ui, |ui| {
                    let lesson = self.lessons[self.current].as_mut();
                    ui.horizontal_wrapped(|ui| {
                        ui.heading(lesson.title());
                        let section = lesson.section();
                        let where_ = if section.starts_with('§') {
                            format!("essay {section}")
                        } else {
                            section.to_owned()
                        };
                        ui.label(RichText::new(where_).weak());
                        if ui
                            .small_button("Reset")
                            .on_hover_text("Back to the essay's starting figure")
                            .clicked()
                        {
                            lesson.reset();
                        }
                        copy_link = ui
                            .small_button("Copy link")
                            .on_hover_text("Copy a link to this lesson as it is now")
                            .clicked();
                        if copied {
                            ui.label(RichText::new("Link copied").weak());
                        }
                    });
                    ui.add_space(6.0);
                    lesson.ui(ui, &mut cx);
                    let (id, kinds) = (lesson.id(), lesson.kinds());
                    let shown = lesson
                        .practice_mut()
                        .map(|p| p.show(ui, cx.first_frame, id, kinds))
                        .unwrap_or_default();
                    ui.add_space(24.0);
                    shown
                });
            self.overflow = (scrolled.content_size.y - scrolled.inner_rect.height()).max(0.0);
            if copy_link {
                ui.ctx().copy_text(self.share_link());
                self.copied_at = Some(ui.input(|i| i.time));
                ui.ctx()
                    .request_repaint_after(std::time::Duration::from_secs_f64(2.1));
            }
            let shown = scrolled.inner;
            if shown.exercise.is_some() || self.current_lesson().kinds().is_empty() {
                self.exercise = shown.exercise;
            }
            if let Some(attempt) = shown.attempt {
                self.progress
                    .entry(attempt.lesson.to_owned())
                    .or_default()
                    .tried
                    .entry(format!("{}-{}", attempt.kind, attempt.number))
                    .or_insert(attempt.right);
            }
            if let Some((id, state)) = cx.open_request.take() {
                if self.select(&id).is_ok() {
                    if let Some(state) = state {
                        let _ = self.current_lesson_mut().set_state(state);
                    }
                }
            }
        });
        self.about_dialog(&ctx);
    }

    fn handle_keys(&mut self, ctx: &egui::Context) {
        if self.show_about {
            return; // a modal box has the keys: the lesson behind it waits
        }
        let typing = ctx.memory(|m| m.focused().is_some());
        let (prev, next) = ctx.input(|i| {
            let page_up = i.key_pressed(egui::Key::PageUp);
            let page_down = i.key_pressed(egui::Key::PageDown);
            let left = !typing && i.key_pressed(egui::Key::ArrowLeft);
            let right = !typing && i.key_pressed(egui::Key::ArrowRight);
            (page_up || left, page_down || right)
        });
        if prev {
            self.step(-1);
        }
        if next {
            self.step(1);
        }
    }

    fn top_bar(&mut self, ui: &mut Ui, narrow: bool) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("rotlab").strong().size(18.0));
            if !narrow {
                ui.label(RichText::new("3D rotation, from the essay to the screen").weak());
            }
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                if ui.button("About").clicked() {
                    self.show_about = !self.show_about;
                }
                let theme = if self.dark {
                    "Light theme"
                } else {
                    "Dark theme"
                };
                if ui.button(theme).clicked() {
                    self.dark = !self.dark;
                    self.theme_chosen = true;
                }
                if !narrow {
                    self.prev_next(ui);
                }
            });
        });
        if narrow {
            // Phones: the lesson list is a menu on its own row, with previous / next beside it.
            ui.horizontal(|ui| {
                // The lesson's title is the page heading just below; the menu only says what it is.
                let section = self.current_lesson().section();
                ui.menu_button(format!("Lessons ({section})"), |ui| self.lesson_list(ui));
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    self.prev_next(ui)
                });
            });
        }
    }

    /// Buttons for the next and previous lesson (laid out right to left).
    fn prev_next(&mut self, ui: &mut Ui) {
        if ui
            .button("Next ›")
            .on_hover_text("Next lesson (→ or Page Down)")
            .clicked()
        {
            self.step(1);
        }
        if ui
            .button("‹ Prev")
            .on_hover_text("Previous lesson (← or Page Up)")
            .clicked()
        {
            self.step(-1);
        }
    }

    fn lesson_list(&mut self, ui: &mut Ui) {
        let mut heading = "";
        let mut clicked = None;
        for (i, (entry, lesson)) in LESSONS.iter().zip(&self.lessons).enumerate() {
            if entry.heading != heading {
                heading = entry.heading;
                ui.add_space(6.0);
                ui.label(RichText::new(heading).weak().small());
            }
            let label = format!("{}  {}", lesson.section(), lesson.title());
            if ui.selectable_label(self.current == i, label).clicked() {
                clicked = Some(i);
            }
        }
        let sections: Vec<(&'static str, &'static str)> = self
            .lessons
            .iter()
            .filter(|l| !l.kinds().is_empty())
            .map(|l| (l.id(), l.section()))
            .collect();
        if let Some(id) = practice::overview(ui, &sections, &self.progress) {
            let _ = self.select(id);
            ui.close();
        }
        if let Some(i) = clicked {
            self.current = i;
            ui.close();
        }
    }

    /// The About box: a modal dialog closed by its button, a click outside it or Escape. It
    /// hangs from a fixed point below the top bar, so its buttons do not move with its height.
    fn about_dialog(&mut self, ctx: &egui::Context) {
        if !self.show_about {
            return;
        }
        let width = (ctx.content_rect().width() - 40.0).clamp(200.0, 440.0);
        let id = egui::Id::unique("about rotlab");
        let area = egui::Modal::default_area(id).anchor(egui::Align2::CENTER_TOP, [0.0, 48.0]);
        let dialog = egui::Modal::new(id).area(area).show(ctx, |ui| {
            ui.set_width(width);
            let mut close = false;
            ui.horizontal(|ui| {
                ui.heading("About rotlab");
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    close = ui.button("Close").clicked();
                });
            });
            ui.label(format!("rotlab {}", env!("CARGO_PKG_VERSION")));
            ui.label("An interactive reading of \"Applications of Quaternions in 3D Rotation\".");
            // First, so its place does not depend on the adapter's name or the link's length.
            ui.separator();
            ui.label(
                "rotlab remembers the lesson you were on, every lesson's settings, your practice and the theme.",
            );
            if ui
                .button("Start over")
                .on_hover_text("Every lesson back to its start, and nothing remembered")
                .clicked()
            {
                self.start_over();
            }
            ui.separator();
            match &self.gpu {
                Some(gpu) => {
                    ui.label(format!("Graphics backend: {}", backend_name(&gpu.backend)));
                    ui.label(format!("Adapter: {}", adapter_name(&gpu.adapter)));
                }
                None => {
                    ui.label("No GPU renderer: 3D figures are not available.");
                }
            }
            ui.separator();
            ui.label("Keys: ← → or Page Up / Page Down change lesson; Escape closes this box.");
            ui.label("Figures: drag to turn, wheel or pinch to zoom, double-click to reset.");
            ui.separator();
            let link = self.share_link();
            if self.link_base.is_some() {
                ui.label("A link to this view (the lesson and its settings):");
            } else {
                ui.label("This view, for rotlab --open or after a rotlab web address:");
            }
            ui.add(
                egui::Label::new(RichText::new(link).monospace().size(12.0))
                    .wrap_mode(egui::TextWrapMode::Wrap)
                    .selectable(true),
            );
            close
        });
        if dialog.inner || dialog.should_close() {
            self.show_about = false;
        }
    }
}

/// A person's name for a wgpu backend.
#[must_use]
pub fn backend_name(debug_name: &str) -> &str {
    match debug_name {
        "BrowserWebGpu" => "WebGPU",
        "Gl" => "WebGL2 / OpenGL",
        "Vulkan" => "Vulkan",
        "Metal" => "Metal",
        "Dx12" => "Direct3D 12",
        other => other,
    }
}

/// The adapter's name as the About box shows it: browsers may keep it to themselves (WebGPU in
/// chromium gives ""), and an empty "Adapter:" would read as a fault.
///
/// ```
/// use rotlab::app::adapter_name;
/// assert_eq!(adapter_name("llvmpipe (LLVM 19.1.7, 256 bits)"), "llvmpipe (LLVM 19.1.7, 256 bits)");
/// assert_eq!(adapter_name(" "), "not named by the browser");
/// ```
#[must_use]
pub fn adapter_name(name: &str) -> &str {
    if name.trim().is_empty() {
        "not named by the browser"
    } else {
        name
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
