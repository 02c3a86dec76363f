//! The app survives anything a person can do: seeded random input on every
//! lesson, through the real app in kittest, and a few hundred mutated deep links (the JSON
//! form and the short form).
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
/// ("'NaNx' is not a number", "'1e999' overflows …"), is not a number the app computed.
fn own_words(text: &str) -> &str {
    for marker in ["' is not a number", "' overflows"] {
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

fn check(h: &H, scratch: &mut Scratch) -> Result<(), String> {
    let bad = non_finite_on_screen(h, &|_| false);
    if !bad.is_empty() {
        return Err(format!("NaN or ∞ on screen:\n    {}", bad.join("\n    ")));
    }
    round_trip(h.state().current_lesson(), scratch)
}

// ---------------------------------------------------------------------------------------------
// Random input

/// What a person may type or paste into a field.
const TYPED: &[&str] = &[
    "",
    "-",
    "1e309",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "∞",
    "0,0,0,0",
    "{\"t\": 2}",
    "1e308",
    "-1e308",
    "1e155",
    "-1e200",
    "1e-320",
    "0",
    "-0",
    "0.5",
    "180",
    "-181",
    "1e7",
    "12abc",
    "0x10",
    "1_000",
    "−5",
    "1,2,3",
    "1 2 3 4",
    "[1, 2, 3]",
    "0 0 0 0 0 0 0 0 0",
    "1 0 0\n0 1 0\n0 0 1",
    "1e200, 1e200, 1e200, 1e200",
    "1e-200, 0, 0, 0",
    "1e308 1e308 1e308",
    "1e300, 1e300, 1e300",
    "   ",
    "\t",
    "🙂",
    "١٢٣",
    "１２",
    "½",
    "e",
    ".",
    "+",
    "--1",
    "1e",
    "(",
];

/// Values an assistive technology may set a number field or slider to.
const SET_VALUES: &[f64] = &[
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    -f64::MAX,
    1e308,
    -1e300,
    1e155,
    1e19,
    -1.0,
    0.0,
    -0.0,
    5e-324,
    0.5,
    1.0,
    2.0,
    360.0,
    -720.0,
    1e7,
    123_456.789,
];

const KEYS: &[Key] = &[
    Key::ArrowLeft,
    Key::ArrowRight,
    Key::ArrowUp,
    Key::ArrowDown,
    Key::PageUp,
    Key::PageDown,
    Key::Tab,
    Key::Enter,
    Key::Escape,
    Key::Space,
    Key::Home,
    Key::End,
    Key::Backspace,
    Key::Delete,
];

const WIDTHS: &[f32] = &[
    320.0, 360.0, 390.0, 480.0, 759.0, 761.0, 900.0, 1024.0, 1280.0,
];
const HEIGHTS: &[f32] = &[480.0, 700.0, 900.0];

fn payload(rng: &mut Rng, h: &H) -> String {
    match rng.below(100) {
        // 10,000 characters.
        0..=2 => "9".repeat(10_000),
        3..=4 => "1,".repeat(5_000),
        5..=6 => "x".repeat(10_000),
        // A link's state, pasted into a field.
        7..=10 => h.state().current_lesson().state().to_string(),
        // Random characters, control characters included.
        11..=15 => (0..1 + rng.below(12))
            .map(|_| match rng.below(4) {
                0 => char::from(rng.below(32) as u8),
                1 => char::from_u32(0x80 + rng.below(0x2000) as u32).unwrap_or('?'),
                _ => char::from(32 + rng.below(95) as u8),
            })
            .collect(),
        _ => (*rng.pick(TYPED)).to_owned(),
    }
}

fn is_clickable(role: Role) -> bool {
    egui::accessibility::is_input(role) || matches!(role, Role::Figure | Role::Image)
}

fn is_field(role: Role) -> bool {
    matches!(
        role,
        Role::SpinButton | Role::TextInput | Role::MultilineTextInput | Role::Slider
    )
}

/// A random visible node for which `want(role)` holds.
fn pick_node<'h>(h: &'h H, rng: &mut Rng, want: impl Fn(Role) -> bool) -> Option<Node<'h>> {
    let nodes: Vec<Node<'h>> = h
        .root()
        .children_recursive()
        .filter(|n| {
            let a = n.accesskit_node();
            !a.is_hidden() && want(a.role())
        })
        .collect();
    if nodes.is_empty() {
        None
    } else {
        Some(nodes[rng.below(nodes.len())])
    }
}

