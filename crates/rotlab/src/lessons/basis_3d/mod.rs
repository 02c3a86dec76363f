//! Basis vectors in three dimensions (essay §2.2, §2.3.2, Figure 5): turn the basis about
//! x, y or z; the matrix's columns are the images of the basis vectors.

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice};
use crate::widgets;
use crate::widgets::Figure;
use egui::RichText;
use glam::Vec3;
use rotmath::{Axis, Mat3};
use rotrender::{colors, OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

pub mod exercises;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Basis3d {
    pub axis: Axis,
    pub theta_deg: f64,
    /// The point carried along, v = (x, y, z).
    pub point: [f64; 3],
    pub camera: OrbitCamera,
    pub practice: crate::practice::Practice,
}

impl Default for Basis3d {
    /// Figure 5: a turn about the x axis.
    fn default() -> Self {
        Self {
            axis: Axis::X,
            theta_deg: 40.0,
            point: [0.6, 0.8, 0.5],
            camera: OrbitCamera::default(),
            practice: Practice::default(),
        }
    }
}

impl Basis3d {
    /// The matrix shown: R_axis(θ), from rotmath.
    #[must_use]
    pub fn matrix(&self) -> Mat3<f64> {
        Mat3::from_rotation(self.axis, self.theta_deg.to_radians())
    }

    fn scene(&self, dark: bool) -> Scene {
        let m = self.matrix();
        let g = glam::DMat3::from(m).as_mat3();
        let mut scene = Scene::with_world_axes(dark, 1.0, ["x₀", "y₀", "z₀"]);
        scene.axis_triad(Vec3::ZERO, g, 1.0, colors::AXES, ["x_r", "y_r", "z_r"]);
        // The circle each moving basis vector sweeps, and the arc it has swept so far.
        let axis_index = self.axis.index();
        let axis = glam::Vec3::AXES[axis_index];
        let theta = self.theta_deg.to_radians() as f32;
        // The plane the two moving basis vectors turn in, at right angles to the axis.
        let others: Vec<usize> = (0..3).filter(|&i| i != axis_index).collect();
        let tint = colors::AXES_FAINT[axis_index];
        scene.plane(
            glam::Vec3::AXES[others[0]],
            glam::Vec3::AXES[others[1]],
            1.0,
            [tint[0], tint[1], tint[2], 0.18],
        );
        for i in (0..3).filter(|&i| i != axis_index) {
            let faint = colors::AXES_FAINT[i];
            scene.arc(
                axis,
                glam::Vec3::AXES[i],
                std::f32::consts::TAU,
                1.0,
                0.004,
                faint,
            );
            scene.arc(
                axis,
                glam::Vec3::AXES[i],
                theta,
                1.0,
                0.012,
                colors::AXES[i],
            );
        }
        let p = self.point;
        let v = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
        let mv = g * v;
        scene.arrow(Vec3::ZERO, v, 0.018, colors::VECTOR);
        scene.label(v * 1.08 + Vec3::new(0.0, 0.0, 0.06), "v", colors::VECTOR);
        scene.arrow(Vec3::ZERO, mv, 0.018, colors::VECTOR_RESULT);
        scene.label(
            mv * 1.08 + Vec3::new(0.0, 0.0, 0.06),
            "Mv",
            colors::VECTOR_RESULT,
        );
        // The point's own path about the axis.
        let radial = v - axis * v.dot(axis);
        if radial.length() > 1e-3 {
            let pts: Vec<Vec3> = (0..=48)
                .map(|k| {
                    axis * v.dot(axis)
                        + glam::Quat::from_axis_angle(axis, theta * k as f32 / 48.0) * radial
                })
                .collect();
            scene.polyline(&pts, 0.006, colors::VECTOR_RESULT);
        }
        scene
    }
}

const SYMBOLIC: [[[&str; 3]; 3]; 3] = [
    [
        ["1", "0", "0"],
        ["0", "cos θ", "−sin θ"],
        ["0", "sin θ", "cos θ"],
    ],
    [
        ["cos θ", "0", "sin θ"],
        ["0", "1", "0"],
        ["−sin θ", "0", "cos θ"],
    ],
    [
        ["cos θ", "−sin θ", "0"],
        ["sin θ", "cos θ", "0"],
        ["0", "0", "1"],
    ],
];

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "basis-3d-about-z",
    r#"{"axis": "Z", "theta_deg": 120.0}"#,
)];

