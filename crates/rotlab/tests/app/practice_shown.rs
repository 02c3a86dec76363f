//! What an exercise shows is what its check marks right. For every kind and the numbers
//! 0..200, the answer is worked out here from what a student sees and nothing else — the
//! question's text, the matrices, quaternions and counts it shows, the figure's target — with
//! glam or by hand, and the check must accept it. The other practice tests read an exercise's
//! parameters from its summary; these do not, so a question that shows Rᵀ for R, q₂ as q₁,
//! q_b* for q_b, a wrong count, or names the wrong axis or angle fails here.

use glam::{DMat2, DMat3, DQuat, DVec2, DVec3};
use rotlab::practice::{Answer, Exercise, Given, Input};

use crate::common::{
    between, choice, given_matrix, kinds, parse_shown, printed_rows, quat_from_text, shown_quat,
};
use crate::practice_matrices::{
    glam_angles, glam_quat, glam_rot_axis, off_deg, printed_matrix, unit,
};
use crate::practice_quaternions::{
    one, pair, HAMILTON, LITERAL, MATRIX_VECTOR, MAT_MAT, OPTIMIZED, TO_MATRIX, TO_MATRIX_FACTORED,
};

const NUMBERS: u64 = 200;

// ---------------------------------------------------------------------------------------------
// Reading what is shown

/// The question and every line of math shown under it.
fn shown_text(ex: &Exercise) -> String {
    let mut text = ex.question.clone();
    for g in &ex.given {
        if let Given::Math(line) = g {
            text.push('\n');
            text.push_str(line);
        }
    }
    text
}

/// Numbers printed with commas between them: `1, −1, 0` or `1,-1,0`.
fn numbers_in(text: &str) -> Vec<f64> {
    text.split(',').map(parse_shown).collect()
}

fn vec3(v: &[f64]) -> DVec3 {
    DVec3::new(v[0], v[1], v[2])
}

/// The 2×2 matrix shown, as glam.
fn matrix2(ex: &Exercise) -> DMat2 {
    let Some(Given::Matrix2(m)) = ex.given.iter().find(|g| matches!(g, Given::Matrix2(_))) else {
        panic!("{}: no 2×2 matrix shown", ex.summary)
    };
    DMat2::from_cols_array(&[m.get(0, 0), m.get(1, 0), m.get(0, 1), m.get(1, 1)])
}

/// A turn named as the page names it, `R_x(30°)`: glam's matrix.
fn named_turn(name: &str) -> DMat3 {
    let letter = name.chars().nth(2).expect("R_x(…)");
    glam_rot_axis(letter, parse_shown(between(name, "(", ")")))
}

/// The order named after "ntrinsic " (intrinsic or Intrinsic): `ZYX`.
fn order_in(text: &str) -> String {
    let at = text.find("ntrinsic ").expect("an intrinsic order") + "ntrinsic ".len();
    text[at..at + 3].to_owned()
}

fn wxyz(q: DQuat) -> Answer {
    Answer::Numbers(vec![q.w, q.x, q.y, q.z])
}

fn numbers(v: &[f64]) -> Answer {
    Answer::Numbers(v.to_vec())
}

fn rows(m: DMat3) -> Vec<Answer> {
    (0..3).map(|r| numbers(&m.row(r).to_array())).collect()
}

/// Every exercise 0..200 of the kind `name` of `lesson`: the answer `work` makes from what is
/// shown is marked right.
fn each(lesson: &str, name: &str, mut work: impl FnMut(&Exercise, &str) -> Vec<Answer>) {
    let (index, kind) = kinds(lesson)
        .iter()
        .enumerate()
        .find(|(_, k)| k.name == name)
        .unwrap_or_else(|| panic!("{lesson} has no kind {name:?}"));
    for n in 0..NUMBERS {
        let ex = kind.exercise(lesson, index, n);
        let answers = work(&ex, &shown_text(&ex));
        let v = (ex.check)(&answers);
        assert!(
            v.correct,
            "{lesson} {name} {n} [{}]: the answer worked from what is shown, {answers:?}, is \
             marked wrong: {}",
            ex.summary, v.message
        );
        // A negative number is written with the minus sign, as everywhere on the page.
        let texts = [
            &shown_text(&ex),
            &ex.hint,
            &ex.solution.join("\n"),
            &v.message,
        ];
        for text in texts {
            assert!(
                hyphen_for_minus(text).is_none(),
                "{lesson} {name} {n}: -{} in {text:?}",
                hyphen_for_minus(text).unwrap_or_default()
            );
        }
    }
}

