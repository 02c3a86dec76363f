//! The app shell: the essay's chapters as a list (sidebar on wide screens, a menu on
//! narrow ones), keyboard navigation, light and dark themes, an about box.

use crate::lesson::{AnyLesson, LessonContext};
use crate::lessons::{self, LessonGroup};
use egui::{RichText, Ui};

/// Below this width (points) the layout switches to the phone layout.
pub const NARROW_WIDTH: f32 = 760.0;

/// Below this width (points) of the lesson's own column, beside the sidebar or not, lessons
/// stack their figures and controls: two columns of less than about 400 points each leave
/// matrices and tables no room (a 760-point window leaves the lesson about 510).
pub const LESSON_NARROW_WIDTH: f32 = 820.0;

/// How the app starts.
#[derive(Clone, Debug, Default)]
pub struct StartOptions {
    /// Lesson id or URL fragment (`gimbal-lock`, `#gimbal-lock`, `#slerp?{state json}`).
    pub lesson: Option<String>,
    pub dark: bool,
}

/// The GPU the figures are drawn with, as shown in the about box.
#[derive(Clone, Debug)]
pub struct GpuInfo {
    pub backend: String,
    pub adapter: String,
}

pub struct RotlabApp {
    groups: Vec<LessonGroup>,
    /// Index of the current lesson, counting through the groups in order.
    current: usize,
    dark: bool,
    theme_applied: Option<bool>,
    notice: Option<String>,
    gpu: Option<GpuInfo>,
    show_about: bool,
    /// How much taller the window must be to show the whole lesson without scrolling
    /// (points; 0 when it fits), measured on the last frame.
    overflow: f32,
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
        let mut app = Self {
            groups: lessons::groups(),
            current: 0,
            dark: options.dark,
            theme_applied: None,
            notice: None,
            gpu,
            show_about: false,
            overflow: 0.0,
        };
        if let Some(fragment) = options.lesson {
            app.open_fragment(&fragment);
        }
        app
    }

    /// For eframe: takes the render state from the creation context, and installs the fonts.
    #[must_use]
    pub fn from_creation_context(cc: &eframe::CreationContext<'_>, options: StartOptions) -> Self {
        install_fonts(&cc.egui_ctx);
        Self::new(cc.wgpu_render_state.as_ref(), options)
    }

    /// Every lesson id, in order.
    #[must_use]
    pub fn lesson_ids() -> Vec<&'static str> {
        let groups = lessons::groups();
        groups
            .iter()
            .flat_map(|g| g.lessons.iter().map(|l| l.id()))
            .collect()
    }

    /// Every lesson, in order, with the heading it is listed under.
    fn lessons(&self) -> impl Iterator<Item = (&'static str, &dyn AnyLesson)> {
        self.groups
            .iter()
            .flat_map(|g| g.lessons.iter().map(move |l| (g.heading, l.as_ref())))
    }

    fn lesson_count(&self) -> usize {
        self.groups.iter().map(|g| g.lessons.len()).sum()
    }

    fn lesson_mut(&mut self, index: usize) -> &mut dyn AnyLesson {
        self.groups
            .iter_mut()
            .flat_map(|g| g.lessons.iter_mut())
            .nth(index)
            .expect("a lesson index below lesson_count()")
            .as_mut()
    }

    #[must_use]
    pub fn current_lesson(&self) -> &dyn AnyLesson {
        self.lessons()
            .nth(self.current)
            .expect("the current index is below lesson_count()")
            .1
    }

    pub fn current_lesson_mut(&mut self) -> &mut dyn AnyLesson {
        self.lesson_mut(self.current)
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
            .lessons()
            .position(|(_, l)| l.id() == id)
            .ok_or_else(|| format!("there is no lesson called '{id}'"))?;
        self.current = index;
        Ok(())
    }

    /// Opens what a URL fragment names: `#lesson-id` or `#lesson-id?<state as JSON>`.
    /// A bad fragment opens the first lesson with a short notice; it never fails.
    pub fn open_fragment(&mut self, fragment: &str) {
        let fragment = fragment.trim_start_matches('#');
        if fragment.is_empty() {
            return;
        }
        let (id, state) = match fragment.split_once('?') {
            Some((id, state)) => (id, Some(state)),
            None => (fragment, None),
        };
        if let Err(e) = self.select(id) {
            self.current = 0;
            self.notice = Some(format!(
                "The link named no lesson ({e}), so here is the first one."
            ));
            return;
        }
        if let Some(state) = state {
            let parsed = serde_json::from_str(&percent_decode(state)).map_err(|e| e.to_string());
            if let Err(e) = parsed.and_then(|v| self.current_lesson_mut().set_state(v)) {
                self.notice = Some(format!(
                    "The link's lesson state could not be read ({e}); showing the lesson's start."
                ));
            }
        }
    }

    /// The URL fragment for the current lesson and its state.
    #[must_use]
    pub fn fragment(&self) -> String {
        let lesson = self.current_lesson();
        format!("#{}", lesson.id())
    }

    fn step(&mut self, delta: isize) {
        let n = self.lesson_count() as isize;
        self.current = (self.current as isize + delta).rem_euclid(n) as usize;
    }

    /// The whole frame.
    pub fn show(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        if self.theme_applied != Some(self.dark) {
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
            let mut cx = LessonContext {
                narrow: narrow || ui.available_width() < LESSON_NARROW_WIDTH,
                open_request: None,
            };
            let scrolled = egui::ScrollArea::vertical()
                .auto_shrink([false, false])
                .show(ui, |ui| {
                    let lesson = self.lesson_mut(self.current);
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
                    });
                    ui.add_space(6.0);
                    lesson.ui(ui, &mut cx);
                    ui.add_space(24.0);
                });
            self.overflow = (scrolled.content_size.y - scrolled.inner_rect.height()).max(0.0);
            if let Some((id, state)) = cx.open_request.take() {
                if self.select(&id).is_ok() {
                    if let Some(state) = state {
                        let _ = self.current_lesson_mut().set_state(state);
                    }
                }
            }
        });
        self.about_window(&ctx);
    }

    fn handle_keys(&mut self, ctx: &egui::Context) {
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
        for (i, (group, lesson)) in self.lessons().enumerate() {
            if group != heading {
                heading = group;
                ui.add_space(6.0);
                ui.label(RichText::new(heading).weak().small());
            }
            let label = format!("{}  {}", lesson.section(), lesson.title());
            if ui.selectable_label(self.current == i, label).clicked() {
                clicked = Some(i);
            }
        }
        if let Some(i) = clicked {
            self.current = i;
            ui.close();
        }
    }

    fn about_window(&mut self, ctx: &egui::Context) {
        let mut open = self.show_about;
        egui::Window::new("About rotlab")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label(format!("rotlab {}", env!("CARGO_PKG_VERSION")));
                ui.label(
                    "An interactive reading of \"Applications of Quaternions in 3D Rotation\".",
                );
                ui.separator();
                match &self.gpu {
                    Some(gpu) => {
                        ui.label(format!("Graphics backend: {}", backend_name(&gpu.backend)));
                        ui.label(format!("Adapter: {}", gpu.adapter));
                    }
                    None => {
                        ui.label("No GPU renderer: 3D figures are not available.");
                    }
                }
                ui.separator();
                ui.label("Keys: ← → or Page Up / Page Down change lesson.");
                ui.label("Figures: drag to turn, wheel or pinch to zoom, double-click to reset.");
            });
        self.show_about = open;
    }
}

