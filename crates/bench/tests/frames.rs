//! `rotlab-bench frames`, run for real: it starts a GPU device (lavapipe in CI:
//! `WGPU_BACKEND=vulkan`, see scripts/test.sh) and prints tables that must parse.

use std::process::Command;

/// Runs `rotlab-bench` with `args`: its exit status, stdout and stderr.
fn rotlab_bench(args: &[&str]) -> (i32, String, String) {
    rotlab_bench_with(args, &[])
}

/// The same with `env` set.
fn rotlab_bench_with(args: &[&str], env: &[(&str, &str)]) -> (i32, String, String) {
    let mut command = Command::new(env!("CARGO_BIN_EXE_rotlab-bench"));
    let o = command.args(args).envs(env.iter().copied()).output();
    let o = o.expect("rotlab-bench runs");
    let text = |bytes: &[u8]| String::from_utf8_lossy(bytes).into_owned();
    (
        o.status.code().unwrap_or(-1),
        text(&o.stdout),
        text(&o.stderr),
    )
}

#[test]
fn idle_pair_times_a_figure_against_its_removal() {
    let (code, stdout, stderr) = rotlab_bench(&[
        "frames",
        "--idle-pair",
        "--frames=2",
        "--lesson=basis-3d",
        "--size=800x600",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(
        lines[..2],
        [
            "| lesson | figures | idle figure: median ms | figure removed: median ms | ratio |",
            "|---|---:|---:|---:|---:|"
        ],
        "{stdout}"
    );
    let cells: Vec<&str> = lines[2].trim_matches(['|', ' ']).split(" | ").collect();
    assert_eq!(cells[0], "basis-3d", "{stdout}");
    assert!(
        cells[1].parse::<usize>().unwrap() >= 1,
        "it has a figure: {stdout}"
    );
    let [idle, removed, ratio] = [2, 3, 4].map(|i| cells[i].parse::<f64>().unwrap());
    assert!(idle > 0.0 && removed > 0.0, "{stdout}");
    assert!((idle / removed - ratio).abs() < 0.006, "{stdout}");
    assert!(
        lines[4].starts_with("2 frames per side at 800x600 on "),
        "{stdout}"
    );
    // --turn redraws the figure every frame, which is not an idle figure.
    let (code, _, stderr) = rotlab_bench(&["frames", "--idle-pair", "--turn"]);
    assert_eq!(code, 2, "{stderr}");
}

#[test]
fn frames_prints_a_table_that_parses() {
    let (code, stdout, stderr) = rotlab_bench(&["frames", "--frames=1", "--size", "200x200"]);
    assert_eq!(code, 0, "{stderr}");
    let lines: Vec<&str> = stdout.lines().collect();
    let ids = rotlab::RotlabApp::lesson_ids();
    let pages: Vec<&str> = ids
        .iter()
        .copied()
        .chain(["floor: shell", "floor: text page"])
        .collect();
    assert_eq!(lines.len(), 2 + pages.len() + 2, "{stdout}");
    assert_eq!(
        lines[0],
        "| page | median ms | p95 ms | egui ms (median) | prepare ms (median) | GPU wait ms (median) | × text page | first frame ms | its egui ms | first frame × text page's | link + exercise ms (median) |"
    );
    assert_eq!(
        lines[1],
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for (line, id) in lines[2..2 + pages.len()].iter().zip(&pages) {
        let cells: Vec<&str> = line
            .strip_prefix("| ")
            .and_then(|l| l.strip_suffix(" |"))
            .unwrap_or_else(|| panic!("not a table row: {line}"))
            .split(" | ")
            .collect();
        assert_eq!(cells.len(), 11, "{line}");
        assert_eq!(cells[0], *id, "lessons in the app's order, then the floors");
        // The floors have no link or exercise: a dash in the last column.
        let is_floor = id.starts_with("floor: ");
        assert_eq!(cells[10] == "–", is_floor, "{line}");
        let numbers = if is_floor { &cells[1..10] } else { &cells[1..] };
        let ms: Vec<f64> = numbers
            .iter()
            .map(|c| c.parse().unwrap_or_else(|_| panic!("'{c}' in {line}")))
            .collect();
        assert!(ms.iter().all(|m| m.is_finite() && *m >= 0.0), "{line}");
        assert_eq!(ms[0], ms[1], "one frame: median = p95: {line}");
        assert!(ms[0] > 0.0, "{line}");
        assert!(
            (ms[2] + ms[3] + ms[4] - ms[0]).abs() <= 0.021,
            "the parts sum to the total (rounding aside): {line}"
        );
        assert!(
            ms[7] <= ms[6],
            "the first frame's egui part is within it: {line}"
        );
        if !is_floor {
            assert!(ms[9] > 0.0, "writing a link takes time: {line}");
        }
        if *id == "floor: text page" {
            assert_eq!(cells[6], "1.00", "the text page against itself: {line}");
            assert_eq!(cells[9], "1.00", "its first frame against itself: {line}");
        }
    }
    assert_eq!(lines[2 + pages.len()], "");
    let last = lines[3 + pages.len()];
    assert!(
        last.starts_with("1 frames per page at 200x200 on "),
        "{last}"
    );
    let chars: usize = last
        .split("the text page has ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("the text page's length: {last}"));
    assert!(
        chars > 1000,
        "as long as the longest lesson: {chars} characters"
    );
    if let Ok(want) = std::env::var("ROTLAB_EXPECT_BACKEND") {
        assert!(last.contains(&format!(" on {want};")), "{last}");
    }
}

/// Status 2, nothing on stdout, and `first` as the first line of stderr.
fn usage_error(args: &[&str], first: &str) {
    let (code, stdout, stderr) = rotlab_bench(args);
    assert_eq!(code, 2, "{args:?}: {stderr}");
    assert!(stdout.is_empty(), "{args:?}: {stdout}");
    assert_eq!(stderr.lines().next(), Some(first), "{args:?}: {stderr}");
}

/// Its flags, its help, and its errors, as rotlab's own command line has them.
#[test]
fn frames_help_and_usage_errors() {
    let (code, stdout, _) = rotlab_bench(&["frames", "--help"]);
    assert_eq!(code, 0);
    for flag in [
        "--frames <N>",
        "--lesson <NAME>",
        "--size <WxH>",
        "--turn",
        "--idle-pair",
    ] {
        assert!(stdout.contains(flag), "no {flag} in {stdout}");
    }
    assert!(stdout.contains("rotlab-bench frames --frames 200 --lesson cost --size 390x844"));
    usage_error(
        &["frames", "--frames", "0"],
        "error: invalid value '0' for '--frames <N>': 0 is not in 1..=100000",
    );
    usage_error(
        &["frames", "--lesson=slerpp"],
        "error: invalid value 'slerpp' for '--lesson <NAME>'",
    );
    usage_error(
        &["frames", "--size", "10x10"],
        "error: invalid value '10x10' for '--size <WxH>': must be WIDTHxHEIGHT with each from 200 to 8192, e.g. 1280x800",
    );
    let (_, _, stderr) = rotlab_bench(&["frames", "--lesson=slerpp"]);
    assert!(
        stderr.contains("  tip: a similar value exists: 'slerp'"),
        "{stderr}"
    );
}

/// No GPU adapter (a backend this build has none of): status 1 and one line.
#[test]
fn no_adapter_is_a_runtime_failure() {
    let none = if cfg!(target_os = "macos") {
        "dx12"
    } else {
        "metal"
    };
    let args = ["frames", "--frames", "1", "--lesson", "cost"];
    let (code, _, stderr) = rotlab_bench_with(&args, &[("WGPU_BACKEND", none)]);
    assert_eq!(code, 1, "{stderr}");
    let want = "error: could not start a GPU device for offscreen rendering: ";
    assert!(stderr.starts_with(want), "{stderr}");
}

#[test]
fn a_reader_that_went_away_is_not_a_crash() {
    // `rotlab-bench frames | head -1`: the table's later lines meet a closed pipe.
    let (reader, writer) = std::io::pipe().expect("a pipe");
    drop(reader);
    let o = Command::new(env!("CARGO_BIN_EXE_rotlab-bench"))
        .args(["frames", "--frames=1", "--lesson=errata", "--size=400x300"])
        .stdout(writer)
        .output()
        .expect("rotlab-bench runs");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}
