//! Practice for this lesson (written next).

use super::Kind;

pub const KINDS: &[Kind] = &[];
