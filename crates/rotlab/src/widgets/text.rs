//! Text pieces shared by the lessons: formulas (with raised superscripts), notes, section
//! headings, key–value rows, errors, badges, and the "essay says / in fact" box.

use egui::{Color32, FontId, Response, RichText, Ui};

use super::table::TextTable;

/// An inline message in the error colour.
/// Messages from rotmath may contain `ᵀ`, which no bundled font has: it is written `^T`.
pub fn inline_error(ui: &mut Ui, msg: &str) {
    let msg = msg.replace('ᵀ', "^T");
    ui.label(RichText::new(msg).color(ui.visuals().error_fg_color));
}

/// [`inline_error`] for a message that may be absent.
pub fn field_message(ui: &mut Ui, message: &Option<String>) {
    if let Some(msg) = message {
        inline_error(ui, msg);
    }
}

/// A formula in the monospace font (which, unlike the body font, has ⁻, ‖, → and ∈), with
/// `^{…}` drawn as a raised superscript (for ᵀ, which no bundled font has).
pub fn math(ui: &mut Ui, text: &str) -> Response {
    math_sized(ui, text, 15.0, None)
}

/// [`math`] at a given size and colour.
pub fn math_sized(ui: &mut Ui, text: &str, size: f32, color: Option<Color32>) -> Response {
    let color = color.map_or_else(|| ui.visuals().text_color(), |c| super::readable(ui, c));
    let mut job = egui::text::LayoutJob::default();
    let normal = egui::TextFormat {
        font_id: FontId::monospace(size),
        color,
        ..Default::default()
    };
    let sup = egui::TextFormat {
        font_id: FontId::monospace(size * 0.7),
        color,
        valign: egui::Align::TOP,
        ..Default::default()
    };
    let mut rest = text;
    while let Some(start) = rest.find("^{") {
        job.append(&rest[..start], 0.0, normal.clone());
        let after = &rest[start + 2..];
        let end = after.find('}').unwrap_or(after.len());
        job.append(&after[..end], 0.0, sup.clone());
        rest = after.get(end + 1..).unwrap_or("");
    }
    job.append(rest, 0.0, normal);
    ui.label(job)
}

/// Runs `add` with the monospace text style at `size` points (to fit a matrix on a phone).
pub fn with_mono_size<R>(ui: &mut Ui, size: f32, add: impl FnOnce(&mut Ui) -> R) -> R {
    ui.scope(|ui| {
        ui.style_mut()
            .text_styles
            .insert(egui::TextStyle::Monospace, FontId::monospace(size));
        add(ui)
    })
    .inner
}

/// Rows of `key  value` that wrap onto two lines when the width runs out.
pub fn kv_rows(ui: &mut Ui, narrow: bool, rows: &[(String, String)]) {
    if narrow {
        for (k, v) in rows {
            ui.horizontal_wrapped(|ui| {
                ui.label(k);
                ui.label(RichText::new(v).monospace());
            });
        }
    } else {
        let cells = rows
            .iter()
            .map(|(k, v)| vec![k.into(), RichText::new(v).monospace().into()])
            .collect();
        ui.add(TextTable::new(cells).spacing([12.0, 4.0]));
    }
}

/// A one-line note in a weak colour.
pub fn note(ui: &mut Ui, msg: &str) {
    ui.label(RichText::new(msg).weak());
}

/// A section heading inside a lesson (level 2, under the lesson's title), with space before and
/// after it.
pub fn section(ui: &mut Ui, title: &str) {
    ui.add_space(10.0);
    heading(ui, section_title(title), 2);
    ui.add_space(2.0);
}

/// Text that is a heading: drawn as a label, and a heading of `level` (1 for a page's title) in
/// the accessibility tree, so a screen reader can list the headings and jump between them.
pub fn heading(ui: &mut Ui, text: impl Into<egui::WidgetText>, level: usize) -> Response {
    let response = ui.label(text);
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_role(egui::accesskit::Role::Heading);
        node.set_level(level);
    });
    response
}

