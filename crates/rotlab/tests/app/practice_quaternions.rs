//! The practice exercises of §3.1–3.7 (quaternions, rotating vectors, cost, slerp): for every
//! kind and exercises 0..200, the answer computed independently — with glam, or from counts
//! written out by hand — is accepted, and a known mistake is refused with its own reason.
//! Each exercise's parameters are read back from its `summary`.

use std::collections::{BTreeSet, HashMap};

use crate::common::{between, choice, kinds, parse_shown, quat_from_text, shown_quat};
use glam::{DQuat, DVec3, EulerRot};
use rotlab::practice::{Answer, Exercise, Input, Kind, Verdict, NICE_FIRST};

/// The first exercises (nice parameters) and many later ones (finer grids).
const NUMBERS: std::ops::Range<u64> = 0..200;

/// The kind of `lesson` called `name`, with its index.
fn kind(lesson: &str, name: &str) -> (usize, &'static Kind) {
    kinds(lesson)
        .iter()
        .enumerate()
        .find(|(_, k)| k.name == name)
        .unwrap_or_else(|| panic!("{lesson} has no kind {name:?}"))
}

/// `key=value` pairs of a summary.
fn params(ex: &Exercise) -> HashMap<String, String> {
    ex.summary
        .split_whitespace()
        .filter_map(|kv| kv.split_once('='))
        .map(|(k, v)| (k.to_owned(), v.to_owned()))
        .collect()
}

fn nums(s: &str) -> Vec<f64> {
    s.split(',')
        .map(|x| x.parse().unwrap_or_else(|_| panic!("not a number: {x}")))
        .collect()
}

fn num(p: &HashMap<String, String>, key: &str) -> f64 {
    nums(&p[key])[0]
}

/// `[w, x, y, z]` (glam stores x, y, z, w).
fn wxyz(q: DQuat) -> Vec<f64> {
    vec![q.w, q.x, q.y, q.z]
}

fn quat(v: &[f64]) -> DQuat {
    DQuat::from_xyzw(v[1], v[2], v[3], v[0])
}

fn vec3(v: &[f64]) -> DVec3 {
    DVec3::new(v[0], v[1], v[2])
}

fn check(ex: &Exercise, answers: &[Answer]) -> Verdict {
    (ex.check)(answers)
}

fn numbers(v: Vec<f64>) -> Answer {
    Answer::Numbers(v)
}

fn accepted(ex: &Exercise, answers: &[Answer]) {
    let v = check(ex, answers);
    assert!(
        v.correct,
        "{}: {answers:?} refused: {}",
        ex.summary, v.message
    );
}

fn refused(ex: &Exercise, answers: &[Answer], phrase: &str) {
    let v = check(ex, answers);
    assert!(!v.correct, "{}: {answers:?} accepted", ex.summary);
    assert!(
        v.message.contains(phrase),
        "{}: {answers:?}: {:?} lacks {phrase:?}",
        ex.summary,
        v.message
    );
}

/// Refused as the mistake whose message has `phrase`, or as one that gives the same answer as
/// another, named `name` in the verdict's "… give the same answer" sentence.
fn refused_as(ex: &Exercise, answers: &[Answer], phrase: &str, name: &str) {
    let v = check(ex, answers);
    assert!(!v.correct, "{}: {answers:?} accepted", ex.summary);
    assert!(
        v.message.contains(phrase) || v.message.contains(name),
        "{}: {answers:?}: {:?} lacks {phrase:?} and {name:?}",
        ex.summary,
        v.message
    );
}

/// Every exercise of a kind for the numbers in [`NUMBERS`].
fn each(lesson: &str, name: &str, mut f: impl FnMut(&Exercise, &HashMap<String, String>)) {
    each_numbered(lesson, name, |_, ex, p| f(ex, p));
}

/// [`each`], with each exercise's number: the first [`NICE_FIRST`] draw nice parameters.
fn each_numbered(
    lesson: &str,
    name: &str,
    mut f: impl FnMut(u64, &Exercise, &HashMap<String, String>),
) {
    let (index, k) = kind(lesson, name);
    for number in NUMBERS {
        let ex = k.exercise(lesson, index, number);
        assert!(!ex.hint.is_empty() && !ex.solution.is_empty() && !ex.tolerance.is_empty());
        f(number, &ex, &params(&ex));
    }
}

// ---------------------------------------------------------------------------------------------
// §3.1–3.3 quaternions

#[test]
fn quaternions_fill_the_table() {
    // Hamilton's rules, written out: ij = k, jk = i, ki = j, the reverses negated, squares −1.
    let table: HashMap<(&str, &str), &str> = [
        (("i", "i"), "−1"),
        (("j", "j"), "−1"),
        (("k", "k"), "−1"),
        (("i", "j"), "k"),
        (("j", "k"), "i"),
        (("k", "i"), "j"),
        (("j", "i"), "−k"),
        (("k", "j"), "−i"),
        (("i", "k"), "−j"),
    ]
    .into_iter()
    .collect();
    let mut seen = (0, 0, 0);
    // ±1, ±i, ±j, ±k as glam's quaternions, by name.
    let unit = |name: &str| {
        let (sign, u) = match name.strip_prefix('−') {
            Some(u) => (-1.0, u),
            None => (1.0, name),
        };
        let q = match u {
            "i" => DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0),
            "j" => DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0),
            "k" => DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0),
            other => panic!("not a unit: {other}"),
        };
        q * sign
    };
    let name_of = |q: DQuat| {
        let names = [
            ("1", DQuat::IDENTITY),
            ("i", unit("i")),
            ("j", unit("j")),
            ("k", unit("k")),
        ];
        let (name, u) = names.iter().find(|(_, u)| q.dot(*u).abs() > 0.5).unwrap();
        if q.dot(*u) > 0.0 {
            (*name).to_owned()
        } else {
            format!("−{name}")
        }
    };
    each("quaternions", "fill the table", |ex, p| {
        if let Some(product) = p.get("product") {
            // A product of three signed units, worked by glam left to right.
            seen.2 += 1;
            let factors: Vec<DQuat> = product.split(',').map(unit).collect();
            let right = name_of(factors[0] * factors[1] * factors[2]);
            accepted(ex, &[choice(ex, &right)]);
            let backwards = name_of(factors[2] * factors[1] * factors[0]);
            if backwards != right {
                refused(ex, &[choice(ex, &backwards)], "reverse order");
            }
            // The minus signs left out: the product of the bare units, by glam.
            let minuses = product.matches('−').count();
            let bare: Vec<DQuat> = product
                .split(',')
                .map(|u| unit(u.trim_start_matches('−')))
                .collect();
            let signless = name_of(bare[0] * bare[1] * bare[2]);
            if signless != right {
                let plural = if minuses == 1 { "" } else { "s" };
                refused(
                    ex,
                    &[choice(ex, &signless)],
                    &format!("leaves out the {minuses} minus sign{plural}"),
                );
            }
            // Any other pick is told to work it left to right, and no slip is named.
            let other = ["1", "−1", "i", "−i", "j", "−j", "k", "−k"]
                .into_iter()
                .find(|c| ![&right, &backwards, &signless].contains(&&c.to_string()))
                .expect("a pick no slip gives");
            let v = check(ex, &[choice(ex, other)]);
            assert!(
                !v.correct && v.message.contains("work it left to right"),
                "{}: {other}: {}",
                ex.summary,
                v.message
            );
            return;
        }
        let (r, c) = (p["row"].as_str(), p["col"].as_str());
        let Input::Choice { label, .. } = &ex.inputs[0] else {
            panic!("{}: a choice", ex.summary)
        };
        assert_eq!(*label, format!("{r}·{c} ="), "{}", ex.summary);
        accepted(ex, &[choice(ex, table[&(r, c)])]);
        if r == c {
            seen.0 += 1;
            refused(ex, &[choice(ex, "1")], "each unit squared is −1");
            refused(
                ex,
                &[choice(ex, "−k")],
                "A unit times itself is a real number",
            );
        } else {
            seen.1 += 1;
            refused(
                ex,
                &[choice(ex, table[&(c, r)])],
                "the table is read row × column and quaternions do not commute",
            );
            // Other wrong picks are not called the reverse order: a real number, or a factor.
            for real in ["1", "−1"] {
                refused(ex, &[choice(ex, real)], "never real");
            }
            refused(ex, &[choice(ex, r)], &format!("not {r} or {c}"));
        }
    });
    assert!(seen.0 > 0, "no square among the exercises");
    assert!(seen.1 > 0, "no off-diagonal cell among the exercises");
    assert!(seen.2 > 100, "only {} products of three units", seen.2);
}

