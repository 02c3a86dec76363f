//! Bad input, usage errors, suggestions, odd arguments and exit statuses.

use std::process::Command;

use super::{json, rotlab};

/// Bad numbers and impossible rotations: rotmath's strict parser and checks run after clap, so
/// the message is one line `error: ...` naming the flag, exit status 2, nothing on stdout.
#[test]
fn bad_input_exits_2_with_a_one_line_error() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["convert", "--euler", "ZYX:30,45", "--json"],
            "--euler needs 3 comma-separated numbers (ORDER:A,B,C), got 2",
        ),
        (
            &["convert", "--euler", "ZYX:30,45,60,1"],
            "--euler needs 3 comma-separated numbers (ORDER:A,B,C), got 4",
        ),
        (
            &["convert", "--euler", "ZYX:30,NaN,60"],
            "--euler: NaN is not allowed",
        ),
        (
            &["convert", "--euler", "ZYX:30,inf,60"],
            "--euler: infinity is not allowed",
        ),
        (
            &["convert", "--euler", "ZYX:30,1e999,60"],
            "--euler: '1e999' overflows",
        ),
        (
            &["convert", "--euler", "ZZY:30,45,60"],
            "--euler: unknown Euler order 'ZZY'",
        ),
        (
            &["convert", "--euler", "ABC:30,45,60"],
            "--euler: unknown Euler order 'ABC'",
        ),
        (
            &["convert", "--euler", "30,45,60"],
            "--euler expects ORDER:A,B,C (e.g. ZYX:30,45,60), got '30,45,60'",
        ),
        (
            &["convert", "--euler", "ZYX:30,,60"],
            "--euler: a number is missing",
        ),
        (
            &["convert", "--euler", "ZYX:thirty,45,60"],
            "--euler: 'thirty' is not a number",
        ),
        (
            &["convert", "--euler=ZYX:1,2,3\n4"],
            "--euler: '3 4' is not a number",
        ),
        (
            &["convert", "--axis-angle", "0,0,0:90"],
            "--axis-angle: the rotation axis is the zero vector",
        ),
        (
            &["convert", "--axis-angle", "0,0,1"],
            "--axis-angle expects X,Y,Z:ANGLE",
        ),
        (&["convert", "--quat", "0,0,0,0"], "--quat: the quaternion is zero"),
        (
            &["convert", "--quat", "1,0,0"],
            "--quat needs 4 comma-separated numbers (W,X,Y,Z), got 3",
        ),
        (
            &["convert", "--quat", "1,0,0,-inf"],
            "--quat: infinity is not allowed",
        ),
        (
            &["convert", "--quat", "--json"],
            "--quat needs 4 comma-separated numbers (W,X,Y,Z), got 1",
        ),
        (
            &["convert", "--matrix", "2,0,0,0,2,0,0,0,2"],
            "--matrix: the matrix is not a rotation: its columns are not orthonormal",
        ),
        (
            &["convert", "--matrix", "-1,0,0,0,1,0,0,0,1"],
            "--matrix: the matrix is not a rotation: its determinant is -1.000000",
        ),
        (
            &["convert", "--matrix", "1,0,0,0,1,0,0,0"],
            "--matrix needs 9 comma-separated numbers (M00,M01,M02,M10,M11,M12,M20,M21,M22, row by row), got 8",
        ),
        (
            &["convert", "--euler", "ZYX:1,2,3", "--to-order", "XX"],
            "--to-order: unknown Euler order 'XX'",
        ),
        (
            &[
                "slerp", "--from", "0,0,0,0", "--to", "0,1,0,0", "--t", "0.5",
            ],
            "--from: the quaternion is zero",
        ),
        (
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t", "nan",
            ],
            "--t: NaN is not allowed",
        ),
        (
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t", "-inf",
            ],
            "--t: infinity is not allowed",
        ),
        (
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t", "--json",
            ],
            "--t: '--json' is not a number",
        ),
        (&["quat", "inv", "0,0,0,0"], "inv: the quaternion is zero"),
        (
            &["quat", "mul", "1e300,0,0,0", "1e300,0,0,0"],
            "the result overflows (too large for a 64-bit float)",
        ),
        (
            &["quat", "norm", "1,2,3"],
            "P needs 4 comma-separated numbers (W,X,Y,Z), got 3",
        ),
        (
            &["quat", "mul", "1,0,0,0", "-1,0,0"],
            "Q needs 4 comma-separated numbers (W,X,Y,Z), got 3",
        ),
    ];
    for (args, want) in cases {
        let o = rotlab(args);
        assert_eq!(
            o.code, 2,
            "{args:?} should exit 2; stdout {} stderr {}",
            o.stdout, o.stderr
        );
        let lines: Vec<&str> = o.stderr.trim_end().lines().collect();
        assert_eq!(lines.len(), 1, "{args:?}: one line: {}", o.stderr);
        assert!(
            lines[0].starts_with(&format!("error: {want}")),
            "{args:?}: the line should start with 'error: {want}': {}",
            lines[0]
        );
        assert!(o.stdout.is_empty(), "{args:?}");
    }
}

