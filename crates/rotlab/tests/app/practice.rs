//! Practice: the answer reader, the §2.1 exercises against glam, progress through the page,
//! and the generated exercises against a committed list (the same seed gives the same
//! exercise everywhere; the browser tests check the web build against the same list).

use crate::common::*;
use egui_kittest::kittest::Queryable;
use rotlab::practice::{
    euler_slip_made, parse_exact, parse_numbers, read_answers, wrap_deg, wrong_angles, wrong_cells,
    wrong_entries, Answer, EulerSlip, Given, Input,
};

/// `key=value` from an exercise's summary.
fn param<'a>(summary: &'a str, key: &str) -> &'a str {
    summary
        .split_whitespace()
        .find_map(|kv| kv.strip_prefix(key).and_then(|r| r.strip_prefix('=')))
        .unwrap_or_else(|| panic!("no {key}= in '{summary}'"))
}

fn num(summary: &str, key: &str) -> f64 {
    param(summary, key).parse().unwrap()
}

/// Brackets that group a list are not brackets of a number, and the other way round, each
/// worked by hand (cargo-mutants found every test passing with the rule that tells them
/// apart changed).
#[test]
fn list_brackets_and_number_brackets_are_told_apart() {
    let cases: [(&str, usize, Vec<f64>); 7] = [
        // A number's own brackets, in a list by commas: −(1 − 1/2) is −1/2, not −1 − 1/2.
        ("-(1 - 1/2), 0, 1", 3, vec![-0.5, 0.0, 1.0]),
        // (1+1)/2 is 1, not 1 + 1/2.
        ("(1+1)/2, 0", 2, vec![1.0, 0.0]),
        // Rows in brackets, by commas: the brackets hold lists.
        ("(1, 0), (0, 1)", 4, vec![1.0, 0.0, 0.0, 1.0]),
        // Rows by semicolons alone: a list all the same.
        ("(1 - 1/2; 2); 3", 3, vec![0.5, 2.0, 3.0]),
        // By spaces, no commas anywhere: a bracket with spaces inside is a row.
        ("(1 0) (0 1)", 4, vec![1.0, 0.0, 0.0, 1.0]),
        // A root's bracket stays, with spaces in it too.
        ("sqrt(1 + 3), 0", 2, vec![2.0, 0.0]),
        ("√(2 + 2) (1)", 2, vec![2.0, 1.0]),
    ];
    for (text, count, want) in cases {
        let got = parse_numbers(text, count).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert!(
            got.len() == want.len() && got.iter().zip(&want).all(|(g, w)| (g - w).abs() < 1e-12),
            "{text:?} read as {got:?}, not {want:?}"
        );
    }
}

/// The checkers' helpers on hand-worked values (cargo-mutants found 7 faults in them that no
/// test caught): an angle difference wrapped into (−180°, 180°], and the entries named wrong,
/// an entry exactly at the tolerance counted right.
#[test]
fn the_checkers_wrap_angles_and_name_wrong_entries() {
    for (d, want) in [
        (0.0, 0.0),
        (190.0, -170.0),
        (-190.0, 170.0),
        (359.0, -1.0),
        (180.0, 180.0),
        (-180.0, 180.0),
        (540.0, 180.0),
    ] {
        assert_eq!(wrap_deg(d), want, "wrap_deg({d})");
    }
    // 2.5 − 2 is 0.5 exactly: at the tolerance, right.
    assert_eq!(wrong_entries(&[1.0, 2.5], &[1.0, 2.0], 0.5), "none");
    assert_eq!(wrong_entries(&[1.0, 2.0], &[1.0, 2.0], 0.001), "none");
    assert_eq!(wrong_entries(&[1.0, 3.0], &[1.0, 2.0], 0.5), "entry 2");
    assert_eq!(
        wrong_entries(&[0.0, 2.0, 5.0], &[1.0, 2.0, 3.0], 0.5),
        "entries 1, 3"
    );
    let want = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let mut typed = want;
    assert_eq!(wrong_cells(&typed, &want, 0.001), "none");
    typed[5] = 0.5;
    assert_eq!(wrong_cells(&typed, &want, 0.5), "none", "at the tolerance");
    assert_eq!(
        wrong_cells(&typed, &want, 0.25),
        "the entry in row 2, column 3"
    );
    typed[0] = 3.0;
    assert_eq!(
        wrong_cells(&typed, &want, 0.25),
        "the entries at (1, 1), (2, 3)"
    );
}

