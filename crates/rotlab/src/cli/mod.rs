//! The `rotlab` command line: the app window with no subcommand, `render`, the math
//! subcommands (math.rs) and `completions`, in one clap parser. Native only: clap stays out of
//! the WebAssembly build (a target-specific dependency).
//!
//! ```text
//! rotlab [--lesson NAME | --open LINK] [--theme light|dark]
//! rotlab render (--lesson NAME | --open LINK) [--size WxH] [--theme light|dark] --out FILE.png
//! rotlab convert (--euler ORDER:A,B,C | --quat W,X,Y,Z | --axis-angle X,Y,Z:ANGLE
//!                 | --matrix M00,M01,M02,M10,M11,M12,M20,M21,M22)
//!                [--to-order ORDER] [--extrinsic] [--radians] [--json]
//! rotlab slerp --from W,X,Y,Z --to W,X,Y,Z --t T [--long] [--json]
//! rotlab quat (mul P Q | conj P | inv P | norm P) [--json]
//! rotlab worksheet --lesson NAME [--kinds 1,3] [--count N] [--seed S] --out FILE.pdf
//! rotlab completions SHELL
//! ```
//!
//! Exit status: 0 done; 2 a usage error (clap's message, whose first line is `error: ...`) or
//! bad input found after parsing (one line `error: ...` naming the flag: NaN, ∞, `1e999`, a
//! zero quaternion, a reflection matrix, a wrong count); 1 a runtime failure (no GPU adapter,
//! no display, a PNG that cannot be written). What `--json` prints: [`math`].
//!
//! Euler convention (rotmath's): the i-th angle turns about the i-th letter's axis; intrinsic
//! `ZYX:A,B,C` = Rz(A)·Ry(B)·Rx(C); `--extrinsic` `ZYX:A,B,C` = Rx(C)·Ry(B)·Rz(A).

// Native only: clap stays out of the WebAssembly build (a target-specific dependency).
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};

pub mod math;
mod native;

pub use math::MathCommand;
pub use native::StateFile;

/// A size in pixels as `--size` takes it, `WIDTHxHEIGHT`, each from 200 to 8192.
pub fn parse_size(s: &str) -> Result<[u32; 2], String> {
    let bad = || "must be WIDTHxHEIGHT with each from 200 to 8192, e.g. 1280x800".to_owned();
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(200..=8192).contains(&w) || !(200..=8192).contains(&h) {
        return Err(bad());
    }
    Ok([w, h])
}

/// Lesson ids as clap's possible values: `--help` lists them, and a misspelt one gets
/// "tip: a similar value exists".
#[must_use]
pub fn lesson_names() -> clap::builder::PossibleValuesParser {
    clap::builder::PossibleValuesParser::new(crate::RotlabApp::lesson_ids())
}

const MAIN_EXAMPLES: &str = "\
Examples:
  rotlab --lesson gimbal-lock --theme dark             # the window, at one lesson
  rotlab --open '#gimbal-lock?v=1&angles_deg=30,90,20'  # the window, at a link's view
  rotlab render --lesson slerp --out slerp.png
  rotlab convert --euler ZYX:30,45,60 --json
  rotlab completions bash > ~/.local/share/bash-completion/completions/rotlab

Each subcommand has its own --help.";

const RENDER_EXAMPLES: &str = "\
Examples:
  rotlab render --lesson gimbal-lock --out gimbal.png
  rotlab render --lesson=slerp --size 1920x1080 --theme dark --out slerp.png
  rotlab render --open 'https://…/#gimbal-lock?v=1&order=XYZ&angles_deg=0,90,0' --out lock.png";

const WORKSHEET_EXAMPLES: &str = "\
Examples:
  rotlab worksheet --lesson rotating-vectors --out sheet.pdf      # every kind, the first exercises
  rotlab worksheet --lesson basis-3d --kinds 4,5 --count 10 --seed 7 --out composing.pdf

The same lesson, kinds, count and seed give the same sheet. Seed 0 starts at each kind's first
exercises (values worked by hand); seed S at exercise 1000·S. Each exercise names the link that
opens it in the app; the answer key, with the worked solutions, starts on a page of its own.";

const COMPLETIONS_EXAMPLES: &str = "\
Examples:
  rotlab completions bash > ~/.local/share/bash-completion/completions/rotlab
  rotlab completions zsh > ~/.zfunc/_rotlab
  rotlab completions fish > ~/.config/fish/completions/rotlab.fish";

/// rotlab: an interactive textbook of 3D rotation
///
/// With no subcommand, opens the app window. The subcommands render a lesson to a PNG and do
/// the essay's math on the command line (all f64; angles in degrees unless --radians;
/// quaternions W,X,Y,Z).
#[derive(Debug, Parser)]
#[command(
    name = "rotlab",
    version,
    after_help = MAIN_EXAMPLES,
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(flatten)]
    window: WindowArgs,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Render one lesson offscreen to a PNG (the same pixels as the window)
    #[command(after_help = RENDER_EXAMPLES)]
    Render(RenderArgs),
    /// Write a printable worksheet of a lesson's exercises, with an answer key (PDF)
    #[command(after_help = WORKSHEET_EXAMPLES)]
    Worksheet(WorksheetArgs),
    #[command(flatten)]
    Math(MathCommand),
    /// Print a shell completion script (bash, zsh, fish; also elvish, powershell)
    #[command(after_help = COMPLETIONS_EXAMPLES)]
    Completions {
        /// The shell
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
}

