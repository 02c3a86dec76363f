//! Spherical linear interpolation (essay §3.7): slerp, nlerp, component-wise lerp and Euler
//! lerp between two orientations of the aircraft, their nose paths and angular speeds, the
//! shortest and the long arc, and what the essay's formula does when the quaternions are far
//! apart or nearly equal.

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice};
use crate::widgets::Figure;
use crate::widgets::{self as w, fmt, fmt_quat, Edit};
use egui::{Color32, RichText, Ui};
use rotmath::{euler_lerp, lerp, nlerp, slerp, Arc};
use rotmath::{Euler, EulerOrder, Frame, Quat, Vec3};
use rotrender::{OrbitCamera, Scene};
use serde::{Deserialize, Serialize};

mod essay_formula;
pub mod exercises;

/// The four interpolations.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interpolation {
    #[default]
    Slerp,
    Nlerp,
    Lerp,
    EulerLerp,
}

impl Interpolation {
    pub const ALL: [Interpolation; 4] = [
        Interpolation::Slerp,
        Interpolation::Nlerp,
        Interpolation::Lerp,
        Interpolation::EulerLerp,
    ];

    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Interpolation::Slerp => "slerp",
            Interpolation::Nlerp => "nlerp",
            Interpolation::Lerp => "lerp (raw)",
            Interpolation::EulerLerp => "Euler lerp",
        }
    }

    #[must_use]
    pub fn color(self) -> Color32 {
        match self {
            Interpolation::Slerp => w::palette::ORANGE,
            Interpolation::Nlerp => w::palette::PURPLE,
            Interpolation::Lerp => w::palette::TEAL,
            Interpolation::EulerLerp => w::palette::PINK,
        }
    }

    fn index(self) -> usize {
        Interpolation::ALL
            .iter()
            .position(|m| *m == self)
            .unwrap_or(0)
    }
}

/// The lesson's state (serialized for links and the errata page).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Slerp {
    /// Start orientation: yaw, pitch, roll in degrees.
    pub from: [f64; 3],
    /// End orientation: yaw, pitch, roll in degrees.
    pub to: [f64; 3],
    /// Interpolation parameter, 0..=1.
    pub t: f64,
    /// Which arc slerp follows.
    pub arc: Arc,
    /// Which interpolation the aircraft follows.
    pub follow: Interpolation,
    /// Which paths are drawn (slerp, nlerp, lerp, Euler lerp).
    pub show: [bool; 4],
    pub camera: OrbitCamera,
    pub practice: crate::practice::Practice,
    #[serde(skip)]
    playing: bool,
    #[serde(skip)]
    errors: [Option<String>; 3],
}

impl Default for Slerp {
    fn default() -> Self {
        Self {
            from: [0.0, 0.0, 0.0],
            to: [150.0, 40.0, 70.0],
            t: 0.5,
            arc: Arc::Shortest,
            follow: Interpolation::Slerp,
            show: [true; 4],
            camera: OrbitCamera::with_distance(3.8),
            practice: Practice::default(),
            playing: false,
            errors: [None, None, None],
        }
    }
}

impl Slerp {
    /// Across the ±180° yaw seam: q_a·q_b < 0, so the essay's formula takes the long way.
    #[must_use]
    pub fn far_apart() -> Self {
        Self {
            from: [170.0, 0.0, 0.0],
            to: [-170.0, 0.0, 0.0],
            t: 0.5,
            ..Self::default()
        }
    }

    /// The same orientation at both ends: sin θ = 0 and the essay's formula gives NaN.
    #[must_use]
    pub fn equal() -> Self {
        Self {
            from: [0.0, 0.0, 0.0],
            to: [0.0, 0.0, 0.0],
            t: 0.5,
            ..Self::default()
        }
    }

    /// Lerp's path with the speed plot: smooth, only its speed varies.
    #[must_use]
    pub fn lerp_smooth() -> Self {
        Self {
            follow: Interpolation::Lerp,
            t: 0.25,
            ..Self::default()
        }
    }
}