#[test]
fn quaternions_multiply() {
    each("quaternions", "multiply", |ex, p| {
        let (q1, q2) = (quat(&nums(&p["q1"])), quat(&nums(&p["q2"])));
        accepted(ex, &[numbers(wxyz(q1 * q2))]);
        refused(ex, &[numbers(wxyz(q2 * q1))], "wrong order");
        let mut plus_dot = wxyz(q1 * q2);
        plus_dot[0] = q1.w * q2.w + q1.xyz().dot(q2.xyz());
        if q1.xyz().dot(q2.xyz()) != 0.0 {
            refused(
                ex,
                &[numbers(plus_dot)],
                "the dot product counts negatively",
            );
        }
        let by_part = [q1.w * q2.w, q1.x * q2.x, q1.y * q2.y, q1.z * q2.z];
        refused(ex, &[numbers(by_part.to_vec())], "component by component");
    });
}

/// Euclid's greatest common divisor.
fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

#[test]
fn quaternions_conjugate_norm_inverse() {
    let mut asked = HashMap::new();
    each("quaternions", "conjugate, norm, inverse", |ex, p| {
        let q = quat(&nums(&p["q"]));
        *asked.entry(p["ask"].clone()).or_insert(0) += 1;
        match p["ask"].as_str() {
            "conjugate" => {
                accepted(ex, &[numbers(wxyz(q.conjugate()))]);
                // A pure q (w = 0) has q* = −q: then −q is the answer itself.
                if q.w != 0.0 {
                    refused(ex, &[numbers(wxyz(-q))], "That is −q");
                }
            }
            "norm" => {
                accepted(ex, &[numbers(vec![q.length()])]);
                let n2 = q.length_squared();
                refused(ex, &[numbers(vec![n2])], "That is |q|²");
                // The solution: the squares written out, a negative part in brackets, and the
                // root whole where |q|² is a square.
                let squares: Vec<String> = wxyz(q)
                    .iter()
                    .map(|&v| {
                        if v < 0.0 {
                            format!("(−{})²", -v)
                        } else {
                            format!("{v}²")
                        }
                    })
                    .collect();
                assert_eq!(
                    ex.solution[0],
                    format!("|q|² = q q* = {} = {n2}.", squares.join(" + "))
                );
                let root = n2.sqrt();
                if root == root.round() {
                    assert_eq!(ex.solution[1], format!("|q| = √{n2} = {root}."));
                } else {
                    assert!(ex.solution[1].starts_with(&format!("|q| = √{n2}, about ")));
                }
                // Sums in place of the root of the squares.
                let parts = wxyz(q);
                let sizes: f64 = parts.iter().map(|v| v.abs()).sum();
                let sum: f64 = parts.iter().sum();
                // With no negative part the two sums are one slip, named once.
                let parts_name = if sum == sizes {
                    "adding the sizes"
                } else {
                    "adding the parts"
                };
                for (slip, name) in [(sizes, "adding the sizes"), (sum, parts_name)] {
                    if (slip - root).abs() > 0.01 {
                        refused_as(ex, &[numbers(vec![slip])], "not their sum", name);
                    }
                }
                // Anything else is told how far it is from |q|.
                let off = root + 0.5;
                if [n2, sizes, sum].iter().all(|s| (s - off).abs() > 0.01) {
                    refused(ex, &[numbers(vec![off])], "is 0.500 away from |q|");
                }
            }
            "inverse" => {
                // glam's inverse assumes a unit quaternion (it is the conjugate): divide by |q|².
                let inverse = q.conjugate() / q.length_squared();
                accepted(ex, &[numbers(wxyz(inverse))]);
                // The solution ends on q⁻¹'s parts as fractions in lowest terms.
                let listed = between(&ex.solution[2], "= [", "]");
                let parts: Vec<&str> = listed.split(", ").collect();
                assert_eq!(parts.len(), 4, "{}: {listed}", ex.summary);
                for (text, want) in parts.iter().zip(wxyz(inverse)) {
                    assert!(
                        (parse_shown(text) - want).abs() < 1e-12,
                        "{}: {listed}",
                        ex.summary
                    );
                    if let Some((n, d)) = text.trim_start_matches('−').split_once('/') {
                        let (n, d): (u64, u64) = (n.parse().unwrap(), d.parse().unwrap());
                        assert!(d > 1 && gcd(n, d) == 1, "{}: {text}", ex.summary);
                    }
                }
                refused(
                    ex,
                    &[numbers(wxyz(q.conjugate()))],
                    "you forgot to divide by |q|²",
                );
            }
            other => panic!("unknown ask {other}"),
        }
    });
    assert_eq!(asked.len(), 3, "all three asked in 20: {asked:?}");
}

// ---------------------------------------------------------------------------------------------
// §3.4 rotating vectors

