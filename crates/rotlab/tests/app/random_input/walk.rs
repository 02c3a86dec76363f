//! One random walk through the whole app, as a learner moves through it: the random input of
//! `input.rs` on whatever lesson is shown, lessons changed by hand, Back and Forward through
//! the history the web page keeps, and reloads.
//!
//! The history is the web page's own policy (`rotlab::address_bar`, which `web.rs` follows)
//! applied to a list of entries: a change of lesson pushes, a change inside one replaces. A
//! reload is a new app from the address and the stored state, as the page starts.
//!
//! After every step, besides `check` (no NaN or ∞ on screen, the lesson's state survives
//! serialize → deserialize):
//! - **the link reopens the state:** a fresh app opening the current fragment shows the same
//!   lesson in the same state, and says nothing was left out;
//! - **storage reads back:** a fresh app restoring what the app stores stores the same again;
//! - **Back, Forward and reload show what the address says**, with what is stored.

use super::input::act;
use super::*;
use rotlab::address_bar::{AddressBar, AddressWrite};

/// Steps per seed of the app-wide walk.
const WALK_STEPS: usize = 300;

/// The browser's history of one tab: entries and the one shown.
struct History {
    entries: Vec<String>,
    index: usize,
}

impl History {
    fn write(&mut self, write: AddressWrite) {
        match write {
            AddressWrite::Push(fragment) => {
                self.entries.truncate(self.index + 1);
                self.entries.push(fragment);
                self.index += 1;
            }
            AddressWrite::Replace(fragment) => self.entries[self.index] = fragment,
        }
    }

    fn current(&self) -> &str {
        &self.entries[self.index]
    }
}

/// The app as the web page runs it: the harness, its address bar, its tab's history, and a
/// clock that moves past the bar's interval every step (so each step's state is written).
struct Page {
    h: H,
    bar: AddressBar,
    history: History,
    now_ms: f64,
}

impl Page {
    fn open(address: &str, stored: Option<String>, size: [f32; 2], history: History) -> Self {
        let mut page = Self {
            h: app_with(address, stored, size),
            bar: AddressBar::new(address),
            history,
            now_ms: 0.0,
        };
        page.written();
        page
    }

    /// After a frame: what the page writes to the address bar goes into the history.
    fn written(&mut self) {
        self.now_ms += AddressBar::INTERVAL_MS + 50.0;
        let app = self.h.state();
        let steps = self
            .bar
            .shown(&app.fragment(), app.current_lesson().id(), self.now_ms);
        for write in steps.writes {
            self.history.write(write);
        }
    }

    /// Back (`by` −1) or Forward (+1), as the browser does it: the address changes, the page
    /// follows it. Says whether there was an entry to go to.
    fn go(&mut self, by: isize) -> bool {
        let Some(index) = self.history.index.checked_add_signed(by) else {
            return false;
        };
        if index >= self.history.entries.len() {
            return false;
        }
        self.history.index = index;
        let address = self.history.current().to_owned();
        if let Some(address) = self.bar.navigation(&address) {
            self.h.state_mut().open_fragment(&address);
            self.h.run_ok();
            let app = self.h.state();
            let (fragment, lesson) = (app.fragment(), app.current_lesson().id().to_owned());
            self.bar.followed(&fragment, &lesson);
        }
        true
    }
}

/// A fresh app, as a link opens it.
fn opened(fragment: &str) -> RotlabApp {
    let mut app = RotlabApp::new(None, StartOptions::default());
    app.open_fragment(fragment);
    app
}

/// The current fragment opens the same lesson in the same state, with nothing left out.
fn link_reopens(app: &RotlabApp) -> Result<(), String> {
    let fragment = app.fragment();
    let fresh = opened(&fragment);
    let (shown, reopened) = (app.current_lesson(), fresh.current_lesson());
    if let Some(notice) = fresh.notice() {
        return Err(format!(
            "the app's own link {} is not followed whole: {notice}",
            short(&fragment, 300)
        ));
    }
    if reopened.id() != shown.id() || reopened.state() != shown.state() {
        return Err(format!(
            "the link {} reopens {} in {}, not {} in {}",
            short(&fragment, 300),
            reopened.id(),
            short(&reopened.state().to_string(), 300),
            shown.id(),
            short(&shown.state().to_string(), 300)
        ));
    }
    Ok(())
}

/// What the app stores restores into an app that stores the same.
fn storage_reads_back(app: &RotlabApp) -> Result<(), String> {
    let stored = app.stored();
    let fresh = RotlabApp::new(
        None,
        StartOptions {
            stored: Some(stored.clone()),
            ..Default::default()
        },
    );
    let again = fresh.stored();
    if again != stored {
        // Where they part, since both begin alike (every lesson's state in one JSON text).
        let at = stored
            .char_indices()
            .zip(again.chars())
            .find(|((_, a), b)| a != b)
            .map_or(stored.len().min(again.len()), |((i, _), _)| i);
        let from = stored[..at]
            .char_indices()
            .rev()
            .nth(60)
            .map_or(0, |(i, _)| i);
        return Err(format!(
            "storage does not read back, from character {at}:\n  stored   …{}\n  restored …{}",
            short(&stored[from..], 200),
            short(&again[from.min(again.len())..], 200)
        ));
    }
    Ok(())
}

