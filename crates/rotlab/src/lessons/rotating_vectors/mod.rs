//! Rotating a vector with q p q* (essay §3.4): the pure quaternion p, q built with the half
//! angle, q p leaving the pure quaternions, q p q* coming back, the matrix of §3.4 filled in,
//! and the double cover (q and −q).

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice};
use crate::widgets::Figure;
use crate::widgets::{self as w, fmt, fmt_quat, fmt_sci, fmt_vec, Edit};
use egui::{RichText, Ui};
use rotmath::{Mat3, Quat, Vec3};
use rotrender::{colors, OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

pub mod exercises;
mod matrix;

const STEPS: usize = 5;

/// The lesson's state (serialized for links and the errata page).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RotatingVectors {
    /// The rotation axis as typed (any nonzero length; normalized for use).
    pub axis: [f64; 3],
    /// The rotation angle θ in degrees.
    pub angle_deg: f64,
    /// The vector v to rotate.
    pub v: [f64; 3],
    /// Steps of q p q* shown, minus one (0..=4).
    pub step: usize,
    /// Build q with the full angle θ instead of θ/2 (the mistake the half angle fixes).
    pub full_angle: bool,
    /// Use −q instead of q.
    pub negate: bool,
    pub camera: OrbitCamera,
    pub practice: crate::practice::Practice,
    #[serde(skip)]
    axis_error: Option<String>,
    #[serde(skip)]
    angle_error: Option<String>,
    #[serde(skip)]
    v_error: Option<String>,
    /// The axis handle on the sphere is being dragged (instead of the view).
    #[serde(skip)]
    dragging_axis: bool,
}

impl Default for RotatingVectors {
    fn default() -> Self {
        Self {
            axis: [1.0, 1.0, 1.0],
            angle_deg: 120.0,
            v: [0.8, 0.0, 0.6],
            step: STEPS - 1,
            full_angle: false,
            negate: false,
            camera: OrbitCamera::with_distance(3.6),
            practice: Practice::default(),
            axis_error: None,
            angle_error: None,
            v_error: None,
            dragging_axis: false,
        }
    }
}

impl RotatingVectors {
    /// v perpendicular to the axis (axis z, v = x): q p is still a pure quaternion, which the
    /// essay says cannot happen. The state the errata page opens.
    #[must_use]
    pub fn perpendicular() -> Self {
        Self {
            axis: [0.0, 0.0, 1.0],
            angle_deg: 90.0,
            v: [1.0, 0.0, 0.0],
            step: 2,
            ..Self::default()
        }
    }

    /// The rotation quaternion this state uses (half angle unless `full_angle`, negated if
    /// `negate`).
    fn q(&self) -> Quat<f64> {
        let axis = v3(self.axis);
        let theta = self.angle_deg.to_radians();
        let q = if self.full_angle {
            rotmath::essay::quat_from_axis_full_angle(axis, theta)
        } else {
            Quat::from_axis_angle(axis, theta)
        }
        .unwrap_or(Quat::IDENTITY);
        if self.negate {
            -q
        } else {
            q
        }
    }
}

fn v3(a: [f64; 3]) -> Vec3<f64> {
    Vec3::from_array(a)
}

fn axis_unit(a: [f64; 3]) -> Option<Vec3<f64>> {
    let v = v3(a);
    if !v.is_finite() || v.length() < 1e-9 {
        return None;
    }
    v.normalize().ok()
}

/// glam's matrix of the same quaternion, as an independent check.
#[must_use]
pub fn glam_matrix(q: Quat<f64>) -> Mat3<f64> {
    let m = glam::DMat3::from_quat(glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w));
    Mat3::from(m)
}

impl RotatingVectors {
    /// The figure in words: the axis, the angle, v and its image, as the figure draws them
    /// (with the half angle; the full-angle mistake is named when it is shown).
    fn describe(&self) -> String {
        let Some(n) = axis_unit(self.axis) else {
            return "No axis: the axis is the zero vector, so there is no rotation to show".into();
        };
        let theta = self.angle_deg.to_radians();
        let r = Quat::from_axis_angle(n, theta)
            .unwrap_or(Quat::IDENTITY)
            .rotate_literal(v3(self.v))
            .result;
        let full = if self.full_angle {
            "; in pink, q built with the full angle turns v by twice as much"
        } else {
            ""
        };
        format!(
            "Axis {}, θ = {}°: v = {} turns to r = {}{full}",
            w::fmt_point(n.to_array()),
            fmt(self.angle_deg),
            w::fmt_point(self.v),
            w::fmt_point(r.to_array()),
        )
    }