/// The digits after the first hyphen written for a minus sign (`-30`, not `x-2` or `3-4`).
fn hyphen_for_minus(text: &str) -> Option<String> {
    let chars: Vec<char> = text.chars().collect();
    (0..chars.len()).find_map(|i| {
        let starts_number = chars[i] == '-' && chars.get(i + 1).is_some_and(char::is_ascii_digit);
        let after_word = i > 0 && chars[i - 1].is_alphanumeric();
        (starts_number && !after_word).then(|| {
            chars[i + 1..]
                .iter()
                .take_while(|c| c.is_ascii_digit() || **c == '.')
                .collect()
        })
    })
}

// ---------------------------------------------------------------------------------------------
// §2.1

#[test]
fn rotation_2d_marks_what_it_shows() {
    let l = "rotation-2d";
    each(l, "read the angle", |ex, _| {
        let m = matrix2(ex);
        assert!(
            (m.transpose() * m).abs_diff_eq(DMat2::IDENTITY, 1e-9) && m.determinant() > 0.0,
            "{}: shows a rotation",
            ex.summary
        );
        vec![numbers(&[m.x_axis.y.atan2(m.x_axis.x).to_degrees()])]
    });
    each(l, "drag the basis to M", |ex, _| {
        let m = matrix2(ex);
        vec![numbers(&[m.x_axis.x, m.x_axis.y, m.y_axis.x, m.y_axis.y])]
    });
    each(l, "build the matrix", |_, q| {
        let r = DMat2::from_angle(parse_shown(between(q, "Build R(", "°)")).to_radians());
        vec![numbers(&r.x_axis.to_array()), numbers(&r.y_axis.to_array())]
    });
    each(l, "rotation, reflection or shear?", |ex, _| {
        let m = matrix2(ex);
        let orthonormal = (m.transpose() * m).abs_diff_eq(DMat2::IDENTITY, 1e-9);
        let it = match (orthonormal, m.determinant() > 0.0) {
            (true, true) => "a rotation",
            (true, false) => "a reflection",
            (false, _) => "a shear",
        };
        vec![choice(ex, it)]
    });
    each(l, "rotate a vector", |_, q| {
        let v = numbers_in(between(q, "v = (", ")"));
        let theta = parse_shown(between(q, "anticlockwise by ", "°"));
        let r = DMat2::from_angle(theta.to_radians()) * DVec2::new(v[0], v[1]);
        vec![numbers(&r.to_array())]
    });
    each(l, "coordinates in turned axes", |_, q| {
        let w = numbers_in(between(q, "w = (", ")"));
        let theta = parse_shown(between(q, "anticlockwise by ", "°"));
        // The arrow stays; seen in axes turned by θ it has turned by −θ.
        let r = DMat2::from_angle(-theta.to_radians()) * DVec2::new(w[0], w[1]);
        vec![numbers(&r.to_array())]
    });
}

// ---------------------------------------------------------------------------------------------
// §2.2