#[test]
fn rotating_vectors_build_q() {
    // Later angles: multiples of 10° from 30° to 180° in size, either way round; some axes
    // are a coordinate axis of length 2, to be normalised.
    let (mut signs, mut long_axes) = ([0, 0], 0);
    each_numbered("rotating-vectors", "build q", |number, ex, p| {
        let axis = vec3(&nums(&p["axis"]));
        let theta = num(p, "angle");
        if number >= NICE_FIRST {
            assert!(
                theta % 10.0 == 0.0 && (30.0..=180.0).contains(&theta.abs()),
                "{}",
                ex.summary
            );
            signs[usize::from(theta < 0.0)] += 1;
        }
        if axis.length() == 2.0 && axis.abs().max_element() == 2.0 {
            long_axes += 1;
        }
        let q = DQuat::from_axis_angle(axis.normalize(), theta.to_radians());
        accepted(ex, &[numbers(wxyz(q))]);
        // The solution normalises the axis only where it has to.
        let unit_line = &ex.solution[0];
        if axis.length() == 1.0 {
            assert!(unit_line.contains("already a unit vector"), "{unit_line}");
        } else {
            assert!(
                unit_line.starts_with("Normalise the axis: |a| = "),
                "{unit_line}"
            );
        }
        let minus = check(ex, &[numbers(wxyz(-q))]);
        assert!(minus.correct, "{}: −q refused", ex.summary);
        assert!(
            minus
                .message
                .contains("−q is the same rotation: unit quaternions cover the rotations twice"),
            "{}",
            minus.message
        );
        let full = DQuat::from_axis_angle(axis.normalize(), (2.0 * theta).to_radians());
        refused(ex, &[numbers(wxyz(full))], "your q turns by 2θ");
        let radians = DQuat::from_axis_angle(axis.normalize(), theta);
        refused(ex, &[numbers(wxyz(radians))], "as radians");
        // A dropped sign: q*, the turn by −θ. At ±120° it is also −(the full angle's q), and
        // the verdict says it may be either; at 180° q* is −q, a right answer.
        if theta.abs() == 120.0 {
            refused(ex, &[numbers(wxyz(q.conjugate()))], "At θ = ");
            refused(ex, &[numbers(wxyz(q.conjugate()))], "gives the same answer");
        } else if theta.abs() != 180.0 {
            refused(ex, &[numbers(wxyz(q.conjugate()))], "turns by −θ");
        }
        if (axis.length() - 1.0).abs() > 1e-9 {
            let (s, c) = (theta / 2.0).to_radians().sin_cos();
            let raw = vec![c, axis.x * s, axis.y * s, axis.z * s];
            refused(ex, &[numbers(raw)], "normalise the axis first");
        }
        // cos and sin swapped, where that is no other answer (at ±90° they are equal).
        let (s, c) = (theta / 2.0).to_radians().sin_cos();
        let u = axis.normalize();
        let swapped = DQuat::from_xyzw(u.x * c, u.y * c, u.z * c, s);
        let others = [q, full, q.conjugate(), radians];
        if others
            .iter()
            .all(|o| !o.abs_diff_eq(swapped, 0.01) && !o.abs_diff_eq(-swapped, 0.01))
        {
            refused(ex, &[numbers(wxyz(swapped))], "cos and sin are swapped");
        }
        // No slip: 3q is no rotation quaternion; a turn 20° further is 20° away.
        refused(
            ex,
            &[numbers(wxyz(q * 3.0))],
            "not a unit quaternion (|q| = 3.000)",
        );
        let further = DQuat::from_axis_angle(u, (theta + 20.0).to_radians());
        // (Unless it is a slip's q too, within the check's 0.005 per entry.)
        let near = |a: DQuat, b: DQuat| a.abs_diff_eq(b, 0.005) || a.abs_diff_eq(-b, 0.005);
        if [full, q.conjugate(), radians, swapped]
            .iter()
            .all(|s| !near(further, *s))
        {
            refused(ex, &[numbers(wxyz(further))], "a rotation 20.0° away");
        }
    });
    assert!(
        signs.iter().all(|&n| n > 20),
        "later angles by sign: {signs:?}"
    );
    assert!(long_axes > 10, "{long_axes} axes of length 2");
}

#[test]
fn rotating_vectors_predict() {
    each("rotating-vectors", "predict q p q*", |ex, p| {
        let axis = vec3(&nums(&p["axis"])).normalize();
        let theta = num(p, "angle").to_radians();
        let v = vec3(&nums(&p["v"]));
        let q = DQuat::from_axis_angle(axis, theta);
        let r = q.mul_vec3(v);
        accepted(ex, &[numbers(r.to_array().to_vec())]);
        let back = q.conjugate().mul_vec3(v);
        let double = DQuat::from_axis_angle(axis, 2.0 * theta).mul_vec3(v);
        // Where two mistakes give one answer, both are named: at 120° the doubled angle is the
        // turn back; at 180° it is v unturned.
        if (double - v).length() < 0.005 {
            refused(ex, &[numbers(v.to_array().to_vec())], "v itself, unturned");
            refused(
                ex,
                &[numbers(v.to_array().to_vec())],
                "the doubled angle gives the same",
            );
        } else if (double - back).length() < 0.005 && (back - r).length() > 0.05 {
            refused(
                ex,
                &[numbers(double.to_array().to_vec())],
                "may be that instead",
            );
        }
        if (back - r).length() > 0.05 {
            refused(ex, &[numbers(back.to_array().to_vec())], "turned by −θ");
        } else {
            let half = DQuat::from_axis_angle(axis, theta / 2.0).mul_vec3(v);
            refused(
                ex,
                &[numbers(half.to_array().to_vec())],
                "holds half the angle",
            );
        }
    });
}

#[test]
fn rotating_vectors_axis_and_angle() {
    let mut later = BTreeSet::new();
    each_numbered(
        "rotating-vectors",
        "axis and angle of q",
        |number, ex, p| {
            let axis = vec3(&nums(&p["axis"])).normalize();
            let theta = num(p, "angle");
            let a = |v: DVec3| numbers(v.to_array().to_vec());
            let deg = |d: f64| numbers(vec![d]);
            accepted(ex, &[a(axis), deg(theta)]);
            for (other, d) in [
                (-axis, -theta),
                (-axis, 360.0 - theta),
                (axis, theta - 360.0),
            ] {
                let v = check(ex, &[a(other), deg(d)]);
                assert!(v.correct, "{}: ({other}, {d}) refused", ex.summary);
                assert!(v.message.contains("The same rotation"), "{}", v.message);
            }
            refused(ex, &[a(axis), deg(theta / 2.0)], "That is θ/2");
            // An axis of another length is refused, right direction or not; q's vector part is
            // told what to divide by: sin(θ/2), by hand.
            refused(ex, &[a(2.0 * axis), deg(theta)], "must be a unit vector");
            if theta != 180.0 {
                // At 240° that is half the angle too, and both are named.
                for other_way in [[a(-axis), deg(theta)], [a(axis), deg(-theta)]] {
                    refused_as(
                        ex,
                        &other_way,
                        "That turns the other way",
                        "the other way round",
                    );
                }
            }
            // The figure shows q, and the turn typed once both parts are there (none for a zero
            // axis).
            let ghost = ex.ghost.as_ref().expect("a figure");
            let q = DQuat::from_axis_angle(axis, theta.to_radians());
            let (shown, yours) = ghost(&[a(axis), deg(theta - 40.0)]);
            assert!(
                close_quat(DQuat::from(shown), q),
                "{}: the figure's q",
                ex.summary
            );
            let typed = DQuat::from_axis_angle(axis, (theta - 40.0).to_radians());
            assert!(
                close_quat(DQuat::from(yours.expect("yours")), typed),
                "{}",
                ex.summary
            );
            assert!(ghost(&[a(DVec3::ZERO), deg(theta)]).1.is_none());
            assert!(ghost(&[a(axis), numbers(vec![])]).1.is_none());
            assert!(ghost(&[numbers(vec![1.0, 0.0]), deg(theta)]).1.is_none());
            let half_sin = (theta / 2.0).to_radians().sin();
            if half_sin.abs() < 0.99 {
                let msg = check(ex, &[a(axis * half_sin), deg(theta)]).message;
                let told = parse_shown(between(&msg, "divide by sin(θ/2) = ", " to get"));
                assert!((told - half_sin).abs() < 1e-3, "{}: {msg}", ex.summary);
            }
            let shown = parse_shown(between(&ex.solution[1], "sin(θ/2) = ", ";"));
            assert!((shown - half_sin).abs() < 1e-3, "{:?}", ex.solution);
            if number >= NICE_FIRST {
                // Later angles: any multiple of 10° from 60° to 300°.
                assert!(
                    theta % 10.0 == 0.0 && (60.0..=300.0).contains(&theta),
                    "{}",
                    ex.summary
                );
                later.insert(theta as i64);
            }
        },
    );
    assert!(later.len() > 15, "later angles: {later:?}");
}

