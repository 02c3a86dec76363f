//! Practice for §3.4, rotating a vector with q p q*: build the quaternion of a turn, predict
//! where q p q* sends a vector, read the axis and angle back out of a quaternion, compose two
//! turns (q₁ then q₂ is q₂ q₁), go between q and its matrix both ways, build a matrix from an
//! axis and an angle (Rodrigues), and work q p q* in two checked steps.

use crate::practice::*;
use crate::widgets::fmt;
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
    Kind {
        name: "q₁ then q₂",
        generate: q1_then_q2,
    },
    Kind {
        name: "q ↔ matrix",
        generate: quat_and_matrix,
    },
    Kind {
        name: "axis–angle → matrix",
        generate: rodrigues,
    },
    Kind {
        name: "q p, then (q p) q*",
        generate: two_steps,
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
    // As the page writes it: −90, not -90.
    let theta_text = fmt(theta);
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
            "Build the unit quaternion q of a turn by θ = {theta_text}° about the axis a = {} (any \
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
                fmt(theta / 2.0),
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
                        "q = {} turns by {theta_text}° about û = {}.",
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
                        fmt(2.0 * theta)
                    ),
                },
                Mistake {
                    name: "a sign dropped",
                    answer: conjugate.to_vec(),
                    message: format!(
                        "Your q turns by −θ = {}°: the sign of û sin(θ/2) is flipped (that is q*, \
                         the turn back). q = cos(θ/2) + û sin(θ/2).",
                        fmt(-theta)
                    ),
                },
            ];
            let same = |a: &[f64], b: &[f64]| plus_or_minus(a, b, tol).is_some();
            if let Some(v) = mistake_made(g, &mistakes, same, &format!("θ = {theta_text}°")) {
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
                    "You took θ = {theta_text} as radians: turn degrees into radians first \
                     (θ/2 = {}° = {} rad).",
                    fmt(theta / 2.0),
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
            // As the Euler slips do, each `answer` here is the typed axis and angle read as
            // that slip would have meant them, and `meant` asks whether that reading is q.
            // Where two explain the answer (at 240°, half the angle is the reversed axis
            // too), both are named.
            let mistakes = [
                Mistake {
                    name: "half the angle",
                    answer: [gu[0], gu[1], gu[2], 2.0 * gt].to_vec(),
                    message: format!(
                        "That is θ/2 = acos(w) = {}°: q holds half the angle, so θ = 2 acos(w) \
                         = {theta}°.",
                        theta / 2.0
                    ),
                },
                Mistake {
                    name: "radians",
                    answer: [gu[0], gu[1], gu[2], gt.to_degrees()].to_vec(),
                    message: format!(
                        "That angle is in radians ({} rad = {}°); the answer is in degrees.",
                        list(&[gt]),
                        list(&[gt.to_degrees()])
                    ),
                },
                Mistake {
                    name: "the other way round",
                    answer: [-gu[0], -gu[1], -gu[2], gt].to_vec(),
                    message: "That turns the other way: reverse the axis or the angle's sign \
                              (one, not both)."
                        .to_owned(),
                },
            ];
            let meant = |_: &[f64], m: &[f64]| same([m[0], m[1], m[2]], m[3]);
            if let Some(v) = mistake_made(&[], &mistakes, meant, &format!("θ = {theta}°")) {
                return v;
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

// ---------------------------------------------------------------------------------------------
// 4. q₁ then q₂

/// Turns worked by hand: a coordinate axis (signed) and an angle whose half has a nice sine.
fn coordinate_turn(rng: &mut Rng) -> ([f64; 3], f64) {
    let axis = rng.pick(&AXES[..6]);
    let deg = if rng.nice() {
        rng.pick(&[90i64, -90, 180, 60, 120])
    } else {
        rng.pick(&[-1, 1]) * rng.int(2, 18) * 10
    } as f64;
    (axis, deg)
}

/// "a turn by 90° about (0, 0, 1)".
fn turn_text((axis, deg): ([f64; 3], f64)) -> String {
    format!("a turn by {}° about ({})", fmt(deg), trimmed_list(&axis))
}

fn q1_then_q2(rng: &mut Rng) -> Exercise {
    // Two turns about different axes whose products differ in the two orders.
    let (first, second) = loop {
        let (a, b) = (coordinate_turn(rng), coordinate_turn(rng));
        let (q1, q2) = (quat_of(a.0, a.1), quat_of(b.0, b.1));
        let (ab, ba) = (q2.mul_quat(q1).to_array(), q1.mul_quat(q2).to_array());
        if plus_or_minus(&ab, &ba, 0.01).is_none() {
            break (a, b);
        }
    };
    let (q1, q2) = (quat_of(first.0, first.1), quat_of(second.0, second.1));
    let want = q2.mul_quat(q1).to_array();
    let other = q1.mul_quat(q2).to_array();
    Exercise {
        question: format!(
            "q₁ is {} and q₂ is {} (both below). A body turns first by q₁, then by q₂. Which \
             one unit quaternion does both? Type it as w, x, y, z.",
            turn_text(first),
            turn_text(second)
        ),
        given: vec![
            Given::Math(format!("q₁ = {}", quat_text(q1.to_array()))),
            Given::Math(format!("q₂ = {}", quat_text(q2.to_array()))),
        ],
        inputs: vec![Input::Numbers {
            label: "q (w, x, y, z)",
            count: 4,
        }],
        tolerance: "within 0.005 per entry; −q is the same rotation".to_owned(),
        hint: "v goes to q₁ v q₁*, then to q₂ (q₁ v q₁*) q₂* = (q₂ q₁) v (q₂ q₁)*.".to_owned(),
        solution: vec![
            "q₂ (q₁ p q₁*) q₂* = (q₂ q₁) p (q₂ q₁)*: the turn made first stands on the right, \
             as with matrices (B A)."
                .to_owned(),
            format!("q₂ q₁ = {}.", quat_text(want)),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            match plus_or_minus(g, &want, 0.005) {
                Some(false) => return Verdict::right(format!("q₂ q₁ = {}.", quat_text(want))),
                Some(true) => {
                    return Verdict::right(format!("That is −(q₂ q₁). {DOUBLE_COVER}"));
                }
                None => {}
            }
            if plus_or_minus(g, &other, 0.005).is_some() {
                return Verdict::wrong(
                    "That is q₁ q₂: q₂ first, then q₁. In q p q* the quaternion nearest p acts \
                     first, so \"q₁ then q₂\" is q₂ q₁.",
                );
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, 0.005)))
        }),
        ghost: None,
        summary: format!(
            "axis1={} angle1={} axis2={} angle2={}",
            plain(&first.0),
            first.1,
            plain(&second.0),
            second.1
        ),
    }
}

