//! The converter: type or paste one representation of a rotation (Euler angles in any of the
//! 12 orders, a quaternion, axis–angle, a rotation vector or a 3×3 matrix) and read all the
//! others, with copy buttons in common notations. What is typed is [`ConverterInput`];
//! [`convert_input`] reads its text fields with rotmath's strict parser and converts with
//! rotmath's pipeline ([`rotmath::convert`]), the one `rotlab convert` uses, so the two cannot
//! disagree. This file is the page; `input.rs` holds what is typed and how it is converted,
//! `text.rs` how the results read.

mod input;
mod text;

pub use input::{convert_input, ConverterInput, InputKind, QuatOrder};
pub use rotmath::{AngleUnit, Conversion, ConvertError};
pub use text::{copy_texts, f6};

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::widgets::Figure;
use crate::widgets::{self as w, fmt};
use egui::{RichText, Ui};
use rotmath::{EulerOrder, Frame, GimbalAnalysis, Quat};
use rotrender::Scene;
use serde::{Deserialize, Serialize};
use text::{c, frame_name, vec6};

/// Serialized as its [`ConverterInput`] alone (`kind`, `euler_text`, …, `camera`).
#[derive(Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Converter {
    state: ConverterInput,
    /// The last input that converted, so the figure and the results stay while a typo is fixed.
    /// Worked out by `ui` before anything reads it (not at start, when the page is not shown).
    #[serde(skip)]
    last_good: Option<Conversion>,
    #[serde(skip)]
    copied: Option<&'static str>,
}

fn order_combo(ui: &mut Ui, id: &str, label: &str, order: &mut EulerOrder) {
    egui::ComboBox::new(id, label)
        .selected_text(order.to_string())
        .show_ui(ui, |ui| {
            for o in EulerOrder::ALL {
                ui.selectable_value(order, o, o.to_string());
            }
        });
}

/// The most characters a field takes: far more than any rotation needs, and few enough that
/// laying the text out and writing the page's link stay quick every frame.
const FIELD_CHARS: usize = 1000;

fn text_field(ui: &mut Ui, text: &mut String, name: &str, hint: &str, multiline: bool) {
    let width = ui.available_width().min(340.0);
    let edit = if multiline {
        egui::TextEdit::multiline(text).desired_rows(3)
    } else {
        egui::TextEdit::singleline(text)
    };
    ui.add(
        edit.desired_width(width)
            .hint_text(hint)
            .char_limit(FIELD_CHARS)
            .font(egui::TextStyle::Monospace),
    )
    .accessible_name(format!("{name} text"));
    if text.chars().count() >= FIELD_CHARS {
        w::note(
            ui,
            &format!("A field takes at most {FIELD_CHARS} characters."),
        );
    }
}

