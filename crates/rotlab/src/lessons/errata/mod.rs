//! Errata: each mistake found in the essay (docs/errata.md), what it says, what is true, and a
//! button that opens the lesson in the state that demonstrates it.

use crate::lesson::{AnyLesson, Lesson, LessonContext, LessonInfo};
use crate::widgets as w;
use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::sync::OnceLock;

/// One mistake.
pub struct Erratum {
    /// Number in docs/errata.md (0: not in it).
    pub number: usize,
    pub section: &'static str,
    pub title: &'static str,
    pub essay_says: &'static str,
    pub in_fact: String,
    /// Buttons: (label, lesson id, state to open it in).
    pub links: Vec<(&'static str, &'static str, Option<Value>)>,
    /// Where the proof is: a test, or, for history and other programs, the sources read.
    pub evidence: Evidence,
}

/// What backs an erratum.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Evidence {
    /// A test in crates/rotmath/tests/math/errata.rs, and its entry in docs/errata.md.
    Test,
    /// The sources read, where no test can check it (history, other programs' documentation,
    /// the essay's own bibliography): the place in docs.
    Source(&'static str),
}

/// A lesson's state for a button, written as the lesson writes its own (one serializer per
/// lesson type in the module, not two).
fn state(lesson: impl AnyLesson) -> Option<Value> {
    Some(lesson.state())
}

/// The gimbal-lock lesson at its order and frame (the essay's intrinsic ZYX) with these angles.
fn gimbal_at(angles_deg: [f64; 3]) -> Option<Value> {
    state(super::gimbal_lock::GimbalLock {
        angles_deg,
        ..Default::default()
    })
}

/// Erratum 13's counts, from rotmath's counted table (as the cost lesson shows them).
fn operation_counts() -> String {
    let table = rotmath::cost_table();
    let counts = |name: &str| {
        table.iter().find(|r| r.name == name).map_or_else(
            || "(not counted)".to_owned(),
            |r| super::cost::counts_text(&r.counts),
        )
    };
    format!(
        "Counted by running the code: quaternion → matrix {}; Euler → matrix {} (closed form) or {} (three \
         products). Per point the matrix is cheapest.",
        counts("quaternion → matrix"),
        counts("Euler → matrix (closed form)"),
        counts("Euler → matrix (three matrix products)")
    )
}