    fn scene(&self, dark: bool) -> Scene {
        let s = self;
        let n = axis_unit(s.axis).unwrap_or(Vec3::Z);
        let v = v3(s.v);
        let theta = s.angle_deg.to_radians();
        let good = Quat::from_axis_angle(n, theta).unwrap_or(Quat::IDENTITY);
        let r = good.rotate_literal(v).result;
        let mut scene = Scene::themed(dark);
        scene.unit_sphere();
        scene.axis_triad(
            glam::Vec3::ZERO,
            glam::Mat3::IDENTITY,
            0.55,
            colors::AXES_FAINT,
            ["x", "y", "z"],
        );
        let axis_color = if dark {
            [0.85, 0.85, 0.88, 1.0]
        } else {
            [0.25, 0.25, 0.28, 1.0]
        };
        scene.arrow(
            w::scene_point(n * -1.25),
            w::scene_point(n * 1.35),
            0.012,
            axis_color,
        );
        scene.label(w::scene_point(n * 1.48), "axis", axis_color);
        // The handle: drag it to turn the axis.
        scene.sphere(w::scene_point(n), 0.055, w::rgba(w::palette::TEAL));

        // The circle the tip of v travels on: centre (n·v)n.
        let centre = n * n.dot(v);
        let path = |angle: f64| -> Vec<glam::Vec3> {
            let steps = ((angle.abs() / 0.04).ceil() as usize).clamp(2, 400);
            (0..=steps)
                .map(|i| {
                    let a = angle * i as f64 / steps as f64;
                    w::scene_point(
                        Quat::from_axis_angle(n, a)
                            .unwrap_or(Quat::IDENTITY)
                            .mul_vec3(v),
                    )
                })
                .collect()
        };
        let faded = |c: [f32; 4]| [c[0], c[1], c[2], 0.9];
        scene.polyline(&path(theta), 0.012, faded(colors::VECTOR_RESULT));
        scene.line(w::scene_point(centre), w::scene_point(v), axis_color);
        scene.line(w::scene_point(centre), w::scene_point(r), axis_color);
        scene.arrow(glam::Vec3::ZERO, w::scene_point(v), 0.028, colors::VECTOR);
        scene.label(w::scene_point(v * 1.12), "p", colors::VECTOR);
        let final_step = s.step + 1 >= STEPS;
        let result_color = if final_step {
            colors::VECTOR_RESULT
        } else {
            [
                colors::VECTOR_RESULT[0],
                colors::VECTOR_RESULT[1],
                colors::VECTOR_RESULT[2],
                0.35,
            ]
        };
        scene.arrow(glam::Vec3::ZERO, w::scene_point(r), 0.028, result_color);
        scene.label(w::scene_point(r * 1.12), "r", colors::VECTOR_RESULT);
        if s.full_angle {
            let wrong = s.q().rotate_literal(v).result;
            let pink = w::rgba(w::palette::PINK);
            scene.polyline(&path(2.0 * theta), 0.008, [pink[0], pink[1], pink[2], 0.8]);
            scene.line(w::scene_point(centre), w::scene_point(wrong), axis_color);
            scene.arrow(glam::Vec3::ZERO, w::scene_point(wrong), 0.028, pink);
            scene.label(w::scene_point(wrong * 1.14), "r with θ, not θ/2", pink);
        }
        scene
    }

    /// Dragging that starts on the handle moves the axis instead of the view.
    fn drag_axis(&mut self, resp: &egui::Response, before: OrbitCamera) {
        let rect = resp.rect;
        if resp.drag_started() {
            let n = axis_unit(self.axis).unwrap_or(Vec3::Z);
            let handle = before.project(w::scene_point(n), rect.width(), rect.height());
            let press = resp.ctx.input(|i| i.pointer.press_origin());
            self.dragging_axis = match (handle, press) {
                (Some([hx, hy]), Some(p)) => (p - rect.min - egui::vec2(hx, hy)).length() < 16.0,
                _ => false,
            };
        }
        if self.dragging_axis && resp.dragged() {
            self.camera = before;
            if let Some(p) = resp.interact_pointer_pos() {
                if let Some(a) = before.unproject_to_unit_sphere(
                    (p - rect.min).into(),
                    rect.width(),
                    rect.height(),
                ) {
                    let round = |v: f32| (f64::from(v) * 1000.0).round() / 1000.0;
                    let axis = [round(a.x), round(a.y), round(a.z)];
                    if axis_unit(axis).is_some() {
                        self.axis = axis;
                        self.axis_error = None;
                    }
                }
            }
        }
        if resp.drag_stopped() {
            self.dragging_axis = false;
        }
    }