/// egui's default proportional font (Ubuntu Light) lacks arrows and some super- and
/// subscripts the lessons use (→, ←, ⁻¹, ‖); the built-in monospace font (Hack) has them, so
/// it is added as a fallback. No extra font file: both ship inside egui.
pub fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        if !family.iter().any(|f| f == "Hack") {
            family.push("Hack".to_owned());
        }
    }
    ctx.set_fonts(fonts);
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

/// Decodes %XX escapes (URL fragments); invalid escapes are kept as they are.
fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        // Two hex digits, read as bytes: slicing the str could split a character ("%€"), and
        // from_str_radix would also take a sign ("%+1").
        let hex = |b: u8| char::from(b).to_digit(16);
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let (Some(hi), Some(lo)) = (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                out.push((hi * 16 + lo) as u8);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

impl eframe::App for RotlabApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_decoding() {
        assert_eq!(percent_decode("%7B%22a%22%3A1%7D"), "{\"a\":1}");
        assert_eq!(percent_decode("100%"), "100%");
        assert_eq!(percent_decode("%zz"), "%zz");
        // Found by tests/random_input.rs: a character after '%' that is not one byte panicked,
        // and a sign was read as part of the number.
        assert_eq!(percent_decode("%€1"), "%€1");
        assert_eq!(percent_decode("%+1"), "%+1");
    }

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
