//! The `rotlab` binary: the app window with no subcommand, or a command-line tool.
//!
//! One clap parser for everything: the window's flags and `render`, `completions` here, the
//! math subcommands from `rotlab::cli`. (Frame timing is `rotlab-bench frames`, crates/bench.) Exit status: 0 success; 2 a
//! usage error or bad input (clap's message, or one line `error: ...` from the math); 1 a
//! runtime failure (no GPU adapter, no display, a PNG that cannot be written).

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};
use rotlab::cli::{lesson_names, parse_size};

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
    #[command(flatten)]
    Math(rotlab::cli::MathCommand),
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

/// Why a command failed, and so its exit status.
enum Failure {
    /// Bad input found after parsing (the math): status 2.
    Input(String),
    /// The machine could not do it (GPU, display, file system): status 1.
    Runtime(String),
}

fn main() -> ExitCode {
    // clap prints help and --version to stdout (status 0) and usage errors to stderr (status 2).
    let cli = Cli::parse();
    let result = match cli.command {
        None => native::open_window(&cli.window).map_err(Failure::Runtime),
        Some(Command::Render(a)) => native::render(&a),
        Some(Command::Math(m)) => m.run().map(|out| println!("{out}")).map_err(Failure::Input),
        Some(Command::Completions { shell }) => {
            let mut out = std::io::stdout().lock();
            clap_complete::generate(shell, &mut Cli::command(), "rotlab", &mut out);
            out.flush()
                .map_err(|e| Failure::Runtime(format!("could not write the script: {e}")))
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

mod native {
    use super::{Failure, RenderArgs, Theme, WindowArgs};
    use rotlab::headless::Headless;
    use rotlab::{RotlabApp, StartOptions};

    pub fn render(a: &RenderArgs) -> Result<(), Failure> {
        let out = &a.out;
        let shown = out.display();
        // Before starting the GPU: a folder that does not exist cannot take the file, and a
        // link the app cannot follow in full would not give the handout it names.
        if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
            if !dir.is_dir() {
                return Err(Failure::Runtime(format!(
                    "could not write {shown}: the folder {} does not exist",
                    dir.display()
                )));
            }
        }
        let link = a.open.clone().or(a.lesson.clone()).unwrap_or_default();
        let check = RotlabApp::new(
            None,
            StartOptions {
                link: Some(link.clone()),
                ..Default::default()
            },
        );
        if let Some(notice) = check.notice() {
            return Err(Failure::Input(format!("--open {link}: {notice}")));
        }
        let lesson = check.current_lesson().id();
        let size = a.size;
        let mut headless =
            Headless::new(&link, size, a.theme == Theme::Dark, true).map_err(Failure::Runtime)?;
        let image = headless.render_image().map_err(Failure::Runtime)?;
        image
            .save(out)
            .map_err(|e| Failure::Runtime(format!("could not write {shown}: {e}")))?;
        eprintln!(
            "wrote {shown} ({}x{}, lesson {lesson}, {})",
            size[0],
            size[1],
            headless.adapter()
        );
        Ok(())
    }

    pub fn open_window(a: &WindowArgs) -> Result<(), String> {
        let options = StartOptions {
            link: a.open.clone().or(a.lesson.clone()),
            dark: a.theme == Theme::Dark,
            ..Default::default()
        };
        let native = eframe::NativeOptions {
            renderer: eframe::Renderer::Wgpu,
            viewport: egui::ViewportBuilder::default()
                .with_title("rotlab")
                .with_inner_size([1280.0, 800.0])
                .with_min_inner_size([360.0, 480.0]),
            ..Default::default()
        };
        eframe::run_native(
            "rotlab",
            native,
            Box::new(move |cc| Ok(Box::new(RotlabApp::from_creation_context(cc, options)))),
        )
        .map_err(|e| {
            format!(
                "could not open the rotlab window: {e}. rotlab needs a display (X11 or Wayland) and a GPU \
                 driver with Vulkan, Metal, DirectX 12 or OpenGL; on Linux without a GPU, install Mesa's \
                 lavapipe (apt-get install mesa-vulkan-drivers) and set WGPU_BACKEND=vulkan."
            )
        })
    }
}
