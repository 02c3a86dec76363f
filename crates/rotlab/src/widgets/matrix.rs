//! Matrices between square brackets, cells in the monospace font, columns optionally coloured
//! (a rotation matrix's columns are the images of x, y and z).

use egui::{Color32, RichText, Ui};

use super::colour::axis_colors;
use super::format::fmt_fixed;

/// Draws `rows` as a matrix between square brackets. `col_colors` colours each column
/// (a rotation matrix's columns are the images of x, y and z). Screen readers (and tests) read
/// the whole matrix as one node, "matrix: a, b, c; d, e, f; g, h, i", row by row.
pub fn matrix(ui: &mut Ui, id_salt: &str, rows: &[Vec<String>], col_colors: Option<&[Color32]>) {
    ui.horizontal(|ui| {
        ui.add_space(8.0);
        let grid = egui::Grid::new(id_salt)
            .spacing([12.0, 2.0])
            .min_col_width(0.0)
            .show(ui, |ui| {
                for row in rows {
                    for (c, cell) in row.iter().enumerate() {
                        let mut text = RichText::new(cell).monospace();
                        if let Some(color) = col_colors.and_then(|cols| cols.get(c)) {
                            text = text.color(*color);
                        }
                        ui.label(text);
                    }
                    ui.end_row();
                }
            });
        ui.add_space(8.0);
        let spoken = rows
            .iter()
            .map(|row| row.join(", "))
            .collect::<Vec<_>>()
            .join("; ");
        ui.interact(
            grid.response.rect,
            grid.response.id.with("matrix"),
            egui::Sense::hover(),
        )
        .widget_info(|| {
            egui::WidgetInfo::labeled(egui::Role::Table, true, format!("matrix: {spoken}"))
        });
        let r = grid.response.rect.expand2(egui::vec2(5.0, 2.0));
        let stroke = egui::Stroke::new(1.5, ui.visuals().text_color());
        for (edge, tip) in [(r.left(), r.left() + 5.0), (r.right(), r.right() - 5.0)] {
            ui.painter().line(
                vec![
                    egui::pos2(tip, r.top()),
                    egui::pos2(edge, r.top()),
                    egui::pos2(edge, r.bottom()),
                    egui::pos2(tip, r.bottom()),
                ],
                stroke,
            );
        }
    });
}

/// A numeric 2×2 matrix with columns coloured x, y.
pub fn matrix2(ui: &mut Ui, id_salt: &str, m: &rotmath::Mat2<f64>) {
    let rows: Vec<Vec<String>> = (0..2)
        .map(|r| (0..2).map(|c| fmt_fixed(m.get(r, c), 3)).collect())
        .collect();
    let [x, y, _] = axis_colors();
    matrix(ui, id_salt, &rows, Some(&[x, y]));
}

/// A numeric 3×3 matrix with columns coloured x, y, z.
pub fn matrix3(ui: &mut Ui, id_salt: &str, m: &rotmath::Mat3<f64>) {
    let rows: Vec<Vec<String>> = (0..3)
        .map(|r| (0..3).map(|c| fmt_fixed(m.get(r, c), 3)).collect())
        .collect();
    matrix(ui, id_salt, &rows, Some(&axis_colors()));
}
