//! Practice for §3.7, interpolating rotations: the angle of slerp's midpoint, which method has
//! which property, and whether slerp must negate q_b to take the short way.

use crate::lessons::rotating_vectors::exercises as rotating_vectors;
use crate::practice::*;
use rotmath::{slerp, Arc, Quat, Vec3};

pub const KINDS: &[Kind] = &[
    Kind {
        name: "the midpoint",
        generate: midpoint,
    },
    Kind {
        name: "which method",
        generate: which_method,
    },
    Kind {
        name: "short or long",
        generate: short_or_long,
    },
];

/// ±x, ±y, ±z and the diagonal (1, 1, 1): the first seven of the q p q* exercises' axes.
const AXES: &[[f64; 3]] = rotating_vectors::AXES.split_at(7).0;

// ---------------------------------------------------------------------------------------------
// 1. The midpoint

fn midpoint(rng: &mut Rng) -> Exercise {
    let axis = rng.pick(AXES);
    // Not 180°: there q_a·q_b = 0 and the arcs to q_b and −q_b are equally short.
    let theta = rng.pick(&[60i64, 90, 120, 150]) as f64;
    let len = Vec3::from_array(axis).length();
    let u = Vec3::from_array(axis.map(|x| x / len));
    let about = move |deg: f64| Quat::from_unit_axis_angle(u, deg.to_radians());
    let qb = about(theta);
    let mid = slerp(Quat::IDENTITY, qb, 0.5, Arc::Shortest);
    let want = theta / 2.0;
    let tol = 0.5;
    Exercise {
        question: "q_a = 1 (no turn) and q_b below, a turn about one axis. slerp(q_a, q_b, t) at \
                   t = 1/2 is a turn about the same axis: by what angle, in degrees?"
            .to_owned(),
        given: vec![Given::Math(format!("q_b = {}", quat_text(qb.to_array())))],
        inputs: vec![Input::Numbers {
            label: "angle in degrees",
            count: 1,
        }],
        tolerance: "within 0.5°".to_owned(),
        hint: "First read q_b's turn: q_b = cos(θ/2) + û sin(θ/2). slerp turns at constant speed \
               from q_a to q_b."
            .to_owned(),
        solution: vec![
            format!(
                "q_b = cos(θ/2) + û sin(θ/2) with cos(θ/2) = {}: θ/2 = {want}°, so q_b turns by \
                 θ = {theta}° about û = ({}).",
                exact(qb.w),
                exact_list(&u.to_array())
            ),
            format!(
                "slerp moves at constant angular speed along the great circle from q_a to q_b: at \
                 t = 1/2 it is half-way, a turn by θ/2 = {want}° about the same axis."
            ),
            format!(
                "Its quaternion is cos(θ/4) + û sin(θ/4) = {}.",
                quat_text(mid.to_array())
            ),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers()[0];
            let near = |d: f64| wrap_deg(g - d).abs() <= tol;
            if near(want) {
                return Verdict::right(format!(
                    "Half-way between no turn and {theta}° is {want}° about the same axis."
                ));
            }
            if near(theta) {
                return Verdict::wrong(format!(
                    "That is q_b's whole turn θ = {theta}°: at t = 1/2 slerp is half-way there."
                ));
            }
            if near(theta / 4.0) {
                return Verdict::wrong(format!(
                    "That is θ/4: you halved twice. acos(w) = {want}° is already half of q_b's \
                     turn θ = 2 acos(w) = {theta}°, and half-way is θ/2 = {want}°."
                ));
            }
            if near(-want) {
                return Verdict::wrong(
                    "The right size, but the other way round: slerp turns towards q_b.",
                );
            }
            if wrap_deg(g.to_degrees() - want).abs() <= tol {
                return Verdict::wrong(format!(
                    "{} rad is {want}°: the answer is in degrees.",
                    list(&[g])
                ));
            }
            Verdict::wrong(format!(
                "A turn by {}° is {:.1}° away from slerp's midpoint.",
                crate::widgets::fmt(g),
                about(g).angle_to(mid).to_degrees()
            ))
        }),
        ghost: Some(Box::new(move |ans: &[Answer]| {
            let yours = ans
                .first()
                .and_then(|a| a.numbers().first())
                .map(|d| about(*d));
            (mid, yours)
        })),
        summary: format!("axis={} angle={theta}", plain(&axis)),
    }
}

// ---------------------------------------------------------------------------------------------
// 2. Which method

/// The four methods, as the lesson names them.
const METHODS: [&str; 4] = ["slerp", "nlerp", "lerp (raw)", "Euler lerp"];

/// What each method does, in the order of [`METHODS`].
const PROPERTIES: [&str; 4] = [
    "slerp follows the great circle between the ends at constant angular speed, and stays of \
     length 1.",
    "nlerp follows the same great circle, normalized, but not at constant speed: it turns \
     fastest in the middle.",
    "lerp (raw), when q_a·q_b ≥ 0, points where nlerp does (as a rotation it stays on the great \
     circle, at nlerp's speed), but its quaternion is shorter than 1 in the middle; with \
     q_a·q_b < 0 it has no sign check and goes the long way.",
    "Euler lerp interpolates the three angles: its path leaves the great circle between the \
     ends, and its speed varies.",
];

