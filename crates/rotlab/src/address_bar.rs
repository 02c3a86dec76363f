//! When the web page writes the address bar, and how: the policy of `web.rs`, kept free of the
//! browser so that native tests can drive it frame by frame.
//!
//! - A change of lesson is a new history entry (push), so Back returns to the lesson before;
//!   the entry being left first gets its latest state.
//! - A change inside a lesson replaces the entry, at most once per [`AddressBar::INTERVAL_MS`],
//!   so a slider drag does not flood Back (browsers also throttle navigation calls, and warn).
//! - An address the page did not write (Back, Forward, an edited address) is the learner's: it
//!   is followed, and never counted as a lesson change.
//!
//! The page reads `location.hash` itself rather than eframe's `web_info.location.hash`:
//! eframe's is percent-decoded, and a decoded `%26` would end a pair of the link (`crate::link`).
//! The fragments the app writes come back from `location.hash` unchanged, since `link`
//! percent-encodes every character the URL parser would.

/// A write to the address bar.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AddressWrite {
    /// `history.pushState`: a new entry.
    Push(String),
    /// `history.replaceState`: in place of this entry.
    Replace(String),
}

/// What to do after a frame: the writes, in order, and when to be called again to make a
/// replacement that is waiting for the interval.
#[derive(Debug, Default, PartialEq)]
pub struct AddressSteps {
    pub writes: Vec<AddressWrite>,
    /// Milliseconds until the waiting replacement may be written.
    pub again_in_ms: Option<f64>,
}

/// The address bar as the page knows it.
#[derive(Debug)]
pub struct AddressBar {
    /// What the address bar holds: as the page last wrote it, or last read it.
    address: String,
    /// The fragment the app showed at the last [`AddressBar::shown`] ("" before the first),
    /// and its lesson.
    fragment: String,
    lesson: String,
    /// A fragment waiting to replace the address.
    pending: Option<String>,
    last_write_ms: f64,
}

impl AddressBar {
    /// At most one replacement per this many milliseconds.
    pub const INTERVAL_MS: f64 = 250.0;

    /// The bar as the page opened: `address` is `location.hash` ("" or `#…`).
    #[must_use]
    pub fn new(address: &str) -> Self {
        Self {
            address: address.to_owned(),
            fragment: String::new(),
            lesson: String::new(),
            pending: None,
            last_write_ms: f64::NEG_INFINITY,
        }
    }

    /// The fragment the app showed at the last call of [`AddressBar::shown`] or
    /// [`AddressBar::followed`].
    #[must_use]
    pub fn fragment(&self) -> &str {
        &self.fragment
    }

    /// Given `location.hash` now: the address to open when the learner put it there (Back,
    /// Forward, an edited address), `None` when it is the page's own.
    #[must_use]
    pub fn navigation(&mut self, hash: &str) -> Option<String> {
        (hash != self.address).then(|| {
            self.address = hash.to_owned();
            hash.to_owned()
        })
    }

    /// The app opened what [`AddressBar::navigation`] gave and now shows `fragment` of
    /// `lesson`: not a lesson change. When the app wrote the address differently (a link that
    /// left a part out), the app's form replaces it.
    pub fn followed(&mut self, fragment: &str, lesson: &str) {
        self.fragment = fragment.to_owned();
        self.lesson = lesson.to_owned();
        self.pending = (fragment != self.address).then(|| fragment.to_owned());
    }

    /// The app drew a frame showing `fragment` of `lesson`, at `now_ms`: what to write.
    #[must_use]
    pub fn shown(&mut self, fragment: &str, lesson: &str, now_ms: f64) -> AddressSteps {
        let mut steps = AddressSteps::default();
        if fragment != self.fragment {
            let first = self.lesson.is_empty();
            if !first && lesson != self.lesson {
                if let Some(left) = self.pending.take() {
                    steps.writes.push(AddressWrite::Replace(left));
                }
                steps.writes.push(AddressWrite::Push(fragment.to_owned()));
                self.address = fragment.to_owned();
                self.last_write_ms = now_ms;
            } else {
                self.pending = (fragment != self.address).then(|| fragment.to_owned());
            }
            self.fragment = fragment.to_owned();
            self.lesson = lesson.to_owned();
        }
        if let Some(target) = &self.pending {
            let wait = self.last_write_ms + Self::INTERVAL_MS - now_ms;
            if wait <= 0.0 {
                steps.writes.push(AddressWrite::Replace(target.clone()));
                self.address = target.clone();
                self.last_write_ms = now_ms;
                self.pending = None;
            } else {
                steps.again_in_ms = Some(wait);
            }
        }
        steps
    }
}