/// The Euler convention used for the inputs: intrinsic Z, X′, Y″ — yaw about z (up), pitch
/// about the new x (right wing), roll about the newest y (nose), for the essay's axes.
pub const ORDER: EulerOrder = EulerOrder::ZXY;

/// The Euler angles (radians) of a yaw/pitch/roll triple in degrees.
#[must_use]
pub fn euler(deg: [f64; 3]) -> Euler<f64> {
    Euler::new(ORDER, Frame::Intrinsic, deg.map(f64::to_radians))
}

/// The unit quaternion of a yaw/pitch/roll triple, with the canonical sign (w ≥ 0).
#[must_use]
pub fn quat(deg: [f64; 3]) -> Quat<f64> {
    euler(deg)
        .to_quat()
        .normalize()
        .unwrap_or(Quat::IDENTITY)
        .canonical()
}

/// Each method's quaternion at `t` (lerp un-normalized, as computed).
#[must_use]
pub fn interpolate(s: &Slerp, method: Interpolation, t: f64) -> Quat<f64> {
    let (a, b) = (quat(s.from), quat(s.to));
    match method {
        Interpolation::Slerp => slerp(a, b, t, s.arc),
        Interpolation::Nlerp => nlerp(a, b, t),
        Interpolation::Lerp => lerp(a, b, t),
        Interpolation::EulerLerp => euler_lerp(&euler(s.from), &euler(s.to), t).to_quat(),
    }
}

/// For display: normalized (lerp's zero, which cannot happen for unit ends on the same side,
/// falls back to the identity).
fn display(q: Quat<f64>) -> Quat<f64> {
    q.normalize().unwrap_or(Quat::IDENTITY)
}

fn nose(q: Quat<f64>) -> Vec3<f64> {
    display(q).mul_vec3(Vec3::Y)
}

/// Angular speed (degrees of rotation per unit t) against t, from finite differences.
#[must_use]
pub fn angular_speed(s: &Slerp, method: Interpolation, samples: usize) -> Vec<[f64; 2]> {
    rotmath::angular_speed(|t| interpolate(s, method, t), samples)
        .into_iter()
        .map(|[t, v]| [t, v.to_degrees()])
        .collect()
}

const DURATION_S: f64 = 4.0;