fn describe(n: &Node<'_>) -> String {
    let a = n.accesskit_node();
    let name = a.label().or_else(|| a.value()).unwrap_or_default();
    format!("{:?} {}", a.role(), short(&name, 50))
}

/// The node's centre, when it has one on screen.
fn centre(n: &Node<'_>, size: [f32; 2]) -> Option<Pos2> {
    n.accesskit_node().bounding_box()?;
    let c = n.rect().center();
    (c.x >= 0.0 && c.y >= 0.0 && c.x < size[0] && c.y < size[1]).then_some(c)
}

fn random_point(rng: &mut Rng, size: [f32; 2]) -> Pos2 {
    Pos2::new(rng.range(0.0, size[0] - 1.0), rng.range(0.0, size[1] - 1.0))
}

/// Queues one random action (running frames of its own where a person would pause, e.g.
/// between clicking a field and typing) and says what it was.
fn act(
    h: &mut H,
    rng: &mut Rng,
    size: &mut [f32; 2],
    log: &mut Vec<String>,
    forced: Option<[f32; 2]>,
) {
    if let Some(s) = forced {
        h.set_size(Vec2::new(s[0], s[1]));
        *size = s;
        log.push(format!("resize to {}×{}", s[0], s[1]));
        return;
    }
    let roll = rng.below(100);
    match roll {
        // Click a control: through accessibility, or with the pointer at its centre.
        0..=27 => {
            let Some(n) = pick_node(h, rng, is_clickable) else {
                return;
            };
            let what = describe(&n);
            match centre(&n, *size) {
                Some(_) if rng.chance(0.5) => {
                    n.click();
                    log.push(format!("click {what}"));
                }
                _ => {
                    n.click_accesskit();
                    log.push(format!("click (accesskit) {what}"));
                }
            }
        }
        // Anything at all: a right click, a double click, a hover (tooltips).
        28..=33 => {
            let Some(n) = pick_node(h, rng, |_| true) else {
                return;
            };
            let what = describe(&n);
            let at = centre(&n, *size).unwrap_or_else(|| random_point(rng, *size));
            match rng.below(3) {
                0 => {
                    press_at(h, at, egui::PointerButton::Secondary, 1);
                    log.push(format!("right click {what} at {at:?}"));
                }
                1 => {
                    press_at(h, at, egui::PointerButton::Primary, 2);
                    log.push(format!("double click {what} at {at:?}"));
                }
                _ => {
                    h.hover_at(at);
                    log.push(format!("hover {what} at {at:?}"));
                }
            }
        }
        // Drag from a widget or anywhere, to anywhere.
        34..=47 => {
            let from = if rng.chance(0.6) {
                pick_node(h, rng, |r| {
                    matches!(
                        r,
                        Role::Slider | Role::SpinButton | Role::Figure | Role::Image
                    )
                })
                .and_then(|n| centre(&n, *size))
            } else {
                None
            }
            .unwrap_or_else(|| random_point(rng, *size));
            let to = random_point(rng, *size);
            let moves = 1 + rng.below(5);
            h.hover_at(from);
            h.drag_at(from);
            for k in 1..=moves {
                let t = k as f32 / moves as f32;
                h.hover_at(from + (to - from) * t);
            }
            h.drop_at(to);
            log.push(format!("drag {from:?} → {to:?} in {moves} moves"));
        }
        // The wheel, a pinch, or an assistive technology scrolling.
        48..=57 => {
            let at = random_point(rng, *size);
            h.hover_at(at);
            match rng.below(4) {
                0 => {
                    let f = rng.range(0.2, 5.0);
                    h.event(Event::Zoom(f));
                    log.push(format!("pinch ×{f} at {at:?}"));
                }
                1 => {
                    let Some(n) = pick_node(h, rng, |_| true) else {
                        return;
                    };
                    let what = describe(&n);
                    if rng.chance(0.5) {
                        n.scroll_down();
                    } else {
                        n.scroll_up();
                    }
                    log.push(format!("accesskit scroll near {what}"));
                }
                _ => {
                    let (unit, scale) = *rng.pick(&[
                        (MouseWheelUnit::Point, 2000.0),
                        (MouseWheelUnit::Line, 40.0),
                        (MouseWheelUnit::Page, 3.0),
                    ]);
                    let delta = Vec2::new(
                        if rng.chance(0.2) {
                            rng.range(-scale, scale)
                        } else {
                            0.0
                        },
                        rng.range(-scale, scale),
                    );
                    let modifiers = if rng.chance(0.2) {
                        Modifiers::COMMAND
                    } else {
                        Modifiers::NONE
                    };
                    h.event(Event::MouseWheel {
                        unit,
                        delta,
                        phase: TouchPhase::Move,
                        source: MouseWheelSource::Wheel,
                        modifiers,
                    });
                    log.push(format!("wheel {delta:?} {unit:?} at {at:?} {modifiers:?}"));
                }
            }
        }
        // A key (arrows and Page Up/Down also change lesson).
        58..=71 => {
            let key = *rng.pick(KEYS);
            let modifiers = *rng.pick(&[
                Modifiers::NONE,
                Modifiers::NONE,
                Modifiers::NONE,
                Modifiers::SHIFT,
                Modifiers::COMMAND,
            ]);
            h.key_press_modifiers(modifiers, key);
            log.push(format!("key {key:?} {modifiers:?}"));
        }
        // Type or paste into a number or text field.
        72..=94 => type_into_field(h, rng, *size, log),
        // Resize the window.
        _ => {
            let s = [*rng.pick(WIDTHS), *rng.pick(HEIGHTS)];
            h.set_size(Vec2::new(s[0], s[1]));
            *size = s;
            log.push(format!("resize to {}×{}", s[0], s[1]));
        }
    }
}