impl Converter {
    fn input(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Type or paste one of").strong());
        ui.horizontal_wrapped(|ui| {
            for k in InputKind::ALL {
                ui.selectable_value(&mut self.state.kind, k, k.name());
            }
        });
        ui.add_space(4.0);
        let s = &mut self.state;
        match s.kind {
            InputKind::Euler => {
                ui.horizontal_wrapped(|ui| {
                    order_combo(ui, "conv-order", "order", &mut s.euler_order);
                    ui.radio_value(&mut s.euler_frame, Frame::Intrinsic, "intrinsic");
                    ui.radio_value(&mut s.euler_frame, Frame::Extrinsic, "extrinsic");
                });
                ui.horizontal_wrapped(|ui| {
                    ui.radio_value(&mut s.euler_unit, AngleUnit::Degrees, "degrees");
                    ui.radio_value(&mut s.euler_unit, AngleUnit::Radians, "radians");
                });
                text_field(ui, &mut s.euler_text, "Euler angles", "A, B, C", false);
                let axes = s.euler_order.axes().map(|a| a.to_string().to_lowercase());
                let desc = match s.euler_frame {
                    Frame::Intrinsic => format!(
                        "Turn by A about {}, then by B about the new {}, then by C about the newest {}: R = R{}(A)·R{}(B)·R{}(C).",
                        axes[0], axes[1], axes[2], axes[0], axes[1], axes[2]
                    ),
                    Frame::Extrinsic => format!(
                        "Turn by A about the fixed {}, then B about the fixed {}, then C about the fixed {}: R = R{}(C)·R{}(B)·R{}(A).",
                        axes[0], axes[1], axes[2], axes[2], axes[1], axes[0]
                    ),
                };
                ui.label(RichText::new(desc).weak());
                ui.horizontal_wrapped(|ui| {
                    ui.label(RichText::new("presets (order only, radians):").weak());
                    let presets = [
                        (
                            "three.js 'XYZ'",
                            EulerOrder::XYZ,
                            Frame::Intrinsic,
                            "type (x, y, z) [T1, T2]",
                        ),
                        (
                            "Godot 4 YXZ",
                            EulerOrder::YXZ,
                            Frame::Intrinsic,
                            "type (rotation.y, rotation.x, rotation.z) [G1, G3]",
                        ),
                        (
                            "Blender 'XYZ Euler'",
                            EulerOrder::XYZ,
                            Frame::Extrinsic,
                            "type (x, y, z) [B3]",
                        ),
                    ];
                    for (name, order, frame, how) in presets {
                        if ui
                            .button(name)
                            .on_hover_text(format!(
                                "{name}: {order} {}; {how}; see docs/sources.md",
                                frame_name(frame)
                            ))
                            .clicked()
                        {
                            s.euler_order = order;
                            s.euler_frame = frame;
                            s.euler_unit = AngleUnit::Radians;
                        }
                    }
                });
                ui.label(
                    RichText::new(
                        "three.js: intrinsic XYZ, angles (x, y, z). Godot 4 Node3D.rotation: intrinsic YXZ, so type \
                         (y, x, z). Blender 'XYZ Euler': X first about fixed axes = extrinsic XYZ. All in radians; \
                         three.js and Godot are Y-up, so their axes are not the essay's (sources: docs/sources.md §1).",
                    )
                    .size(12.5)
                    .weak(),
                );
            }
            InputKind::Quaternion => {
                ui.horizontal_wrapped(|ui| {
                    ui.radio_value(&mut s.quat_order, QuatOrder::WFirst, "w first (w, x, y, z)");
                    ui.radio_value(&mut s.quat_order, QuatOrder::WLast, "w last (x, y, z, w)");
                });
                let hint = match s.quat_order {
                    QuatOrder::WFirst => "w, x, y, z",
                    QuatOrder::WLast => "x, y, z, w",
                };
                text_field(ui, &mut s.quat_text, "Quaternion", hint, false);
                ui.label(RichText::new("Any nonzero length: it is normalized.").weak());
            }
            InputKind::AxisAngle => {
                ui.label("axis");
                text_field(ui, &mut s.axis_text, "Axis", "x, y, z", false);
                ui.horizontal_wrapped(|ui| {
                    ui.label("angle");
                    ui.radio_value(&mut s.angle_unit, AngleUnit::Degrees, "degrees");
                    ui.radio_value(&mut s.angle_unit, AngleUnit::Radians, "radians");
                });
                text_field(ui, &mut s.angle_text, "Angle", "angle", false);
            }
            InputKind::RotationVector => {
                text_field(
                    ui,
                    &mut s.rotvec_text,
                    "Rotation vector",
                    "x, y, z (radians)",
                    false,
                );
                ui.label(
                    RichText::new("The axis times the angle in radians; its length is the angle.")
                        .weak(),
                );
            }
            InputKind::Matrix => {
                text_field(
                    ui,
                    &mut s.matrix_text,
                    "Matrix",
                    "9 numbers, row by row",
                    true,
                );
                ui.label(
                    RichText::new(
                        "Nine numbers, row by row (row-major), acting on column vectors.",
                    )
                    .weak(),
                );
            }
        }
    }

    fn error(&mut self, ui: &mut Ui, e: &ConvertError) {
        w::inline_error(ui, &e.message);
        if let Some(m) = e.near_rotation {
            ui.label("It is close to a rotation (orthonormality error below 0.1 and det > 0).");
            let clicked = ui
                .horizontal(|ui| {
                    ui.button("Orthonormalize")
                        .on_hover_text(
                            "Replace the matrix by the nearest rotation: the orthogonal factor of its polar \
                             decomposition (Mat3::nearest_rotation; Gram–Schmidt would keep the first column's \
                             direction instead, which is not the nearest)",
                        )
                        .clicked()
                })
                .inner;
            if clicked {
                let r = m.to_rows();
                self.state.matrix_text = r
                    .iter()
                    .map(|row| row.iter().map(|v| c(*v)).collect::<Vec<_>>().join(" "))
                    .collect::<Vec<_>>()
                    .join("\n");
            }
        }
    }

