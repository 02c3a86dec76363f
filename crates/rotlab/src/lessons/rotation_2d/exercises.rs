//! Practice for §2.1, rotation in two dimensions: read a rotation's angle, drag the basis
//! vectors' tips until the figure's matrix is a given M, build a matrix from where the basis
//! vectors go, say what kind of map a matrix is, and rotate a vector by hand.

use crate::practice::*;
use crate::widgets::fmt;
use rotmath::{Mat2, Quat, Vec2, Vec3};

pub const KINDS: &[Kind] = &[
    Kind {
        name: "read the angle",
        generate: read_angle,
    },
    Kind {
        name: "drag the basis to M",
        generate: drag_to_matrix,
    },
    Kind {
        name: "build the matrix",
        generate: build_matrix,
    },
    Kind {
        name: "rotation, reflection or shear?",
        generate: classify,
    },
    Kind {
        name: "rotate a vector",
        generate: rotate_vector,
    },
    Kind {
        name: "coordinates in turned axes",
        generate: turned_axes,
    },
];

/// Angles whose sines and cosines are worked by hand (½, √2/2, √3/2).
const ANGLES: [i64; 14] = [
    30, 45, 60, 90, 120, 135, 150, 180, -30, -45, -60, -90, -120, -150,
];

/// The mirror in the line through the origin at `phi` degrees: [[cos 2φ, sin 2φ], [sin 2φ, −cos 2φ]].
fn mirror(phi: f64) -> Mat2<f64> {
    let (s, c) = (2.0 * phi).to_radians().sin_cos();
    Mat2::from_rows([[c, s], [s, -c]])
}

fn about_z(deg: f64) -> Quat<f64> {
    Quat::from_unit_axis_angle(Vec3::new(0.0, 0.0, 1.0), deg.to_radians())
}

/// What each known slip gives for "by what angle does this matrix turn?" at `theta` (degrees
/// in −180..180], those that give θ itself left out: the matrix's first row read for its first
/// column, one inverse function of one entry (each gives two angles, and picks one), and
/// radians. `typed`, `cos` and `sin` are as the verdict prints them.
fn read_angle_mistakes(theta: f64, typed: &str, cos: &str, sin: &str) -> Vec<Mistake> {
    let theta_text = fmt(theta);
    let t = theta.to_radians();
    let mut mistakes = vec![
        Mistake {
            name: "reading the first row",
            answer: vec![-theta],
            message: format!(
                "{typed}° is −θ, the turn back: sin θ = {sin} is the second entry of the first \
                 column, not of the first row."
            ),
        },
        Mistake {
            name: "acos of cos θ alone",
            answer: vec![t.cos().clamp(-1.0, 1.0).acos().to_degrees()],
            message: format!(
                "{typed}° is acos(cos θ): the cosine alone cannot tell θ from −θ. The sign of \
                 sin θ = {sin} says which."
            ),
        },
        Mistake {
            name: "asin of sin θ alone",
            answer: vec![t.sin().clamp(-1.0, 1.0).asin().to_degrees()],
            message: format!(
                "{typed}° is asin(sin θ): the sine alone cannot tell θ from 180° − θ. The sign \
                 of cos θ = {cos} says which."
            ),
        },
        Mistake {
            name: "radians",
            answer: vec![t],
            message: format!("{typed} is θ in radians ({theta_text}°); the answer is in degrees."),
        },
    ];
    // atan(sin θ / cos θ) has no value where cos θ = 0.
    if theta.abs() != 90.0 {
        mistakes.push(Mistake {
            name: "atan of sin θ / cos θ",
            answer: vec![(t.sin() / t.cos()).atan().to_degrees()],
            message: format!(
                "{typed}° is atan(sin θ / cos θ), half a turn off: the ratio loses both signs. \
                 atan2(sin θ, cos θ) keeps them."
            ),
        });
    }
    let not_right = |m: &Mistake| wrap_deg(m.answer[0] - theta).abs() > 0.5;
    mistakes.retain(not_right);
    mistakes
}

