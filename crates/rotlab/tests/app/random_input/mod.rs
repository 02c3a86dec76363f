//! The app survives anything a person can do: seeded random input on every
//! lesson, through the real app in kittest (`input.rs`); one walk through the whole app with
//! lesson changes, Back, Forward and reloads, whose every link and stored state must reopen
//! what was shown (`walk.rs`); and a few hundred mutated deep links, the JSON form and the
//! short form (`links.rs`).
//!
//! After every random step: nothing panicked, no number on screen reads NaN or ∞ (except where
//! a lesson shows the essay's formula failing, allowed below by the text that introduces it),
//! and the lesson's state survives serialize → deserialize unchanged.
//!
//! A failure prints its seed, lesson and step, the actions that led to it, and the command that
//! replays it, e.g.
//!
//! ```text
//! ROTLAB_FUZZ_SEED=0x5eed0001 ROTLAB_FUZZ_LESSON=slerp ROTLAB_FUZZ_STEPS=100 \
//!     cargo test -p rotlab --test app random_input::every_lesson
//! ```
//!
//! A larger `ROTLAB_FUZZ_STEPS` (or another seed) explores further. The cost lesson's benchmark
//! reads the clock, so a replay there can drift once a benchmark has run. A failing link prints
//! its seed and the fragment itself.

use std::collections::HashMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Instant;

use crate::common::H;
use egui::accesskit::Role;
use egui::{Event, Key, Modifiers, MouseWheelSource, MouseWheelUnit, Pos2, TouchPhase, Vec2};
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::{Harness, Node};
use rotlab::lesson::AnyLesson;
use rotlab::{RotlabApp, StartOptions};
use serde_json::{json, Value};

mod found;
mod input;
mod links;
mod walk;

// ---------------------------------------------------------------------------------------------
// Seeds and the random number generator

/// The fixed seeds; `ROTLAB_FUZZ_SEED` replaces them with one.
const SEEDS: [u64; 2] = [0x5EED_0001, 0x5EED_0002];
/// Random steps per lesson and seed (two seeds: 200 steps per lesson).
const STEPS_PER_SEED: usize = 100;
/// Mutated links per seed.
const LINKS_PER_SEED: usize = 200;
/// The window the random input starts in (the phone layout is reached by resizing).
const BASE: [f32; 2] = [960.0, 700.0];
/// A frame is also drawn on the GPU every this many steps, after the forced resizes and at the
/// end (on lavapipe a frame with 3D figures costs 0.1–0.4 s, most of a lesson's time).
const RENDER_EVERY: usize = 50;

/// splitmix64: small, fast and good enough to pick widgets with.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Self(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit() as f32
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// FNV-1a, to give each lesson its own stream from one seed.
fn fnv1a(s: &str) -> u64 {
    s.bytes().fold(0xCBF2_9CE4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01B3)
    })
}

fn env_u64(name: &str) -> Option<u64> {
    let v = std::env::var(name).ok()?;
    let v = v.trim();
    let parsed = match v.strip_prefix("0x").or_else(|| v.strip_prefix("0X")) {
        Some(hex) => u64::from_str_radix(hex, 16),
        None => v.parse(),
    };
    Some(parsed.unwrap_or_else(|_| panic!("{name}={v} is not a number")))
}

fn seeds() -> Vec<u64> {
    env_u64("ROTLAB_FUZZ_SEED").map_or_else(|| SEEDS.to_vec(), |s| vec![s])
}

fn wanted(id: &str) -> bool {
    std::env::var("ROTLAB_FUZZ_LESSON").map_or(true, |l| l == id)
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_owned())
}

/// At most `n` characters of `s`, saying how long it was.
fn short(s: &str, n: usize) -> String {
    let count = s.chars().count();
    if count <= n {
        format!("{s:?}")
    } else {
        let head: String = s.chars().take(n).collect();
        format!("{head:?}… ({count} characters)")
    }
}

// ---------------------------------------------------------------------------------------------
// The app, the checks

/// The real app at `fragment`, as `common::app` builds it, with two differences that are about
/// the harness, not the app: frames are run with `run_ok` (a person may press Play, and an
/// animation outlasts kittest's four steps: `run` would call that a failure), and a character
/// no font has is drawn as a box, as the real app does (kittest panics by default).
fn app_at(fragment: &str, size: [f32; 2]) -> H {
    app_with(fragment, None, size)
}

/// [`app_at`], started from `stored` as well, as a page reloads with what it stored.
fn app_with(fragment: &str, stored: Option<String>, size: [f32; 2]) -> H {
    let fragment = fragment.to_owned();
    let mut h = Harness::builder()
        .with_size(Vec2::new(size[0], size[1]))
        .allow_missing_glyphs()
        .wgpu()
        .build_eframe(move |cc| {
            RotlabApp::from_creation_context(
                cc,
                StartOptions {
                    link: Some(fragment),
                    dark: false,
                    stored,
                    ..Default::default()
                },
            )
        });
    h.run_ok();
    h
}

/// One instance of every lesson, to read states into without touching the app's own.
struct Scratch(Vec<Box<dyn AnyLesson>>);

impl Scratch {
    fn new() -> Self {
        Self(rotlab::lessons::all())
    }

    fn get(&mut self, id: &str) -> &mut dyn AnyLesson {
        self.0
            .iter_mut()
            .find(|l| l.id() == id)
            .expect("a lesson with that id")
            .as_mut()
    }
}