#[test]
fn basis_3d_marks_what_it_shows() {
    let l = "basis-3d";
    each(l, "type the missing column", |ex, q| {
        let r = named_turn(between(q, "This is ", " with"));
        let k = parse_shown(between(q, "column ", " missing")) as usize - 1;
        // The columns shown are the named turn's, to the three places printed.
        let printed = printed_rows(ex, 0);
        for (row, line) in printed.iter().enumerate() {
            for (col, entry) in line.iter().enumerate() {
                if col == k {
                    assert!(entry.is_nan(), "{}: column {k} shown", ex.summary);
                } else {
                    assert!(
                        (entry - r.col(col)[row]).abs() < 6e-4,
                        "{}: entry ({row}, {col}) shows {entry}, not {}",
                        ex.summary,
                        r.col(col)[row]
                    );
                }
            }
        }
        // The basis vector named is the one the missing column is the image of.
        let (name, value) = (between(q, "the image of ", " = "), between(q, " = (", ")."));
        assert_eq!(
            (name, vec3(&numbers_in(value))),
            (["x0", "y0", "z0"][k], DVec3::AXES[k]),
            "{}",
            ex.summary
        );
        // The other column that turns, typed for this one, is named as that column.
        let axis = (0..3)
            .find(|&c| r.col(c).abs_diff_eq(DVec3::AXES[c], 1e-12))
            .unwrap();
        let other = 3 - axis - k;
        let v = (ex.check)(&[numbers(&r.col(other).to_array())]);
        let said = format!(
            "That is column {}, the image of {}",
            other + 1,
            ["x0", "y0", "z0"][other]
        );
        // At ±45° that column is also the row: then the row is named first, and it as well.
        assert!(
            v.message.contains(&said) || v.message.contains("the other column that turns gives"),
            "{}: {}",
            ex.summary,
            v.message
        );
        vec![numbers(&r.col(k).to_array())]
    });
    each(l, "where does M send v?", |ex, q| {
        let r = named_turn(between(q, "M = ", " is below"));
        assert!(
            given_matrix(ex, 0).abs_diff_eq(r, 1e-12),
            "{}: shows M",
            ex.summary
        );
        let v = vec3(&numbers_in(between(q, "v = (", ")")));
        vec![numbers(&(r * v).to_array())]
    });
    each(l, "which axis and angle?", |ex, _| {
        let (axis, angle) = DQuat::from_mat3(&given_matrix(ex, 0)).to_axis_angle();
        let (i, _) = axis
            .to_array()
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .unwrap();
        let sign = axis[i].signum();
        // The solution reads cos θ and sin θ from the column of the next basis vector round,
        // and −θ is told where sin θ is: both as the matrix shown has them.
        let m = given_matrix(ex, 0);
        let (next, last) = ((i + 1) % 3, (i + 2) % 3);
        let said = ex.solution.join(" ");
        let column = parse_shown(between(&said, "its image (column ", ")")) as usize - 1;
        let (c, s) = (
            parse_shown(between(&said, "has cos θ = ", " and")),
            parse_shown(between(&said, "sin θ = ", ". ")),
        );
        assert_eq!(column, next, "{}: {said}", ex.summary);
        assert!(
            (m.col(next)[next] - c).abs() < 6e-4 && (m.col(next)[last] - s).abs() < 6e-4,
            "{}: {said}",
            ex.summary
        );
        let back = (ex.check)(&[
            choice(ex, ["x", "y", "z"][i]),
            numbers(&[-sign * angle.to_degrees()]),
        ]);
        let entry = parse_shown(between(&back.message, "its entry ", " is")) as usize - 1;
        assert_eq!(entry, last, "{}: {}", ex.summary, back.message);
        vec![
            choice(ex, ["x", "y", "z"][i]),
            numbers(&[sign * angle.to_degrees()]),
        ]
    });
    each(l, "A then B", |ex, q| {
        let (a, b) = (
            named_turn(between(q, "A = ", " and B")),
            named_turn(between(q, "B = ", " are below")),
        );
        assert!(
            given_matrix(ex, 0).abs_diff_eq(a, 1e-12) && given_matrix(ex, 1).abs_diff_eq(b, 1e-12),
            "{}: shows A and B as named",
            ex.summary
        );
        rows(b * a)
    });
    each(l, "the inverse", |ex, q| {
        let named = between(q, "R = ", " is below");
        let (an, bn) = named.split_once('·').expect("R = A·B");
        let r = named_turn(an) * named_turn(bn);
        let shown = given_matrix(ex, 0);
        assert!(shown.abs_diff_eq(r, 1e-12), "{}: shows R", ex.summary);
        // The turns the solution and the same-order slip's verdict name undo R, backwards.
        let product = |names: &str| {
            let (x, y) = names.split_once('·').expect("X·Y");
            named_turn(x) * named_turn(y)
        };
        let said = ex.solution.join(" ");
        let undo = product(between(&said, "It is also ", ":"));
        assert!(
            undo.abs_diff_eq(shown.inverse(), 1e-12),
            "{}: {said}",
            ex.summary
        );
        let (x, y) = (named_turn(an), named_turn(bn));
        let same_order = x.transpose() * y.transpose();
        let v = (ex.check)(&rows(same_order));
        assert!(
            product(between(&v.message, "That is ", ":")).abs_diff_eq(same_order, 1e-12)
                && product(between(&v.message, "B⁻¹ A⁻¹ = ", ".")).abs_diff_eq(undo, 1e-12),
            "{}: {}",
            ex.summary,
            v.message
        );
        rows(shown.inverse())
    });
}