fn which_method(rng: &mut Rng) -> Exercise {
    let ask = rng.below(4);
    let (question, want) = match ask {
        0 => (
            "Which method turns at constant angular speed from one end to the other?",
            0,
        ),
        1 => (
            "Which method's rotations leave the great circle between the two ends (the shortest \
             path of rotations), even after normalising?",
            3,
        ),
        2 => (
            "Which method gives a quaternion shorter than 1 in the middle?",
            2,
        ),
        _ => (
            "Which method stays on the great circle and gives unit quaternions, but turns \
             fastest in the middle?",
            1,
        ),
    };
    Exercise {
        question: format!(
            "Interpolating from orientation A to B with slerp, nlerp, lerp (raw) or Euler lerp \
             (as in the lesson's figure): {question}"
        ),
        given: vec![],
        inputs: vec![Input::Choice {
            label: "method",
            options: METHODS.iter().map(|s| (*s).to_owned()).collect(),
        }],
        tolerance: "exactly one is right".to_owned(),
        hint: "nlerp is lerp normalized (after flipping q_b if q_a·q_b < 0): only slerp spaces \
               the rotations evenly; Euler lerp works on angles, not on the quaternion sphere."
            .to_owned(),
        solution: PROPERTIES.iter().map(|s| (*s).to_owned()).collect(),
        check: Box::new(move |ans: &[Answer]| {
            let Some(pick) = ans[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            match PROPERTIES.get(pick) {
                Some(p) if pick == want => Verdict::right(*p),
                Some(p) => Verdict::wrong(format!("Not {}: {p}", METHODS[pick])),
                None => Verdict::wrong("Pick one of the four."),
            }
        }),
        ghost: None,
        summary: format!("ask={ask}"),
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Short or long

fn short_or_long(rng: &mut Rng) -> Exercise {
    let ask = rng.below(2);
    // Neither q_a·q_b = 0 nor q_b a multiple of q_a: the sign is clear and the arc defined.
    let (qa, qb) = loop {
        let (qa, qb) = (small_quat(rng, 1), small_quat(rng, 1));
        let (a, b) = (Quat::from_array(qa), Quat::from_array(qb));
        let d = a.dot(b);
        if d != 0.0 && d * d < a.norm_squared() * b.norm_squared() {
            break (qa, qb);
        }
    };
    let (a, b) = (Quat::from_array(qa), Quat::from_array(qb));
    let dot = a.dot(b);
    let negative = dot < 0.0;
    let cos = dot / (a.norm() * b.norm());
    let turn = 2.0 * cos.acos().to_degrees();
    let sum = qa
        .iter()
        .zip(&qb)
        .map(|(x, y)| format!("{}·{}", paren(*x), paren(*y)))
        .collect::<Vec<_>>()
        .join(" + ");
    let sign = if negative { "negative" } else { "positive" };
    let dot_text = exact(dot);
    let why = if negative {
        format!(
            "q_a·q_b = {dot_text} < 0: the direct arc from q_a to q_b is a turn of {:.1}° (more \
             than 180°); −q_b is the same rotation and is the short way, {:.1}°.",
            turn,
            360.0 - turn
        )
    } else {
        format!(
            "q_a·q_b = {dot_text} > 0: the direct arc from q_a to q_b is already the short way, \
             a turn of {turn:.1}°."
        )
    };
    let (question, options, want) =
        if ask == 0 {
            (
                "slerp with the sign check, between q_a and q_b below (normalised first): does it \
             negate q_b before interpolating?",
                [
                    "yes: q_a·q_b < 0",
                    "no: q_a·q_b > 0",
                    "no: −q_b is another rotation",
                ],
                usize::from(!negative),
            )
        } else {
            (
            "The essay's slerp formula, with no sign check, between q_a and q_b below (normalised \
             first): which way round does it turn?",
            ["the short way (≤ 180°)", "the long way (> 180°)", "it divides by zero"],
            usize::from(negative),
        )
        };
    let solution = vec![
        format!("q_a·q_b = {sum} = {dot_text}."),
        "Normalising divides it by |q_a||q_b| > 0, so its sign stays.".to_owned(),
        why.clone(),
        if ask == 0 {
            format!(
                "So slerp {} q_b first.",
                if negative {
                    "negates"
                } else {
                    "does not negate"
                }
            )
        } else {
            format!(
                "So the formula without the sign check goes {}.",
                if negative {
                    "the long way round"
                } else {
                    "the short way"
                }
            )
        },
    ];
    Exercise {
        question: question.to_owned(),
        given: vec![
            Given::Math(format!("q_a = {}", quat_text(qa))),
            Given::Math(format!("q_b = {}", quat_text(qb))),
        ],
        inputs: vec![Input::Choice {
            label: "answer",
            options: options.iter().map(|s| (*s).to_owned()).collect(),
        }],
        tolerance: "exactly one is right".to_owned(),
        hint: "Look at the sign of the 4D dot product q_a·q_b: q and −q are the same rotation, \
               and the short way is between the two on the same side."
            .to_owned(),
        solution,
        check: Box::new(move |ans: &[Answer]| {
            let Some(pick) = ans[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            if pick == want {
                return Verdict::right(why.clone());
            }
            match (ask, pick) {
                (0, 2) => Verdict::wrong(
                    "−q_b is the same rotation as q_b: unit quaternions cover the rotations \
                     twice. Negating it changes the path, not where it ends.",
                ),
                (1, 2) => Verdict::wrong(format!(
                    "The formula divides by sin φ, zero only when q_a = ±q_b; here cos φ = \
                     q_a·q_b/(|q_a||q_b|) = {}, so φ = {}°.",
                    list(&[cos]),
                    list(&[cos.acos().to_degrees()])
                )),
                _ => Verdict::wrong(format!("Look at the sign: it is {sign}. {why}")),
            }
        }),
        ghost: None,
        summary: format!("ask={ask} qa={} qb={}", plain(&qa), plain(&qb)),
    }
}

/// A component in a product: `(−2)` for a negative one.
fn paren(v: f64) -> String {
    if v < 0.0 {
        format!("({})", exact(v))
    } else {
        exact(v)
    }
}
