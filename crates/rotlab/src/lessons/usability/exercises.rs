//! Practice for §3.6, the handles: how far an Arcball drag turns the object, what a quaternion
//! slider does to the other three components, and which single Euler slider reaches a target.

use crate::practice::*;
use rotmath::{Euler, EulerOrder, Frame};

pub const KINDS: &[Kind] = &[
    Kind {
        name: "Arcball angle",
        generate: arcball_angle,
    },
    Kind {
        name: "quaternion slider",
        generate: quaternion_slider,
    },
    Kind {
        name: "one Euler slider?",
        generate: one_slider,
    },
];

fn arcball_angle(rng: &mut Rng) -> Exercise {
    // Ask for the turn from the arc, or the arc for a turn.
    let from_arc = rng.below(2) == 0;
    let arc = if rng.nice() {
        rng.pick(&[10i64, 15, 20, 30, 45, 60])
    } else {
        rng.int(1, 89)
    } as f64;
    let turn = 2.0 * arc;
    let (question, want, half, same) = if from_arc {
        (
            format!(
                "With the Arcball, you drag from p₀ to p₁, an arc of {arc}° on the ball. By what \
                 angle does the object turn?"
            ),
            turn,
            arc / 2.0,
            arc,
        )
    } else {
        (
            format!(
                "With the Arcball, you want the object to turn by {turn}°. Along what arc of the \
                 ball do you drag?"
            ),
            arc,
            turn * 2.0,
            turn,
        )
    };
    // What each known slip gives: where two give the same angle, both are named.
    let mistakes = [
        Mistake {
            name: "the turn as the arc",
            answer: vec![same],
            message: "The Arcball turns by twice the arc: p₁ p₀* has real part cos φ, the half \
                      angle of a turn by 2φ."
                .to_owned(),
        },
        Mistake {
            name: "halving for doubling",
            answer: vec![half],
            message: "The other way round: the turn is twice the arc, not half.".to_owned(),
        },
    ];
    Exercise {
        question,
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "degrees",
            count: 1,
        }],
        tolerance: "within 0.5°".to_owned(),
        hint:
            "The drag's turn is p₁ p₀*, two unit pure quaternions: its real part is p₀·p₁ = cos φ, \
               and a unit quaternion with real part cos φ turns by 2φ."
                .to_owned(),
        solution: vec![
            "p₁ p₀* = (p₀·p₁, p₀ × p₁) = cos φ + û sin φ, with φ the arc and û along p₀ × p₁."
                .to_owned(),
            "That is q for a turn by 2φ about û (§3.4's half angle, seen from the other side)."
                .to_owned(),
            format!("Arc {arc}°, turn {turn}°."),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers()[0];
            let near = |d: f64| (g - d).abs() <= 0.5;
            if near(want) {
                return Verdict::right(format!("An arc of {arc}° turns the object by {turn}°."));
            }
            // Dragged the other way round the ball, 180° − φ, the turn is by 360° − 2φ about
            // the reversed axis: the same rotation (−q).
            if !from_arc && near(180.0 - arc) {
                return Verdict::right(format!(
                    "An arc of {}° the other way turns by {}° about the reversed axis: the same \
                     rotation as {turn}° (its quaternion is −q). The short way is {arc}°.",
                    180.0 - arc,
                    360.0 - turn
                ));
            }
            if let Some(v) = mistake_made(&[g], &mistakes, same_angle, &format!("an arc of {arc}°"))
            {
                return v;
            }
            // Radians are checked as degrees: 0.5 in radians would be 29°.
            if (g.to_degrees() - want).abs() <= 0.5 {
                return Verdict::wrong(format!(
                    "That is {}° in radians: the answer is in degrees.",
                    crate::widgets::fmt(want)
                ));
            }
            Verdict::wrong(format!(
                "{}° is not it: the turn is twice the arc.",
                crate::widgets::fmt(g)
            ))
        }),
        ghost: None,
        summary: format!("ask={} arc={arc}", if from_arc { "turn" } else { "arc" }),
    }
}

