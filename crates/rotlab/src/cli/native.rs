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
