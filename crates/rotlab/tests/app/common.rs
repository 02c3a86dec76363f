//! Shared set-up for the app tests: a kittest harness around the real app on wgpu.

use egui_kittest::kittest::Queryable;
use egui_kittest::{Harness, SnapshotOptions};
use rotlab::practice::Exercise;
use rotlab::{RotlabApp, StartOptions};
use rotmath::Mat3;
use serde_json::Value;
use std::path::PathBuf;

pub const DESKTOP: [f32; 2] = [1280.0, 800.0];
pub const PHONE: [f32; 2] = [390.0, 844.0];

/// The app at `lesson`, rendered with wgpu (lavapipe in CI: the README's test command sets
/// WGPU_BACKEND=vulkan so a silent fallback to GL cannot pass).
pub fn app(lesson: &str, size: [f32; 2], dark: bool) -> Harness<'static, RotlabApp> {
    let lesson = lesson.to_owned();
    // The harness sets its theme after the app is made (dark unless told): the app's own, as
    // eframe leaves it.
    let theme = if dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    };
    let mut harness = Harness::builder()
        .with_size(egui::vec2(size[0], size[1]))
        .with_theme(theme)
        .wgpu()
        .build_eframe(move |cc| {
            RotlabApp::from_creation_context(
                cc,
                StartOptions {
                    link: Some(lesson),
                    dark,
                    ..Default::default()
                },
            )
        });
    harness.run();
    harness
}

/// Grows the window until the whole current lesson fits without scrolling, so an image test
/// sees every part of it (the gimbal table, the drift chart, the slerp plot below the fold).
pub fn show_whole_lesson(h: &mut H) {
    for _ in 0..6 {
        let extra = h.state().overflow();
        if extra < 0.5 {
            return;
        }
        let size = h.ctx.viewport_rect().size();
        h.set_size(egui::vec2(size.x, size.y + extra.ceil()));
        h.run();
    }
    panic!("the lesson kept growing with the window");
}

/// Reference images live beside the tests, in crates/rotlab/tests/snapshots/.
///
/// Tolerance: lavapipe renders bit-identically run to run on one machine, so no pixel may
/// fail; the per-pixel threshold is kittest's default (0.6, a colour distance far below
/// any visible change) only to absorb rounding differences between llvmpipe builds.
pub fn snapshot_options() -> SnapshotOptions {
    SnapshotOptions::new()
        .output_path(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots"))
        .threshold(0.6)
        .max_failed_pixels(0)
}

pub type H = Harness<'static, RotlabApp>;

/// A lesson value as its state reads (through JSON text, as `AnyLesson::state` does: an `f32`
/// in its shortest form).
pub fn as_state<T: serde::Serialize>(lesson: &T) -> Value {
    serde_json::from_str(&serde_json::to_string(lesson).expect("a lesson serializes"))
        .expect("JSON text reads back")
}

/// The current lesson's state, as links and storage see it.
pub fn state(h: &H) -> Value {
    h.state().current_lesson().state()
}

/// A JSON array of numbers.
pub fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Whether something on screen has a label containing `text`.
pub fn shows(h: &H, text: &str) -> bool {
    h.query_all_by_label_contains(text).next().is_some()
}

/// Whether exactly one thing on screen is labelled `text`: false for none, a panic for two or
/// more (kittest's `query_by_label`).
pub fn has_label(h: &H, text: &str) -> bool {
    h.query_by_label(text).is_some()
}

/// Whether exactly one label on screen contains `text` (a panic for two or more).
pub fn has_label_containing(h: &H, text: &str) -> bool {
    h.query_by_label_contains(text).is_some()
}

#[track_caller]
pub fn assert_shows(h: &H, text: &str) {
    assert!(shows(h, text), "nothing on screen contains {text:?}");
}

/// Clicks a control through accessibility (works for controls scrolled out of view).
pub fn click(h: &mut H, label: &str) {
    h.get_by_label(label).click_accesskit();
    h.run();
}

/// Clicks a control with the pointer, as a person would (so it must be on screen), and runs a
/// frame.
pub fn click_on_screen(h: &mut H, label: &str) {
    h.get_by_label(label).click();
    h.run();
}

/// A number field (not its visible label, which has the same text).
pub fn field<'a>(h: &'a H, label: &'a str) -> egui_kittest::Node<'a> {
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, label)
}