/// Every erratum, in the essay's order.
#[must_use]
pub fn errata() -> Vec<Erratum> {
    use super::{basis_3d, quaternions, rotating_vectors, slerp};
    let claims = super::conclusion::claims();
    let mut slerp_euler = slerp::Slerp::far_apart();
    slerp_euler.show = [true, false, false, true];
    slerp_euler.follow = slerp::Interpolation::EulerLerp;
    vec![
        Erratum {
            number: 1,
            section: "§2.1",
            title: "A 2×2 matrix cannot rotate about another point, nor translate",
            essay_says: "\"one may also choose to rotate the axes about a different point to the origin … without any \
                         changes to how the model is evaluated\"",
            in_fact: "A 2×2 matrix always fixes the origin (M·0 = 0). Rotating about a point c ≠ 0 by any angle but a \
                      whole turn, or translating, moves the origin, so it needs a 3×3 homogeneous matrix acting on \
                      (x, y, 1): T(c)·R(θ)·T(−c).".into(),
            links: vec![("Open: Rotation in two dimensions", "rotation-2d", None)],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 2,
            section: "§2.2",
            title: "The 3D basis vectors are transposed relative to the matrix",
            essay_says: "x = (x_x, y_x, z_x), … and M = [[x_x, y_x, z_x], [x_y, y_y, z_y], [x_z, y_z, z_z]]",
            in_fact: "M·(1, 0, 0) is M's first column, (x_x, x_y, x_z). The matrix is the usual one (columns are the images \
                      of the basis vectors); the vectors should read x = (x_x, x_y, x_z) and so on.".into(),
            links: vec![("Open: Basis vectors in three dimensions", "basis-3d", None)],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 3,
            section: "§2.3.1",
            title: "A set of Euler angles is not a vector",
            essay_says: "\"A set of Euler angles is a 3D vector containing the yaw, pitch and roll\"",
            in_fact: "It is a triple of numbers, but adding two triples does not compose the rotations (in either order) \
                      and scaling one is not \"more of the same turn\".".into(),
            links: vec![("Open: Euler angles", "euler-angles", None)],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 4,
            section: "§2.3.2",
            title: "z_r is labelled x_r",
            essay_says: "\"y_r = (0, cos θ, sin θ)   x_r = (0, −sin θ, cos θ)\"",
            in_fact: "(0, −sin θ, cos θ) is z_r = Rx(θ)·z₀, the third column of Rx(θ); x_r = (1, 0, 0), as the line \
                      before says.".into(),
            links: vec![("Open: Basis vectors, turning about x", "basis-3d", state(basis_3d::Basis3d {
                    theta_deg: 40.0,
                    ..Default::default()
                }))],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 5,
            section: "§2.3.3",
            title: "α, β, γ are pitch, roll and yaw",
            essay_says: "\"the Euler angles α, β and γ representing yaw, pitch and roll respectively … \
                         R(α, β, γ) = Rz(γ)Ry(β)Rx(α)\"",
            in_fact: "With the essay's axes (y forward, z up), α turns about x: pitch; β about y, the nose: roll; γ about z: \
                      yaw.".into(),
            links: vec![("Open: Euler angles", "euler-angles", None)],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 6,
            section: "§2.4",
            title: "Only the middle angle causes gimbal lock",
            essay_says: "\"the same can be shown for the case where one of α, β or γ is equal to aπ/2\"",
            in_fact: "Only the middle angle (β) locks, at ±90° (0° or 180° for orders like ZXZ). With α or γ at 90° all three \
                      degrees of freedom remain.".into(),
            links: vec![("Open: the lock at β = 90°", "gimbal-lock", gimbal_at([30.0, 90.0, 20.0])), ("Open: α = 90° does not lock", "gimbal-lock", gimbal_at([20.0, 0.0, 90.0]))],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 7,
            section: "§2.4",
            title: "Gimbal lock can always be left",
            essay_says: "\"the system … may even be unable to escape the gimball lock\"",
            in_fact: "At the lock the three turning axes still span a plane and the middle angle still works; turning it by \
                      any small amount restores all three freedoms. What is lost is turning about one axis instantly, \
                      and near the lock that turn is dear: the angle rates it needs grow like 1/σ_min, about 81 times \
                      the turn's own rate at 1° from the lock and 8,100 times at 0.01°.".into(),
            links: vec![("Open: Gimbal lock at β = 90° (then try to escape)", "gimbal-lock", gimbal_at([30.0, 90.0, 20.0]))],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 8,
            section: "§2.4",
            title: "−z₀ is the axis, but not because x₀ lands on it",
            essay_says: "At β = π/2, \"x₀ will always transform to −z₀. This means that this is the axis around which \
                         rotation occurs by angle θ.\"",
            in_fact: "Where one vector lands does not name a rotation's axis: R(0) also sends x₀ to −z₀, and it is a \
                      quarter turn about y. −z₀ is the axis because R(θ) is R(0) followed by a turn by θ about \
                      −z₀ = R(0)x₀: changing α or γ adds a turn about that fixed world axis.".into(),
            links: vec![(
                "Show the lock at β = 90°",
                "gimbal-lock",
                gimbal_at([30.0, 90.0, 20.0]),
            )],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 0,
            section: "§2.4",
            title: "Apollo 11's IMU is not known to have gone into gimbal lock",
            essay_says: "\"This happened in-flight during the actual mission, meaning that the unit had to be manually moved \
                         out of the gimbal lock position using the stars\"",
            in_fact: "The sources read (docs/sources.md §2) say the crew came close and manoeuvred around it (Collins' \
                      \"fourth gimbal for Christmas\"); the manual realignment describes what would have been needed. \
                      The gyros held the platform still; the attitude was read from the gimbal angles.".into(),
            links: vec![("Open: Gimbal lock at β = 90°", "gimbal-lock", gimbal_at([30.0, 90.0, 20.0]))],
            evidence: Evidence::Source("docs/sources.md §2"),
        },
        Erratum {
            number: 9,
            section: "§3.2.2",
            title: "Table 1 is transposed",
            essay_says: "Table 1: row i (−1, −k, j), row j (k, −1, −i), row k (−j, i, −1)",
            in_fact: "Read row × column (the row's unit on the left), i·j = k, as the essay's own derivation says. Table 1 \
                      lists column × row: every off-diagonal sign is flipped.".into(),
            links: vec![(
                "Show the two tables side by side",
                "quaternions",
                state(quaternions::Quaternions::essay_table()),
            )],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 10,
            section: "§3.2.3",
            title: "Distributivity does not follow from associativity",
            essay_says: "\"This associativity allows for application of useful algebraic techniques like the distributive law.\"",
            in_fact: "They are separate properties (+ is associative but does not distribute over +). Quaternions have both, \
                      so the 16-term expansion is valid — for another reason.".into(),
            links: vec![(
                "Open the 16-term expansion",
                "quaternions",
                state(quaternions::Quaternions::default()),
            )],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 11,
            section: "§3.4",
            title: "Hamilton did not find quaternions to represent rotation",
            essay_says: "\"from the very beginning, Hamilton defined them out of the need for unit quaternions to represent \
                         3D rotation\"",
            in_fact: "Hamilton found them in 1843 looking for an algebra that extends the complex numbers to three \
                      dimensions. Rodrigues had published the four parameters of a rotation in 1840, and Cayley \
                      published the rotation q p q⁻¹ in 1845 (docs/sources.md).".into(),
            links: vec![("Show q p q*", "rotating-vectors", None)],
            evidence: Evidence::Source("docs/sources.md §4"),
        },
        Erratum {
            number: 12,
            section: "§3.4",
            title: "Re(q p) is not \"inevitably\" nonzero",
            essay_says: "\"the transformation inevitably distorts it into the fourth dimension … Re(qp) ≠ 0\"",
            in_fact: "Re(q p) = −sin(θ/2)(û·v): zero whenever v is perpendicular to the axis (or θ is a multiple of \
                      360°, q = ±1). Then q p is pure — for v perpendicular, v turned by θ/2 only; q* supplies the \
                      other half.".into(),
            links: vec![(
                "Show v perpendicular to the axis",
                "rotating-vectors",
                state(rotating_vectors::RotatingVectors::perpendicular()),
            )],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 13,
            section: "§3.5",
            title: "The operation counts are not the same",
            essay_says: "\"compared to constructing a rotation matrix from Euler angles, it comprises of the same number of \
                         multiplications and additions\"",
            in_fact: operation_counts(),
            links: vec![("Show the counts", "cost", None)],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 14,
            section: "§3.5",
            title: "\"Preferred\" holds for Unity's and Unreal's computing; Godot keeps a matrix",
            essay_says: "quaternions \"are the preferred rotation option in game popular game-making frameworks like the \
                         Unity Game Engine, Unreal Engine and Godot\"",
            in_fact: "The essay says \"preferred\", not \"stored\". Unity stores a Transform's rotation as a Quaternion \
                      and shows Euler angles in the Inspector. Unreal's scene component keeps its world transform \
                      (FTransform) with the rotation as a quaternion; its relative rotation, the one the editor \
                      shows, is an FRotator (Euler angles). Godot's Node3D stores and composes a Basis (a 3×3 \
                      matrix), converting to a quaternion to interpolate. All three show Euler angles by default; \
                      Godot's Inspector can show the quaternion instead (rotation_edit_mode). \"Preferred\" holds for \
                      Unity's and Unreal's computing, not for what users edit, and not for what Godot keeps \
                      (sources: docs/sources.md §5)."
                .into(),
            links: vec![("Open the engine presets", "euler-angles", None)],
            evidence: Evidence::Source("docs/sources.md §5"),
        },
        Erratum {
            number: 15,
            section: "§3.7",
            title: "The slerp formula as written takes the long way, and divides 0 by 0",
            essay_says: "q = sin((1 − t)θ)/sin θ · q_a + sin(tθ)/sin θ · q_b, \"following the shortest arc\"",
            in_fact: "The essay never says what θ is; with Shoemake's cos θ = q_a·q_b: when q_a·q_b < 0 it turns by more \
                      than 180° (negate q_b first for the short way), and when q_a = q_b, sin θ = 0 and it gives \
                      0/0 = NaN (fall back to lerp for tiny θ).".into(),
            links: vec![
                ("Show the long way (q_a·q_b < 0)", "slerp", state(slerp::Slerp::far_apart())),
                ("Show NaN for equal ends", "slerp", state(slerp::Slerp::equal())),
            ],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 16,
            section: "§3.7",
            title: "Lerping quaternion coefficients does not jump",
            essay_says: "\"linear interpolation with the coefficients of quaternions … will result in non-smooth and \
                         unexpected jumps\"",
            in_fact: "With q_b replaced by −q_b when q_a·q_b < 0, it is smooth: normalized, it follows slerp's great \
                      circle with no jumps; only its speed varies (fastest in the middle) and the raw lerp is shorter \
                      than unit length. Without that sign check, between nearly opposite quaternions it passes close \
                      to 0 and whips round almost at once: that is the jump.".into(),
            links: vec![("Show lerp beside slerp", "slerp", state(slerp::Slerp::lerp_smooth()))],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 17,
            section: "§3.7",
            title: "Lerping Euler angles does not jump either",
            essay_says: "\"linearly interpolating between each individual Euler angle also results in non-smooth movement and \
                         unexpected jumps\"",
            in_fact: "It is smooth, but not the shortest path and not at constant speed. Wrap-around makes it go the long way: \
                      from yaw 170° to −170° it turns 340° through 0°.".into(),
            links: vec![("Show Euler lerp across ±180°", "slerp", state(slerp_euler))],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 18,
            section: "§3.5",
            title: "Storing floats costs memory, not computation",
            essay_says: "\"Storing precise non-integer numbers, called \"floating point numbers\" in a computer's memory is \
                         computationally expensive\"",
            in_fact: "Holding numbers costs memory, no arithmetic: a unit quaternion is 4 floats (16 bytes in f32), a \
                      matrix 9 (36 bytes), an Euler triple 3 (12 bytes). Using them is what computes: building the \
                      matrix, rotating points (erratum 13).".into(),
            links: vec![("Show the storage and the counts", "cost", None)],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 19,
            section: "§2.3.3",
            title: "The citation for the Tait–Bryan order names a 2023 entry",
            essay_says: "\"This is alternatively called the ZYX Tait-Bryan order (Wikipedia Contributors, 2023).\"",
            in_fact: "The essay's bibliography dates its \"Rotation matrix\" entry 2019 (accessed February 2023); its only \
                      2023 Wikipedia entry is \"Slerp\". The year is the access date, or the citation names the wrong \
                      entry: either way the text and the list disagree.".into(),
            links: vec![("Open: Euler angles", "euler-angles", None)],
            evidence: Evidence::Source("the essay's bibliography"),
        },
        Erratum {
            number: 20,
            section: "§4",
            title: "Euler angles are the smaller to store",
            essay_says: claims[0].0,
            in_fact: claims[0].1.clone(),
            links: vec![("Open the measured table", "conclusion", None)],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 21,
            section: "§4",
            title: "The costs are not on a similar level per operation",
            essay_says: claims[1].0,
            in_fact: claims[1].1.clone(),
            links: vec![("Open the measured table", "conclusion", None)],
            evidence: Evidence::Test,
        },
        Erratum {
            number: 22,
            section: "§3.6",
            title: "A quaternion is built from a handle in a few operations",
            essay_says: "quaternions \"could prove cumbersome to construct by hand, due to the numerous operations \
                         required to do so\"",
            in_fact: "Every handle but quaternion sliders builds q for you: from a unit axis and an angle that is one \
                      sine, one cosine and four multiplications (a square root and three divisions more if the axis \
                      must be made unit). The §3.6 page times four handles on you."
                .into(),
            links: vec![("Open the experiment", "usability", None)],
            evidence: Evidence::Test,
        },
    ]
}