fn type_into_field(h: &mut H, rng: &mut Rng, size: [f32; 2], log: &mut Vec<String>) {
    let text = payload(rng, h);
    let Some(n) = pick_node(h, rng, is_field) else {
        return;
    };
    let what = describe(&n);
    let role = n.accesskit_node().role();
    match rng.below(10) {
        // An assistive technology sets the value.
        0 | 1 => {
            if matches!(role, Role::SpinButton | Role::Slider) {
                let v = *rng.pick(SET_VALUES);
                n.set_value_accesskit(v);
                log.push(format!("set value {v:e} on {what}"));
            } else {
                n.set_text_value_accesskit(&text);
                log.push(format!("set text {} on {what}", short(&text, 40)));
            }
            return;
        }
        2 => {
            if rng.chance(0.5) {
                n.increment_accesskit();
            } else {
                n.decrement_accesskit();
            }
            log.push(format!("increment/decrement {what}"));
            return;
        }
        _ => {}
    }
    // A person: click (or tab) into the field, maybe select all or delete, type or paste, and
    // leave with Enter, Tab, Escape or not at all.
    if centre(&n, size).is_some() && rng.chance(0.6) {
        n.click();
    } else {
        n.focus();
    }
    let paste = rng.chance(0.3);
    let before = match rng.below(4) {
        0 => "select all, ",
        1 => "backspace, ",
        _ => "",
    };
    let end = *rng.pick(&[
        Some(Key::Enter),
        Some(Key::Enter),
        Some(Key::Tab),
        Some(Key::Escape),
        None,
    ]);
    log.push(format!(
        "into {what}: {before}{} {}, then {end:?}",
        if paste { "paste" } else { "type" },
        short(&text, 40)
    ));
    h.run_ok();
    if !before.is_empty() || text.is_empty() {
        if before.starts_with("select") || text.is_empty() {
            h.key_press_modifiers(Modifiers::COMMAND, Key::A);
        }
        h.key_press(Key::Backspace);
    }
    if !text.is_empty() {
        h.event(if paste {
            Event::Paste(text)
        } else {
            Event::Text(text)
        });
    }
    if let Some(key) = end {
        h.key_press(key);
    }
}