impl Lesson for Basis3d {
    fn info(&self) -> LessonInfo {
        LessonInfo::new(
            "basis-3d",
            "Basis vectors in three dimensions",
            "§2.2, §2.3.2",
        )
        .examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut LessonContext) {
        ui.label(
            "A 3D transformation is known once you know where it sends the three basis vectors x₀, y₀, z₀. \
             Put their images x_r, y_r, z_r side by side as columns and you have its matrix. \
             Pick an axis and turn: the two other basis vectors sweep a circle in the plane at right angles to it.",
        );
        widgets::conventions(ui);
        ui.add_space(6.0);
        widgets::figure_and_controls(ui, cx.narrow, self, Self::figure, Self::controls);
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}

impl Basis3d {
    fn figure(&mut self, ui: &mut egui::Ui) {
        let scene = self.scene(ui.visuals().dark_mode);
        let said = format!(
            "R{}({}°): {}",
            self.axis.letter().to_ascii_lowercase(),
            widgets::fmt(self.theta_deg),
            widgets::fmt_basis(self.matrix())
        );
        Figure::new(scene, "3D view of the rotated basis vectors")
            .describe(said)
            .max_height(460.0)
            .show(ui, &mut self.camera);
    }

    fn controls(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.label("Turn about");
            for axis in Axis::ALL {
                let selected = self.axis == axis;
                // Readable on the button as it is drawn: the selection's fill when chosen.
                let on = if selected {
                    ui.visuals().selection.bg_fill
                } else {
                    ui.visuals().widgets.inactive.weak_bg_fill
                };
                let color = widgets::readable_on(
                    widgets::readable(ui, widgets::axis_color(axis.index())),
                    on,
                );
                let text = RichText::new(format!("{} axis", axis.letter())).color(color);
                if ui.selectable_label(selected, text).clicked() {
                    self.axis = axis;
                }
            }
        });
        widgets::AngleField::new(&mut self.theta_deg, "θ", -180.0..=180.0).show(ui);
        ui.add_space(8.0);
        let letter = self.axis.letter().to_ascii_lowercase();
        ui.label(RichText::new(format!("R_{letter}(θ) =")).strong());
        let symbolic: Vec<Vec<String>> = SYMBOLIC[self.axis.index()]
            .iter()
            .map(|r| r.iter().map(|s| (*s).to_owned()).collect())
            .collect();
        let cols = [
            widgets::axis_color(0),
            widgets::axis_color(1),
            widgets::axis_color(2),
        ];
        // Side by side they need about 345 points; on a small phone the numbers go below.
        if ui.available_width() < 350.0 {
            widgets::matrix(ui, "basis-symbolic", &symbolic, Some(&cols));
            equals_three_rows(ui, |ui| {
                widgets::matrix3(ui, "basis-numeric", &self.matrix());
            });
        } else {
            ui.horizontal(|ui| {
                widgets::matrix(ui, "basis-symbolic", &symbolic, Some(&cols));
                ui.label("=");
                widgets::matrix3(ui, "basis-numeric", &self.matrix());
            });
        }
        ui.label(
            RichText::new("Columns: x_r (red), y_r (green), z_r (blue) — where x₀, y₀, z₀ land.")
                .small()
                .weak(),
        );
        // Erratum 2, shown on a basis vector that moves: the one after the turning axis.
        let m = self.matrix();
        let f = |v: f64| widgets::fmt_fixed(v, 3);
        let i = (self.axis.index() + 1) % 3;
        let name = ["x", "y", "z"][i];
        widgets::erratum(
            ui,
            "§2.2 names the turned basis x = (x_x, y_x, z_x), y = (x_y, y_y, z_y), z = (x_z, y_z, z_z) and \
             puts them into M as rows.",
            &format!(
                "The image of {name}₀ is column {} of M, {name}_r = ({}, {}, {}); row {} is ({}, {}, {}). \
                 They agree only when sin θ = 0, at 0° or 180°: the vectors are M's columns, not its \
                 rows.",
                i + 1,
                f(m.get(0, i)),
                f(m.get(1, i)),
                f(m.get(2, i)),
                i + 1,
                f(m.get(i, 0)),
                f(m.get(i, 1)),
                f(m.get(i, 2))
            ),
        );
        if self.axis == Axis::X {
            widgets::erratum(
                ui,
                "§2.3.2 writes the image of z₀ as \"x_r = (0, −sin θ, cos θ)\".",
                "That vector is z_r, the third column; x_r = (1, 0, 0) does not move.",
            );
        }

