//! Gimbal lock (essay §2.4): a three-ring gimbal driven by Euler angles loses a degree of
//! freedom when its middle angle reaches the lock value, measured by rotmath's Jacobian.

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice};
use crate::widgets;
use crate::widgets::Figure;
use egui::RichText;
use glam::{Quat, Vec3};
use rotmath::{analyze_gimbal, Euler, EulerOrder, Frame, GimbalAnalysis, Mat3};
use rotrender::{colors, OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

pub mod exercises;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GimbalLock {
    pub order: EulerOrder,
    pub frame: Frame,
    /// The three angles in degrees, in the order's letter order.
    pub angles_deg: [f64; 3],
    /// The last "try to escape" result, shown until the angles change.
    pub escape: Option<Escape>,
    pub camera: OrbitCamera,
    pub practice: crate::practice::Practice,
}

impl Default for GimbalLock {
    /// The essay's R(α, β, γ) = Rz(γ)·Ry(β)·Rx(α) is intrinsic ZYX with angles (γ, β, α).
    fn default() -> Self {
        Self {
            order: EulerOrder::ZYX,
            frame: Frame::Intrinsic,
            angles_deg: [30.0, 60.0, 20.0],
            escape: None,
            camera: OrbitCamera::with_distance(5.2),
            practice: Practice::default(),
        }
    }
}

/// What happened when the learner asked for a small turn about the lost axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Escape {
    /// The requested turn's axis (the direction no angle rate reaches).
    pub axis: [f64; 3],
    /// Fraction (0..1) of the requested angular velocity the three angle rates can produce.
    pub reachable: f64,
    /// Off the lock: how many times the turn's own rate the angles must turn at to make it
    /// (1/σ_min: 81 at 1° from the lock, 8,100 at 0.01°).
    #[serde(default)]
    pub rates: Option<f64>,
}

/// σ_min as the page prints it: three decimals, or scientific below 0.001, where three
/// decimals would say 0.000 beside "3 of 3" (1.2e−4 at 89.99°); below 1e−12, 0 up to rounding.
fn sigma_text(sigma: f64) -> String {
    if sigma < 1e-12 {
        // 90° in radians is not exactly π/2: what is left is rounding.
        format!("0 (to rounding: {})", widgets::fmt_sci(sigma))
    } else if sigma < 1e-3 {
        widgets::fmt_sci(sigma)
    } else {
        format!("{sigma:.3}")
    }
}

/// The degrees of the turn asked for by "try to escape".
const ESCAPE_TURN_DEG: f64 = 5.0;
/// The "which angle can lock" table: the angles (degrees) that are not being tried.
const OTHER_ANGLES_DEG: [f64; 3] = [25.0, 50.0, -40.0];

fn axis_name(letter: char) -> &'static str {
    match letter {
        'X' => "pitch",
        'Y' => "roll",
        _ => "yaw",
    }
}

impl GimbalLock {
    #[must_use]
    pub fn euler(&self) -> Euler<f64> {
        Euler::new(self.order, self.frame, self.angles_deg.map(f64::to_radians))
    }

    #[must_use]
    pub fn analysis(&self) -> GimbalAnalysis {
        analyze_gimbal(&self.euler())
    }

    #[must_use]
    pub fn matrix(&self) -> Mat3<f64> {
        self.euler().to_mat3()
    }

    /// Orientations of the three rings, outer to inner, and each ring's pivot axis in the world.
    fn rings(&self) -> [(Quat, Vec3, usize); 3] {
        let (order, angles) = self.euler().intrinsic_form();
        let axes = order.axes();
        let mut frame = Quat::IDENTITY;
        let mut out = [(Quat::IDENTITY, Vec3::Z, 0); 3];
        for (k, (axis, angle)) in axes.iter().zip(angles).enumerate() {
            let a = Vec3::AXES[axis.index()];
            frame *= Quat::from_axis_angle(a, angle as f32);
            // Each ring lies in a plane containing its own pivot axis: its normal is the next
            // ring's axis (or, for the inner ring, an axis at right angles to its pivot).
            let normal_index = match k {
                0 | 1 => axes[k + 1].index(),
                _ => {
                    if axes[0] != axes[2] {
                        axes[0].index()
                    } else {
                        3 - axes[0].index() - axes[1].index()
                    }
                }
            };
            let tilt = Quat::from_rotation_arc(Vec3::Z, Vec3::AXES[normal_index]);
            out[k] = (frame * tilt, frame * a, axis.index());
        }
        out
    }