#[test]
fn rotating_vectors_later_turns_go_both_ways() {
    // After the nice first ones, the turns of these kinds are multiples of 10° from 20° up to
    // 170° or 180° in size, either way round, many different ones.
    for (name, keys, most) in [
        ("q₁ then q₂", &["angle1", "angle2"][..], 180.0),
        ("q ↔ matrix", &["angle"][..], 170.0),
        ("axis–angle → matrix", &["angle"][..], 170.0),
        ("q p, then (q p) q*", &["angle"][..], 180.0),
    ] {
        let mut seen = BTreeSet::new();
        each_numbered("rotating-vectors", name, |number, ex, p| {
            if number < NICE_FIRST {
                return;
            }
            for key in keys {
                let deg = num(p, key);
                assert!(
                    deg % 10.0 == 0.0 && (20.0..=most).contains(&deg.abs()),
                    "{name}: {}",
                    ex.summary
                );
                seen.insert(deg as i64);
            }
        });
        let negative = seen.iter().filter(|d| **d < 0).count();
        assert!(
            negative > 8 && seen.len() - negative > 8,
            "{name}: later turns {seen:?}"
        );
    }
}

/// A matrix typed row by row, as three answers.
fn rows(m: glam::DMat3) -> Vec<Answer> {
    (0..3)
        .map(|r| numbers(m.row(r).to_array().to_vec()))
        .collect()
}

fn close_quat(a: DQuat, b: DQuat) -> bool {
    (a - b).length() < 0.002 || (a + b).length() < 0.002
}

#[test]
fn rotating_vectors_q1_then_q2() {
    each("rotating-vectors", "q₁ then q₂", |ex, p| {
        let turn = |axis: &str, angle: &str| {
            DQuat::from_axis_angle(vec3(&nums(&p[axis])), num(p, angle).to_radians())
        };
        let (q1, q2) = (turn("axis1", "angle1"), turn("axis2", "angle2"));
        assert!(
            close_quat(shown_quat(ex, "q₁"), q1),
            "{}: q₁ shown",
            ex.summary
        );
        assert!(
            close_quat(shown_quat(ex, "q₂"), q2),
            "{}: q₂ shown",
            ex.summary
        );
        accepted(ex, &[numbers(wxyz(q2 * q1))]);
        accepted(ex, &[numbers(wxyz(-(q2 * q1)))]);
        refused(ex, &[numbers(wxyz(q1 * q2))], "That is q₁ q₂");
        // Turning a vector by the answer is turning it by q₁, then by q₂.
        let v = DVec3::new(0.3, -1.2, 2.0);
        assert!(((q2 * q1) * v - q2 * (q1 * v)).length() < 1e-12);
    });
}

#[test]
fn rotating_vectors_q_and_matrix() {
    each("rotating-vectors", "q ↔ matrix", |ex, p| {
        let q = DQuat::from_axis_angle(
            vec3(&nums(&p["axis"])).normalize(),
            num(p, "angle").to_radians(),
        );
        let m = glam::DMat3::from_quat(q);
        match p["direction"].as_str() {
            "to-matrix" => {
                assert!(
                    close_quat(shown_quat(ex, "q"), q),
                    "{}: q shown",
                    ex.summary
                );
                accepted(ex, &rows(m));
                // At 180° M is symmetric: its transpose is the answer itself.
                if !m.abs_diff_eq(m.transpose(), 1e-9) {
                    refused(ex, &rows(m.transpose()), "matrix of q*");
                }
            }
            "to-quat" => {
                let shown = ex.given.iter().find_map(|g| match g {
                    rotlab::practice::Given::Matrix3(m) => Some(glam::DMat3::from(*m)),
                    _ => None,
                });
                assert!(
                    shown.unwrap().abs_diff_eq(m, 1e-12),
                    "{}: M shown",
                    ex.summary
                );
                accepted(ex, &[numbers(wxyz(q))]);
                accepted(ex, &[numbers(wxyz(-q))]);
                // At 180° (w = 0) q* = −q, the same rotation.
                if q.w.abs() > 1e-9 {
                    refused(ex, &[numbers(wxyz(q.conjugate()))], "That is q*");
                }
                // w last: unless that happens to be ±q, as at (1, −1, 1) and −120°.
                let w_last = DQuat::from_xyzw(q.y, q.z, q.w, q.x);
                if !close_quat(w_last, q) {
                    refused(ex, &[numbers(vec![q.x, q.y, q.z, q.w])], "w first");
                }
            }
            other => panic!("unknown direction {other}"),
        }
    });
}

#[test]
fn rotating_vectors_axis_angle_to_matrix() {
    each("rotating-vectors", "axis–angle → matrix", |ex, p| {
        let u = vec3(&nums(&p["axis"])).normalize();
        let theta = num(p, "angle").to_radians();
        let m = glam::DMat3::from_axis_angle(u, theta);
        accepted(ex, &rows(m));
        refused(ex, &rows(m.transpose()), "−θ");
        refused(
            ex,
            &rows(glam::DMat3::from_axis_angle(u, theta / 2.0)),
            "θ/2",
        );
        assert!((m * u - u).length() < 1e-12, "the axis stays");
    });
}

#[test]
fn rotating_vectors_two_steps() {
    each("rotating-vectors", "q p, then (q p) q*", |ex, p| {
        let q = DQuat::from_axis_angle(vec3(&nums(&p["axis"])), num(p, "angle").to_radians());
        let v = vec3(&nums(&p["v"]));
        let pure = DQuat::from_xyzw(v.x, v.y, v.z, 0.0);
        let (step1, step2) = (q * pure, q * pure * q.conjugate());
        assert!(step2.w.abs() < 1e-12 && (step2.xyz() - q * v).length() < 1e-12);
        accepted(ex, &[numbers(wxyz(step1)), numbers(wxyz(step2))]);
        refused(
            ex,
            &[numbers(wxyz(pure * q)), numbers(wxyz(step2))],
            "p q, the other order",
        );
        // A slip in step 1, carried through correctly: step 2 is said to follow.
        let mut slip = step1;
        slip.w += 1.0;
        refused(
            ex,
            &[numbers(wxyz(slip)), numbers(wxyz(slip * q.conjugate()))],
            "follows from your step 1",
        );
        refused(
            ex,
            &[numbers(wxyz(step1)), numbers(wxyz(step1 * q))],
            "not by its conjugate",
        );
    });
}

