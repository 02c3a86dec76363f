//! No text is cut off at the window's edge: every lesson, laid out whole at widths from a small
//! phone (320 points) to a wide desktop (1920), has every label inside the window.

mod common;

use common::{app, labels_past_the_edges, show_whole_lesson};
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