    fn scene(&self, dark: bool, analysis: &GimbalAnalysis) -> Scene {
        let mut scene = Scene::themed(dark);
        scene.ground_grid(2.0, 0.5);
        scene.axis_triad(
            Vec3::new(-1.9, -1.9, 0.0),
            glam::Mat3::IDENTITY,
            0.5,
            colors::AXES,
            ["x", "y", "z"],
        );
        let rings = self.rings();
        let radii = [1.55, 1.3, 1.05];
        for (k, (orientation, pivot, axis_index)) in rings.iter().enumerate() {
            let color = colors::AXES[*axis_index];
            scene.ring(*orientation, radii[k], color);
            // The pivot: a short rod through the ring, so aligned axes are plain to see.
            let r = radii[k] + 0.12;
            scene.arrow(-*pivot * r, *pivot * r, 0.012, color);
        }
        let q = glam::DQuat::from(self.euler().to_quat()).as_quat();
        scene.aircraft(q, 0.95);
        // The angular velocity each angle produces (the Jacobian's columns), from the centre.
        let names = ["1st", "2nd", "3rd"];
        for (c, name) in names.iter().enumerate() {
            let w = analysis.column(c);
            let w = Vec3::new(w[0] as f32, w[1] as f32, w[2] as f32);
            let idx = self.order.axes()[c].index();
            let offset = Vec3::new(0.0, 0.0, 0.0);
            scene.arrow(offset, offset + w * 0.45, 0.02, colors::AXES_FAINT[idx]);
            scene.label(offset + w * 0.55, *name, colors::AXES[idx]);
        }
        scene
    }
}

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "gimbal-lock-at-90",
    r#"{"order": "ZYX", "frame": "Intrinsic", "angles_deg": [30.0, 90.0, 20.0]}"#,
)];

impl Lesson for GimbalLock {
    fn info(&self) -> LessonInfo {
        LessonInfo::new("gimbal-lock", "Gimbal lock", "§2.4").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut LessonContext) {
        ui.label(
            "A gimbal holds the aircraft in three rings, one per Euler angle: the outer ring turns about its \
             pivot, carrying the middle ring, which carries the inner ring. When the middle angle reaches the \
             lock value, the inner ring's pivot lines up with the outer one's: two angles then make the same \
             motion, and one direction of turning cannot be reached by any small change of the angles.",
        );
        ui.label(
            RichText::new(
                "In the essay's order and axes (intrinsic ZYX, R = Rz(γ)·Ry(β)·Rx(α), with y the nose) the middle \
                 angle β turns about the nose: it is a roll. So the essay's gimbal lock is at roll ±90°, not at \
                 the \"pitch ±90°\" of aircraft texts, whose middle angle is the pitch.",
            )
            .weak(),
        );
        ui.add_space(6.0);
        let analysis = self.analysis();
        widgets::figure_and_controls(
            ui,
            cx.narrow,
            self,
            |me, ui| me.figure(ui, &analysis),
            |me, ui| me.controls(ui, &analysis),
        );
        ui.add_space(10.0);
        widgets::below_the_fold(ui, cx.first_frame, "which-angles-lock", |ui| {
            self.which_angles_lock(ui);
        });
        ui.add_space(10.0);
        widgets::below_the_fold(ui, cx.first_frame, "apollo", apollo_note);
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}

impl GimbalLock {
    /// The figure in words: the angles, and whether the gimbal is locked (and which rings then
    /// turn about one axis) or how far from the lock it is.
    fn describe(&self, analysis: &GimbalAnalysis) -> String {
        let [a, b, c] = self.angles_deg.map(widgets::fmt);
        let frame = match self.frame {
            Frame::Intrinsic => "intrinsic",
            Frame::Extrinsic => "extrinsic",
        };
        let angles = format!("Order {} {frame}, angles {a}°, {b}°, {c}°", self.order);
        match analysis.coupled.filter(|_| analysis.locked) {
            Some([i, j]) => format!(
                "Gimbal locked. {angles}: the rings of angles {} and {} turn about the same axis, \
                 so only 2 of 3 degrees of freedom are left",
                i + 1,
                j + 1
            ),
            None => format!(
                "{angles}: not locked, 3 degrees of freedom; the middle angle is {}° from the \
                 lock, σ_min {} (0 is locked)",
                widgets::fmt_dec(analysis.margin_deg, 1),
                sigma_text(analysis.min_singular_value)
            ),
        }
    }

