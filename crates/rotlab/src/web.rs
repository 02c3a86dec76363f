//! The browser entry point: `web/main.js` loads the module and calls [`start`] with the page's
//! canvas.
//!
//! What this adds around [`RotlabApp`]:
//! - the backend: WebGPU when the browser has a working adapter, WebGL2 otherwise (eframe's
//!   default); `?backend=webgl` or `?backend=webgpu` forces one;
//! - links (see [`crate::link`]): `location.hash` opens a lesson and its state at start and on
//!   `hashchange` (Back, Forward, an edited address); the address follows what the learner
//!   does: a change of lesson is a new history entry (`history.pushState`, so Back returns to
//!   the lesson before), a change inside a lesson replaces the entry (`replaceState`, at most
//!   every 250 ms, so a slider drag does not flood Back);
//! - memory: eframe's storage (the browser's local storage) keeps the last lesson, every
//!   lesson's settings and a chosen theme (see `RotlabApp::stored`); a link wins over it;
//! - the theme follows `prefers-color-scheme` at start;
//! - a panic shows its message in the page (`#error`), never a frozen or blank canvas;
//! - for tests and measurements, on `<html>`: `data-backend` (`BrowserWebGpu` or `Gl`),
//!   `data-lesson` (the current lesson id), `data-link` (the fragment for what is shown,
//!   unthrottled), `data-lesson-state` (the lesson's state as JSON), `data-exercise` (the
//!   practice exercise last shown: lesson, kind, number and its parameters),
//!   `data-first-frame-ms` (`performance.now()` at the end of the first frame, i.e.
//!   milliseconds since navigation), `data-state` (`running` from the second frame, once all
//!   of these are written; `error` when the page shows its error box), `data-wasm-memory-bytes`
//!   (the module's linear memory, updated when the lesson changes), and one console line
//!   `rotlab: backend=… adapter=…`; and `window.rotlabFrames`, the frames run so far (for
//!   scripts/web-bench.mjs's frame times).

use std::cell::RefCell;
use std::rc::Rc;

use egui_wgpu::wgpu;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::{RotlabApp, StartOptions};

/// At most one `history.replaceState` per this many milliseconds (browsers throttle
/// navigation calls and warn when a page makes too many).
const HASH_WRITE_INTERVAL_MS: f64 = 250.0;

/// Starts the app in `canvas`. Rejects with a readable message when no graphics backend can be
/// started (the page then shows its error box).
#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
    let runner = eframe::WebRunner::new(); // installs eframe's panic handler first…
    install_panic_hook(); // …and ours on top, which hands on to it.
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
    window
        .match_media("(prefers-color-scheme: dark)")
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

/// Shows `message` and `detail` in the page's error box (titled "rotlab stopped": only a panic
/// uses it). The loading screen is gone by then: main.js hides it before any Rust runs.
fn show_error(message: &str, detail: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(el) = document.get_element_by_id("error-title") {
        el.set_text_content(Some("rotlab stopped"));
    }
    if let Some(el) = document.get_element_by_id("error-message") {
        el.set_text_content(Some(message));
    }
    if let Some(el) = document.get_element_by_id("error-detail") {
        el.set_text_content(Some(detail));
    }
    if let Some(el) = document.get_element_by_id("error") {
        let _ = el.remove_attribute("hidden");
    }
    set_data("state", "error");
}

/// A panic stops the app: say so in the page (eframe's own handler, which this hands on to,
/// logs it with `console.error` and stops the event handlers).
fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        show_error(
            "rotlab stopped because of a bug. Reloading the page starts it again; \
             if it happens again, please report the text below.",
            &info.to_string(),
        );
        previous(info);
    }));
}

/// [`RotlabApp`] plus the page around it: the address bar and the `data-*` attributes.
struct WebApp {
    inner: RotlabApp,
    /// Set by the `hashchange` listener, taken by the next frame.
    hash_request: Rc<RefCell<Option<String>>>,
    /// The address the page was opened at, until [`WebApp::introduce`] takes it.
    start_hash: Option<String>,
    /// The fragment the app showed last frame, and its lesson ("" before the first).
    seen_fragment: String,
    seen_lesson: &'static str,
    /// A fragment waiting to replace the address (replacements are throttled).
    pending_replace: Option<String>,
    /// The practice exercise last put in `data-exercise`.
    seen_exercise: String,
    last_write_ms: f64,
    /// Frames run so far (`window.rotlabFrames`); 0 during the first.
    frames: u64,
    _on_hashchange: Closure<dyn FnMut()>,
}

