//! What the learner has done, per lesson: kept by the app with the rest of its memory.
//!
//! Mastery and review follow two rules, simple enough to say on the page:
//! - a kind is **mastered** while its last three first checks were right, each without the
//!   hint or the solution opened before it; a mistake makes it "practising" again;
//! - **Review** serves the kind that is most overdue. Time is counted in first checks, across
//!   every lesson: a kind just answered right is due again after 2, 4, 8, 16, then 32 more
//!   checks (the gap doubles with each right answer in a row), one answered wrong after 1. Kinds
//!   not started come after every due one, in the essay's order.
//!
//! Counting in checks rather than days keeps the rule the same for a student who practises an
//! hour once a week and one who practises ten minutes a day, and makes it testable.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// What the learner has done in one lesson's practice.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Progress {
    /// For each exercise tried (`"kind-number"`), whether its first check was right.
    pub tried: BTreeMap<String, bool>,
    /// For each kind tried (by its index among the lesson's kinds): its run and when it is due.
    pub kinds: BTreeMap<usize, KindProgress>,
    /// The reader's trials of an experiment (§3.6's orientation matching), in order.
    pub trials: Vec<Trial>,
}

/// One trial of §3.6's experiment: matching a target orientation with one handle.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Trial {
    /// The handle's name, as the page shows it.
    pub handle: String,
    /// The target's number (the same number is the same target for everyone).
    pub target: u64,
    /// Seconds from the start to the match (or to giving up).
    pub seconds: f64,
    /// Separate adjustments: each run of changes with a still frame before it.
    pub adjustments: u32,
    /// The angle left between the orientation reached and the target, degrees.
    pub error_deg: f64,
    /// Whether it came within the tolerance.
    pub matched: bool,
}

/// One kind's record, for mastery and review.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct KindProgress {
    /// First checks right in a row, the last one included (0 after a mistake).
    pub streak: u32,
    /// The exercise number last checked: review goes on from it.
    pub last: u64,
    /// The check count (all lessons together) from which the kind is due again.
    pub due: u64,
}

/// How far a learner is with a kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mastery {
    NotStarted,
    /// Tried; this many first checks right in a row (fewer than [`MASTERED_AFTER`]).
    Practising(u32),
    Mastered,
}

/// Right first checks in a row that master a kind.
pub const MASTERED_AFTER: u32 = 3;

/// The longest gap Review leaves before a kind comes back, in first checks.
const LONGEST_GAP: u64 = 32;

impl Progress {
    #[must_use]
    pub fn attempted(&self) -> usize {
        self.tried.len()
    }

    #[must_use]
    pub fn first_time(&self) -> usize {
        self.tried.values().filter(|&&ok| ok).count()
    }

    /// How far the learner is with kind `kind`.
    #[must_use]
    pub fn mastery(&self, kind: usize) -> Mastery {
        match self.kinds.get(&kind) {
            None => Mastery::NotStarted,
            Some(k) if k.streak >= MASTERED_AFTER => Mastery::Mastered,
            Some(k) => Mastery::Practising(k.streak),
        }
    }

    /// How many of `kinds` kinds are mastered.
    #[must_use]
    pub fn mastered(&self, kinds: usize) -> usize {
        (0..kinds)
            .filter(|&k| self.mastery(k) == Mastery::Mastered)
            .count()
    }

    /// Records the first check of an exercise, made when `clock` first checks had been made
    /// before it (all lessons). An exercise checked before (a link, a reload) changes nothing:
    /// its answer may have been seen, so it counts neither as tried again nor for mastery.
    /// Returns whether it counted.
    pub fn record(&mut self, attempt: &Attempt, clock: u64) -> bool {
        let key = format!("{}-{}", attempt.kind, attempt.number);
        if self.tried.contains_key(&key) {
            return false;
        }
        self.tried.insert(key, attempt.right);
        let k = self.kinds.entry(attempt.kind).or_default();
        k.last = attempt.number;
        let now = clock + 1;
        if attempt.right {
            k.streak += 1;
            k.due = now + (1u64 << k.streak.min(5)).min(LONGEST_GAP);
        } else {
            k.streak = 0;
            k.due = now + 1;
        }
        true
    }

    /// Whether exercise `number` of `kind` was checked before.
    #[must_use]
    pub fn was_tried(&self, kind: usize, number: u64) -> bool {
        self.tried.contains_key(&format!("{kind}-{number}"))
    }
}

