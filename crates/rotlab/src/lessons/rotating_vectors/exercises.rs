//! Practice for §3.4, rotating a vector with q p q*: build the quaternion of a turn, predict
//! where q p q* sends a vector, and read the axis and angle back out of a quaternion.

use crate::practice::*;
use rotmath::{Quat, Vec3};

pub const KINDS: &[Kind] = &[
    Kind {
        name: "build q",
        generate: build_q,
    },
    Kind {
        name: "predict q p q*",
        generate: predict,
    },
    Kind {
        name: "axis and angle of q",
        generate: axis_angle,
    },
];

/// Axes whose quaternions are worked by hand: ±x, ±y, ±z and four diagonals (length √3).
pub(crate) const AXES: [[f64; 3]; 10] = [
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, 1.0],
    [-1.0, 1.0, 1.0],
    [1.0, 1.0, -1.0],
];

/// The note for an answer that is −q.
pub(crate) const DOUBLE_COVER: &str =
    "−q is the same rotation: unit quaternions cover the rotations twice.";

fn length(a: [f64; 3]) -> f64 {
    Vec3::from_array(a).length()
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = length(a);
    a.map(|x| x / l)
}

/// `cos(θ/2) + û sin(θ/2)` for a unit axis and θ in degrees.
fn quat_of(u: [f64; 3], deg: f64) -> Quat<f64> {
    Quat::from_unit_axis_angle(Vec3::from_array(u), deg.to_radians())
}

/// `g` is `want` or `−want`, entry by entry: `Some(false)` for `want`, `Some(true)` for `−want`.
fn plus_or_minus(g: &[f64], want: &[f64], tol: f64) -> Option<bool> {
    if close(g, want, tol) {
        Some(false)
    } else if g.len() == want.len() && g.iter().zip(want).all(|(a, b)| (a + b).abs() <= tol) {
        Some(true)
    } else {
        None
    }
}

fn axis_text(a: [f64; 3]) -> String {
    format!("({})", exact_list(&a))
}

// ---------------------------------------------------------------------------------------------
// 1. Build q

