//! Practice for §3.7, interpolating rotations: the angle of slerp's midpoint, which method has
//! which property, and whether slerp must negate q_b to take the short way.

use super::{interpolate, Interpolation, Slerp};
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
// 1. The midpoint, and slerp at other t

/// Degrees as the lessons print them: `35°`, `10.5°`.
fn deg(d: f64) -> String {
    format!("{}°", crate::widgets::fmt(d))
}

fn midpoint(rng: &mut Rng) -> Exercise {
    let axis = rng.pick(AXES);
    // Not 180°: there q_a·q_b = 0 and the arcs to q_b and −q_b are equally short. Later
    // exercises: any multiple of 10° from 20° to 170°, and t in tenths as well as 1/2.
    let (theta, t) = if rng.nice() {
        (rng.pick(&[60i64, 90, 120, 150]) as f64, 0.5)
    } else {
        (rng.int(2, 17) as f64 * 10.0, rng.int(1, 9) as f64 / 10.0)
    };
    let t_text = if t == 0.5 {
        "1/2".to_owned()
    } else {
        crate::widgets::fmt(t)
    };
    let len = Vec3::from_array(axis).length();
    let u = Vec3::from_array(axis.map(|x| x / len));
    let about = move |deg: f64| Quat::from_unit_axis_angle(u, deg.to_radians());
    let qb = about(theta);
    let mid = slerp(Quat::IDENTITY, qb, t, Arc::Shortest);
    let want = t * theta;
    let tol = 0.5;
    // What each slip gives, by hand; where two give the same angle, both are named.
    let slip = |name, answer: f64, message: String| Mistake {
        name,
        answer: vec![answer],
        message,
    };
    let mistakes = [
        slip(
            "q_b's whole turn",
            theta,
            format!(
                "That is q_b's whole turn θ = {theta}°: at t = {t_text} slerp has gone t of the \
                 way."
            ),
        ),
        slip(
            "the half angle",
            want / 2.0,
            format!(
                "That is t·θ/2: acos(w) = {} is already half of q_b's turn, so θ = 2 acos(w) = \
                 {theta}°.",
                deg(theta / 2.0)
            ),
        ),
        slip(
            "what is left to turn",
            (1.0 - t) * theta,
            "That is (1 − t)·θ, what is left to turn: slerp at t = 0 is q_a, at t = 1 q_b."
                .to_owned(),
        ),
        slip(
            "the other way round",
            -want,
            "The right size, but the other way round: slerp turns towards q_b.".to_owned(),
        ),
    ];
    Exercise {
        question: format!(
            "q_a = 1 (no turn) and q_b below, a turn about one axis. slerp(q_a, q_b, t) at \
             t = {t_text} is a turn about the same axis: by what angle, in degrees?"
        ),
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
                "q_b = cos(θ/2) + û sin(θ/2) with cos(θ/2) = {}: θ/2 = {}, so q_b turns by \
                 θ = {theta}° about û = ({}).",
                exact(qb.w),
                deg(theta / 2.0),
                exact_list(&u.to_array())
            ),
            format!(
                "slerp moves at constant angular speed along the great circle from q_a to q_b: at \
                 t = {t_text} it has gone that fraction of the way, a turn by t·θ = {} about the \
                 same axis.",
                deg(want)
            ),
            format!(
                "Its quaternion is cos(tθ/2) + û sin(tθ/2) = {}.",
                quat_text(mid.to_array())
            ),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers()[0];
            let near = |d: f64| wrap_deg(g - d).abs() <= tol;
            if near(want) {
                return Verdict::right(format!(
                    "At t = {t_text} of the way from no turn to {theta}°: {} about the same axis.",
                    deg(want)
                ));
            }
            let same = |a: &[f64], b: &[f64]| wrap_deg(a[0] - b[0]).abs() <= tol;
            if let Some(v) = mistake_made(&[g], &mistakes, same, &format!("θ = {theta}°")) {
                return v;
            }
            // Radians are checked as degrees: 0.5 in radians would be 29°.
            if wrap_deg(g.to_degrees() - want).abs() <= tol {
                return Verdict::wrong(format!(
                    "{} rad is {}: the answer is in degrees.",
                    list(&[g]),
                    deg(want)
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
        summary: if t == 0.5 {
            format!("axis={} angle={theta}", plain(&axis))
        } else {
            format!("axis={} angle={theta} t={t}", plain(&axis))
        },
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
    if !rng.nice() {
        return which_method_gave(rng);
    }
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

/// The methods in the order of [`METHODS`], as the lesson computes them.
const METHOD_OF: [Interpolation; 4] = [
    Interpolation::Slerp,
    Interpolation::Nlerp,
    Interpolation::Lerp,
    Interpolation::EulerLerp,
];

/// Whether `a` and `b` are the same quaternion up to sign, entry by entry within `tol`.
fn same_up_to_sign(a: Quat<f64>, b: Quat<f64>, tol: f64) -> bool {
    let (a, b) = (a.to_array(), b.to_array());
    let within = |s: f64| a.iter().zip(&b).all(|(x, y)| (x - s * y).abs() <= tol);
    within(1.0) || within(-1.0)
}

/// Later exercises: from no turn to a yaw, pitch and roll, one method's quaternion at t is
/// shown; which method made it? Its length, its angle and its axis tell.
fn which_method_gave(rng: &mut Rng) -> Exercise {
    // Ends where the four methods give four different quaternions at t (to three places).
    let (ends, t, method, at) = loop {
        let to = [(); 3].map(|()| rng.int(-12, 12) as f64 * 10.0);
        let t = rng.pick(&[0.2, 0.25, 0.3, 0.4, 0.6, 0.7, 0.75, 0.8]);
        let ends = Slerp {
            from: [0.0; 3],
            to,
            ..Slerp::default()
        };
        let at = METHOD_OF.map(|m| interpolate(&ends, m, t));
        let distinct = (0..4).all(|i| (0..i).all(|j| !same_up_to_sign(at[i], at[j], 0.01)));
        if distinct {
            break (ends, t, rng.below(3), at);
        }
    };
    // Shown to three places, as typed; slerp, nlerp or lerp (Euler lerp is the one left over).
    let shown = Quat::from_array(at[method].to_array().map(|x| (x * 1000.0).round() / 1000.0));
    let qb = super::quat(ends.to);
    let [yaw, pitch, roll] = ends.to;
    let describe = move |i: usize| {
        let q = at[i];
        let unit = q.normalize().unwrap_or(Quat::IDENTITY);
        format!(
            "{} gives {} (length {}, a turn by {}°)",
            METHODS[i],
            quat_text(q.to_array().map(|x| (x * 1000.0).round() / 1000.0)),
            list(&[q.norm()]),
            list(&[unit.canonical().to_axis_angle().1.to_degrees()])
        )
    };
    let theta = qb.canonical().to_axis_angle().1.to_degrees();
    let solution = vec![
        format!(
            "q_b turns by θ = {}°; slerp at t = {t} turns by t·θ = {}° about q_b's axis.",
            list(&[theta]),
            list(&[t * theta])
        ),
        format!("{}; {}.", describe(0), describe(1)),
        format!("{}; {}.", describe(2), describe(3)),
        format!("So the quaternion shown is {}'s.", METHODS[method]),
    ];
    Exercise {
        question: format!(
            "From q_a = 1 (no turn) to q_b = {} (yaw {yaw}°, pitch {pitch}°, roll {roll}°, as in \
             the lesson), one of the four methods gives this quaternion at t = {t}. Which one?",
            quat_text(qb.to_array().map(|x| (x * 1000.0).round() / 1000.0))
        ),
        given: vec![Given::Math(format!(
            "q(t) = {}",
            quat_text(shown.to_array())
        ))],
        inputs: vec![Input::Choice {
            label: "method",
            options: METHODS.iter().map(|s| (*s).to_owned()).collect(),
        }],
        tolerance: "exactly one is right".to_owned(),
        hint: "Its length first (only lerp (raw) gives less than 1 in between); then its angle, \
               2 acos(w/|q|): slerp's is t times q_b's; then its axis: nlerp's is q_b's, Euler \
               lerp's is not."
            .to_owned(),
        solution,
        check: Box::new(move |ans: &[Answer]| {
            let Some(pick) = ans[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            let Some(name) = METHODS.get(pick) else {
                return Verdict::wrong("Pick one of the four.");
            };
            let length = list(&[shown.norm()]);
            if pick == method {
                return Verdict::right(format!("{name}: {}.", describe(pick)));
            }
            Verdict::wrong(format!(
                "Not {name}: {}, and the one shown has length {length}.",
                describe(pick)
            ))
        }),
        ghost: None,
        summary: format!(
            "to={},{},{} t={t} method={}",
            yaw,
            pitch,
            roll,
            METHODS[method].replace(' ', "-")
        ),
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Short or long

fn short_or_long(rng: &mut Rng) -> Exercise {
    let ask = rng.below(2);
    // Mostly neither q_a·q_b = 0 nor q_b a multiple of q_a: the sign is clear and the arc
    // defined. A quarter of the later exercises are the edge the question is about: q_b at
    // right angles to q_a (q_a times a unit: Re(q̄_a q_a i) = 0) for the sign check, q_b a
    // multiple of q_a (sin φ = 0) for the formula.
    let edge = !rng.nice() && rng.below(4) == 0;
    let (qa, qb) = if edge {
        let qa = small_quat(rng, 1);
        let a = Quat::from_array(qa);
        let qb = if ask == 0 {
            a.mul_quat([Quat::I, Quat::J, Quat::K][rng.below(3)])
                .to_array()
        } else {
            a.scale(rng.pick(&[-2.0, -1.0, 2.0])).to_array()
        };
        (qa, qb)
    } else {
        loop {
            let (qa, qb) = (small_quat(rng, 1), small_quat(rng, 1));
            let (a, b) = (Quat::from_array(qa), Quat::from_array(qb));
            let d = a.dot(b);
            if d != 0.0 && d * d < a.norm_squared() * b.norm_squared() {
                break (qa, qb);
            }
        }
    };
    let (a, b) = (Quat::from_array(qa), Quat::from_array(qb));
    let dot = a.dot(b);
    let negative = dot < 0.0;
    let cos = (dot / (a.norm() * b.norm())).clamp(-1.0, 1.0);
    let parallel = cos.abs() > 1.0 - 1e-12;
    let turn = 2.0 * cos.acos().to_degrees();
    let sum = qa
        .iter()
        .zip(&qb)
        .map(|(x, y)| format!("{}·{}", factor(exact(*x)), factor(exact(*y))))
        .collect::<Vec<_>>()
        .join(" + ");
    let sign = if negative { "negative" } else { "positive" };
    let dot_text = exact(dot);
    let why = if dot == 0.0 {
        "q_a·q_b = 0: q_b is 90° from q_a on the sphere, and so is −q_b. Both arcs are a turn \
         of 180°, so the sign check has nothing to choose: negating or not, the turn is as long."
            .to_owned()
    } else if parallel {
        format!(
            "q_a·q_b = {dot_text} = ±|q_a||q_b|: q_b is a multiple of q_a, the same rotation. \
             The angle φ between them on the sphere is {}°, sin φ = 0, and the formula \
             sin((1 − t)φ)/sin φ divides by zero: NaN.",
            if negative { 180 } else { 0 }
        )
    } else if negative {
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
                    "either: q_a·q_b = 0, both ways are as long",
                ],
                if dot == 0.0 {
                    2
                } else {
                    usize::from(!negative)
                },
            )
        } else {
            (
            "The essay's slerp formula, with no sign check, between q_a and q_b below (normalised \
             first): which way round does it turn?",
            ["the short way (≤ 180°)", "the long way (> 180°)", "it divides by zero"],
            if parallel { 2 } else { usize::from(negative) },
        )
        };
    let solution = vec![
        format!("q_a·q_b = {sum} = {dot_text}."),
        "Normalising divides it by |q_a||q_b| > 0, so its sign stays.".to_owned(),
        why.clone(),
        if dot == 0.0 || parallel {
            "So the last answer is the right one.".to_owned()
        } else if ask == 0 {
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
                (0, 2) => Verdict::wrong(format!(
                    "q_a·q_b = {dot_text}, not 0: one of q_b and −q_b is nearer. {why}"
                )),
                _ if dot == 0.0 => Verdict::wrong(format!(
                    "Look at q_a·q_b again: it is 0, neither sign. {why}"
                )),
                _ if parallel => Verdict::wrong(format!(
                    "Look at q_a and q_b: one is a multiple of the other. {why}"
                )),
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