// ---------------------------------------------------------------------------------------------
// §3.5 cost. The counts written out by hand, as docs/errata.md §13 tabulates them (the factored
// matrix is counted by hand in rotmath's count.rs: 3 doublings, 9 products, 15 additions).

pub(crate) const MATRIX_VECTOR: (u64, u64) = (9, 6);
pub(crate) const LITERAL: (u64, u64) = (32, 24);
pub(crate) const OPTIMIZED: (u64, u64) = (18, 12);
pub(crate) const TO_MATRIX: (u64, u64) = (18, 12);
pub(crate) const TO_MATRIX_FACTORED: (u64, u64) = (9, 15);
pub(crate) const MAT_MAT: (u64, u64) = (27, 18);
pub(crate) const HAMILTON: (u64, u64) = (16, 12);

fn times((m, a): (u64, u64), k: u64) -> (u64, u64) {
    (m * k, a * k)
}

fn plus(x: (u64, u64), y: (u64, u64)) -> (u64, u64) {
    (x.0 + y.0, x.1 + y.1)
}

pub(crate) fn pair((m, a): (u64, u64)) -> Answer {
    Answer::Numbers(vec![m as f64, a as f64])
}

pub(crate) fn one(n: u64) -> Answer {
    Answer::Numbers(vec![n as f64])
}

#[test]
fn cost_count_per_point() {
    let mut chains = BTreeSet::new();
    each("cost", "count per point", |ex, p| {
        if let Some(chain) = p.get("chain") {
            // k rotations in turn, or composed (k − 1 products) and applied once.
            let k = num(p, "k") as u64;
            chains.insert(chain.clone());
            let (right, one_step) = match chain.as_str() {
                "matrices-in-turn" => (times(MATRIX_VECTOR, k), MATRIX_VECTOR),
                "literal-in-turn" => (times(LITERAL, k), LITERAL),
                "optimized-in-turn" => (times(OPTIMIZED, k), OPTIMIZED),
                "matrices-composed" => (plus(times(MAT_MAT, k - 1), MATRIX_VECTOR), MAT_MAT),
                "quaternions-composed" => (plus(times(HAMILTON, k - 1), OPTIMIZED), HAMILTON),
                other => panic!("unknown chain {other}"),
            };
            accepted(ex, &[pair(right)]);
            refused(ex, &[pair((right.1, right.0))], "swapped");
            if chain.ends_with("in-turn") {
                refused(ex, &[pair(times(one_step, 1))], "That is one rotation");
                if k > 2 {
                    refused(ex, &[pair(times(one_step, k - 1))], "That is k − 1 =");
                } else {
                    // At k = 2 the k − 1 slip is the one-rotation slip, said once.
                    let v = check(ex, &[pair(times(one_step, 1))]);
                    assert!(!v.message.contains("may be"), "{}", v.message);
                }
            } else {
                refused(ex, &[pair(plus(right, one_step))], "need k − 1");
                refused(
                    ex,
                    &[pair(times(one_step, k - 1))],
                    "does not apply it to the point",
                );
            }
            if chain == "optimized-in-turn" {
                accepted(ex, &[pair((right.0 - 3 * k, right.1 + 3 * k))]);
            }
            return;
        }
        // The hint is the first step of this method's count.
        let hint = match p["method"].as_str() {
            "matrix" => "a row of M dotted with v",
            "literal" => "one Hamilton product",
            _ => "the two cross products",
        };
        assert!(ex.hint.contains(hint), "{}: {}", ex.summary, ex.hint);
        match p["method"].as_str() {
            "matrix" => {
                accepted(ex, &[pair(MATRIX_VECTOR)]);
                let with_conversion =
                    (MATRIX_VECTOR.0 + TO_MATRIX.0, MATRIX_VECTOR.1 + TO_MATRIX.1);
                refused(ex, &[pair(with_conversion)], "counts building M");
                // A row dotted with v counted as three additions.
                refused(ex, &[pair((9, 9))], "2 additions, not 3");
            }
            "literal" => {
                accepted(ex, &[pair(LITERAL)]);
                refused(ex, &[pair((16, 12))], "one Hamilton product");
                // q p with p's zero part skipped: 4 parts of 3 products and 2 sums, then a
                // whole product.
                refused(ex, &[pair((12 + 16, 8 + 12))], "zero real part");
            }
            "optimized" => {
                accepted(ex, &[pair(OPTIMIZED)]);
                // 2·(u×v) as u×v + u×v: 15 ×, 15 +, as correct a count.
                accepted(ex, &[pair((15, 15))]);
                refused(ex, &[pair((15, 12))], "Doubling u×v is 3 more");
                refused(ex, &[pair(LITERAL)], "literally");
            }
            other => panic!("unknown method {other}"),
        }
    });
    assert_eq!(
        chains.len(),
        5,
        "not every chain among the exercises: {chains:?}"
    );
}

#[test]
fn cost_n_points() {
    each("cost", "N points", |ex, p| {
        let n = num(p, "n") as u64;
        let a = n * OPTIMIZED.0;
        let b = TO_MATRIX.0 + n * MATRIX_VECTOR.0;
        accepted(ex, &[one(a), one(b)]);
        refused(
            ex,
            &[one(a), one(n * MATRIX_VECTOR.0)],
            "leaves out building M",
        );
        if a != b {
            refused(ex, &[one(b), one(a)], "swapped");
            // One part's number in the other part is not the two swapped.
            let v = check(ex, &[one(b), one(b)]);
            assert!(
                !v.correct && !v.message.contains("swapped"),
                "{}",
                v.message
            );
        }
        refused(ex, &[one(n * LITERAL.0), one(b)], "done literally");
        refused(ex, &[one(OPTIMIZED.0), one(b)], "(a) is one point");
        refused(
            ex,
            &[one(a), one(n * (MATRIX_VECTOR.0 + TO_MATRIX.0))],
            "builds M for every point",
        );
        refused_as(
            ex,
            &[one(a), one(TO_MATRIX.0 + MATRIX_VECTOR.0)],
            "(b) is one point",
            "one point",
        );
        // Each part is judged on its own.
        let v = check(ex, &[one(a), one(b + 1)]);
        assert!(
            v.message.starts_with("(a) is right. (b) is off by 1."),
            "{}",
            v.message
        );
    });
}

