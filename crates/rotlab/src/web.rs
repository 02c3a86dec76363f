//! The browser entry point: `web/main.js` loads the module and calls [`start`] with the page's
//! canvas.
//!
//! What this adds around [`RotlabApp`]:
//! - the backend: WebGPU when the browser has a working adapter, WebGL2 otherwise (eframe's
//!   default); `?backend=webgl` or `?backend=webgpu` forces one;
//! - links (see [`crate::link`]): `location.hash` opens a lesson and its state at start and
//!   when the learner changes it (Back, Forward, an edited address: eframe's `hashchange`
//!   listener asks for the frame that reads it); the address follows what the learner does, as
//!   [`crate::address_bar`] decides: a change of lesson is a new history entry, a change
//!   inside a lesson replaces the entry, at most every 250 ms;
//! - memory: eframe's storage (the browser's local storage) keeps the last lesson, every
//!   lesson's settings and a chosen theme (see `RotlabApp::stored`); a link wins over it;
//! - the theme follows `prefers-color-scheme` at start, and `prefers-reduced-motion` turns
//!   egui's animations off;
//! - a panic: eframe's panic handler records it and stops the app, and the trap reaches
//!   main.js's `error` listener, which shows [`panic_message`] in the page's error box, never a
//!   frozen or blank canvas;
//! - for tests and measurements, on `<html>`: `data-backend` (`BrowserWebGpu` or `Gl`),
//!   `data-lessons` (every lesson's id, in the app's order), `data-lesson` (the current lesson
//!   id), `data-link` (the fragment for what is shown, unthrottled), `data-lesson-state` (the
//!   lesson's state as JSON), `data-exercise` (the practice exercise last shown: lesson, kind,
//!   number and its parameters),
//!   `data-first-frame-ms` (`performance.now()` at the end of the first frame, i.e.
//!   milliseconds since navigation), `data-state` (`running` from the second frame, once all
//!   of these are written; `error` when the page shows its error box), `data-wasm-memory-bytes`
//!   (the module's linear memory, updated when the lesson changes), and one console line
//!   `rotlab: backend=… adapter=…`; and `window.rotlabFrames`, the frames run so far (for
//!   scripts/web-bench.mjs's frame times).

use std::cell::RefCell;

use egui_wgpu::wgpu;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::address_bar::{AddressBar, AddressWrite};
use crate::parallel_dom::web::{listen, InputQueue, Listener, MirrorPlugin};
use crate::{RotlabApp, StartOptions};

thread_local! {
    /// The runner, for [`panic_message`] (eframe's handler keeps the panic's summary in it).
    static RUNNER: RefCell<Option<eframe::WebRunner>> = const { RefCell::new(None) };
}

/// The message and call stack of the panic that stopped the app, or `undefined` if none:
/// main.js's `error` listener asks, to say in the page what stopped it.
#[wasm_bindgen]
#[must_use]
pub fn panic_message() -> Option<String> {
    let summary = RUNNER.with(|r| r.borrow().as_ref()?.panic_summary())?;
    Some(format!("{}\n\n{}", summary.message(), summary.callstack()))
}

/// Starts the app in `canvas`. Rejects with a readable message when no graphics backend can be
/// started (the page then shows its error box).
#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
    let runner = eframe::WebRunner::new(); // installs eframe's panic handler
    RUNNER.with(|r| *r.borrow_mut() = Some(runner.clone()));
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);

    let window = web_sys::window().ok_or("no window")?;
    let search = window.location().search().unwrap_or_default();
    let backends = requested_backends(&search)?;

    let mut web_options = eframe::WebOptions::default();
    if let Some(backends) = backends {
        let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
        setup.instance_descriptor.backends = backends;
        web_options.wgpu_options.wgpu_setup = egui_wgpu::WgpuSetup::CreateNew(setup);
    }

    let location = window.location();
    let options = StartOptions {
        link: Some(location.hash().unwrap_or_default()).filter(|h| h.len() > 1),
        dark: prefers_dark(&window),
        reduced_motion: media_matches(&window, "(prefers-reduced-motion: reduce)"),
        stored: None, // from eframe's storage
        // The address without ?backend= (a link should not force the sender's backend).
        link_base: Some(format!(
            "{}{}",
            location.origin().unwrap_or_default(),
            location.pathname().unwrap_or_default()
        )),
    };

    runner
        .start(
            canvas,
            web_options,
            Box::new(move |cc| {
                // eframe has made its painter: adapter, device, surface, egui's pipelines.
                mark("rotlab:painter-ready");
                let app = WebApp::new(cc, options).map_err(|e| format!("{e:?}"))?;
                Ok(Box::new(app))
            }),
        )
        .await
        .map_err(|e| {
            let text = e.as_string().unwrap_or_else(|| format!("{e:?}"));
            JsValue::from_str(&format!(
                "the graphics backend could not be started: {text}"
            ))
        })
}