    fn figure(&mut self, ui: &mut egui::Ui, analysis: &GimbalAnalysis) {
        let scene = self.scene(ui.visuals().dark_mode, analysis);
        Figure::new(scene, "3D view of a three-ring gimbal holding the aircraft")
            .describe(self.describe(analysis))
            .max_height(480.0)
            .show(ui, &mut self.camera);
        ui.label(
            RichText::new(
                "Faint arrows from the centre: the turn each angle makes (the Jacobian's columns). \
                 At the lock two of them lie on one line.",
            )
            .small()
            .weak(),
        );
    }

    fn controls(&mut self, ui: &mut egui::Ui, analysis: &GimbalAnalysis) {
        ui.horizontal_wrapped(|ui| {
            let all = EulerOrder::ALL.into_iter();
            widgets::order_picker(ui, "gimbal-order", "Order", &mut self.order, all);
            ui.selectable_value(&mut self.frame, Frame::Intrinsic, "intrinsic (moving axes)");
            ui.selectable_value(&mut self.frame, Frame::Extrinsic, "extrinsic (fixed axes)");
            if ui
                .button("Essay's order")
                .on_hover_text("R = Rz(γ)·Ry(β)·Rx(α): intrinsic ZYX")
                .clicked()
            {
                self.order = EulerOrder::ZYX;
                self.frame = Frame::Intrinsic;
            }
        });
        let axes = self.order.axes();
        let mut changed = false;
        for (k, axis) in axes.iter().enumerate() {
            let letter = axis.letter();
            let nth = ["1st", "2nd", "3rd"][k];
            // A proper Euler order turns about one axis twice: its angles have no aircraft names.
            let label = if self.order.is_proper() {
                format!("{nth} {letter}")
            } else {
                format!("{nth} {letter} ({})", axis_name(letter))
            };
            changed |= widgets::AngleField::new(&mut self.angles_deg[k], &label, -180.0..=180.0)
                .show(ui)
                .changed();
        }
        let lock_value = if self.order.is_proper() { 0.0 } else { 90.0 };
        ui.horizontal(|ui| {
            if ui
                .button(format!("Middle angle to {lock_value}°"))
                .clicked()
            {
                self.angles_deg[1] = lock_value;
                changed = true;
            }
            if ui.button("Middle angle to 45°").clicked() {
                self.angles_deg[1] = 45.0;
                changed = true;
            }
        });
        if changed {
            self.escape = None;
        }

        ui.add_space(6.0);
        ui.horizontal(|ui| {
            ui.label(RichText::new("Degrees of freedom").strong());
            ui.label(format!("{} of 3", analysis.dof()));
            if analysis.locked {
                widgets::badge(ui, "LOCKED", ui.visuals().error_fg_color);
            }
        });
        let sigma = analysis.min_singular_value;
        ui.horizontal_wrapped(|ui| {
            ui.label("Distance from lock: σ_min (0 = locked)");
            ui.add(
                egui::ProgressBar::new(sigma.clamp(0.0, 1.0) as f32)
                    .desired_width(140.0)
                    .text(sigma_text(sigma)),
            );
        });
        ui.label(
            RichText::new(
                "Each faint arrow in the figure is the spin that a small change of one angle makes. σ_min, the \
                 smallest singular value of the Jacobian (the three arrows side by side), is 0 exactly when the \
                 three arrows lie in one plane: then no small change of the angles turns the aircraft about the axis \
                 at right angles to that plane (the lost axis, which the escape button below asks for).",
            )
            .weak(),
        );
        let sv = analysis.singular_values;
        ui.label(format!(
            "Singular values of the Jacobian: {:.3}, {:.3}, {}   (locked below {})",
            sv[0],
            sv[1],
            sigma_text(sv[2]),
            widgets::fmt_sci(rotmath::LOCK_TOLERANCE)
        ));
        ui.label(format!(
            "The middle angle is {:.2}° from the lock.",
            analysis.margin_deg
        ));
        if let (Some([a, b]), Some(sum)) = (analysis.coupled, analysis.coupled_sum) {
            ui.label(
                RichText::new(format!(
                    "Angles {} and {} now turn about the same line: only their {} matters.",
                    a + 1,
                    b + 1,
                    if sum { "sum" } else { "difference" }
                ))
                .color(ui.visuals().error_fg_color),
            );
        }

        ui.add_space(6.0);
        ui.label(RichText::new("R =").strong());
        widgets::matrix3(ui, "gimbal-matrix", &self.matrix());
        self.essay_form(ui);

        ui.add_space(6.0);
        if ui
            .button(format!(
                "Try to escape: turn {}° about the lost axis",
                widgets::fmt(ESCAPE_TURN_DEG)
            ))
            .on_hover_text("Ask for a small turn about the axis at right angles to the two best-spread turning axes")
            .clicked()
        {
            self.escape = Some(self.escape(analysis));
        }
        if let Some(escape) = self.escape.clone() {
            let [x, y, z] = escape.axis;
            match escape.rates {
                Some(rates) => ui.label(format!(
                    "Asked for a turn about ({x:.2}, {y:.2}, {z:.2}). The three angles can make it, \
                     but at up to {} times the turn's own rate (1/σ_min, the worst direction): near the \
                     lock that grows without bound.",
                    if rates < 1e4 {
                        widgets::fmt_dec(rates, 1)
                    } else {
                        widgets::fmt_sci(rates)
                    }
                )),
                None => ui.label(format!(
                    "Asked for a turn about ({x:.2}, {y:.2}, {z:.2}). The best any small change \
                     of the three angles can do is {:.1}% of it: the gimbal is locked, and no small \
                     change of the angles produces this turn. A finite one does, once the middle angle \
                     moves off the lock: \"Do it with a quaternion\" finds those angles.",
                    escape.reachable * 100.0
                )),
            };
            if ui.button("Do it with a quaternion").clicked() {
                self.apply_escape(&escape);
            }
        }
    }