#[test]
fn cost_break_even() {
    each("cost", "break-even", |ex, p| {
        let conv = match p["conversion"].as_str() {
            "essay" => TO_MATRIX,
            "factored" => TO_MATRIX_FACTORED,
            other => panic!("unknown conversion {other}"),
        };
        let of = |(m, a): (u64, u64)| match p["measure"].as_str() {
            "both" => m + a,
            "mul" => m,
            "add" => a,
            "cycles" => num(p, "mul") as u64 * m + num(p, "add") as u64 * a,
            other => panic!("unknown measure {other}"),
        };
        let (k, m, q) = (of(conv), of(MATRIX_VECTOR), of(OPTIMIZED));
        // By counting up: the first N at which the matrix route is strictly cheaper.
        let first = |k: u64, m: u64, q: u64| (1..10_000).find(|n| k + n * m < n * q).unwrap();
        let n = first(k, m, q);
        accepted(ex, &[one(n)]);
        if n > 1 {
            let tie = k + (n - 1) * m == (n - 1) * q;
            refused(
                ex,
                &[one(n - 1)],
                if tie { "cost the same" } else { "round up" },
            );
        }
        // Each slip's N, counted up the same way; a slip that gives the right N is no slip.
        let mut slips = vec![
            (first(k, 0, q), "M v", "leaving out M v"),
            (1, "were free", "building M for free"),
        ];
        let other = if conv == TO_MATRIX {
            TO_MATRIX_FACTORED
        } else {
            TO_MATRIX
        };
        slips.push((
            first(of(other), m, q),
            "That builds M",
            "the other conversion",
        ));
        let by = |(wm, wa): (u64, u64), (m, a): (u64, u64)| wm * m + wa * a;
        let asked = match p["measure"].as_str() {
            "both" => (1, 1),
            "mul" => (1, 0),
            "add" => (0, 1),
            _ => (num(p, "mul") as u64, num(p, "add") as u64),
        };
        for w in [(1, 1), (1, 0), (0, 1)] {
            if w != asked {
                let n = first(by(w, conv), by(w, MATRIX_VECTOR), by(w, OPTIMIZED));
                slips.push((n, "That counts", "counting"));
            }
        }
        if p["measure"] == "cycles" && num(p, "mul") != num(p, "add") {
            let swapped = (asked.1, asked.0);
            let n_swapped = first(
                by(swapped, conv),
                by(swapped, MATRIX_VECTOR),
                by(swapped, OPTIMIZED),
            );
            slips.push((n_swapped, "the other way round", "swapping the prices"));
        }
        for (slip, phrase, name) in &slips {
            if *slip != n {
                refused_as(ex, &[one(*slip)], phrase, name);
            }
        }
        refused(ex, &[numbers(vec![n as f64 + 0.5])], "a whole number");
        refused(ex, &[one(0)], "a whole number");
        // No slip's N: the two routes' costs there, worked by hand.
        let is_slip = |g: u64| g == n || slips.iter().any(|(s, ..)| *s == g) || g + 1 == n;
        if let Some(below) = (1..n).rev().find(|g| !is_slip(*g)) {
            let said = format!("({} against {})", below * q, k + below * m);
            refused(ex, &[one(below)], &said);
            refused(ex, &[one(below)], "still cheaper");
        }
        let above = (n + 1..).find(|g| !is_slip(*g)).unwrap();
        refused(
            ex,
            &[one(above)],
            &format!("({} against {})", k + above * m, above * q),
        );
    });
}

// ---------------------------------------------------------------------------------------------
// §4 the conclusion's table at work. By hand: 3, 9, 4, 4 numbers of 4 or 8 bytes; building the
// matrix 14 × (Euler, closed form) or 18 × (quaternion); M v 9 ×; composing 27 × (matrices) or
// 16 × (quaternions).

#[test]
fn conclusion_memory() {
    let numbers = [3, 9, 4, 4];
    each("conclusion", "memory", |ex, p| {
        let (form, n) = (num(p, "form") as usize, num(p, "n") as u64);
        let size = if p["precision"] == "f64" { 8 } else { 4 };
        let right = n * numbers[form] * size;
        accepted(ex, &[one(right)]);
        refused(ex, &[one(n * numbers[form])], "That counts numbers");
        refused(ex, &[one(n * numbers[form] * (12 - size))], "That is in");
        if form == 0 {
            refused(ex, &[one(n * 9 * size)], "the matrix's size");
        }
        refused_as(
            ex,
            &[one(numbers[form] * size)],
            "That is one orientation",
            "one orientation",
        );
    });
}

#[test]
fn conclusion_many_points() {
    each("conclusion", "many points", |ex, p| {
        let n = num(p, "n") as u64;
        let build = match p["form"].as_str() {
            "0" => 14,
            "3" => 18,
            other => panic!("unknown form {other}"),
        };
        accepted(ex, &[one(build + 9 * n)]);
        refused(ex, &[one(9 * n)], "leaves out building M");
        refused(ex, &[one((build + 9) * n)], "builds M for every point");
        refused_as(ex, &[one(build + 9)], "That is one point", "one point");
    });
}

#[test]
fn conclusion_many_turns() {
    each("conclusion", "many turns", |ex, p| {
        let turns = num(p, "turns") as u64;
        let per = match p["form"].as_str() {
            "1" => 27,
            "3" => 16,
            other => panic!("unknown form {other}"),
        };
        accepted(ex, &[one((turns - 1) * per)]);
        refused(ex, &[one(turns * per)], "each joins two into one");
        // No slip's: told how far off.
        refused(ex, &[one((turns - 1) * per + 1)], "1 too many");
        if turns > 2 {
            refused(ex, &[one(per)], "That is one product");
        }
    });
}

// ---------------------------------------------------------------------------------------------
// §3.7 slerp

#[test]
fn slerp_midpoint() {
    // Later: any multiple of 10° from 20° to 170° (never 180°, where both arcs are as short),
    // and t in tenths.
    let mut later = BTreeSet::new();
    each_numbered("slerp", "the midpoint", |number, ex, p| {
        let axis = vec3(&nums(&p["axis"])).normalize();
        let theta = num(p, "angle");
        let t: f64 = p.get("t").map_or(0.5, |t| t.parse().unwrap());
        if number >= NICE_FIRST {
            let tenths = t * 10.0;
            assert!(
                theta % 10.0 == 0.0
                    && (20.0..=170.0).contains(&theta)
                    && (tenths - tenths.round()).abs() < 1e-9
                    && (0.0..1.0).contains(&t),
                "{}",
                ex.summary
            );
            later.insert(theta as i64);
        }
        let qb = DQuat::from_axis_angle(axis, theta.to_radians());
        let mid = DQuat::IDENTITY.slerp(qb, t);
        let (_, angle) = mid.to_axis_angle();
        accepted(ex, &[numbers(vec![angle.to_degrees()])]);
        refused(ex, &[numbers(vec![theta])], "whole turn");
        refused(
            ex,
            &[numbers(vec![angle.to_degrees() / 2.0])],
            "already half",
        );
        if t != 0.5 {
            refused(
                ex,
                &[numbers(vec![theta - angle.to_degrees()])],
                "what is left",
            );
        }
        refused(
            ex,
            &[numbers(vec![-angle.to_degrees()])],
            "the other way round",
        );
        refused(ex, &[numbers(vec![angle])], "in degrees");
    });
    assert_eq!(later.len(), 16, "later angles: {later:?}");
}

