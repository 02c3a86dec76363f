//! Practice for §2.2, basis vectors in three dimensions: the columns of R_x, R_y and R_z are
//! the images of the basis vectors. Fill in a missing column, send a vector through a matrix,
//! read the axis and the angle back from a matrix, compose two turns ("A then B" is B A) and
//! undo one (R⁻¹ = Rᵀ).

use crate::practice::*;
use crate::widgets::fmt;
use rotmath::{Axis, Mat3, Quat, Vec3};

pub const KINDS: &[Kind] = &[
    Kind {
        name: "type the missing column",
        generate: missing_column,
    },
    Kind {
        name: "where does M send v?",
        generate: send_vector,
    },
    Kind {
        name: "which axis and angle?",
        generate: axis_and_angle,
    },
    Kind {
        name: "A then B",
        generate: a_then_b,
    },
    Kind {
        name: "the inverse",
        generate: inverse,
    },
];

/// Angles whose sines and cosines are worked by hand (½, √2/2, √3/2). 180° is left out: there
/// R(θ) = R(−θ), so the sign of sin θ (the mistake these kinds look for) cannot show.
const ANGLES: [i64; 13] = [
    30, 45, 60, 90, 120, 135, 150, -30, -45, -60, -90, -120, -150,
];

/// One of [`ANGLES`] for the first exercises, later any whole degree from 10° to 170° either
/// way: nearer 0° or 180° a row and a column differ by less than a slip of 0.1 in one entry.
fn angle(rng: &mut Rng) -> f64 {
    loop {
        let theta = rng.angle(&ANGLES, 1);
        if (10..=170).contains(&theta.abs()) {
            return theta as f64;
        }
    }
}

/// What `check` allows per entry.
const TOL: f64 = 0.005;

fn name(axis: Axis) -> char {
    axis.letter().to_ascii_lowercase()
}

fn rotation(axis: Axis, deg: f64) -> Mat3<f64> {
    Mat3::from_rotation(axis, deg.to_radians())
}

fn turn(axis: Axis, deg: f64) -> Quat<f64> {
    Quat::from_unit_axis_angle(axis.unit(), deg.to_radians())
}

/// Column `k` (0-based) as three numbers.
fn column(m: &Mat3<f64>, k: usize) -> [f64; 3] {
    m.col(k).to_array()
}

/// Row `k` (0-based) as three numbers.
fn row(m: &Mat3<f64>, k: usize) -> [f64; 3] {
    m.row(k).to_array()
}

/// The k-th basis vector's name and value, as the lesson writes them.
fn basis(k: usize) -> (&'static str, &'static str) {
    match k {
        0 => ("x0", "(1, 0, 0)"),
        1 => ("y0", "(0, 1, 0)"),
        _ => ("z0", "(0, 0, 1)"),
    }
}

/// A matrix cell for the monospace rows of [`missing_column`]: three decimals, six wide.
fn cell(v: f64) -> String {
    format!("{:>6}", crate::widgets::fmt_fixed(v, 3))
}