    /// The lost axis: the direction the three angle rates reach least (a left singular vector
    /// of the Jacobian for its smallest singular value), and how much of it they can reach.
    fn escape(&self, analysis: &GimbalAnalysis) -> Escape {
        let cols: Vec<glam::DVec3> = (0..3)
            .map(|c| glam::DVec3::from(analysis.column(c)))
            .collect();
        // The two columns that span the reachable plane best; their cross product is the lost axis.
        let candidates = [(0, 1), (1, 2), (0, 2)];
        let (i, j) = candidates
            .into_iter()
            .max_by(|a, b| {
                let ca = cols[a.0].cross(cols[a.1]).length();
                let cb = cols[b.0].cross(cols[b.1]).length();
                ca.total_cmp(&cb)
            })
            .unwrap_or((0, 1));
        let n = cols[i].cross(cols[j]).normalize_or_zero();
        // Least-squares reach of the three columns towards n: |J J⁺ n| = |projection on range(J)|.
        let j_mat = glam::DMat3::from_cols(cols[0], cols[1], cols[2]);
        // Locked is decided in one place, rotmath's analysis: off the lock every direction is
        // reached, at angle rates 1/σ_min times larger than the best one's.
        let reachable = if analysis.locked {
            let jjt = j_mat * j_mat.transpose();
            let along = (jjt * n).length();
            (along / analysis.singular_values[0].powi(2)).min(1.0)
        } else {
            1.0
        };
        let rates = (!analysis.locked).then(|| 1.0 / analysis.min_singular_value);
        Escape {
            axis: n.to_array(),
            reachable,
            rates,
        }
    }