#[test]
fn slerp_which_method() {
    let mut gave = BTreeSet::new();
    each("slerp", "which method", |ex, p| {
        if let Some(method) = p.get("method") {
            // Which method gave the q(t) shown: each method worked out by glam, from no turn to
            // the yaw, pitch and roll (intrinsic z, x′, y″: glam's EulerRot::ZXY).
            let to: Vec<f64> = nums(&p["to"]).iter().map(|d| d.to_radians()).collect();
            let t = num(p, "t");
            let at = |t: f64| DQuat::from_euler(EulerRot::ZXY, t * to[0], t * to[1], t * to[2]);
            let qb = at(1.0);
            let qb_up = if qb.w < 0.0 { -qb } else { qb };
            let by_method = [
                ("slerp", DQuat::IDENTITY.slerp(qb, t)),
                ("nlerp", DQuat::IDENTITY.lerp(qb, t)),
                ("lerp-(raw)", DQuat::IDENTITY * (1.0 - t) + qb_up * t),
                ("Euler-lerp", at(t)),
            ];
            let shown = ex.given.iter().find_map(|g| match g {
                rotlab::practice::Given::Math(m) => m.strip_prefix("q(t) = ").map(str::to_owned),
                _ => None,
            });
            let shown = quat_from_text(&shown.expect("q(t) is shown"));
            let mut matching = Vec::new();
            for (name, q) in by_method {
                let close = [1.0, -1.0]
                    .iter()
                    .any(|s| (shown - q * *s).to_array().iter().all(|d| d.abs() < 0.002));
                if close {
                    matching.push(name);
                }
            }
            assert_eq!(matching, [method.as_str()], "{}", ex.summary);
            gave.insert(method.clone());
            for name in ["slerp", "nlerp", "lerp (raw)", "Euler lerp"] {
                if name.replace(' ', "-") == *method {
                    accepted(ex, &[choice(ex, name)]);
                } else {
                    refused(ex, &[choice(ex, name)], &format!("Not {name}"));
                }
            }
            return;
        }
        let (right, wrong, phrase) = match p["ask"].as_str() {
            "0" => ("slerp", "nlerp", "fastest in the middle"),
            "1" => ("Euler lerp", "slerp", "constant angular speed"),
            "2" => ("lerp (raw)", "slerp", "constant angular speed"),
            "3" => ("nlerp", "slerp", "constant angular speed"),
            other => panic!("unknown ask {other}"),
        };
        accepted(ex, &[choice(ex, right)]);
        refused(ex, &[choice(ex, wrong)], phrase);
    });
    assert_eq!(
        gave.len(),
        3,
        "slerp, nlerp and lerp (raw) each shown: {gave:?}"
    );
}

#[test]
fn slerp_short_or_long() {
    // A quarter of the later exercises are the edges: at right angles, or q_b a multiple of
    // q_a (of either sign).
    let (mut edges, mut multiples) = (0, [0, 0]);
    let int_text = |v: f64| {
        let v = v + 0.0; // −0 is written 0
        if v < 0.0 {
            format!("−{}", -v)
        } else {
            format!("{v}")
        }
    };
    each_numbered("slerp", "short or long", |number, ex, p| {
        // What is shown, not the summary: a q_b shown as q_b* would change the sign.
        let (qa, qb) = (
            shown_quat(ex, "q_a").normalize(),
            shown_quat(ex, "q_b").normalize(),
        );
        let summary = (quat(&nums(&p["qa"])), quat(&nums(&p["qb"])));
        assert!(
            summary.0.normalize().abs_diff_eq(qa, 1e-9)
                && summary.1.normalize().abs_diff_eq(qb, 1e-9),
            "{}: shows its q_a and q_b",
            ex.summary
        );
        let negative = qa.dot(qb) < 0.0;
        // The edges, worked by glam: at right angles, or the same rotation (|cos φ| = 1).
        let at_right_angles = qa.dot(qb).abs() < 1e-12;
        let parallel = (qa.dot(qb).abs() - 1.0).abs() < 1e-12;
        if number >= NICE_FIRST && (at_right_angles || parallel) {
            edges += 1;
            if parallel {
                multiples[usize::from(negative)] += 1;
            }
        }
        // The solution's dot product, by hand from the whole numbers shown: a negative part
        // in brackets.
        let (a, b) = (wxyz(summary.0), wxyz(summary.1));
        let bracket = |v: f64| {
            if v < 0.0 {
                format!("({})", int_text(v))
            } else {
                int_text(v)
            }
        };
        let terms: Vec<String> = a
            .iter()
            .zip(&b)
            .map(|(x, y)| format!("{}·{}", bracket(*x), bracket(*y)))
            .collect();
        let dot: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
        assert_eq!(
            ex.solution[0],
            format!("q_a·q_b = {} = {}.", terms.join(" + "), int_text(dot))
        );
        // The turn each arc makes, 2φ with cos φ = q_a·q_b, by glam: the direct one, and for a
        // negative dot the short one through −q_b.
        let turn = 2.0 * qa.dot(qb).clamp(-1.0, 1.0).acos().to_degrees();
        let why = &ex.solution[2];
        if !(at_right_angles || parallel) {
            assert!(why.contains(&format!("a turn of {turn:.1}°")), "{why}");
            if negative {
                assert!(
                    why.contains(&format!("the short way, {:.1}°", 360.0 - turn)),
                    "{why}"
                );
            }
            // A wrong pick is told the sign; "it divides by zero" is told φ.
            let sign = if negative { "negative" } else { "positive" };
            let wrong = match (p["ask"].as_str(), negative) {
                ("0", true) | ("1", false) => 1,
                _ => 0,
            };
            refused(
                ex,
                &[Answer::Choice(wrong)],
                &format!("Look at the sign: it is {sign}"),
            );
            if p["ask"] == "1" {
                let phi = qa.dot(qb).clamp(-1.0, 1.0).acos().to_degrees();
                let msg = check(ex, &[choice(ex, "it divides by zero")]).message;
                let said = parse_shown(between(&msg, "so φ = ", "°"));
                assert!((said - phi).abs() < 1e-3, "{}: {msg}", ex.summary);
            }
        }
        match p["ask"].as_str() {
            "0" if at_right_angles => {
                accepted(
                    ex,
                    &[choice(ex, "either: q_a·q_b = 0, both ways are as long")],
                );
                refused(ex, &[choice(ex, "yes: q_a·q_b < 0")], "it is 0");
                refused(ex, &[choice(ex, "no: q_a·q_b > 0")], "it is 0");
            }
            "1" if parallel => {
                accepted(ex, &[choice(ex, "it divides by zero")]);
                refused(
                    ex,
                    &[choice(ex, "the short way (≤ 180°)")],
                    "Look at q_a and q_b: one is a multiple",
                );
                refused(
                    ex,
                    &[choice(ex, "the long way (> 180°)")],
                    "Look at q_a and q_b: one is a multiple",
                );
            }
            "0" => {
                let (right, wrong) = if negative {
                    ("yes: q_a·q_b < 0", "no: q_a·q_b > 0")
                } else {
                    ("no: q_a·q_b > 0", "yes: q_a·q_b < 0")
                };
                accepted(ex, &[choice(ex, right)]);
                refused(ex, &[choice(ex, wrong)], "q_a·q_b =");
                refused(
                    ex,
                    &[choice(ex, "either: q_a·q_b = 0, both ways are as long")],
                    "not 0",
                );
            }
            "1" => {
                let short = "the short way (≤ 180°)";
                let long = "the long way (> 180°)";
                let (right, wrong) = if negative {
                    (long, short)
                } else {
                    (short, long)
                };
                accepted(ex, &[choice(ex, right)]);
                refused(ex, &[choice(ex, wrong)], "q_a·q_b =");
            }
            other => panic!("unknown ask {other}"),
        }
    });
    let later = NUMBERS.end - NICE_FIRST;
    assert!(
        (later / 8..later / 2).contains(&edges),
        "{edges} edges in {later}"
    );
    assert!(
        multiples.iter().all(|&n| n > 2),
        "multiples by sign: {multiples:?}"
    );
}