#[cfg(test)]
mod tests {
    use super::{AddressBar, AddressWrite::*};

    #[test]
    fn the_first_frame_writes_the_apps_form_of_the_address_at_once() {
        let mut bar = AddressBar::new("#slerp");
        let steps = bar.shown("#slerp?v=1&t=0.5", "slerp", 0.0);
        assert_eq!(steps.writes, [Replace("#slerp?v=1&t=0.5".into())]);
        assert_eq!(bar.navigation("#slerp?v=1&t=0.5"), None, "its own write");
        // An address that already says it is left alone.
        let mut bar = AddressBar::new("#cost");
        assert!(bar.shown("#cost", "cost", 0.0).writes.is_empty());
    }

    #[test]
    fn a_drag_replaces_the_entry_at_most_every_interval_and_ends_on_the_last_state() {
        let mut bar = AddressBar::new("#slerp");
        let _ = bar.shown("#slerp", "slerp", 0.0);
        let mut writes = Vec::new();
        let mut waiting = None;
        // 60 frames a second for one second, t changing every frame.
        for frame in 0..60 {
            let now = 1000.0 + f64::from(frame) * 1000.0 / 60.0;
            let steps = bar.shown(&format!("#slerp?v=1&t={frame}"), "slerp", now);
            writes.extend(steps.writes);
            waiting = steps.again_in_ms;
        }
        assert!(
            writes.iter().all(|w| matches!(w, Replace(_))),
            "no new entry: {writes:?}"
        );
        assert_eq!(
            writes.len(),
            4,
            "one write at once, then one per 250 ms: {writes:?}"
        );
        let wait = waiting.expect("the last state waits");
        assert!(wait > 0.0 && wait <= AddressBar::INTERVAL_MS, "{wait}");
        // Called again when the wait is over, with nothing new: the last state is written.
        let steps = bar.shown("#slerp?v=1&t=59", "slerp", 2000.0 + wait);
        assert_eq!(steps.writes, [Replace("#slerp?v=1&t=59".into())]);
        assert_eq!(steps.again_in_ms, None);
    }

    #[test]
    fn a_new_lesson_is_a_new_entry_and_the_one_left_keeps_its_latest_state() {
        let mut bar = AddressBar::new("");
        let _ = bar.shown("#rotation-2d", "rotation-2d", 0.0);
        let _ = bar.shown("#rotation-2d?v=1&theta=30", "rotation-2d", 1000.0);
        // Within the interval of that write: the next state waits…
        let waiting = bar.shown("#rotation-2d?v=1&theta=40", "rotation-2d", 1100.0);
        assert!(waiting.writes.is_empty());
        // …and the lesson change writes it before pushing, at once.
        let steps = bar.shown("#cost", "cost", 1150.0);
        assert_eq!(
            steps.writes,
            [
                Replace("#rotation-2d?v=1&theta=40".into()),
                Push("#cost".into())
            ]
        );
        assert_eq!(steps.again_in_ms, None);
    }

    #[test]
    fn back_and_edited_addresses_are_followed_and_never_pushed() {
        let mut bar = AddressBar::new("#basis-3d");
        let _ = bar.shown("#basis-3d", "basis-3d", 0.0);
        let _ = bar.shown("#slerp", "slerp", 500.0); // Push
        assert_eq!(bar.navigation("#slerp"), None);
        // Back: the address is the learner's, in another lesson.
        assert_eq!(bar.navigation("#basis-3d"), Some("#basis-3d".into()));
        bar.followed("#basis-3d", "basis-3d");
        assert_eq!(bar.fragment(), "#basis-3d");
        let steps = bar.shown("#basis-3d", "basis-3d", 600.0);
        assert!(steps.writes.is_empty(), "no write after Back: {steps:?}");
        // An edited address the app shows in its own form: replaced, not pushed.
        assert_eq!(
            bar.navigation("#gimbal-lock?v=1&angles_deg=0,90"),
            Some("#gimbal-lock?v=1&angles_deg=0,90".into())
        );
        let link = "#gimbal-lock?v=1&angles_deg=0,90,0";
        bar.followed(link, "gimbal-lock");
        let steps = bar.shown(link, "gimbal-lock", 700.0);
        assert!(
            steps.writes.is_empty(),
            "within 250 ms of the push: {steps:?}"
        );
        assert_eq!(steps.again_in_ms, Some(50.0));
        let steps = bar.shown(link, "gimbal-lock", 750.0);
        assert_eq!(steps.writes, [Replace(link.into())]);
    }
}
