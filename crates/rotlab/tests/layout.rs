//! No text is cut off at the window's edge: every lesson, laid out whole at widths from a small
//! phone (320 points) to a wide desktop (1920), has every label inside the window.

mod common;

use common::{app, show_whole_lesson};
use egui::accesskit::Role;
use egui_kittest::kittest::{By, NodeT, Queryable};
use rotlab::RotlabApp;

const WIDTHS: [f32; 5] = [320.0, 390.0, 760.0, 1280.0, 1920.0];

#[test]
fn no_text_runs_past_the_window_at_any_width() {
    let mut problems = Vec::new();
    for width in WIDTHS {
        for id in RotlabApp::lesson_ids() {
            let mut h = app(id, [width, 800.0], false);
            show_whole_lesson(&mut h);
            for node in h.query_all(By::new().predicate(|n| n.role() == Role::Label)) {
                let r = node.rect();
                if r.max.x > width + 1.0 || r.min.x < -1.0 {
                    let ak = node.accesskit_node();
                    let text = ak.label().or_else(|| ak.value()).unwrap_or_default();
                    problems.push(format!(
                        "{id} at {width} points: \"{}\" spans x = {:.0} to {:.0}",
                        text.chars().take(60).collect::<String>(),
                        r.min.x,
                        r.max.x
                    ));
                }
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