/// Sets a number field through accessibility, and runs a frame.
pub fn set_number(h: &mut H, label: &str, v: f64) {
    field(h, label).set_value_accesskit(v);
    h.run();
}

/// Types into a number field the real way: a click on it, the keys, Enter; a frame after each.
pub fn type_number(h: &mut H, label: &str, text: &str) {
    field(h, label).click();
    h.run();
    field(h, label).type_text(text);
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
}

/// Replaces the text of a text box through accessibility, and runs a frame.
pub fn set_text(h: &mut H, label: &str, text: &str) {
    h.get_by_label(label).set_text_value_accesskit(text);
    h.run();
}

/// Sets the current lesson's state as a link would, and runs a frame.
pub fn set_state(h: &mut H, v: Value) -> Result<(), String> {
    let r = h.state_mut().current_lesson_mut().set_state(v);
    h.run();
    r
}

/// A matrix entry as the lessons print it, written here independently of the app's formatter:
/// three decimals, the minus sign U+2212, no "−0.000".
pub fn fixed3(v: f64) -> String {
    fixed(v, 3)
}

/// `decimals` fixed decimals, the minus sign U+2212, no "−0.000".
pub fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_owned(),
        Some(rest) => format!("\u{2212}{rest}"),
        None => s,
    }
}