/// `?backend=webgl|webgpu`: which wgpu backends to allow; `None` lets eframe choose.
fn requested_backends(search: &str) -> Result<Option<wgpu::Backends>, String> {
    let Some(value) = query_value(search, "backend") else {
        return Ok(None);
    };
    match value.to_ascii_lowercase().as_str() {
        "" | "auto" => Ok(None),
        "webgl" | "webgl2" | "gl" => Ok(Some(wgpu::Backends::GL)),
        "webgpu" => Ok(Some(wgpu::Backends::BROWSER_WEBGPU)),
        other => Err(format!("unknown backend '{other}' in the address: use ?backend=webgpu, ?backend=webgl or leave it out")),
    }
}

/// The value of `key` in a `?a=1&b=2` query string (no percent decoding: values are plain words).
fn query_value<'a>(search: &'a str, key: &str) -> Option<&'a str> {
    search
        .trim_start_matches('?')
        .split('&')
        .filter_map(|pair| pair.split_once('=').or(Some((pair, ""))))
        .find(|(k, _)| *k == key)
        .map(|(_, v)| v)
}

fn prefers_dark(window: &web_sys::Window) -> bool {
    media_matches(window, "(prefers-color-scheme: dark)")
}

fn media_matches(window: &web_sys::Window, query: &str) -> bool {
    window
        .match_media(query)
        .ok()
        .flatten()
        .is_some_and(|m| m.matches())
}

fn html_element() -> Option<web_sys::HtmlElement> {
    web_sys::window()?
        .document()?
        .document_element()?
        .dyn_into()
        .ok()
}

fn set_data(key: &str, value: &str) {
    if let Some(html) = html_element() {
        let _ = html.dataset().set(key, value);
    }
}

/// The size of the module's linear memory (it only grows), for scripts/web-bench.mjs.
fn wasm_memory_bytes() -> u32 {
    wasm_bindgen::memory()
        .unchecked_into::<js_sys::WebAssembly::Memory>()
        .buffer()
        .unchecked_into::<js_sys::ArrayBuffer>()
        .byte_length()
}

