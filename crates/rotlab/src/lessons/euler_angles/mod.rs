//! Euler angles (essay §2.3, Figure 4): yaw, pitch and roll on the aircraft, in any of the
//! 12 orders, intrinsic or extrinsic; order matters; a step-through of the three turns.

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice};
use crate::widgets;
use crate::widgets::Figure;
use egui::RichText;
use glam::Vec3;
use rotmath::{Axis, Euler, EulerOrder, Frame, Mat3};
use rotrender::{colors, OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

pub mod exercises;
mod presets;

pub use presets::{Preset, Turn, PRESETS};

/// The angles by what they do to the aircraft (essay axes: x right wing, y nose, z up).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Attitude {
    /// About z (up): the nose swings left or right.
    pub yaw_deg: f64,
    /// About x (right wing): the nose goes up or down.
    pub pitch_deg: f64,
    /// About y (nose): the wings tilt.
    pub roll_deg: f64,
}

impl Attitude {
    /// The angle that turns about `axis`.
    #[must_use]
    pub fn about(&self, axis: Axis) -> f64 {
        match axis {
            Axis::X => self.pitch_deg,
            Axis::Y => self.roll_deg,
            Axis::Z => self.yaw_deg,
        }
    }

    /// The three angles in the letter order of a Tait–Bryan `order` (each axis once).
    #[must_use]
    pub fn in_order(&self, order: EulerOrder) -> [f64; 3] {
        order.axes().map(|a| self.about(a))
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct EulerAngles {
    pub attitude: Attitude,
    pub order: EulerOrder,
    pub frame: Frame,
    /// The order of the comparison figure.
    pub other_order: EulerOrder,
    /// Step-through progress, 0 to 3 (one unit per elementary turn).
    pub step: f64,
    #[serde(skip)]
    playing: bool,
    /// Step-through reading: moving (body) axes, or fixed axes.
    pub reading: Frame,
    /// The three angles for a proper Euler order (ZXZ, …), where an axis repeats and the
    /// angles cannot be named yaw, pitch and roll.
    pub proper_deg: [f64; 3],
    /// The engine preset last chosen, while its order is still selected.
    pub preset: Option<usize>,
    pub camera: OrbitCamera,
    pub other_camera: OrbitCamera,
    pub practice: crate::practice::Practice,
}

/// Seen from in front of the right wing, so the nose and the wings both read clearly.
fn aircraft_camera() -> OrbitCamera {
    OrbitCamera {
        yaw: (-28.0f32).to_radians(),
        ..OrbitCamera::with_distance(4.6)
    }
}

impl Default for EulerAngles {
    fn default() -> Self {
        Self {
            attitude: Attitude {
                yaw_deg: 40.0,
                pitch_deg: 25.0,
                roll_deg: 30.0,
            },
            order: EulerOrder::ZYX,
            frame: Frame::Intrinsic,
            other_order: EulerOrder::XYZ,
            step: 3.0,
            playing: false,
            reading: Frame::Intrinsic,
            proper_deg: [30.0, 40.0, -20.0],
            preset: None,
            camera: aircraft_camera(),
            other_camera: aircraft_camera(),
            practice: Practice::default(),
        }
    }
}

fn axis_word(axis: Axis) -> &'static str {
    match axis {
        Axis::X => "pitch",
        Axis::Y => "roll",
        Axis::Z => "yaw",
    }
}

impl EulerAngles {
    /// The preset in force: chosen, and its order still selected (intrinsic).
    #[must_use]
    pub fn active_preset(&self) -> Option<&'static Preset> {
        let preset = PRESETS.get(self.preset?)?;
        let (order, _) = preset.app_form();
        (self.order == order && self.frame == Frame::Intrinsic).then_some(preset)
    }

    /// The sign each app axis's angle takes (x, y, z): all +1 unless a preset maps an engine
    /// whose positive turn about that axis is this app's negative one.
    fn signs(&self) -> [f64; 3] {
        self.active_preset().map_or([1.0; 3], |p| p.app_form().1)
    }

