//! The shell around the lessons: the top bar, the lesson list (a side panel on wide screens, a
//! menu on narrow ones), keys, themes and the About box.

use egui::{RichText, Ui};

use super::{RotlabApp, LESSON_NARROW_WIDTH, NARROW_WIDTH};
use crate::lesson::LessonContext;
use crate::lessons::{assignment, LESSONS};
use crate::practice;
use crate::widgets;

impl RotlabApp {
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
            readable_text(&mut s.visuals);
            visible_controls(&mut s.visuals);
            // Every button, box, slider and field is at least 24 points high: WCAG's smallest
            // pointer target (2.5.8); egui's 18 leaves rows of buttons 19 points apart.
            s.spacing.interact_size.y = 24.0;
            if self.reduced_motion {
                s.animation_time = 0.0;
                s.scroll_animation = egui::style::ScrollAnimation::none();
            }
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
                .show(ui, |ui| {
                    // A short window (or text at 200%) scrolls the list: its foot, the practice
                    // overview, stays reachable, and a control focused there is scrolled to.
                    egui::ScrollArea::vertical()
                        .id_salt("rotlab-lesson-list")
                        .auto_shrink([false, false])
                        .show(ui, |ui| self.lesson_list(ui));
                });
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
                progress: self.progress.clone(),
                last_exercise: self.last_exercise.clone(),
                trial_done: None,
                walk: None,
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
                        widgets::heading(ui, RichText::new(lesson.title()).heading(), 1);
                        let section = lesson.section();
                        let where_ = if section.starts_with('§') {
                            format!("essay {section}")
                        } else {
                            section.to_owned()
                        };
                        ui.label(RichText::new(where_).weak());
                        if ui
                            .button("Reset")
                            .on_hover_text("Back to the essay's starting figure")
                            .clicked()
                        {
                            lesson.reset();
                        }
                        copy_link = ui
                            .button("Copy link")
                            .on_hover_text("Copy a link to this lesson as it is now")
                            .clicked();
                        if copied {
                            ui.label(RichText::new("Link copied").weak());
                        }
                    });
                    ui.add_space(6.0);
                    lesson.ui(ui, &mut cx);
                    let id = lesson.id();
                    // A student working through an assignment, in one of its lessons.
                    let walk_step = self
                        .walk
                        .as_mut()
                        .filter(|w| w.items.iter().any(|i| i.lesson == id))
                        .and_then(|walk| assignment::walk_bar(ui, walk, &self.progress));
                    let shown = lesson.practice().map(|(part, kinds)| {
                        part.show(ui, cx.first_frame, id, kinds, self.progress.get(id))
                    });
                    ui.add_space(24.0);
                    (shown, walk_step)
                });
            let (shown, walk_step) = scrolled.inner;
            self.overflow = (scrolled.content_size.y - scrolled.inner_rect.height()).max(0.0);
            if copy_link {
                ui.ctx().copy_text(self.share_link());
                self.copied_at = Some(ui.input(|i| i.time));
                ui.ctx()
                    .request_repaint_after(std::time::Duration::from_secs_f64(2.1));
            }
            // A lesson without practice shows no exercise; one whose part waited a frame
            // still shows the last.
            let has_practice = shown.is_some();
            let shown = shown.unwrap_or_default();
            if let Some(at) = shown.exercise.as_deref().and_then(exercise_named) {
                self.last_exercise = Some(at);
            }
            if shown.exercise.is_some() || !has_practice {
                self.exercise = shown.exercise;
            }
            if let Some(trial) = cx.trial_done.take() {
                let id = self.lessons[self.current].id();
                self.progress
                    .entry(id.to_owned())
                    .or_default()
                    .trials
                    .push(trial);
            }
            if let Some(attempt) = shown.attempt {
                let clock = practice::clock(&self.progress);
                self.progress
                    .entry(attempt.lesson.to_owned())
                    .or_default()
                    .record(&attempt, clock);
            }
            if let Some(walk) = cx.walk.take() {
                self.walk = Some(walk);
            }
            match walk_step {
                Some(assignment::WalkStep::Open(id, state)) => cx.open_request = Some((id, state)),
                Some(assignment::WalkStep::Leave) => self.walk = None,
                None => {}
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
        match practice::overview(ui, &self.practised, &self.progress) {
            Some(practice::Picked::Lesson(id)) => {
                let _ = self.select(id);
                ui.close();
            }
            Some(practice::Picked::Review) => {
                self.review();
                ui.close();
            }
            None => {}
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
                widgets::heading(ui, RichText::new("About rotlab").heading(), 1);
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

/// Text colours that keep WCAG's 4.5:1 on panels and buttons in both themes (egui's defaults
/// do not: weak text is about 2.9:1, and warnings, errors and links 2.8–3.8:1 on light
/// panels; tests/app/contrast.rs measures what is drawn).
fn readable_text(v: &mut egui::Visuals) {
    use crate::widgets::readable_on;
    if v.dark_mode {
        v.widgets.noninteractive.fg_stroke.color = egui::Color32::from_gray(205);
        v.weak_text_color = Some(egui::Color32::from_gray(160));
    } else {
        v.widgets.noninteractive.fg_stroke.color = egui::Color32::from_gray(45);
        v.weak_text_color = Some(egui::Color32::from_gray(100));
    }
    let (panel, button) = (v.panel_fill, v.widgets.inactive.weak_bg_fill);
    for c in [
        &mut v.warn_fg_color,
        &mut v.error_fg_color,
        &mut v.hyperlink_color,
    ] {
        *c = readable_on(readable_on(*c, panel), button);
    }
}

/// Controls that can be seen (WCAG 1.4.11, 3:1 against the panel): egui's slider rails and
/// checkbox and radio boxes are 1.2:1 (light) and 1.6:1 (dark), and a text field has no
/// border until it is hovered. The rails and boxes become a mid grey, every control gets an
/// outline of it, and the check mark drawn on the box keeps 3:1 on it. Focus is drawn in
/// `selection.stroke` (text fields, figures, points), 4.5:1 or more in both themes as egui
/// has it. tests/app/contrast.rs checks each pair.
fn visible_controls(v: &mut egui::Visuals) {
    let (grey, mark) = if v.dark_mode { (108, 215) } else { (138, 60) };
    let w = &mut v.widgets.inactive;
    w.bg_fill = egui::Color32::from_gray(grey);
    w.bg_stroke = egui::Stroke::new(1.0, egui::Color32::from_gray(grey));
    w.fg_stroke.color = egui::Color32::from_gray(mark);
}

/// (lesson, kind, number) of a shown exercise, `"<lesson> <kind> <number>: <summary>"`.
fn exercise_named(shown: &str) -> Option<(String, usize, u64)> {
    let (head, _) = shown.split_once(':')?;
    let mut parts = head.split(' ');
    let lesson = parts.next()?.to_owned();
    let kind = parts.next()?.parse().ok()?;
    let number = parts.next()?.parse().ok()?;
    Some((lesson, kind, number))
}