/// A typed angle and a mistake's angle agree to 0.5°.
fn same_angle(g: &[f64], m: &[f64]) -> bool {
    g.len() == 1 && m.len() == 1 && (g[0] - m[0]).abs() <= 0.5
}

/// A typed part and a mistake's part agree to 0.005.
fn same_part(g: &[f64], m: &[f64]) -> bool {
    g.len() == 1 && m.len() == 1 && (g[0] - m[0]).abs() <= 0.005
}

fn quaternion_slider(rng: &mut Rng) -> Exercise {
    // A unit quaternion of hand-sized parts, and a new value for one component.
    let q0 = if rng.nice() {
        rng.pick(&[
            [0.5, 0.5, 0.5, 0.5],
            [0.6, 0.0, 0.8, 0.0],
            [0.0, 0.6, 0.0, 0.8],
        ])
    } else {
        loop {
            let v = [(); 4].map(|()| rng.int(-9, 9) as f64 / 10.0);
            let n: f64 = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            // At least two parts not 0: whichever one moves, the other three have some length
            // to scale.
            if n > 0.5 && v.iter().filter(|x| **x != 0.0).count() >= 2 {
                break v.map(|x| (x / n * 1000.0).round() / 1000.0);
            }
        }
    };
    let i = rng.below(4);
    let value = if rng.nice() {
        rng.pick(&[0.0, 0.6, 0.8])
    } else {
        rng.int(-9, 9) as f64 / 10.0
    };
    let asked = (i + 1 + rng.below(3)) % 4;
    let names = ["w", "x", "y", "z"];
    let rest: f64 = (0..4).filter(|&k| k != i).map(|k| q0[k] * q0[k]).sum();
    let scale = if rest > 1e-12 {
        ((1.0 - value * value) / rest).sqrt()
    } else {
        0.0
    };
    let want = super::renormalize_others(q0, i, value)[asked];
    let unscaled = q0[asked];
    let squared = q0[asked] * scale * scale;
    let (moved, other) = (names[i], names[asked]);
    // All four divided by the new length, the moved one too: it no longer has its value.
    let mut all_four = q0;
    all_four[i] = value;
    let len = all_four.iter().map(|x| x * x).sum::<f64>().sqrt();
    let normalized = all_four[asked] / len;
    let mistakes = [
        Mistake {
            name: "leaving it as it was",
            answer: vec![unscaled],
            message: format!(
                "{other} cannot stay as it was: with {moved} moved, |q| would no longer be 1."
            ),
        },
        Mistake {
            name: "scaling by the ratio of the squares",
            answer: vec![squared],
            message: "That scales by the ratio of the squares; the components scale by its \
                      square root."
                .to_owned(),
        },
        Mistake {
            name: "normalizing all four",
            answer: vec![normalized],
            message: format!(
                "That divides all four by the new length, {moved} too, and {moved} would then \
                 no longer be {}: the page keeps {moved} where you put it and scales only the \
                 other three.",
                crate::widgets::fmt(value)
            ),
        },
    ];
    Exercise {
        question: format!(
            "The quaternion sliders hold q = ({}) as w, x, y, z. You move the {moved} slider to \
             {}; the page scales the other three alike to keep |q| = 1. What does {other} become?",
            list(&q0),
            crate::widgets::fmt(value)
        ),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: other,
            count: 1,
        }],
        tolerance: "within 0.005".to_owned(),
        hint:
            "The other three must now hold 1 − (new value)² between them, in the same proportions: \
               each is multiplied by √((1 − v²)/(their old sum of squares))."
                .to_owned(),
        solution: vec![
            format!(
                "The other three had {} of |q|² = 1; now they must have 1 − {}² = {}.",
                list(&[rest]),
                crate::widgets::fmt(value),
                list(&[1.0 - value * value])
            ),
            format!(
                "Each is scaled by √({} / {}) = {}.",
                list(&[1.0 - value * value]),
                list(&[rest]),
                list(&[scale])
            ),
            format!(
                "{other} = {} × {} = {}.",
                list(&[unscaled]),
                list(&[scale]),
                list(&[want])
            ),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers()[0];
            if (g - want).abs() <= 0.005 {
                return Verdict::right(format!("{other} = {}: |q| stays 1.", list(&[want])));
            }
            if let Some(v) = mistake_made(&[g], &mistakes, same_part, "these values") {
                return v;
            }
            Verdict::wrong(format!(
                "{} is {} off. The other three are each multiplied by one factor, so that \
                 |q|² stays 1.",
                list(&[g]),
                list(&[(g - want).abs()])
            ))
        }),
        ghost: None,
        summary: format!(
            "q={} moved={i} value={} asked={asked}",
            plain(&q0),
            crate::widgets::fmt(value).replace('−', "-")
        ),
    }
}