fn read_angle(rng: &mut Rng) -> Exercise {
    let theta = rng.angle(&ANGLES, 1) as f64;
    let theta_text = fmt(theta);
    let m = Mat2::from_angle(theta.to_radians());
    Exercise {
        question: "This matrix turns the plane about the origin. By what angle θ (in degrees, \
                   anticlockwise positive)?"
            .to_owned(),
        given: vec![Given::Matrix2(m)],
        inputs: vec![Input::Numbers {
            label: "θ in degrees",
            count: 1,
        }],
        tolerance: "within 0.5°, any whole turn added or taken away".to_owned(),
        hint: "The first column is where (1, 0) goes: (cos θ, sin θ). Its signs say the quadrant."
            .to_owned(),
        solution: vec![
            format!(
                "First column (cos θ, sin θ) = ({}, {}).",
                list(&[m.get(0, 0)]),
                list(&[m.get(1, 0)])
            ),
            format!(
                "cos θ = {} and sin θ = {} together give θ = atan2(sin θ, cos θ) = {theta_text}°.",
                list(&[m.get(0, 0)]),
                list(&[m.get(1, 0)])
            ),
        ],
        check: Box::new(move |a: &[Answer]| {
            let given = a[0].numbers()[0];
            // Echoed as the lessons print numbers, not as the float it became.
            let typed = crate::widgets::fmt(given);
            let off = wrap_deg(given - theta);
            if off.abs() <= 0.5 {
                return Verdict::right(format!("R turns by {theta_text}°."));
            }
            let (c, s) = (list(&[m.get(0, 0)]), list(&[m.get(1, 0)]));
            let mistakes = read_angle_mistakes(theta, &typed, &c, &s);
            let same = |g: &[f64], m: &[f64]| wrap_deg(g[0] - m[0]).abs() <= 0.5;
            if let Some(v) = mistake_made(&[given], &mistakes, same, &format!("θ = {theta_text}°"))
            {
                return v;
            }
            Verdict::wrong(format!(
                "A turn by {typed}° is {:.1}° away from this one.",
                off.abs()
            ))
        }),
        ghost: Some(Box::new(move |a: &[Answer]| {
            let yours = a
                .first()
                .and_then(|x| x.numbers().first())
                .map(|d| about_z(*d));
            (about_z(theta), yours)
        })),
        summary: format!("theta={theta}"),
    }
}

fn drag_to_matrix(rng: &mut Rng) -> Exercise {
    // A rotation most of the time; sometimes a shear or a mirror, so the columns are not
    // always a turned pair.
    // Later exercises: turns by any multiple of 3°, shears along x or y by a multiple of ¼,
    // mirrors in a line at a multiple of 15° (the tips snap to 0.05).
    let (m, what) = match rng.below(4) {
        0 if rng.nice() => {
            let k = rng.pick(&[-1.0, -0.5, 0.5, 1.0]);
            (
                Mat2::from_rows([[1.0, k], [0.0, 1.0]]),
                format!("a shear along x by {}", fmt(k)),
            )
        }
        0 => {
            let k = rng.nonzero(-4, 4) as f64 / 4.0;
            if rng.below(2) == 0 {
                (
                    Mat2::from_rows([[1.0, k], [0.0, 1.0]]),
                    format!("a shear along x by {}", fmt(k)),
                )
            } else {
                (
                    Mat2::from_rows([[1.0, 0.0], [k, 1.0]]),
                    format!("a shear along y by {}", fmt(k)),
                )
            }
        }
        1 if rng.nice() => (
            Mat2::from_rows([[-1.0, 0.0], [0.0, 1.0]]),
            "the mirror in the y axis".to_owned(),
        ),
        1 => {
            let phi = rng.int(0, 11) * 15;
            (
                mirror(phi as f64),
                format!("the mirror in the line at {phi}°"),
            )
        }
        _ => {
            let theta = rng.angle(&ANGLES, 3) as f64;
            (
                Mat2::from_angle(theta.to_radians()),
                format!("R({}°)", fmt(theta)),
            )
        }
    };
    let (x, y) = ([m.get(0, 0), m.get(1, 0)], [m.get(0, 1), m.get(1, 1)]);
    let (rx, ry) = ([m.get(0, 0), m.get(0, 1)], [m.get(1, 0), m.get(1, 1)]);
    let summary = format!("m={}", list(&[x[0], x[1], y[0], y[1]]).replace(' ', ""));
    Exercise {
        question: "Drag the tips of x and y until the figure's matrix M = [x y] is the one below (the letter F shows what it does to the plane)."
            .to_owned(),
        given: vec![Given::Matrix2(m)],
        inputs: vec![Input::Tips {
            label: "the images of (1, 0) and (0, 1)",
        }],
        tolerance: "within 0.05 per entry (the tips snap to 0.05)".to_owned(),
        hint: "Each column of M is where a basis vector goes: the first column is the tip of x."
            .to_owned(),
        solution: vec![
            format!("The first column ({}) is the image of (1, 0): put the tip of x there.", list(&x)),
            format!("The second column ({}) is the image of (0, 1): put the tip of y there.", list(&y)),
            format!("That M is {what}."),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers();
            let (gx, gy) = (&g[..2], &g[2..]);
            if close(gx, &x, 0.05) && close(gy, &y, 0.05) {
                return Verdict::right(format!("M = [x y] is {what}."));
            }
            if close(gx, &rx, 0.05) && close(gy, &ry, 0.05) {
                return Verdict::wrong(
                    "The tips are at M's rows: x goes to the first column (read down), not the first row.",
                );
            }
            let part = |name: &str, g: &[f64], want: &[f64; 2]| {
                if close(g, want, 0.05) {
                    format!("{name} is right")
                } else {
                    format!("{name} is off in {}", wrong_entries(g, want, 0.05))
                }
            };
            Verdict::wrong(format!("{}; {}.", part("x", gx, &x), part("y", gy, &y)))
        }),
        ghost: None,
        summary,
    }
}