    fn results(
        &mut self,
        ui: &mut Ui,
        cx: &mut LessonContext,
        result: &Result<Conversion, ConvertError>,
    ) {
        if result.is_err() && self.last_good.is_some() {
            ui.label(
                RichText::new("The input above is not a rotation; showing the last valid one:")
                    .weak(),
            );
        }
        let Some(conv) = self.last_good.clone() else {
            return;
        };
        let stale = result.is_err();
        let style = |t: RichText| if stale { t.weak() } else { t };
        let q = conv.quat;

        w::section(ui, "As a quaternion");
        w::math(
            ui,
            &format!(
                "w-first  (w, x, y, z) = ({}, {}, {}, {})",
                f6(q.w),
                f6(q.x),
                f6(q.y),
                f6(q.z)
            ),
        );
        w::math(
            ui,
            &format!(
                "w-last   (x, y, z, w) = ({}, {}, {}, {})",
                f6(q.x),
                f6(q.y),
                f6(q.z),
                f6(q.w)
            ),
        );
        let mut note = "Canonical sign: w ≥ 0. −q (all four signs flipped) is the same rotation; either may be stored.".to_owned();
        if let Some(tq) = conv.typed_quat {
            if tq != q {
                note.push_str(" The quaternion you typed had w < 0, so it is shown as −(your q).");
            }
        }
        if let Some(n) = conv.typed_norm {
            if (n - 1.0).abs() > 1e-12 {
                note.push_str(&format!(
                    " You typed |q| = {}; it was divided by that to make it a unit quaternion.",
                    w::fmt_dec(n, 6)
                ));
            }
        }
        ui.label(style(RichText::new(note)));

        w::section(ui, "As axis–angle and rotation vector");
        w::math(
            ui,
            &format!(
                "axis {}   angle {}° = {} rad",
                vec6(conv.axis),
                f6(conv.angle.to_degrees()),
                f6(conv.angle)
            ),
        );
        w::math(
            ui,
            &format!("rotation vector (radians) {}", vec6(conv.rotvec)),
        );

        w::section(ui, "As a matrix");
        let rows: Vec<Vec<String>> = conv
            .matrix
            .to_rows()
            .iter()
            .map(|r| r.iter().map(|v| f6(*v)).collect())
            .collect();
        let colors = [
            crate::widgets::axis_color(0),
            crate::widgets::axis_color(1),
            crate::widgets::axis_color(2),
        ];
        if cx.narrow {
            w::with_mono_size(ui, 12.0, |ui| {
                crate::widgets::matrix(ui, "conv-matrix", &rows, Some(&colors))
            });
        } else {
            crate::widgets::matrix(ui, "conv-matrix", &rows, Some(&colors));
        }
        ui.label(RichText::new("Columns: where x, y and z go (red, green, blue).").weak());

        w::section(ui, "As Euler angles");
        ui.horizontal_wrapped(|ui| {
            order_combo(
                ui,
                "conv-out-order",
                "output order",
                &mut self.state.out_order,
            );
            ui.radio_value(&mut self.state.out_frame, Frame::Intrinsic, "intrinsic out");
            ui.radio_value(&mut self.state.out_frame, Frame::Extrinsic, "extrinsic out");
        });
        let e = conv.euler;
        let d = e.angles_deg();
        w::math(
            ui,
            &format!(
                "{} {}: ({}°, {}°, {}°) = ({}, {}, {}) rad",
                e.order,
                frame_name(e.frame),
                f6(d[0]),
                f6(d[1]),
                f6(d[2]),
                f6(e.angles[0]),
                f6(e.angles[1]),
                f6(e.angles[2])
            ),
        );
        let warn = |ui: &mut Ui, what: &str, g: &GimbalAnalysis| {
            if g.locked {
                let pair = g.coupled.map_or(String::new(), |[a, b]| {
                    format!(" angles {} and {} turn about the same axis;", a + 1, b + 1)
                });
                let rule = match g.coupled_sum {
                    Some(true) => " only their sum matters",
                    Some(false) => " only their difference matters",
                    None => "",
                };
                w::inline_error(
                    ui,
                    &format!("Gimbal lock in {what}: the middle angle is at its lock value;{pair}{rule}, so one degree of freedom is lost and the angles are not unique."),
                );
            } else if g.margin_deg < 5.0 {
                ui.label(
                    RichText::new(format!(
                        "Near gimbal lock in {what}: the middle angle is {}° from its lock value.",
                        fmt(g.margin_deg)
                    ))
                    .color(ui.visuals().warn_fg_color),
                );
            }
        };
        if let Some((ie, ig)) = &conv.input_euler {
            if ie != &e {
                warn(ui, "the typed angles", ig);
            }
        }
        warn(ui, "these angles", &conv.gimbal);

        w::section(ui, "Copy as text");
        ui.label(
            RichText::new(
                "All results: right-handed axes, active rotations (the object turns), column vectors (v' = M v), \
                 quaternions w + xi + yj + zk with Hamilton's product. glam and three.js use this same quaternion \
                 convention and store it x, y, z, w; scipy's Rotation.from_quat is scalar-last [x, y, z, w]. \
                 Unity and Unreal use left-handed axes: their numbers do not carry over as they are, and no \
                 conversion is offered here.",
            )
            .weak(),
        );
        ui.horizontal_wrapped(|ui| {
            for (label, text) in copy_texts(&conv) {
                if ui.button(label).on_hover_text(&text).clicked() {
                    ui.ctx().copy_text(text);
                    self.copied = Some(label);
                }
            }
        });
        if let Some(label) = self.copied {
            ui.label(
                RichText::new(format!("Copied: {}", label.trim_start_matches("Copy "))).weak(),
            );
        }
    }