fn missing_column(rng: &mut Rng) -> Exercise {
    let axis = Axis::ALL[rng.below(3)];
    let theta = angle(rng);
    let th = fmt(theta);
    // Not the axis's own column: that one is the basis vector itself, whatever θ is.
    let others: Vec<usize> = (0..3).filter(|&k| k != axis.index()).collect();
    let k = others[rng.below(2)];
    let other = others[0] + others[1] - k;
    let m = rotation(axis, theta);
    let want = column(&m, k);
    let as_row = row(&m, k);
    let other_col = column(&m, other);
    let (bname, bvalue) = basis(k);
    let a = name(axis);
    let rows: Vec<Given> = (0..3)
        .map(|r| {
            let cells: Vec<String> = (0..3)
                .map(|c| {
                    if c == k {
                        format!("{:>6}", "?")
                    } else {
                        cell(m.get(r, c))
                    }
                })
                .collect();
            Given::Math(format!("[{} ]", cells.join(" ")))
        })
        .collect();
    // What each known slip gives: at 45° the row is the other column, and both are named.
    let mistakes = vec![
        Mistake {
            name: "a row for the column",
            answer: as_row.to_vec(),
            message: format!(
                "That is row {} of R_{a}({th}°), not column {}: it is also column {} of R^T = \
                 R_{a}({}°), so the sign of sin θ came out wrong. A column is the image of a \
                 basis vector.",
                k + 1,
                k + 1,
                k + 1,
                fmt(-theta)
            ),
        },
        Mistake {
            name: "the other column that turns",
            answer: other_col.to_vec(),
            message: format!(
                "That is column {}, the image of {}: the other basis vector that turns.",
                other + 1,
                basis(other).0
            ),
        },
    ];
    Exercise {
        question: format!(
            "This is R_{a}({th}°) with column {} missing. Type that column: the image of \
             {bname} = {bvalue}.",
            k + 1
        ),
        given: rows,
        inputs: vec![Input::Numbers {
            label: "column",
            count: 3,
        }],
        tolerance: "within 0.005 per entry".to_owned(),
        hint: "About x, y0 goes to (0, cos θ, sin θ) and z0 to (0, −sin θ, cos θ); about y \
               and z it is the same with the letters moved round (x → y → z → x): z0 goes to \
               (sin θ, 0, cos θ) about y, x0 to (cos θ, sin θ, 0) about z."
            .to_owned(),
        solution: vec![
            format!(
                "Column {} of R_{a}(θ) is where {bname} = {bvalue} goes under the turn about {a}.",
                k + 1
            ),
            format!(
                "cos {th}° = {}, sin {th}° = {}.",
                list(&[theta.to_radians().cos()]),
                list(&[theta.to_radians().sin()])
            ),
            format!("So the column is ({}).", list(&want)),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            if close(g, &want, TOL) {
                return Verdict::right(format!(
                    "Column {} is ({}): the image of {bname}.",
                    k + 1,
                    list(&want)
                ));
            }
            let same = |g: &[f64], m: &[f64]| close(g, m, TOL);
            if let Some(v) = mistake_made(g, &mistakes, same, &format!("θ = {th}°")) {
                return v;
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, TOL)))
        }),
        ghost: None,
        summary: format!("axis={a} theta={theta} col={}", k + 1),
    }
}

fn send_vector(rng: &mut Rng) -> Exercise {
    let axis = Axis::ALL[rng.below(3)];
    let theta = rng.pick(&ANGLES) as f64;
    let th = fmt(theta);
    // v must have a part off the axis, or M v = v = M^T v and no mistake can show.
    let v = loop {
        let v = [
            rng.int(-3, 3) as f64,
            rng.int(-3, 3) as f64,
            rng.int(-3, 3) as f64,
        ];
        let off_axis = (0..3).any(|i| i != axis.index() && v[i] != 0.0);
        if off_axis {
            break v;
        }
    };
    let m = rotation(axis, theta);
    let vv = Vec3::from_array(v);
    let want = m.mul_vec3(vv).to_array();
    let back = m.transpose().mul_vec3(vv).to_array();
    let a = name(axis);
    let dots: Vec<String> = (0..3)
        .map(|r| {
            let rw = row(&m, r);
            format!(
                "entry {}: ({}) · ({}) = {}",
                r + 1,
                list(&rw),
                list(&v),
                list(&[want[r]])
            )
        })
        .collect();
    let mut solution = vec![format!(
        "M v takes each row of M dotted with v = ({}).",
        trimmed_list(&v)
    )];
    solution.extend(dots);
    solution.push(format!(
        "Or by columns: M v = {}·(column 1) + {}·(column 2) + {}·(column 3) = ({}).",
        fmt(v[0]),
        fmt(v[1]),
        fmt(v[2]),
        list(&want)
    ));
    Exercise {
        question: format!(
            "M = R_{a}({th}°) is below. Where does it send v = ({})? Type M v.",
            trimmed_list(&v)
        ),
        given: vec![Given::Matrix3(m)],
        inputs: vec![Input::Numbers {
            label: "M v",
            count: 3,
        }],
        tolerance: "within 0.005 per entry".to_owned(),
        hint: "M v = v_x·(column 1) + v_y·(column 2) + v_z·(column 3): the columns are the \
               images of the basis vectors."
            .to_owned(),
        solution,
        check: Box::new(move |ans: &[Answer]| {
            let g = ans[0].numbers();
            if close(g, &want, TOL) {
                return Verdict::right(format!("M v = ({}).", list(&want)));
            }
            if close(g, &back, TOL) {
                return Verdict::wrong(format!(
                    "That is M^T v = R_{a}({}°) v, the turn back: you took the columns of M as \
                     rows. Entry i of M v is row i of M dotted with v.",
                    fmt(-theta)
                ));
            }
            if close(g, &v, TOL) {
                return Verdict::wrong("That is v itself: M turns it.");
            }
            let mut gs = g.to_vec();
            let mut ws = want.to_vec();
            gs.sort_by(f64::total_cmp);
            ws.sort_by(f64::total_cmp);
            if close(&gs, &ws, TOL) {
                return Verdict::wrong(format!(
                    "The right numbers in the wrong places ({} wrong): entry i of M v is row i \
                     of M dotted with v.",
                    wrong_entries(g, &want, TOL)
                ));
            }
            Verdict::wrong(format!("Wrong {}.", wrong_entries(g, &want, TOL)))
        }),
        ghost: None,
        summary: format!("axis={a} theta={theta} v={},{},{}", v[0], v[1], v[2]),
    }
}

