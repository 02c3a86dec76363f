//! Rotation in two dimensions (essay §2.1, Figures 1–3): rotate a vector, rotate the axes
//! instead, turn about another point (erratum 1, in `rotation_2d/pivot.rs`), give each axis its
//! own angle (not a rotation), and compose two transforms both ways.

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice};
use crate::widgets::color32;
use crate::widgets::{self, letter_f, Plot2d};
use egui::{vec2, Align2, Color32, FontId, Pos2, RichText, Sense, Stroke, Ui};
use rotmath::{Mat2, Transform2Kind, Vec2};
use rotrender::colors;
use serde::{Deserialize, Serialize};

pub mod exercises;
mod pivot;

/// The four transforms offered for composition.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Simple {
    Rotate90,
    ShearX,
    StretchX,
    MirrorY,
}

impl Simple {
    const ALL: [Simple; 4] = [
        Simple::Rotate90,
        Simple::ShearX,
        Simple::StretchX,
        Simple::MirrorY,
    ];

    fn name(self) -> &'static str {
        match self {
            Simple::Rotate90 => "rotate 90°",
            Simple::ShearX => "shear along x",
            Simple::StretchX => "stretch x by 2",
            Simple::MirrorY => "mirror in the y axis",
        }
    }

    fn matrix(self) -> Mat2<f64> {
        match self {
            Simple::Rotate90 => Mat2::from_angle(std::f64::consts::FRAC_PI_2),
            Simple::ShearX => Mat2::from_rows([[1.0, 1.0], [0.0, 1.0]]),
            Simple::StretchX => Mat2::from_rows([[2.0, 0.0], [0.0, 1.0]]),
            Simple::MirrorY => Mat2::from_rows([[-1.0, 0.0], [0.0, 1.0]]),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Rotation2d {
    /// Figure 1: the angle (1, 0) is turned by.
    pub theta_deg: f64,
    /// Figure 2: the angle of the rotated axes, and the vector's coordinates in them.
    pub frame_deg: f64,
    pub coords: [f64; 2],
    /// Figure 2: show the rotated axes (true) or only the rotated vector (false).
    pub show_axes: bool,
    /// Figure 3: the images of (1, 0) and (0, 1): the columns of M.
    pub x_image: [f64; 2],
    pub y_image: [f64; 2],
    /// Turning about a centre: the angle and the centre c.
    pub pivot_deg: f64,
    pub pivot: [f64; 2],
    /// Composition.
    pub t1: Simple,
    pub t2: Simple,
    pub practice: crate::practice::Practice,
}

/// The essay's Figure 3: the x axis turned by this many degrees…
pub const FIG3_X_DEG: f64 = 30.0;
/// …and the y axis by this many.
pub const FIG3_Y_DEG: f64 = 45.0;

impl Default for Rotation2d {
    fn default() -> Self {
        let (s30, c30) = FIG3_X_DEG.to_radians().sin_cos();
        let (s45, c45) = FIG3_Y_DEG.to_radians().sin_cos();
        Self {
            theta_deg: 45.0,
            frame_deg: 30.0,
            coords: [1.0, 0.0],
            show_axes: true,
            // Figure 3: x turned by 30°, y turned by 45°.
            x_image: [c30, s30],
            y_image: [-s45, c45],
            pivot_deg: 60.0,
            pivot: [1.0, 0.5],
            t1: Simple::Rotate90,
            t2: Simple::ShearX,
            practice: Practice::default(),
        }
    }
}

impl Rotation2d {
    /// Figure 3's matrix M = [x y].
    #[must_use]
    pub fn shear_matrix(&self) -> Mat2<f64> {
        let [a, b] = self.x_image;
        let [c, d] = self.y_image;
        Mat2::from_cols(Vec2::new(a, b), Vec2::new(c, d))
    }
}

fn x_color() -> Color32 {
    color32(colors::X)
}
fn y_color() -> Color32 {
    color32(colors::Y)
}
fn vector_color() -> Color32 {
    color32(colors::VECTOR)
}
fn result_color() -> Color32 {
    color32(colors::VECTOR_RESULT)
}

fn faint(ui: &Ui) -> Stroke {
    Stroke::new(1.0, ui.visuals().weak_text_color().gamma_multiply(0.35))
}

/// Figure 3 in words: each tip with its direction, e.g. "x-axis tip at (0.71, 0.71): 45°".
fn describe_tips(x: [f64; 2], y: [f64; 2]) -> String {
    format!(
        "x-axis tip {}; y-axis tip {}",
        widgets::fmt_tip(x),
        widgets::fmt_tip(y)
    )
}

/// A figure's square plot, as wide as the column allows (less on a phone).
fn figure_plot(
    ui: &mut Ui,
    narrow: bool,
    extent: f32,
    sense: Sense,
    name: &str,
) -> (Plot2d, egui::Response) {
    let side = plot_side(ui, narrow);
    Plot2d::new(ui, side, extent, sense, name)
}

/// The side of a plot beside its controls on a wide screen.
const WIDE_PLOT_SIDE: f32 = 330.0;

fn plot_side(ui: &Ui, narrow: bool) -> f32 {
    let w = ui.available_width();
    if narrow {
        w.min(360.0)
    } else {
        w.min(WIDE_PLOT_SIDE)
    }
}

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "rotation-2d-reflection",
    r#"{"x_image": [-1.0, 0.0], "y_image": [0.3, 1.0], "pivot": [-1.0, 1.5], "pivot_deg": -120.0, "t1": "MirrorY", "t2": "Rotate90"}"#,
)];