/// The Euler sliders' order (intrinsic Z, Y, X: yaw, pitch, roll), as the lesson has them.
const SLIDERS: [&str; 3] = ["yaw (about z)", "pitch (about y)", "roll (about x)"];

fn one_slider(rng: &mut Rng) -> Exercise {
    // A turn about one coordinate axis (one slider reaches it), or about two (none does).
    let single = rng.below(4) != 0;
    // The pitch slider (the middle angle) goes from −90° to 90°, as on the page; yaw and roll
    // go round.
    let angle = |rng: &mut Rng, k: usize| {
        match (rng.nice(), k == 1) {
            (true, false) => rng.pick(&[30i64, 45, 60, 90, -30, -60, 120]),
            (true, true) => rng.pick(&[30i64, 45, 60, 90, -30, -60]),
            (false, false) => rng.nonzero(-17, 17) * 10,
            (false, true) => rng.nonzero(-9, 9) * 10,
        }
    } as f64;
    let mut deg = [0.0; 3];
    let which = rng.below(3);
    deg[which] = angle(rng, which);
    if !single {
        let second = (which + 1 + rng.below(2)) % 3;
        deg[second] = angle(rng, second);
    }
    let target = Euler::new(EulerOrder::ZYX, Frame::Intrinsic, deg.map(f64::to_radians)).to_quat();
    let right = if single { which } else { 3 };
    let mut options: Vec<String> = SLIDERS
        .iter()
        .map(|s| format!("the {s} slider alone"))
        .collect();
    options.push("no single slider: it takes two".to_owned());
    let (axis, turned) = target.to_axis_angle();
    Exercise {
        question:
            "Starting from no turn, with the Euler sliders (yaw about z, then pitch about y, then \
                   roll about x), can one slider alone reach this target?"
                .to_owned(),
        given: vec![Given::Math(format!(
            "target: a turn by {}° about ({})",
            list(&[turned.to_degrees()]),
            list(&axis.to_array())
        ))],
        inputs: vec![Input::Choice {
            label: "it is",
            options,
        }],
        tolerance: "exactly one is right".to_owned(),
        hint:
            "One slider turns about one coordinate axis only: is the target's axis one of x, y, z?"
                .to_owned(),
        solution: vec![if single {
            format!(
                "The axis is a coordinate axis, so the {} slider alone reaches it, at {}°.",
                SLIDERS[which],
                crate::widgets::fmt(deg[which])
            )
        } else {
            "The axis is not a coordinate axis: no one slider turns about it; it takes two (or an \
             axis-and-angle handle, in one move)."
                .to_owned()
        }],
        check: Box::new(move |a: &[Answer]| {
            let Some(pick) = a[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            if pick == right {
                return Verdict::right(if single {
                    format!(
                        "The {} slider, at {}°.",
                        SLIDERS[which],
                        crate::widgets::fmt(deg[which])
                    )
                } else {
                    "No single slider: the axis is no coordinate axis.".to_owned()
                });
            }
            Verdict::wrong(format!(
                "Look at the axis, ({}): a slider turns about x, y or z only.",
                list(&axis.to_array())
            ))
        }),
        ghost: None,
        summary: format!("angles={},{},{}", deg[0], deg[1], deg[2]),
    }
}
