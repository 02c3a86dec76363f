//! Section 3 of the 2D lesson: turning about a point c other than the origin (erratum 1).
//! A 2×2 matrix keeps the origin where it is, so the turn about c is the affine map
//! v ↦ c + R(v − c), one 3×3 matrix in homogeneous coordinates; the figure shows the origin
//! itself moving, which no 2×2 matrix can do.

use super::{faint, figure_plot, result_color, vector_color, Rotation2d};
use crate::widgets::{self, color32, letter_f, letter_f_mapped};
use egui::{Sense, Stroke, Ui};
use rotmath::{Mat2, Mat3, Vec2};
use rotrender::colors;

impl Rotation2d {
    /// The turn about the centre, as a homogeneous matrix.
    #[must_use]
    pub fn pivot_matrix(&self) -> Mat3<f64> {
        let [cx, cy] = self.pivot;
        Mat3::rotation_2d_about(self.pivot_deg.to_radians(), Vec2::new(cx, cy))
    }

    pub(super) fn pivot_figure(&mut self, ui: &mut Ui, narrow: bool) {
        let (plot, response) = figure_plot(
            ui,
            narrow,
            2.4,
            Sense::click_and_drag(),
            "Figure: the letter F turned about a centre c; drag to move c",
        );
        if response.dragged() || response.clicked() {
            if let Some(p) = response.interact_pointer_pos() {
                let limit = 2.2;
                self.pivot = plot
                    .to_world(p)
                    .map(|c| ((c * 20.0).round() / 20.0).clamp(-limit, limit));
            }
        }
        let [cx, cy] = self.pivot;
        let at = format!(
            "at ({}, {})",
            widgets::fmt_dec(cx, 2),
            widgets::fmt_dec(cy, 2)
        );
        plot.key_handle(ui, "centre c", &mut self.pivot, 0.1, 2.2, &at);
        let painter = ui.painter_at(plot.rect);
        plot.lattice(&painter, [1.0, 0.0], [0.0, 1.0], 3, faint(ui));
        let m = self.pivot_matrix();
        let o = m.transform_point_2d(Vec2::new(0.0, 0.0));
        let said = format!(
            "The letter F turned by {}° about c = ({}, {}); the origin moves to ({}, {})",
            widgets::fmt(self.pivot_deg),
            widgets::fmt_dec(cx, 2),
            widgets::fmt_dec(cy, 2),
            widgets::fmt_dec(o.x, 2),
            widgets::fmt_dec(o.y, 2)
        );
        widgets::describe(ui, &response, &said);
        let about_origin = Mat2::from_angle(self.pivot_deg.to_radians());
        letter_f(
            &plot,
            &painter,
            &Mat2::IDENTITY,
            Stroke::new(2.0, ui.visuals().weak_text_color()),
        );
        // The 2×2 matrix alone: turned about the origin, for comparison (thinner than the
        // turn about c, and orange, not purple).
        letter_f(
            &plot,
            &painter,
            &about_origin,
            plot.stroke(2.0, result_color()),
        );
        letter_f_mapped(
            &plot,
            &painter,
            |p| m.transform_point_2d(p),
            Stroke::new(3.0, vector_color()),
        );
        // The origin and where the turn about c sends it.
        plot.arrow(&painter, [0.0, 0.0], [o.x, o.y], result_color(), "0 moves");
        let c = plot.to_screen(self.pivot);
        let ring = Stroke::new(2.0, color32(colors::Z));
        painter.circle_stroke(c, 7.0, ring);
        painter.circle_filled(c, 2.5, color32(colors::Z));
        painter.text(
            c + egui::vec2(10.0, 10.0),
            egui::Align2::LEFT_TOP,
            "c",
            egui::FontId::proportional(16.0),
            plot.text_color(color32(colors::Z)),
        );
    }

    pub(super) fn pivot_controls(&mut self, ui: &mut Ui) {
        ui.label(
            "Turning about a centre c other than the origin: move c to the origin, turn, move it back. \
             Drag (or tap) in the figure to place c. The thick F is turned about c; the thinner orange F \
             is the 2×2 matrix R alone, turned about the origin; the faint grey F is the original.",
        );
        widgets::AngleField::new(&mut self.pivot_deg, "turn", -180.0..=180.0).show(ui);
        ui.horizontal(|ui| {
            let [a, b] = &mut self.pivot;
            ui.label("centre c = (c₁, c₂):");
            widgets::coordinate(ui, a, "c₁");
            widgets::coordinate(ui, b, "c₂");
        });
        let m = self.pivot_matrix();
        widgets::math(ui, "v ↦ c + R(v − c) = R v + (c − R c)");
        ui.label("As one 3×3 matrix acting on (x, y, 1): R in the corner, c − R c beside it.");
        widgets::matrix3(ui, "r2d-pivot", &m);
        let o = m.transform_point_2d(Vec2::new(0.0, 0.0));
        let c = m.transform_point_2d(Vec2::new(self.pivot[0], self.pivot[1]));
        ui.label(format!(
            "The origin goes to ({}, {}); c stays at ({}, {}).",
            widgets::fmt_fixed(o.x, 3),
            widgets::fmt_fixed(o.y, 3),
            widgets::fmt_fixed(c.x, 3),
            widgets::fmt_fixed(c.y, 3)
        ));
        widgets::erratum(
            ui,
            "§2.1, after Figure 2: one may \"rotate the axes about a different point to the origin, and observe the \
             correct off-centric rotations for vectors without any changes to how the model is evaluated\"; and \
             after Figure 3: \"there is an opportunity to translate, dilate and shear the axes\".",
            "A 2×2 matrix always sends (0, 0) to (0, 0): it can turn, stretch or shear about the origin, never \
             translate. Turning about another point c needs a translation too: v → R(v − c) + c, which is one \
             3×3 matrix in homogeneous coordinates (above): the origin moves unless c = 0 or the turn is 0° (or a whole turn).",
        );
    }
}