/// The errata page has no state of its own: its buttons open other lessons. (Braces, not a
/// unit struct: its state is written `{}`, as every lesson's is an object.)
#[derive(Default, Serialize, Deserialize)]
pub struct Errata {}

/// The cards, made the first time the page is drawn and kept for the run: their texts count
/// operations and serialize the lesson states the buttons open, and the app makes every lesson
/// at start.
fn cards() -> &'static [Erratum] {
    static CARDS: OnceLock<Vec<Erratum>> = OnceLock::new();
    CARDS.get_or_init(errata)
}

impl Lesson for Errata {
    fn info(&self) -> LessonInfo {
        LessonInfo::new("errata", "Errata", "notes")
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label(
            "Mistakes found in the essay while turning it into code. Each one says what the essay says, what is true, \
             and opens the lesson that shows it, and where its proof is: a test (crates/rotmath/tests/math/errata.rs, \
             written up in docs/errata.md), or for history and other programs the sources read (docs/sources.md).",
        );
        for (i, e) in cards().iter().enumerate() {
            ui.add_space(8.0);
            w::below_the_fold(ui, cx.first_frame, ("erratum", i), |ui| card(ui, e, cx));
        }
        ui.add_space(6.0);
        w::note(
            ui,
            "Of the essay's citations, only the one in erratum 19 is checked here.",
        );
    }
}