impl Lesson for Rotation2d {
    fn info(&self) -> LessonInfo {
        LessonInfo::new("rotation-2d", "Rotation in two dimensions", "§2.1").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        section(
            ui,
            cx,
            "1. Turn the vector (1, 0)",
            self,
            Self::figure1,
            Self::controls1,
        );
        section(
            ui,
            cx,
            "2. Or turn the axes",
            self,
            Self::figure2,
            Self::controls2,
        );
        section(
            ui,
            cx,
            "3. Turning about another point",
            self,
            Self::pivot_figure,
            Self::pivot_controls,
        );
        section(
            ui,
            cx,
            "4. Each axis its own angle: not a rotation",
            self,
            Self::figure3,
            Self::controls3,
        );
        ui.add_space(8.0);
        let narrow = cx.narrow;
        widgets::below_the_fold(ui, cx.first_frame, "composition", |ui| {
            self.composition(ui, narrow);
        });
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}

/// One numbered section: its heading, then figure and controls, laid out as `cx` says.
fn section(
    ui: &mut Ui,
    cx: &LessonContext,
    heading: &str,
    me: &mut Rotation2d,
    figure: fn(&mut Rotation2d, &mut Ui, bool),
    controls: fn(&mut Rotation2d, &mut Ui),
) {
    let narrow = cx.narrow;
    ui.add_space(8.0);
    widgets::below_the_fold(ui, cx.first_frame, heading, |ui| {
        widgets::heading(ui, widgets::section_title(heading), 2);
        let figure = |me: &mut Rotation2d, ui: &mut Ui| figure(me, ui, narrow);
        widgets::fixed_figure_and_controls(ui, narrow, WIDE_PLOT_SIDE, me, figure, controls);
    });
}

impl Rotation2d {
    fn figure1(&mut self, ui: &mut Ui, narrow: bool) {
        let (plot, response) = figure_plot(
            ui,
            narrow,
            1.4,
            Sense::hover(),
            "Figure 1: the vector (1, 0) rotated by θ",
        );
        let (s, c) = self.theta_deg.to_radians().sin_cos();
        let said = format!(
            "(1, 0) turned by θ = {}° points to ({}, {})",
            widgets::fmt(self.theta_deg),
            widgets::fmt_dec(c, 2),
            widgets::fmt_dec(s, 2)
        );
        widgets::describe(ui, &response, &said);
        let painter = ui.painter_at(plot.rect);
        plot.lattice(&painter, [0.5, 0.0], [0.0, 0.5], 3, faint(ui));
        let theta = self.theta_deg.to_radians();
        // The unit circle and the arc marking θ.
        painter.circle_stroke(plot.to_screen([0.0, 0.0]), plot.scale, faint(ui));
        let steps = 48;
        let arc: Vec<Pos2> = (0..=steps)
            .map(|k| {
                let a = theta * f64::from(k) / f64::from(steps);
                plot.to_screen([0.35 * a.cos(), 0.35 * a.sin()])
            })
            .collect();
        painter.add(egui::Shape::line(
            arc,
            Stroke::new(2.0, ui.visuals().text_color()),
        ));
        let mid = theta / 2.0;
        painter.text(
            plot.to_screen([0.47 * mid.cos(), 0.47 * mid.sin()]),
            Align2::CENTER_CENTER,
            "θ",
            FontId::proportional(16.0),
            ui.visuals().text_color(),
        );
        plot.arrow(&painter, [0.0, 0.0], [1.0, 0.0], x_color(), "(1, 0)");
        let r = Mat2::from_angle(theta).mul_vec2(Vec2::new(1.0, 0.0));
        plot.arrow(&painter, [0.0, 0.0], [r.x, r.y], result_color(), "");
        painter.text(
            plot.to_screen([r.x, r.y]) + vec2(0.0, -14.0),
            Align2::CENTER_BOTTOM,
            format!(
                "({}, {})",
                widgets::fmt_fixed(r.x, 3),
                widgets::fmt_fixed(r.y, 3)
            ),
            FontId::proportional(14.0),
            plot.text_color(result_color()),
        );
    }