fn axis_and_angle(rng: &mut Rng) -> Exercise {
    let axis = Axis::ALL[rng.below(3)];
    let theta = angle(rng);
    let th = fmt(theta);
    let m = rotation(axis, theta);
    let i = axis.index();
    let (next, last) = ((i + 1) % 3, (i + 2) % 3);
    // Column `next` (the basis vector after the axis) is (…, cos θ, sin θ) in slots next, last.
    let (c, s) = (m.get(next, next), m.get(last, next));
    let a = name(axis);
    let (bn, _) = basis(next);
    let target = turn(axis, theta);
    Exercise {
        question: "This matrix turns about one coordinate axis. Which axis, and by what angle θ \
                   (degrees, anticlockwise seen from the axis's tip)?"
            .to_owned(),
        given: vec![Given::Matrix3(m)],
        inputs: vec![
            Input::Choice {
                label: "axis",
                options: vec!["x".to_owned(), "y".to_owned(), "z".to_owned()],
            },
            Input::Numbers {
                label: "θ in degrees",
                count: 1,
            },
        ],
        tolerance: "the right axis, and θ within 0.5° (any whole turn added or taken away)"
            .to_owned(),
        hint: "The axis is the basis vector the matrix leaves alone: the column k that is still \
               the k-th basis vector (a 1 on the diagonal, zeros in its row and column). Then read cos θ and sin θ from the column of \
               the next basis vector round (x → y → z → x)."
            .to_owned(),
        solution: vec![
            format!("Column {} is {}: the axis is {a}.", i + 1, basis(i).1),
            format!(
                "The next basis vector round is {bn}; its image (column {}) has cos θ = {} and \
                 sin θ = {}.",
                next + 1,
                list(&[c]),
                list(&[s])
            ),
            format!("θ = atan2(sin θ, cos θ) = {th}°."),
        ],
        check: Box::new(move |ans: &[Answer]| {
            let Some(pick) = ans[0].choice() else {
                return Verdict::wrong(PICK_ONE);
            };
            let given = ans[1].numbers()[0];
            // Echoed as the lessons print numbers, not as the float it became.
            let typed = crate::widgets::fmt(given);
            let off = wrap_deg(given - theta);
            if pick != i {
                return Verdict::wrong(format!(
                    "Not about {}: the axis is the basis vector M leaves alone, and column {} is \
                     still {}.",
                    Axis::from_index(pick).map_or('?', name),
                    i + 1,
                    basis(i).1
                ));
            }
            if off.abs() <= 0.5 {
                return Verdict::right(format!("M = R_{a}({th}°)."));
            }
            if wrap_deg(given + theta).abs() <= 0.5 {
                return Verdict::wrong(format!(
                    "{typed}° is −θ: that reads M transposed (the rows as columns). The image of \
                     {bn} is column {}, and its entry {} is sin θ = {}.",
                    next + 1,
                    last + 1,
                    list(&[s])
                ));
            }
            if wrap_deg(given.to_degrees() - theta).abs() <= 0.5 {
                return Verdict::wrong(format!(
                    "{typed} is θ in radians ({th}°); the answer is in degrees."
                ));
            }
            Verdict::wrong(format!(
                "The axis is right; a turn by {typed}° is {:.1}° away from this one.",
                off.abs()
            ))
        }),
        ghost: Some(Box::new(move |ans: &[Answer]| {
            let yours = match (ans.first(), ans.get(1)) {
                (Some(p), Some(t)) => p.choice().and_then(Axis::from_index)
                    .zip(t.numbers().first())
                    .map(|(ax, d)| turn(ax, *d)),
                _ => None,
            };
            (target, yours)
        })),
        summary: format!("axis={a} theta={theta}"),
    }
}