/// The window's flags (no subcommand).
#[derive(Debug, Args)]
struct WindowArgs {
    /// The lesson to open
    #[arg(long, value_name = "NAME", value_parser = lesson_names(), conflicts_with = "open")]
    lesson: Option<String>,
    /// Open the view a link shows: a rotlab web address, or its part from '#' (what "Copy
    /// link" copies). It wins over the lesson and settings remembered from the last run.
    #[arg(long, value_name = "LINK")]
    open: Option<String>,
    /// The colour theme
    #[arg(long, value_enum, default_value_t = Theme::Light)]
    theme: Theme,
}

#[derive(Debug, Args)]
#[command(group = clap::ArgGroup::new("what").required(true).args(["lesson", "open"]))]
struct RenderArgs {
    /// The lesson to render, at its start
    #[arg(long, value_name = "NAME", value_parser = lesson_names())]
    lesson: Option<String>,
    /// Render the view a link shows (a rotlab web address, or its part from '#'): a handout
    /// from a link. A link that cannot be followed in full is an error
    #[arg(long, value_name = "LINK")]
    open: Option<String>,
    /// The image size in pixels, WIDTHxHEIGHT, each from 200 to 8192
    #[arg(long, value_name = "WxH", value_parser = parse_size, default_value = "1280x800")]
    size: [u32; 2],
    /// The colour theme
    #[arg(long, value_enum, default_value_t = Theme::Light)]
    theme: Theme,
    /// The PNG file to write
    #[arg(long, value_name = "FILE.png", value_parser = parse_png_path)]
    out: PathBuf,
}

#[derive(Debug, Args)]
struct WorksheetArgs {
    /// The lesson whose exercises the sheet holds
    #[arg(long, value_name = "NAME", value_parser = lesson_names())]
    lesson: String,
    /// Which kinds, numbered as the lesson's Practice part shows them (default: all), taken in
    /// turn
    #[arg(long, value_name = "K,K…", value_delimiter = ',')]
    kinds: Option<Vec<usize>>,
    /// How many exercises, 1 to 40
    #[arg(long, value_name = "N", default_value_t = 8)]
    count: usize,
    /// Which exercises: 0 for each kind's first ones
    #[arg(long, value_name = "S", default_value_t = 0)]
    seed: u64,
    /// The PDF file to write
    #[arg(long, value_name = "FILE.pdf", value_parser = parse_pdf_path)]
    out: PathBuf,
}

fn parse_pdf_path(s: &str) -> Result<PathBuf, String> {
    if s.to_ascii_lowercase().ends_with(".pdf") {
        Ok(PathBuf::from(s))
    } else {
        Err("must name a .pdf file".to_owned())
    }
}

/// `rotlab worksheet`: the sheet for the flags, written whole or not at all.
fn worksheet(a: &WorksheetArgs) -> Result<(), Failure> {
    let sheet = crate::worksheet::Worksheet::new(&a.lesson, a.kinds.as_deref(), a.count, a.seed)
        .map_err(Failure::Input)?;
    let pdf = sheet.to_pdf().map_err(Failure::Runtime)?;
    write_atomically(&a.out, &pdf)
        .map_err(|e| Failure::Runtime(format!("could not write {}: {e}", a.out.display())))?;
    write_stdout(
        format!(
            "wrote {}: {} exercises of {} and their answer key\n",
            a.out.display(),
            a.count,
            a.lesson
        )
        .as_bytes(),
    )
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Theme {
    Light,
    Dark,
}

fn parse_png_path(s: &str) -> Result<PathBuf, String> {
    if s.to_ascii_lowercase().ends_with(".png") {
        Ok(PathBuf::from(s))
    } else {
        Err("must name a .png file".to_owned())
    }
}

/// Writes `bytes` to stdout. A reader that stops reading (`rotlab quat norm 3,4,0,0 | true`) is
/// not a failure: the rest is not wanted.
fn write_stdout(bytes: &[u8]) -> Result<(), Failure> {
    let mut stdout = std::io::stdout().lock();
    match stdout.write_all(bytes).and_then(|()| stdout.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(Failure::Runtime(format!("could not write to stdout: {e}")))
        }
        _ => Ok(()),
    }
}

/// Writes `bytes` to `path` whole or not at all: into a temporary file in the same folder,
/// flushed and synced to disk, then renamed over `path`. On any error the file at `path` is as
/// it was, and the temporary file is gone.
pub fn write_atomically(path: &std::path::Path, bytes: &[u8]) -> std::io::Result<()> {
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    let temporary = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let written = (|| {
        let mut file = std::fs::File::create_new(&temporary)?;
        file.write_all(bytes)?;
        file.flush()?;
        file.sync_all()?;
        std::fs::rename(&temporary, path)
    })();
    if written.is_err() {
        let _ = std::fs::remove_file(&temporary);
    }
    written
}

/// Why a command failed, and so its exit status.
enum Failure {
    /// Bad input found after parsing (the math): status 2.
    Input(String),
    /// The machine could not do it (GPU, display, file system): status 1.
    Runtime(String),
}

/// Runs the `rotlab` command line: parses `std::env::args`, runs the command, and gives the
/// exit status.
#[must_use]
pub fn main() -> ExitCode {
    // clap prints help and --version to stdout (status 0) and usage errors to stderr (status 2).
    let cli = Cli::parse();
    let result = match cli.command {
        None => native::open_window(&cli.window).map_err(Failure::Runtime),
        Some(Command::Render(a)) => native::render(&a),
        Some(Command::Worksheet(a)) => worksheet(&a),
        Some(Command::Math(m)) => m
            .run()
            .map_err(Failure::Input)
            .and_then(|out| write_stdout(format!("{out}\n").as_bytes())),
        Some(Command::Completions { shell }) => {
            // Made whole first: clap_complete panics on a failed write.
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "rotlab", &mut script);
            write_stdout(&script)
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(2)
        }
        Err(Failure::Runtime(msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(1)
        }
    }
}