/// Each Euler-angle slip reads the typed angles as a hand-built product of glam's turns; where
/// two slips explain one answer, both are named; the angles that are off are named by hand.
#[test]
fn euler_slips_read_as_worked_by_hand_and_coinciding_ones_are_named() {
    use glam::DQuat;
    use rotmath::{EulerOrder, Quat};
    let deg = f64::to_radians;
    let (z, y, x) = (
        DQuat::from_rotation_z(deg(40.0)),
        DQuat::from_rotation_y(deg(-25.0)),
        DQuat::from_rotation_x(deg(70.0)),
    );
    let g = [40.0, -25.0, 70.0];
    let flipped = |i: usize| {
        let mut t = g;
        t[i] = -t[i];
        [
            DQuat::from_rotation_z(deg(t[0])),
            DQuat::from_rotation_y(deg(t[1])),
            DQuat::from_rotation_x(deg(t[2])),
        ]
    };
    let [f0, ..] = flipped(0);
    let [_, f1, _] = flipped(1);
    let [.., f2] = flipped(2);
    let branch = DQuat::from_rotation_z(deg(40.0))
        * DQuat::from_rotation_y(deg(205.0))
        * DQuat::from_rotation_x(deg(70.0));
    let as_radians =
        DQuat::from_rotation_z(40.0) * DQuat::from_rotation_y(-25.0) * DQuat::from_rotation_x(70.0);
    let swapped = DQuat::from_rotation_z(deg(70.0))
        * DQuat::from_rotation_y(deg(-25.0))
        * DQuat::from_rotation_x(deg(40.0));
    for (slip, want) in [
        (EulerSlip::FixedAxes, x * y * z),
        (EulerSlip::OuterSwapped, swapped),
        (EulerSlip::Radians, as_radians),
        (EulerSlip::Sign(0), f0 * y * x),
        (EulerSlip::Sign(1), z * f1 * x),
        (EulerSlip::Sign(2), z * y * f2),
        (EulerSlip::OtherAsinBranch, branch),
        (EulerSlip::Transposed, (z * y * x).conjugate()),
    ] {
        let meant = DQuat::from(slip.meant(EulerOrder::ZYX, &g));
        assert!(
            meant.abs_diff_eq(want, 1e-12) || meant.abs_diff_eq(-want, 1e-12),
            "{slip:?}: {meant} is not {want}"
        );
    }
    // A turn about one axis: its sign turned round is its transpose too.
    let target = Quat::from(DQuat::from_rotation_z(deg(40.0)));
    let names = ["t1", "t2", "t3"];
    let both = [EulerSlip::Sign(0), EulerSlip::Transposed];
    let v = euler_slip_made(
        EulerOrder::ZYX,
        target,
        &[-40.0, 0.0, 0.0],
        0.5,
        &both,
        names,
    )
    .expect("a slip");
    assert!(!v.correct);
    assert!(
        v.message.starts_with("The sign of t1 is turned round")
            && v.message.contains(
                "At this target reading the transpose gives the same answer, so it may be that \
                 instead."
            ),
        "{}",
        v.message
    );
    // Only the sign: named alone.
    let v = euler_slip_made(
        EulerOrder::ZYX,
        target,
        &[-40.0, 0.0, 0.0],
        0.5,
        &both[..1],
        names,
    )
    .expect("a slip");
    assert!(!v.message.contains("may be"), "{}", v.message);
    // An answer no slip explains.
    assert!(euler_slip_made(
        EulerOrder::ZYX,
        target,
        &[10.0, 0.0, 0.0],
        0.5,
        &both,
        names
    )
    .is_none());

    let right = [[30.0, 20.0, 10.0], [210.0, 160.0, 190.0]];
    for (typed, want) in [
        ([30.0, 20.0, 70.0], "t3 is off; t1 and t2 are right"),
        ([31.0, 25.0, 70.0], "t2 and t3 are off; t1 is right"),
        ([209.0, 100.0, 190.0], "t2 is off; t1 and t3 are right"),
        ([0.0, 0.0, 100.0], "all three angles are off"),
        (
            [390.0, 22.0, 10.0],
            "each angle is close, yet together they miss",
        ),
    ] {
        assert_eq!(wrong_angles(&typed, &right, 2.0, names), want, "{typed:?}");
    }
}

/// A matrix the solution calls "the mirror in the line at φ°" keeps that line's direction
/// (cos φ, sin φ) and turns its normal round, worked with glam's own products.
#[test]
fn a_mirror_in_the_line_at_phi_is_that_mirror() {
    let k = kinds("rotation-2d");
    let mut seen = [0; 4];
    let mut shears = std::collections::BTreeSet::new();
    let mut drag_mirrors = std::collections::BTreeSet::new();
    for (kind, n) in [1, 3]
        .into_iter()
        .flat_map(|kind| (0..200).map(move |n| (kind, n)))
    {
        let ex = k[kind].exercise("rotation-2d", kind, n);
        let said = ex.solution.join(" ");
        // The drag kind's later exercises shear along either axis, by any quarter.
        if kind == 1 && n >= 20 {
            if let Some(at) = said.split("a shear along ").nth(1) {
                // The solution's last sentence: "That M is a shear along y by −0.75."
                let at = at.trim_end_matches('.');
                let by: f64 = at[5..].replace('−', "-").parse().unwrap();
                assert!(
                    by != 0.0 && by.abs() <= 1.0 && (by * 4.0).fract() == 0.0,
                    "{}: a shear by {by}, not a quarter in −1..1",
                    ex.summary
                );
                shears.insert(at.to_owned());
            }
        }
        let Some(at) = said.split("the mirror in the line at ").nth(1) else {
            continue;
        };
        let phi: f64 = at.split('°').next().unwrap().parse().unwrap();
        // The drag kind's mirrors lie at multiples of 15° (its tips snap to 0.05).
        assert!(
            kind != 1 || (phi % 15.0 == 0.0 && (0.0..180.0).contains(&phi)),
            "{}: a mirror at {phi}°",
            ex.summary
        );
        let Some(Given::Matrix2(m)) = ex.given.first() else {
            panic!("{}: shows no matrix", ex.summary)
        };
        let m = glam::DMat2::from_cols_array(&[m.get(0, 0), m.get(1, 0), m.get(0, 1), m.get(1, 1)]);
        let (s, c) = phi.to_radians().sin_cos();
        let (along, normal) = (glam::DVec2::new(c, s), glam::DVec2::new(-s, c));
        assert!(
            (m * along).abs_diff_eq(along, 1e-12) && (m * normal).abs_diff_eq(-normal, 1e-12),
            "{}: {m} is not the mirror in the line at {phi}°",
            ex.summary
        );
        seen[kind] += 1;
        if kind == 1 {
            drag_mirrors.insert(phi as i64);
        }
    }
    assert!(
        seen[1] >= 10 && seen[3] >= 10,
        "mirrors in a line: {seen:?}"
    );
    assert!(
        drag_mirrors.len() >= 5,
        "the drag kind's mirrors: {drag_mirrors:?}"
    );
    assert!(
        shears.iter().any(|s| s.starts_with("x by"))
            && shears.iter().any(|s| s.starts_with("y by"))
            && shears.len() >= 8,
        "later shears: {shears:?}"
    );
}