fn build_q(rng: &mut Rng) -> Exercise {
    let mut axis = rng.pick(&AXES);
    // Sometimes a coordinate axis of length 2, so that it too must be normalised.
    if length(axis) == 1.0 && rng.below(3) == 0 {
        axis = axis.map(|x| 2.0 * x);
    }
    // Later: any multiple of 10° from 30° up in size (cos and sin of half of it to 3 places).
    let theta = if rng.nice() {
        rng.pick(&[60i64, 90, 120, 180, -90, -120])
    } else {
        rng.pick(&[-1, 1]) * rng.int(3, 18) * 10
    } as f64;
    let u = unit(axis);
    let len = length(axis);
    let want = quat_of(u, theta).to_array();
    let full = quat_of(u, 2.0 * theta).to_array();
    let conjugate = quat_of(u, -theta).to_array();
    let half = (theta / 2.0).to_radians();
    let raw = [
        half.cos(),
        axis[0] * half.sin(),
        axis[1] * half.sin(),
        axis[2] * half.sin(),
    ];
    let radians = Quat::from_unit_axis_angle(Vec3::from_array(u), theta).to_array();
    let swapped = [
        half.sin(),
        u[0] * half.cos(),
        u[1] * half.cos(),
        u[2] * half.cos(),
    ];
    let tol = 0.005;
    let unit_line = if (len - 1.0).abs() < 1e-12 {
        format!(
            "The axis {} is already a unit vector: û = {}.",
            axis_text(axis),
            axis_text(u)
        )
    } else {
        format!(
            "Normalise the axis: |a| = {}, û = a/|a| = {}.",
            exact(len),
            axis_text(u)
        )
    };
    Exercise {
        question: format!(
            "Build the unit quaternion q of a turn by θ = {theta}° about the axis a = {} (any \
             length: normalise it). Type q's w, x, y, z.",
            axis_text(axis)
        ),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "q as w, x, y, z",
            count: 4,
        }],
        tolerance: "within 0.005 per entry; q or −q".to_owned(),
        hint: "q = cos(θ/2) + û sin(θ/2): half the angle, and a unit axis û.".to_owned(),
        solution: vec![
            unit_line,
            format!(
                "θ/2 = {}°: cos(θ/2) = {}, sin(θ/2) = {}.",
                theta / 2.0,
                exact(half.cos()),
                exact(half.sin())
            ),
            format!(
                "q = cos(θ/2) + û sin(θ/2) = {} = [{}]. {DOUBLE_COVER}",
                quat_text(want),
                exact_list(&want)
            ),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            match plus_or_minus(g, &want, tol) {
                Some(false) => {
                    return Verdict::right(format!(
                        "q = {} turns by {theta}° about û = {}.",
                        quat_text(want),
                        axis_text(u)
                    ))
                }
                Some(true) => {
                    return Verdict::right(format!(
                        "That is −q, where q = {}. {DOUBLE_COVER}",
                        quat_text(want)
                    ))
                }
                None => {}
            }
            // The mistakes whose q this is (±: q and −q are one rotation). At ±120° the full
            // angle and a dropped sign give the same q, and both are named.
            let mistakes = [
                Mistake {
                    name: "the full angle θ",
                    answer: full.to_vec(),
                    message: format!(
                        "You used the full angle θ: your q turns by 2θ = {}°. q = cos(θ/2) + \
                         û sin(θ/2) takes the half angle.",
                        2.0 * theta
                    ),
                },
                Mistake {
                    name: "a sign dropped",
                    answer: conjugate.to_vec(),
                    message: format!(
                        "Your q turns by −θ = {}°: the sign of û sin(θ/2) is flipped (that is q*, \
                         the turn back). q = cos(θ/2) + û sin(θ/2).",
                        -theta
                    ),
                },
            ];
            let same = |a: &[f64], b: &[f64]| plus_or_minus(a, b, tol).is_some();
            if let Some(v) = mistake_made(g, &mistakes, same, &format!("θ = {theta}°")) {
                return v;
            }
            if (len - 1.0).abs() > 1e-9 && plus_or_minus(g, &raw, tol).is_some() {
                return Verdict::wrong(format!(
                    "Your q is not a unit quaternion: normalise the axis first (|a| = {}, so \
                     û = a/|a| = {}).",
                    exact(len),
                    axis_text(u)
                ));
            }
            if plus_or_minus(g, &radians, tol).is_some() {
                return Verdict::wrong(format!(
                    "You took θ = {theta} as radians: turn degrees into radians first \
                     (θ/2 = {}° = {} rad).",
                    theta / 2.0,
                    list(&[half])
                ));
            }
            if plus_or_minus(g, &swapped, tol).is_some() {
                return Verdict::wrong(
                    "cos and sin are swapped: the real part is cos(θ/2), the i, j, k parts \
                     û sin(θ/2).",
                );
            }
            let yours = Quat::new(g[0], g[1], g[2], g[3]);
            let n = yours.norm();
            if (n - 1.0).abs() > 0.01 {
                return Verdict::wrong(format!(
                    "Your q is not a unit quaternion (|q| = {}), so it is not a rotation \
                     quaternion; wrong {}.",
                    list(&[n]),
                    wrong_entries(g, &want, tol)
                ));
            }
            let off = yours.angle_to(Quat::from_array(want)).to_degrees();
            Verdict::wrong(format!(
                "Your q is a rotation {:.1}° away from this one (wrong {}).",
                off,
                wrong_entries(g, &want, tol)
            ))
        }),
        ghost: Some(Box::new(move |ans: &[Answer]| {
            let yours = ans.first().and_then(|a| {
                let g = a.numbers();
                (g.len() == 4)
                    .then(|| Quat::new(g[0], g[1], g[2], g[3]).normalize().ok())
                    .flatten()
            });
            (Quat::from_array(want), yours)
        })),
        summary: format!("axis={} angle={theta}", plain(&axis)),
    }
}

// ---------------------------------------------------------------------------------------------
// 2. Predict q p q*

