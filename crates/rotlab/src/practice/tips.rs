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
    let (x, y) = ([values[0], values[1]], [values[2], values[3]]);
    ui.label(format!("{label}: drag the ringed tips."));
    let side = ui.available_width().min(300.0);
    let (plot, response) = Plot2d::new(ui, side, 2.0, Sense::drag(), label);
    let mut tips = [x, y];
    // Snapped to 0.05: the exercises' tolerance is wider than that.
    let mut changed = plot.drag_points(ui, &response, &mut tips, 20.0, 1.9);
    for (tip, name) in tips.iter_mut().zip(["x-axis tip", "y-axis tip"]) {
        let value = widgets::fmt_tip(*tip);
        changed |= plot.key_handle(ui, name, tip, 0.05, 1.9, &value);
    }
    let [x, y] = tips;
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