fn build_matrix(rng: &mut Rng) -> Exercise {
    let theta = rng.angle(&ANGLES, 1) as f64;
    let theta_text = fmt(theta);
    let m = Mat2::from_angle(theta.to_radians());
    let (x, y) = ([m.get(0, 0), m.get(1, 0)], [m.get(0, 1), m.get(1, 1)]);
    Exercise {
        question: format!(
            "Build R({theta_text}°) from where the basis vectors go: type the image of (1, 0) and the \
             image of (0, 1). (In the lesson's Figure 3 these are the two ringed tips.)"
        ),
        given: vec![],
        inputs: vec![
            Input::Numbers {
                label: "image of (1, 0)",
                count: 2,
            },
            Input::Numbers {
                label: "image of (0, 1)",
                count: 2,
            },
        ],
        tolerance: "within 0.005 per entry".to_owned(),
        hint: "(1, 0) lands on the unit circle at angle θ; (0, 1) is 90° further on.".to_owned(),
        solution: vec![
            format!("(1, 0) → (cos θ, sin θ) = ({}).", list(&x)),
            format!(
                "(0, 1) → (cos(θ + 90°), sin(θ + 90°)) = (−sin θ, cos θ) = ({}).",
                list(&y)
            ),
            "These are the columns of R: M = [x y].".to_owned(),
        ],
        check: Box::new(move |a: &[Answer]| {
            let (gx, gy) = (a[0].numbers(), a[1].numbers());
            if close(gx, &x, 0.005) && close(gy, &y, 0.005) {
                return Verdict::right("These are the columns of R.");
            }
            // The rows typed as columns: the transpose, i.e. R(−θ).
            let (rx, ry) = ([m.get(0, 0), m.get(0, 1)], [m.get(1, 0), m.get(1, 1)]);
            if close(gx, &rx, 0.005) && close(gy, &ry, 0.005) {
                return Verdict::wrong(
                    "Those are the rows of R, which make R^T = R(−θ): the image of (1, 0) is the \
                     first column.",
                );
            }
            if close(gx, &y, 0.005) && close(gy, &x, 0.005) {
                return Verdict::wrong("The two images are swapped.");
            }
            // Only the images that are wrong, each with its wrong entries.
            let wrong: Vec<String> = [("(1, 0)", gx, &x), ("(0, 1)", gy, &y)]
                .into_iter()
                .filter(|(_, given, want)| !close(given, want.as_slice(), 0.005))
                .map(|(e, given, want)| {
                    format!(
                        "{} of the image of {e}",
                        wrong_entries(given, want.as_slice(), 0.005)
                    )
                })
                .collect();
            Verdict::wrong(format!("Wrong {}.", wrong.join("; wrong ")))
        }),
        ghost: None,
        summary: format!("theta={theta}"),
    }
}