fn predict(rng: &mut Rng) -> Exercise {
    let axis = rng.pick(&AXES);
    let diagonal = axis.iter().all(|x| *x != 0.0);
    let theta = if diagonal {
        // Positive angles: the axes already come in both directions (±x, ±y, ±z), and
        // w = cos(θ/2) then gives θ/2 without a sign to choose.
        rng.pick(&[120i64, 180])
    } else {
        rng.pick(&[90i64, 180, 60, 120])
    } as f64;
    let u = unit(axis);
    // v is not along the axis, so the turn moves it.
    let v = loop {
        let v = [(); 3].map(|()| rng.int(-2, 2) as f64);
        if Vec3::from_array(v)
            .cross(Vec3::from_array(axis))
            .length_squared()
            > 0.0
        {
            break v;
        }
    };
    let q = quat_of(u, theta);
    let vv = Vec3::from_array(v);
    let want = q.mul_vec3(vv).to_array();
    let back = q.conjugate().mul_vec3(vv).to_array();
    let double = quat_of(u, 2.0 * theta).mul_vec3(vv).to_array();
    let half = quat_of(u, theta / 2.0).mul_vec3(vv).to_array();
    let literal = q.rotate_literal(vv);
    let qp_only = literal.qp.vector().to_array();
    let tol = 0.005;
    Exercise {
        question: format!(
            "q below is a rotation quaternion. With p = 0 + v for v = ({}), what is the vector \
             part of q p q*: where does the turn send v?",
            exact_list(&v)
        ),
        given: vec![Given::Math(format!("q = {}", quat_text(q.to_array())))],
        inputs: vec![Input::Numbers {
            label: "q p q* as x, y, z",
            count: 3,
        }],
        tolerance: "within 0.005 per entry".to_owned(),
        hint: "Read the turn from q = cos(θ/2) + û sin(θ/2), then turn v by θ about û; or \
               multiply out q p, then (q p) q*."
            .to_owned(),
        solution: vec![
            format!(
                "w = cos(θ/2) = {}, so θ/2 = {}° and q turns by θ = {theta}° about û = {}.",
                exact(q.w),
                theta / 2.0,
                axis_text(u)
            ),
            format!("p = {}.", quat_text(literal.p.to_array())),
            format!("q p = {}.", quat_text(literal.qp.to_array())),
            format!(
                "(q p) q* = {}: a pure quaternion again, so v turns to ({}).",
                quat_text(literal.qpq_conj.to_array()),
                exact_list(&want)
            ),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            if close(g, &want, tol) {
                return Verdict::right(format!(
                    "q p q* = ({}): v turned by {theta}° about û.",
                    exact_list(&want)
                ));
            }
            // Each mistake's answer; where two coincide (at 120° the doubled angle is the turn
            // back, at 180° it is no turn at all) the verdict names both.
            let mistakes = [
                Mistake {
                    name: "v left as it was",
                    answer: v.to_vec(),
                    message: "That is v itself, unturned: q p q* moves v unless v lies along the \
                              axis."
                        .to_owned(),
                },
                Mistake {
                    name: "q* p q",
                    answer: back.to_vec(),
                    message: "That is q* p q: v turned by −θ. The sandwich is q p q*, with q on \
                              the left."
                        .to_owned(),
                },
                Mistake {
                    name: "the half angle",
                    answer: half.to_vec(),
                    message: format!(
                        "You turned v by θ/2 = {}°: q = cos(θ/2) + û sin(θ/2) holds half the \
                         angle, and q p q* turns by the whole θ = {theta}°.",
                        theta / 2.0
                    ),
                },
                Mistake {
                    name: "the doubled angle",
                    answer: double.to_vec(),
                    message: format!(
                        "You turned v by 2θ = {}°, as a q built with the full angle would: this \
                         q holds θ/2, so q p q* turns by θ = {theta}°.",
                        2.0 * theta
                    ),
                },
                Mistake {
                    name: "q p alone",
                    answer: qp_only.to_vec(),
                    message: "That is the vector part of q p alone: finish the sandwich, (q p) q*."
                        .to_owned(),
                },
            ];
            let same = |a: &[f64], b: &[f64]| close(a, b, tol);
            if let Some(v) = mistake_made(g, &mistakes, same, &format!("θ = {theta}°")) {
                return v;
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, tol)))
        }),
        ghost: None,
        summary: format!("axis={} angle={theta} v={}", plain(&axis), plain(&v)),
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Axis and angle of q

