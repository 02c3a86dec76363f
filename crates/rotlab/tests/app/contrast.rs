//! Text keeps its contrast in both themes (WCAG 2.2, 1.4.3): 4.5:1 against what is behind it,
//! 3:1 from 24 points (WCAG's "large text", 18 pt). Measured on what each lesson paints: every
//! text shape of a frame, its colour as drawn (the section's colour, the shape's override and
//! opacity), against the fills painted under its centre before it (panels, buttons, plot
//! areas, the 3D figures' background), each composited over the ones below.
//!
//! Lines of figures keep 3:1 (1.4.11) the same way: every stroke 1.5 points wide or more inside
//! a figure, against what is behind its middle.
//!
//! The contrast formula is WCAG's own, written here from its definition, and checked against
//! the values WCAG's documents give.

use crate::common::{app, show_whole_lesson};
use egui::epaint::{ClippedShape, Shape};
use egui::{Color32, Pos2};
use egui_kittest::kittest::{By, Queryable};
use rotlab::RotlabApp;

/// WCAG 2's relative luminance of an opaque sRGB colour.
fn luminance(c: Color32) -> f64 {
    let channel = |v: u8| {
        let s = f64::from(v) / 255.0;
        if s <= 0.04045 {
            s / 12.92
        } else {
            ((s + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * channel(c.r()) + 0.7152 * channel(c.g()) + 0.0722 * channel(c.b())
}

/// WCAG 2's contrast ratio of two opaque colours, 1 to 21.
fn contrast(a: Color32, b: Color32) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// `top` (premultiplied, as egui keeps colours) painted over the opaque `below`.
fn over(top: Color32, below: Color32) -> Color32 {
    let keep = 1.0 - f32::from(top.a()) / 255.0;
    let mix = |t: u8, b: u8| (f32::from(t) + f32::from(b) * keep).round().min(255.0) as u8;
    Color32::from_rgb(
        mix(top.r(), below.r()),
        mix(top.g(), below.g()),
        mix(top.b(), below.b()),
    )
}

#[test]
fn the_contrast_formula_gives_wcags_values() {
    assert!((contrast(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 1e-9);
    assert!((contrast(Color32::WHITE, Color32::WHITE) - 1.0).abs() < 1e-9);
    // #767676 is the lightest grey that keeps 4.5:1 on white (4.54:1); #777777 is not (4.48:1).
    let grey = |v| Color32::from_rgb(v, v, v);
    assert!((contrast(grey(0x76), Color32::WHITE) - 4.54).abs() < 0.005);
    assert!((contrast(grey(0x77), Color32::WHITE) - 4.48).abs() < 0.005);
    // Pure red on white: 4.0:1.
    assert!((contrast(Color32::from_rgb(255, 0, 0), Color32::WHITE) - 4.0).abs() < 0.005);
    // Half-transparent black over white is mid grey.
    assert_eq!(
        over(Color32::from_black_alpha(128), Color32::WHITE),
        grey(127)
    );
}

/// Every shape of the frame, nested lists opened, in paint order, with its clip rectangle.
fn flat_shapes(shapes: &[ClippedShape]) -> Vec<(egui::Rect, &Shape)> {
    fn push<'a>(clip: egui::Rect, shape: &'a Shape, out: &mut Vec<(egui::Rect, &'a Shape)>) {
        match shape {
            Shape::Vec(shapes) => shapes.iter().for_each(|s| push(clip, s, out)),
            shape => out.push((clip, shape)),
        }
    }
    let mut out = Vec::new();
    for s in shapes {
        push(s.clip_rect, &s.shape, &mut out);
    }
    out
}

/// What is behind `at`, painted by `below` (in paint order): the fills under it, each over the
/// one before, from the last opaque one. 3D figures count as their scene's background.
fn background_at(
    below: &[(egui::Rect, &Shape)],
    at: Pos2,
    panel: Color32,
    figure: Color32,
) -> Color32 {
    let mut fills = Vec::new();
    for (clip, shape) in below.iter().rev() {
        if !clip.contains(at) {
            continue;
        }
        let fill = match shape {
            Shape::Rect(r) if r.rect.contains(at) => r.fill,
            Shape::Callback(c) if c.rect.contains(at) => figure,
            _ => continue,
        };
        if fill.a() == 0 {
            continue;
        }
        fills.push(fill);
        if fill.is_opaque() {
            break;
        }
    }
    let base = if fills.last().is_some_and(|f| f.is_opaque()) {
        fills.pop().unwrap_or(panel)
    } else {
        panel
    };
    fills.iter().rev().fold(base, |bg, &fill| over(fill, bg))
}

/// Every text the frame paints with too little contrast, as "text: colour on background".
/// Text inside `inactive` (disabled controls) is left out, as WCAG leaves it out.
fn low_contrast_texts(
    output: &egui::FullOutput,
    panel: Color32,
    figure: Color32,
    inactive: &[egui::Rect],
) -> Vec<String> {
    let shapes = flat_shapes(&output.shapes);
    let mut found = Vec::new();
    for (k, (clip, shape)) in shapes.iter().enumerate() {
        let Shape::Text(text) = shape else { continue };
        let galley = &text.galley;
        let at = text.pos + galley.rect.center().to_vec2();
        if !clip.contains(at)
            || text.opacity_factor <= 0.0
            || inactive.iter().any(|r| r.contains(at))
        {
            continue;
        }
        let bg = background_at(&shapes[..k], at, panel, figure);
        for section in &galley.job.sections {
            let (from, to) = (section.byte_range.start.0, section.byte_range.end.0);
            let words = galley.job.text.get(from..to).unwrap_or_default();
            if words.trim().is_empty() {
                continue;
            }
            let colour = text.override_text_color.unwrap_or(
                if section.format.color == Color32::PLACEHOLDER {
                    text.fallback_color
                } else {
                    section.format.color
                },
            );
            let colour = colour.gamma_multiply(text.opacity_factor);
            let fg = over(colour, bg);
            let size = section.format.font_id.size;
            let needed = if size >= 24.0 { 3.0 } else { 4.5 };
            let ratio = contrast(fg, bg);
            if ratio < needed {
                found.push(format!(
                    "{:?} ({size} pt): {fg:?} on {bg:?} is {ratio:.2}:1, needs {needed}:1",
                    words.chars().take(40).collect::<String>()
                ));
            }
        }
    }
    found
}

/// Lines this wide or wider carry what a figure shows, and keep 3:1 (WCAG 1.4.11); thinner
/// ones are guides (grids, the faint untransformed outlines), which WCAG leaves out.
const CONTENT_LINE_WIDTH: f32 = 1.5;

/// How many lines of a figure (in one of `figures`) 1.5 points wide or more were measured,
/// and those with too little contrast, as "width colour on background", each measured at its
/// middle (a circle's at its rightmost point) against the fills painted under it there.
fn faint_lines(
    output: &egui::FullOutput,
    panel: Color32,
    figure: Color32,
    figures: &[egui::Rect],
) -> (usize, Vec<String>) {
    let shapes = flat_shapes(&output.shapes);
    let mut found = Vec::new();
    let mut measured = 0;
    for (k, (clip, shape)) in shapes.iter().enumerate() {
        let (width, colour, at) = match shape {
            Shape::LineSegment { points, stroke } => {
                (stroke.width, stroke.color, points[0].lerp(points[1], 0.5))
            }
            Shape::Path(path) if path.points.len() >= 2 => match path.stroke.color {
                egui::epaint::ColorMode::Solid(c) => (
                    path.stroke.width,
                    c,
                    path.points[0].lerp(path.points[1], 0.5),
                ),
                egui::epaint::ColorMode::UV(_) => continue,
            },
            Shape::Circle(c) => (
                c.stroke.width,
                c.stroke.color,
                c.center + egui::vec2(c.radius, 0.0),
            ),
            _ => continue,
        };
        if width < CONTENT_LINE_WIDTH
            || colour.a() == 0
            || !clip.contains(at)
            || !figures.iter().any(|r| r.contains(at))
        {
            continue;
        }
        measured += 1;
        let bg = background_at(&shapes[..k], at, panel, figure);
        let fg = over(colour, bg);
        let ratio = contrast(fg, bg);
        if ratio < 3.0 {
            found.push(format!(
                "a {width}-point line: {fg:?} on {bg:?} is {ratio:.2}:1, needs 3:1"
            ));
        }
    }
    (measured, found)
}

/// The 3D figures are drawn by the GPU, not as egui shapes: this measures the 2D figures'
/// lines (docs/accessibility.md says what is known of the 3D colours).
#[test]
fn every_line_a_figure_draws_keeps_three_to_one_in_both_themes() {
    let mut problems = Vec::new();
    for dark in [false, true] {
        let figure = rotlab::widgets::color32(rotrender::Scene::themed(dark).background);
        // §3.5's drift chart with its renormalized runs drawn too.
        let views = RotlabApp::lesson_ids()
            .into_iter()
            .chain(["#cost?v=1&renormalize=true"]);
        for id in views {
            let mut h = app(id, [1280.0, 800.0], dark);
            show_whole_lesson(&mut h);
            let panel = h.ctx.global_style().visuals.panel_fill;
            let figures: Vec<egui::Rect> = h
                .query_all(By::new().role(egui::accesskit::Role::Figure))
                .map(|n| n.rect())
                .collect();
            let theme = if dark { "dark" } else { "light" };
            let (measured, faint) = faint_lines(h.output(), panel, figure, &figures);
            // §2.1 is drawn in 2D throughout: a test that found no line there measured nothing.
            if id == "rotation-2d" {
                assert!(
                    measured >= 20,
                    "{theme}: only {measured} lines measured in §2.1"
                );
            }
            let mut seen = std::collections::BTreeSet::new();
            for problem in faint {
                if seen.insert(problem.clone()) {
                    problems.push(format!("{id}, {theme}: {problem}"));
                }
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} lines of figures are too faint to see:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn every_text_keeps_its_contrast_in_both_themes() {
    let mut problems = Vec::new();
    for dark in [false, true] {
        let figure = rotlab::widgets::color32(rotrender::Scene::themed(dark).background);
        for id in RotlabApp::lesson_ids() {
            let mut h = app(id, [1280.0, 800.0], dark);
            show_whole_lesson(&mut h);
            let panel = h.ctx.global_style().visuals.panel_fill;
            let inactive: Vec<egui::Rect> = h
                .query_all(By::new().predicate(|n| n.is_disabled()))
                .map(|n| n.rect())
                .collect();
            let theme = if dark { "dark" } else { "light" };
            let mut seen = std::collections::BTreeSet::new();
            for problem in low_contrast_texts(h.output(), panel, figure, &inactive) {
                if seen.insert(problem.clone()) {
                    problems.push(format!("{id}, {theme}: {problem}"));
                }
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} texts are too faint to read:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// What identifies a control and its state keeps 3:1 (WCAG 1.4.11), from the visuals the app
/// sets, in both themes: slider rails and the boxes of checkboxes and radio buttons against the
/// panel, the mark drawn on a box against the box, text fields' outlines, and the focus
/// indicators (drawn in `selection.stroke`) against everything they are drawn on.
#[test]
fn controls_and_focus_keep_three_to_one_in_both_themes() {
    let mut faint = Vec::new();
    for dark in [false, true] {
        let h = app("rotation-2d", [800.0, 600.0], dark);
        let v = h.ctx.global_style().visuals.clone();
        let figure = rotlab::widgets::color32(rotrender::Scene::themed(dark).background);
        let field = v.text_edit_bg_color();
        let w = &v.widgets;
        let pairs = [
            (
                "a slider's rail and handle, a box",
                w.inactive.bg_fill,
                v.panel_fill,
            ),
            (
                "a control's outline",
                w.inactive.bg_stroke.color,
                v.panel_fill,
            ),
            (
                "a control's outline, inside",
                w.inactive.bg_stroke.color,
                field,
            ),
            (
                "a check mark on its box",
                w.inactive.fg_stroke.color,
                w.inactive.bg_fill,
            ),
            ("a hovered outline", w.hovered.bg_stroke.color, v.panel_fill),
            (
                "a hovered check mark",
                w.hovered.fg_stroke.color,
                w.hovered.bg_fill,
            ),
            (
                "a pressed check mark",
                w.active.fg_stroke.color,
                w.active.bg_fill,
            ),
            (
                "the focus ring on the panel",
                v.selection.stroke.color,
                v.panel_fill,
            ),
            ("the focus ring in a field", v.selection.stroke.color, field),
            (
                "the focus ring on a figure",
                v.selection.stroke.color,
                figure,
            ),
        ];
        for (what, fg, bg) in pairs {
            let ratio = contrast(fg, bg);
            if ratio < 3.0 {
                let theme = if dark { "dark" } else { "light" };
                faint.push(format!("{theme}: {what}: {fg:?} on {bg:?} is {ratio:.2}:1"));
            }
        }
        // The outline is drawn: a width of 0 would be no outline at all.
        assert!(
            w.inactive.bg_stroke.width >= 1.0,
            "{:?}",
            w.inactive.bg_stroke
        );
    }
    assert!(faint.is_empty(), "below 3:1:\n{}", faint.join("\n"));
}
