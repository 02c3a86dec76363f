//! The four basic units 1, i, j, k: their names, their products (from rotmath's Hamilton
//! product) and the 3×3 table the lesson draws them in.

use egui::{FontId, RichText, Ui};
use rotmath::Quat;

use crate::widgets::fmt_quat;

pub(super) const UNITS: [&str; 4] = ["1", "i", "j", "k"];

/// The size of the units and products in the multiplication table (points).
pub(super) const UNIT_SIZE: f32 = 17.0;

pub(super) const UNIT_NAMES: [&str; 3] = ["i", "j", "k"];

/// A 3×3 table of the units i, j, k: a corner label, the column units, the row units, and each
/// cell drawn by `cell(ui, row, column)` inside the same tinted frame. Its cells hold one or two
/// characters of a 17-point unit, so it is laid out by hand at a size known before anything is
/// drawn: an `egui::Grid` would run the lesson's first frame twice to measure it.
pub(super) fn unit_table(ui: &mut Ui, corner: &str, mut cell: impl FnMut(&mut Ui, usize, usize)) {
    const GAP: f32 = 4.0;
    const MARGIN: egui::Vec2 = egui::vec2(10.0, 4.0);
    let unit = |name: &str| RichText::new(name).strong().monospace().size(UNIT_SIZE);
    let corner = egui::WidgetText::from(RichText::new(corner).small().weak()).into_galley(
        ui,
        Some(egui::TextWrapMode::Extend),
        f32::INFINITY,
        egui::FontSelection::Default,
    );
    // Wide enough for "−1" in the frame's margins, as tall as a line of the unit.
    let unit_row = ui.fonts_mut(|f| f.row_height(&FontId::monospace(UNIT_SIZE)));
    let size = egui::vec2(44.0, unit_row + 2.0 * MARGIN.y);
    let first_column = size.x.max(corner.size().x);
    let (rect, _) = ui.allocate_exact_size(
        egui::vec2(
            first_column + 3.0 * (size.x + GAP),
            4.0 * size.y + 3.0 * GAP,
        ),
        egui::Sense::hover(),
    );
    // Row and column 0 hold the units' names; cell (r, c) of the products is at (r + 1, c + 1).
    let at = |r: usize, c: usize| {
        let left = if c == 0 {
            rect.left()
        } else {
            rect.left() + first_column + GAP + (c - 1) as f32 * (size.x + GAP)
        };
        let width = if c == 0 { first_column } else { size.x };
        egui::Rect::from_min_size(
            egui::pos2(left, rect.top() + r as f32 * (size.y + GAP)),
            egui::vec2(width, size.y),
        )
    };
    let in_cell = |ui: &mut Ui, rect: egui::Rect| {
        let layout = egui::Layout::left_to_right(egui::Align::Center);
        ui.new_child(egui::UiBuilder::new().max_rect(rect).layout(layout))
    };
    in_cell(ui, at(0, 0)).label(corner);
    for (i, name) in UNIT_NAMES.iter().enumerate() {
        in_cell(ui, at(0, i + 1)).label(unit(name));
        in_cell(ui, at(i + 1, 0)).label(unit(name));
    }
    for r in 0..3 {
        for c in 0..3 {
            let frame = at(r + 1, c + 1);
            ui.painter()
                .rect_filled(frame, 4.0, ui.visuals().faint_bg_color);
            cell(&mut in_cell(ui, frame.shrink2(MARGIN)), r, c);
        }
    }
}

pub(super) fn q(a: [f64; 4]) -> Quat<f64> {
    Quat::from_array(a)
}

pub(super) fn unit(i: usize) -> Quat<f64> {
    [Quat::IDENTITY, Quat::I, Quat::J, Quat::K][i.min(3)]
}

/// `±1`, `±i`, … for a quaternion that is a signed unit.
pub(super) fn unit_text(p: Quat<f64>) -> String {
    for (i, name) in UNITS.iter().enumerate() {
        let c = p.to_array()[i];
        if c == 1.0 {
            return (*name).to_owned();
        }
        if c == -1.0 {
            return format!("−{name}");
        }
    }
    fmt_quat(p)
}

/// The product of two basic units as (sign, index of the unit) — from the Hamilton product.
pub(super) fn unit_product(r: usize, c: usize) -> (f64, usize) {
    let p = unit(r).mul_quat(unit(c));
    let a = p.to_array();
    let s = (0..4).find(|&i| a[i] != 0.0).unwrap_or(0);
    (a[s].signum(), s)
}
