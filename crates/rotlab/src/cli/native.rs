//! The commands that need a GPU or a display: `render` and the app window.

use super::{Failure, RenderArgs, Theme, WindowArgs};
use crate::headless::Headless;
use crate::{RotlabApp, StartOptions};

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
    // Encoded whole, then written whole or not at all: a full disk or a write cut short
    // leaves the file that was there.
    let mut png = Vec::new();
    image
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| Failure::Runtime(format!("could not encode the PNG: {e}")))?;
    super::write_atomically(out, &png)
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
    let state_file = StateFile::in_storage_dir();
    let options = StartOptions {
        link: a.open.clone().or(a.lesson.clone()),
        dark: a.theme == Theme::Dark,
        stored: state_file.as_ref().and_then(StateFile::load),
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
        Box::new(move |cc| {
            let app = RotlabApp::from_creation_context(cc, options);
            Ok(Box::new(WindowApp { app, state_file }))
        }),
    )
    .map_err(|e| {
        format!(
            "could not open the rotlab window: {e}. rotlab needs a display (X11 or Wayland) and a GPU \
             driver with Vulkan, Metal, DirectX 12 or OpenGL; on Linux without a GPU, install Mesa's \
             lavapipe (apt-get install mesa-vulkan-drivers) and set WGPU_BACKEND=vulkan."
        )
    })
}

/// Where the window keeps what the app remembers between runs (`RotlabApp::stored`): a JSON
/// file of its own, written whole or not at all. eframe's own file (`app.ron`, the window's
/// size and place) is written in place, so a save cut short could leave it unreadable; that
/// loses a window size, never a learner's work.
#[derive(Clone, Debug)]
pub struct StateFile {
    path: std::path::PathBuf,
}

impl StateFile {
    /// `state.json` in eframe's folder for the app (`~/.local/share/rotlab` on Linux).
    #[must_use]
    pub fn in_storage_dir() -> Option<Self> {
        eframe::storage_dir("rotlab").map(|dir| Self::at(dir.join("state.json")))
    }

    #[must_use]
    pub fn at(path: std::path::PathBuf) -> Self {
        Self { path }
    }

    /// What was saved, if there is a readable file.
    #[must_use]
    pub fn load(&self) -> Option<String> {
        std::fs::read_to_string(&self.path).ok()
    }

    /// Saves `stored` whole, or leaves the file as it was.
    pub fn save(&self, stored: &str) -> std::io::Result<()> {
        if let Some(dir) = self.path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        super::write_atomically(&self.path, stored.as_bytes())
    }
}

/// The app in its window, saving to its [`StateFile`] when eframe saves (every few seconds of
/// change, and at exit).
struct WindowApp {
    app: RotlabApp,
    state_file: Option<StateFile>,
}

impl eframe::App for WindowApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        eframe::App::ui(&mut self.app, ui, frame);
    }

    fn save(&mut self, _storage: &mut dyn eframe::Storage) {
        if let Some(file) = &self.state_file {
            if let Err(e) = file.save(&self.app.stored()) {
                eprintln!("rotlab: could not save what it remembers: {e}");
            }
        }
    }

    fn persist_egui_memory(&self) -> bool {
        eframe::App::persist_egui_memory(&self.app)
    }

    fn auto_save_interval(&self) -> std::time::Duration {
        eframe::App::auto_save_interval(&self.app)
    }
}