    fn figure(&mut self, ui: &mut Ui) {
        let scene = self.scene(ui.visuals().dark_mode);
        let before = self.camera;
        let resp = Figure::new(
            scene,
            "The unit sphere with the axis, the vector p (purple), its image r (orange) and the arc between them",
        )
        .describe(self.describe())
        .max_height(420.0)
        .show(ui, &mut self.camera);
        self.drag_axis(&resp, before);
        // The handle for the keyboard, where the figure draws it (the figure's middle when it
        // is out of view), so that arrow keys do what a drag of the handle does.
        let n = axis_unit(self.axis).unwrap_or(Vec3::Z);
        let rect = resp.rect;
        let at = self
            .camera
            .project(w::scene_point(n), rect.width(), rect.height())
            .map_or(rect.center(), |[x, y]| rect.min + egui::vec2(x, y));
        if w::DirectionHandle::new("axis handle", &mut self.axis, at).show(ui) {
            self.axis_error = None;
        }
        let pink = if self.full_angle {
            " Pink: q p q* built with the full angle."
        } else {
            ""
        };
        ui.label(
            RichText::new(format!(
                "Purple: p = v. Orange: v turned by θ about the axis (q p q* with the half angle).{pink} \
                 Drag the teal handle to turn the axis (or Tab to it and use the arrow keys); drag \
                 elsewhere to turn the view."
            ))
            .weak(),
        );
    }

