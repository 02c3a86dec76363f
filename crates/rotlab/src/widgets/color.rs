//! The app's colours: x red, y green, z blue (the same sRGB values as the 3D figures), a few
//! colours for things that are not axes, and the one conversion between egui's colours and the
//! renderer's.

use egui::Color32;
use rotrender::colors;

/// The x / y / z colour (index 0, 1, 2) as an egui colour.
#[must_use]
pub fn axis_color(i: usize) -> Color32 {
    color32(colors::AXES[i % 3])
}

/// The three axis colours, for a matrix whose columns are the images of x, y and z.
#[must_use]
pub fn axis_colors() -> [Color32; 3] {
    [axis_color(0), axis_color(1), axis_color(2)]
}

/// A renderer colour (sRGB floats, unmultiplied) as egui's.
#[must_use]
pub fn color32(c: [f32; 4]) -> Color32 {
    let b = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    Color32::from_rgba_unmultiplied(b(c[0]), b(c[1]), b(c[2]), b(c[3]))
}

/// An egui colour as the renderer's (the inverse of [`color32`]).
#[must_use]
pub fn rgba(c: Color32) -> [f32; 4] {
    c.to_srgba_unmultiplied().map(|v| f32::from(v) / 255.0)
}

/// `c` as text on `background`: the same hue, mixed toward black on a light background (toward
/// white on a dark one) just far enough for WCAG's 4.5:1, with a little to spare for rounding.
/// A colour that already has it comes back unchanged. Both are taken as opaque.
///
/// The axis colours are chosen for strokes (3:1), and green on white or blue on near-black is
/// too faint for small text: the labels and matrix entries drawn in them go through this.
#[must_use]
pub fn readable_on(c: Color32, background: Color32) -> Color32 {
    contrasting(c, background, 4.6)
}

/// `c` as a line or mark of a figure on `background`: as [`readable_on`], for WCAG's 3:1 for
/// graphical objects (1.4.11). Orange on white (2.5:1) comes back a darker orange.
#[must_use]
pub fn visible_on(c: Color32, background: Color32) -> Color32 {
    contrasting(c, background, 3.1)
}

/// `c` with `wanted`:1 on `background` ([`colors::with_contrast`], the figures' rule too).
fn contrasting(c: Color32, background: Color32, wanted: f32) -> Color32 {
    let opaque = |c: Color32| Color32::from_rgb(c.r(), c.g(), c.b());
    color32(colors::with_contrast(
        rgba(opaque(c)),
        rgba(opaque(background)),
        wanted,
    ))
}

/// `c` as text on this ui's panels and buttons ([`readable_on`] both fills of its theme).
#[must_use]
pub fn readable(ui: &egui::Ui, c: Color32) -> Color32 {
    let v = ui.visuals();
    readable_on(
        readable_on(c, v.panel_fill),
        v.widgets.inactive.weak_bg_fill,
    )
}

/// Colours for things that are not axes (never red, green or blue).
pub mod palette {
    use egui::Color32;
    pub const ORANGE: Color32 = Color32::from_rgb(240, 128, 16);
    pub const PURPLE: Color32 = Color32::from_rgb(148, 82, 222);
    pub const TEAL: Color32 = Color32::from_rgb(0, 160, 170);
    pub const PINK: Color32 = Color32::from_rgb(226, 72, 156);
    pub const BROWN: Color32 = Color32::from_rgb(150, 100, 50);
    pub const GRAY: Color32 = Color32::from_rgb(120, 120, 128);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_conversion_round_trips() {
        let c = Color32::from_rgba_unmultiplied(240, 128, 16, 200);
        assert_eq!(color32(rgba(c)), c);
        assert_eq!(rgba(Color32::WHITE), [1.0; 4]);
    }

    #[test]
    fn readable_keeps_what_is_readable_and_darkens_or_lightens_the_rest() {
        let white = Color32::WHITE;
        let black = Color32::BLACK;
        // Black on white is 21:1: kept.
        assert_eq!(readable_on(black, white), black);
        // #777777 on white is 4.48:1 (WCAG's own example): one step darker is enough.
        let grey = Color32::from_gray(0x77);
        let darker = readable_on(grey, white);
        assert!(darker.r() < 0x77 && darker.r() > 0x60, "{darker:?}");
        assert!(darker.r() == darker.g() && darker.g() == darker.b());
        // On black the same grey is 4.69:1, kept; a dark blue is lightened.
        assert_eq!(readable_on(grey, black), grey);
        let blue = Color32::from_rgb(20, 40, 160);
        let lighter = readable_on(blue, black);
        assert!(lighter.r() > 20 && lighter.b() > 160, "{lighter:?}");
        // White on white: mixed 18/32 of the way to black, grey 112 (0x70), the first step at
        // 4.6:1 (by hand: 17/32 gives grey 120, luminance 0.188, 4.3:1; 112 has 0.162, 5.0:1).
        assert_eq!(readable_on(white, white), Color32::from_gray(0x70));
    }

    #[test]
    fn visible_darkens_a_line_only_as_far_as_three_to_one() {
        let white = Color32::WHITE;
        assert_eq!(visible_on(Color32::BLACK, white), Color32::BLACK);
        // #767676 (4.54:1 on white) is kept as a line, where text needs no change either.
        assert_eq!(
            visible_on(Color32::from_gray(0x76), white),
            Color32::from_gray(0x76)
        );
        // The palette's orange on white is 2.5:1 (luminance 0.38, by hand): darkened, less
        // than text needs.
        let orange = palette::ORANGE;
        let line = visible_on(orange, white);
        let text = readable_on(orange, white);
        assert!(line != orange && line.r() > text.r(), "{line:?} {text:?}");
    }
}