// ---------------------------------------------------------------------------------------------
// §2.3 and §2.4

#[test]
fn euler_angles_mark_what_they_show() {
    let l = "euler-angles";
    each(l, "match the ghost", |ex, q| {
        assert!(q.contains("intrinsic ZYX, R = Rz(yaw)·Ry(roll)·Rx(pitch)"));
        let ghost = ex.ghost.as_ref().expect("a figure");
        let target = DQuat::from(ghost(&[]).0);
        vec![numbers(&glam_angles(target, "ZYX", true))]
    });
    each(l, "matrix to angles", |ex, q| {
        let order = order_in(q);
        // The field says which angle goes where: about Z, Y, X for ZYX.
        let Input::Numbers { label, .. } = &ex.inputs[0] else {
            panic!("{}: three numbers", ex.summary)
        };
        let letters: Vec<String> = order.chars().map(String::from).collect();
        assert!(
            label.contains(&format!("about {}", letters.join(", "))),
            "{}: {label}",
            ex.summary
        );
        let m = given_matrix(ex, 0);
        let target = DQuat::from_mat3(&m);
        // The solution's first step: row l0, column l2 of M is ±sin t2, as M has it.
        let said = ex.solution.join(" ");
        let (entry, t2) = (
            parse_shown(between(&said, "sin t2 = ", ":")),
            parse_shown(between(&said, ": t2 = ", "°")),
        );
        let axis = |c: char| "XYZ".find(c).unwrap();
        let (row, col) = (
            axis(letters[0].chars().next().unwrap()),
            axis(letters[2].chars().next().unwrap()),
        );
        let sign = if said.contains("is −sin t2") {
            -1.0
        } else {
            1.0
        };
        assert!(
            (m.col(col)[row] - entry).abs() < 6e-4
                && (sign * t2.to_radians().sin() - entry).abs() < 6e-4,
            "{}: {said}",
            ex.summary
        );
        vec![numbers(&glam_angles(target, &order, true))]
    });
    each(l, "which order is which?", |ex, q| {
        let turns = between(q, "turns, ", ", applied");
        let z = parse_shown(between(turns, "z by ", "°"));
        let y = parse_shown(between(turns, "y by ", "°"));
        let x = parse_shown(between(turns, "x by ", "°"));
        let zyx = glam_rot_axis('z', z) * glam_rot_axis('y', y) * glam_rot_axis('x', x);
        let xyz = glam_rot_axis('x', x) * glam_rot_axis('y', y) * glam_rot_axis('z', z);
        let (a, b) = (printed_matrix(ex, 0), printed_matrix(ex, 1));
        let a_is_zyx = a.abs_diff_eq(zyx, 6e-4) && b.abs_diff_eq(xyz, 6e-4);
        let b_is_zyx = b.abs_diff_eq(zyx, 6e-4) && a.abs_diff_eq(xyz, 6e-4);
        assert!(
            a_is_zyx != b_is_zyx,
            "{}: A and B are the two orders",
            ex.summary
        );
        // The solution tells them apart by their third rows: those differ.
        assert!(
            (zyx.row(2) - xyz.row(2)).abs().max_element() > 0.05,
            "{}: the third rows are alike",
            ex.summary
        );
        vec![choice(
            ex,
            if a_is_zyx {
                "A is ZYX, B is XYZ"
            } else {
                "A is XYZ, B is ZYX"
            },
        )]
    });
}