    fn controls1(&mut self, ui: &mut Ui) {
        ui.label("The vector (1, 0) on the unit circle, turned anticlockwise by θ, lands on (cos θ, sin θ).");
        widgets::AngleField::new(&mut self.theta_deg, "θ", -180.0..=180.0).show(ui);
        let (s, c) = self.theta_deg.to_radians().sin_cos();
        ui.label(format!(
            "cos θ = {}    sin θ = {}",
            widgets::fmt_fixed(c, 3),
            widgets::fmt_fixed(s, 3)
        ));
        ui.label("R(θ) =");
        ui.horizontal(|ui| {
            widgets::matrix(
                ui,
                "r2d-sym",
                &[
                    vec!["cos θ".into(), "−sin θ".into()],
                    vec!["sin θ".into(), "cos θ".into()],
                ],
                Some(&[x_color(), y_color()]),
            );
            ui.label("=");
            let m = Mat2::from_angle(self.theta_deg.to_radians());
            widgets::matrix2(ui, "r2d-num", &m);
        });
    }

    fn figure2(&mut self, ui: &mut Ui, narrow: bool) {
        let (plot, response) = figure_plot(
            ui,
            narrow,
            2.2,
            Sense::hover(),
            "Figure 2: the axes rotated, and a vector in both frames",
        );
        let painter = ui.painter_at(plot.rect);
        plot.lattice(&painter, [1.0, 0.0], [0.0, 1.0], 3, faint(ui));
        let r = Mat2::from_angle(self.frame_deg.to_radians());
        let xp = r.mul_vec2(Vec2::new(1.0, 0.0));
        let yp = r.mul_vec2(Vec2::new(0.0, 1.0));
        let [a, b] = self.coords;
        let rv = r.mul_vec2(Vec2::new(a, b));
        let pair = |v: Vec2<f64>| {
            format!(
                "({}, {})",
                widgets::fmt_dec(v.x, 2),
                widgets::fmt_dec(v.y, 2)
            )
        };
        let axes = if self.show_axes {
            format!(
                "; the axes turned by {}°: x' points to {}, y' to {}",
                widgets::fmt(self.frame_deg),
                pair(xp),
                pair(yp)
            )
        } else {
            String::new()
        };
        let said = format!(
            "v = {} in the fixed axes; R v = {}{axes}",
            pair(Vec2::new(a, b)),
            pair(rv)
        );
        widgets::describe(ui, &response, &said);
        if self.show_axes {
            plot.lattice(
                &painter,
                [xp.x, xp.y],
                [yp.x, yp.y],
                3,
                Stroke::new(1.0, color32(colors::Z).gamma_multiply(0.45)),
            );
            plot.arrow(
                &painter,
                [0.0, 0.0],
                [xp.x * 2.0, xp.y * 2.0],
                color32(colors::X_FAINT),
                "x'",
            );
            plot.arrow(
                &painter,
                [0.0, 0.0],
                [yp.x * 2.0, yp.y * 2.0],
                color32(colors::Y_FAINT),
                "y'",
            );
        }
        plot.arrow(&painter, [0.0, 0.0], [a, b], vector_color(), "v");
        plot.arrow(&painter, [0.0, 0.0], [rv.x, rv.y], result_color(), "Rv");
    }

