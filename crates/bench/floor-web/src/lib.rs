//! The empty app rotlab's web build is measured against (`scripts/web-bench.mjs`): eframe and
//! wgpu as rotlab uses them, a heading and a side panel of ten labels, and nothing else. It sets
//! the same marks as rotlab's page, so the two are timed the same way: `data-first-frame-ms`
//! (`performance.now()` at the end of the first frame), `data-backend` and `data-state`.

#![cfg(target_arch = "wasm32")]

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

fn set_data(key: &str, value: &str) {
    let html = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.document_element())
        .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok());
    if let Some(html) = html {
        let _ = html.dataset().set(key, value);
    }
}

/// A `performance.mark()`, named as rotlab's are.
fn mark(name: &str) {
    if let Some(performance) = web_sys::window().and_then(|w| w.performance()) {
        let _ = performance.mark(name);
    }
}

struct Floor {
    first_frame_done: bool,
}

impl eframe::App for Floor {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        if !self.first_frame_done {
            mark("rotlab:first-ui");
        }
        egui::Panel::left("floor-side").show(ui, |ui| {
            for i in 1..=10 {
                ui.label(format!("Label {i}"));
            }
        });
        egui::CentralPanel::default().show(ui, |ui| {
            ui.heading("An empty eframe app");
        });
        if !self.first_frame_done {
            self.first_frame_done = true;
            let now = web_sys::window()
                .and_then(|w| w.performance())
                .map_or(0.0, |p| p.now());
            set_data("firstFrameMs", &format!("{now:.1}"));
            mark("rotlab:first-frame");
            set_data("state", "running");
        }
    }
}

/// Starts the app in `canvas`.
#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
    let runner = eframe::WebRunner::new();
    // `?backend=webgl|webgpu`, as rotlab reads it, so both are measured on the same backend.
    let search = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    let mut options = eframe::WebOptions::default();
    let forced = if search.contains("backend=webgl") {
        Some(egui_wgpu::wgpu::Backends::GL)
    } else if search.contains("backend=webgpu") {
        Some(egui_wgpu::wgpu::Backends::BROWSER_WEBGPU)
    } else {
        None
    };
    if let Some(backends) = forced {
        let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
        setup.instance_descriptor.backends = backends;
        options.wgpu_options.wgpu_setup = egui_wgpu::WgpuSetup::CreateNew(setup);
    }
    runner
        .start(
            canvas,
            options,
            Box::new(|cc| {
                mark("rotlab:painter-ready");
                let backend = cc
                    .wgpu_render_state
                    .as_ref()
                    .map_or("none".to_owned(), |rs| {
                        format!("{:?}", rs.adapter.get_info().backend)
                    });
                set_data("backend", &backend);
                mark("rotlab:app-created");
                Ok(Box::new(Floor {
                    first_frame_done: false,
                }))
            }),
        )
        .await
}