#[test]
fn gimbal_lock_marks_what_it_shows() {
    let l = "gimbal-lock";
    let proper = |order: &str| order[..1] == order[2..];
    each(l, "lock it", |_, q| {
        let order = order_in(q);
        // The middle angle at its lock, by hand: 90° for Tait–Bryan, 0° for proper Euler.
        let lock = if proper(&order) { 0.0 } else { 90.0 };
        let (t1, t3) = if q.contains("Keep t1") {
            (
                parse_shown(between(q, "Keep t1 = ", "°")),
                parse_shown(between(q, "and t3 = ", "°")),
            )
        } else {
            (25.0, -35.0)
        };
        vec![numbers(&[t1, lock, t3])]
    });
    each(l, "which angles couple?", |ex, q| {
        let order: Vec<char> = order_in(q).chars().collect();
        let t = numbers_in(between(q, "t = (", ")"));
        // t1 turns about the fixed first axis; t3 about the third, carried by the first two.
        let u0 = unit(order[0]);
        let u2 = glam_rot_axis(order[0], t[0]) * glam_rot_axis(order[1], t[1]) * unit(order[2]);
        let it = if u0.cross(u2).length() > 1e-9 {
            "none: it is not locked"
        } else if u0.dot(u2) > 0.0 {
            "1st and 3rd, by their sum"
        } else {
            "1st and 3rd, by their difference"
        };
        vec![choice(ex, it)]
    });
    each(l, "leave the lock", |ex, q| {
        let order = order_in(q);
        let target = DQuat::from_mat3(&given_matrix(ex, 0));
        let ghost = ex.ghost.as_ref().expect("a figure");
        assert!(
            off_deg(DQuat::from(ghost(&[]).0), target) < 1e-9,
            "{}: the figure's target is the matrix's",
            ex.summary
        );
        vec![numbers(&glam_angles(target, &order, true))]
    });
    each(l, "angles at a lock", |ex, q| {
        let order = order_in(q);
        let target = DQuat::from_mat3(&given_matrix(ex, 0));
        let t = glam_angles(target, &order, true);
        assert!(off_deg(glam_quat(&order, true, &t), target) < 1e-6);
        vec![numbers(&t)]
    });
}

// ---------------------------------------------------------------------------------------------
// §3.1–3.3 and §3.4

/// ±1, ±i, ±j, ±k by name (`−j` or `(−j)`), as glam's quaternions.
fn named_unit(name: &str) -> DQuat {
    let name = name.trim().trim_start_matches('(').trim_end_matches(')');
    let (sign, u) = match name.strip_prefix('−') {
        Some(u) => (-1.0, u),
        None => (1.0, name),
    };
    let q = match u {
        "1" => DQuat::IDENTITY,
        "i" => DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0),
        "j" => DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0),
        "k" => DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0),
        other => panic!("not a unit: {other}"),
    };
    q * sign
}

/// The name of a product of units: ±1, ±i, ±j or ±k.
fn unit_name(q: DQuat) -> String {
    ["1", "i", "j", "k"]
        .into_iter()
        .find_map(|n| {
            let d = q.dot(named_unit(n));
            (d.abs() > 0.5).then(|| {
                if d > 0.0 {
                    n.to_owned()
                } else {
                    format!("−{n}")
                }
            })
        })
        .expect("a unit")
}

