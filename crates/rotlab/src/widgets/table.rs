//! A table of text laid out in one pass. egui's `Grid` learns its column widths by drawing
//! itself once unseen, and the first time it is shown it asks egui to run the whole frame again
//! (`request_discard`): on a lesson's first frame, and on the frame that first draws a block
//! below the fold, that doubled the work. A table whose cells
//! are all text knows their sizes before it places anything, so it needs no such pass.

use std::sync::Arc;

use egui::{emath::GuiRounding, Sense, WidgetText};
use egui::{Align2, FontSelection, Galley, Rect, Response, TextWrapMode, Ui, Vec2, Widget};

/// Rows of text cells in columns as wide as their widest cell, each cell left-aligned and
/// centred on its row, as in egui's `Grid` (same default spacing and minimum cell size). The
/// last column wraps when the width runs out; the others never do. Every cell is a [`egui::Label`],
/// so screen readers and tests read it as before.
///
/// ```ignore
/// ui.add(TextTable::new(vec![vec!["×".into(), "+".into()], vec!["9".into(), "6".into()]]).striped(true));
/// ```
#[must_use = "add it with `ui.add(table)`"]
pub struct TextTable {
    rows: Vec<Vec<WidgetText>>,
    spacing: Option<Vec2>,
    min_col_width: Option<f32>,
    striped: bool,
}

impl TextTable {
    /// A table of `rows`; a row may be shorter than the others.
    pub fn new(rows: Vec<Vec<WidgetText>>) -> Self {
        Self {
            rows,
            spacing: None,
            min_col_width: None,
            striped: false,
        }
    }

    /// The gaps between columns (x) and rows (y), in points; the style's item spacing if unset.
    #[inline]
    pub fn spacing(mut self, spacing: impl Into<Vec2>) -> Self {
        self.spacing = Some(spacing.into());
        self
    }

    /// The narrowest a column may be, in points; the style's interact width if unset.
    #[inline]
    pub fn min_col_width(mut self, width: f32) -> Self {
        self.min_col_width = Some(width);
        self
    }

    /// Tints every second row, as `Grid::striped` does.
    #[inline]
    pub fn striped(mut self, striped: bool) -> Self {
        self.striped = striped;
        self
    }
}

impl Widget for TextTable {
    fn ui(self, ui: &mut Ui) -> Response {
        let spacing = self.spacing.unwrap_or(ui.spacing().item_spacing);
        let min_cell = Vec2::new(
            self.min_col_width.unwrap_or(ui.spacing().interact_size.x),
            ui.spacing().interact_size.y,
        );
        let columns = self.rows.iter().map(Vec::len).max().unwrap_or(0);
        let (galleys, widths) = measure(ui, self.rows, columns, spacing.x, min_cell.x);
        let heights: Vec<f32> = galleys
            .iter()
            .map(|row| row.iter().fold(min_cell.y, |h, g| h.max(g.size().y)))
            .collect();
        let gaps = |n: usize| n.saturating_sub(1) as f32;
        let size = Vec2::new(
            widths.iter().sum::<f32>() + spacing.x * gaps(columns),
            heights.iter().sum::<f32>() + spacing.y * gaps(heights.len()),
        );
        // Drawn in full even when scrolled out of view, as a Grid is: screen readers (and tests)
        // read the whole lesson.
        let (rect, response) = ui.allocate_exact_size(size, Sense::hover());

        let mut top = rect.top();
        for (r, (row, height)) in galleys.into_iter().zip(&heights).enumerate() {
            let row_rect =
                Rect::from_min_size(egui::pos2(rect.left(), top), Vec2::new(size.x, *height));
            if self.striped && r % 2 == 1 {
                // Where Grid paints its stripe: the row, half the gap above and below, 2 points
                // either side.
                let stripe = row_rect.expand2(Vec2::new(2.0, 0.5 * spacing.y));
                ui.painter()
                    .rect_filled(stripe, 2.0, ui.visuals().faint_bg_color);
            }
            let mut left = rect.left();
            for (galley, width) in row.into_iter().zip(&widths) {
                let cell = Rect::from_min_size(egui::pos2(left, top), Vec2::new(*width, *height));
                let at = Align2::LEFT_CENTER.align_size_within_rect(galley.size(), cell);
                ui.place(at.round_ui(), egui::Label::new(galley));
                left += width + spacing.x;
            }
            top += height + spacing.y;
        }
        response
    }
}