/// Usage errors are clap's: status 2, nothing on stdout, the first line `error: ...` says what
/// is wrong, a later line names what is missing where clap lists it, then clap's usage line.
#[test]
fn usage_errors_exit_2_with_claps_message() {
    let all_inputs =
        "<--euler <ORDER:A,B,C>|--quat <W,X,Y,Z>|--axis-angle <X,Y,Z:ANGLE>|--matrix <M00,...,M22>>";
    let missing = "error: the following required arguments were not provided:";
    let cases: Vec<(&[&str], &str, Option<String>)> = vec![
        (
            &["convert", "--euler", "ZYX:1,2,3", "--quat", "1,0,0,0"],
            "error: the argument '--euler <ORDER:A,B,C>' cannot be used with '--quat <W,X,Y,Z>'",
            None,
        ),
        (&["convert"], missing, Some(format!("  {all_inputs}"))),
        (&["convert", "--json"], missing, Some(format!("  {all_inputs}"))),
        (
            &["convert", "--euler"],
            "error: a value is required for '--euler <ORDER:A,B,C>' but none was supplied",
            None,
        ),
        (
            &["convert", "--euler", "ZYX:1,2,3", "--frobnicate"],
            "error: unexpected argument '--frobnicate' found",
            None,
        ),
        (
            &["convert", "--euler", "ZYX:1,2,3", "--euler", "ZYX:1,2,3"],
            "error: the argument '--euler <ORDER:A,B,C>' cannot be used multiple times",
            None,
        ),
        (
            &["convert", "stray"],
            "error: unexpected argument 'stray' found",
            None,
        ),
        (
            &["slerp", "--from", "1,0,0,0", "--to", "0,1,0,0"],
            missing,
            Some("  --t <T>".into()),
        ),
        (
            &["slerp", "--from", "1,0,0,0", "--to", "0,1,0,0", "--t"],
            "error: a value is required for '--t <T>' but none was supplied",
            None,
        ),
        (&["quat", "mul", "1,0,0,0"], missing, Some("  <Q>".into())),
        (
            &["quat", "conj", "1,0,0,0", "1,0,0,0"],
            "error: unexpected argument '1,0,0,0' found",
            None,
        ),
        (
            &["quat", "pow", "1,0,0,0"],
            "error: unrecognized subcommand 'pow'",
            None,
        ),
        (
            &["quat"],
            "error: 'rotlab quat' requires a subcommand but one was not provided",
            Some("  [subcommands: mul, conj, inv, norm]".into()),
        ),
        (
            &["render", "--lesson", "slerp"],
            missing,
            Some("  --out <FILE.png>".into()),
        ),
        (
            &["render", "--lesson", "slerp", "--out", "x.txt"],
            "error: invalid value 'x.txt' for '--out <FILE.png>': must name a .png file",
            None,
        ),
        (
            &["render", "--lesson", "slerp", "--size", "10x10", "--out", "x.png"],
            "error: invalid value '10x10' for '--size <WxH>': must be WIDTHxHEIGHT with each from 200 to 8192, e.g. 1280x800",
            None,
        ),
        (
            &["--theme", "blue"],
            "error: invalid value 'blue' for '--theme <THEME>'",
            Some("  [possible values: light, dark]".into()),
        ),
        (
            &["frobnicate"],
            "error: unrecognized subcommand 'frobnicate'",
            None,
        ),
        (
            &["--lesson", "slerp", "convert", "--quat", "1,0,0,0"],
            "error: the subcommand 'convert' cannot be used with '--lesson <NAME>'",
            None,
        ),
        (
            &["completions", "tcsh"],
            "error: invalid value 'tcsh' for '<SHELL>'",
            None,
        ),
        (
            &["convert", "--t=1"],
            "error: unexpected argument '--t' found",
            None,
        ),
    ];
    for (args, first, line) in &cases {
        let o = rotlab(args);
        assert_eq!(o.code, 2, "{args:?}: stderr {}", o.stderr);
        assert!(o.stdout.is_empty(), "{args:?}: {}", o.stdout);
        let lines: Vec<&str> = o.stderr.lines().collect();
        assert_eq!(lines.first(), Some(first), "{args:?}: {}", o.stderr);
        if let Some(line) = line {
            assert!(
                lines.contains(&line.as_str()),
                "{args:?}: no line '{line}' in {}",
                o.stderr
            );
        }
        assert!(
            o.stderr.contains("For more information, try '--help'."),
            "{args:?}: {}",
            o.stderr
        );
        assert!(!o.stderr.contains("panicked"), "{args:?}: {}", o.stderr);
    }
}