#[test]
fn quaternions_mark_what_they_show() {
    let l = "quaternions";
    each(l, "fill the table", |ex, q| {
        if q.contains("Work out the product ") {
            let written = between(q, "Work out the product ", " with");
            let product = written
                .split('·')
                .map(named_unit)
                .fold(DQuat::IDENTITY, |p, u| p * u);
            return vec![choice(ex, &unit_name(product))];
        }
        // Every cell the table shows is Hamilton's product, row × column.
        let lines: Vec<&str> = q.lines().skip(2).collect();
        for (row, line) in ["i", "j", "k"].iter().zip(&lines) {
            let cells: Vec<&str> = line.split('|').nth(1).unwrap().split_whitespace().collect();
            for (col, cell) in ["i", "j", "k"].iter().zip(cells) {
                if cell != "?" && cell != "…" {
                    assert_eq!(
                        cell,
                        unit_name(named_unit(row) * named_unit(col)),
                        "{}: cell {row}·{col}",
                        ex.summary
                    );
                }
            }
        }
        let (a, b) = between(q, "what is ", "?").split_once('·').unwrap();
        // The ? is in row a, column b; hidden as "…" is exactly what gives it away: the mirror
        // cell b·a, or for a square the other two squares. Everything else is shown.
        let units = ["i", "j", "k"];
        for (row, line) in units.iter().zip(&lines) {
            let cells: Vec<&str> = line.split('|').nth(1).unwrap().split_whitespace().collect();
            for (col, cell) in units.iter().zip(cells) {
                let want = if (*row, *col) == (a, b) {
                    "?"
                } else if (*row, *col) == (b, a) || (a == b && row == col) {
                    "…"
                } else {
                    // Shown: its value is Hamilton's product, checked above.
                    assert!(!["?", "…"].contains(&cell), "{}: {row}·{col}", ex.summary);
                    continue;
                };
                assert_eq!(cell, want, "{}: cell {row}·{col}", ex.summary);
            }
        }
        let right = unit_name(named_unit(a) * named_unit(b));
        // The solution's rule, by hand: forwards round i → j → k → i gives +, backwards −.
        let forwards = ["ij", "jk", "ki"].contains(&format!("{a}{b}").as_str());
        let rule = if a == b {
            "squared is −1"
        } else if forwards {
            "is forwards round the cycle"
        } else {
            "is backwards round the cycle"
        };
        assert!(
            ex.solution[0].contains(rule),
            "{}: {:?}",
            ex.summary,
            ex.solution
        );
        assert_eq!(ex.solution[1], format!("So {a}·{b} = {right}."));
        vec![choice(ex, &right)]
    });
    each(l, "multiply", |ex, _| {
        vec![wxyz(shown_quat(ex, "q1") * shown_quat(ex, "q2"))]
    });
    each(l, "conjugate, norm, inverse", |ex, q| {
        let shown = shown_quat(ex, "q");
        if q.contains("conjugate q*") {
            vec![wxyz(shown.conjugate())]
        } else if q.contains("norm |q|") {
            vec![numbers(&[shown.length()])]
        } else {
            assert!(q.contains("inverse q⁻¹"), "{q}");
            // glam's inverse is the conjugate (it assumes a unit q): divide by |q|² by hand.
            vec![wxyz(shown.conjugate() / shown.length_squared())]
        }
    });
}

/// A turn as the question names it, `a turn by 90° about (0, 0, 1)`.
fn named_quat_turn(text: &str) -> DQuat {
    let deg = parse_shown(between(text, "a turn by ", "°"));
    let axis = vec3(&numbers_in(between(text, "about (", ")")));
    DQuat::from_axis_angle(axis.normalize(), deg.to_radians())
}

fn same_rotation(a: DQuat, b: DQuat) -> bool {
    a.abs_diff_eq(b, 1e-3) || a.abs_diff_eq(-b, 1e-3)
}

#[test]
fn rotating_vectors_mark_what_they_show() {
    let l = "rotating-vectors";
    each(l, "build q", |_, q| {
        let theta = parse_shown(between(q, "θ = ", "°"));
        let axis = vec3(&numbers_in(between(q, "axis a = (", ")")));
        vec![wxyz(DQuat::from_axis_angle(
            axis.normalize(),
            theta.to_radians(),
        ))]
    });
    each(l, "predict q p q*", |ex, q| {
        let v = vec3(&numbers_in(between(q, "v = (", ")")));
        vec![numbers(&(shown_quat(ex, "q") * v).to_array())]
    });
    each(l, "axis and angle of q", |ex, _| {
        let (axis, angle) = shown_quat(ex, "q").to_axis_angle();
        vec![numbers(&axis.to_array()), numbers(&[angle.to_degrees()])]
    });
    each(l, "q₁ then q₂", |ex, q| {
        let (q1, q2) = (shown_quat(ex, "q₁"), shown_quat(ex, "q₂"));
        assert!(
            same_rotation(q1, named_quat_turn(between(q, "q₁ is ", " and q₂")))
                && same_rotation(q2, named_quat_turn(between(q, "q₂ is ", " (both"))),
            "{}: shows q₁ and q₂ as named",
            ex.summary
        );
        vec![wxyz(q2 * q1)]
    });
    each(l, "q ↔ matrix", |ex, _| {
        if ex.given.iter().any(|g| matches!(g, Given::Matrix3(_))) {
            vec![wxyz(DQuat::from_mat3(&given_matrix(ex, 0)))]
        } else {
            rows(DMat3::from_quat(shown_quat(ex, "q")))
        }
    });
    each(l, "axis–angle → matrix", |_, q| {
        let deg = parse_shown(between(q, "θ = ", "°"));
        let u = vec3(&numbers_in(between(q, "û = (", ")")));
        rows(DMat3::from_axis_angle(u.normalize(), deg.to_radians()))
    });
    each(l, "q p, then (q p) q*", |ex, q| {
        let v = vec3(&numbers_in(between(q, "Rotate v = (", ")")));
        let rot = quat_from_text(between(q, "by q = ", " (a turn"));
        assert!(
            same_rotation(rot, named_quat_turn(&q[q.find("(a turn by ").unwrap()..])),
            "{}: q is the turn named",
            ex.summary
        );
        let p = DQuat::from_xyzw(v.x, v.y, v.z, 0.0);
        vec![wxyz(rot * p), wxyz(rot * p * rot.conjugate())]
    });
}

