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
}
