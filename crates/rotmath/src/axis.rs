//! The three coordinate axes: a leaf module, so matrices, quaternions and Euler angles can all
//! name an axis without depending on each other.

use core::fmt;

use serde::{Deserialize, Serialize};

use crate::scalar::Scalar;
use crate::vec::Vec3;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Axis {
    /// x (left ↔ right in the essay).
    X,
    /// y (forward ↔ back in the essay: the aircraft's nose).
    Y,
    /// z (up ↕ down in the essay).
    Z,
}

impl Axis {
    /// All three, in order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// 0, 1 or 2.
    #[must_use]
    #[inline]
    pub const fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// The axis with this index, if 0, 1 or 2.
    #[must_use]
    pub const fn from_index(i: usize) -> Option<Axis> {
        match i {
            0 => Some(Axis::X),
            1 => Some(Axis::Y),
            2 => Some(Axis::Z),
            _ => None,
        }
    }

    /// `'X'`, `'Y'` or `'Z'`.
    #[must_use]
    pub const fn letter(self) -> char {
        match self {
            Axis::X => 'X',
            Axis::Y => 'Y',
            Axis::Z => 'Z',
        }
    }

    /// The unit vector along this axis.
    #[must_use]
    pub fn unit<S: Scalar>(self) -> Vec3<S> {
        match self {
            Axis::X => Vec3::X,
            Axis::Y => Vec3::Y,
            Axis::Z => Vec3::Z,
        }
    }

    /// The axis that is neither `a` nor `b` (for `a ≠ b`).
    pub(crate) const fn third(a: Axis, b: Axis) -> Axis {
        match 3 - a.index() - b.index() {
            0 => Axis::X,
            1 => Axis::Y,
            _ => Axis::Z,
        }
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.letter())
    }
}
