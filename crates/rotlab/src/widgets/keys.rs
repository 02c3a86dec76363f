//! The arrow keys of a widget that owns them while it has egui's focus: a figure turns its
//! view with them, a movable point moves. One reader, so both step the same way.

use egui::{Id, Key, Modifiers, Pos2, Rect, Ui};

/// Arrow presses this frame, as steps right (+) or left (−) and up (+) or down (−): `coarse`
/// without Shift, `fine` with it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Arrows {
    pub coarse: [i32; 2],
    pub fine: [i32; 2],
}

/// The arrow presses for widget `id`, which it takes from egui; `None` while it does not have
/// egui's focus. The arrows then stay with it instead of moving the focus, as a slider's do.
///
/// egui's focus, not `Response::has_focus`, which also asks that the canvas hold the page's
/// focus: in the browser the widget's element in the parallel DOM holds it, and hands its keys
/// to egui (parallel_dom/web.rs).
pub fn arrows(ui: &Ui, id: Id) -> Option<Arrows> {
    if !ui.memory(|m| m.has_focus(id)) {
        return None;
    }
    let filter = egui::EventFilter {
        horizontal_arrows: true,
        vertical_arrows: true,
        ..Default::default()
    };
    ui.memory_mut(|m| m.set_focus_lock_filter(id, filter));
    // Shift first: without Shift in the pattern, egui would match a shifted press too.
    Some(ui.input_mut(|i| {
        let mut steps = |modifiers| {
            let mut count = |key| i.count_and_consume_key(modifiers, key) as i32;
            let (left, right) = (count(Key::ArrowLeft), count(Key::ArrowRight));
            let (up, down) = (count(Key::ArrowUp), count(Key::ArrowDown));
            [right - left, up - down]
        };
        let fine = steps(Modifiers::SHIFT);
        let coarse = steps(Modifiers::NONE);
        Arrows { coarse, fine }
    }))
}

/// A thing the pointer drags on a figure (a point, a direction's handle), made a control of its
/// own at `at`: focusable, named `name`, and to a screen reader an application of kind `kind`
/// ("movable point") described by `value`. While it has the focus it draws a ring of `ring`
/// points around `at` and gets the arrow presses, as [`arrows`] gives them.
pub fn movable(
    ui: &mut Ui,
    id: Id,
    at: Pos2,
    ring: f32,
    name: &str,
    kind: &str,
    value: &str,
) -> Option<Arrows> {
    let rect = Rect::from_center_size(at, egui::vec2(2.0 * ring - 2.0, 2.0 * ring - 2.0));
    let response = ui.interact(rect, id, egui::Sense::focusable_noninteractive());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Group, true, name));
    ui.ctx().accesskit_node_builder(id, |node| {
        node.set_role(egui::accesskit::Role::Application);
        node.set_role_description(kind);
        node.set_description(value);
    });
    let arrows = arrows(ui, id)?;
    ui.painter()
        .circle_stroke(at, ring, ui.visuals().selection.stroke);
    Some(arrows)
}