    fn figure(&mut self, ui: &mut Ui) {
        let scene = self.scene(ui.visuals().dark_mode);
        Figure::new(
            scene,
            "The aircraft turned by the converted rotation, with its axis",
        )
        .describe(self.describe())
        .max_height(360.0)
        .show(ui, &mut self.state.camera);
    }

    /// The figure in words: the rotation drawn, as an angle about an axis, and where the
    /// aircraft's nose (y) and right wing (x) point.
    fn describe(&self) -> String {
        let Some(q) = self.last_good.as_ref().map(|c| c.quat) else {
            return "No rotation yet: the input does not read as one, so the aircraft is not turned"
                .into();
        };
        let (axis, angle) = q.to_axis_angle();
        let turn = if angle.abs() < 1e-9 {
            "No turn (the identity)".to_owned()
        } else {
            format!(
                "A turn of {}° about {}",
                w::fmt_dec(angle.to_degrees(), 1),
                w::fmt_point(axis.to_array())
            )
        };
        format!(
            "{turn}: the nose points to {}, the right wing to {}",
            w::fmt_point(q.mul_vec3(rotmath::Vec3::Y).to_array()),
            w::fmt_point(q.mul_vec3(rotmath::Vec3::X).to_array()),
        )
    }

    fn scene(&self, dark: bool) -> Scene {
        let mut scene = Scene::themed(dark);
        let q = self.last_good.as_ref().map_or(Quat::IDENTITY, |c| c.quat);
        scene.ground_grid(1.5, 0.5);
        scene.axis_triad(
            glam::Vec3::ZERO,
            glam::Mat3::IDENTITY,
            1.3,
            rotrender::colors::AXES_FAINT,
            ["x", "y", "z"],
        );
        scene.aircraft(glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w).as_quat(), 0.8);
        if let Some(conv) = &self.last_good {
            if conv.angle > 1e-9 {
                let a = conv.axis;
                let a = glam::Vec3::new(a.x as f32, a.y as f32, a.z as f32);
                let color = w::rgba(w::palette::TEAL);
                scene.arrow(-a * 1.2, a * 1.45, 0.012, color);
                scene.label(a * 1.58, "axis", color);
            }
        }
        scene
    }
}

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "converter-gimbal-lock",
    r#"{"kind": "Euler", "euler_text": "10, 90, 40", "euler_order": "ZYX"}"#,
)];

impl Lesson for Converter {
    fn info(&self) -> LessonInfo {
        LessonInfo::new("converter", "Converter", "tool").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label("Type one representation of a rotation; all the others follow, computed with rotmath in f64 exactly as `rotlab convert` does.");
        if w::conventions_link(ui) {
            cx.open_request = Some(("basis-3d".to_owned(), None));
        }
        let mut result = convert_input(&self.state);
        if let Ok(conv) = &result {
            // A state that came from a link or storage shows its own figure from the first frame.
            self.last_good = Some(conv.clone());
        }
        w::figure_and_controls(ui, cx.narrow, self, Self::figure, |this, ui| {
            this.input(ui);
            result = convert_input(&this.state);
            if let Ok(conv) = &result {
                this.last_good = Some(conv.clone());
            }
            if let Err(e) = &result {
                this.error(ui, e);
            }
        });
        let first_frame = cx.first_frame;
        w::below_the_fold(ui, first_frame, "results", |ui| {
            self.results(ui, cx, &result);
        });
    }
}