fn classify(rng: &mut Rng) -> Exercise {
    let which = rng.below(3);
    let (m, why) = match which {
        0 => {
            let theta = rng.angle(&ANGLES, 1) as f64;
            (
                Mat2::from_angle(theta.to_radians()),
                format!("R({}°): orthonormal columns and det = +1.", fmt(theta)),
            )
        }
        1 => {
            // The mirror in the line at angle φ: [[cos 2φ, sin 2φ], [sin 2φ, −cos 2φ]].
            let phi = if rng.nice() {
                rng.pick(&[0i64, 30, 45, 60, 90, 135])
            } else {
                rng.int(0, 179)
            } as f64;
            (
                mirror(phi),
                format!(
                    "the mirror in the line at {phi}°: orthonormal columns but det = −1 (it turns \
                     the letter F over)."
                ),
            )
        }
        _ => {
            let k = if rng.nice() {
                rng.pick(&[-1.0, -0.5, 0.5, 1.0, 2.0])
            } else {
                rng.nonzero(-8, 8) as f64 / 4.0
            };
            let (m, along) = if rng.below(2) == 0 {
                (Mat2::from_rows([[1.0, k], [0.0, 1.0]]), "x")
            } else {
                (Mat2::from_rows([[1.0, 0.0], [k, 1.0]]), "y")
            };
            (
                m,
                format!(
                    "a shear along {along} by {}: det = +1 but the columns are not perpendicular \
                     unit vectors.",
                    fmt(k)
                ),
            )
        }
    };
    let options = vec![
        "a rotation".to_owned(),
        "a reflection".to_owned(),
        "a shear".to_owned(),
    ];
    let det = m.determinant();
    let (c0, c1) = (
        Vec2::new(m.get(0, 0), m.get(1, 0)),
        Vec2::new(m.get(0, 1), m.get(1, 1)),
    );
    let facts = format!(
        "det M = {}; column lengths {} and {}; column 1 · column 2 = {}.",
        list(&[det]),
        list(&[c0.length()]),
        list(&[c1.length()]),
        list(&[c0.dot(c1)])
    );
    let solution_facts = facts.clone();
    Exercise {
        question: "What is this matrix: a rotation, a reflection or a shear?".to_owned(),
        given: vec![Given::Matrix2(m)],
        inputs: vec![Input::Choice {
            label: "it is",
            options,
        }],
        tolerance: "exactly one is right".to_owned(),
        hint: "A rotation and a reflection both have orthonormal columns (unit length, \
               perpendicular); the sign of det M tells them apart."
            .to_owned(),
        solution: vec![solution_facts, format!("So M is {why}")],
        check: Box::new(move |a: &[Answer]| {
            let Some(pick) = a[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            if pick == which {
                Verdict::right(format!("It is {why}"))
            } else {
                Verdict::wrong(format!("Look again: {facts}"))
            }
        }),
        ghost: None,
        summary: format!(
            "kind={which} m=[{}]",
            list(&[m.get(0, 0), m.get(0, 1), m.get(1, 0), m.get(1, 1)])
        ),
    }
}

fn rotate_vector(rng: &mut Rng) -> Exercise {
    let theta = rng.pick(&[90i64, -90, 180, 60, 30, 45, -45, 120, -60]) as f64;
    let theta_text = fmt(theta);
    let v = loop {
        let v = [rng.int(-3, 3) as f64, rng.int(-3, 3) as f64];
        if v != [0.0, 0.0] {
            break v;
        }
    };
    let m = Mat2::from_angle(theta.to_radians());
    let r = m.mul_vec2(Vec2::new(v[0], v[1]));
    let want = [r.x, r.y];
    let back = m.transpose().mul_vec2(Vec2::new(v[0], v[1]));
    Exercise {
        question: format!(
            "Turn v = ({}) anticlockwise by {theta_text}° about the origin. Where does it land?",
            trimmed_list(&v)
        ),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "R v",
            count: 2,
        }],
        tolerance: "within 0.005 per entry".to_owned(),
        hint: "R v = (x cos θ − y sin θ, x sin θ + y cos θ).".to_owned(),
        solution: vec![
            format!(
                "cos θ = {}, sin θ = {}.",
                list(&[m.get(0, 0)]),
                list(&[m.get(1, 0)])
            ),
            format!(
                "R v = ({0}·{2} − {1}·{3}, {0}·{3} + {1}·{2}) = ({4}).",
                factor(fmt(v[0])),
                factor(fmt(v[1])),
                factor(list(&[m.get(0, 0)])),
                factor(list(&[m.get(1, 0)])),
                list(&want)
            ),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers();
            if close(g, &want, 0.005) {
                return Verdict::right(format!("R v = ({}).", list(&want)));
            }
            if close(g, &[back.x, back.y], 0.005) {
                return Verdict::wrong(
                    "That is v turned by −θ (R^T v): the minus sign belongs to the x component, \
                     x cos θ − y sin θ.",
                );
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, 0.005)))
        }),
        ghost: None,
        summary: format!("theta={theta} v={},{}", v[0], v[1]),
    }
}