    fn controls(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Axis").strong());
        let old = self.axis;
        let f = w::vec3_fields(ui, "Axis", &mut self.axis, 0.01);
        if f == Edit::Rejected {
            self.axis_error = Some(w::NOT_A_NUMBER.to_owned());
        } else if f == Edit::Changed {
            if axis_unit(self.axis).is_none() {
                self.axis = old;
                self.axis_error = Some(
                    "The zero vector has no direction, so it cannot be an axis; the previous axis is kept.".into(),
                );
            } else {
                self.axis_error = None;
            }
        }
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("presets").weak());
            for (name, a) in [
                ("x axis", [1.0, 0.0, 0.0]),
                ("y axis", [0.0, 1.0, 0.0]),
                ("z axis", [0.0, 0.0, 1.0]),
                ("(1, 1, 1)", [1.0, 1.0, 1.0]),
            ] {
                if ui
                    .button(name)
                    .on_hover_text(format!("Axis {name}"))
                    .clicked()
                {
                    self.axis = a;
                    self.axis_error = None;
                }
            }
        });
        w::field_message(ui, &self.axis_error);
        let n = axis_unit(self.axis).unwrap_or(Vec3::Z);
        ui.label(RichText::new(format!("unit axis û = {}", fmt_vec(n.to_array()))).weak());

        ui.add_space(4.0);
        w::AngleField::new(&mut self.angle_deg, "Angle θ", -360.0..=360.0)
            .max_decimals(4)
            .show(ui)
            .update_message(&mut self.angle_error);
        w::field_message(ui, &self.angle_error);

        ui.add_space(4.0);
        ui.label(RichText::new("Vector v (p = xi + yj + zk)").strong());
        w::vec3_fields(ui, "Vector v", &mut self.v, 0.01).update_message(&mut self.v_error);
        let mut make_perp = false;
        ui.horizontal(|ui| {
            make_perp = ui
                .button("Make v perpendicular to the axis")
                .on_hover_text("Remove the part of v along the axis")
                .clicked();
        });
        if make_perp {
            let v = v3(self.v);
            let mut perp = v - n * n.dot(v);
            if perp.length() < 1e-9 {
                let helper = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
                perp = n.cross(helper).normalize().unwrap_or(Vec3::X);
            }
            self.v = perp.to_array();
            self.v_error = None;
        }
        w::field_message(ui, &self.v_error);

        ui.add_space(6.0);
        ui.checkbox(
            &mut self.full_angle,
            "Build q with the full angle θ (the mistake)",
        )
        .on_hover_text("q = cos θ + û sin θ instead of cos(θ/2) + û sin(θ/2)");
        if self.full_angle {
            ui.label(
                RichText::new(
                    "With the full angle, q acts once from the left and once from the right, so v turns by 2θ (pink), \
                     not θ. Halving the angle fixes it.",
                )
                .color(w::readable(ui, w::palette::PINK)),
            );
        }
        ui.checkbox(&mut self.negate, "Use −q")
            .on_hover_text("Negate all four components of q");
        if self.negate {
            ui.label(
                "−q rotates v to the same r: the matrix below does not change, because each of its entries \
                 is a product of two components of q and the signs cancel.",
            );
        }
    }

    fn steps(&mut self, ui: &mut Ui) {
        let s = self.clone();
        let q = s.q();
        let v = v3(s.v);
        let n = axis_unit(s.axis).unwrap_or(Vec3::Z);
        let lit = q.rotate_literal(v);
        let half = if s.full_angle {
            s.angle_deg
        } else {
            s.angle_deg / 2.0
        };

        w::section(ui, "r = q p q*, one step at a time");
        ui.horizontal_wrapped(|ui| {
            if ui
                .add_enabled(self.step > 0, egui::Button::new("Previous step"))
                .clicked()
            {
                self.step -= 1;
            }
            if ui
                .add_enabled(self.step + 1 < STEPS, egui::Button::new("Next step"))
                .clicked()
            {
                self.step += 1;
            }
            if ui
                .add_enabled(self.step + 1 < STEPS, egui::Button::new("Show all steps"))
                .clicked()
            {
                self.step = STEPS - 1;
            }
            ui.label(RichText::new(format!("step {} of {STEPS}", self.step + 1)).weak());
        });
        let step_box = |ui: &mut Ui, current: bool, add: &mut dyn FnMut(&mut Ui)| {
            egui::Frame::new()
                .inner_margin(egui::Margin::symmetric(8, 4))
                .corner_radius(4.0)
                .fill(if current {
                    ui.visuals().faint_bg_color
                } else {
                    egui::Color32::TRANSPARENT
                })
                .show(ui, |ui| add(ui));
        };
        let cur = self.step;
        step_box(ui, cur == 0, &mut |ui| {
            ui.label(RichText::new("1. The vector as a pure quaternion (real part 0)").strong());
            w::math(ui, &format!("p = 0 + xi + yj + zk = {}", fmt_quat(lit.p)));
        });
        if cur >= 1 {
            step_box(ui, cur == 1, &mut |ui| {
                let title = if s.full_angle {
                    "2. The rotation quaternion, built (wrongly) with the full angle θ"
                } else {
                    "2. The rotation quaternion, built with the half angle θ/2"
                };
                ui.label(RichText::new(title).strong());
                let formula = if s.full_angle {
                    "q = cos θ + û sin θ"
                } else {
                    "q = cos(θ/2) + û sin(θ/2)"
                };
                let sign = if s.negate { "−" } else { "" };
                w::math(ui, &format!("{sign}{formula}, angle used {}°", fmt(half)));
                w::math(
                    ui,
                    &format!("q = {}   |q| = {}", fmt_quat(q), w::fmt_dec(q.norm(), 6)),
                );
            });
        }
        if cur >= 2 {
            step_box(ui, cur == 2, &mut |ui| {
                ui.label(
                    RichText::new("3. q p: the product usually leaves the pure quaternions")
                        .strong(),
                );
                w::math(ui, &format!("q p = {}", fmt_quat(lit.qp)));
                let re = lit.qp.w;
                // Re(q p) = −(q's vector part)·v = −sin(angle)(û·v); −q flips the sign.
                let sign = if s.negate { "+" } else { "−" };
                let (angle, whole) = if s.full_angle {
                    ("θ", "θ is a multiple of 180°, with the full angle")
                } else {
                    ("θ/2", "θ is a multiple of 360°")
                };
                let v_len = v.length();
                let sin_part = Vec3::new(q.x, q.y, q.z).length();
                // Why q p is pure, if it is: v = 0, v ⊥ axis, or q = ±1.
                let pure = if v_len == 0.0 {
                    Some((
                        "v = 0, so p = 0 and q p = 0, trivially pure.".to_owned(),
                        ["", ""],
                    ))
                } else if n.dot(v).abs() <= 1e-12 * v_len {
                    Some((
                        "(to rounding): v is perpendicular to the axis, so q p is still a pure quaternion."
                            .to_owned(),
                        [" (as here)", ""],
                    ))
                } else if sin_part <= 1e-12 {
                    Some((
                        format!("q = ±1 here ({whole}), so q p = ±p is pure."),
                        ["", " (as here)"],
                    ))
                } else {
                    None
                };
                if let Some((why, [here_perp, here_one])) = pure {
                    let sep = if why.starts_with('(') { " " } else { ": " };
                    ui.label(
                        RichText::new(format!("Re(q p) = {}{sep}{why}", fmt_sci(re)))
                            .color(w::readable(ui, w::palette::TEAL)),
                    );
                    let with = if s.negate { " (with −q)" } else { "" };
                    crate::widgets::erratum(
                        ui,
                        "\"the transformation inevitably distorts it into the fourth dimension … Re(qp) ≠ 0\"",
                        &format!(
                            "Re(q p) = {sign}sin({angle})(û·v){with}: it is zero whenever v is perpendicular to the \
                             axis{here_perp}, or {whole} (q = ±1){here_one}. Only then does q p stay pure; in general \
                             it does not."
                        ),
                    );
                } else {
                    ui.label(format!(
                        "Re(q p) = {sign}sin({}°)(û·v) = {}: not zero, so q p is not a pure quaternion (not a 3D vector).",
                        fmt(half),
                        if re.abs() < 1e-3 { fmt_sci(re) } else { fmt(re) }
                    ));
                    ui.label(
                        RichText::new("It would be 0 if v were perpendicular to the axis: try the button above.").weak(),
                    );
                }
            });
        }
        if cur >= 3 {
            step_box(ui, cur == 3, &mut |ui| {
                ui.label(
                    RichText::new("4. (q p) q*: multiplying by q* on the right brings it back")
                        .strong(),
                );
                w::math(ui, &format!("q p q* = {}", fmt_quat(lit.qpq_conj)));
                ui.label(format!(
                    "Re(q p q*) = {} (zero up to rounding): a pure quaternion again.",
                    fmt_sci(lit.qpq_conj.w)
                ));
            });
        }
        if cur >= 4 {
            step_box(ui, cur == 4, &mut |ui| {
                ui.label(RichText::new("5. The rotated vector is the imaginary part").strong());
                w::math(
                    ui,
                    &format!("r = Im(q p q*) = {}", fmt_vec(lit.result.to_array())),
                );
                let arrow = if s.full_angle {
                    "The pink arrow in the figure (orange is the correct turn by θ)."
                } else {
                    "The orange arrow in the figure."
                };
                ui.label(format!(
                    "|r| = {} = |v| = {}: a rotation keeps lengths. {arrow}",
                    w::fmt_dec(lit.result.length(), 6),
                    w::fmt_dec(v.length(), 6)
                ));
                if s.full_angle {
                    // v's part off the axis: where it is (nearly) zero, no turn shows.
                    let off_axis = v - n * n.dot(v);
                    let text = if off_axis.length() <= 1e-9 * v.length().max(1.0) {
                        "v lies on the axis, so no turn moves it, by θ or by 2θ: take a v off the \
                         axis to see the full angle's mistake."
                            .to_owned()
                    } else {
                        let b = lit.result - n * n.dot(lit.result);
                        let c = off_axis.cross(b).dot(n);
                        let turned = c.atan2(off_axis.dot(b)).to_degrees().rem_euclid(360.0);
                        format!(
                            "With the full angle, v turned by {}° (= 2θ mod 360°), not θ = {}°.",
                            fmt(turned),
                            fmt(s.angle_deg)
                        )
                    };
                    ui.label(RichText::new(text).color(w::readable(ui, w::palette::PINK)));
                }
            });
        }
    }
}

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "rotating-vectors-full-angle-mistake",
    r#"{"axis": [0.0, 0.0, 1.0], "angle_deg": 90.0, "v": [1.0, 0.0, 0.3], "full_angle": true}"#,
)];