/// "Did you mean": clap's tip line for a misspelt flag, subcommand, and lesson name.
#[test]
fn misspellings_get_a_suggestion() {
    let cases: &[(&[&str], &str, &str)] = &[
        (
            &["convert", "--jsn", "--euler", "ZYX:1,2,3"],
            "error: unexpected argument '--jsn' found",
            "  tip: a similar argument exists: '--json'",
        ),
        (
            &["slerp", "--form", "1,0,0,0", "--to", "0,1,0,0", "--t", "1"],
            "error: unexpected argument '--form' found",
            "  tip: a similar argument exists: '--from'",
        ),
        (
            &["render", "--lesson", "gimbal-lock", "--sise", "640x400"],
            "error: unexpected argument '--sise' found",
            "  tip: a similar argument exists: '--size'",
        ),
        (
            &["conver", "--euler", "ZYX:1,2,3"],
            "error: unrecognized subcommand 'conver'",
            "  tip: a similar subcommand exists: 'convert'",
        ),
        (
            &["render", "--lesson", "gimbal-lok", "--out", "x.png"],
            "error: invalid value 'gimbal-lok' for '--lesson <NAME>'",
            "  tip: a similar value exists: 'gimbal-lock'",
        ),
        (
            &["--lesson", "gimbal-lok"],
            "error: invalid value 'gimbal-lok' for '--lesson <NAME>'",
            "  tip: a similar value exists: 'gimbal-lock'",
        ),
    ];
    for (args, first, tip) in cases {
        let o = rotlab(args);
        assert_eq!(o.code, 2, "{args:?}: {}", o.stderr);
        let lines: Vec<&str> = o.stderr.lines().collect();
        assert_eq!(lines.first(), Some(first), "{args:?}: {}", o.stderr);
        assert!(lines.contains(tip), "{args:?}: no '{tip}' in {}", o.stderr);
    }
    // the lesson list comes from the app's registry
    let o = rotlab(&["--lesson", "nope"]);
    for id in rotlab::RotlabApp::lesson_ids() {
        assert!(o.stderr.contains(id), "{id} not offered: {}", o.stderr);
    }
}

/// `--flag=value` means `--flag value`, also for values that start with a minus sign.
#[test]
fn flag_equals_value_is_the_same_as_two_arguments() {
    let pairs: &[(&[&str], &[&str])] = &[
        (
            &[
                "convert",
                "--euler=ZYX:30,45,60",
                "--to-order=zxz",
                "--json",
            ],
            &[
                "convert",
                "--euler",
                "ZYX:30,45,60",
                "--to-order",
                "zxz",
                "--json",
            ],
        ),
        (
            &["convert", "--quat=-0.5,0.5,0.5,0.5", "--json"],
            &["convert", "--quat", "-0.5,0.5,0.5,0.5", "--json"],
        ),
        (
            &["convert", "--axis-angle=0,0,1:-90"],
            &["convert", "--axis-angle", "0,0,1:-90"],
        ),
        (
            &["convert", "--matrix=1,0,0,0,0,-1,0,1,0"],
            &["convert", "--matrix", "1,0,0,0,0,-1,0,1,0"],
        ),
        (
            &[
                "slerp",
                "--from=1,0,0,0",
                "--to=0,0,0,-1",
                "--t=-0",
                "--json",
            ],
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,0,0,-1", "--t", "-0", "--json",
            ],
        ),
        (
            &["slerp", "--from=1,0,0,0", "--to=0,0,0,1", "--t=-0.25"],
            &[
                "slerp", "--from", "1,0,0,0", "--to", "0,0,0,1", "--t", "-0.25",
            ],
        ),
    ];
    for (eq, apart) in pairs {
        let (a, b) = (rotlab(eq), rotlab(apart));
        assert_eq!(a.code, 0, "{eq:?}: {}", a.stderr);
        assert!(!a.stdout.is_empty());
        assert_eq!(a.stdout, b.stdout, "{eq:?} vs {apart:?}");
    }
    let v = json(&[
        "slerp",
        "--from=1,0,0,0",
        "--to=0,0,0,1",
        "--t=-0.25",
        "--json",
    ]);
    assert_eq!(v["t"], -0.25);
    // and for render's flags: a bad value is named as clap saw it
    let o = rotlab(&["render", "--lesson=slerp", "--size=9x9", "--out=x.png"]);
    assert_eq!(o.code, 2);
    assert!(
        o.stderr
            .starts_with("error: invalid value '9x9' for '--size <WxH>'"),
        "{}",
        o.stderr
    );
}