// ---------------------------------------------------------------------------------------------
// §3.5 and §4: counts shown, checked against the counts written out by hand

/// The line shown that starts with `start`, as (×, +): `M v: 9 ×, 6 + per point`.
fn shown_counts(ex: &Exercise, start: &str) -> (u64, u64) {
    let line = shown_text(ex)
        .lines()
        .find(|l| l.starts_with(start))
        .unwrap_or_else(|| panic!("{}: no {start:?} shown", ex.summary))
        .to_owned();
    let mul = between(&line, ": ", " ×").trim().parse().unwrap();
    let add = line
        .split_once("×, ")
        .and_then(|(_, rest)| rest.split(" +").next())
        .map_or(0, |n| n.trim().parse().unwrap_or(0));
    (mul, add)
}

#[test]
fn cost_marks_what_it_shows() {
    let l = "cost";
    each(l, "count per point", |_, q| {
        if q.contains("goes through k = ") {
            let k: u64 = between(q, "k = ", " rotations").parse().unwrap();
            let times = |(m, a): (u64, u64), n: u64| (m * n, a * n);
            let plus = |x: (u64, u64), y: (u64, u64)| (x.0 + y.0, x.1 + y.1);
            let total = if q.contains("as k matrices, each applied") {
                times(MATRIX_VECTOR, k)
            } else if q.contains("each applied in turn literally") {
                times(LITERAL, k)
            } else if q.contains("each applied in turn with the optimized formula") {
                times(OPTIMIZED, k)
            } else if q.contains("as k matrices multiplied together first") {
                plus(times(MAT_MAT, k - 1), MATRIX_VECTOR)
            } else {
                assert!(
                    q.contains("as k unit quaternions multiplied together first"),
                    "{q}"
                );
                plus(times(HAMILTON, k - 1), OPTIMIZED)
            };
            return vec![pair(total)];
        }
        vec![pair(if q.contains("is then M v") {
            MATRIX_VECTOR
        } else if q.contains("literally, r = q p q*") {
            LITERAL
        } else {
            assert!(q.contains("the optimized quaternion formula"), "{q}");
            OPTIMIZED
        })]
    });
    each(l, "N points", |ex, q| {
        let n: u64 = between(q, "N = ", " points").parse().unwrap();
        assert_eq!(shown_counts(ex, "optimized q:").0, OPTIMIZED.0);
        assert_eq!(shown_counts(ex, "M v:").0, MATRIX_VECTOR.0);
        assert_eq!(shown_counts(ex, "q → M:").0, TO_MATRIX.0);
        vec![one(n * OPTIMIZED.0), one(TO_MATRIX.0 + n * MATRIX_VECTOR.0)]
    });
    each(l, "break-even", |ex, q| {
        let conv = if q.contains("factored form") {
            TO_MATRIX_FACTORED
        } else {
            assert!(q.contains("the §3.4 unit form"), "{q}");
            TO_MATRIX
        };
        assert_eq!(shown_counts(ex, "optimized q:"), OPTIMIZED);
        assert_eq!(shown_counts(ex, "M v:"), MATRIX_VECTOR);
        assert_eq!(shown_counts(ex, "q → M:"), conv);
        let (w, a) = if q.contains("multiplications and additions together") {
            (1, 1)
        } else if q.contains("multiplications only") {
            (1, 0)
        } else if q.contains("additions only") {
            (0, 1)
        } else {
            (
                between(q, "a multiplication as ", " cycles")
                    .parse()
                    .unwrap(),
                between(q, "an addition as ", ",").parse().unwrap(),
            )
        };
        let of = |(m, add): (u64, u64)| w * m + a * add;
        let (k, m, qq) = (of(conv), of(MATRIX_VECTOR), of(OPTIMIZED));
        // Counted up: the first N at which the matrix route costs fewer.
        let n = (1..10_000).find(|n| k + n * m < n * qq).unwrap();
        vec![one(n)]
    });
}