fn axis_angle(rng: &mut Rng) -> Exercise {
    let axis = rng.pick(&AXES);
    // Later: any multiple of 10° from 60° to 300°. Below 60° the vector part, shown to three
    // places, is too short to give û within 0.01.
    let theta = if rng.nice() {
        rng.pick(&[60i64, 90, 120, 180, 240, 270])
    } else {
        rng.int(6, 30) * 10
    } as f64;
    let u = unit(axis);
    let q = quat_of(u, theta);
    let target = q;
    let half = (theta / 2.0).to_radians();
    let vector = q.vector().to_array();
    let tol_deg = 0.5;
    Exercise {
        question: "This unit quaternion is a rotation. About which unit axis û, and by what angle \
                   θ (in degrees, anticlockwise seen from the tip of û, looking back at the origin)?"
            .to_owned(),
        given: vec![Given::Math(format!("q = {}", quat_text(q.to_array())))],
        inputs: vec![
            Input::Numbers {
                label: "unit axis û",
                count: 3,
            },
            Input::Numbers {
                label: "θ in degrees",
                count: 1,
            },
        ],
        tolerance: "the same rotation within 0.5°, û a unit vector within 0.01; (−û, −θ), \
                    (−û, 360° − θ) or a whole turn added count too"
            .to_owned(),
        hint: "q = cos(θ/2) + û sin(θ/2): the real part gives θ/2, and the i, j, k parts divided \
               by sin(θ/2) give û."
            .to_owned(),
        solution: vec![
            format!(
                "w = cos(θ/2) = {}, so θ/2 = {}° and θ = {theta}°.",
                exact(q.w),
                theta / 2.0
            ),
            format!(
                "sin(θ/2) = {}; û = ({})/sin(θ/2) = {}.",
                exact(half.sin()),
                exact_list(&vector),
                axis_text(u)
            ),
            format!(
                "The same rotation: (−û, −{theta}°) or (−û, {}°). {DOUBLE_COVER}",
                360.0 - theta
            ),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let (ga, gt) = (ans[0].numbers(), ans[1].numbers()[0]);
            let ga = [ga[0], ga[1], ga[2]];
            let len = length(ga);
            if len <= 1e-9 {
                return Verdict::wrong("The axis cannot be the zero vector.");
            }
            let gu = unit(ga);
            let same = |axis: [f64; 3], deg: f64| {
                quat_of(axis, deg).angle_to(target).to_degrees() <= tol_deg
            };
            if (len - 1.0).abs() > 0.01 {
                if close(&ga, &vector, 0.005) {
                    return Verdict::wrong(format!(
                        "That is q's vector part, û sin(θ/2): divide by sin(θ/2) = {} to get the \
                         unit axis.",
                        exact(half.sin())
                    ));
                }
                return Verdict::wrong(format!(
                    "û must be a unit vector (yours has length {}): divide it by its length.",
                    list(&[len])
                ));
            }
            if same(gu, gt) {
                let canonical = close(&gu, &u, 0.01) && (gt - theta).abs() <= tol_deg;
                if canonical {
                    return Verdict::right(format!(
                        "q turns by {theta}° about û = {}.",
                        axis_text(u)
                    ));
                }
                return Verdict::right(format!(
                    "The same rotation as (û, θ) = ({}, {theta}°): (−û, −θ) and (−û, 360° − θ) \
                     turn the other way about the reversed axis, and a whole turn changes nothing. \
                     (−q, read the same way, gives (û, θ + 360°).)",
                    axis_text(u)
                ));
            }
            if same(gu, 2.0 * gt) {
                return Verdict::wrong(format!(
                    "That is θ/2 = acos(w) = {}°: q holds half the angle, so θ = 2 acos(w) = \
                     {theta}°.",
                    theta / 2.0
                ));
            }
            if same(gu, gt.to_degrees()) {
                return Verdict::wrong(format!(
                    "That angle is in radians ({} rad = {}°); the answer is in degrees.",
                    list(&[gt]),
                    list(&[gt.to_degrees()])
                ));
            }
            if same(gu.map(|x| -x), gt) {
                return Verdict::wrong(
                    "That turns the other way: reverse the axis or the angle's sign (one, not \
                     both).",
                );
            }
            Verdict::wrong(format!(
                "Your axis and angle give a rotation {:.1}° away from q's.",
                quat_of(gu, gt).angle_to(target).to_degrees()
            ))
        }),
        ghost: Some(Box::new(move |ans: &[Answer]| {
            let yours = match ans {
                [a, t] if a.numbers().len() == 3 && t.numbers().len() == 1 => {
                    let g = a.numbers();
                    let axis = [g[0], g[1], g[2]];
                    (length(axis) > 1e-9).then(|| quat_of(unit(axis), t.numbers()[0]))
                }
                _ => None,
            };
            (target, yours)
        })),
        summary: format!("axis={} angle={theta}", plain(&axis)),
    }
}