/// Passive, the other reading of a rotation: the axes turn, the vector stays; its new
/// coordinates are R^T w = R(−θ) w.
fn turned_axes(rng: &mut Rng) -> Exercise {
    let theta = rng.angle(&ANGLES, 5) as f64;
    let theta_text = fmt(theta);
    let w = loop {
        let w = [rng.int(-3, 3) as f64, rng.int(-3, 3) as f64];
        if w != [0.0, 0.0] {
            break w;
        }
    };
    let m = Mat2::from_angle(theta.to_radians());
    let wv = Vec2::new(w[0], w[1]);
    let back = m.transpose().mul_vec2(wv);
    let want = [back.x, back.y];
    let turned = m.mul_vec2(wv);
    let mistakes = vec![
        Mistake {
            name: "turning the vector instead",
            answer: vec![turned.x, turned.y],
            message: format!(
                "That is R w, the vector turned by θ: the active reading. Here the vector stays \
                 and the axes turn by {theta_text}°, so the arrow looks turned by −θ in them: R^T w."
            ),
        },
        Mistake {
            name: "the old coordinates",
            answer: w.to_vec(),
            message: "Those are w's coordinates in the old axes: in the turned axes they change."
                .to_owned(),
        },
    ];
    let (c, s) = (m.get(0, 0), m.get(1, 0));
    Exercise {
        question: format!(
            "The axes turn anticlockwise by {theta_text}° about the origin; the arrow w = ({}) \
             stays where it is. What are its coordinates (x′, y′) in the turned axes?",
            trimmed_list(&w)
        ),
        given: vec![],
        inputs: vec![Input::Numbers {
            label: "(x′, y′)",
            count: 2,
        }],
        tolerance: "within 0.005 per entry".to_owned(),
        hint: "x′ is how far w goes along the turned x axis, (cos θ, sin θ): a dot product. \
               Likewise y′ along (−sin θ, cos θ)."
            .to_owned(),
        solution: vec![
            format!(
                "The turned axes are x′ = (cos θ, sin θ) = ({}) and y′ = (−sin θ, cos θ) = ({}).",
                list(&[c, s]),
                list(&[-s, c])
            ),
            format!(
                "x′ = w · x′-axis = {}, y′ = w · y′-axis = {}: that is R^T w = R(−θ) w = ({}).",
                list(&[want[0]]),
                list(&[want[1]]),
                list(&want)
            ),
            "So turning the axes by θ looks, in them, like turning the arrow by −θ (the lesson's \
             Figure 2)."
                .to_owned(),
        ],
        check: Box::new(move |a: &[Answer]| {
            let g = a[0].numbers();
            if close(g, &want, 0.005) {
                return Verdict::right(format!("(x′, y′) = ({}) = R^T w.", list(&want)));
            }
            let same = |g: &[f64], m: &[f64]| close(g, m, 0.005);
            if let Some(v) = mistake_made(g, &mistakes, same, &format!("θ = {theta_text}°")) {
                return v;
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, 0.005)))
        }),
        ghost: None,
        summary: format!("theta={theta} w={},{}", w[0], w[1]),
    }
}