impl Slerp {
    fn scene(&self, dark: bool) -> Scene {
        let s = self;
        let mut scene = Scene::themed(dark);
        for (i, name) in ["x", "y", "z"].iter().enumerate() {
            let c = rotrender::colors::AXES_FAINT[i];
            let dir = glam::Mat3::IDENTITY.col(i);
            scene.line(dir * 1.0, dir * 1.3, c);
            scene.label(dir * 1.4, *name, rotrender::colors::AXES[i]);
        }
        let q = display(interpolate(s, s.follow, s.t));
        scene.aircraft(glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w).as_quat(), 0.9);
        scene.unit_sphere();
        let samples = 96;
        for m in Interpolation::ALL {
            if !s.show[m.index()] {
                continue;
            }
            let c = w::rgba(m.color());
            let radius = match m {
                Interpolation::Slerp => 0.024,
                Interpolation::Nlerp => 0.018,
                Interpolation::Lerp => 0.012,
                Interpolation::EulerLerp => 0.016,
            };
            let pts: Vec<glam::Vec3> = (0..=samples)
                .map(|i| w::scene_point(nose(interpolate(s, m, i as f64 / samples as f64))))
                .collect();
            scene.polyline(&pts, radius, c);
            scene.sphere(w::scene_point(nose(interpolate(s, m, s.t))), 0.05, c);
        }
        let text = if dark {
            [0.9, 0.9, 0.92, 1.0]
        } else {
            [0.15, 0.15, 0.18, 1.0]
        };
        scene.label(w::scene_point(nose(quat(s.from)) * 1.14), "A", text);
        scene.label(w::scene_point(nose(quat(s.to)) * 1.14), "B", text);
        scene
    }

    fn orientation_fields(&mut self, ui: &mut Ui, which: usize) {
        let (name, values) = if which == 0 {
            ("A (t = 0)", &mut self.from)
        } else {
            ("B (t = 1)", &mut self.to)
        };
        ui.label(RichText::new(format!("Orientation {name}")).strong());
        let mut out = Edit::Same;
        ui.horizontal_wrapped(|ui| {
            for (i, part) in ["yaw", "pitch", "roll"].iter().enumerate() {
                ui.label(*part);
                let label = format!("{} {part}", if which == 0 { "A" } else { "B" });
                out = out.or(w::NumberField::new(&mut values[i], &label)
                    .speed(0.5)
                    .show(ui));
                ui.label("°");
            }
        });
        out.update_message(&mut self.errors[which]);
        w::field_message(ui, &self.errors[which]);
    }

    /// The figure in words: t, the method followed, how far the aircraft has turned from A
    /// and has left to B, and where its nose points.
    fn describe(&self) -> String {
        let (a, b) = (quat(self.from), quat(self.to));
        let now = display(interpolate(self, self.follow, self.t));
        let arc = match (self.follow, self.arc) {
            (Interpolation::Slerp, Arc::Shortest) => " on the shortest arc",
            (Interpolation::Slerp, Arc::Long) => " on the long arc",
            _ => "",
        };
        let deg = |x: Quat<f64>, y: Quat<f64>| w::fmt_dec(x.angle_to(y).to_degrees(), 1);
        format!(
            "t = {}, following {}{arc}: the aircraft has turned {}° from A and is {}° from B; \
             its nose points to {}",
            w::fmt_dec(self.t, 2),
            self.follow.name(),
            deg(a, now),
            deg(now, b),
            w::fmt_point(nose(now).to_array()),
        )
    }

    fn figure(&mut self, ui: &mut Ui) {
        let scene = self.scene(ui.visuals().dark_mode);
        Figure::new(
            scene,
            "The aircraft between orientations A and B with the nose paths of slerp, nlerp, lerp and Euler lerp",
        )
        .describe(self.describe())
        .max_height(440.0)
        .show(ui, &mut self.camera);
        ui.horizontal_wrapped(|ui| {
            for m in Interpolation::ALL {
                ui.label(
                    RichText::new(format!("— {}", m.name()))
                        .color(w::readable(ui, m.color()))
                        .strong(),
                );
            }
        });
    }

    fn controls(&mut self, ui: &mut Ui) {
        ui.label(
            RichText::new(
                "Yaw about z (up), then pitch about the new x (right wing), then roll about the nose (y): \
                 intrinsic Z-X'-Y'' Euler angles.",
            )
            .weak(),
        );
        self.orientation_fields(ui, 0);
        self.orientation_fields(ui, 1);
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("presets").weak());
            let presets = [
                ("Start", Slerp::default()),
                ("Across ±180° yaw", Slerp::far_apart()),
                ("Equal ends", Slerp::equal()),
                (
                    "Half turn",
                    Slerp {
                        from: [0.0; 3],
                        to: [180.0, 0.0, 0.0],
                        ..Slerp::default()
                    },
                ),
            ];
            for (name, p) in presets {
                if ui
                    .button(name)
                    .on_hover_text(format!("Preset: {name}"))
                    .clicked()
                {
                    self.from = p.from;
                    self.to = p.to;
                    self.errors = [None, None, None];
                }
            }
        });
        ui.add_space(6.0);
        ui.horizontal_wrapped(|ui| {
            let label = if self.playing { "Pause" } else { "▶ Play" };
            if ui
                .button(label)
                .on_hover_text("Play or pause the animation")
                .clicked()
            {
                if !self.playing && self.t >= 1.0 {
                    self.t = 0.0;
                }
                self.playing = !self.playing;
            }
            let old = self.t;
            let slider = egui::Slider::new(&mut self.t, 0.0..=1.0)
                .show_value(false)
                .smart_aim(false);
            let r = ui.add(slider).accessible_name("t slider");
            if r.dragged() {
                self.playing = false;
            }
            let f = w::NumberField::new(&mut self.t, "t")
                .prefix("t = ")
                .speed(0.005)
                .range(0.0..=1.0)
                .show(ui);
            if f == Edit::Rejected {
                self.errors[2] = Some(w::NOT_A_NUMBER.to_owned());
            } else if self.t != old {
                self.errors[2] = None;
            }
        });
        w::field_message(ui, &self.errors[2]);
        ui.horizontal_wrapped(|ui| {
            ui.label("slerp takes");
            ui.radio_value(&mut self.arc, Arc::Shortest, "the shortest arc");
            ui.radio_value(&mut self.arc, Arc::Long, "the long arc");
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("The aircraft follows");
            for m in Interpolation::ALL {
                ui.radio_value(&mut self.follow, m, m.name());
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("Paths:");
            for m in Interpolation::ALL {
                let i = m.index();
                ui.checkbox(
                    &mut self.show[i],
                    RichText::new(m.name()).color(w::readable(ui, m.color())),
                )
                .on_hover_text(format!("Show the {} path", m.name()));
            }
        });
    }

    fn numbers(&mut self, ui: &mut Ui, narrow: bool) {
        let s = self.clone();
        let (a, b) = (quat(s.from), quat(s.to));
        w::section(ui, "The four interpolations at this t");
        w::math(ui, &format!("q_a = {}", fmt_quat(a)));
        w::math(ui, &format!("q_b = {}", fmt_quat(b)));
        let mut rows: Vec<(String, String)> = Vec::new();
        for m in Interpolation::ALL {
            let q = interpolate(&s, m, s.t);
            let norm = q.norm();
            let extra = if m == Interpolation::Lerp {
                format!("   |q| = {}", w::fmt_dec(norm, 4))
            } else {
                String::new()
            };
            rows.push((
                m.name().to_owned(),
                format!(
                    "{}   {}° from A{extra}",
                    fmt_quat(q),
                    fmt(a.angle_to(q).to_degrees())
                ),
            ));
        }
        w::kv_rows(ui, narrow, &rows);
        let lerp_norm = interpolate(&s, Interpolation::Lerp, s.t).norm();
        if (lerp_norm - 1.0).abs() < 1e-9 {
            ui.label(
                "At this t the raw lerp is a unit quaternion (an end point, or equal ends); in between it is shorter \
                 than 1 (unless the ends are equal) and is normalized only to draw the aircraft and its path.",
            );
        } else {
            ui.label(format!(
                "The raw lerp has |q| = {} here: it is not a unit quaternion, so it is not a rotation as it stands; \
                 it is normalized only to draw the aircraft and its path.",
                w::fmt_dec(lerp_norm, 4)
            ));
        }
        let dot = a.dot(b);
        // slerp's arc setting only matters when q_a·q_b ≠ 0 (at 0 both arcs are half circles and
        // rotmath's slerp does not flip q_b).
        let same_path = match (s.arc, dot) {
            (Arc::Long, d) if d > 0.0 => {
                "nlerp and lerp follow the shortest great-circle arc, at the same rotation for every t (only |q| \
                 differs); slerp is set to the long arc, so it goes the other way round. The Euler lerp takes \
                 another path."
            }
            (Arc::Long, d) if d < 0.0 => {
                "Here q_a·q_b < 0: nlerp first flips q_b and takes the short way; the raw lerp has no sign check \
                 and goes the long way, as slerp (set to the long arc) and the essay's formula do."
            }
            (_, d) if d < 0.0 => {
                "Here q_a·q_b < 0: nlerp (like slerp) first flips q_b and takes the short way; the raw lerp has no \
                 sign check, so it goes the long way round — as the essay's formula does (below)."
            }
            _ => {
                "slerp, nlerp and lerp follow the same great circle (q_a·q_b ≥ 0 here): slerp differs from the \
                 other two only in speed (see where their markers sit), and nlerp and lerp are the same rotation \
                 at every t. The Euler lerp usually takes another path (it is slerp's own when only one angle \
                 changes)."
            }
        };
        ui.label(RichText::new(same_path).weak());
        ui.add_space(4.0);
        let series_data: Vec<(Interpolation, Vec<[f64; 2]>)> = Interpolation::ALL
            .iter()
            .map(|m| (*m, angular_speed(&s, *m, 200)))
            .collect();
        let series: Vec<w::Series> = series_data
            .iter()
            .filter(|(m, _)| s.show[m.index()])
            .map(|(m, pts)| w::Series {
                name: m.name(),
                color: m.color(),
                points: pts,
                width: match m {
                    Interpolation::Slerp => 3.0,
                    Interpolation::Nlerp => 5.0,
                    _ => 2.0,
                },
            })
            .collect();
        let width = ui.available_width().min(760.0);
        w::line_chart(
            ui,
            "Angular speed of each interpolation against t",
            egui::vec2(width, 230.0),
            &series,
            &w::ChartAxes {
                x_label: "t",
                y_label: "angular speed (degrees per unit of t)",
                log_y: false,
                x_range: [0.0, 1.0],
                y_range: None,
                marker_x: Some(s.t),
            },
        );
        let slerp_speed = &series_data[0].1;
        let (lo, hi) = slerp_speed
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[1]), hi.max(p[1]))
            });
        let first = slerp_speed.first().map_or(0.0, |p| p[1]);
        if hi < 1e-9 {
            ui.label("A and B are the same orientation: nothing moves, every speed is 0.");
        } else {
            ui.label(format!(
                "slerp's speed stays at {}° per unit t (from {} to {}): constant. nlerp and lerp speed up and slow \
                 down (when q_a·q_b ≥ 0 they have the same curve, drawn one over the other: normalizing changes the \
                 length, not the rotation); the Euler lerp's speed varies too, unless only one angle changes.",
                fmt(first),
                fmt(lo),
                fmt(hi)
            ));
        }
        crate::widgets::erratum(
            ui,
            "\"one cannot naively use linear interpolation with the coefficients of quaternions, as that will result \
             in non-smooth and unexpected jumps\"",
            "With q_b replaced by −q_b when q_a·q_b < 0, linear interpolation of the coefficients is smooth: \
             normalized, it follows slerp's great circle with no jumps; what goes wrong is its speed (fastest in the \
             middle, see the plot) and its length (|q| dips below 1). Without that sign check, between nearly \
             opposite quaternions it passes close to 0 and whips round almost at once: that is the jump. Lerping \
             Euler angles is smooth too, but follows a different path.",
        );
    }
}

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "slerp-far-apart-long-arc",
    r#"{"from": [170.0, 0.0, 0.0], "to": [-170.0, 0.0, 0.0], "t": 0.5, "arc": "Long"}"#,
)];

