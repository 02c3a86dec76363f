//! Number fields: one type for a typed number, one for an angle (slider and field), both
//! refusing NaN and ∞ and keeping the last good value. Builders in egui's style:
//!
//! ```ignore
//! if NumberField::new(&mut t, "t").prefix("t = ").speed(0.005).range(0.0..=1.0).show(ui).rejected() { … }
//! AngleField::new(&mut theta_deg, "θ", -180.0..=180.0).show(ui);
//! ```

use std::ops::RangeInclusive;

use egui::{RichText, Ui};
use rotmath::EulerOrder;

use super::color::{axis_color, readable};

/// What a field did this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edit {
    /// Nothing changed.
    Same,
    /// A new, finite value.
    Changed,
    /// A NaN or infinite value was typed: the previous value was put back.
    Rejected,
}

impl Edit {
    #[must_use]
    pub fn changed(self) -> bool {
        self == Edit::Changed
    }

    #[must_use]
    pub fn rejected(self) -> bool {
        self == Edit::Rejected
    }

    /// Keeps a field's message up to date: [`NOT_A_NUMBER`] after a rejection, cleared by a
    /// good change, left as it was otherwise.
    pub fn update_message(self, message: &mut Option<String>) {
        match self {
            Edit::Rejected => *message = Some(NOT_A_NUMBER.to_owned()),
            Edit::Changed => *message = None,
            Edit::Same => {}
        }
    }

    /// Combines the outcomes of several fields (any rejection wins, then any change).
    #[must_use]
    pub fn or(self, other: Edit) -> Edit {
        match (self, other) {
            (Edit::Rejected, _) | (_, Edit::Rejected) => Edit::Rejected,
            (Edit::Changed, _) | (_, Edit::Changed) => Edit::Changed,
            _ => Edit::Same,
        }
    }
}

/// The message shown when a field refused a NaN or ∞.
pub const NOT_A_NUMBER: &str =
    "That is not a finite number (NaN and ∞ are refused); the previous value is kept.";

/// The largest magnitude a field takes (when it has no range of its own): far beyond any
/// figure, and small enough that what the lessons compute from a few typed numbers (a
/// determinant, |q|², a Hamilton product) stays finite. 1e308 typed into a coordinate gave
/// det M = −∞ before (found by tests/app/random_input).
pub const MAX_MAGNITUDE: f64 = 1e12;

/// Puts `old` back when `value` is not finite; otherwise clamps it into `range`, or to
/// ±[`MAX_MAGNITUDE`] without one.
fn settle(value: &mut f64, old: f64, range: Option<&RangeInclusive<f64>>, changed: bool) -> Edit {
    if !value.is_finite() {
        *value = old;
        return Edit::Rejected;
    }
    let (lo, hi) = range.map_or((-MAX_MAGNITUDE, MAX_MAGNITUDE), |r| (*r.start(), *r.end()));
    *value = value.clamp(lo, hi);
    if changed && *value != old {
        Edit::Changed
    } else {
        Edit::Same
    }
}

/// A typed number (egui's DragValue: drag it, or click and type) with an accessible name.
#[must_use = "call .show(ui)"]
pub struct NumberField<'a> {
    value: &'a mut f64,
    name: &'a str,
    label: bool,
    prefix: &'a str,
    speed: f64,
    max_decimals: usize,
    range: Option<RangeInclusive<f64>>,
}

impl<'a> NumberField<'a> {
    /// A field named `name` (its accessible name and tooltip), speed 0.01, up to 6 decimals.
    pub fn new(value: &'a mut f64, name: &'a str) -> Self {
        Self {
            value,
            name,
            label: false,
            prefix: "",
            speed: 0.01,
            max_decimals: 6,
            range: None,
        }
    }

    /// Shows the name as a label in front of the field.
    pub fn label(mut self) -> Self {
        self.label = true;
        self
    }

    /// Text inside the field, before the number (e.g. "t = ").
    pub fn prefix(mut self, prefix: &'a str) -> Self {
        self.prefix = prefix;
        self
    }

    /// How much the value changes per point dragged.
    pub fn speed(mut self, speed: f64) -> Self {
        self.speed = speed;
        self
    }

    pub fn max_decimals(mut self, max_decimals: usize) -> Self {
        self.max_decimals = max_decimals;
        self
    }

    /// Clamps the value into `range` (after the NaN check: egui would clamp a NaN to the
    /// range's end, and then it could not be told apart from a real value).
    pub fn range(mut self, range: RangeInclusive<f64>) -> Self {
        self.range = Some(range);
        self
    }