    fn controls2(&mut self, ui: &mut Ui) {
        ui.label(
            "Instead of moving each point, turn the axes. A vector keeps its coordinates (a, b) in the turned axes \
             (x', y'): the arrow a·x' + b·y', described in the original axes, is the rotated vector R v.",
        );
        widgets::AngleField::new(&mut self.frame_deg, "axes turned by", -180.0..=180.0).show(ui);
        ui.horizontal(|ui| {
            let [a, b] = &mut self.coords;
            widgets::coordinate(ui, a, "coordinates  a");
            widgets::coordinate(ui, b, "b");
        });
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.show_axes, true, "rotate the axes");
            ui.selectable_value(&mut self.show_axes, false, "rotate the vector");
        });
        let r = Mat2::from_angle(self.frame_deg.to_radians());
        let [a, b] = self.coords;
        let rv = r.mul_vec2(Vec2::new(a, b));
        ui.label(format!(
            "The coordinates ({}, {}) read in the turned axes give R v = ({}, {}) in the original ones; read in \
             the original axes they give v.",
            widgets::fmt_fixed(a, 3),
            widgets::fmt_fixed(b, 3),
            widgets::fmt_fixed(rv.x, 3),
            widgets::fmt_fixed(rv.y, 3)
        ));
        // The passive reading, where most sign errors come from: the same arrow, described in
        // the turned axes, has the coordinates Rᵀ w (the axes turned by +θ read it turned by −θ).
        let back = r.transpose().mul_vec2(rv);
        ui.label(
            RichText::new(format!(
                "Read the other way (passive): the fixed arrow w = ({}, {}) has the coordinates \
                 R^T w = ({}, {}) in the turned axes, since turning the axes by +θ makes the arrow look \
                 turned by −θ. R moves arrows; R^T re-describes a fixed arrow in turned axes.",
                widgets::fmt_fixed(rv.x, 3),
                widgets::fmt_fixed(rv.y, 3),
                widgets::fmt_fixed(back.x, 3),
                widgets::fmt_fixed(back.y, 3)
            ))
            .weak(),
        );
    }

    fn figure3(&mut self, ui: &mut Ui, narrow: bool) {
        let (plot, response) = figure_plot(
            ui,
            narrow,
            2.0,
            Sense::drag(),
            "Figure 3: drag the tips of the transformed basis vectors",
        );
        widgets::describe(ui, &response, &describe_tips(self.x_image, self.y_image));
        // Drag whichever tip the pointer started nearest to.
        let mut tips = [self.x_image, self.y_image];
        if plot.drag_points(ui, &response, &mut tips, 100.0, 1e3) {
            [self.x_image, self.y_image] = tips;
        }
        for (name, tip) in [
            ("x-axis tip", &mut self.x_image),
            ("y-axis tip", &mut self.y_image),
        ] {
            let value = widgets::fmt_tip(*tip);
            plot.key_handle(ui, name, tip, 0.1, 1e3, &value);
        }
        let painter = ui.painter_at(plot.rect);
        plot.lattice(&painter, [1.0, 0.0], [0.0, 1.0], 3, faint(ui));
        let m = self.shear_matrix();
        let (xi, yi) = (self.x_image, self.y_image);
        plot.lattice(
            &painter,
            xi,
            yi,
            3,
            Stroke::new(1.0, color32(colors::Y).gamma_multiply(0.5)),
        );
        // The letter F, before (faint) and after the transform.
        letter_f(
            &plot,
            &painter,
            &Mat2::IDENTITY,
            Stroke::new(2.0, ui.visuals().weak_text_color()),
        );
        letter_f(&plot, &painter, &m, Stroke::new(3.0, vector_color()));
        plot.arrow(&painter, [0.0, 0.0], xi, x_color(), "x");
        plot.arrow(&painter, [0.0, 0.0], yi, y_color(), "y");
        for tip in [xi, yi] {
            painter.circle_stroke(
                plot.to_screen(tip),
                7.0,
                Stroke::new(1.5, ui.visuals().text_color()),
            );
        }
    }

    fn controls3(&mut self, ui: &mut Ui) {
        let f = widgets::fmt;
        ui.label(format!(
            "Drag the ringed tips: the matrix's columns are where (1, 0) and (0, 1) go, M = [x y]. The essay's \
             Figure 3 turns x by {}° and y by {}°. That M is not a rotation: shapes change (a shear or uneven \
             stretch, combined with a turn), and det M = cos {}°, not 1.",
            f(FIG3_X_DEG),
            f(FIG3_Y_DEG),
            f(FIG3_Y_DEG - FIG3_X_DEG)
        ));
        ui.horizontal(|ui| {
            let [a, b] = &mut self.x_image;
            ui.label(RichText::new("image of (1, 0):").color(widgets::readable(ui, x_color())));
            widgets::coordinate(ui, a, "x");
            widgets::coordinate(ui, b, "y");
        });
        ui.horizontal(|ui| {
            let [a, b] = &mut self.y_image;
            ui.label(RichText::new("image of (0, 1):").color(widgets::readable(ui, y_color())));
            widgets::coordinate(ui, a, "x");
            widgets::coordinate(ui, b, "y");
        });
        let m = self.shear_matrix();
        ui.horizontal(|ui| {
            ui.label("M =");
            widgets::matrix2(ui, "r2d-shear", &m);
            ui.label(format!(
                "det M = {}",
                widgets::fmt_fixed(m.determinant(), 3)
            ));
        });
        let (text, color) = match m.classify() {
            Transform2Kind::Rotation => ("a rotation", color32(colors::Y)),
            Transform2Kind::RotationWithScale => ("a rotation with scaling", color32(colors::Z)),
            Transform2Kind::Shear => (
                "a shear (or uneven stretch)",
                color32(colors::VECTOR_RESULT),
            ),
            Transform2Kind::Reflection => ("a reflection (det < 0)", color32(colors::X)),
            Transform2Kind::Singular => (
                "singular: the plane collapses (det = 0)",
                ui.visuals().error_fg_color,
            ),
        };
        ui.horizontal(|ui| {
            ui.label("M is");
            widgets::badge(ui, text, color);
        });
        ui.horizontal_wrapped(|ui| {
            if ui.button("Make it a rotation (30°)").clicked() {
                let (s, c) = 30f64.to_radians().sin_cos();
                self.x_image = [c, s];
                self.y_image = [-s, c];
            }
            let essay = format!(
                "Essay's axes ({}°, {}°)",
                widgets::fmt(FIG3_X_DEG),
                widgets::fmt(FIG3_Y_DEG)
            );
            if ui.button(essay).clicked() {
                let d = Rotation2d::default();
                self.x_image = d.x_image;
                self.y_image = d.y_image;
            }
        });
    }

    fn composition(&mut self, ui: &mut Ui, narrow: bool) {
        widgets::heading(ui, widgets::section_title("5. Order matters"), 2);
        ui.label("Apply T₁ then T₂: the matrix is T₂T₁ (right to left). Swapping the order usually changes the result.");
        ui.horizontal_wrapped(|ui| {
            for (label, slot) in [("T₁", &mut self.t1), ("T₂", &mut self.t2)] {
                let name = ui.label(label).id;
                egui::ComboBox::from_id_salt(label)
                    .selected_text(slot.name())
                    .show_ui(ui, |ui| {
                        for s in Simple::ALL {
                            ui.selectable_value(slot, s, s.name());
                        }
                    })
                    .response
                    .labelled_by(name);
            }
        });
        let (t1, t2) = (self.t1.matrix(), self.t2.matrix());
        let both = [
            ("T₂T₁: T₁ first", t2.mul_mat2(&t1)),
            ("T₁T₂: T₂ first", t1.mul_mat2(&t2)),
        ];
        let cols = if narrow { 1 } else { 2 };
        ui.columns(cols, |c| {
            for (k, (name, m)) in both.iter().enumerate() {
                let ui = &mut c[if cols == 2 { k } else { 0 }];
                ui.label(RichText::new(*name).strong());
                let side = ui.available_width().min(300.0);
                let (plot, response) = Plot2d::new(ui, side, 2.4, Sense::hover(), name);
                let column = |c: usize| {
                    format!(
                        "({}, {})",
                        widgets::fmt_dec(m.get(0, c), 2),
                        widgets::fmt_dec(m.get(1, c), 2)
                    )
                };
                let said = format!(
                    "The letter F, and F mapped by {name}: x goes to {}, y to {}",
                    column(0),
                    column(1)
                );
                widgets::describe(ui, &response, &said);
                let painter = ui.painter_at(plot.rect);
                plot.lattice(&painter, [1.0, 0.0], [0.0, 1.0], 3, faint(ui));
                letter_f(
                    &plot,
                    &painter,
                    &Mat2::IDENTITY,
                    Stroke::new(2.0, ui.visuals().weak_text_color()),
                );
                letter_f(&plot, &painter, m, Stroke::new(3.0, vector_color()));
                widgets::matrix(
                    ui,
                    &format!("r2d-comp-{k}"),
                    &[
                        vec![
                            widgets::fmt_fixed(m.get(0, 0), 3),
                            widgets::fmt_fixed(m.get(0, 1), 3),
                        ],
                        vec![
                            widgets::fmt_fixed(m.get(1, 0), 3),
                            widgets::fmt_fixed(m.get(1, 1), 3),
                        ],
                    ],
                    None,
                );
            }
        });
        let same = both[0].1.get(0, 0) == both[1].1.get(0, 0)
            && both[0].1.get(0, 1) == both[1].1.get(0, 1)
            && both[0].1.get(1, 0) == both[1].1.get(1, 0)
            && both[0].1.get(1, 1) == both[1].1.get(1, 1);
        ui.label(if same {
            "These two happen to commute: same result."
        } else {
            "Different results: T₂T₁ ≠ T₁T₂."
        });
    }
}