        ui.add_space(10.0);
        ui.label(RichText::new("Carry a point along: v").strong());
        ui.horizontal(|ui| {
            let [x, y, z] = &mut self.point;
            widgets::coordinate(ui, x, "x");
            widgets::coordinate(ui, y, "y");
            widgets::coordinate(ui, z, "z");
        });
        let m = self.matrix();
        let [vx, vy, vz] = self.point;
        let mv = m.mul_vec3(rotmath::Vec3::new(vx, vy, vz));
        ui.label("M v = v_x·x_r + v_y·y_r + v_z·z_r:");
        let terms: Vec<String> = (0..3)
            .map(|r| {
                format!(
                    "{}·{} + {}·{} + {}·{}",
                    widgets::fmt_fixed(m.get(r, 0), 3),
                    widgets::fmt_fixed(vx, 3),
                    widgets::fmt_fixed(m.get(r, 1), 3),
                    widgets::fmt_fixed(vy, 3),
                    widgets::fmt_fixed(m.get(r, 2), 3),
                    widgets::fmt_fixed(vz, 3)
                )
            })
            .collect();
        let values = [mv.x, mv.y, mv.z].map(|v| widgets::fmt_fixed(v, 3));
        // Terms and sums in one row need about 440 points; narrower, the sums go below.
        if ui.available_width() < 440.0 {
            let rows: Vec<Vec<String>> = terms.into_iter().map(|t| vec![t]).collect();
            widgets::matrix(ui, "basis-mv", &rows, None);
            equals_three_rows(ui, |ui| {
                let rows: Vec<Vec<String>> = values.into_iter().map(|v| vec![v]).collect();
                widgets::matrix(ui, "basis-mv-sum", &rows, None);
            });
        } else {
            let rows: Vec<Vec<String>> = terms
                .into_iter()
                .zip(values)
                .map(|(t, v)| vec![t, "=".to_owned(), v])
                .collect();
            widgets::matrix(ui, "basis-mv", &rows, None);
        }
    }
}

/// "=" and a matrix after it, the sign level with the matrix's middle (a label would sit at
/// the top: the row's height is not known until the matrix is drawn).
fn equals_three_rows(ui: &mut egui::Ui, matrix: impl FnOnce(&mut egui::Ui)) {
    ui.horizontal(|ui| {
        let color = ui.visuals().text_color();
        let font = egui::TextStyle::Body.resolve(ui.style());
        let galley = ui.painter().layout_no_wrap("=".to_owned(), font, color);
        let (slot, _) = ui.allocate_exact_size(galley.size(), egui::Sense::hover());
        let drawn = ui.scope(matrix).response.rect;
        let pos = egui::pos2(slot.min.x, drawn.center().y - galley.size().y / 2.0);
        ui.painter().galley(pos, galley, color);
    });
}