/// Status 1 for what the machine cannot do, 2 for what the user typed: checked without a GPU.
#[test]
fn runtime_failures_exit_1_usage_errors_exit_2() {
    let o = rotlab(&[
        "render",
        "--lesson",
        "gimbal-lock",
        "--out",
        "/nonexistent-dir/x.png",
    ]);
    assert_eq!(o.code, 1, "{}", o.stderr);
    assert_eq!(
        o.stderr,
        "error: could not write /nonexistent-dir/x.png: the folder /nonexistent-dir does not exist\n"
    );
    // no adapter: a backend this build has none of (Metal on Linux/Windows, DX12 elsewhere)
    let none = if cfg!(target_os = "macos") {
        "dx12"
    } else {
        "metal"
    };
    let o = Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(["render", "--lesson", "slerp", "--out"])
        .arg(std::env::temp_dir().join("rotlab-no-adapter.png"))
        .env("WGPU_BACKEND", none)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.starts_with("error: could not start a GPU device for offscreen rendering: "),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    // the same render with a usage error is 2, before any GPU work
    let o = rotlab(&[
        "render",
        "--lesson",
        "gimbal-lock",
        "--out",
        "/nonexistent-dir/x.jpg",
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
}

/// Odd arguments never panic: each one succeeds or fails with status 2 and an `error: ` line.
#[test]
fn odd_arguments_never_panic() {
    let odd: &[&[&str]] = &[
        &["convert", "--euler", ":"],
        &["convert", "--euler", "ZYX:"],
        &["convert", "--euler", "ZYX:1,2,3:4"],
        &["convert", "--matrix", ",,,,,,,,"],
        &["convert", "--axis-angle", ":"],
        &["convert", "--euler", "ZYX:1e308,1e308,1e308"],
        &["convert", "--euler", "ZYX:1e308,0,0", "--radians"],
        &["convert", "--quat", "1e-320,0,0,0", "--json"],
        &["convert", "--quat", "1e308,1e308,1e308,1e308", "--json"],
        &[
            "slerp", "--from", "1,0,0,0", "--to", "-1,0,0,0", "--t", "0.5", "--long",
        ],
        &[
            "slerp", "--from", "1,0,0,0", "--to", "1,0,0,0", "--t", "1e308",
        ],
        &["quat", "inv", "1e-320,0,0,0"],
        &["quat", "norm", "1e308,1e308,1e308,1e308"],
        &["quat", "mul", "--", "-1,0,0,0", "-1,0,0,0"],
        &["convert", "--t=1"],
        &["convert", "--euler", "ZYX:1,2,3\n4"],
        &["convert", "--", "--euler", "ZYX:1,2,3"],
        &["--", "convert"],
        &["-"],
    ];
    for args in odd {
        let o = rotlab(args);
        assert!(
            o.code == 0 || o.code == 2,
            "{args:?}: status {} {}",
            o.code,
            o.stderr
        );
        assert!(!o.stderr.contains("panicked"), "{args:?}: {}", o.stderr);
        if o.code == 2 {
            assert!(o.stderr.starts_with("error: "), "{args:?}: {}", o.stderr);
        }
    }
}

/// `render --open`: a link that cannot be followed in full is bad input (status 2, one line
/// naming the part), found before any GPU starts; `--lesson` and `--open` are one or the other.
#[test]
fn render_open_refuses_a_link_it_cannot_follow() {
    let o = rotlab(&["render", "--open", "#slerp?v=1&t=7", "--out", "x.png"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr
            .starts_with("error: --open #slerp?v=1&t=7: Part of the link was not followed: “t”: "),
        "{}",
        o.stderr
    );
    let o = rotlab(&[
        "render",
        "--open",
        "https://example.org/#no-such-lesson",
        "--out",
        "x.png",
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(o.stderr.contains("no-such-lesson"), "{}", o.stderr);
    let o = rotlab(&["render", "--out", "x.png"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr.contains("--lesson") && o.stderr.contains("--open"),
        "{}",
        o.stderr
    );
    assert!(!std::path::Path::new("x.png").exists(), "nothing written");
}

/// Runs `rotlab args` with stdout a pipe whose reader is already gone (`rotlab … | head`
/// after head has exited): the status and stderr.
fn rotlab_into_closed_pipe(args: &[&str]) -> (Option<i32>, String) {
    let (reader, writer) = std::io::pipe().expect("a pipe");
    drop(reader);
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(args)
        .stdout(writer)
        .output()
        .expect("run rotlab");
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn a_reader_that_went_away_is_not_a_crash() {
    for args in [
        &["quat", "norm", "3,4,0,0"][..],
        &["convert", "--euler", "ZYX:30,45,60", "--json"],
        &["completions", "bash"],
    ] {
        let (code, stderr) = rotlab_into_closed_pipe(args);
        assert_eq!(code, Some(0), "rotlab {}: {stderr}", args.join(" "));
        assert!(
            !stderr.contains("panicked"),
            "rotlab {}: {stderr}",
            args.join(" ")
        );
    }
}