    fn euler(&self, order: EulerOrder) -> Euler<f64> {
        let degrees = if order.is_proper() {
            self.proper_deg
        } else {
            let signs = self.signs();
            order
                .axes()
                .map(|a| signs[a as usize] * self.attitude.about(a))
        };
        let angles = degrees.map(f64::to_radians);
        Euler::new(order, self.frame, angles)
    }

    /// The composed matrix for the chosen order and frame, from rotmath.
    #[must_use]
    pub fn matrix(&self) -> Mat3<f64> {
        self.euler(self.order).to_mat3()
    }

    /// The elementary turns as (axis, angle) in the order they act on the aircraft for the
    /// chosen reading, and whether each turns about moving (true) or fixed axes.
    fn elementary_turns(&self) -> [(Axis, f64); 3] {
        let (order, angles) = self.euler(self.order).intrinsic_form();
        let axes = order.axes();
        match self.reading {
            // R = R_A(a)·R_B(b)·R_C(c): about moving axes, A first.
            Frame::Intrinsic => [
                (axes[0], angles[0]),
                (axes[1], angles[1]),
                (axes[2], angles[2]),
            ],
            // The same product about fixed axes: C first, then B, then A.
            Frame::Extrinsic => [
                (axes[2], angles[2]),
                (axes[1], angles[1]),
                (axes[0], angles[0]),
            ],
        }
    }

    /// The partial rotation after `step` (0..3) of the step-through.
    fn partial(&self, step: f64) -> glam::DQuat {
        let turns = self.elementary_turns();
        let mut q = glam::DQuat::IDENTITY;
        for (k, (axis, angle)) in turns.iter().enumerate() {
            let t = (step - k as f64).clamp(0.0, 1.0);
            let r = glam::DQuat::from_axis_angle(
                glam::DVec3::from(Axis::unit::<f64>(*axis)),
                angle * t,
            );
            q = match self.reading {
                Frame::Intrinsic => q * r,
                Frame::Extrinsic => r * q,
            };
        }
        q
    }

    fn scene(&self, dark: bool, q: glam::DQuat) -> Scene {
        let mut scene = Scene::with_world_axes(dark, 1.35, ["x", "y", "z"]);
        let q = q.as_quat();
        scene.aircraft(q, 0.8);
        let body = glam::Mat3::from_quat(q);
        scene.axis_triad(Vec3::ZERO, body, 1.2, colors::AXES, ["wing", "nose", "up"]);
        scene
    }
}

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "euler-angles-step-through-fixed-axes",
    r#"{"order": "ZYX", "frame": "Intrinsic", "reading": "Extrinsic", "step": 1.5}"#,
)];

impl Lesson for EulerAngles {
    fn info(&self) -> LessonInfo {
        LessonInfo::new("euler-angles", "Euler angles", "§2.3").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut LessonContext) {
        if self.playing {
            let dt = ui.input(|i| f64::from(i.stable_dt)).min(0.1);
            self.step += dt * 0.8;
            if self.step >= 3.0 {
                self.step = 3.0;
                self.playing = false;
            }
            ui.ctx().request_repaint();
        }
        ui.label(
            "Three angles, one turn about each axis. On the aircraft (the essay's axes: x along the right wing, \
             y out of the nose, z up): yaw turns about z, pitch about x, roll about y. Which turn comes first \
             changes the result.",
        );
        if widgets::conventions_link(ui) {
            cx.open_request = Some(("basis-3d".to_owned(), None));
        }
        ui.add_space(6.0);
        widgets::figure_and_controls(ui, cx.narrow, self, Self::figure, Self::controls);
        ui.add_space(10.0);
        let first_frame = cx.first_frame;
        widgets::below_the_fold(ui, first_frame, "compare", |ui| self.compare(ui, cx));
        ui.add_space(10.0);
        widgets::below_the_fold(ui, first_frame, "erratum", |ui| {
            widgets::erratum(
                ui,
                "§2.3.3: \"α, β and γ representing yaw, pitch and roll respectively\" in R = Rz(γ)·Ry(β)·Rx(α).",
                "With the essay's own axes (y is the nose, z is up), Rx(α) tilts the nose up: α is pitch; \
                 Ry(β) turns about the nose: β is roll; Rz(γ) swings the nose sideways: γ is yaw. The sliders \
                 here are named by what they do.",
            );
        });
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}

impl EulerAngles {
    fn figure(&mut self, ui: &mut egui::Ui) {
        let turned = self.partial(self.step);
        let scene = self.scene(ui.visuals().dark_mode, turned);
        Figure::new(scene, "3D view of the aircraft turned by the Euler angles")
            .describe(self.describe(turned))
            .max_height(420.0)
            .show(ui, &mut self.camera);
    }