    pub fn show(self, ui: &mut Ui) -> Edit {
        let old = *self.value;
        let drag = egui::DragValue::new(self.value)
            .speed(self.speed)
            .max_decimals(self.max_decimals)
            .prefix(self.prefix);
        let response = if self.label {
            let label = ui.label(self.name).id;
            ui.add(drag).labelled_by(label)
        } else {
            ui.add(drag)
                .accessible_name(self.name)
                .on_hover_text(self.name)
        };
        settle(self.value, old, self.range.as_ref(), response.changed())
    }
}

/// An angle in degrees: its name, a slider and a typed field in a row. The field's accessible
/// name is `name`, the slider's "`name` slider".
#[must_use = "call .show(ui)"]
pub struct AngleField<'a> {
    degrees: &'a mut f64,
    name: &'a str,
    range: RangeInclusive<f64>,
    max_decimals: usize,
}

impl<'a> AngleField<'a> {
    /// An angle over `range` degrees, typed with up to 2 decimals.
    pub fn new(degrees: &'a mut f64, name: &'a str, range: RangeInclusive<f64>) -> Self {
        Self {
            degrees,
            name,
            range,
            max_decimals: 2,
        }
    }

    pub fn max_decimals(mut self, max_decimals: usize) -> Self {
        self.max_decimals = max_decimals;
        self
    }

    pub fn show(self, ui: &mut Ui) -> Edit {
        let old = *self.degrees;
        let mut changed = false;
        ui.horizontal(|ui| {
            ui.label(self.name);
            let slider = egui::Slider::new(self.degrees, self.range.clone())
                .show_value(false)
                .smart_aim(false);
            changed |= ui
                .add(slider)
                .accessible_name(format!("{} slider", self.name))
                .changed();
            let field = egui::DragValue::new(self.degrees)
                .suffix("°")
                .speed(0.5)
                .max_decimals(self.max_decimals);
            changed |= ui.add(field).accessible_name(self.name).changed();
        });
        settle(self.degrees, old, None, changed)
    }
}

/// A coordinate in a labelled field, up to 3 decimals (the §2 figures' points and images).
pub fn coordinate(ui: &mut Ui, value: &mut f64, name: &str) -> Edit {
    NumberField::new(value, name)
        .label()
        .max_decimals(3)
        .show(ui)
}

/// Three fields `x`, `y`, `z` in a row, their letters coloured like the axes; each is named
/// "`name` x" and so on.
pub fn vec3_fields(ui: &mut Ui, name: &str, v: &mut [f64; 3], speed: f64) -> Edit {
    let mut out = Edit::Same;
    ui.horizontal(|ui| {
        for (i, c) in ["x", "y", "z"].iter().enumerate() {
            ui.label(
                RichText::new(*c)
                    .color(readable(ui, axis_color(i)))
                    .strong(),
            );
            let name = format!("{name} {c}");
            out = out.or(NumberField::new(&mut v[i], &name).speed(speed).show(ui));
        }
    });
    out
}

/// Four fields `w`, `x`, `y`, `z` for a quaternion `w + xi + yj + zk`.
pub fn quat_fields(ui: &mut Ui, name: &str, q: &mut [f64; 4]) -> Edit {
    let mut out = Edit::Same;
    ui.horizontal_wrapped(|ui| {
        for (i, c) in ["w", "x", "y", "z"].iter().enumerate() {
            let label = RichText::new(*c).strong();
            ui.label(if i == 0 {
                label
            } else {
                label.color(readable(ui, axis_color(i - 1)))
            });
            let name = format!("{name} {c}");
            out = out.or(NumberField::new(&mut q[i], &name).show(ui));
        }
    });
    out
}

/// A labelled drop-down of Euler orders (`orders`, e.g. all 12 or the 6 Tait–Bryan ones).
/// Returns true when the choice changed.
pub fn order_picker(
    ui: &mut Ui,
    id_salt: &str,
    label: &str,
    order: &mut EulerOrder,
    orders: impl Iterator<Item = EulerOrder>,
) -> bool {
    let mut changed = false;
    let name = ui.label(label).id;
    egui::ComboBox::from_id_salt(id_salt)
        .selected_text(order.to_string())
        .show_ui(ui, |ui| {
            for o in orders {
                changed |= ui.selectable_value(order, o, o.to_string()).changed();
            }
        })
        .response
        .labelled_by(name);
    changed
}
