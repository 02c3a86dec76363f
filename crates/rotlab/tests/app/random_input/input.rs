//! Random input on every lesson: clicks, drags, keys, typing, resizes.

use super::*;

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
pub(super) fn act(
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

// One test per seed, so that the two run side by side with the other tests: each is about
// half a minute on lavapipe, the longest tests of the suite.
#[test]
fn every_lesson_survives_random_input_from_the_first_seed() {
    every_lesson_survives_random_input(seeds()[0]);
}

#[test]
fn every_lesson_survives_random_input_from_the_second_seed() {
    match seeds().get(1) {
        Some(&seed) => every_lesson_survives_random_input(seed),
        None => println!("skipped: ROTLAB_FUZZ_SEED names one seed, which the first test runs"),
    }
}

fn every_lesson_survives_random_input(seed: u64) {
    let start = Instant::now();
    let steps = env_u64("ROTLAB_FUZZ_STEPS").map_or(STEPS_PER_SEED, |s| s as usize);
    let mut scratch = Scratch::new();
    let mut failures = Vec::new();
    let mut ran = 0;
    for id in RotlabApp::lesson_ids() {
        if !wanted(id) {
            continue;
        }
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
    println!(
        "{ran} random steps in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    assert!(ran > 0, "ROTLAB_FUZZ_LESSON names no lesson");
    assert!(failures.is_empty(), "\n\n{}\n", failures.join("\n\n"));
}