    /// Turns the aircraft ESCAPE_TURN_DEG about the lost axis with a quaternion, then reads the angles back.
    fn apply_escape(&mut self, escape: &Escape) {
        let axis = rotmath::Vec3::new(escape.axis[0], escape.axis[1], escape.axis[2]);
        let Ok(turn) = rotmath::Quat::from_axis_angle(axis, ESCAPE_TURN_DEG.to_radians()) else {
            return;
        };
        let q = turn.mul_quat(self.euler().to_quat());
        let back = Euler::from_quat(q, self.order, self.frame);
        self.angles_deg = back.angles_deg();
        self.escape = None;
    }

    /// At the lock in the essay's order, the matrix depends on one angle only (§2.4).
    fn essay_form(&self, ui: &mut egui::Ui) {
        if self.order != EulerOrder::ZYX || self.frame != Frame::Intrinsic {
            return;
        }
        let [gamma, beta, alpha] = self.angles_deg;
        let rows = |theta: f64, sign: f64| -> Vec<Vec<String>> {
            let (s, c) = theta.to_radians().sin_cos();
            vec![
                vec![
                    "0".into(),
                    widgets::fmt_fixed(sign * s, 3),
                    widgets::fmt_fixed(sign * c, 3),
                ],
                vec![
                    "0".into(),
                    widgets::fmt_fixed(c, 3),
                    widgets::fmt_fixed(-s, 3),
                ],
                vec![widgets::fmt_fixed(-sign, 3), "0".into(), "0".into()],
            ]
        };
        if (beta - 90.0).abs() < 1e-9 {
            let theta = alpha - gamma;
            ui.label(format!(
                "At β = 90° this is the essay's R(θ) with θ = α − γ = {theta:.1}°:"
            ));
            widgets::matrix(
                ui,
                "gimbal-essay-form",
                &[
                    vec!["0".into(), "sin θ".into(), "cos θ".into()],
                    vec!["0".into(), "cos θ".into(), "−sin θ".into()],
                    vec!["−1".into(), "0".into(), "0".into()],
                ],
                None,
            );
            ui.add_space(4.0);
            ui.label(format!("= (with θ = {theta:.1}°)"));
            widgets::matrix(ui, "gimbal-essay-form-num", &rows(theta, 1.0), None);
        } else if (beta + 90.0).abs() < 1e-9 {
            let theta = alpha + gamma;
            ui.label(format!("At β = −90° only θ = α + γ = {theta:.1}° matters:"));
            widgets::matrix(ui, "gimbal-essay-form-num", &rows(theta, -1.0), None);
        }
    }

