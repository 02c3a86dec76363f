//! `rotlab render`, run for real: the binary starts a GPU device
//! (lavapipe in CI: `WGPU_BACKEND=vulkan`, see scripts/test.sh), draws offscreen, and we read
//! what it wrote. A few seconds in all: small sizes, one frame per lesson.

use std::path::PathBuf;
use std::process::Command;

fn rotlab(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(args)
        .output()
        .expect("run rotlab");
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn temp_png(name: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-headless-{name}.png"));
    let _ = std::fs::remove_file(&p);
    p
}

/// Pixels of a strong colour (the figures' red, green and blue rings, arrows and axes): egui's
/// own widgets and text are greys, so these come only from the 3D figure.
fn saturated_pixels(img: &image::RgbaImage, rows: std::ops::Range<u32>) -> usize {
    saturated_pixels_in(img, 0..img.width(), rows, 96)
}

/// Pixels whose strongest and weakest channels differ by more than `chroma` (of 255): colour,
/// not the greys of text and panels.
fn saturated_pixels_in(
    img: &image::RgbaImage,
    cols: std::ops::Range<u32>,
    rows: std::ops::Range<u32>,
    chroma: u8,
) -> usize {
    rows.flat_map(|y| cols.clone().map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let [r, g, b, _] = img.get_pixel(x, y).0;
            r.max(g).max(b) - r.min(g).min(b) > chroma
        })
        .count()
}

/// Renders `lesson` with `extra` flags; returns the decoded image after checking the file is a
/// PNG and that the binary said what it wrote.
fn render(lesson: &str, extra: &[&str], name: &str) -> image::RgbaImage {
    let out = temp_png(name);
    let out_s = out.to_str().unwrap();
    let mut args = vec!["render", "--lesson", lesson, "--out", out_s];
    args.extend_from_slice(extra);
    let (code, stdout, stderr) = rotlab(&args);
    assert_eq!(code, 0, "{args:?}: {stderr}");
    assert!(stdout.is_empty(), "{stdout}");
    // (the Vulkan loader may add its own lines, e.g. about XDG_RUNTIME_DIR)
    let wrote = stderr
        .lines()
        .find(|l| l.starts_with("wrote "))
        .unwrap_or_else(|| panic!("no 'wrote' line: {stderr}"));
    assert!(
        wrote.starts_with(&format!("wrote {out_s} (")) && wrote.contains(lesson),
        "{wrote}"
    );
    if let Ok(want) = std::env::var("ROTLAB_EXPECT_BACKEND") {
        assert!(wrote.ends_with(&format!(" on {want})")), "{wrote}");
    }
    let bytes = std::fs::read(&out).expect("the PNG was written");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let img = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
        .expect("decodes as PNG")
        .to_rgba8();
    let _ = std::fs::remove_file(&out);
    img
}

#[test]
fn render_writes_a_png_of_the_requested_size_with_the_figure_drawn() {
    // 640x400: the narrow layout, the figure below the lesson's text (top ~40% of the image)
    let img = render("gimbal-lock", &["--size=640x400"], "gimbal-lock");
    assert_eq!(img.dimensions(), (640, 400));
    let figure = saturated_pixels(&img, 200..400);
    let area = 640 * 200;
    assert!(
        figure > area / 20,
        "the gimbal's rings should colour the figure area: {figure} of {area} pixels"
    );
    // the default size, dark theme: the figure left of the lesson's controls (the side panel's
    // selected lesson is a strong blue too, and some text is orange: both left out or too few)
    let img = render("gimbal-lock", &["--theme", "dark"], "gimbal-lock-dark");
    assert_eq!(img.dimensions(), (1280, 800), "--size defaults to 1280x800");
    let [r, g, b, _] = img.get_pixel(1279, 799).0;
    assert!(
        r.max(g).max(b) < 100,
        "dark theme: a dark background, got {r},{g},{b}"
    );
    // On the dark scene the rings are tints, lighter for 3:1 on their dark side: less chroma.
    let figure = saturated_pixels_in(&img, 240..750, 130..515, 48);
    let area = 510 * 385;
    assert!(
        figure > area / 20,
        "the gimbal's rings should colour the figure: {figure} of {area} pixels"
    );
}

/// A handout from a link: `render --open` draws the link's state, not the lesson's start.
#[test]
fn render_open_draws_the_state_the_link_names() {
    let start = render("gimbal-lock", &["--size=640x400"], "open-start");
    let out = temp_png("open-link");
    let out_s = out.to_str().unwrap();
    let link = "https://example.org/rotlab/#gimbal-lock?v=1&angles_deg=0,90,0&order=XYZ";
    let (code, _, stderr) = rotlab(&["render", "--open", link, "--size=640x400", "--out", out_s]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.contains("lesson gimbal-lock"), "{stderr}");
    let linked = image::open(&out).expect("the PNG was written").to_rgba8();
    let _ = std::fs::remove_file(&out);
    let differ = start
        .pixels()
        .zip(linked.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        differ > 640 * 400 / 50,
        "the locked gimbal looks different from the start: {differ} pixels differ"
    );
}

