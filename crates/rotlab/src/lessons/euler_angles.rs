//! Euler angles (essay §2.3, Figure 4): yaw, pitch and roll on the aircraft, in any of the
//! 12 orders, intrinsic or extrinsic; order matters; a step-through of the three turns.

use crate::lesson::{Lesson, LessonContext, LessonInfo};
use crate::widgets;
use crate::widgets::Figure;
use egui::RichText;
use glam::Vec3;
use rotmath::{Axis, Euler, EulerOrder, Frame, Mat3};
use rotrender::{colors, OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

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
    pub playing: bool,
    /// Step-through reading: moving (body) axes, or fixed axes.
    pub reading: Frame,
    /// The three angles for a proper Euler order (ZXZ, …), where an axis repeats and the
    /// angles cannot be named yaw, pitch and roll.
    pub proper_deg: [f64; 3],
    /// The engine preset last chosen, while its order is still selected.
    pub preset: Option<usize>,
    pub camera: OrbitCamera,
    pub other_camera: OrbitCamera,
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
        }
    }
}

/// Engine presets, checked against each engine's documentation (see docs/sources.md for the
/// citations). Each gives the order in that engine's own axis letters and our reading of it
/// (intrinsic XYZ:(a,b,c) = Rx(a)·Ry(b)·Rz(c)). Their axes are not the essay's: a Y-up
/// engine's Y is the essay's z, so "yaw" is a turn about Y there.
pub const PRESETS: [(&str, EulerOrder, Frame, &str); 5] = [
    // Unity Manual, "Rotation and orientation in Unity": "around the z-axis, the x-axis and then
    // the y-axis ... extrinsic rotation". Left-handed, Y up. (docs/sources.md [U1]-[U5])
    ("Unity", EulerOrder::ZXY, Frame::Extrinsic, "Z, then X, then Y about fixed axes (= intrinsic YXZ); left-handed, Y up."),
    // FRotator matrix (forum-quoted FRotationTranslationMatrix) = Rz(Yaw)·Ry(−Pitch)·Rx(−Roll).
    ("Unreal", EulerOrder::ZYX, Frame::Intrinsic, "Yaw about Z, then pitch about Y, then roll about X (intrinsic ZYX); left-handed, Z up, X forward; pitch and roll signs are flipped."),
    // Godot basis.cpp set_euler YXZ: ymat * xmat * zmat; Node3D rotation_order default YXZ.
    ("Godot", EulerOrder::YXZ, Frame::Intrinsic, "EULER_ORDER_YXZ (default): R = Ry·Rx·Rz (intrinsic YXZ); Y up, −Z forward."),
    // Blender eul_to_mat3: R = Rz·Ry·Rx for rotation mode 'XYZ'.
    ("Blender", EulerOrder::XYZ, Frame::Extrinsic, "'XYZ Euler' (default): X first about fixed axes (= intrinsic ZYX); Z up."),
    // three.js Matrix4.makeRotationFromEuler 'XYZ': R = Rx·Ry·Rz, documented as intrinsic.
    ("three.js", EulerOrder::XYZ, Frame::Intrinsic, "'XYZ' (default): intrinsic, R = Rx·Ry·Rz; Y up."),
];

fn axis_word(axis: Axis) -> &'static str {
    match axis {
        Axis::X => "pitch",
        Axis::Y => "roll",
        Axis::Z => "yaw",
    }
}

impl EulerAngles {
    fn euler(&self, order: EulerOrder) -> Euler<f64> {
        let degrees = if order.is_proper() {
            self.proper_deg
        } else {
            self.attitude.in_order(order)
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

impl Lesson for EulerAngles {
    fn info(&self) -> LessonInfo {
        LessonInfo::new("euler-angles", "Euler angles", "§2.3")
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
        self.compare(ui, cx);
        ui.add_space(10.0);
        widgets::erratum(
            ui,
            "§2.3.3: \"α, β and γ representing yaw, pitch and roll respectively\" in R = Rz(γ)·Ry(β)·Rx(α).",
            "With the essay's own axes (y is the nose, z is up), Rx(α) tilts the nose up: α is pitch; \
             Ry(β) turns about the nose: β is roll; Rz(γ) swings the nose sideways: γ is yaw. The sliders \
             here are named by what they do.",
        );
    }
}

impl EulerAngles {
    fn figure(&mut self, ui: &mut egui::Ui) {
        let scene = self.scene(ui.visuals().dark_mode, self.partial(self.step));
        Figure::new(scene, "3D view of the aircraft turned by the Euler angles")
            .max_height(420.0)
            .show(ui, &mut self.camera);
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
            let a = &mut self.attitude;
            changed |=
                widgets::AngleField::new(&mut a.yaw_deg, "Yaw (about z, up)", -180.0..=180.0)
                    .show(ui)
                    .changed();
            changed |=
                widgets::AngleField::new(&mut a.pitch_deg, "Pitch (about x, wing)", -90.0..=90.0)
                    .show(ui)
                    .changed();
            changed |=
                widgets::AngleField::new(&mut a.roll_deg, "Roll (about y, nose)", -180.0..=180.0)
                    .show(ui)
                    .changed();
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
            for (i, (name, order, frame, note)) in PRESETS.into_iter().enumerate() {
                if ui
                    .selectable_label(self.preset == Some(i), name)
                    .on_hover_text(note)
                    .clicked()
                {
                    self.order = order;
                    self.frame = frame;
                    self.preset = Some(i);
                    changed = true;
                }
            }
        });
        if let Some((name, order, frame, note)) = self.preset.and_then(|i| PRESETS.get(i)) {
            if *order == self.order && *frame == self.frame {
                ui.label(RichText::new(format!("{name}: {note} In that engine's own axis letters; its axes are not the essay's (sources: docs/sources.md).")).small());
            } else {
                self.preset = None;
            }
        }
        if changed {
            self.step = 3.0;
            self.playing = false;
        }

        ui.add_space(6.0);
        let (order, _) = self.euler(self.order).intrinsic_form();
        let proper = order.is_proper();
        let extrinsic = self.frame == Frame::Extrinsic;
        let product: Vec<String> = order
            .axes()
            .iter()
            .enumerate()
            .map(|(k, a)| {
                // Proper orders repeat an axis, so their angles are named by position (as typed).
                let typed = if extrinsic { 2 - k } else { k };
                let name = if proper {
                    ["1st", "2nd", "3rd"][typed]
                } else {
                    axis_word(*a)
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
            .map(|(a, ang)| format!("{} {:.0}°", axis_word(*a), ang.to_degrees()))
            .collect();
        ui.label(format!(
            "Read on moving axes: {}. Read on fixed axes: the same turns in reverse order.",
            {
                let (order, angles) = self.euler(self.order).intrinsic_form();
                order
                    .axes()
                    .iter()
                    .zip(angles)
                    .map(|(a, ang)| format!("{} {:.0}°", axis_word(*a), ang.to_degrees()))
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
                Figure::new(scene, &format!("3D view of the aircraft in order {order}"))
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
                 R(a)·R(a). Here they differ by {apart_twice:.1}°: adding triples does not compose rotations, \
                 so a triple is not a vector."
            ),
        );
    }
}