    /// For every order, which angle locks the gimbal: computed by the analysis, not typed in.
    fn which_angles_lock(&self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Which angle can lock? Checked now for all 12 orders").strong());
        let [a, b, c] = OTHER_ANGLES_DEG.map(widgets::fmt);
        ui.label(format!(
            "For each order, one angle at a time is set to a candidate lock value (the others stay at {a}°, {b}°, \
             {c}°) and the Jacobian's smallest singular value σ_min is computed: 0 means locked. \"Locks at\" lists \
             the middle angle's values that lock; the last two columns give σ_min with the first or the third \
             angle at 90° instead."
        ));
        let header = ["order", "locks at", "1st = 90°", "3rd = 90°"];
        let mut rows = vec![header.map(|h| RichText::new(h).strong().into()).to_vec()];
        rows.extend(lock_table().iter().map(|row| {
            vec![
                row.order.as_str().into(),
                row.locks_when.as_str().into(),
                format!("{:.2}", row.first_at_90).into(),
                format!("{:.2}", row.third_at_90).into(),
            ]
        }));
        ui.add(
            widgets::TextTable::new(rows)
                .striped(true)
                .spacing([10.0, 2.0]),
        );
        widgets::erratum(
            ui,
            "§2.4: \"the same can be shown for the case where one of α, β or γ is equal to aπ/2\" (a odd).",
            "Only the middle angle locks. With the first or the last angle at 90° the smallest singular value \
             stays well above zero (table): all three degrees of freedom remain. Proper Euler orders \
             (e.g. ZXZ) lock when the middle angle is 0° or 180° instead.",
        );
    }
}

/// One row of the "which angle can lock" table.
struct LockRow {
    order: String,
    locks_when: String,
    /// Smallest singular value with the first angle at 90°.
    first_at_90: f64,
    /// Smallest singular value with the third angle at 90°.
    third_at_90: f64,
}

/// The table for all 12 orders, computed by the analysis once (it never changes).
fn lock_table() -> &'static [LockRow] {
    static TABLE: std::sync::OnceLock<Vec<LockRow>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        EulerOrder::ALL
            .into_iter()
            .map(|order| {
                let min_sv = |k: usize, v: f64| {
                    let mut a = OTHER_ANGLES_DEG.map(f64::to_radians);
                    a[k] = v.to_radians();
                    analyze_gimbal(&Euler::new(order, Frame::Intrinsic, a)).min_singular_value
                };
                let lock_values: Vec<&str> = [
                    (-90.0, "−90°"),
                    (0.0, "0°"),
                    (90.0, "+90°"),
                    (180.0, "180°"),
                ]
                .into_iter()
                .filter(|(v, _)| min_sv(1, *v) < rotmath::LOCK_TOLERANCE)
                .map(|(_, s)| s)
                .collect();
                LockRow {
                    order: order.to_string(),
                    locks_when: lock_values.join(" or "),
                    first_at_90: min_sv(0, 90.0),
                    third_at_90: min_sv(2, 90.0),
                }
            })
            .collect()
    })
}

fn apollo_note(ui: &mut egui::Ui) {
    // A header's text does not wrap by itself: laid out here, it wraps on a small phone.
    let wrap_width = ui.available_width() - ui.spacing().indent - ui.spacing().button_padding.x;
    let title = egui::text::LayoutJob::simple(
        "Apollo and gimbal lock: what is documented".to_owned(),
        egui::TextStyle::Button.resolve(ui.style()),
        egui::Color32::PLACEHOLDER,
        wrap_width,
    );
    let title = ui.ctx().fonts_mut(|f| f.layout_job(title));
    egui::CollapsingHeader::new(egui::WidgetText::Galley(title))
        .show(ui, |ui| {
        ui.label(
            "The Apollo inertial measurement unit was a platform held steady by gyroscopes inside three gimbals; \
             the gimbal angles between the platform and the spacecraft were the Euler angles the computer read. \
             A fourth gimbal, which avoids lock, was rejected for simplicity, weight and reliability. The crews \
             were warned when the middle gimbal angle grew large. A platform that did lock had lost its \
             orientation: it needed a coarse alignment first (V41 N20), then star sightings with program P51, \
             and only then the fine alignment of P52. On Apollo 11 Michael Collins, warned by mission control \
             that he was close to gimbal lock, asked for \"a fourth gimbal for Christmas\".",
        );
        widgets::erratum_from_sources(
            ui,
            "§2.4: gimbal lock \"happened in-flight during the actual mission\" of Apollo 11, and each of three \
             gyroscopes \"measured the rotation ... in terms of yaw, pitch and roll\".",
            "The sources found (docs/sources.md) document a near approach to lock on Apollo 11, not a lock that \
             had to be undone with the stars; and the gyroscopes held the platform still — the angles were read \
             from the gimbals.",
            "docs/sources.md §2",
        );
    });
}
