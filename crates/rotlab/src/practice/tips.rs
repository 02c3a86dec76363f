//! The answer that is dragged rather than typed: the tips of the two basis vectors on a 2D
//! plot, as in the 2D lesson's Figure 3. The answer's text is `x₁, y₁, x₂, y₂` (the images of
//! (1, 0) and (0, 1)), so it is read and checked like four typed numbers.

use egui::{Sense, Stroke, Ui};
use rotmath::Mat2;

use crate::widgets::{self, color32, letter_f, Plot2d};
use rotrender::colors;

/// Where both tips start: the identity.
pub const START: &str = "1, 0, 0, 1";

/// Shows the plot; returns the new answer text when a tip was dragged.
pub fn tips(ui: &mut Ui, label: &str, text: &str) -> Option<String> {
    let values = super::parse_numbers(if text.is_empty() { START } else { text }, 4)
        .unwrap_or_else(|_| vec![1.0, 0.0, 0.0, 1.0]);
    let (mut x, mut y) = ([values[0], values[1]], [values[2], values[3]]);
    ui.label(format!("{label}: drag the ringed tips."));
    let side = ui.available_width().min(300.0);
    let (plot, response) = Plot2d::new(ui, side, 2.0, Sense::drag(), label);
    let pick_id = response.id.with("tip");
    if response.drag_started() {
        if let Some(p) = response.interact_pointer_pos() {
            let (dx, dy) = (plot.to_screen(x).distance(p), plot.to_screen(y).distance(p));
            let pick: u8 = if dx.min(dy) > 30.0 {
                0
            } else if dx <= dy {
                1
            } else {
                2
            };
            ui.data_mut(|d| d.insert_temp(pick_id, pick));
        }
    }
    let mut changed = false;
    if response.dragged() {
        let pick: u8 = ui.data(|d| d.get_temp(pick_id).unwrap_or(0));
        if let Some(p) = response.interact_pointer_pos() {
            // Snapped to 0.05: the exercises' tolerance is wider than that.
            let w = plot
                .to_world(p)
                .map(|c| ((c * 20.0).round() / 20.0).clamp(-1.9, 1.9));
            match pick {
                1 => x = w,
                2 => y = w,
                _ => {}
            }
            changed = pick != 0;
        }
    }
    let painter = ui.painter_at(plot.rect);
    let faint = Stroke::new(1.0, ui.visuals().weak_text_color().gamma_multiply(0.35));
    plot.lattice(&painter, [1.0, 0.0], [0.0, 1.0], 2, faint);
    let m = Mat2::from_rows([[x[0], y[0]], [x[1], y[1]]]);
    letter_f(
        &plot,
        &painter,
        &Mat2::IDENTITY,
        Stroke::new(2.0, ui.visuals().weak_text_color()),
    );
    letter_f(
        &plot,
        &painter,
        &m,
        Stroke::new(3.0, color32(colors::VECTOR)),
    );
    plot.arrow(&painter, [0.0, 0.0], x, color32(colors::X), "x");
    plot.arrow(&painter, [0.0, 0.0], y, color32(colors::Y), "y");
    for tip in [x, y] {
        painter.circle_stroke(
            plot.to_screen(tip),
            7.0,
            Stroke::new(1.5, ui.visuals().text_color()),
        );
    }
    ui.label(format!(
        "image of (1, 0) = ({}, {}), image of (0, 1) = ({}, {})",
        widgets::fmt_fixed(x[0], 2),
        widgets::fmt_fixed(x[1], 2),
        widgets::fmt_fixed(y[0], 2),
        widgets::fmt_fixed(y[1], 2)
    ));
    changed.then(|| format!("{}, {}, {}, {}", x[0], x[1], y[0], y[1]))
}
