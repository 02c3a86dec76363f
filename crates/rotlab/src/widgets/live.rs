//! Polite live regions: text a screen reader says when it changes, without the focus moving
//! there (WCAG 4.1.3, status messages). Each is a node of its own with a fixed id, present
//! while it says nothing too, because a region that appears with its text is not announced by
//! every reader.

use egui::{Id, Rect, RichText, Sense, Ui};

/// An unseen live region `id` at the top left of `at`, saying `text` (nothing while empty).
pub fn live_region(ui: &Ui, id: Id, at: Rect, text: &str) {
    let node = ui.interact(
        Rect::from_min_size(at.min, egui::Vec2::ZERO),
        id,
        Sense::hover(),
    );
    node.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, text));
    polite(ui, id);
}

/// `text` as a label that is its own live region `id` (a verdict, a status): a screen reader
/// hears it once when it appears or changes. With no text the region stays, empty and unseen.
pub fn live_label(ui: &mut Ui, id: Id, text: Option<RichText>) {
    let Some(text) = text else {
        live_region(
            ui,
            id,
            Rect::from_min_size(ui.cursor().min, egui::Vec2::ZERO),
            "",
        );
        return;
    };
    let said = text.text().to_owned();
    let galley = egui::WidgetText::from(text).into_galley(
        ui,
        Some(egui::TextWrapMode::Wrap),
        ui.available_width(),
        egui::TextStyle::Body,
    );
    let (rect, _) = ui.allocate_exact_size(galley.size(), Sense::hover());
    ui.painter()
        .galley(rect.min, galley, ui.visuals().text_color());
    let node = ui.interact(rect, id, Sense::hover());
    node.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &said));
    polite(ui, id);
}

fn polite(ui: &Ui, id: Id) {
    ui.ctx().accesskit_node_builder(id, |node| {
        node.set_live(egui::accesskit::Live::Polite);
    });
}