/// The two MSAA paths: a software rasterizer (lavapipe here, what the image tests and CI see)
/// draws figures without MSAA; `ROTLAB_MSAA=4` takes the GPU path (4×, what a GPU user sees),
/// whose edges blend: more distinct colours in the figure.
#[test]
fn figures_take_the_msaa_path_of_their_adapter() {
    let draw = |msaa: Option<&str>, name: &str| {
        let out = temp_png(name);
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_rotlab"));
        cmd.args([
            "render",
            "--lesson",
            "gimbal-lock",
            "--size=640x400",
            "--out",
        ])
        .arg(&out)
        .env_remove("ROTLAB_MSAA");
        if let Some(m) = msaa {
            cmd.env("ROTLAB_MSAA", m);
        }
        let o = cmd.output().expect("run rotlab");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let img = image::open(&out).expect("a PNG").to_rgba8();
        let _ = std::fs::remove_file(&out);
        img
    };
    let (plain, one, four) = (
        draw(None, "msaa-auto"),
        draw(Some("1"), "msaa-1"),
        draw(Some("4"), "msaa-4"),
    );
    let lavapipe = std::env::var("ROTLAB_EXPECT_BACKEND").is_ok_and(|b| b == "Vulkan");
    if lavapipe {
        assert!(
            plain == one,
            "lavapipe (a CPU adapter) draws figures without MSAA"
        );
    } else {
        println!(
            "skipped: the default path is checked on lavapipe only (ROTLAB_EXPECT_BACKEND=Vulkan)"
        );
    }
    // The figure: the top 200 rows of the narrow layout.
    let colours = |img: &image::RgbaImage| {
        let mut set = std::collections::HashSet::new();
        for y in 200..400 {
            for x in 0..640 {
                set.insert(img.get_pixel(x, y).0);
            }
        }
        set.len()
    };
    let (c1, c4) = (colours(&one), colours(&four));
    assert!(one != four, "ROTLAB_MSAA=4 draws differently");
    assert!(
        c4 > c1 + c1 / 4,
        "4× blends edges: {c4} colours against {c1} without MSAA"
    );
}

#[test]
fn a_write_that_fails_part_way_leaves_the_old_png_and_exits_1() {
    // A folder of its own: the other tests write their PNGs, through temporary files, beside
    // each other in parallel, and one of theirs must not read as left by this write.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("a-write-that-fails");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a folder for the test");
    let out = dir.join("kept.png");
    let good = render("errata", &["--size", "320x240"], "kept-first");
    good.save(&out).expect("a good PNG to keep");
    let before = std::fs::read(&out).unwrap();
    // A file-size limit of 8 KiB, with SIGXFSZ ignored so that the write fails with EFBIG, as it
    // would on a full disk: the new, larger PNG cannot be written.
    let status = Command::new("bash")
        .args(["-c", "ulimit -f 8; trap '' XFSZ; exec \"$0\" \"$@\""])
        .arg(env!("CARGO_BIN_EXE_rotlab"))
        .args(["render", "--lesson", "slerp", "--size", "800x600", "--out"])
        .arg(&out)
        .env("MESA_SHADER_CACHE_DISABLE", "true")
        .output()
        .expect("run rotlab under a file-size limit");
    let stderr = String::from_utf8_lossy(&status.stderr);
    assert_eq!(status.status.code(), Some(1), "{stderr}");
    assert!(stderr.starts_with("error: could not write"), "{stderr}");
    assert_eq!(
        std::fs::read(&out).unwrap(),
        before,
        "the old PNG is as it was"
    );
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "no temporary file left: {left:?}");
}

#[test]
fn what_the_window_remembers_is_saved_whole_or_not_at_all() {
    use rotlab::cli::StateFile;
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("state-file");
    let _ = std::fs::remove_dir_all(&dir);
    let file = StateFile::at(dir.join("state.json"));
    assert_eq!(file.load(), None, "nothing saved yet");
    file.save(r#"{"v":1,"lesson":"slerp"}"#).expect("saved");
    file.save(r#"{"v":1,"lesson":"cost"}"#)
        .expect("saved again");
    assert_eq!(file.load().as_deref(), Some(r#"{"v":1,"lesson":"cost"}"#));
    // A save that cannot be put in place (a folder stands at the path) fails, and leaves what
    // was there and no temporary file.
    let blocked = dir.join("blocked");
    std::fs::create_dir_all(blocked.join("inside")).unwrap();
    assert!(StateFile::at(blocked.clone()).save("{}").is_err());
    assert!(blocked.join("inside").is_dir(), "the folder is as it was");
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(sorted, ["blocked", "state.json"], "no temporary file left");
}