/// A `performance.mark()`, for scripts/web-bench.mjs's breakdown of the start.
fn mark(name: &str) {
    if let Some(performance) = web_sys::window().and_then(|w| w.performance()) {
        let _ = performance.mark(name);
    }
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// [`RotlabApp`] plus the page around it: the address bar and the `data-*` attributes.
struct WebApp {
    inner: RotlabApp,
    address: AddressBar,
    /// The address the page was opened at, until [`WebApp::introduce`] takes it.
    introduced: bool,
    /// The lesson and the practice exercise last put in `data-*`.
    seen_lesson: &'static str,
    seen_exercise: String,
    /// Frames run so far (`window.rotlabFrames`); 0 during the first.
    frames: u64,
    /// What the learner did in the parallel DOM, for the next frame's input.
    input: InputQueue,
    _listeners: Vec<Listener>,
}

impl WebApp {
    fn new(cc: &eframe::CreationContext<'_>, options: StartOptions) -> Result<Self, JsValue> {
        let address = AddressBar::new(options.link.as_deref().unwrap_or_default());
        let inner = RotlabApp::from_creation_context(cc, options);
        // The parallel DOM: egui's accessibility tree, every frame, into the page.
        cc.egui_ctx.enable_accesskit();
        cc.egui_ctx.add_plugin(MirrorPlugin::default());
        let input = InputQueue::default();
        let listeners = listen(&cc.egui_ctx, &input)?;
        mark("rotlab:app-created");
        Ok(Self {
            inner,
            address,
            introduced: false,
            seen_lesson: "",
            seen_exercise: String::new(),
            frames: 0,
            input,
            _listeners: listeners,
        })
    }

    /// The page learns what the app shows, once, on the second frame: the backend in
    /// `data-backend` and the console; then `data-state="running"`. None of it is drawn, so
    /// the first frame does not wait for it: in a cold browser it was 13 ms of the start, most
    /// of it compiling code on its first call.
    fn introduce(&mut self) {
        let (backend, adapter) = self
            .inner
            .gpu()
            .map_or(("none".to_owned(), "none".to_owned()), |g| {
                (g.backend.clone(), g.adapter.clone())
            });
        set_data("backend", &backend);
        set_data("lessons", &RotlabApp::lesson_ids().join(" "));
        crate::parallel_dom::web::name_text_agent();
        web_sys::console::info_1(&format!("rotlab: backend={backend} adapter={adapter}").into());
        self.introduced = true;
    }

    /// Opens what the address bar names when the learner put it there (Back, Forward, an
    /// edited address); the page's own writes do not count.
    fn follow_address(&mut self) {
        if let Some(hash) = self.address.navigation(&current_hash()) {
            self.inner.open_fragment(&hash);
            let fragment = self.inner.fragment();
            self.address
                .followed(&fragment, self.inner.current_lesson().id());
            self.describe(&fragment);
        }
    }

    /// Keeps the address bar and the `data-*` attributes in step with the app, which shows
    /// `fragment` now (the state as a link, made once a frame).
    fn sync_page(&mut self, ctx: &egui::Context, fragment: &str) {
        if let Some(exercise) = self.inner.exercise().filter(|e| *e != self.seen_exercise) {
            set_data("exercise", exercise);
            self.seen_exercise = exercise.to_owned();
        }
        if fragment != self.address.fragment() {
            self.describe(fragment);
        }
        let lesson = self.inner.current_lesson().id();
        let steps = self.address.shown(fragment, lesson, now_ms());
        for write in steps.writes {
            write_address(&write);
        }
        if let Some(wait) = steps.again_in_ms {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait / 1000.0));
        }
    }

    /// `data-link`, `data-lesson-state`, and on a new lesson `data-lesson` and the memory.
    fn describe(&mut self, fragment: &str) {
        set_data("link", fragment);
        set_data(
            "lessonState",
            &self.inner.current_lesson().state().to_string(),
        );
        let lesson = self.inner.current_lesson().id();
        if lesson != self.seen_lesson {
            self.seen_lesson = lesson;
            set_data("lesson", lesson);
            set_data("wasmMemoryBytes", &wasm_memory_bytes().to_string());
            // The tab's title names the lesson: what a screen reader says of the page, and a
            // bookmark's or the history's name (WCAG 2.4.2).
            let current = self.inner.current_lesson();
            if let Some(document) = web_sys::window().and_then(|w| w.document()) {
                document.set_title(&format!(
                    "{} {}: rotlab",
                    current.section(),
                    current.title()
                ));
            }
        }
    }
}

fn current_hash() -> String {
    web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default()
}

fn write_address(write: &AddressWrite) {
    let Some(history) = web_sys::window().and_then(|w| w.history().ok()) else {
        return;
    };
    let _ = match write {
        AddressWrite::Push(fragment) => {
            history.push_state_with_url(&JsValue::NULL, "", Some(fragment))
        }
        AddressWrite::Replace(fragment) => {
            history.replace_state_with_url(&JsValue::NULL, "", Some(fragment))
        }
    };
}

impl eframe::App for WebApp {
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::App::save(&mut self.inner, storage);
    }

    fn persist_egui_memory(&self) -> bool {
        eframe::App::persist_egui_memory(&self.inner)
    }

    fn auto_save_interval(&self) -> std::time::Duration {
        eframe::App::auto_save_interval(&self.inner)
    }

    fn raw_input_hook(&mut self, _ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        (raw_input.events).append(&mut self.input.borrow_mut());
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let first = self.frames == 0;
        if first {
            mark("rotlab:first-ui");
        }
        if self.introduced {
            self.follow_address();
        }
        self.inner.show(ui);
        if first {
            ui.ctx().request_repaint(); // the second frame introduces the app to the page
        } else {
            if !self.introduced {
                self.introduce();
            }
            let fragment = self.inner.fragment();
            self.sync_page(ui.ctx(), &fragment);
            if self.frames == 1 {
                set_data("state", "running"); // every data-* above is written
            }
        }
        // A plain property, not a data attribute: no string and no change to the document
        // (an attribute of <html> can invalidate the page's style) on every frame.
        self.frames += 1;
        if let Some(window) = web_sys::window() {
            let _ = js_sys::Reflect::set(
                &window,
                &"rotlabFrames".into(),
                &(self.frames as f64).into(),
            );
        }
        if first {
            mark("rotlab:first-frame");
            set_data("firstFrameMs", &format!("{:.1}", now_ms()));
        }
    }
}
