//! The lessons, in the essay's order, then the tools. A lesson is one folder: `mod.rs` is its
//! state and `ui` (and its examples), `exercises.rs` its practice kinds. [`LESSONS`] is the
//! whole registry: the app, the command line and every test that goes through all lessons read
//! it, so a new lesson is its folder and one line there.

use crate::lesson::AnyLesson;

pub mod assignment;
pub mod basis_3d;
pub mod conclusion;
pub mod converter;
pub mod cost;
pub mod errata;
pub mod euler_angles;
pub mod gimbal_lock;
pub mod quaternions;
pub mod rotating_vectors;
pub mod rotation_2d;
pub mod slerp;
pub mod usability;

/// One line of the lesson list.
pub struct Entry {
    /// The heading it is listed under.
    pub heading: &'static str,
    /// The lesson at its start (its `Default`).
    pub make: fn() -> Box<dyn AnyLesson>,
}

const fn entry<T: AnyLesson + Default + 'static>(heading: &'static str) -> Entry {
    Entry {
        heading,
        make: boxed::<T>,
    }
}

fn boxed<T: AnyLesson + Default + 'static>() -> Box<dyn AnyLesson> {
    Box::<T>::default()
}

const MATRICES: &str = "ROTATION MATRICES (§2)";
const QUATERNIONS: &str = "QUATERNIONS (§3)";
const CONCLUSION: &str = "CONCLUSION (§4)";
const TOOLS: &str = "TOOLS";

/// Every lesson, in the order the lesson list shows them.
pub const LESSONS: &[Entry] = &[
    entry::<rotation_2d::Rotation2d>(MATRICES),
    entry::<basis_3d::Basis3d>(MATRICES),
    entry::<euler_angles::EulerAngles>(MATRICES),
    entry::<gimbal_lock::GimbalLock>(MATRICES),
    entry::<quaternions::Quaternions>(QUATERNIONS),
    entry::<rotating_vectors::RotatingVectors>(QUATERNIONS),
    entry::<cost::Cost>(QUATERNIONS),
    entry::<usability::Usability>(QUATERNIONS),
    entry::<slerp::Slerp>(QUATERNIONS),
    entry::<conclusion::Conclusion>(CONCLUSION),
    entry::<converter::Converter>(TOOLS),
    entry::<assignment::Assignment>(TOOLS),
    entry::<errata::Errata>(TOOLS),
];

/// Every lesson at its start, in order.
#[must_use]
pub fn all() -> Vec<Box<dyn AnyLesson>> {
    LESSONS.iter().map(|e| (e.make)()).collect()
}