/// A choice reads as the index of an option that exists: 0 to n − 1 of n, nothing past it.
#[test]
fn a_choice_reads_only_an_option_that_exists() {
    let inputs = [Input::Choice {
        label: "which",
        options: vec!["a".to_owned(), "b".to_owned(), "c".to_owned()],
    }];
    let read = |t: &str| read_answers(&inputs, &[t.to_owned()]);
    for (text, want) in [("0", 0), ("2", 2)] {
        match read(text).as_deref() {
            Ok([Answer::Choice(c)]) => assert_eq!(*c, want, "{text}"),
            other => panic!("{text}: {other:?}"),
        }
    }
    for text in ["3", "4", "", "x"] {
        assert_eq!(
            read(text).err().as_deref(),
            Some("which: pick one"),
            "{text:?}"
        );
    }
}

/// Sums, products and a number that starts at its point, each worked by hand (cargo-mutants
/// found that deleting the reader's '+' or '×' arm, or its leading '.', went unnoticed).
#[test]
fn sums_products_and_leading_points_read() {
    let cases: [(&str, f64); 8] = [
        ("1/2 + √3/2", 0.5 + 3f64.sqrt() / 2.0),
        ("+0.5", 0.5),
        ("2·√3/3", 2.0 * 3f64.sqrt() / 3.0),
        ("3*sqrt(2)/4", 3.0 * 2f64.sqrt() / 4.0),
        ("2×√3", 2.0 * 3f64.sqrt()),
        (".5", 0.5),
        ("-.25", -0.25),
        ("1 + 2 × 3", 7.0),
    ];
    for (text, want) in cases {
        let got = parse_exact(text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert!(
            (got - want).abs() < 1e-12,
            "{text:?} read as {got}, not {want}"
        );
    }
    // Exponents, as a calculator shows them (the other 16 faults the tool found were here).
    for (text, want) in [
        ("2e3", 2000.0),
        ("1e-3", 0.001),
        ("1E+2", 100.0),
        ("1.5e1", 15.0),
        ("-2.5e-1", -0.25),
        ("1e2 + 1e1", 110.0),
    ] {
        let got = parse_exact(text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert!(
            (got - want).abs() < 1e-12,
            "{text:?} read as {got}, not {want}"
        );
    }
    // The root of 0 is 0, not a negative root (the one fault of the reader's third quarter).
    for (text, want) in [("√0", 0.0), ("sqrt(0) + 1", 1.0), ("2√0", 0.0)] {
        assert_eq!(parse_exact(text).ok(), Some(want), "{text:?}");
    }
    assert!(
        parse_exact("√(-1)").is_err(),
        "no root of a negative number"
    );
    for text in ["2e", "3e-", "1e+", "e3"] {
        assert!(parse_exact(text).is_err(), "{text:?} is not a number");
    }
}

#[test]
fn answers_are_read_as_people_write_them_by_hand() {
    let half_root2 = std::f64::consts::SQRT_2 / 2.0;
    assert_eq!(parse_exact("1/2"), Ok(0.5));
    assert!((parse_exact("√2/2").unwrap() - half_root2).abs() < 1e-15);
    assert!((parse_exact("−sqrt(3)/2").unwrap() + 3f64.sqrt() / 2.0).abs() < 1e-15);
    assert!((parse_exact("3√2/4").unwrap() - 3.0 * half_root2 / 2.0).abs() < 1e-15);
    assert_eq!(parse_exact(" -0.25 "), Ok(-0.25));
    for bad in ["", "abc", "1/0", "1e999", "√-2", "nan", "2√"] {
        assert!(parse_exact(bad).is_err(), "{bad:?} should be refused");
    }
    assert_eq!(parse_numbers("[1, -1/2, 0]", 3), Ok(vec![1.0, -0.5, 0.0]));
    assert_eq!(parse_numbers("1 2", 2), Ok(vec![1.0, 2.0]));
    assert_eq!(
        parse_numbers("1, 2", 3),
        Err("2 numbers given, 3 wanted".to_owned())
    );
}

#[test]
fn roots_and_brackets_read_as_written_in_a_list_too() {
    // The values by hand: √14 = 3.7416573867739413, √3/2 = 0.8660254037844386,
    // √2/2 = 0.7071067811865476, 1/(2√3) = 0.28867513459481287.
    let near = |a: f64, b: f64| (a - b).abs() < 1e-15;
    let one = |text: &str| parse_numbers(text, 1).map(|v| v[0]);
    for (text, want) in [
        ("sqrt(14)", 3.741_657_386_773_941_3),
        ("-sqrt(3)/2", -0.866_025_403_784_438_6),
        ("√(3)/2", 0.866_025_403_784_438_6),
        ("(√2)/2", std::f64::consts::FRAC_1_SQRT_2),
        ("sqrt(3/4)", 0.866_025_403_784_438_6),
        ("1/√2", std::f64::consts::FRAC_1_SQRT_2),
        ("1/2√3", 0.288_675_134_594_812_87),
        ("2√3/12", 0.288_675_134_594_812_87),
        ("SQRT(2) / 2", std::f64::consts::FRAC_1_SQRT_2),
        ("1 - √3/2", 1.0 - 0.866_025_403_784_438_6),
        ("(1/2)", 0.5),
    ] {
        let got = one(text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert!(near(got, want), "{text:?} read as {got}, not {want}");
        let exact = parse_exact(text).unwrap_or_else(|e| panic!("{text:?} alone: {e}"));
        assert!(near(exact, want), "{text:?} alone read as {exact}");
    }
    let h = std::f64::consts::FRAC_1_SQRT_2;
    for text in [
        "sqrt(2)/2, 0, 0, sqrt(2)/2",
        "(sqrt(2)/2, 0, 0, sqrt(2)/2)",
        "[√2/2; 0; 0; √(2)/2]",
        "sqrt(2)/2 0 0 sqrt(2)/2",
        "(√2/2 0 0 √2/2)",
    ] {
        let v = parse_numbers(text, 4).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert!(
            near(v[0], h) && v[1] == 0.0 && v[2] == 0.0 && near(v[3], h),
            "{text:?}: {v:?}"
        );
    }
    assert_eq!(parse_numbers("(1, -1/2, 0)", 3), Ok(vec![1.0, -0.5, 0.0]));
    // Spaces beside an operator join; a sign against its number starts the next one.
    assert_eq!(parse_numbers("1 - 1/2 0", 2), Ok(vec![0.5, 0.0]));
    assert_eq!(parse_numbers("1 -1", 2), Ok(vec![1.0, -1.0]));
    assert_eq!(parse_numbers("1 / 4 3", 2), Ok(vec![0.25, 3.0]));
    for (bad, why) in [
        ("sqrt(-1)", "takes the root of a negative number"),
        ("√(2", "is not a number"),
        ("sqrt 2)", "is not a number"),
        ("2 3", "is not a number"),
        ("1/(1-1)", "divides by zero"),
        ("sqr(2)", "is not a number"),
    ] {
        let e = parse_exact(bad).expect_err(bad);
        assert!(e.contains(why), "{bad:?}: {e}");
    }
}

#[test]
fn rotation_2d_exercises_accept_glams_answer_and_name_the_known_mistakes() {
    let k = kinds("rotation-2d");
    let mut angles = std::collections::BTreeSet::new();
    for n in 0..60 {
        // read the angle
        let ex = k[0].exercise("rotation-2d", 0, n);
        let theta = num(&ex.summary, "theta");
        angles.insert(theta as i64);
        let right = (ex.check)(&[Answer::Numbers(vec![theta + 360.0])]);
        assert!(right.correct, "{}: {}", ex.summary, right.message);
        if theta.rem_euclid(180.0) != 0.0 {
            let back = (ex.check)(&[Answer::Numbers(vec![-theta])]);
            assert!(
                !back.correct && back.message.contains("the turn back"),
                "{}",
                back.message
            );
        }
        let rad = (ex.check)(&[Answer::Numbers(vec![theta.to_radians()])]);
        assert!(
            !rad.correct && rad.message.contains("in radians"),
            "{}",
            rad.message
        );
        // The inverse functions' slips, by hand: acos gives |θ|, asin 180° − θ (−180° − θ below
        // zero), atan half a turn off; where two give the same answer, both are named.
        let said = |typed: f64| (ex.check)(&[Answer::Numbers(vec![typed])]).message;
        if theta < 0.0 && theta > -180.0 {
            let m = said(-theta);
            assert!(
                m.contains("the turn back") && m.contains("acos of cos θ alone"),
                "{theta}: {m}"
            );
        }
        if theta.abs() > 90.0 && theta.abs() < 180.0 {
            let m = said(theta.signum() * 180.0 - theta);
            assert!(m.contains("is asin(sin θ)"), "{theta}: {m}");
            let m = said(theta - theta.signum() * 180.0);
            assert!(m.contains("is atan(sin θ / cos θ)"), "{theta}: {m}");
        }
        if theta == 180.0 {
            let m = said(0.0);
            assert!(m.contains("asin") && m.contains("atan"), "{m}");
        }
        // drag the basis to M: M's columns, from the summary's entries as glam reads them
        let ex = k[1].exercise("rotation-2d", 1, n);
        let m: Vec<f64> = param(&ex.summary, "m")
            .split(',')
            .map(|x| x.replace('\u{2212}', "-").parse().unwrap())
            .collect();
        let cols = glam::DMat2::from_cols_array(&[m[0], m[1], m[2], m[3]]);
        let dragged =
            |c: glam::DMat2| Answer::Numbers(vec![c.x_axis.x, c.x_axis.y, c.y_axis.x, c.y_axis.y]);
        // snapped to 0.05, as the tips are
        let snap = |v: f64| (v * 20.0).round() / 20.0;
        let snapped =
            glam::DMat2::from_cols_array(&[snap(m[0]), snap(m[1]), snap(m[2]), snap(m[3])]);
        assert!((ex.check)(&[dragged(snapped)]).correct, "{}", ex.summary);
        // One tip right is not both: each half alone is refused, and named.
        let off = glam::DVec2::new(0.3, -0.2);
        let half_x = glam::DMat2::from_cols(snapped.x_axis, snapped.y_axis + off);
        let half_y = glam::DMat2::from_cols(snapped.x_axis + off, snapped.y_axis);
        for (half, says) in [(half_x, "x is right"), (half_y, "y is right")] {
            let v = (ex.check)(&[dragged(half)]);
            assert!(
                !v.correct && v.message.contains(says),
                "{}: {}",
                ex.summary,
                v.message
            );
        }
        if (cols - cols.transpose()).abs_diff_eq(glam::DMat2::ZERO, 0.1) {
            // symmetric: rows and columns agree
        } else {
            let rows = (ex.check)(&[dragged(cols.transpose())]);
            assert!(rows.message.contains("M's rows"), "{}", rows.message);
        }
        // build the matrix: glam's columns
        let ex = k[2].exercise("rotation-2d", 2, n);
        let m = glam::DMat2::from_angle(num(&ex.summary, "theta").to_radians());
        let col = |c: glam::DVec2| Answer::Numbers(vec![c.x, c.y]);
        assert!(
            (ex.check)(&[col(m.x_axis), col(m.y_axis)]).correct,
            "{}",
            ex.summary
        );
        let wrong = m.y_axis + glam::DVec2::new(0.5, 0.5);
        let v = (ex.check)(&[col(m.x_axis), col(wrong)]);
        assert!(!v.correct, "{}: half a matrix accepted", ex.summary);
        // Both images swapped is named; one image in the other's place is not a swap.
        let v = (ex.check)(&[col(m.y_axis), col(m.x_axis)]);
        assert!(
            v.message.contains("swapped"),
            "{}: {}",
            ex.summary,
            v.message
        );
        let v = (ex.check)(&[col(m.y_axis), col(wrong)]);
        assert!(
            !v.message.contains("swapped"),
            "{}: {}",
            ex.summary,
            v.message
        );
        let t = m.transpose();
        if (m.x_axis - t.x_axis).length() > 0.01 {
            let rows = (ex.check)(&[col(t.x_axis), col(t.y_axis)]);
            assert!(rows.message.contains("rows of R"), "{}", rows.message);
        }
        // rotate a vector
        let ex = k[4].exercise("rotation-2d", 4, n);
        let v: Vec<f64> = param(&ex.summary, "v")
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        let r = glam::DMat2::from_angle(num(&ex.summary, "theta").to_radians())
            * glam::DVec2::new(v[0], v[1]);
        let right = (ex.check)(&[Answer::Numbers(vec![r.x, r.y])]);
        assert!(right.correct, "{}: {}", ex.summary, right.message);
    }
    // The first 20 turn by the angles worked by hand; the later ones by any whole degree.
    let nice = [
        30, 45, 60, 90, 120, 135, 150, 180, -30, -45, -60, -90, -120, -150,
    ];
    assert!(
        angles.len() >= 30,
        "only {} different angles in 60",
        angles.len()
    );
    let mut nice_seen = std::collections::BTreeSet::new();
    for n in 0..20 {
        let theta = num(&k[0].exercise("rotation-2d", 0, n).summary, "theta") as i64;
        assert!(
            nice.contains(&theta),
            "exercise {n} turns by {theta}°, not a nice angle"
        );
        // The kinds that turn by one angle draw every hand-worked one among their first.
        for kind in [0, 2, 4, 5] {
            nice_seen
                .insert(num(&k[kind].exercise("rotation-2d", kind, n).summary, "theta") as i64);
        }
    }
    assert_eq!(
        nice_seen,
        nice.into_iter().collect(),
        "the first exercises' angles"
    );
    // rotation, reflection or shear: the kind generated is the choice that is right
    for n in 0..30 {
        let ex = k[3].exercise("rotation-2d", 3, n);
        let which: usize = param(&ex.summary, "kind").parse().unwrap();
        assert!((ex.check)(&[Answer::Choice(which)]).correct);
        assert!(!(ex.check)(&[Answer::Choice((which + 1) % 3)]).correct);
    }
}

/// Every lesson's generated exercises for the first numbers, one line each, against the
/// committed list in its folder (`src/lessons/<id>/exercises.txt`). A change of any exercise
/// shows here; when it is meant, rewrite the lists with `ROTLAB_WRITE_INSTANCES=1` and say so
/// in the commit.
#[test]
fn exercises_are_the_committed_ones() {
    for lesson in rotlab::lessons::all() {
        let (id, kinds) = (lesson.id(), lesson.kinds());
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("src/lessons")
            .join(id.replace('-', "_"))
            .join("exercises.txt");
        if !lesson.section().starts_with('§') {
            assert!(
                kinds.is_empty() && !path.exists(),
                "{id}: a tool has no exercises"
            );
            continue;
        }
        assert!(
            kinds.len() >= 3,
            "{id}: an essay lesson has three kinds at least"
        );
        let mut lines = Vec::new();
        for (k, kind) in kinds.iter().enumerate() {
            for n in 0..3 {
                lines.push(format!("{id} {k} {n}: {}", kind.exercise(id, k, n).summary));
            }
        }
        let text = lines.join("\n") + "\n";
        if std::env::var_os("ROTLAB_WRITE_INSTANCES").is_some() {
            std::fs::write(&path, &text).unwrap();
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        assert_eq!(text, committed, "{id}: the generated exercises changed");
    }
}

/// "Next exercise" never shows the exercise just done again: along a hundred presses from the
/// first exercise of every kind, each one's parameters differ from those before it.
#[test]
fn next_exercise_is_never_the_one_just_done() {
    for lesson in rotlab::lessons::all() {
        let id = lesson.id();
        for (k, kind) in lesson.kinds().iter().enumerate() {
            let mut number = 0;
            for _ in 0..100 {
                let next = kind.next_after(id, k, number);
                let (was, now) = (kind.exercise(id, k, number), kind.exercise(id, k, next));
                assert!(
                    next > number,
                    "{id} kind {k}: Next went from {number} to {next}"
                );
                assert_ne!(
                    was.summary, now.summary,
                    "{id} kind {k}: exercise {number} came again as {next}"
                );
                number = next;
            }
        }
    }
}

/// Enough variety that it cannot be memorized: every kind makes at least 100 different
/// exercises (by their parameters) among its first 400 numbers.
#[test]
fn every_kind_makes_at_least_a_hundred_different_exercises() {
    let mut small = Vec::new();
    for lesson in rotlab::lessons::all() {
        let id = lesson.id();
        for (k, kind) in lesson.kinds().iter().enumerate() {
            let different: std::collections::BTreeSet<String> =
                (0..400).map(|n| kind.exercise(id, k, n).summary).collect();
            if different.len() < 100 {
                small.push(format!(
                    "{id} kind {k} ({}): {}",
                    kind.name,
                    different.len()
                ));
            }
        }
    }
    assert!(
        small.is_empty(),
        "kinds with fewer than 100 exercises:\n{}",
        small.join("\n")
    );
}

/// A choice is a real choice: in the exercises whose one input is a choice, exactly one option
/// is right; which one it is changes from exercise to exercise among the first two hundred (an
/// answer that is always the same option is learnt once and never again thought about); and
/// every option offered is the right one somewhere (an option never right is a giveaway too).
#[test]
fn every_choice_is_a_real_choice() {
    use rotlab::practice::Input;
    let mut problems = Vec::new();
    for lesson in rotlab::lessons::all() {
        let id = lesson.id();
        for (k, kind) in lesson.kinds().iter().enumerate() {
            let mut right_ones = std::collections::BTreeSet::new();
            let mut offered = std::collections::BTreeSet::new();
            for n in 0..200 {
                let ex = kind.exercise(id, k, n);
                let [Input::Choice { options, .. }] = ex.inputs.as_slice() else {
                    break;
                };
                offered.extend(options.iter().cloned());
                let right: Vec<&String> = (0..options.len())
                    .filter(|&o| (ex.check)(&[Answer::Choice(o)]).correct)
                    .map(|o| &options[o])
                    .collect();
                if right.len() != 1 {
                    problems.push(format!("{id} kind {k} #{n}: right options {right:?}"));
                }
                right_ones.extend(right.into_iter().cloned());
            }
            if right_ones.len() == 1 {
                problems.push(format!(
                    "{id} kind {k} ({}): always {right_ones:?}",
                    kind.name
                ));
            }
            for never in offered.difference(&right_ones) {
                problems.push(format!(
                    "{id} kind {k} ({}): {never:?} never right",
                    kind.name
                ));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

fn input<'a>(h: &'a H, label: &'a str) -> egui_kittest::Node<'a> {
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, label)
}

/// Through the page: an answer typed and checked counts in the overview under the lesson
/// list, once per exercise; it is remembered, and Start over clears it.
#[test]
fn progress_is_counted_remembered_and_cleared() {
    let mut h = app("#rotation-2d?v=1&practice.kind=0", DESKTOP, false);
    let ex = kinds("rotation-2d")[0].exercise("rotation-2d", 0, 0);
    let theta = num(&ex.summary, "theta");
    let field = "θ in degrees:";
    input(&h, field).scroll_to_me();
    h.run();
    input(&h, field).set_text_value_accesskit(&theta.to_string());
    h.run();
    click(&mut h, "Check");
    assert!(has_label_containing(&h, "Right."));
    click(&mut h, "Check");
    assert!(has_label(
        &h,
        "§2.1  1 tried, 1 first time, 0 of 6 mastered"
    ));
    // The next exercise, wrong first: tried, not first time.
    click(&mut h, "Next exercise");
    let next = kinds("rotation-2d")[0].next_after("rotation-2d", 0, 0);
    let ex = kinds("rotation-2d")[0].exercise("rotation-2d", 0, next);
    let theta = num(&ex.summary, "theta");
    input(&h, field).set_text_value_accesskit(&(theta + 7.0).to_string());
    h.run();
    click(&mut h, "Check");
    assert!(has_label_containing(&h, "Not yet."));
    input(&h, field).set_text_value_accesskit(&theta.to_string());
    h.run();
    click(&mut h, "Check");
    assert!(has_label(
        &h,
        "§2.1  2 tried, 1 first time, 0 of 6 mastered"
    ));
    let stored: serde_json::Value = serde_json::from_str(&h.state().stored()).unwrap();
    assert_eq!(
        stored["practice"]["rotation-2d"]["tried"],
        serde_json::json!({"0-0": true, format!("0-{next}"): false})
    );
    h.state_mut().start_over();
    h.run();
    assert!(has_label(
        &h,
        "§2.1  0 tried, 0 first time, 0 of 6 mastered"
    ));
}

/// Through the page: three right first checks in a row master a kind, a mistake undoes it,
/// Review opens the kind that is due (here, the first not started), and Start over clears it.
#[test]
fn three_right_in_a_row_master_a_kind_and_review_serves_what_is_due() {
    let mut h = app("#rotation-2d?v=1&practice.kind=0", DESKTOP, false);
    let kind = &kinds("rotation-2d")[0];
    let field = "θ in degrees:";
    input(&h, field).scroll_to_me();
    h.run();
    assert!(has_label_containing(&h, "Not started. 3 right in a row"));
    let mut number = 0;
    let answer = |h: &mut H, number: u64, off: f64| {
        let theta = num(&kind.exercise("rotation-2d", 0, number).summary, "theta");
        input(h, field).set_text_value_accesskit(&(theta + off).to_string());
        h.run();
        click(h, "Check");
    };
    for streak in 1..=3 {
        if streak > 1 {
            click(&mut h, "Next exercise");
            number = kind.next_after("rotation-2d", 0, number);
        }
        answer(&mut h, number, 0.0);
        assert!(has_label_containing(&h, "Right."));
        if streak < 3 {
            let said = format!("Practising: {streak} right in a row of the 3");
            assert!(has_label_containing(&h, &said), "after {streak} right");
        }
    }
    assert!(has_label_containing(&h, "Mastered: the last 3 right"));
    assert!(has_label(
        &h,
        "§2.1  3 tried, 3 first time, 1 of 6 mastered"
    ));
    // Checking the same exercise again after a reload or a link counts nothing.
    h.state_mut()
        .open_fragment(&format!("#rotation-2d?v=1&practice.number={number}"));
    h.run();
    answer(&mut h, number, 5.0);
    assert!(has_label(
        &h,
        "§2.1  3 tried, 3 first time, 1 of 6 mastered"
    ));
    // Review: kind 0 is not due for 8 checks; the first kind not started comes first.
    click(&mut h, "Review");
    assert_eq!(
        h.state().exercise().map(|e| e.split(':').next()),
        Some(Some("rotation-2d 1 0"))
    );
    // A mistake in kind 0 makes it practising again.
    h.state_mut().open_fragment(&format!(
        "#rotation-2d?v=1&practice.kind=0&practice.number={number}"
    ));
    h.run();
    click(&mut h, "Next exercise");
    number = kind.next_after("rotation-2d", 0, number);
    answer(&mut h, number, 7.0);
    assert!(has_label_containing(&h, "Practising: 0 right in a row"));
    assert!(has_label(
        &h,
        "§2.1  4 tried, 3 first time, 0 of 6 mastered"
    ));
    let stored: serde_json::Value = serde_json::from_str(&h.state().stored()).unwrap();
    assert_eq!(stored["practice"]["rotation-2d"]["kinds"]["0"]["streak"], 0);
    h.state_mut().start_over();
    h.run();
    assert!(has_label(
        &h,
        "§2.1  0 tried, 0 first time, 0 of 6 mastered"
    ));
}

/// The figure beside an exercise shows the learner's answer only once Check has judged it:
/// while typing, "N° off" would check the answer before Check does.
#[test]
fn the_figure_shows_your_answer_only_after_check() {
    let mut h = app("#rotation-2d?v=1&practice.kind=0", DESKTOP, false);
    let ex = kinds("rotation-2d")[0].exercise("rotation-2d", 0, 0);
    let theta = num(&ex.summary, "theta");
    let field = "θ in degrees:";
    input(&h, field).scroll_to_me();
    h.run();
    let figure = |h: &H| {
        use egui_kittest::kittest::NodeT;
        h.get_by_role_and_label(
            egui::accesskit::Role::Figure,
            "The target orientation (left) and the one your answer gives (right)",
        )
        .accesskit_node()
        .description()
        .unwrap_or_default()
    };
    input(&h, field).set_text_value_accesskit(&(theta + 10.0).to_string());
    h.run();
    assert_eq!(figure(&h), "Target on the left; yours: shown after Check");
    click(&mut h, "Check");
    assert_eq!(figure(&h), "Target on the left; yours (10.0° off)");
    // Typing again hides it until the next Check.
    input(&h, field).set_text_value_accesskit(&theta.to_string());
    h.run();
    assert_eq!(figure(&h), "Target on the left; yours: shown after Check");
    click(&mut h, "Check");
    assert_eq!(figure(&h), "Target on the left; yours (0.0° off)");
}

/// The dragged answer: the tips of x and y moved with the pointer onto M's columns.
#[test]
fn dragging_the_basis_tips_answers_the_exercise() {
    let mut h = app("#rotation-2d?v=1&practice.kind=1", DESKTOP, false);
    let ex = kinds("rotation-2d")[1].exercise("rotation-2d", 1, 0);
    let m: Vec<f64> = param(&ex.summary, "m")
        .split(',')
        .map(|x| x.replace('\u{2212}', "-").parse().unwrap())
        .collect();
    let name = "the images of (1, 0) and (0, 1)";
    h.get_by_label(name).scroll_to_me();
    h.run();
    for (from, to) in [([1.0, 0.0], [m[0], m[1]]), ([0.0, 1.0], [m[2], m[3]])] {
        let rect = h.get_by_label(name).rect();
        // The plot shows −2..2 on both axes, y up.
        let at = |p: [f64; 2]| {
            rect.center() + egui::vec2(p[0] as f32, -(p[1] as f32)) * (rect.width() / 4.0)
        };
        h.drag_at(at(from));
        h.run();
        h.hover_at(at(to));
        h.run();
        h.drop_at(at(to));
        h.run();
    }
    click(&mut h, "Check");
    assert!(
        has_label_containing(&h, "Right. M = [x y] is"),
        "dragged onto the columns of {m:?}"
    );
}

#[test]
fn a_verdict_names_only_what_is_wrong_and_echoes_numbers_as_printed() {
    let k = kinds("rotation-2d");
    for n in 0..10 {
        // build R(θ): the image of (1, 0) right, (cos θ, sin θ) by hand; the image of (0, 1)
        // wrong in its second entry.
        let ex = k[2].exercise("rotation-2d", 2, n);
        let theta = num(&ex.summary, "theta").to_radians();
        let (s, c) = theta.sin_cos();
        let v = (ex.check)(&[
            Answer::Numbers(vec![c, s]),
            Answer::Numbers(vec![-s, c + 0.5]),
        ]);
        assert!(!v.correct);
        assert_eq!(
            v.message, "Wrong entry 2 of the image of (0, 1).",
            "{}",
            ex.summary
        );
        // read the angle: −θ typed with a rounding error is echoed as the lesson prints it.
        let ex = k[0].exercise("rotation-2d", 0, n);
        let theta = num(&ex.summary, "theta");
        if theta.rem_euclid(180.0) == 0.0 {
            continue;
        }
        let typed = -theta - 4e-15 * theta.abs().max(1.0);
        let v = (ex.check)(&[Answer::Numbers(vec![typed])]);
        let echoed = v.message.split('°').next().unwrap_or_default();
        assert!(
            echoed.chars().filter(char::is_ascii_digit).count() <= 6,
            "{typed} echoed as {echoed:?}: {}",
            v.message
        );
    }
}

#[test]
fn a_solution_seen_first_or_tips_never_moved_are_not_right_the_first_time() {
    let mut h = app("#rotation-2d?v=1&practice.kind=0", DESKTOP, false);
    let ex = kinds("rotation-2d")[0].exercise("rotation-2d", 0, 0);
    let theta = num(&ex.summary, "theta");
    // The solution opened and closed again, then the right answer: tried, not first time.
    click(&mut h, "Show solution");
    click(&mut h, "Show solution");
    let field = "θ in degrees:";
    input(&h, field).set_text_value_accesskit(&theta.to_string());
    h.run();
    click(&mut h, "Check");
    assert!(has_label_containing(&h, "Right."));
    assert!(has_label(
        &h,
        "§2.1  1 tried, 0 first time, 0 of 6 mastered"
    ));
    // The drag exercise checked before any tip moved: no try at all.
    let mut h = app("#rotation-2d?v=1&practice.kind=1", DESKTOP, false);
    click(&mut h, "Check");
    assert!(has_label_containing(
        &h,
        "(or move them with the arrow keys)"
    ));
    assert!(has_label(
        &h,
        "§2.1  0 tried, 0 first time, 0 of 6 mastered"
    ));
}

#[test]
fn a_link_copied_with_the_solution_open_gives_the_exercise_not_the_solution() {
    let mut h = app(
        "#rotation-2d?v=1&practice.kind=2&practice.number=3",
        DESKTOP,
        false,
    );
    let ex = kinds("rotation-2d")[2].exercise("rotation-2d", 2, 3);
    click(&mut h, "Hint");
    click(&mut h, "Show solution");
    assert!(has_label(&h, &ex.solution[0]), "the solution is open");
    let link = h.state().fragment();
    assert!(
        link.contains("practice.number=3") && !link.contains("solution") && !link.contains("hint"),
        "{link}"
    );
    let opened = app(&link, DESKTOP, false);
    assert!(
        !has_label(&opened, &ex.solution[0]),
        "{link} shows the solution"
    );
    assert!(
        !has_label_containing(&opened, "Hint:"),
        "{link} shows the hint"
    );
}
