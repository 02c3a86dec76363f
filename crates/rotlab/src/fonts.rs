//! The fonts rotlab draws with: egui's own two, Ubuntu Light and Hack, with Hack as a fallback
//! for the symbols Ubuntu Light lacks, and all of it drawn unhinted.
//!
//! rotlab installs them itself rather than through egui's `default_fonts` feature, so that the
//! files it ships are the ones `build.rs` writes: egui's files without their TrueType hinting
//! and glyph names, which nothing here reads (every glyph is drawn unhinted). That is 59 kB
//! (Hack) and 108 kB (Ubuntu Light) less to download in the browser (docs/decisions.md,
//! "Fonts"); `tests/app/fonts.rs` checks that every outline, advance and character mapping is
//! egui's, and that the rest matches `egui::FontDefinitions::default()`.

use std::sync::Arc;

use egui::{FontData, FontDefinitions, FontFamily, FontTweak};

/// egui's Hack-Regular.ttf with its hinting and glyph names left out (`build.rs`).
pub const HACK_UNHINTED: &[u8] =
    include_bytes!(concat!(env!("OUT_DIR"), "/Hack-Regular-unhinted.ttf"));

/// egui's Ubuntu-Light.ttf with its hinting and glyph names left out (`build.rs`).
pub const UBUNTU_LIGHT_UNHINTED: &[u8] =
    include_bytes!(concat!(env!("OUT_DIR"), "/Ubuntu-Light-unhinted.ttf"));

/// egui's default font definitions (epaint's `FontDefinitions::default` with `default_fonts`),
/// with [`HACK_UNHINTED`] and [`UBUNTU_LIGHT_UNHINTED`] for egui's files, and Hack added as the proportional family's last fallback:
/// Ubuntu Light lacks arrows and some super- and subscripts the lessons use (→, ←, ⁻¹, ‖).
#[must_use]
pub fn definitions() -> FontDefinitions {
    let font = |bytes: &'static [u8]| Arc::new(FontData::from_static(bytes));
    let mut fonts = FontDefinitions::empty();
    fonts
        .font_data
        .insert("Hack".to_owned(), font(HACK_UNHINTED));
    fonts
        .font_data
        .insert("Ubuntu-Light".to_owned(), font(UBUNTU_LIGHT_UNHINTED));
    // `egui::special_emojis` (the Android, Apple, GitHub and Windows logos), at egui's scale.
    let icons = FontData::from_static(epaint_default_fonts::EGUI_ICONS).tweak(FontTweak {
        scale: 0.90,
        ..FontTweak::default()
    });
    fonts
        .font_data
        .insert("egui-icons".to_owned(), Arc::new(icons));

    let family = |names: &[&str]| names.iter().map(|&name| name.to_owned()).collect();
    fonts.families.insert(
        FontFamily::Monospace,
        family(&["Hack", "Ubuntu-Light", "egui-icons"]),
    );
    fonts.families.insert(
        FontFamily::Proportional,
        family(&["Ubuntu-Light", "egui-icons", "Hack"]),
    );
    fonts
}

/// Installs [`definitions`] and turns hinting off in every style.
///
/// Glyphs are drawn unhinted: running the fonts' TrueType hinting programs was over half of the
/// CPU time of a lesson's first frame (each size of each glyph is hinted once, and a lesson uses
/// many), and unhinted text differs only by a slightly softer stem at one pixel per point
/// Hack has no hinting left to run.
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
    ctx.all_styles_mut(|style| style.visuals.text_options.font_hinting = false);
}
