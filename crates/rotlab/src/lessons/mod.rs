//! The lessons, in the essay's order, then the tools: one file per lesson, and the list below
//! is the whole registry. A new lesson is a new file and one line in [`groups`].

use crate::lesson::AnyLesson;

pub mod basis_3d;
pub mod converter;
pub mod cost;
pub mod errata;
pub mod euler_angles;
pub mod gimbal_lock;
pub mod quaternions;
pub mod rotating_vectors;
pub mod rotation_2d;
pub mod slerp;

/// Lessons listed under one heading.
pub struct LessonGroup {
    /// The heading in the lesson list.
    pub heading: &'static str,
    pub lessons: Vec<Box<dyn AnyLesson>>,
}

/// Builds the groups from headings and lesson types; each lesson starts at its `Default`.
macro_rules! lesson_groups {
    ($($heading:literal => [$($lesson:ty),* $(,)?]),* $(,)?) => {
        vec![$(LessonGroup {
            heading: $heading,
            lessons: vec![$(Box::<$lesson>::default() as Box<dyn AnyLesson>),*],
        }),*]
    };
}

/// Every lesson, grouped as the lesson list shows them, in order.
#[must_use]
pub fn groups() -> Vec<LessonGroup> {
    lesson_groups! {
        "ROTATION MATRICES (§2)" => [
            rotation_2d::Rotation2d, basis_3d::Basis3d, euler_angles::EulerAngles, gimbal_lock::GimbalLock,
        ],
        "QUATERNIONS (§3)" => [
            quaternions::Quaternions, rotating_vectors::RotatingVectors, cost::Cost, slerp::Slerp,
        ],
        "TOOLS" => [converter::Converter, errata::Errata],
    }
}