/// `steps` random steps on lesson `id`; the first failure, with its seed and step, as Err.
fn fuzz_lesson(
    id: &'static str,
    seed: u64,
    steps: usize,
    scratch: &mut Scratch,
) -> Result<(), String> {
    let mut rng = Rng::new(seed ^ fnv1a(id));
    let mut log: Vec<String> = Vec::new();
    let fail = |step: usize, log: &[String], why: &str| -> String {
        let tail = &log[log.len().saturating_sub(25)..];
        format!(
            "lesson {id}, seed {seed:#x}, step {step}: {why}\n  replay: ROTLAB_FUZZ_SEED={seed:#x} \
             ROTLAB_FUZZ_LESSON={id} ROTLAB_FUZZ_STEPS={steps} cargo test -p rotlab --test app \
             random_input::every_lesson\n  last actions:\n    {}",
            tail.join("\n    ")
        )
    };
    let mut h = catch_unwind(|| app_at(id, BASE))
        .map_err(|p| fail(0, &log, &format!("panicked: {}", panic_text(&*p))))?;
    let mut size = BASE;
    for step in 0..steps {
        // Down to 320 points wide a third of the way through, and back at two thirds.
        let forced = if step == steps / 3 {
            Some([320.0, 640.0])
        } else if step == 2 * steps / 3 {
            Some(BASE)
        } else {
            None
        };
        let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
            let len = log.len();
            act(&mut h, &mut rng, &mut size, &mut log, forced);
            for entry in &mut log[len..] {
                *entry = format!("{step}: {entry}");
            }
            h.run_ok();
            if step % RENDER_EVERY == 0 || forced.is_some() || step + 1 == steps {
                h.render().map_err(|e| format!("rendering failed: {e}"))?;
            }
            check(&h, scratch)?;
            // ←, →, Page Up/Down, the lesson list and the errata page's buttons open another
            // lesson: check it as it is (above), then come back.
            if h.state().current_lesson().id() != id {
                h.state_mut().select(id).expect("a known lesson");
                h.run_ok();
                check(&h, scratch)?;
            }
            Ok(())
        }));
        match outcome {
            Ok(Ok(())) => {}
            Ok(Err(why)) => return Err(fail(step, &log, &why)),
            Err(p) => return Err(fail(step, &log, &format!("panicked: {}", panic_text(&*p)))),
        }
    }
    Ok(())
}

