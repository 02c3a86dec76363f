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

fn group(heading: &'static str, lessons: Vec<Box<dyn AnyLesson>>) -> LessonGroup {
    LessonGroup { heading, lessons }
}

/// Every lesson, grouped as the lesson list shows them, in order.
#[must_use]
pub fn groups() -> Vec<LessonGroup> {
    vec![
        group(
            "ROTATION MATRICES (§2)",
            vec![
                Box::<rotation_2d::Rotation2d>::default(),
                Box::<basis_3d::Basis3d>::default(),
                Box::<euler_angles::EulerAngles>::default(),
                Box::<gimbal_lock::GimbalLock>::default(),
            ],
        ),
        group(
            "QUATERNIONS (§3)",
            vec![
                Box::<quaternions::Quaternions>::default(),
                Box::<rotating_vectors::RotatingVectors>::default(),
                Box::<cost::Cost>::default(),
                Box::<slerp::Slerp>::default(),
            ],
        ),
        group(
            "TOOLS",
            vec![
                Box::<converter::Converter>::default(),
                Box::<errata::Errata>::default(),
            ],
        ),
    ]
}
