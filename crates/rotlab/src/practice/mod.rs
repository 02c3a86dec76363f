//! Practice: exercises with feedback at the end of each essay lesson, generated from a seed and
//! checked by rotmath.
//!
//! A lesson lists its exercise kinds, easiest first (`Lesson::practice`, in the lesson's own
//! `exercises.rs`). An exercise is `(kind.generate)(&mut Rng::for_exercise(lesson, kind, number))`: the same lesson,
//! kind and number give the same exercise on the web, natively and in tests, because the
//! generator only makes integer choices (angles, signs, indices) and everything else is
//! computed from them. The first [`NICE_FIRST`] exercises of a kind choose from the values
//! worked by hand; later ones from finer grids ([`Rng::nice`], [`Rng::angle`]). The kind and number are part of the lesson's state, so a link
//! (a teacher's "class link") gives everyone the same exercise.
//!
//! The learner types numbers (as the Converter reads them, plus `1/2`, `√2/2` and `sqrt(3)/2`)
//! or picks a choice; `check` answers right or wrong and, for a known mistake (the full angle
//! for the half angle, a product in the wrong order, a row for a column, radians for degrees…),
//! says which one. "Hint" gives one step, "Show solution" the worked steps; where an exercise is
//! about an orientation, a figure shows the target and the learner's answer side by side.

mod answer;
mod checking;
mod exact;
mod exercise;
mod part;
mod progress;
mod rng;
mod tips;

pub use answer::{parse_exact, parse_numbers, read_answers};
pub use checking::{
    close, degrees, euler_ghost, euler_quat, euler_slip_made, euler_triples, list, matrix_inputs,
    mistake_made, off_deg, row_major, trimmed_list, typed_matrix, wrap_deg, wrong_angles,
    wrong_cells, wrong_entries, EulerSlip, Mistake, T1_T2_T3,
};
pub use exact::{exact, exact_list, factor, plain, quat_text, small_quat};
pub use exercise::{Answer, Check, Exercise, Ghost, Given, Input, Kind, Verdict, PICK_ONE};
pub use part::{overview, Picked, Practice, Practised, Shown};
pub use progress::{
    clock, review, Attempt, KindProgress, Mastery, Progress, Trial, MASTERED_AFTER,
};
pub use rng::{Rng, NICE_FIRST};