// ---------------------------------------------------------------------------------------------
// 5. q ↔ matrix

/// A unit quaternion of a turn worked by hand, about one of [`AXES`].
fn hand_turn(rng: &mut Rng) -> ([f64; 3], f64) {
    let axis = rng.pick(&AXES);
    let deg = if rng.nice() {
        rng.pick(&[90i64, 180, 120, -90, -120])
    } else {
        rng.pick(&[-1, 1]) * rng.int(2, 17) * 10
    } as f64;
    (axis, deg)
}

fn quat_and_matrix(rng: &mut Rng) -> Exercise {
    let to_matrix = rng.below(2) == 0;
    let (axis, deg) = hand_turn(rng);
    let deg_text = fmt(deg);
    let q = quat_of(unit(axis), deg).canonical();
    let m = q.to_mat3();
    let [a, b, c, d] = q.to_array();
    let formula = "M = [[1 − 2(y² + z²), 2(xy − wz), 2(xz + wy)], [2(xy + wz), 1 − 2(x² + z²), \
                   2(yz − wx)], [2(xz − wy), 2(yz + wx), 1 − 2(x² + y²)]]";
    let summary = format!(
        "direction={} axis={} angle={deg}",
        if to_matrix { "to-matrix" } else { "to-quat" },
        plain(&axis)
    );
    if to_matrix {
        let want = row_major(&m);
        let mistakes = vec![
            Mistake {
                name: "the transpose",
                answer: row_major(&m.transpose()),
                message: "That is M^T, the matrix of q* (the turn back): the signs of the wz, \
                          wx and wy terms are swapped. Entry (1, 2) is 2(xy − wz)."
                    .to_owned(),
            },
            Mistake {
                name: "the full angle",
                answer: row_major(&quat_of(unit(axis), 2.0 * deg).to_mat3()),
                message: format!(
                    "That turns by 2θ = {}°: q already holds the half angle, and the formula uses \
                     q's components as they are.",
                    fmt(2.0 * deg)
                ),
            },
        ];
        return Exercise {
            question: "This unit quaternion is a rotation. Type its matrix M (acting on column \
                       vectors, v' = M v) row by row."
                .to_owned(),
            given: vec![Given::Math(format!("q = {}", quat_text(q.to_array())))],
            inputs: matrix_inputs(),
            tolerance: "within 0.005 per entry".to_owned(),
            hint: format!("With q = w + xi + yj + zk: {formula}."),
            solution: vec![
                format!("w, x, y, z = {}.", list(&[a, b, c, d])),
                formula.to_owned(),
                format!(
                    "M's rows: ({}), ({}), ({}).",
                    list(&want[0..3]),
                    list(&want[3..6]),
                    list(&want[6..9])
                ),
            ],
            check: Box::new(move |ans: &[Answer]| {
                let g = typed_matrix(ans);
                if close(&g, &want, 0.005) {
                    return Verdict::right(
                        "That is q's matrix: its columns are q i q*, q j q*, q k q*.",
                    );
                }
                let same = |g: &[f64], m: &[f64]| close(g, m, 0.005);
                if let Some(v) = mistake_made(&g, &mistakes, same, &format!("θ = {deg_text}°")) {
                    return v;
                }
                Verdict::wrong(format!("Wrong: {}.", wrong_cells(&g, &want, 0.005)))
            }),
            ghost: None,
            summary,
        };
    }
    let want = q.to_array();
    let back = q.conjugate().to_array();
    let xyzw = [b, c, d, a];
    Exercise {
        question: "This matrix is a rotation. Type a unit quaternion q = w + xi + yj + zk whose \
                   q p q* does the same, as w, x, y, z."
            .to_owned(),
        given: vec![Given::Matrix3(m)],
        inputs: vec![Input::Numbers {
            label: "q (w, x, y, z)",
            count: 4,
        }],
        tolerance: "within 0.005 per entry; −q is the same rotation".to_owned(),
        hint:
            "The trace is 1 + 2 cos θ = 4w² − 1; then x = (m₃₂ − m₂₃)/(4w), y = (m₁₃ − m₃₁)/(4w), \
               z = (m₂₁ − m₁₂)/(4w). (If w is near 0, start from the largest diagonal entry.)"
                .to_owned(),
        solution: vec![
            format!(
                "The trace is {}, so 4w² = 1 + trace and w = {}.",
                list(&[m.get(0, 0) + m.get(1, 1) + m.get(2, 2)]),
                list(&[a])
            ),
            format!(
                "Then x, y, z = {} (or, with w = 0, from the diagonal).",
                list(&[b, c, d])
            ),
            format!("q = {} (or −q).", quat_text(want)),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            match plus_or_minus(g, &want, 0.005) {
                Some(false) => return Verdict::right(format!("q = {}.", quat_text(want))),
                Some(true) => return Verdict::right(format!("That is −q. {DOUBLE_COVER}")),
                None => {}
            }
            if plus_or_minus(g, &back, 0.005).is_some() {
                return Verdict::wrong(
                    "That is q*, the turn back: the differences are m₃₂ − m₂₃ and so on, lower \
                     triangle minus upper (you read M^T).",
                );
            }
            if plus_or_minus(g, &xyzw, 0.005).is_some() {
                return Verdict::wrong("The right numbers as x, y, z, w: the answer is w first.");
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, 0.005)))
        }),
        ghost: None,
        summary,
    }
}