/// The app shows what `address` says, on top of `stored` (what a reload or Back must show).
fn shows_address(app: &RotlabApp, address: &str, stored: &str) -> Result<(), String> {
    let mut expected = RotlabApp::new(
        None,
        StartOptions {
            stored: Some(stored.to_owned()),
            ..Default::default()
        },
    );
    expected.open_fragment(address);
    let (shown, wanted) = (app.current_lesson(), expected.current_lesson());
    if shown.id() != wanted.id() || shown.state() != wanted.state() {
        return Err(format!(
            "the address {} should show {} in {}, the app shows {} in {}",
            short(address, 300),
            wanted.id(),
            short(&wanted.state().to_string(), 300),
            shown.id(),
            short(&shown.state().to_string(), 300)
        ));
    }
    Ok(())
}

fn walk(seed: u64, steps: usize, scratch: &mut Scratch) -> Result<(), String> {
    let mut rng = Rng::new(seed ^ fnv1a("the whole app"));
    let mut log: Vec<String> = Vec::new();
    let fail = |step: usize, log: &[String], why: &str| -> String {
        let tail = &log[log.len().saturating_sub(25)..];
        format!(
            "the whole app, seed {seed:#x}, step {step}: {why}\n  replay: ROTLAB_FUZZ_SEED={seed:#x} \
             ROTLAB_FUZZ_STEPS={steps} cargo test -p rotlab --test app random_input::walk\n  \
             last actions:\n    {}",
            tail.join("\n    ")
        )
    };
    let ids = RotlabApp::lesson_ids();
    let first = *rng.pick(&ids);
    log.push(format!("open {first}"));
    let history = History {
        entries: vec![format!("#{first}")],
        index: 0,
    };
    let mut page = catch_unwind(|| Page::open(&format!("#{first}"), None, BASE, history))
        .map_err(|p| fail(0, &log, &format!("panicked: {}", panic_text(&*p))))?;
    let mut size = BASE;
    let (mut backs, mut reloads) = (0, 0);
    for step in 0..steps {
        let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
            let len = log.len();
            match rng.below(100) {
                0..=5 => {
                    let id = *rng.pick(&ids);
                    page.h.state_mut().select(id).expect("a known lesson");
                    log.push(format!("open {id} from the list"));
                    page.h.run_ok();
                }
                6..=10 => {
                    let by = if rng.chance(0.7) { -1 } else { 1 };
                    let what = if by < 0 { "Back" } else { "Forward" };
                    if page.go(by) {
                        backs += 1;
                        log.push(format!("{what} to {}", short(page.history.current(), 80)));
                        let stored = page.h.state().stored();
                        shows_address(page.h.state(), page.history.current(), &stored)?;
                    }
                }
                11..=12 => {
                    let address = page.history.current().to_owned();
                    let stored = page.h.state().stored();
                    log.push(format!("reload at {}", short(&address, 80)));
                    let history = std::mem::replace(
                        &mut page.history,
                        History {
                            entries: Vec::new(),
                            index: 0,
                        },
                    );
                    page = Page::open(&address, Some(stored.clone()), size, history);
                    reloads += 1;
                    shows_address(page.h.state(), &address, &stored)?;
                }
                _ => {
                    act(&mut page.h, &mut rng, &mut size, &mut log, None);
                    page.h.run_ok();
                }
            }
            for entry in &mut log[len..] {
                *entry = format!("{step}: {entry}");
            }
            page.written();
            if step % RENDER_EVERY == 0 || step + 1 == steps {
                page.h
                    .render()
                    .map_err(|e| format!("rendering failed: {e}"))?;
            }
            check(&page.h, scratch)?;
            link_reopens(page.h.state())?;
            storage_reads_back(page.h.state())
        }));
        match outcome {
            Ok(Ok(())) => {}
            Ok(Err(why)) => return Err(fail(step, &log, &why)),
            Err(p) => return Err(fail(step, &log, &format!("panicked: {}", panic_text(&*p)))),
        }
    }
    println!(
        "seed {seed:#x}: {steps} steps, {backs} Back or Forward, {reloads} reloads, {} entries",
        page.history.entries.len()
    );
    Ok(())
}

#[test]
fn the_whole_app_survives_a_random_walk_with_back_forward_and_reloads() {
    let start = Instant::now();
    let steps = env_u64("ROTLAB_FUZZ_STEPS").map_or(WALK_STEPS, |s| s as usize);
    let mut scratch = Scratch::new();
    let failures: Vec<String> = seeds()
        .into_iter()
        .filter_map(|seed| walk(seed, steps, &mut scratch).err())
        .collect();
    println!("in {:.1} s", start.elapsed().as_secs_f64());
    assert!(failures.is_empty(), "\n\n{}\n", failures.join("\n\n"));
}
