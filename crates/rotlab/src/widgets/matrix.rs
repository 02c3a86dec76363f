//! Matrices between square brackets, cells in the monospace font, columns optionally coloured
//! (a rotation matrix's columns are the images of x, y and z).

use egui::{Color32, RichText, Ui};

use super::color::axis_colors;
use super::format::fmt_fixed;
use super::table::TextTable;

/// Space between a matrix's columns (points).
const COLUMN_GAP: f32 = 12.0;
/// The smallest the cells are shrunk to when the width runs out (points).
const MIN_MONO_SIZE: f32 = 9.0;

/// Draws `rows` as a matrix between square brackets. `col_colors` colours each column
/// (a rotation matrix's columns are the images of x, y and z). Screen readers (and tests) read
/// the whole matrix as one node, "matrix: a, b, c; d, e, f; g, h, i", row by row.
///
/// The matrix never runs past the width available: where its cells do not fit at the
/// monospace size, they are drawn smaller (down to 9 points), as on a phone.
pub fn matrix(ui: &mut Ui, id_salt: &str, rows: &[Vec<String>], col_colors: Option<&[Color32]>) {
    let size = fitting_mono_size(ui, rows);
    super::with_mono_size(ui, size, |ui| {
        matrix_at_current_size(ui, id_salt, rows, col_colors);
    });
}

/// The monospace size at which `rows` fit the width available: the style's own size if they
/// fit at it.
fn fitting_mono_size(ui: &Ui, rows: &[Vec<String>]) -> f32 {
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
    let chars: usize = (0..columns)
        .map(|c| {
            rows.iter()
                .filter_map(|row| row.get(c))
                .map(|cell| cell.chars().count())
                .max()
                .unwrap_or(0)
        })
        .sum();
    if chars == 0 {
        return font.size;
    }
    let char_width = ui.ctx().fonts_mut(|f| f.glyph_width(&font, '0'));
    // The 8-point margins either side, the spacing between them and the table, the gaps between
    // columns, and a little slack for glyphs wider than a digit.
    let fixed = 16.0 + 2.0 * ui.spacing().item_spacing.x + COLUMN_GAP * (columns - 1) as f32 + 4.0;
    let text = chars as f32 * char_width * 1.03;
    let room = ui.available_width() - fixed;
    if text <= room || text <= 0.0 {
        font.size
    } else {
        (font.size * room / text).clamp(MIN_MONO_SIZE, font.size)
    }
}

fn matrix_at_current_size(
    ui: &mut Ui,
    id_salt: &str,
    rows: &[Vec<String>],
    col_colors: Option<&[Color32]>,
) {
    ui.horizontal(|ui| {
        ui.add_space(8.0);
        let cells = rows
            .iter()
            .map(|row| {
                row.iter()
                    .enumerate()
                    .map(|(c, cell)| {
                        let text = RichText::new(cell).monospace();
                        match col_colors.and_then(|cols| cols.get(c)) {
                            Some(color) => text.color(super::readable(ui, *color)).into(),
                            None => text.into(),
                        }
                    })
                    .collect()
            })
            .collect();
        let table = ui.add(
            TextTable::new(cells)
                .spacing([COLUMN_GAP, 2.0])
                .min_col_width(0.0),
        );
        ui.add_space(8.0);
        ui.interact(
            table.rect,
            ui.make_persistent_id(id_salt).with("matrix"),
            egui::Sense::hover(),
        )
        .widget_info(|| {
            // Built only when accessibility (or a test) asks for it.
            let spoken: Vec<String> = rows.iter().map(|row| row.join(", ")).collect();
            egui::WidgetInfo::labeled(
                egui::Role::Table,
                true,
                format!("matrix: {}", spoken.join("; ")),
            )
        });
        let r = table.rect.expand2(egui::vec2(5.0, 2.0));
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