/// True if a matrix widget on screen shows exactly `m`, entry by entry, row by row, as the
/// lessons print numbers (the widget is read as one node, so numbers elsewhere cannot stand in).
pub fn shows_matrix(h: &H, m: &Mat3<f64>) -> bool {
    let rows: Vec<String> = (0..3)
        .map(|r| {
            (0..3)
                .map(|c| fixed3(m.get(r, c)))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    h.query_all_by_label(&format!("matrix: {}", rows.join("; ")))
        .next()
        .is_some()
}

/// A number with at most `decimals` decimals and trailing zeros trimmed, the minus sign U+2212,
/// no "−0": as the lessons print prose numbers, written here independently of the app.
pub fn trimmed(v: f64, decimals: usize) -> String {
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_owned();
    }
    match s.strip_prefix('-') {
        Some("0") => "0".to_owned(),
        Some(rest) => format!("\u{2212}{rest}"),
        None => s,
    }
}

/// `w + xi + yj + zk` with the signs folded in, numbers as [`trimmed`] to 3 decimals.
pub fn quat_text([w, x, y, z]: [f64; 4]) -> String {
    let mut s = trimmed(w, 3);
    for (v, unit) in [(x, "i"), (y, "j"), (z, "k")] {
        let t = trimmed(v, 3);
        match t.strip_prefix('\u{2212}') {
            Some(rest) => s.push_str(&format!(" \u{2212} {rest}{unit}")),
            None => s.push_str(&format!(" + {t}{unit}")),
        }
    }
    s
}

/// A glam quaternion as `[w, x, y, z]`.
pub fn wxyz(q: glam::DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

/// Every label that reaches past the left or right edge of a window `width` points wide, as
/// `"text" spans x = a to b` (the first 60 characters), for a test to list.
pub fn labels_past_the_edges(h: &H, width: f32) -> Vec<String> {
    use egui::accesskit::Role;
    use egui_kittest::kittest::{By, NodeT};
    h.query_all(By::new().predicate(|n| n.role() == Role::Label))
        .filter_map(|node| {
            let r = node.rect();
            (r.max.x > width + 1.0 || r.min.x < -1.0).then(|| {
                let ak = node.accesskit_node();
                let text = ak.label().or_else(|| ak.value()).unwrap_or_default();
                format!(
                    "\"{}\" spans x = {:.0} to {:.0}",
                    text.chars().take(60).collect::<String>(),
                    r.min.x,
                    r.max.x
                )
            })
        })
        .collect()
}

/// The practice kinds of lesson `id`, from the registry (`Lesson::practice`).
pub fn kinds(id: &str) -> &'static [rotlab::practice::Kind] {
    rotlab::lessons::all()
        .iter()
        .find(|l| l.id() == id)
        .unwrap_or_else(|| panic!("no lesson called {id}"))
        .kinds()
}

/// A quaternion as the page writes it, `w + xi − yj + (√2/2)k`, read back term by term.
pub fn quat_from_text(text: &str) -> glam::DQuat {
    let mut q = [0.0; 4];
    let spaced = text.replace(" − ", " + −");
    for term in spaced.split(" + ") {
        let term = term.trim();
        let (slot, number) = match term.chars().last() {
            Some('i') => (1, &term[..term.len() - 1]),
            Some('j') => (2, &term[..term.len() - 1]),
            Some('k') => (3, &term[..term.len() - 1]),
            _ => (0, term),
        };
        let (sign, number) = match number.strip_prefix('−') {
            Some(rest) => (-1.0, rest),
            None => (1.0, number),
        };
        let number = number.trim_start_matches('(').trim_end_matches(')');
        q[slot] = sign
            * match number {
                "" => 1.0,
                n => rotlab::practice::parse_exact(n).unwrap_or_else(|e| panic!("{text}: {e}")),
            };
    }
    glam::DQuat::from_xyzw(q[1], q[2], q[3], q[0])
}

/// The `n`-th 3×3 matrix shown, as glam.
pub fn given_matrix(ex: &Exercise, n: usize) -> glam::DMat3 {
    let m = ex
        .given
        .iter()
        .filter_map(|g| match g {
            rotlab::practice::Given::Matrix3(m) => Some(*m),
            _ => None,
        })
        .nth(n)
        .unwrap_or_else(|| panic!("{}: no matrix {n} shown", ex.summary));
    glam::DMat3::from(m)
}

/// The quaternion shown as `name = …`.
pub fn shown_quat(ex: &Exercise, name: &str) -> glam::DQuat {
    let prefix = format!("{name} = ");
    let text = ex
        .given
        .iter()
        .find_map(|g| match g {
            rotlab::practice::Given::Math(m) => m.strip_prefix(&prefix),
            _ => None,
        })
        .unwrap_or_else(|| panic!("{}: no {name} shown", ex.summary));
    quat_from_text(text)
}

/// The choice whose text is `text`.
pub fn choice(ex: &Exercise, text: &str) -> rotlab::practice::Answer {
    let rotlab::practice::Input::Choice { options, .. } = &ex.inputs[0] else {
        panic!("{}: not a choice", ex.summary)
    };
    let at = options
        .iter()
        .position(|o| o == text)
        .unwrap_or_else(|| panic!("{}: no option {text:?} in {options:?}", ex.summary));
    rotlab::practice::Answer::Choice(at)
}

/// The `n`-th matrix printed as three lines of math, `[ 0.500  −0.866   0.000 ]`, with `?`
/// for an entry left out (read as NaN).
pub fn printed_rows(ex: &Exercise, n: usize) -> [[f64; 3]; 3] {
    let rows: Vec<Vec<f64>> = ex
        .given
        .iter()
        .filter_map(|g| match g {
            rotlab::practice::Given::Math(t) if t.starts_with('[') => Some(
                t.trim_matches(['[', ']'])
                    .split_whitespace()
                    .map(|x| if x == "?" { f64::NAN } else { parse_shown(x) })
                    .collect(),
            ),
            _ => None,
        })
        .skip(3 * n)
        .take(3)
        .collect();
    assert_eq!(rows.len(), 3, "{}: prints matrix {n}", ex.summary);
    [0, 1, 2].map(|r| [rows[r][0], rows[r][1], rows[r][2]])
}

/// The text between `start` and the next `end` after it.
pub fn between<'a>(text: &'a str, start: &str, end: &str) -> &'a str {
    let from = text
        .find(start)
        .unwrap_or_else(|| panic!("no {start:?} in {text:?}"))
        + start.len();
    let rest = &text[from..];
    &rest[..rest
        .find(end)
        .unwrap_or_else(|| panic!("no {end:?} after {start:?} in {text:?}"))]
}

/// A number as the page prints it: `−0.5`, `√2/2`, `1/2`, `45°`.
pub fn parse_shown(text: &str) -> f64 {
    let text = text.trim().trim_end_matches('°');
    rotlab::practice::parse_exact(text).unwrap_or_else(|e| panic!("{text:?}: {e}"))
}