impl WebApp {
    fn new(cc: &eframe::CreationContext<'_>, options: StartOptions) -> Result<Self, JsValue> {
        let start_hash = options.link.clone().unwrap_or_default();
        let inner = RotlabApp::from_creation_context(cc, options);
        mark("rotlab:app-created");

        let hash_request = Rc::new(RefCell::new(None));
        let on_hashchange = {
            let hash_request = Rc::clone(&hash_request);
            let ctx = cc.egui_ctx.clone();
            Closure::<dyn FnMut()>::new(move || {
                let hash = web_sys::window()
                    .and_then(|w| w.location().hash().ok())
                    .unwrap_or_default();
                *hash_request.borrow_mut() = Some(hash);
                ctx.request_repaint();
            })
        };
        let window = web_sys::window().ok_or("no window")?;
        window.add_event_listener_with_callback(
            "hashchange",
            on_hashchange.as_ref().unchecked_ref(),
        )?;

        Ok(Self {
            inner,
            hash_request,
            start_hash: Some(start_hash),
            pending_replace: None,
            seen_exercise: String::new(),
            last_write_ms: f64::NEG_INFINITY,
            seen_fragment: String::new(),
            seen_lesson: "",
            frames: 0,
            _on_hashchange: on_hashchange,
        })
    }

    /// The page learns what the app shows, once, on the second frame: the backend in
    /// `data-backend` and the console, and `fragment`, the address the app's state makes
    /// (written in place of a link that named no lesson, left a part out, was in the old JSON
    /// form, or was replaced by what storage brought back); then `data-state="running"`. None
    /// of it is drawn, so the first frame does not wait for it: in a cold browser it was 13 ms
    /// of the start, most of it compiling code on its first call.
    fn introduce(&mut self, fragment: &str, start_hash: String) {
        let (backend, adapter) = self
            .inner
            .gpu()
            .map_or(("none".to_owned(), "none".to_owned()), |g| {
                (g.backend.clone(), g.adapter.clone())
            });
        set_data("backend", &backend);
        web_sys::console::info_1(&format!("rotlab: backend={backend} adapter={adapter}").into());
        self.shown(fragment.to_owned(), start_hash);
        set_data("state", "running");
    }

    /// Records `fragment` as shown, and queues it for the address bar unless it is there.
    fn shown(&mut self, fragment: String, address: String) {
        if fragment != address {
            self.pending_replace = Some(fragment.clone());
        }
        set_data("link", &fragment);
        set_data(
            "lessonState",
            &self.inner.current_lesson().state().to_string(),
        );
        self.seen_fragment = fragment;
        let lesson = self.inner.current_lesson().id();
        if lesson != self.seen_lesson {
            self.seen_lesson = lesson;
            set_data("lesson", lesson);
            set_data("wasmMemoryBytes", &wasm_memory_bytes().to_string());
        }
    }

    /// Opens what the address bar now names (Back, Forward, or an edited address).
    fn follow_hash(&mut self, hash: String) {
        self.inner.open_fragment(&hash);
        let fragment = self.inner.fragment();
        self.shown(fragment, hash);
    }

    /// Keeps the address bar and the `data-*` attributes in step with the app, which shows
    /// `fragment` now.
    fn sync_page(&mut self, ctx: &egui::Context, fragment: String) {
        if let Some(exercise) = self.inner.exercise().filter(|e| *e != self.seen_exercise) {
            set_data("exercise", exercise);
            self.seen_exercise = exercise.to_owned();
        }
        if fragment != self.seen_fragment {
            if self.inner.current_lesson().id() != self.seen_lesson {
                // A new lesson: the entry being left keeps its latest state, then a new entry.
                if let Some(left) = self.pending_replace.take() {
                    write_address(&left, false);
                }
                write_address(&fragment, true);
                self.last_write_ms = now_ms();
                self.shown(fragment.clone(), fragment);
            } else {
                let address = current_hash();
                self.shown(fragment, address);
            }
        }
        if let Some(target) = &self.pending_replace {
            let wait = self.last_write_ms + HASH_WRITE_INTERVAL_MS - now_ms();
            if wait <= 0.0 {
                if current_hash() != *target {
                    write_address(target, false);
                }
                self.last_write_ms = now_ms();
                self.pending_replace = None;
            } else {
                ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait / 1000.0));
            }
        }
    }
}

fn current_hash() -> String {
    web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default()
}

/// Puts `fragment` in the address bar: a new history entry (`push`) or in place of this one.
fn write_address(fragment: &str, push: bool) {
    let Some(history) = web_sys::window().and_then(|w| w.history().ok()) else {
        return;
    };
    let _ = if push {
        history.push_state_with_url(&JsValue::NULL, "", Some(fragment))
    } else {
        history.replace_state_with_url(&JsValue::NULL, "", Some(fragment))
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

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let first = self.frames == 0;
        if first {
            mark("rotlab:first-ui");
        }
        let request = self.hash_request.borrow_mut().take();
        if let Some(hash) = request {
            // Our own writes do not fire hashchange; this is Back, Forward or a typed address.
            if hash != self.seen_fragment {
                self.follow_hash(hash);
            }
        }
        self.inner.show(ui);
        if first {
            ui.ctx().request_repaint(); // the second frame introduces the app to the page
        } else {
            // The state as a link, made once a frame: introducing the app, then keeping the
            // page in step, compare it with what the page was last told.
            let fragment = self.inner.fragment();
            if let Some(start_hash) = self.start_hash.take() {
                self.introduce(&fragment, start_hash);
            }
            self.sync_page(ui.ctx(), fragment);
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