/// state() → set_state(state) → state() gives the same state, and set_state accepts it.
fn round_trip(lesson: &dyn AnyLesson, scratch: &mut Scratch) -> Result<(), String> {
    let id = lesson.id();
    let before = lesson.state();
    let fresh = scratch.get(id);
    fresh.set_state(before.clone()).map_err(|e| {
        format!(
            "{id} refuses its own state ({e}): {}",
            short(&before.to_string(), 400)
        )
    })?;
    let after = fresh.state();
    if after != before {
        return Err(format!(
            "{id}'s state changes through serialize/deserialize:\n  before {}\n  after  {}",
            short(&before.to_string(), 400),
            short(&after.to_string(), 400)
        ));
    }
    Ok(())
}

/// A word that is a non-finite number as Rust or the app's formatter prints it: `NaN` (also
/// `NaNi`, a quaternion's part), `inf`, `infi`…, or anything with `∞`.
fn has_non_finite(text: &str) -> bool {
    text.contains('∞')
        || text.split(|c: char| !c.is_alphanumeric()).any(|w| {
            w.starts_with("NaN")
                || w == "inf"
                || (w.len() == 4 && w.starts_with("inf") && w.ends_with(['i', 'j', 'k']))
        })
}

/// Texts that name NaN or ∞ on purpose (messages about a refused value, the essay's failing
/// formula explained). Each is allowed by its own wording.
fn allowed_text(text: &str) -> bool {
    // widgets::field: the message of a field that refused NaN or ∞.
    if text == rotlab::widgets::NOT_A_NUMBER {
        return true;
    }
    // The assignment page: an item it leaves out, quoted as typed.
    if text.starts_with("Left out: item ") {
        return true;
    }
    // The converter's parse errors, about what was typed: "Quaternion: NaN is not allowed".
    if text.ends_with(": NaN is not allowed") {
        return true;
    }
    // slerp, "The essay's formula, as written", at equal ends: the explanation and its erratum.
    if text.starts_with("NaN: the two quaternions are equal (to rounding)")
        || text.starts_with(
            "When q_a and q_b are equal or nearly equal, sin θ → 0: the formula gives 0/0 = NaN",
        )
    {
        return true;
    }
    // The errata page: erratum 12 ("0/0 = NaN") and its button "Show NaN for equal ends".
    rotlab::lessons::errata::errata().iter().any(|e| {
        e.title == text
            || e.essay_says == text
            || e.in_fact == text
            || e.links.iter().any(|(label, _, _)| *label == text)
    })
}

/// Rows whose value is the essay's slerp formula computed as written (slerp lesson, "The
/// essay's formula, as written"): at equal ends it divides 0 by 0, and acos of a dot product
/// rounded above 1 is NaN. That is what the lesson is there to show.
const ESSAY_FORMULA_ROWS: [&str; 3] = ["θ = acos(q_a·q_b)", "sin θ", "essay's q at this t"];

/// The part of a message that is the app's own words: what the user typed, quoted back
/// ("'NaNx' is not a number", "'1e999' overflows …"; a link's part as `link::quote` gives it,
/// "“inf” is not a finite number"), is not a number the app computed.
fn own_words(text: &str) -> &str {
    for marker in [
        "' is not a number",
        "' overflows",
        "” is not a",
        "characters) is not a",
    ] {
        if let Some(i) = text.rfind(marker) {
            return &text[i..];
        }
    }
    text
}

/// Every text in the accessibility tree that shows NaN or ∞ where it should not.
fn non_finite_on_screen(h: &H, extra_allowed: &dyn Fn(&str) -> bool) -> Vec<String> {
    let mut found = Vec::new();
    let mut previous = String::new();
    for node in h.root().children_recursive() {
        let n = node.accesskit_node();
        if n.is_hidden() {
            continue;
        }
        let role = n.role();
        // What is being typed is the user's text, not the app's (a number field being edited
        // holds the typed text).
        if matches!(
            role,
            Role::TextInput | Role::MultilineTextInput | Role::SearchInput | Role::TextRun
        ) || (role == Role::SpinButton && n.is_focused())
        {
            continue;
        }
        let texts = [n.label(), n.value()];
        for text in texts.iter().flatten() {
            if has_non_finite(own_words(text))
                && !allowed_text(text)
                && !extra_allowed(text)
                && !ESSAY_FORMULA_ROWS.contains(&previous.as_str())
            {
                found.push(format!(
                    "{role:?} {} (after {})",
                    short(text, 160),
                    short(&previous, 60)
                ));
            }
        }
        if role == Role::Label {
            if let Some(text) = n.value().or_else(|| n.label()) {
                previous = text;
            }
        }
    }
    found
}

/// Text the learner typed that a page shows as it is: the assignment's title ("NaN" is a title
/// like any other), and the link to the page (the About box's), which carries the title and
/// the items as typed ("items=inf").
pub fn typed_shown(h: &H) -> impl Fn(&str) -> bool {
    let state = h.state().current_lesson().state();
    let title = state["title"].as_str().map(|t| t.trim().to_owned());
    let typed_list = state["items"]
        .as_str()
        .is_some_and(|i| !i.trim().is_empty());
    move |text: &str| {
        title.as_deref() == Some(text)
            || (typed_list && text.starts_with("#assignment?") && text.contains("items="))
    }
}

fn check(h: &H, scratch: &mut Scratch) -> Result<(), String> {
    let bad = non_finite_on_screen(h, &typed_shown(h));
    if !bad.is_empty() {
        return Err(format!("NaN or ∞ on screen:\n    {}", bad.join("\n    ")));
    }
    round_trip(h.state().current_lesson(), scratch)
}

/// `clicks` presses and releases of `button` at `at`, the pointer hovering there first.
fn press_at(h: &mut H, at: egui::Pos2, button: egui::PointerButton, clicks: usize) {
    h.hover_at(at);
    for pressed in [true, false].repeat(clicks) {
        h.event(Event::PointerButton {
            pos: at,
            button,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
}
