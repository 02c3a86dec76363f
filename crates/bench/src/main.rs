//! `rotlab-bench`: rotlab's measuring tools, kept out of the product. It drives the app
//! offscreen through `rotlab::headless` and prints Markdown tables of ratios against floors
//! measured in the same run (docs/benchmarks.md says which command gives which table).

use std::process::ExitCode;
use std::time::{Duration, Instant};

use clap::{Args, Parser, Subcommand};
use rotlab::cli::{lesson_names, parse_size};
use rotlab::headless::{FrameTimes, Headless};
use rotlab::RotlabApp;

mod floor;
mod stats;

use floor::Floor;
use stats::stats;

const FRAMES_EXAMPLES: &str = "\
Examples:
  rotlab-bench frames                                  # every lesson, 60 frames each
  rotlab-bench frames --turn                           # figures turned every frame, as in a drag
  rotlab-bench frames --idle-pair                      # an unchanged figure against none
  rotlab-bench frames --frames 200 --lesson cost --size 390x844";

/// rotlab's measuring tools
#[derive(Debug, Parser)]
#[command(name = "rotlab-bench", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Time frames offscreen, lesson by lesson and against two floors (the shell alone, and a
    /// text page as long as the longest lesson), and print a Markdown table
    #[command(after_help = FRAMES_EXAMPLES)]
    Frames(FramesArgs),
}

#[derive(Debug, Args)]
struct FramesArgs {
    /// Frames timed per lesson (after 3 warm-up frames)
    #[arg(long, value_name = "N", default_value_t = 60,
          value_parser = clap::value_parser!(u32).range(1..=100_000))]
    frames: u32,
    /// Time only this lesson [default: every lesson]
    #[arg(long, value_name = "NAME", value_parser = lesson_names())]
    lesson: Option<String>,
    /// The frame size in pixels, WIDTHxHEIGHT, each from 200 to 8192
    #[arg(long, value_name = "WxH", value_parser = parse_size, default_value = "1280x800")]
    size: [u32; 2],
    /// Turn each lesson's figure a little before every frame, as a drag does, so its 3D pass
    /// runs every frame (without it, an unchanged figure is not drawn again)
    #[arg(long, conflicts_with = "idle_pair")]
    turn: bool,
    /// Instead of the floors: for each lesson with a 3D figure, frames while the pointer moves
    /// between two entries of the lesson list (a hover changes, the figure does not), against
    /// the same frames with the figures removed
    #[arg(long)]
    idle_pair: bool,
}

/// Prints one line of a table. A reader that stops reading (`rotlab-bench frames | head`)
/// ends the program quietly, not with a panic.
macro_rules! out {
    ($($arg:tt)*) => { print_line(&format!($($arg)*)) };
}

fn print_line(line: &str) {
    use std::io::Write as _;
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = writeln!(stdout, "{line}").and_then(|()| stdout.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: could not write the table: {e}");
        std::process::exit(1);
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Frames(a) if a.idle_pair => idle_pair(&a),
        Command::Frames(a) => frames(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("error: {msg}");
            ExitCode::from(1)
        }
    }
}

/// A page being timed: a lesson, or a floor drawn on the same device and target, with what
/// the measurement changes about its frames and counts of what they drew.
struct Page {
    headless: Headless,
    floor: Option<Floor>,
    /// Where the pointer is for the next frame (`None`: not over the window).
    pointer: Option<egui::Pos2>,
    /// Drop the 3D figures' paint callbacks before drawing: the same frame with the figures'
    /// rectangles left empty (`--idle-pair`'s "figure removed" side).
    drop_figures: bool,
    /// Characters of text egui laid out in the last frame (every galley, shown or clipped).
    text_chars: usize,
    /// 3D figures (paint callbacks) in the last frame, before any were dropped.
    figures: usize,
}

impl Page {
    fn lesson(lesson: &str, size: [u32; 2]) -> Result<Self, String> {
        Ok(Self {
            headless: Headless::new(lesson, size, false, false)?,
            floor: None,
            pointer: None,
            drop_figures: false,
            text_chars: 0,
            figures: 0,
        })
    }