impl Lesson for RotatingVectors {
    fn validate(&self) -> Result<(), String> {
        if self.axis.iter().chain(&self.v).any(|c| !c.is_finite()) || !self.angle_deg.is_finite() {
            return Err("every number must be finite".into());
        }
        if axis_unit(self.axis).is_none() {
            return Err("the axis is the zero vector, which has no direction".into());
        }
        if self.step >= STEPS {
            return Err(format!("step must be below {STEPS}"));
        }
        Ok(())
    }
    fn info(&self) -> LessonInfo {
        LessonInfo::new("rotating-vectors", "Rotating a vector with q p q*", "§3.4")
            .examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label(
            "A unit quaternion rotates a vector v by turning it into a pure quaternion p and sandwiching it: \
             r = q p q*, with q = cos(θ/2) + û sin(θ/2) for a turn by θ about the unit axis û (Cayley published \
             this in 1845, two years after Hamilton found the quaternions: erratum 11).",
        );
        if w::conventions_link(ui) {
            cx.open_request = Some(("basis-3d".to_owned(), None));
        }
        w::figure_and_controls(ui, cx.narrow, self, Self::figure, Self::controls);
        let (narrow, first_frame) = (cx.narrow, cx.first_frame);
        w::below_the_fold(ui, first_frame, "steps", |ui| self.steps(ui));
        w::below_the_fold(ui, first_frame, "matrix", |ui| self.matrix(ui, narrow));
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}
