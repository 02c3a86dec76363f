//! What the learner has done, per lesson: kept by the app with the rest of its memory.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// What the learner has done in one lesson's practice: for each exercise tried
/// (`"kind-number"`), whether the first check was right.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct Progress {
    pub tried: BTreeMap<String, bool>,
}

impl Progress {
    #[must_use]
    pub fn attempted(&self) -> usize {
        self.tried.len()
    }

    #[must_use]
    pub fn first_time(&self) -> usize {
        self.tried.values().filter(|&&ok| ok).count()
    }
}

/// A first check of an exercise, for the app's [`Progress`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attempt {
    pub lesson: &'static str,
    pub kind: usize,
    pub number: u64,
    pub right: bool,
}