// ---------------------------------------------------------------------------------------------
// 6. Axis–angle → matrix (Rodrigues)

/// R = cos θ I + sin θ [û]× + (1 − cos θ) û ûᵀ, entry by entry, row by row.
fn rodrigues_rows(u: [f64; 3], deg: f64) -> Vec<f64> {
    let (s, c) = deg.to_radians().sin_cos();
    let cross = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]];
    (0..3)
        .flat_map(|r| {
            (0..3).map(move |k| {
                let id = if r == k { 1.0 } else { 0.0 };
                c * id + s * cross[r][k] + (1.0 - c) * u[r] * u[k]
            })
        })
        .collect()
}

fn rodrigues(rng: &mut Rng) -> Exercise {
    let (axis, deg) = hand_turn(rng);
    let deg_text = fmt(deg);
    let u = unit(axis);
    let want = rodrigues_rows(u, deg);
    let mistakes = vec![
        Mistake {
            name: "the sign of sin θ",
            answer: rodrigues_rows(u, -deg),
            message: "That turns by −θ (it is R^T): [û]× has −u_z in row 1, column 2, and +u_z \
                      in row 2, column 1."
                .to_owned(),
        },
        Mistake {
            name: "the half angle",
            answer: rodrigues_rows(u, deg / 2.0),
            message: format!(
                "That turns by θ/2 = {}°: the half angle belongs to the quaternion; the matrix \
                 uses θ itself.",
                fmt(deg / 2.0)
            ),
        },
    ];
    let (s, c) = deg.to_radians().sin_cos();
    Exercise {
        question: format!(
            "Build the matrix of the turn by θ = {deg_text}° about û = {} (the unit vector along ({})), \
             with Rodrigues' formula. Type it row by row.",
            axis_text(u),
            trimmed_list(&axis)
        ),
        given: vec![Given::Math(
            "R = cos θ I + sin θ [û]× + (1 − cos θ) û û^T,  [û]× = [[0, −u_z, u_y], [u_z, 0, −u_x], \
             [−u_y, u_x, 0]]"
                .to_owned(),
        )],
        inputs: matrix_inputs(),
        tolerance: "within 0.005 per entry".to_owned(),
        hint:
            "Three matrices, added: cos θ on the diagonal, sin θ times the cross-product matrix, \
               and (1 − cos θ) times the outer product û û^T (entry (i, j) = u_i u_j)."
                .to_owned(),
        solution: vec![
            format!(
                "cos θ = {}, sin θ = {}, 1 − cos θ = {}.",
                list(&[c]),
                list(&[s]),
                list(&[1.0 - c])
            ),
            format!(
                "R's rows: ({}), ({}), ({}).",
                list(&want[0..3]),
                list(&want[3..6]),
                list(&want[6..9])
            ),
            "Check: R û = û, the axis stays.".to_owned(),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = typed_matrix(ans);
            if close(&g, &want, 0.005) {
                return Verdict::right(
                    "That is R: it leaves û where it is and turns the rest by θ.",
                );
            }
            let same = |g: &[f64], m: &[f64]| close(g, m, 0.005);
            if let Some(v) = mistake_made(&g, &mistakes, same, &format!("θ = {deg_text}°")) {
                return v;
            }
            Verdict::wrong(format!("Wrong: {}.", wrong_cells(&g, &want, 0.005)))
        }),
        ghost: None,
        summary: format!("axis={} angle={deg}", plain(&axis)),
    }
}

