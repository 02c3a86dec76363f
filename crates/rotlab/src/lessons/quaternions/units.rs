//! The four basic units 1, i, j, k: their names, their products (from rotmath's Hamilton
//! product) and the 3×3 table the lesson draws them in.

use egui::{RichText, Ui};
use rotmath::Quat;

use crate::widgets::fmt_quat;

pub(super) const UNITS: [&str; 4] = ["1", "i", "j", "k"];

pub(super) const UNIT_NAMES: [&str; 3] = ["i", "j", "k"];

/// A 3×3 table of the units i, j, k: a corner label, the column units, the row units, and each
/// cell drawn by `cell(ui, row, column)` inside the same tinted frame.
pub(super) fn unit_table(
    ui: &mut Ui,
    id: &str,
    corner: &str,
    mut cell: impl FnMut(&mut Ui, usize, usize),
) {
    let unit = |name: &str| RichText::new(name).strong().monospace().size(17.0);
    egui::Grid::new(id)
        .spacing([4.0, 4.0])
        .min_col_width(44.0)
        .show(ui, |ui| {
            ui.label(RichText::new(corner).small().weak());
            for c in UNIT_NAMES {
                ui.label(unit(c));
            }
            ui.end_row();
            for (r, row_unit) in UNIT_NAMES.iter().enumerate() {
                ui.label(unit(row_unit));
                for c in 0..3 {
                    egui::Frame::new()
                        .fill(ui.visuals().faint_bg_color)
                        .inner_margin(egui::Margin::symmetric(10, 4))
                        .corner_radius(4.0)
                        .show(ui, |ui| cell(ui, r, c));
                }
                ui.end_row();
            }
        });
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
    let p = unit(r).mul(unit(c));
    let a = p.to_array();
    let s = (0..4).find(|&i| a[i] != 0.0).unwrap_or(0);
    (a[s].signum(), s)
}