    /// The figure in words: the angles, how far the step-through has gone, and where the
    /// aircraft's nose (its y) and right wing (its x) point.
    fn describe(&self, turned: glam::DQuat) -> String {
        let angles = if self.order.is_proper() {
            let [a, b, c] = self.proper_deg.map(widgets::fmt);
            format!("angles {a}°, {b}°, {c}°")
        } else {
            let a = &self.attitude;
            let [y, p, r] = [a.yaw_deg, a.pitch_deg, a.roll_deg].map(widgets::fmt);
            format!("yaw {y}°, pitch {p}°, roll {r}°")
        };
        let shown = if self.step < 3.0 {
            format!(", shown {} of 3 turns in", widgets::fmt_dec(self.step, 1))
        } else {
            String::new()
        };
        let nose = widgets::fmt_point((turned * glam::DVec3::Y).to_array());
        let wing = widgets::fmt_point((turned * glam::DVec3::X).to_array());
        format!(
            "Order {}, {angles}{shown}: the nose points to {nose}, the right wing to {wing}",
            self.order
        )
    }

    fn controls(&mut self, ui: &mut egui::Ui) {
        let mut changed = false;
        if self.order.is_proper() {
            // An axis repeats (e.g. ZXZ): the angles are simply first, second and third.
            let axes = self.order.axes();
            for (k, axis) in axes.iter().enumerate() {
                let label = format!(
                    "{} angle (about {})",
                    ["1st", "2nd", "3rd"][k],
                    axis.letter().to_ascii_lowercase()
                );
                changed |=
                    widgets::AngleField::new(&mut self.proper_deg[k], &label, -180.0..=180.0)
                        .show(ui)
                        .changed();
            }
        } else {
            // The order's middle angle is the one kept within ±90°: every orientation has a
            // triple with it there (the others then cover ±180°), and there it can lock. In ZYX
            // that is the roll, about y; in ZXY the pitch.
            let middle = self.order.axes()[1];
            let range = |axis: Axis| {
                if axis == middle {
                    -90.0..=90.0
                } else {
                    -180.0..=180.0
                }
            };
            let a = &mut self.attitude;
            changed |=
                widgets::AngleField::new(&mut a.yaw_deg, "Yaw (about z, up)", range(Axis::Z))
                    .show(ui)
                    .changed();
            changed |=
                widgets::AngleField::new(&mut a.pitch_deg, "Pitch (about x, wing)", range(Axis::X))
                    .show(ui)
                    .changed();
            changed |=
                widgets::AngleField::new(&mut a.roll_deg, "Roll (about y, nose)", range(Axis::Y))
                    .show(ui)
                    .changed();
            let name = match middle {
                Axis::Z => "yaw",
                Axis::X => "pitch",
                Axis::Y => "roll",
            };
            ui.label(
                RichText::new(format!(
                    "In {} the middle angle is the {name}: it is kept within ±90°, where every \
                     orientation has a triple, and where it can lock (§2.4).",
                    self.order
                ))
                .weak(),
            );
        }
        ui.horizontal_wrapped(|ui| {
            let tait_bryan = EulerOrder::ALL.into_iter().filter(|o| !o.is_proper());
            changed |=
                widgets::order_picker(ui, "euler-order", "Order", &mut self.order, tait_bryan);
            changed |= ui
                .selectable_value(&mut self.frame, Frame::Intrinsic, "intrinsic (moving axes)")
                .changed();
            changed |= ui
                .selectable_value(&mut self.frame, Frame::Extrinsic, "extrinsic (fixed axes)")
                .changed();
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("Presets:");
            for (i, preset) in PRESETS.iter().enumerate() {
                if ui
                    .selectable_label(self.preset == Some(i), preset.name)
                    .on_hover_text(preset.line)
                    .clicked()
                {
                    self.order = preset.app_form().0;
                    self.frame = Frame::Intrinsic;
                    self.preset = Some(i);
                    changed = true;
                }
            }
        });
        match self.active_preset() {
            Some(preset) => {
                ui.label(format!("{}: {}", preset.name, preset.line));
                let mirror = if preset.det() < 0.0 {
                    " That map is a mirror (det P = −1), so this is the mirror-image conjugation: the \
                     same physical turn the engine makes, written in right-handed axes; a mirror \
                     reverses the sense of every turn, so each angle's sign here is the opposite of \
                     its sign in the engine's formula (a positive angle there turns the left-hand way)."
                } else {
                    ""
                };
                ui.label(
                    RichText::new(format!(
                        "Shown in this app's axes as transpose(P)·R·P, P taking this app's coordinates to the \
                         engine's (transpose(P) takes the engine's X, Y, Z to this app's {}).{mirror} Sources: \
                         docs/sources.md.",
                        preset
                            .axes
                            .map(|(a, s)| format!(
                                "{}{}",
                                if s < 0.0 { "−" } else { "" },
                                a.letter().to_ascii_lowercase()
                            ))
                            .join(", ")
                    ))
                    .weak(),
                );
            }
            None => self.preset = None,
        }
        if changed {
            self.step = 3.0;
            self.playing = false;
        }

        ui.add_space(6.0);
        let (order, _) = self.euler(self.order).intrinsic_form();
        let proper = order.is_proper();
        let extrinsic = self.frame == Frame::Extrinsic;
        let signs = self.signs();
        let product: Vec<String> = order
            .axes()
            .iter()
            .enumerate()
            .map(|(k, a)| {
                // Proper orders repeat an axis, so their angles are named by position (as typed).
                let typed = if extrinsic { 2 - k } else { k };
                let name = if proper {
                    ["1st", "2nd", "3rd"][typed].to_owned()
                } else if signs[*a as usize] < 0.0 {
                    format!("−{}", axis_word(*a))
                } else {
                    axis_word(*a).to_owned()
                };
                format!("R{}({name})", a.letter().to_ascii_lowercase())
            })
            .collect();
        ui.label(
            RichText::new(format!("R = {}", product.join(" · ")))
                .strong()
                .monospace(),
        );
        widgets::matrix3(ui, "euler-matrix", &self.matrix());
        let turns = self.elementary_turns();
        let words: Vec<String> = turns
            .iter()
            .map(|(a, ang)| {
                format!(
                    "{} {}°",
                    axis_word(*a),
                    widgets::fmt_fixed(ang.to_degrees(), 0)
                )
            })
            .collect();
        ui.label(format!(
            "Read on moving axes: {}. Read on fixed axes: the same turns in reverse order.",
            {
                let (order, angles) = self.euler(self.order).intrinsic_form();
                order
                    .axes()
                    .iter()
                    .zip(angles)
                    .map(|(a, ang)| {
                        format!(
                            "{} {}°",
                            axis_word(*a),
                            widgets::fmt_fixed(ang.to_degrees(), 0)
                        )
                    })
                    .collect::<Vec<_>>()
                    .join(", then ")
            }
        ));

        ui.add_space(6.0);
        ui.label(RichText::new("Step through the three turns").strong());
        ui.horizontal_wrapped(|ui| {
            ui.selectable_value(&mut self.reading, Frame::Intrinsic, "moving (body) axes");
            ui.selectable_value(&mut self.reading, Frame::Extrinsic, "fixed (world) axes");
        });
        ui.horizontal(|ui| {
            let label = if self.playing { "Pause" } else { "Play" };
            if ui.button(label).clicked() {
                if !self.playing && self.step >= 3.0 {
                    self.step = 0.0;
                }
                self.playing = !self.playing;
            }
            ui.add(egui::Slider::new(&mut self.step, 0.0..=3.0).text("step"));
        });
        ui.label(format!("In this reading: {}.", words.join(", then ")));
    }