/// The numbers one orientation keeps and the counts of §4's table, by hand.
fn numbers_kept(form: &str) -> u64 {
    if form.contains("Euler") {
        3
    } else if form.contains("matrix") {
        9
    } else {
        assert!(
            form.contains("axis") || form.contains("quaternion"),
            "{form}"
        );
        4
    }
}

#[test]
fn conclusion_marks_what_it_shows() {
    let l = "conclusion";
    each(l, "memory", |_, q| {
        let n: u64 = between(q, "keeps ", " orientations").parse().unwrap();
        let form = between(q, "each as ", " in f");
        let bytes = if q.contains("in f64") { 8 } else { 4 };
        vec![one(n * numbers_kept(form) * bytes)]
    });
    each(l, "many points", |ex, q| {
        let n: u64 = between(q, "", " points are turned").parse().unwrap();
        let form = between(q, "kept as ", ". Its matrix");
        // Building M: 14 × from three angles (closed form), 18 × from a quaternion.
        let build = if form.contains("Euler") { 14 } else { 18 };
        assert!(
            shown_text(ex).contains(&format!("building M: {build} ×;  M v: 9 × per point")),
            "{}",
            ex.summary
        );
        vec![one(build + 9 * n)]
    });
    each(l, "many turns", |ex, q| {
        let turns: u64 = between(q, "(K = ", ")").parse().unwrap();
        let form = between(q, "each kept as ", ", are");
        let per = if form.contains("matrix") { 27 } else { 16 };
        assert!(
            shown_text(ex).contains(&format!("composing two: {per} ×")),
            "{}",
            ex.summary
        );
        vec![one((turns - 1) * per)]
    });
}

// ---------------------------------------------------------------------------------------------
// §3.6 and §3.7

#[test]
fn usability_and_slerp_mark_what_they_show() {
    each("usability", "Arcball angle", |_, q| {
        // The turn is twice the arc.
        vec![numbers(&[if q.contains("an arc of ") {
            2.0 * parse_shown(between(q, "an arc of ", "°"))
        } else {
            parse_shown(between(q, "turn by ", "°")) / 2.0
        }])]
    });
    each("usability", "quaternion slider", |_, q| {
        let parts = numbers_in(between(q, "q = (", ")"));
        let names = ["w", "x", "y", "z"];
        let at = |name: &str| names.iter().position(|n| *n == name).unwrap();
        let moved = at(between(q, "move the ", " slider"));
        let value = parse_shown(between(q, "slider to ", ";"));
        let asked = at(between(q, "What does ", " become"));
        // The other three keep their proportions and share 1 − v².
        let rest: f64 = (0..4)
            .filter(|&k| k != moved)
            .map(|k| parts[k].powi(2))
            .sum();
        vec![numbers(&[
            parts[asked] * ((1.0 - value * value) / rest).sqrt()
        ])]
    });
    each("usability", "one Euler slider?", |ex, q| {
        let axis = vec3(&numbers_in(between(q, "about (", ")")));
        let sliders = [
            (DVec3::Z, "the yaw (about z) slider alone"),
            (DVec3::Y, "the pitch (about y) slider alone"),
            (DVec3::X, "the roll (about x) slider alone"),
        ];
        let it = sliders
            .iter()
            .find(|(a, _)| axis.normalize().dot(*a).abs() > 0.9999)
            .map_or("no single slider: it takes two", |(_, s)| s);
        vec![choice(ex, it)]
    });
    each("slerp", "the midpoint", |ex, q| {
        let t = parse_shown(between(q, "at t = ", " is"));
        let qb = shown_quat(ex, "q_b");
        let (_, angle) = DQuat::IDENTITY.slerp(qb, t).to_axis_angle();
        vec![numbers(&[angle.to_degrees()])]
    });
}