/// One erratum as a card: its title, what the essay says, what is true, and its buttons. The
/// card is its outline: egui's faint fill is "visible, but barely so", and under a software
/// renderer six of them filling most of the page made this the slowest lesson to draw.
fn card(ui: &mut Ui, e: &Erratum, cx: &mut LessonContext) {
    egui::Frame::new()
        .stroke(egui::Stroke::new(
            1.0,
            ui.visuals().widgets.noninteractive.bg_stroke.color,
        ))
        .corner_radius(6.0)
        .inner_margin(10.0)
        .show(ui, |ui| {
            ui.set_width(ui.available_width());
            let number = if e.number > 0 {
                format!("{}. ", e.number)
            } else {
                String::new()
            };
            ui.label(
                RichText::new(format!("{number}{}  {}", e.section, e.title))
                    .strong()
                    .size(16.0),
            );
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new("The essay says:").color(ui.visuals().warn_fg_color));
                ui.label(RichText::new(e.essay_says).italics());
            });
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new("In fact:").strong());
                ui.label(e.in_fact.as_str());
            });
            let evidence = match e.evidence {
                Evidence::Test if e.number > 0 => format!(
                    "Proof and test: docs/errata.md, entry {} (crates/rotmath/tests/math/errata.rs)",
                    e.number
                ),
                Evidence::Test => "Proof and test: crates/rotmath/tests/math/errata.rs".to_owned(),
                Evidence::Source(source) => format!("No test: a question of record. Source: {source}"),
            };
            ui.label(RichText::new(evidence).small().weak());
            ui.horizontal_wrapped(|ui| {
                for (label, id, state) in &e.links {
                    if ui.button(*label).clicked() {
                        cx.open_request = Some(((*id).to_owned(), state.clone()));
                    }
                }
            });
        });
}