    fn compare(&mut self, ui: &mut egui::Ui, cx: &LessonContext) {
        ui.label(RichText::new("Same three angles, another order").strong());
        ui.horizontal(|ui| {
            let tait_bryan = EulerOrder::ALL.into_iter().filter(|o| !o.is_proper());
            let other = &mut self.other_order;
            widgets::order_picker(ui, "euler-other-order", "Compare with", other, tait_bryan);
        });
        let m1 = self.matrix();
        let m2 = self.euler(self.other_order).to_mat3();
        let q1 = glam::DQuat::from(self.euler(self.order).to_quat());
        let q2 = glam::DQuat::from(self.euler(self.other_order).to_quat());
        let apart = q1.angle_between(q2).to_degrees();
        let s1 = self.scene(ui.visuals().dark_mode, q1);
        let s2 = self.scene(ui.visuals().dark_mode, q2);
        let (o1, o2) = (self.order, self.other_order);
        let cols = if cx.narrow { 1 } else { 2 };
        ui.columns(cols, |c| {
            let (left, right) = if cols == 2 {
                let (a, b) = c.split_at_mut(1);
                (&mut a[0], Some(&mut b[0]))
            } else {
                (&mut c[0], None)
            };
            let draw = |ui: &mut egui::Ui,
                        k: usize,
                        cam: &mut OrbitCamera,
                        scene: Scene,
                        order: EulerOrder,
                        m: &Mat3<f64>| {
                ui.label(RichText::new(order.to_string()).strong());
                // The matrix's columns are where the aircraft's x (right wing) and y (nose) go.
                let said = format!(
                    "Order {order}: the nose points to {}, the right wing to {}",
                    widgets::fmt_point(m.col(1).to_array()),
                    widgets::fmt_point(m.col(0).to_array())
                );
                Figure::new(scene, &format!("3D view of the aircraft in order {order}"))
                    .describe(said)
                    .max_height(300.0)
                    .show(ui, cam);
                widgets::matrix3(ui, &format!("euler-compare-{k}"), m);
            };
            draw(left, 0, &mut self.camera.clone(), s1, o1, &m1);
            match right {
                Some(ui) => draw(ui, 1, &mut self.other_camera, s2, o2, &m2),
                None => draw(left, 1, &mut self.other_camera, s2, o2, &m2),
            }
        });
        ui.label(format!(
            "The two orientations differ by a rotation of {apart:.1}°."
        ));
        // Erratum 3: adding two triples is not composing the two rotations.
        let once = glam::DQuat::from(self.euler(self.order).to_quat());
        let doubled = {
            let mut e = self.euler(self.order);
            e.angles = e.angles.map(|a| 2.0 * a);
            glam::DQuat::from(e.to_quat())
        };
        let apart_twice = (once * once).angle_between(doubled).to_degrees();
        widgets::erratum(
            ui,
            "§2.3.1: \"a set of Euler angles is a 3D vector containing the yaw, pitch and roll\".",
            &format!(
                "Add the triple to itself and you get twice the angles, R(2a); do the turn twice and you get \
                 R(a)·R(a). Here they differ by {apart_twice:.1}°. Adding triples does not compose rotations: \
                 the angles can be stored as three numbers, but adding or scaling them has no meaning for the turn."
            ),
        );
    }
}