/// A section heading's text: every lesson's sections are titled at one size (each size of
/// type is its own set of glyphs to draw, and one more on the first screen costs its start).
#[must_use]
pub fn section_title(title: &str) -> RichText {
    RichText::new(title).strong().size(18.0)
}

/// "The essay says … / In fact …": a correction, with where to read the proof. Outlined, not
/// filled, as the errata page's cards are (a fill barely visible, costly to a software renderer).
pub fn erratum(ui: &mut Ui, essay_says: &str, in_fact: &str) {
    correction(ui, essay_says, in_fact, "Proof and test: docs/errata.md");
}

/// A correction no test can check (history, other programs' documentation), with its source.
pub fn erratum_from_sources(ui: &mut Ui, essay_says: &str, in_fact: &str, source: &str) {
    correction(
        ui,
        essay_says,
        in_fact,
        &format!("No test: a question of record. Source: {source}"),
    );
}

fn correction(ui: &mut Ui, essay_says: &str, in_fact: &str, evidence: &str) {
    egui::Frame::new()
        .stroke(egui::Stroke::new(1.0, ui.visuals().warn_fg_color))
        .corner_radius(6.0)
        .inner_margin(8.0)
        .show(ui, |ui| {
            ui.label(
                RichText::new("The essay says")
                    .strong()
                    .color(ui.visuals().warn_fg_color),
            );
            ui.label(RichText::new(essay_says).italics());
            ui.label(RichText::new("In fact").strong());
            ui.label(in_fact);
            ui.label(RichText::new(evidence).small().weak());
        });
}

/// A short badge, e.g. "rotation" or "shear".
pub fn badge(ui: &mut Ui, text: &str, color: Color32) {
    let fill = color.gamma_multiply(0.18);
    // The text on the tint over the panel, kept readable there.
    let under = ui.visuals().panel_fill;
    let keep = 1.0 - f32::from(fill.a()) / 255.0;
    let mix = |t: u8, b: u8| (f32::from(t) + f32::from(b) * keep).round().min(255.0) as u8;
    let tinted = Color32::from_rgb(
        mix(fill.r(), under.r()),
        mix(fill.g(), under.g()),
        mix(fill.b(), under.b()),
    );
    let text_color = super::readable_on(color, tinted);
    egui::Frame::new()
        .fill(fill)
        .stroke(egui::Stroke::new(1.0, color))
        .corner_radius(10.0)
        .inner_margin(egui::Margin::symmetric(8, 2))
        .show(ui, |ui| {
            ui.label(RichText::new(text).color(text_color).strong());
        });
}

/// The conventions every 3D page uses, stated once (the basis page shows it in full; the other
/// pages link to it with [`conventions_link`]).
pub const CONVENTIONS: &str = "Right-handed axes: x the right wing, y the nose (forward), z up. \
    Column vectors, v' = M v, so a matrix's columns are where x, y and z go. Rotations are active: \
    they move the arrows, the axes stay. A positive angle turns anticlockwise as seen looking down \
    the axis towards the origin, so a positive yaw (about z) swings the nose to the left.";

/// The conventions box.
pub fn conventions(ui: &mut Ui) {
    egui::Frame::new()
        .fill(ui.visuals().faint_bg_color)
        .corner_radius(6.0)
        .inner_margin(8.0)
        .show(ui, |ui| {
            ui.label(RichText::new("Conventions used on every page").strong());
            ui.label(CONVENTIONS);
        });
}

/// A one-line reminder of the conventions with a button that opens the basis page, where they
/// are stated in full. Returns true when the button was clicked.
pub fn conventions_link(ui: &mut Ui) -> bool {
    ui.horizontal_wrapped(|ui| {
        ui.label(
            RichText::new(
                "Right-handed, column vectors (v' = M v), active rotations, z up, y the nose.",
            )
            .weak(),
        );
        ui.button("Conventions")
            .on_hover_text(CONVENTIONS)
            .clicked()
    })
    .inner
}