    fn floor(floor: Floor, size: [u32; 2]) -> Result<Self, String> {
        let mut page = Self::lesson(RotlabApp::lesson_ids()[0], size)?;
        page.floor = Some(floor);
        Ok(page)
    }

    fn frame(&mut self) -> Result<FrameTimes, String> {
        let events = self
            .pointer
            .map(egui::Event::PointerMoved)
            .into_iter()
            .collect();
        let floor = &self.floor;
        let (mut chars, mut figures) = (0, 0);
        let drop_figures = self.drop_figures;
        let times = self.headless.frame_with(
            events,
            |ui, app| match floor {
                Some(floor) => floor.show(ui),
                None => app.show(ui),
            },
            |shapes| {
                let is_figure =
                    |c: &egui::epaint::ClippedShape| matches!(c.shape, egui::Shape::Callback(_));
                chars = shapes.iter().map(|c| text_chars(&c.shape)).sum();
                figures = shapes.iter().filter(|c| is_figure(c)).count();
                if drop_figures {
                    shapes.retain(|c| !is_figure(c));
                }
            },
        )?;
        (self.text_chars, self.figures) = (chars, figures);
        Ok(times)
    }
}

fn text_chars(shape: &egui::Shape) -> usize {
    match shape {
        egui::Shape::Text(t) => t.galley.text().chars().count(),
        egui::Shape::Vec(shapes) => shapes.iter().map(text_chars).sum(),
        _ => 0,
    }
}

fn lessons(a: &FramesArgs) -> Vec<String> {
    match &a.lesson {
        Some(l) => vec![l.clone()],
        None => RotlabApp::lesson_ids()
            .into_iter()
            .map(str::to_owned)
            .collect(),
    }
}

/// `frames`: every lesson (or one) against the two floors.
fn frames(a: &FramesArgs) -> Result<(), String> {
    let frames = a.frames as usize;
    let size = a.size;
    let lessons = lessons(a);
    // The text page floor is as long as the longest lesson's text: counted in a window
    // tall enough to show each lesson whole (egui paints only what is in view).
    let mut longest = 0;
    for lesson in RotlabApp::lesson_ids() {
        let mut page = Page::lesson(lesson, [size[0], 4096])?;
        page.frame()?;
        page.frame()?;
        longest = longest.max(page.text_chars);
    }
    let floors = [Floor::Shell, Floor::TextPage(longest)];
    let mut rows = Vec::new();
    let mut adapter = String::new();
    for page in floors
        .iter()
        .map(|f| (f.name().to_owned(), Some(f.clone())))
        .chain(lessons.iter().map(|l| (l.clone(), None)))
    {
        let (name, floor) = page;
        let is_lesson = floor.is_none();
        let mut h = match floor {
            Some(f) => Page::floor(f, size)?,
            None => Page::lesson(&name, size)?,
        };
        adapter = h.headless.adapter();
        // The first frame starts cold (a new egui context: fonts, glyph atlas, layout, GPU
        // resources); two more warm up before the timed ones.
        let first = h.frame()?;
        for _ in 0..2 {
            h.frame()?;
        }
        let mut totals = Vec::with_capacity(frames);
        let (mut egui, mut prepare, mut gpu) = (Vec::new(), Vec::new(), Vec::new());
        let mut extras = Vec::new();
        for _ in 0..frames {
            if a.turn {
                turn_figure(&mut h.headless);
            }
            let t = h.frame()?;
            totals.push(t.total());
            egui.push(t.egui);
            prepare.push(t.prepare);
            gpu.push(t.gpu);
            if is_lesson {
                extras.push(per_frame_extras(&h.headless.app));
            }
        }
        rows.push((
            name,
            stats(&totals),
            [&egui, &prepare, &gpu].map(|s| stats(s).median_ms),
            [first.total(), first.egui].map(|d| d.as_secs_f64() * 1e3),
            (!extras.is_empty()).then(|| stats(&extras).median_ms),
        ));
    }
    let text_page = rows[1].1.median_ms;
    let [text_page_first, _] = rows[1].3;
    out!("| page | median ms | p95 ms | egui ms (median) | prepare ms (median) | GPU wait ms (median) | × text page | first frame ms | its egui ms | first frame × text page's | link + exercise ms (median) |");
    out!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    // Lessons first, in the app's order, then the two floors (which have no link).
    for (name, s, [egui, prepare, gpu], [first, first_egui], extras) in
        rows[2..].iter().chain(&rows[..2])
    {
        let extras = extras.map_or("–".to_owned(), |ms| format!("{ms:.3}"));
        out!(
            "| {name} | {:.2} | {:.2} | {egui:.2} | {prepare:.2} | {gpu:.2} | {:.2} | {first:.1} | {first_egui:.1} | {:.2} | {extras} |",
            s.median_ms,
            s.p95_ms,
            s.median_ms / text_page,
            first / text_page_first,
        );
    }
    out!(
        "\n{frames} frames per page at {}x{} on {adapter}; the text page has {longest} characters, as many as the longest lesson{}",
        size[0],
        size[1],
        if a.turn { "; figures turned every frame" } else { "" }
    );
    Ok(())
}