/// Two turns about different coordinate axes, `(axis, degrees)` each, whose products in the two
/// orders differ: the order is what the composing kinds are about.
fn two_turns(rng: &mut Rng) -> ((Axis, f64), (Axis, f64)) {
    loop {
        let a = rng.below(3);
        let b = (a + 1 + rng.below(2)) % 3;
        let (first, second) = ((Axis::ALL[a], angle(rng)), (Axis::ALL[b], angle(rng)));
        let (ma, mb) = (rotation(first.0, first.1), rotation(second.0, second.1));
        if !close(
            &row_major(&ma.mul_mat3(&mb)),
            &row_major(&mb.mul_mat3(&ma)),
            0.05,
        ) {
            return (first, second);
        }
    }
}

/// "R_x(30°)" for a turn.
fn turn_name((axis, deg): (Axis, f64)) -> String {
    format!("R_{}({}°)", name(axis), fmt(deg))
}

fn a_then_b(rng: &mut Rng) -> Exercise {
    let (a, b) = two_turns(rng);
    let (ma, mb) = (rotation(a.0, a.1), rotation(b.0, b.1));
    let want = row_major(&mb.mul_mat3(&ma));
    let (an, bn) = (turn_name(a), turn_name(b));
    let mistakes = vec![
        Mistake {
            name: "the other order",
            answer: row_major(&ma.mul_mat3(&mb)),
            message: "That is A B: B first, then A. \"A then B\" sends v to A v, then to \
                      B (A v) = (B A) v: the turn made first stands on the right."
                .to_owned(),
        },
        Mistake {
            name: "the transpose",
            answer: row_major(&mb.mul_mat3(&ma).transpose()),
            message: "That is (B A)^T: its rows are the columns of B A. Entry (i, j) of B A is \
                      row i of B dotted with column j of A."
                .to_owned(),
        },
        Mistake {
            name: "B alone",
            answer: row_major(&mb),
            message: format!("That is B = {bn} alone: A comes first."),
        },
        Mistake {
            name: "A alone",
            answer: row_major(&ma),
            message: format!("That is A = {an} alone: B follows it."),
        },
    ];
    Exercise {
        question: format!(
            "A = {an} and B = {bn} are below. A body is turned first by A, then by B (both about \
             the fixed axes x0, y0, z0). Which one matrix M does both? Type it row by row."
        ),
        given: vec![
            Given::Math(format!("A = {an}:")),
            Given::Matrix3(ma),
            Given::Math(format!("B = {bn}:")),
            Given::Matrix3(mb),
        ],
        inputs: matrix_inputs(),
        tolerance: "within 0.005 per entry".to_owned(),
        hint: "A point v goes to A v, then to B (A v). Which product is that one matrix?"
            .to_owned(),
        solution: vec![
            "v → A v → B (A v) = (B A) v: M = B A, the first turn on the right.".to_owned(),
            format!(
                "Entry (i, j) of B A is row i of B dotted with column j of A: M's rows are ({}), \
                 ({}) and ({}).",
                list(&want[0..3]),
                list(&want[3..6]),
                list(&want[6..9])
            ),
        ],
        check: matrix_check(
            want,
            mistakes,
            "M = B A: the turn made first stands on the right.",
        ),
        ghost: None,
        summary: format!("a={} alpha={} b={} beta={}", name(a.0), a.1, name(b.0), b.1),
    }
}