impl Lesson for Slerp {
    fn validate(&self) -> Result<(), String> {
        if self.from.iter().chain(&self.to).any(|v| !v.is_finite()) || !self.t.is_finite() {
            return Err("every angle and t must be a finite number".into());
        }
        if !(0.0..=1.0).contains(&self.t) {
            return Err("t must be from 0 to 1".into());
        }
        Ok(())
    }
    fn info(&self) -> LessonInfo {
        LessonInfo::new("slerp", "Spherical linear interpolation", "§3.7").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        if self.playing {
            let dt = f64::from(ui.input(|i| i.stable_dt)).min(0.1);
            self.t = (self.t + dt / DURATION_S).min(1.0);
            if self.t >= 1.0 {
                self.playing = false;
            } else {
                ui.ctx().request_repaint();
            }
        }
        ui.label(
            "Turning the aircraft from orientation A to B: each curve is the path of its nose (the rotated +y axis) on \
             the unit sphere, one colour per method; the dots are where each method is at t.",
        );
        ui.label(
            RichText::new(
                "The ends are typed as yaw, then pitch, then roll (intrinsic ZXY), not in the essay's ZYX: so the \
                 middle angle is the pitch, as in aircraft texts, and the lock (pitch ±90°, nose straight up or \
                 down) is where a pilot expects it.",
            )
            .weak(),
        );
        w::figure_and_controls(ui, cx.narrow, self, Self::figure, Self::controls);
        let (narrow, first_frame) = (cx.narrow, cx.first_frame);
        w::below_the_fold(ui, first_frame, "numbers", |ui| self.numbers(ui, narrow));
        w::below_the_fold(ui, first_frame, "essay-formula", |ui| {
            self.essay_formula(ui, narrow);
        });
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}