/// `frames --idle-pair`: a figure whose content did not change should cost nothing
/// to show again. Each lesson with a figure runs twice, in alternating blocks of five frames
/// (so a change of machine load falls on both): with its figures, and with their paint
/// callbacks removed (the figure's rectangle left empty). In both, every frame the pointer
/// moves between two lesson-list entries, so egui repaints a hover while the figure stays
/// the same.
fn idle_pair(a: &FramesArgs) -> Result<(), String> {
    let (frames, size) = (a.frames as usize, a.size);
    // Two entries of the side panel's lesson list (points, at any window of 760+ points wide).
    let hovers = [egui::pos2(100.0, 140.0), egui::pos2(100.0, 163.0)];
    out!("| lesson | figures | idle figure: median ms | figure removed: median ms | ratio |");
    out!("|---|---:|---:|---:|---:|");
    let mut adapter = String::new();
    for lesson in lessons(a) {
        let start = |drop_figures| -> Result<Page, String> {
            let mut h = Page::lesson(&lesson, size)?;
            h.drop_figures = drop_figures;
            for _ in 0..3 {
                h.frame()?;
            }
            Ok(h)
        };
        let mut runs = [start(true)?, start(false)?];
        let figures = runs[1].figures;
        if figures == 0 {
            continue;
        }
        adapter = runs[0].headless.adapter();
        let mut times = [Vec::new(), Vec::new()];
        for block in 0..frames.div_ceil(5) {
            for (h, t) in runs.iter_mut().zip(&mut times) {
                for i in 0..5.min(frames - block * 5) {
                    h.pointer = Some(hovers[i % 2]);
                    t.push(h.frame()?.total());
                }
            }
        }
        let [removed, idle] = times.map(|t| stats(&t).median_ms);
        out!(
            "| {lesson} | {figures} | {idle:.2} | {removed:.2} | {:.2} |",
            idle / removed
        );
    }
    out!(
        "\n{frames} frames per side at {}x{} on {adapter}; the pointer moves between two lesson-list entries every frame",
        size[0], size[1]
    );
    Ok(())
}

/// What the app does every frame beside drawing, timed on its own for the table's last
/// column: the web page writes the lesson's link from its state (web.rs, `sync_page`), and
/// the Practice part makes its exercise again from the seed (that part is drawn every
/// frame, so this time is also inside the egui column).
fn per_frame_extras(app: &RotlabApp) -> Duration {
    let lesson = app.current_lesson();
    let state = lesson.state();
    let practice = &state["practice"];
    let [kind, number] = ["kind", "number"].map(|k| practice[k].as_u64().unwrap_or_default());
    let kinds = lesson.kinds();
    let t = Instant::now();
    std::hint::black_box(app.fragment());
    if let Some(k) = kinds.get(kind as usize) {
        std::hint::black_box(k.exercise(lesson.id(), kind as usize, number));
    }
    t.elapsed()
}

/// Turns the current lesson's figure camera by 1° of yaw (lessons without one: nothing).
fn turn_figure(h: &mut Headless) {
    let lesson = h.app.current_lesson_mut();
    let mut state = lesson.state();
    if let Some(yaw) = state["camera"]["yaw"].as_f64() {
        state["camera"]["yaw"] = serde_json::json!(yaw + 1f64.to_radians());
        let _ = lesson.set_state(state);
    }
}
