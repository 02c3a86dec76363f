//! Shoemake's Arcball as a control: a disc to drag on, each drag from p₀ to p₁ on the ball a
//! turn by `p₁ p₀*` (twice the arc dragged), in the view's axes (x right, y up, z out of the
//! screen). Focusable: the arrow keys drag from the centre by 5° of arc (a 10° turn), Shift by
//! 2.5°.
//!
//! ```ignore
//! if let Some(turn) = BallPad::new("Arcball").show(ui) {
//!     orientation = view_to_world(turn) * orientation;
//! }
//! ```

use egui::{Response, Sense, Ui, Vec2};
use rotmath::{arcball_point, arcball_turn, Quat, Vec3};

/// The disc's diameter, in points.
const SIZE: f32 = 150.0;
/// Degrees of arc a press drags, and with Shift.
const STEP_DEG: f64 = 5.0;
const FINE_STEP_DEG: f64 = 2.5;

/// The Arcball disc named `name`.
#[must_use = "call .show(ui)"]
pub struct BallPad<'a> {
    name: &'a str,
}

impl<'a> BallPad<'a> {
    pub fn new(name: &'a str) -> Self {
        Self { name }
    }

    /// Adds the disc; returns the turn (view axes) that a drag or a key made this frame.
    pub fn show(self, ui: &mut Ui) -> (Response, Option<Quat<f64>>) {
        let (rect, response) = ui.allocate_exact_size(Vec2::splat(SIZE), Sense::click_and_drag());
        response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Group, true, self.name));
        ui.ctx().accesskit_node_builder(response.id, |node| {
            node.set_description(
                "Drag on the ball, or use the arrow keys: the object turns by twice the arc",
            );
        });
        let radius = SIZE / 2.0 - 4.0;
        let centre = rect.center();
        // The ball's coordinates of a screen point: x right, y up, 1 at the rim.
        let on_ball = |p: egui::Pos2| {
            let d = (p - centre) / radius;
            arcball_point(f64::from(d.x), f64::from(-d.y))
        };
        let id = response.id.with("from");
        let mut turn = None;
        if response.drag_started() {
            if let Some(p) = response.interact_pointer_pos() {
                ui.data_mut(|d| d.insert_temp(id, on_ball(p).to_array()));
            }
        }
        if response.dragged() {
            if let (Some(p), Some(from)) = (
                response.interact_pointer_pos(),
                ui.data(|d| d.get_temp::<[f64; 3]>(id)),
            ) {
                let now = on_ball(p);
                let from = Vec3::from_array(from);
                if (now - from).length() > 1e-9 {
                    turn = Some(arcball_turn(from, now));
                    ui.data_mut(|d| d.insert_temp(id, now.to_array()));
                }
            }
        }
        if let Some(arrows) = super::keys::arrows(ui, response.id) {
            for (steps, step_deg) in [(arrows.fine, FINE_STEP_DEG), (arrows.coarse, STEP_DEG)] {
                for (axis, n) in [(0, steps[0]), (1, steps[1])] {
                    for _ in 0..n.unsigned_abs() {
                        let (s, c) = step_deg.to_radians().sin_cos();
                        let sign = f64::from(n.signum());
                        let to = if axis == 0 {
                            Vec3::new(sign * s, 0.0, c)
                        } else {
                            Vec3::new(0.0, sign * s, c)
                        };
                        let q = arcball_turn(Vec3::new(0.0, 0.0, 1.0), to);
                        turn = Some(turn.map_or(q, |t: Quat<f64>| q.mul_quat(t)));
                    }
                }
            }
        }
        let painter = ui.painter_at(rect);
        let visuals = ui.visuals();
        painter.circle_filled(centre, radius, visuals.extreme_bg_color);
        let stroke = egui::Stroke::new(1.5, visuals.text_color());
        painter.circle_stroke(centre, radius, stroke);
        painter.line_segment(
            [
                centre - egui::vec2(radius, 0.0),
                centre + egui::vec2(radius, 0.0),
            ],
            egui::Stroke::new(1.0, visuals.weak_text_color()),
        );
        painter.line_segment(
            [
                centre - egui::vec2(0.0, radius),
                centre + egui::vec2(0.0, radius),
            ],
            egui::Stroke::new(1.0, visuals.weak_text_color()),
        );
        if response.has_focus() {
            let ring = egui::Stroke::new(2.0, visuals.selection.stroke.color);
            painter.rect_stroke(rect.shrink(1.0), 6.0, ring, egui::StrokeKind::Inside);
        }
        (response, turn)
    }
}
