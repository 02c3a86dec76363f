//! A 2D figure drawn with egui's painter: a square plot with y up, arrows with labels, the
//! lattice of a 2×2 matrix's columns, and the letter F (asymmetric, so every transform shows).

use egui::{vec2, Align2, Color32, FontId, Painter, Pos2, Rect, Sense, Stroke, Ui};
use rotmath::{Mat2, Vec2};

/// A square 2D plot: world units to screen points, y up, on a tinted square with an accessible
/// name. Draw on it with the painter through [`Plot2d::to_screen`], or its helpers.
pub struct Plot2d {
    pub rect: Rect,
    /// Screen points per world unit.
    pub scale: f32,
    /// The square's fill, which labels must stay readable on.
    background: Color32,
}

impl Plot2d {
    /// Allocates a `side`-point square showing −`extent`..`extent` on both axes.
    pub fn new(
        ui: &mut Ui,
        side: f32,
        extent: f32,
        sense: Sense,
        name: &str,
    ) -> (Self, egui::Response) {
        // allocate_exact_size's response covers the whole space allocated (a justified column
        // is wider than the square): sense input on the square alone, so a tap beside the plot
        // does nothing and the accessible rectangle is the plot's.
        let (rect, _) = ui.allocate_exact_size(vec2(side, side), Sense::hover());
        let response = ui.interact(rect, ui.make_persistent_id(name), sense);
        response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Figure, true, name));
        let plot = Self {
            rect,
            scale: side / (2.0 * extent),
            background: ui.visuals().extreme_bg_color,
        };
        ui.painter().rect_filled(rect, 6.0, plot.background);
        (plot, response)
    }

    /// `color` for text on the plot: the same hue, readable on its fill (4.5:1).
    #[must_use]
    pub fn text_color(&self, color: Color32) -> Color32 {
        super::readable_on(color, self.background)
    }

    /// A line of the figure, `width` points wide, in `color` made visible on the plot's fill
    /// (3:1): what a line 1.5 points wide or more shows must be seen. Guides (grids, the
    /// untransformed outlines) are thinner, and keep their faint colours.
    #[must_use]
    pub fn stroke(&self, width: f32, color: Color32) -> Stroke {
        Stroke::new(width, super::visible_on(color, self.background))
    }

    pub fn to_screen(&self, v: [f64; 2]) -> Pos2 {
        self.rect.center() + vec2(v[0] as f32 * self.scale, -(v[1] as f32) * self.scale)
    }

    pub fn to_world(&self, p: Pos2) -> [f64; 2] {
        let d = (p - self.rect.center()) / self.scale;
        [f64::from(d.x), f64::from(-d.y)]
    }

    /// Lets the pointer drag whichever of `points` it pressed nearest to (within 30 points),
    /// snapped to `1/snap` and kept within ±`limit`. Returns whether a point moved.
    pub fn drag_points(
        &self,
        ui: &Ui,
        response: &egui::Response,
        points: &mut [[f64; 2]],
        snap: f64,
        limit: f64,
    ) -> bool {
        let pick_id = response.id.with("dragged point");
        if response.drag_started() {
            if let Some(p) = response.interact_pointer_pos() {
                let nearest = points
                    .iter()
                    .enumerate()
                    .map(|(i, q)| (i, self.to_screen(*q).distance(p)))
                    .filter(|(_, d)| *d <= 30.0)
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .map(|(i, _)| i);
                ui.data_mut(|d| d.insert_temp(pick_id, nearest));
            }
        }
        if !response.dragged() {
            return false;
        }
        let pick: Option<usize> = ui.data(|d| d.get_temp(pick_id).flatten());
        match (pick, response.interact_pointer_pos()) {
            (Some(i), Some(p)) if i < points.len() => {
                points[i] = self
                    .to_world(p)
                    .map(|c| ((c * snap).round() / snap).clamp(-limit, limit));
                true
            }
            _ => false,
        }
    }

    /// A point of the plot as a control of its own, beside the pointer's drag
    /// ([`Plot2d::drag_points`]). Tab reaches it. Its arrow keys move it by `step` (a tenth of
    /// that with Shift), landing on multiples of the step and kept within ±`limit`. A screen
    /// reader finds a movable point named `name`, described by `value` (where it is, in words).
    /// Returns whether the keys moved it.
    pub fn key_handle(
        &self,
        ui: &mut Ui,
        name: &str,
        point: &mut [f64; 2],
        step: f64,
        limit: f64,
        value: &str,
    ) -> bool {
        let id = ui.make_persistent_id(("movable point", name));
        let at = self.to_screen(*point);
        let Some(arrows) = super::keys::movable(ui, id, at, 11.0, name, "movable point", value)
        else {
            return false;
        };
        let mut moved = false;
        for (steps, step) in [(arrows.fine, step / 10.0), (arrows.coarse, step)] {
            for (c, d) in steps.into_iter().enumerate() {
                if d != 0 {
                    let d = f64::from(d);
                    point[c] = (((point[c] / step).round() + d) * step).clamp(-limit, limit);
                    moved = true;
                }
            }
        }
        moved
    }

    /// Grid lines of the lattice spanned by columns `a`, `b` (integer combinations).
    pub fn lattice(&self, painter: &Painter, a: [f64; 2], b: [f64; 2], n: i32, stroke: Stroke) {
        let n_f = f64::from(n);
        for i in -n..=n {
            let t = f64::from(i);
            let p = |s: f64, u: f64| self.to_screen([s * a[0] + u * b[0], s * a[1] + u * b[1]]);
            painter.line_segment([p(t, -n_f), p(t, n_f)], stroke);
            painter.line_segment([p(-n_f, t), p(n_f, t)], stroke);
        }
    }

    pub fn arrow(
        &self,
        painter: &Painter,
        from: [f64; 2],
        to: [f64; 2],
        color: Color32,
        label: &str,
    ) {
        let (a, b) = (self.to_screen(from), self.to_screen(to));
        let stroke = self.stroke(3.0, color);
        let d = b - a;
        if d.length() > 1.0 {
            painter.line_segment([a, b], stroke);
            let dir = d.normalized();
            let side = vec2(-dir.y, dir.x);
            let head = 11.0;
            painter.add(egui::Shape::convex_polygon(
                vec![
                    b,
                    b - dir * head + side * head * 0.45,
                    b - dir * head - side * head * 0.45,
                ],
                stroke.color,
                Stroke::NONE,
            ));
        }
        if !label.is_empty() {
            let offset = if d.length() > 1.0 {
                d.normalized() * 14.0
            } else {
                vec2(10.0, -10.0)
            };
            painter.text(
                b + offset,
                Align2::CENTER_CENTER,
                label,
                FontId::proportional(15.0),
                self.text_color(color),
            );
        }
    }
}

/// The letter F (its stem and two bars) mapped by `m`: asymmetric, so turns, shears and
/// mirrors are all visible.
pub fn letter_f(plot: &Plot2d, painter: &Painter, m: &Mat2<f64>, stroke: Stroke) {
    letter_f_mapped(plot, painter, |p| m.mul_vec2(p), stroke);
}

/// The letter F with each of its points sent through `map` (an affine map, say, which a
/// 2×2 matrix cannot be).
pub fn letter_f_mapped(
    plot: &Plot2d,
    painter: &Painter,
    map: impl Fn(Vec2<f64>) -> Vec2<f64>,
    stroke: Stroke,
) {
    let strokes: [&[[f64; 2]]; 2] = [
        &[[0.2, 0.2], [0.2, 1.4], [0.9, 1.4]],
        &[[0.2, 0.8], [0.7, 0.8]],
    ];
    for part in strokes {
        let pts: Vec<Pos2> = part
            .iter()
            .map(|p| {
                let v = map(Vec2::new(p[0], p[1]));
                plot.to_screen([v.x, v.y])
            })
            .collect();
        painter.add(egui::Shape::line(pts, stroke));
    }
}