// ---------------------------------------------------------------------------------------------
// 7. q p, then (q p) q*: two steps, each checked

fn two_steps(rng: &mut Rng) -> Exercise {
    let (axis, deg) = coordinate_turn(rng);
    let v = loop {
        let v = [(); 3].map(|()| rng.int(-2, 2) as f64);
        // v off the axis, or q p q* = p and the steps show nothing.
        if Vec3::from_array(v).cross(Vec3::from_array(axis)).length() > 0.0 {
            break v;
        }
    };
    let q = quat_of(axis, deg);
    let p = Quat::pure(Vec3::from_array(v));
    let qp = q.mul_quat(p);
    let want1 = qp.to_array();
    let want2 = qp.mul_quat(q.conjugate()).to_array();
    let pq = p.mul_quat(q).to_array();
    Exercise {
        question: format!(
            "Rotate v = ({}) by q = {} ({}) in two steps: first the Hamilton product q p with \
             p = 0 + v, then (q p) q*. Type both, as w, x, y, z.",
            trimmed_list(&v),
            quat_text(q.to_array()),
            turn_text((axis, deg))
        ),
        given: vec![],
        inputs: vec![
            Input::Numbers {
                label: "step 1: q p",
                count: 4,
            },
            Input::Numbers {
                label: "step 2: (q p) q*",
                count: 4,
            },
        ],
        tolerance: "within 0.005 per entry; step 2 is also checked against your own step 1"
            .to_owned(),
        hint: "(a + u)(b + v) = ab − u·v + a v + b u + u×v. With p pure, q p has a real part \
               −u·v; the real part of (q p) q* comes out 0."
            .to_owned(),
        solution: vec![
            format!("q p = {}.", quat_text(want1)),
            format!(
                "(q p) q* = {}: a pure quaternion, the turned vector ({}).",
                quat_text(want2),
                list(&want2[1..])
            ),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let (s1, s2) = (ans[0].numbers(), ans[1].numbers());
            let ok1 = close(s1, &want1, 0.005);
            let ok2 = close(s2, &want2, 0.005);
            if ok1 && ok2 {
                return Verdict::right(format!(
                    "Both steps right: v turns to ({}).",
                    list(&want2[1..])
                ));
            }
            let step1 = if ok1 {
                "Step 1 is right.".to_owned()
            } else if close(s1, &pq, 0.005) {
                "Step 1 is p q, the other order: q stands on the left of p.".to_owned()
            } else {
                format!("Step 1 is wrong in {}.", wrong_entries(s1, &want1, 0.005))
            };
            // Carried forward: step 2 done right from the step 1 typed.
            let from_yours = Quat::from_array([s1[0], s1[1], s1[2], s1[3]])
                .mul_quat(q.conjugate())
                .to_array();
            let step2 = if ok2 {
                "Step 2 is right.".to_owned()
            } else if !ok1 && close(s2, &from_yours, 0.005) {
                "Step 2 follows from your step 1 correctly: mend step 1 and it comes out right."
                    .to_owned()
            } else if close(s2, &qp.mul_quat(q).to_array(), 0.005) {
                "Step 2 multiplies by q, not by its conjugate q* (negate x, y, z).".to_owned()
            } else {
                format!("Step 2 is wrong in {}.", wrong_entries(s2, &want2, 0.005))
            };
            Verdict::wrong(format!("{step1} {step2}"))
        }),
        ghost: None,
        summary: format!("axis={} angle={deg} v={}", plain(&axis), plain(&v)),
    }
}
