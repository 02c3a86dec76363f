//! What an exercise is: the question, what it shows, what the learner gives, and its check.

use rotmath::{Mat2, Mat3, Quat};

use super::Rng;

/// Something the question shows besides its text.
pub enum Given {
    /// A formula or a line of numbers, in the math font.
    Math(String),
    Matrix2(Mat2<f64>),
    Matrix3(Mat3<f64>),
}

/// What the learner gives.
pub enum Input {
    /// `count` numbers in one text field.
    Numbers { label: &'static str, count: usize },
    /// One of `options`.
    Choice {
        label: &'static str,
        options: Vec<String>,
    },
    /// The images of (1, 0) and (0, 1), dragged on a plot: four numbers, `x₁, y₁, x₂, y₂`.
    Tips { label: &'static str },
}

/// One answer, as read from its input.
#[derive(Clone, Debug, PartialEq)]
pub enum Answer {
    Numbers(Vec<f64>),
    Choice(usize),
}

impl Answer {
    /// The numbers of a numeric answer (empty for a choice).
    #[must_use]
    pub fn numbers(&self) -> &[f64] {
        match self {
            Answer::Numbers(v) => v,
            Answer::Choice(_) => &[],
        }
    }

    /// The index of a choice (`None` for numbers).
    #[must_use]
    pub fn choice(&self) -> Option<usize> {
        match self {
            Answer::Choice(i) => Some(*i),
            Answer::Numbers(_) => None,
        }
    }
}

/// What a check says to an answer that is not one of the choices (the reader gives a choice
/// input only its choices, so only a hand-made answer gets it).
pub const PICK_ONE: &str = "Pick one of the choices.";

/// Right or wrong, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub correct: bool,
    pub message: String,
}

impl Verdict {
    #[must_use]
    pub fn right(message: impl Into<String>) -> Self {
        Self {
            correct: true,
            message: message.into(),
        }
    }

    #[must_use]
    pub fn wrong(message: impl Into<String>) -> Self {
        Self {
            correct: false,
            message: message.into(),
        }
    }
}

/// Checks the answers (one per input, already read).
pub type Check = Box<dyn Fn(&[Answer]) -> Verdict>;
/// The target orientation and, when the answers give one, the learner's.
pub type Ghost = Box<dyn Fn(&[Answer]) -> (Quat<f64>, Option<Quat<f64>>)>;

/// One exercise, ready to show.
pub struct Exercise {
    pub question: String,
    pub given: Vec<Given>,
    pub inputs: Vec<Input>,
    /// How close counts as right, as the page says it ("within 0.005 per entry").
    pub tolerance: String,
    pub hint: String,
    /// The worked solution, a line per step.
    pub solution: Vec<String>,
    pub check: Check,
    pub ghost: Option<Ghost>,
    /// The generated parameters in one line: what the lesson's `exercises.txt` records.
    pub summary: String,
}

/// One kind of exercise in a lesson.
pub struct Kind {
    pub name: &'static str,
    pub generate: fn(&mut Rng) -> Exercise,
}

impl Kind {
    /// Exercise `number` of this kind, kind `index` of `lesson`.
    #[must_use]
    pub fn exercise(&self, lesson: &str, index: usize, number: u64) -> Exercise {
        (self.generate)(&mut Rng::for_exercise(lesson, index, number))
    }

    /// The number "Next exercise" goes to from `number`: the first after it whose exercise is
    /// another one (its summary differs). Where parameters are drawn from a small set, the
    /// next seed alone gave the same exercise again up to a third of the time. A kind that
    /// makes one exercise only goes on to `number + 1`.
    #[must_use]
    pub fn next_after(&self, lesson: &str, index: usize, number: u64) -> u64 {
        const TRIES: u64 = 64;
        let now = self.exercise(lesson, index, number).summary;
        (1..=TRIES)
            .map(|step| number.wrapping_add(step))
            .find(|&n| self.exercise(lesson, index, n).summary != now)
            .unwrap_or(number.wrapping_add(1))
    }
}