#[test]
fn every_lesson_survives_random_input() {
    let start = Instant::now();
    let steps = env_u64("ROTLAB_FUZZ_STEPS").map_or(STEPS_PER_SEED, |s| s as usize);
    let mut scratch = Scratch::new();
    let mut failures = Vec::new();
    let mut ran = 0;
    for id in RotlabApp::lesson_ids() {
        if !wanted(id) {
            continue;
        }
        for seed in seeds() {
            let t = Instant::now();
            if let Err(e) = fuzz_lesson(id, seed, steps, &mut scratch) {
                failures.push(e);
            }
            ran += steps;
            println!(
                "{id} seed {seed:#x}: {steps} steps in {:.1} s",
                t.elapsed().as_secs_f64()
            );
        }
    }
    println!(
        "{ran} random steps in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    assert!(ran > 0, "ROTLAB_FUZZ_LESSON names no lesson");
    assert!(failures.is_empty(), "\n\n{}\n", failures.join("\n\n"));
}

// ---------------------------------------------------------------------------------------------
// Deep links

/// Finite numbers that broke a lesson once, or could.
const EXTREME_NUMBERS: [f64; 8] = [1e308, -1e308, 3.5e38, -1e39, 1e-320, -0.0, 1e13, -2e15];

/// JSON values that do not belong where they are put.
fn weird_value(rng: &mut Rng) -> Value {
    // The numbers that broke things once: beyond f32, subnormal, negative zero, past the
    // ±1e12 a field holds, beyond u32.
    let mut numbers: Vec<Value> = EXTREME_NUMBERS.iter().map(|v| json!(v)).collect();
    numbers.extend([json!(u64::MAX), json!(-1)]);
    if rng.chance(0.5) {
        return rng.pick(&numbers).clone();
    }
    let mut values = numbers;
    values.extend([
        json!(0),
        json!(-1),
        json!(2),
        json!(0.5),
        json!(1e20),
        json!(4_294_967_296u64),
        json!(u64::MAX),
        json!(i64::MIN),
        json!(360),
        json!(-720.5),
        json!("NaN"),
        json!("inf"),
        json!("-Infinity"),
        json!("∞"),
        json!(""),
        json!("X"),
        json!("ZXZ"),
        json!("Extrinsic"),
        json!("Long"),
        json!("EulerLerp"),
        json!("Quaternion"),
        json!("Radians"),
        json!(true),
        json!(null),
        json!([]),
        json!({}),
        json!([1, 2, 3]),
        json!([1, 2, 3, 4, 5]),
        json!({"a": 1}),
        json!("x".repeat(5_000)),
    ]);
    rng.pick(&values).clone()
}

/// One random change somewhere in `v`: a key deleted or added, an item dropped or added, a value
/// of another type or another size.
fn mutate(rng: &mut Rng, v: &mut Value) {
    match v {
        Value::Object(map) if !map.is_empty() && rng.chance(0.8) => {
            let keys: Vec<String> = map.keys().cloned().collect();
            let k = rng.pick(&keys).clone();
            match rng.below(6) {
                0 => {
                    map.remove(&k);
                }
                1 => {
                    map.insert(format!("{k}_unknown"), weird_value(rng));
                }
                _ => mutate(rng, map.get_mut(&k).expect("a key just listed")),
            }
        }
        Value::Array(items) if !items.is_empty() && rng.chance(0.8) => match rng.below(6) {
            0 => {
                items.pop();
            }
            1 => items.push(weird_value(rng)),
            _ => {
                let i = rng.below(items.len());
                mutate(rng, &mut items[i]);
            }
        },
        Value::Number(n) if rng.chance(0.6) => {
            let x = n.as_f64().unwrap_or(0.0);
            *v = match rng.below(4) {
                0 => json!(x.to_string()),
                1 => json!(-x * 1e30),
                2 => json!(x + 0.5),
                _ => weird_value(rng),
            };
        }
        Value::String(s) if rng.chance(0.5) => {
            *v = match rng.below(3) {
                0 => json!(s.to_lowercase()),
                1 => json!(format!("{s}{s}")),
                _ => weird_value(rng),
            };
        }
        Value::Bool(b) if rng.chance(0.5) => *v = json!(!*b),
        _ => *v = weird_value(rng),
    }
}

/// Text a link may hold that is not the text a state serializes to.
fn mutate_text(rng: &mut Rng, text: &mut String) {
    let boundaries: Vec<usize> = text
        .char_indices()
        .map(|(i, _)| i)
        .chain([text.len()])
        .collect();
    let at = *rng.pick(&boundaries);
    match rng.below(12) {
        0 => text.truncate(at),
        1 => {
            let junk = [
                "\"", "{", "}", "[", "]", ",", ":", "NaN", "Infinity", "-", "\u{0}", "\n", "é",
                "€", "🙂", "\\", "\\u", "\\ud800", "?", "#", "&", "=", " ", "\u{202e}",
            ];
            let j = *rng.pick(&junk);
            text.insert_str(at, j);
        }
        2 => {
            // The first number written as JSON cannot write it.
            if let Some(start) = text.find(|c: char| c.is_ascii_digit()) {
                let end = text[start..]
                    .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
                    .map_or(text.len(), |e| start + e);
                let word =
                    *rng.pick(&["NaN", "Infinity", "-Infinity", "1e999", "0x10", "01", ".5"]);
                text.replace_range(start..end, word);
            }
        }
        // Percent-escaped, all of it (decodes to the same) or the JSON punctuation only.
        3 => *text = text.bytes().map(|b| format!("%{b:02X}")).collect(),
        4 => {
            *text = text
                .chars()
                .map(|c| match c {
                    '"' | '{' | '}' | ' ' | ':' | ',' => format!("%{:02x}", c as u32),
                    c => c.to_string(),
                })
                .collect()
        }
        // Escapes that are not escapes, or that decode to bytes that are not UTF-8.
        5 => {
            let bad = [
                "%", "%G1", "%zz", "%€1", "%é", "%+1", "%FF", "%C3", "%00", "%2", "%%", "%E2%82",
            ];
            let b = *rng.pick(&bad);
            text.insert_str(at, b);
        }
        6 => {
            let depth = *rng.pick(&[200usize, 5_000]);
            *text = format!("{}{text}{}", "[".repeat(depth), "]".repeat(depth));
        }
        7 => {
            // A key twice.
            if let Some(first) = text.find('{') {
                text.insert_str(first + 1, "\"camera\":{},\"t\":0.25,\"t\":0.75,");
            }
        }
        8 => {
            // Random printable bytes.
            let n = 1 + rng.below(8);
            let s: String = (0..n)
                .map(|_| char::from(33 + rng.below(94) as u8))
                .collect();
            text.insert_str(at, &s);
        }
        9 => text.push_str(&" ".repeat(100_000)),
        _ => {}
    }
}

fn weird_id(rng: &mut Rng, ids: &[&str]) -> String {
    let real = *rng.pick(ids);
    match rng.below(6) {
        0 => real.to_uppercase(),
        1 => format!("{real} "),
        2 => format!("%{:02X}{}", real.as_bytes()[0], &real[1..]),
        3 => "x".repeat(10_000),
        _ => (*rng.pick(&[
            "",
            "no-such-lesson",
            " slerp",
            "slerp/",
            "../errata",
            "slerp#basis-3d",
            "💥",
            "null",
            "0",
            "rotation-2d\u{0}",
            "basis-3d\n",
        ]))
        .to_owned(),
    }
}

/// The states links are made from: every lesson's start, and the states the errata page opens.
fn link_bases() -> Vec<(&'static str, Value)> {
    let mut bases: Vec<(&'static str, Value)> = rotlab::lessons::all()
        .iter()
        .map(|l| (l.id(), l.state()))
        .collect();
    for e in rotlab::lessons::errata::errata() {
        for (_, id, state) in e.links {
            if let Some(state) = state {
                bases.push((id, state));
            }
        }
    }
    bases
}

fn mutated_fragment(rng: &mut Rng, ids: &[&str], bases: &[(&'static str, Value)]) -> String {
    let (id, base) = rng.pick(bases);
    let id = if rng.chance(0.1) {
        weird_id(rng, ids)
    } else {
        (*id).to_owned()
    };
    let mut v = base.clone();
    if rng.chance(0.9) {
        for _ in 0..1 + rng.below(3) {
            mutate(rng, &mut v);
        }
    }
    let mut text = v.to_string();
    if rng.chance(0.5) {
        mutate_text(rng, &mut text);
    }
    let hash = *rng.pick(&["#", "#", "#", "#", "##", ""]);
    match rng.below(20) {
        0 => format!("{hash}{id}"),
        1 => format!("{hash}{id}?"),
        2 => format!("{hash}{id}??{text}"),
        _ => format!("{hash}{id}?{text}"),
    }
}

/// %XX with two hex digits is a byte; anything else is kept as it is; bytes that are not UTF-8
/// become U+FFFD (written here from the fragment's documented meaning, not from app.rs).
fn percent_decoded(s: &str) -> String {
    let mut out: Vec<u8> = Vec::new();
    let mut rest = s.as_bytes();
    while let Some(at) = rest.iter().position(|&b| b == b'%') {
        out.extend_from_slice(&rest[..at]);
        let after = &rest[at + 1..];
        let hex = after
            .get(..2)
            .filter(|h| h.iter().all(u8::is_ascii_hexdigit))
            .and_then(|h| std::str::from_utf8(h).ok());
        match hex {
            Some(h) => {
                out.push(u8::from_str_radix(h, 16).expect("two hex digits"));
                rest = &after[2..];
            }
            None => {
                out.push(b'%');
                rest = after;
            }
        }
    }
    out.extend_from_slice(rest);
    String::from_utf8_lossy(&out).into_owned()
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Verdict {
    /// The fragment named a lesson (and a state it accepts): shown, no notice.
    Applied,
    /// Refused with a notice; the lesson is at its start.
    Refused,
    /// An empty fragment: nothing changes.
    Ignored,
}

/// What a fresh app did with `fragment`, checked against what the fragment says.
fn link_verdict(
    app: &RotlabApp,
    fragment: &str,
    scratch: &mut Scratch,
    starts: &HashMap<&str, Value>,
) -> Result<Verdict, String> {
    let ids = RotlabApp::lesson_ids();
    let current = app.current_lesson();
    let at_start = |id: &str| -> Result<(), String> {
        if current.id() != id {
            return Err(format!("shows {} instead of {id}", current.id()));
        }
        if current.state() != starts[id] {
            return Err(format!(
                "{id} is not at its start: {}",
                short(&current.state().to_string(), 300)
            ));
        }
        Ok(())
    };
    let f = fragment.trim_start_matches('#');
    let verdict = if f.is_empty() {
        if let Some(n) = app.notice() {
            return Err(format!("a notice for an empty fragment: {n}"));
        }
        at_start(ids[0])?;
        Verdict::Ignored
    } else {
        let (id, state) = match f.split_once('?') {
            Some((id, state)) => (id, Some(state)),
            None => (f, None),
        };
        if !ids.contains(&id) {
            if app.notice().is_none() {
                return Err("an unknown lesson without a notice".to_owned());
            }
            at_start(ids[0])?;
            Verdict::Refused
        } else if let Some(state) = state.filter(|s| !s.trim().is_empty()) {
            let want = serde_json::from_str::<Value>(&percent_decoded(state))
                .map_err(|e| e.to_string())
                .and_then(|v| {
                    let fresh = scratch.get(id);
                    fresh.set_state(v)?;
                    Ok(fresh.state())
                });
            match (want, app.notice()) {
                (Ok(want), None) => {
                    if current.id() != id || current.state() != want {
                        return Err(format!(
                            "applied, but not as the lesson reads it: shows {} in {}",
                            current.id(),
                            short(&current.state().to_string(), 300)
                        ));
                    }
                    Verdict::Applied
                }
                (Err(_), Some(_)) => {
                    at_start(id)?;
                    Verdict::Refused
                }
                (Ok(_), Some(n)) => return Err(format!("refused a state the lesson accepts: {n}")),
                (Err(e), None) => {
                    return Err(format!("no notice, but the state cannot be read ({e})"))
                }
            }
        } else {
            if let Some(n) = app.notice() {
                return Err(format!("a notice for a plain lesson id: {n}"));
            }
            at_start(id)?;
            Verdict::Applied
        }
    };
    // Whatever happened, the lesson shown survives its own round trip.
    round_trip(current, scratch)?;
    Ok(verdict)
}

/// The app started at `fragment`, one frame drawn on the GPU and checked like a random step.
fn render_link(fragment: &str, scratch: &mut Scratch) -> Result<(), String> {
    let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
        let mut h = app_at(fragment, BASE);
        h.render().map_err(|e| format!("rendering failed: {e}"))?;
        // The notice quotes the link and serde's words about it.
        let notice = |t: &str| h.state().notice() == Some(t);
        let bad = non_finite_on_screen(&h, &notice);
        if !bad.is_empty() {
            return Err(format!("NaN or ∞ on screen:\n    {}", bad.join("\n    ")));
        }
        round_trip(h.state().current_lesson(), scratch)
    }));
    outcome.unwrap_or_else(|p| Err(format!("panicked: {}", panic_text(&*p))))
}

#[test]
fn mutated_links_are_applied_or_refused() {
    let start = Instant::now();
    let ids = RotlabApp::lesson_ids();
    let bases = link_bases();
    let starts: HashMap<&str, Value> = rotlab::lessons::all()
        .iter()
        .map(|l| (l.id(), l.state()))
        .collect();
    let mut scratch = Scratch::new();
    let mut failures = Vec::new();
    let mut counts: HashMap<Verdict, usize> = HashMap::new();
    let mut rendered = 0;
    for seed in seeds() {
        let mut rng = Rng::new(seed ^ fnv1a("links"));
        for n in 0..LINKS_PER_SEED {
            let fragment = mutated_fragment(&mut rng, &ids, &bases);
            let report = |why: String| {
                format!(
                    "link {n} of seed {seed:#x} (ROTLAB_FUZZ_SEED={seed:#x}): {why}\n  fragment {}",
                    short(&fragment, 300)
                )
            };
            let opened = catch_unwind(|| {
                let mut app = RotlabApp::new(None, StartOptions::default());
                app.open_fragment(&fragment);
                app
            });
            let app = match opened {
                Ok(app) => app,
                Err(p) => {
                    failures.push(report(format!("panicked: {}", panic_text(&*p))));
                    continue;
                }
            };
            match link_verdict(&app, &fragment, &mut scratch, &starts) {
                Ok(v) => {
                    *counts.entry(v).or_default() += 1;
                    // Draw a sample: one applied link in eight, one refused in forty.
                    let every = if v == Verdict::Applied { 8 } else { 40 };
                    if counts[&v] % every == 1 {
                        rendered += 1;
                        if let Err(why) = render_link(&fragment, &mut scratch) {
                            failures.push(report(why));
                        }
                    }
                }
                Err(why) => failures.push(report(why)),
            }
        }
    }
    println!(
        "{} links ({counts:?}), {rendered} drawn, in {:.1} s",
        counts.values().sum::<usize>(),
        start.elapsed().as_secs_f64()
    );
    assert!(failures.is_empty(), "\n\n{}\n", failures.join("\n\n"));
    for v in [Verdict::Applied, Verdict::Refused] {
        assert!(
            counts.get(&v).copied().unwrap_or(0) >= 20,
            "too few {v:?} links: {counts:?}"
        );
    }
}

/// Links in the short form (`#id?v=1&key=value…`), made by the app from a mutated state and
/// then mutated as text: never a panic; the lesson named (or the first, with a notice); and
/// what is shown is a state the app writes a link for that reopens to the same view with no
/// notice (the nearest valid state, and stable).
#[test]
fn mutated_short_links_open_the_nearest_valid_view() {
    let ids = RotlabApp::lesson_ids();
    let bases = link_bases();
    let mut scratch = Scratch::new();
    let mut failures = Vec::new();
    let (mut with_notice, mut clean, mut rendered) = (0, 0, 0);
    for seed in seeds() {
        let mut rng = Rng::new(seed ^ fnv1a("short links"));
        for n in 0..LINKS_PER_SEED {
            let (id, base) = rng.pick(&bases);
            let mut v = base.clone();
            for _ in 0..rng.below(3) {
                mutate(&mut rng, &mut v);
            }
            // The app's own link for that state, if the lesson takes it; else its start's.
            let mut maker = RotlabApp::new(None, StartOptions::default());
            maker.select(id).expect("a lesson id from the app");
            let _ = maker.current_lesson_mut().set_state(v);
            let mut fragment = maker.fragment();
            if rng.chance(0.8) {
                mutate_text(&mut rng, &mut fragment);
            }
            let report = |why: String| {
                format!(
                    "short link {n} of seed {seed:#x} (ROTLAB_FUZZ_SEED={seed:#x}): {why}\n  fragment {}",
                    short(&fragment, 300)
                )
            };
            let opened = catch_unwind(|| {
                let mut app = RotlabApp::new(None, StartOptions::default());
                app.open_fragment(&fragment);
                app
            });
            let app = match opened {
                Ok(app) => app,
                Err(p) => {
                    failures.push(report(format!("panicked: {}", panic_text(&*p))));
                    continue;
                }
            };
            let named = fragment.trim_start_matches('#');
            let named = named.split_once('?').map_or(named, |(id, _)| id);
            if !named.is_empty()
                && !ids.contains(&named)
                && (app.notice().is_none() || app.current_lesson().id() != ids[0])
            {
                failures.push(report(
                    "a link to no lesson: not the first lesson with a notice".into(),
                ));
                continue;
            }
            if app.notice().is_some() {
                with_notice += 1;
            } else {
                clean += 1;
            }
            let again_link = app.fragment();
            let mut again = RotlabApp::new(None, StartOptions::default());
            again.open_fragment(&again_link);
            if again.notice().is_some()
                || again.current_lesson().id() != app.current_lesson().id()
                || again.current_lesson().state() != app.current_lesson().state()
                || again.fragment() != again_link
            {
                failures.push(report(format!(
                    "the view shown does not reopen from its own link {}: {:?}",
                    short(&again_link, 300),
                    again.notice()
                )));
                continue;
            }
            if (with_notice + clean) % 25 == 1 {
                rendered += 1;
                if let Err(why) = render_link(&fragment, &mut scratch) {
                    failures.push(report(why));
                }
            }
        }
    }
    println!("{clean} short links followed in full, {with_notice} in part, {rendered} drawn");
    assert!(failures.is_empty(), "\n\n{}\n", failures.join("\n\n"));
    assert!(
        clean >= 20 && with_notice >= 20,
        "{clean} clean, {with_notice} with a notice"
    );
}

// ---------------------------------------------------------------------------------------------
// What the random input found, replayed directly

/// Each bug the tests above found, as a plain case: fixed, and kept fixed.
#[test]
fn what_random_input_found_stays_fixed() {
    let mut scratch = Scratch::new();
    let opened = |fragment: &str| {
        let mut app = RotlabApp::new(None, StartOptions::default());
        app.open_fragment(fragment);
        app
    };
    // app.rs, percent_decode: a character of more than one byte after '%' panicked.
    assert!(opened("#slerp?%€1").notice().is_some());
    // A camera distance of 1e39 became an f32 ∞, which serializes as null: refused now.
    let app = opened(r#"#basis-3d?{"camera":{"distance":1e39}}"#);
    assert!(app.notice().is_some(), "a camera at 1e39 is refused");
    round_trip(app.current_lesson(), &mut scratch).unwrap();
    for fragment in [
        // quaternions.rs: the debug assertion q₁q₂ − q₂q₁ = 2(v₁ × v₂) had a bound that
        // rounding broke for large w.
        r#"#quaternions?{"q1":[1e8,0.1,0.2,0.3],"q2":[1e8,0.3,0.2,0.1]}"#,
        // rotmath, Quat::norm of a subnormal quaternion was NaN: "NaN° from A" on the long arc
        // at equal ends, t = 5e-324.
        r#"#slerp?{"from":[0,0,0],"to":[0,0,0],"arc":"Long","t":5e-324}"#,
    ] {
        let h = app_at(fragment, BASE);
        assert_eq!(h.state().notice(), None, "{fragment}");
        check(&h, &mut scratch).unwrap_or_else(|e| panic!("{fragment}: {e}"));
    }
    // field.rs: −1.8e308 in a coordinate gave det M = −∞; the field stops at −1e12.
    let mut h = app_at("rotation-2d", BASE);
    h.query_all_by_role_and_label(Role::SpinButton, "x")
        .next()
        .expect("the image of (1, 0)'s x field")
        .set_value_accesskit(-f64::MAX);
    h.run_ok();
    assert_eq!(crate::common::state(&h)["x_image"][0], json!(-1e12));
    check(&h, &mut scratch).unwrap();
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