/// The first checks made so far, all lessons together: the clock Review counts in.
#[must_use]
pub fn clock(progress: &BTreeMap<String, Progress>) -> u64 {
    progress.values().map(|p| p.tried.len() as u64).sum()
}

/// What Review serves next among `lessons` (each lesson's id and number of kinds, in the
/// essay's order): the kind due longest ago (a lower streak first where two are due alike),
/// else the first kind not started, else the one due soonest.
#[must_use]
pub fn review(
    lessons: &[(&'static str, usize)],
    progress: &BTreeMap<String, Progress>,
) -> Option<(&'static str, usize)> {
    let now = clock(progress);
    let mut started = Vec::new();
    let mut not_started = None;
    for &(id, count) in lessons {
        let p = progress.get(id);
        for kind in 0..count {
            match p.and_then(|p| p.kinds.get(&kind)) {
                Some(k) => started.push((k.due, k.streak, id, kind)),
                None => {
                    not_started.get_or_insert((id, kind));
                }
            }
        }
    }
    // Stable: among equals, the essay's order stays.
    started.sort_by_key(|&(due, streak, _, _)| (due, streak));
    let due_now = started.iter().find(|&&(due, ..)| due <= now);
    due_now
        .map(|&(_, _, id, kind)| (id, kind))
        .or(not_started)
        .or_else(|| started.first().map(|&(_, _, id, kind)| (id, kind)))
}

/// A first check of an exercise, for the app's [`Progress`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attempt {
    pub lesson: &'static str,
    pub kind: usize,
    pub number: u64,
    pub right: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn attempt(kind: usize, number: u64, right: bool) -> Attempt {
        Attempt {
            lesson: "rotation-2d",
            kind,
            number,
            right,
        }
    }

    #[test]
    fn three_right_in_a_row_master_a_kind_and_a_mistake_undoes_it() {
        let mut p = Progress::default();
        assert_eq!(p.mastery(0), Mastery::NotStarted);
        for (n, right) in [(0, true), (1, false), (2, true), (3, true)] {
            assert!(p.record(&attempt(0, n, right), n));
        }
        assert_eq!(p.mastery(0), Mastery::Practising(2));
        assert!(p.record(&attempt(0, 4, true), 4));
        assert_eq!(p.mastery(0), Mastery::Mastered);
        assert_eq!(p.mastered(3), 1);
        assert!(p.record(&attempt(0, 5, false), 5));
        assert_eq!(p.mastery(0), Mastery::Practising(0));
    }

    #[test]
    fn an_exercise_checked_before_counts_once() {
        let mut p = Progress::default();
        assert!(p.record(&attempt(1, 7, false), 0));
        assert!(!p.record(&attempt(1, 7, true), 1));
        assert_eq!(p.kinds[&1].streak, 0);
        assert_eq!(p.tried.len(), 1);
    }

    #[test]
    fn the_gap_doubles_with_each_right_answer_and_a_mistake_brings_it_back_next() {
        let mut p = Progress::default();
        // The 1st, 2nd, 3rd … right answer in a row, made at clock 10, 20, 30 …
        for (i, gap) in [2, 4, 8, 16, 32, 32].into_iter().enumerate() {
            let clock = 10 * (i as u64 + 1);
            p.record(&attempt(0, i as u64, true), clock);
            assert_eq!(p.kinds[&0].due, clock + 1 + gap, "right answer {}", i + 1);
        }
        p.record(&attempt(0, 99, false), 100);
        assert_eq!(p.kinds[&0].due, 102);
    }

    #[test]
    fn review_serves_the_most_overdue_then_what_is_not_started() {
        let lessons = [("a", 2), ("b", 1)];
        let mut progress = BTreeMap::new();
        assert_eq!(review(&lessons, &progress), Some(("a", 0)));
        // a/0 right (due at 1 + 2 = 3), a/1 wrong (due at 2 + 1 = 3): both wait; b/0 is new.
        let a: &mut Progress = progress.entry("a".to_owned()).or_default();
        a.record(&attempt(0, 0, true), 0);
        a.record(&attempt(1, 0, false), 1);
        assert_eq!(review(&lessons, &progress), Some(("b", 0)));
        // One more check elsewhere: now 3, and both are due; the lower streak goes first.
        progress
            .entry("b".to_owned())
            .or_default()
            .record(&attempt(0, 0, true), 2);
        assert_eq!(review(&lessons, &progress), Some(("a", 1)));
        assert_eq!(review(&[], &progress), None);
    }
}
