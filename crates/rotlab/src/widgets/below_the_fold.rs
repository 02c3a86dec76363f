//! Laying out less on a lesson's first frame. egui lays out all of a scroll area, seen or not,
//! and the first time a text is laid out it is shaped, broken into lines and its new glyphs are
//! drawn into the atlas: on the web that was most of the app's first frame (rotation-2d is over
//! three screens tall). On the frame a lesson first appears, a
//! block that starts below the visible part is skipped, its place held by the height it had when
//! last drawn (or an estimate), and the next frame, asked for at once, draws it. What is in view
//! is the same either way; only the scroll bar's length may differ for one frame.

use egui::{AsIdSalt, Id, Ui};

/// The place held for a block not drawn before (points): about a paragraph and a figure.
const UNSEEN_HEIGHT: f32 = 300.0;

/// Draws `add_contents` and returns what it returns, except on a lesson's `first_frame` when the
/// block would start below the visible part of `ui`: then it holds the block's place, asks for
/// another frame and returns `None`. `id_salt` names the block among its siblings (its height is
/// remembered under it).
///
/// ```ignore
/// below_the_fold(ui, cx.first_frame, "composition", |ui| self.composition(ui));
/// ```
pub fn below_the_fold<R>(
    ui: &mut Ui,
    first_frame: bool,
    id_salt: impl AsIdSalt,
    add_contents: impl FnOnce(&mut Ui) -> R,
) -> Option<R> {
    // The generic part is only this shell: each lesson block is its own instance of it, and
    // the bookkeeping either side is one function for all of them.
    let block = Block::begin(ui, first_frame, ui.make_persistent_id(id_salt))?;
    let inner = add_contents(ui);
    block.end(ui);
    Some(inner)
}

/// A block being drawn: where it started, to remember its height.
struct Block {
    id: Id,
    top: f32,
}

impl Block {
    /// `None` when the block is skipped: its place is held and another frame asked for.
    fn begin(ui: &mut Ui, first_frame: bool, id: Id) -> Option<Self> {
        let top = ui.cursor().top();
        if first_frame && top > ui.clip_rect().bottom() {
            // The height remembered is the cursor's move, which includes the spacing after
            // the block; allocating adds that spacing again.
            let height = ui
                .data(|d| d.get_temp::<f32>(id))
                .map_or(UNSEEN_HEIGHT, |h| {
                    (h - ui.spacing().item_spacing.y).max(0.0)
                });
            ui.allocate_space(egui::vec2(ui.available_width(), height));
            ui.ctx().request_repaint();
            return None;
        }
        Some(Self { id, top })
    }

    fn end(self, ui: &mut Ui) {
        let height = ui.cursor().top() - self.top;
        ui.data_mut(|d| d.insert_temp(self.id, height));
    }
}

#[cfg(test)]
mod tests {
    use super::below_the_fold;
    use egui::{vec2, Context, RawInput, Rect};

    /// One frame of a 400-point-tall window: `lead` points of content, then the block under
    /// test (120 points). Returns whether the block ran, where the frame's content ended, and
    /// whether another frame was asked for.
    fn frame(ctx: &Context, lead: f32, first_frame: bool) -> (bool, f32, bool) {
        let mut ran = false;
        let mut bottom = 0.0;
        let input = RawInput {
            screen_rect: Some(Rect::from_min_size(egui::Pos2::ZERO, vec2(600.0, 400.0))),
            ..Default::default()
        };
        let mut output = ctx.run_ui(input, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.allocate_space(vec2(100.0, lead));
                below_the_fold(ui, first_frame, "block", |ui| {
                    ran = true;
                    ui.allocate_space(vec2(100.0, 120.0));
                });
                bottom = ui.cursor().top();
            });
        });
        output.textures_delta.clear(); // no renderer here
        let repaint = output
            .viewport_output
            .values()
            .any(|v| v.repaint_delay.is_zero());
        (ran, bottom, repaint)
    }

    #[test]
    fn a_block_below_the_view_waits_one_frame_then_keeps_its_place() {
        let ctx = Context::default();
        // First frame: skipped, the estimate held, the next frame asked for.
        let (ran, unseen_bottom, repaint) = frame(&ctx, 1000.0, true);
        assert!(
            !ran,
            "a block 1000 points down in a 400-point window ran on the first frame"
        );
        assert!(
            repaint,
            "a skipped block must ask for the frame that draws it"
        );
        // Later frames draw it (and remember its height)...
        let (ran, drawn_bottom, _) = frame(&ctx, 1000.0, false);
        assert!(ran);
        assert!(
            drawn_bottom < unseen_bottom,
            "120 points drawn, 300 estimated"
        );
        // ...so the next first frame (the lesson opened again) holds exactly that height.
        let (ran, held_bottom, _) = frame(&ctx, 1000.0, true);
        assert!(!ran);
        assert_eq!(held_bottom, drawn_bottom);
    }

    #[test]
    fn a_block_in_view_is_drawn_on_the_first_frame() {
        let (ran, _, _) = frame(&Context::default(), 200.0, true);
        assert!(
            ran,
            "a block 200 points down in a 400-point window must be drawn at once"
        );
    }
}