// ---------------------------------------------------------------------------------------------
// Determinism

#[test]
fn the_same_lesson_kind_and_number_give_the_same_exercise() {
    for lesson in ["quaternions", "rotating-vectors", "cost", "slerp"] {
        let ks = kinds(lesson);
        assert!(ks.len() >= 3, "{lesson} has {} kinds", ks.len());
        for (index, k) in ks.iter().enumerate() {
            let mut summaries = BTreeSet::new();
            for number in NUMBERS {
                let a = k.exercise(lesson, index, number);
                let b = k.exercise(lesson, index, number);
                assert_eq!(a.summary, b.summary, "{lesson} {index} {number}");
                assert_eq!(a.question, b.question, "{lesson} {index} {number}");
                summaries.insert(a.summary);
            }
            assert!(summaries.len() > 1, "{lesson} {}: always the same", k.name);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// §3.6 the handles

#[test]
fn usability_arcball_angle() {
    each("usability", "Arcball angle", |ex, p| {
        let arc = num(p, "arc");
        match p["ask"].as_str() {
            "turn" => {
                accepted(ex, &[numbers(vec![2.0 * arc])]);
                refused(ex, &[numbers(vec![arc])], "twice the arc");
                refused(ex, &[numbers(vec![arc / 2.0])], "not half");
                // At an arc of 1° radians (0.035) is within 0.5 of half the arc too.
                if ((2.0 * arc).to_radians() - arc / 2.0).abs() > 0.5 {
                    refused(ex, &[numbers(vec![(2.0 * arc).to_radians()])], "radians");
                }
            }
            "arc" => {
                accepted(ex, &[numbers(vec![arc])]);
                // The other way round the ball, 180° − φ: the same rotation (−q), by hand.
                accepted(ex, &[numbers(vec![180.0 - arc])]);
                if 2.0 * arc != 180.0 - arc {
                    refused(ex, &[numbers(vec![2.0 * arc])], "twice the arc");
                }
                // Doubling the turn for the arc: the slip the other way round.
                if (4.0 * arc - (180.0 - arc)).abs() > 0.5 {
                    refused(ex, &[numbers(vec![4.0 * arc])], "not half");
                }
            }
            other => panic!("unknown ask {other}"),
        }
    });
}

#[test]
fn usability_quaternion_slider() {
    let (mut negative_parts, mut values) = (0, [0, 0]);
    each("usability", "quaternion slider", |ex, p| {
        let q = nums(&p["q"]);
        // A unit q (to the three places shown) with two parts or more not 0, so the other
        // three always have a length to scale.
        let len = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((len - 1.0).abs() < 0.002, "{}: |q| = {len}", ex.summary);
        assert!(
            q.iter().filter(|x| **x != 0.0).count() >= 2,
            "{}",
            ex.summary
        );
        negative_parts += q.iter().filter(|x| **x < 0.0).count();
        let (moved, asked) = (num(p, "moved") as usize, num(p, "asked") as usize);
        let value = num(p, "value");
        // By hand: the other three keep their proportions and share 1 − v².
        let rest: f64 = (0..4).filter(|&k| k != moved).map(|k| q[k] * q[k]).sum();
        let want = q[asked] * ((1.0 - value * value) / rest).sqrt();
        accepted(ex, &[numbers(vec![want])]);
        values[usize::from(value < 0.0)] += 1;
        // The solution's factor, by hand.
        let scale = ((1.0 - value * value) / rest).sqrt();
        let said = ex.solution[1]
            .strip_prefix("Each is scaled by √(")
            .and_then(|s| s.strip_suffix('.'))
            .expect("Each is scaled by √(a / b) = s.");
        let (ratio, factor) = said.split_once(") = ").expect("√(a / b) = s");
        let (share, old) = ratio.split_once(" / ").expect("a / b");
        for (text, want) in [(share, 1.0 - value * value), (old, rest)] {
            assert!(
                (parse_shown(text) - want).abs() < 1e-3,
                "{}: {said}",
                ex.summary
            );
        }
        assert!(
            (parse_shown(factor) - scale).abs() < 1e-3,
            "{}: {said}",
            ex.summary
        );
        if (want - q[asked]).abs() > 0.01 {
            refused(ex, &[numbers(vec![q[asked]])], "cannot stay as it was");
        }
        // All four divided by their new length, the moved one too.
        let mut all = q.clone();
        all[moved] = value;
        let len = all.iter().map(|x| x * x).sum::<f64>().sqrt();
        let normalized = all[asked] / len;
        if (want - normalized).abs() > 0.01 {
            refused_as(
                ex,
                &[numbers(vec![normalized])],
                "divides all four",
                "normalizing all four",
            );
        }
        // The ratio of the squares for its root.
        let squared = q[asked] * (1.0 - value * value) / rest;
        if (want - squared).abs() > 0.01 {
            refused(ex, &[numbers(vec![squared])], "ratio of the squares");
        }
        // An answer no slip gives is told how far off it is.
        let off = want + 0.1;
        if [q[asked], normalized, squared]
            .iter()
            .all(|s| (off - s).abs() > 0.01)
        {
            refused(ex, &[numbers(vec![off])], "is 0.100 off");
        }
    });
    assert!(negative_parts > 100, "{negative_parts} negative parts");
    assert!(
        values.iter().all(|&n| n > 30),
        "new values ≥ 0, < 0: {values:?}"
    );
}

#[test]
fn usability_one_euler_slider() {
    let mut seen = [0, 0];
    // Later angles: multiples of 10°, yaw and roll up to 170° in size, the pitch (its slider's
    // range) up to 90°, each either way.
    let mut signs = [[0, 0]; 3];
    each_numbered("usability", "one Euler slider?", |number, ex, p| {
        let deg = nums(&p["angles"]);
        if number >= NICE_FIRST {
            for (k, d) in deg.iter().enumerate() {
                let most = if k == 1 { 90.0 } else { 170.0 };
                assert!(d % 10.0 == 0.0 && d.abs() <= most, "{}", ex.summary);
                if *d != 0.0 {
                    signs[k][usize::from(*d < 0.0)] += 1;
                }
            }
        }
        let g = glam::DQuat::from_euler(
            EulerRot::ZYX,
            deg[0].to_radians(),
            deg[1].to_radians(),
            deg[2].to_radians(),
        );
        // One slider: the turn's axis is a coordinate axis (glam's), and which one.
        let (axis, _) = g.to_axis_angle();
        let coordinate = [DVec3::Z, DVec3::Y, DVec3::X]
            .iter()
            .position(|a| axis.cross(*a).length() < 1e-9);
        let right = match coordinate {
            Some(0) => "the yaw (about z) slider alone",
            Some(1) => "the pitch (about y) slider alone",
            Some(_) => "the roll (about x) slider alone",
            None => "no single slider: it takes two",
        };
        seen[usize::from(coordinate.is_none())] += 1;
        accepted(ex, &[choice(ex, right)]);
    });
    assert!(seen[0] > 0 && seen[1] > 0, "{seen:?}");
    assert!(
        signs.iter().flatten().all(|&n| n > 10),
        "yaw, pitch, roll by sign: {signs:?}"
    );
}