/// Lays out every cell: all but the last column on one line each, then the last column within
/// the width that is left (at least `min_width`). Returns the cells and each column's width.
fn measure(
    ui: &Ui,
    rows: Vec<Vec<WidgetText>>,
    columns: usize,
    gap: f32,
    min_width: f32,
) -> (Vec<Vec<Arc<Galley>>>, Vec<f32>) {
    let lay_out = |text: WidgetText, wrap, width| {
        text.into_galley(ui, Some(wrap), width, FontSelection::Default)
    };
    let mut widths = vec![min_width; columns];
    let mut galleys: Vec<Vec<Arc<Galley>>> = Vec::with_capacity(rows.len());
    let mut last: Vec<Option<WidgetText>> = Vec::with_capacity(rows.len());
    for mut row in rows {
        let tail = (row.len() == columns).then(|| row.pop()).flatten();
        let laid: Vec<Arc<Galley>> = row
            .into_iter()
            .map(|text| lay_out(text, TextWrapMode::Extend, f32::INFINITY))
            .collect();
        for (w, g) in widths.iter_mut().zip(&laid) {
            *w = w.max(g.size().x);
        }
        galleys.push(laid);
        last.push(tail);
    }
    let lead = columns.saturating_sub(1);
    let used: f32 = widths[..lead].iter().map(|w| w + gap).sum();
    let room = (ui.available_width() - used).max(min_width);
    for (row, tail) in galleys.iter_mut().zip(last) {
        if let Some(text) = tail {
            let galley = lay_out(text, TextWrapMode::Wrap, room);
            widths[lead] = widths[lead].max(galley.size().x);
            row.push(galley);
        }
    }
    (galleys, widths)
}

#[cfg(test)]
mod tests {
    use super::TextTable;
    use egui::{vec2, Context, RawInput, Rect, WidgetText};

    /// Runs one frame of a 600×400 window holding `table`; returns the table's rectangle and
    /// how many passes the frame took.
    fn frame(ctx: &Context, table: impl Fn() -> TextTable) -> (Rect, u64) {
        let before = ctx.cumulative_pass_nr();
        let mut rect = Rect::NOTHING;
        let input = RawInput {
            screen_rect: Some(Rect::from_min_size(egui::Pos2::ZERO, vec2(600.0, 400.0))),
            ..Default::default()
        };
        let mut output = ctx.run_ui(input, |ui| rect = ui.add(table()).rect);
        output.textures_delta.clear(); // nothing draws here
        (rect, ctx.cumulative_pass_nr() - before)
    }

    fn texts(rows: &[&[&str]]) -> Vec<Vec<WidgetText>> {
        rows.iter()
            .map(|row| row.iter().map(|t| WidgetText::from(*t)).collect())
            .collect()
    }

    #[test]
    fn a_new_table_takes_one_pass_where_a_new_grid_takes_two() {
        let ctx = Context::default();
        let rows: &[&[&str]] = &[&["a", "bb"], &["ccc", "d"]];
        let (_, passes) = frame(&ctx, || TextTable::new(texts(rows)));
        assert_eq!(passes, 1);
        // The measure that makes this test able to fail: the Grid it replaces.
        let before = ctx.cumulative_pass_nr();
        let mut output = ctx.run_ui(RawInput::default(), |ui| {
            egui::Grid::new("grid").show(ui, |ui| ui.label("a"));
        });
        output.textures_delta.clear();
        assert_eq!(ctx.cumulative_pass_nr() - before, 2);
    }

    #[test]
    fn columns_are_as_wide_as_their_widest_cell_and_rows_as_tall_as_the_style_asks() {
        let ctx = Context::default();
        let one = |t: &'static str| {
            let (rect, _) = frame(&ctx, || TextTable::new(texts(&[&[t]])).min_col_width(0.0));
            rect.size()
        };
        let (wide, narrow) = (one("wwwwwwww"), one("i"));
        let (rect, _) = frame(&ctx, || {
            TextTable::new(texts(&[&["i", "wwwwwwww"], &["wwwwwwww", "i"]]))
                .min_col_width(0.0)
                .spacing([10.0, 3.0])
        });
        assert!(narrow.x < wide.x);
        assert!(
            (rect.width() - (2.0 * wide.x + 10.0)).abs() < 0.01,
            "{rect:?}"
        );
        // egui's default interact height (18 points) is taller than a line of body text.
        let row = wide.y.max(18.0);
        assert!((rect.height() - (2.0 * row + 3.0)).abs() < 0.01, "{rect:?}");
    }

    #[test]
    fn the_last_column_wraps_within_the_width_left() {
        let ctx = Context::default();
        let long =
            "a long sentence that cannot fit on one line of a 600-point window, not even when \
                    its words are short, because it goes on and on";
        let (one_line, _) = frame(&ctx, || TextTable::new(texts(&[&["key", "short"]])));
        let (rect, _) = frame(&ctx, || TextTable::new(texts(&[&["key", long]])));
        assert!(rect.right() <= 600.0, "{rect:?}");
        assert!(
            rect.height() > one_line.height() + 5.0,
            "not wrapped: {rect:?}"
        );
    }
}
