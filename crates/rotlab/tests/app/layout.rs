//! No text is cut off at the window's edge: every lesson, laid out whole at widths from a small
//! phone (320 points) to a wide desktop (1920), has every label inside the window.

use crate::common::{app, labels_past_the_edges, show_whole_lesson};
use rotlab::RotlabApp;

const WIDTHS: [f32; 5] = [320.0, 390.0, 760.0, 1280.0, 1920.0];

#[test]
fn no_text_runs_past_the_window_at_any_width() {
    let mut problems = Vec::new();
    for width in WIDTHS {
        for id in RotlabApp::lesson_ids() {
            let mut h = app(id, [width, 800.0], false);
            show_whole_lesson(&mut h);
            for problem in labels_past_the_edges(&h, width) {
                problems.push(format!("{id} at {width} points: {problem}"));
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} labels run past the window's edge:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// Text enlarged to 200% (WCAG 1.4.4): a desktop window of 1280 × 800 pixels at two pixels a
/// point, as browser zoom or the app's own (Ctrl +) makes it, is 640 × 400 points. Every lesson
/// laid out whole there keeps its text inside the window.
#[test]
fn at_200_percent_no_text_runs_past_the_window() {
    let mut problems = Vec::new();
    for id in RotlabApp::lesson_ids() {
        let link = id.to_owned();
        let mut h = egui_kittest::Harness::builder()
            .with_size(egui::vec2(640.0, 400.0))
            .with_pixels_per_point(2.0)
            .with_theme(egui::Theme::Light)
            .wgpu()
            .build_eframe(move |cc| {
                RotlabApp::from_creation_context(
                    cc,
                    rotlab::StartOptions {
                        link: Some(link),
                        ..Default::default()
                    },
                )
            });
        h.run();
        assert_eq!(h.ctx.pixels_per_point(), 2.0);
        show_whole_lesson(&mut h);
        for problem in labels_past_the_edges(&h, 640.0) {
            problems.push(format!("{id} at 200%: {problem}"));
        }
    }
    assert!(
        problems.is_empty(),
        "{} labels run past the window's edge:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// The app at lesson `id` on egui alone, frame by frame (kittest's harness runs until nothing
/// changes before a test sees it): set up as the hosts set it up, without a GPU.
struct EguiOnly {
    ctx: egui::Context,
    app: RotlabApp,
}

impl EguiOnly {
    fn new(id: &str) -> Self {
        let ctx = egui::Context::default();
        rotlab::fonts::install(&ctx);
        let mut app = RotlabApp::new(
            None,
            rotlab::StartOptions {
                link: Some(id.to_owned()),
                ..Default::default()
            },
        );
        app.apply_style(&ctx);
        Self { ctx, app }
    }

    /// One frame in a window of `size` points.
    fn frame(&mut self, size: [f32; 2]) -> egui::FullOutput {
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::Vec2::from(size),
            )),
            ..Default::default()
        };
        let mut output = self.ctx.run_ui(input, |ui| self.app.show(ui));
        output.textures_delta.clear(); // nothing draws here
        output
    }
}

/// A lesson's first frame lays out what is in view and leaves the rest for the next one
/// (`widgets::below_the_fold`), counted in labels: each is a text egui laid out and a node of
/// the accessibility tree, in view or not. At 1280×800 rotation-2d is over three screens
/// tall.
#[test]
fn the_first_frame_lays_out_the_first_screen_and_the_next_frame_the_rest() {
    let mut report = Vec::new();
    for id in RotlabApp::lesson_ids() {
        let mut app = EguiOnly::new(id);
        app.ctx.enable_accesskit();
        let mut labels = || {
            let tree = app
                .frame(crate::common::DESKTOP)
                .platform_output
                .accesskit_update
                .expect("accesskit is on");
            tree.nodes
                .iter()
                .filter(|(_, n)| n.role() == egui::accesskit::Role::Label)
                .count()
        };
        let first = labels();
        let (second, third) = (labels(), labels());
        report.push(format!("{id}: {first} of {third}"));
        assert_eq!(
            second, third,
            "{id}: the second frame did not draw the whole lesson"
        );
        assert!(
            first <= third,
            "{id}: the first frame had more labels ({first}) than all ({third})"
        );
        if id == "rotation-2d" {
            assert!(
                2 * first < third,
                "rotation-2d's first frame laid out {first} of its {third} labels (at most half)"
            );
        }
    }
    println!("labels on the first frame, of all: {}", report.join(", "));
}

/// Every frame of every lesson is one egui pass. A widget that cannot size itself in one (egui's
/// `Grid`, the first time it is shown) asks egui to throw the frame away and run it again, which
/// doubled a lesson's first frame and the frame after it (the one that draws what was below the
/// fold); rotlab's tables size themselves before they draw (`widgets::TextTable`). A phone and
/// a desktop window, the first three frames.
#[test]
fn every_frame_of_every_lesson_is_one_pass() {
    let mut problems = Vec::new();
    for size in [[360.0, 740.0], crate::common::DESKTOP] {
        for id in RotlabApp::lesson_ids() {
            let mut app = EguiOnly::new(id);
            for frame in 1..=3 {
                let before = app.ctx.cumulative_pass_nr();
                app.frame(size);
                let passes = app.ctx.cumulative_pass_nr() - before;
                if passes != 1 {
                    problems.push(format!("{id} at {size:?}, frame {frame}: {passes} passes"));
                }
            }
        }
    }
    assert!(
        problems.is_empty(),
        "frames run more than once:\n{}",
        problems.join("\n")
    );
}

/// What the first frame shows is what later frames show: blocks below the fold wait unseen,
/// and the app's theme and type sizes hold from the first frame (they once took effect only on
/// the second, which drew the first in egui's dark defaults). The real app on the GPU, pixel
/// for pixel, for the lessons whose first screen has no 3D figure.
#[test]
fn the_first_frame_looks_like_the_ones_after_it() {
    for id in ["rotation-2d", "quaternions"] {
        let render = |frames| {
            rotlab::headless::Headless::new(id, [1280, 800], false, true)
                .and_then(|mut h| h.render_frames(frames))
                .unwrap_or_else(|e| panic!("{id}: {e}"))
        };
        let (first, third) = (render(1), render(3));
        let differing = first
            .pixels()
            .zip(third.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!(
            differing, 0,
            "{id}: the first frame differs from the third in {differing} pixels"
        );
    }
}
