//! A direction in 3D as a control of its own: the handle a figure lets the pointer drag over a
//! sphere, made focusable, named and moved by the arrow keys, so that a keyboard reaches what
//! a drag does. ← and → turn it about z (its azimuth), ↑ and ↓ tilt it towards +z or −z (its
//! elevation), 15° a press and 5° with Shift, each onto a multiple of the step.
//!
//! ```ignore
//! let at = figure.rect.min + egui::vec2(x, y); // where the figure draws the handle
//! if DirectionHandle::new("axis", &mut self.axis, at).show(ui) {
//!     // the axis moved
//! }
//! ```

use egui::{Pos2, Ui};

/// The keyboard handle of a direction drawn at a point of a figure.
#[must_use = "call .show(ui)"]
pub struct DirectionHandle<'a> {
    name: &'a str,
    direction: &'a mut [f64; 3],
    at: Pos2,
}

/// Degrees a press turns; Shift for the fine step.
const STEP_DEG: f64 = 15.0;
const FINE_STEP_DEG: f64 = 5.0;

impl<'a> DirectionHandle<'a> {
    /// The handle named `name` of `direction` (any nonzero length), drawn at `at`.
    pub fn new(name: &'a str, direction: &'a mut [f64; 3], at: Pos2) -> Self {
        Self {
            name,
            direction,
            at,
        }
    }

    /// Azimuth (about z, from +x) and elevation (from the xy plane) in degrees.
    fn angles(d: [f64; 3]) -> (f64, f64) {
        let [x, y, z] = d;
        let length = (x * x + y * y + z * z).sqrt();
        let elevation = (z / length).clamp(-1.0, 1.0).asin().to_degrees();
        (y.atan2(x).to_degrees(), elevation)
    }

    /// Adds the handle; returns whether the keys moved the direction this frame.
    pub fn show(self, ui: &mut Ui) -> bool {
        let id = ui.make_persistent_id(("direction handle", self.name));
        let (azimuth, elevation) = Self::angles(*self.direction);
        let value = format!(
            "points to {}: azimuth {}°, elevation {}°",
            super::fmt_point(*self.direction),
            super::fmt(azimuth.round()),
            super::fmt(elevation.round())
        );
        let kind = "movable direction";
        let Some(arrows) = super::keys::movable(ui, id, self.at, 13.0, self.name, kind, &value)
        else {
            return false;
        };
        let (mut az, mut el) = (azimuth, elevation);
        let mut moved = false;
        for ([right, up], step) in [(arrows.fine, FINE_STEP_DEG), (arrows.coarse, STEP_DEG)] {
            if right != 0 {
                az = ((az / step).round() + f64::from(right)) * step;
                moved = true;
            }
            if up != 0 {
                el = (((el / step).round() + f64::from(up)) * step).clamp(-90.0, 90.0);
                moved = true;
            }
        }
        if moved {
            let (az, el) = (az.to_radians(), el.to_radians());
            let round = |v: f64| (v * 1000.0).round() / 1000.0;
            *self.direction = [
                round(el.cos() * az.cos()),
                round(el.cos() * az.sin()),
                round(el.sin()),
            ];
        }
        moved
    }
}