fn inverse(rng: &mut Rng) -> Exercise {
    let (a, b) = two_turns(rng);
    let (ma, mb) = (rotation(a.0, a.1), rotation(b.0, b.1));
    let r = ma.mul_mat3(&mb);
    let want = row_major(&r.transpose());
    let (an, bn) = (turn_name(a), turn_name(b));
    let (an_back, bn_back) = (turn_name((a.0, -a.1)), turn_name((b.0, -b.1)));
    let mistakes = vec![
        Mistake {
            name: "R itself",
            answer: row_major(&r),
            message: "That is R itself: R⁻¹ undoes it, R⁻¹ R = I.".to_owned(),
        },
        Mistake {
            name: "every entry negated",
            answer: row_major(&r).iter().map(|x| -x).collect(),
            message: "That is −R, every entry negated: −R is not even a rotation (its \
                      determinant is −1). For a rotation R⁻¹ = R^T."
                .to_owned(),
        },
        Mistake {
            name: "the factors undone in the same order",
            answer: row_major(&rotation(a.0, -a.1).mul_mat3(&rotation(b.0, -b.1))),
            message: format!(
                "That is {an_back}·{bn_back}: each factor undone, but in the same order. \
                 Undoing goes backwards: (A B)⁻¹ = B⁻¹ A⁻¹ = {bn_back}·{an_back}."
            ),
        },
    ];
    Exercise {
        question: format!(
            "R = {an}·{bn} is below. Type R⁻¹, the matrix that undoes it, row by row."
        ),
        given: vec![Given::Matrix3(r)],
        inputs: matrix_inputs(),
        tolerance: "within 0.005 per entry".to_owned(),
        hint: "A rotation's columns are orthonormal, so R^T R = I: no elimination needed."
            .to_owned(),
        solution: vec![
            "R's columns are unit vectors at right angles, so R^T R = I and R⁻¹ = R^T.".to_owned(),
            format!(
                "R^T's rows are R's columns: ({}), ({}) and ({}).",
                list(&want[0..3]),
                list(&want[3..6]),
                list(&want[6..9])
            ),
            format!("It is also {bn_back}·{an_back}: undoing B after A, backwards."),
        ],
        check: matrix_check(
            want,
            mistakes,
            "R⁻¹ = R^T: the rows of R⁻¹ are the columns of R.",
        ),
        ghost: None,
        summary: format!("a={} alpha={} b={} beta={}", name(a.0), a.1, name(b.0), b.1),
    }
}

/// The check of a matrix typed row by row: right within [`TOL`] per entry, else the mistake it
/// is (both named where two give it), else the entries that are wrong.
fn matrix_check(want: Vec<f64>, mistakes: Vec<Mistake>, right: &'static str) -> Check {
    Box::new(move |ans: &[Answer]| {
        let g = typed_matrix(ans);
        if close(&g, &want, TOL) {
            return Verdict::right(right);
        }
        let same = |g: &[f64], m: &[f64]| close(g, m, TOL);
        if let Some(v) = mistake_made(&g, &mistakes, same, "these angles") {
            return v;
        }
        Verdict::wrong(format!("Wrong: {}.", wrong_cells(&g, &want, TOL)))
    })
}
