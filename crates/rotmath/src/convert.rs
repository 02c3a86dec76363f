//! The one conversion pipeline behind `rotlab convert` and the Converter page: typed numbers in
//! (a strict parser, [`parse_number`] and [`parse_list`]), one representation of a rotation in
//! ([`RotationInput`]), every representation out ([`convert`] → [`Conversion`]).
//!
//! The steps, always the same: build the quaternion of the input, normalize it, make its sign
//! canonical (w ≥ 0), take its matrix and axis–angle, then the Euler angles the
//! [`EulerTarget`] asks for and their gimbal-lock analysis.
//!
//! Error messages never name the input (the caller does: `--quat: …`, `Quaternion: …`), so the
//! same failure reads the same on the command line and on the page.

use core::fmt;

use serde::{Deserialize, Serialize};

use crate::{analyze_gimbal, Euler, EulerOrder, Frame, GimbalAnalysis, Mat3, Quat, Vec3};

// ---------------------------------------------------------------------------------------------
// numbers

/// Why a piece of text is not a number a rotation can use.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NumberError {
    /// Nothing (or only spaces) where a number should be.
    Empty,
    /// Text that Rust's `f64` parser does not accept; holds the text.
    NotANumber(String),
    /// `NaN` (in any case).
    NaN,
    /// `inf`, `-infinity`, … written out.
    Infinite,
    /// A finite-looking number too large for `f64` (`1e999`); holds the text.
    Overflow(String),
}

impl fmt::Display for NumberError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NumberError::Empty => write!(f, "a number is missing (empty value)"),
            NumberError::NotANumber(t) => write!(f, "'{}' is not a number", quote_input(t)),
            NumberError::NaN => write!(f, "NaN is not allowed"),
            NumberError::Infinite => write!(f, "infinity is not allowed"),
            NumberError::Overflow(t) => write!(
                f,
                "'{}' overflows (too large for a 64-bit float)",
                quote_input(t)
            ),
        }
    }
}

impl std::error::Error for NumberError {}

/// How typed input is quoted in an error message: control characters become spaces and more
/// than 60 characters are cut with "…", so the message stays one readable line.
#[must_use]
pub fn quote_input(s: &str) -> String {
    let t: String = s
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    if t.chars().count() > 60 {
        format!("{}…", t.chars().take(60).collect::<String>())
    } else {
        t
    }
}

/// One finite number, in any form Rust's `f64` parser accepts (`-0.5`, `+1`, `1e-17`, `.5`),
/// with surrounding whitespace ignored. NaN, infinities and overflow (`1e999`) are refused.
///
/// ```
/// use rotmath::{parse_number, NumberError};
/// assert_eq!(parse_number(" -0.5 "), Ok(-0.5));
/// assert_eq!(parse_number("nan"), Err(NumberError::NaN));
/// assert_eq!(parse_number("-inf"), Err(NumberError::Infinite));
/// assert_eq!(parse_number("1e999"), Err(NumberError::Overflow("1e999".into())));
/// ```
pub fn parse_number(text: &str) -> Result<f64, NumberError> {
    let t = text.trim();
    if t.is_empty() {
        return Err(NumberError::Empty);
    }
    let v: f64 = t
        .parse()
        .map_err(|_| NumberError::NotANumber(t.to_owned()))?;
    if v.is_nan() {
        Err(NumberError::NaN)
    } else if v.is_infinite() {
        if t.to_ascii_lowercase().contains("inf") {
            Err(NumberError::Infinite)
        } else {
            Err(NumberError::Overflow(t.to_owned()))
        }
    } else {
        Ok(v)
    }
}

/// How the numbers of a list are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ListSyntax {
    /// Exactly one comma between numbers, as on a command line (`1,2,3`, spaces around a
    /// number allowed): the count is checked first, and an empty item (`1,,3`) is an error.
    Commas,
    /// As people paste vectors: any mix of spaces, line breaks, `,` and `;` between numbers,
    /// brackets `[] () {}` ignored, the Unicode minus `−` read as `-` (`[1, 2, 3]`,
    /// `(1; 2; 3)`, `1 2 3`). Every number is checked first, then the count.
    Free,
}

/// Why a list of numbers was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ListError {
    /// No number at all ([`ListSyntax::Free`]); holds how many were expected.
    Nothing {
        /// How many numbers the list needs.
        expected: usize,
    },
    /// The wrong number of numbers.
    Count {
        /// How many numbers the list needs.
        expected: usize,
        /// How many items were given.
        found: usize,
    },
    /// One item is not a usable number.
    Number(NumberError),
}

impl fmt::Display for ListError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ListError::Nothing { expected } => write!(
                f,
                "type {expected} number{}",
                if *expected == 1 { "" } else { "s" }
            ),
            ListError::Count { expected, found } => {
                write!(f, "expected {expected} numbers, found {found}")
            }
            ListError::Number(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ListError {}

/// Exactly `n` numbers written in `syntax`, each checked by [`parse_number`].
///
/// ```
/// use rotmath::{parse_list, ListError, ListSyntax, NumberError};
/// assert_eq!(parse_list("1,-2, 3", 3, ListSyntax::Commas), Ok(vec![1.0, -2.0, 3.0]));
/// assert_eq!(parse_list("[1 −2; 3]", 3, ListSyntax::Free), Ok(vec![1.0, -2.0, 3.0]));
/// assert_eq!(
///     parse_list("1,,3", 3, ListSyntax::Commas),
///     Err(ListError::Number(NumberError::Empty))
/// );
/// ```
pub fn parse_list(text: &str, n: usize, syntax: ListSyntax) -> Result<Vec<f64>, ListError> {
    match syntax {
        ListSyntax::Commas => {
            let parts: Vec<&str> = text.split(',').collect();
            if parts.len() != n {
                return Err(ListError::Count {
                    expected: n,
                    found: parts.len(),
                });
            }
            parts
                .iter()
                .map(|p| parse_number(p).map_err(ListError::Number))
                .collect()
        }
        ListSyntax::Free => {
            let cleaned: String = text
                .chars()
                .map(|c| match c {
                    '[' | ']' | '(' | ')' | '{' | '}' | ',' | ';' => ' ',
                    '−' => '-',
                    c => c,
                })
                .collect();
            let tokens: Vec<&str> = cleaned.split_whitespace().collect();
            if tokens.is_empty() {
                return Err(ListError::Nothing { expected: n });
            }
            let values = tokens
                .iter()
                .map(|t| parse_number(t).map_err(ListError::Number))
                .collect::<Result<Vec<f64>, _>>()?;
            if values.len() != n {
                return Err(ListError::Count {
                    expected: n,
                    found: values.len(),
                });
            }
            Ok(values)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// the pipeline

/// How typed angles are to be read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AngleUnit {
    /// Degrees (the default).
    #[default]
    Degrees,
    /// Radians.
    Radians,
}

impl AngleUnit {
    /// `v` in this unit, in radians.
    #[must_use]
    pub fn to_radians(self, v: f64) -> f64 {
        match self {
            AngleUnit::Degrees => v.to_radians(),
            AngleUnit::Radians => v,
        }
    }
}

/// One representation of a rotation, as typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RotationInput {
    /// Euler angles: `angles[i]` (in `unit`) turns about the i-th axis of `order`.
    Euler {
        /// The axes.
        order: EulerOrder,
        /// Body (intrinsic) or fixed (extrinsic) axes.
        frame: Frame,
        /// The three angles, in `unit`.
        angles: [f64; 3],
        /// Degrees or radians.
        unit: AngleUnit,
    },
    /// A quaternion of any nonzero length (it is normalized).
    Quat(Quat<f64>),
    /// An axis of any nonzero length and an angle in `unit`.
    AxisAngle {
        /// The axis (normalized here).
        axis: Vec3<f64>,
        /// The angle, in `unit`.
        angle: f64,
        /// Degrees or radians.
        unit: AngleUnit,
    },
    /// A rotation vector: the axis times the angle in radians (zero: the identity).
    RotationVector(Vec3<f64>),
    /// A 3×3 matrix (it must be a rotation).
    Matrix(Mat3<f64>),
}

/// Which Euler angles a [`Conversion`] reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EulerTarget {
    /// Extracted from the matrix for this order and frame, whatever the input — also Euler
    /// angles typed in that same order and frame, which then come back in the extracted form
    /// (middle angle in its principal range; at gimbal lock the third angle 0).
    Extract(EulerOrder, Frame),
    /// Euler angles typed in this order and frame are reported as typed; any other input is
    /// extracted for it as [`EulerTarget::Extract`] does.
    PreferTyped(EulerOrder, Frame),
}

/// Why the input is not a rotation, and (for a nearly orthonormal matrix) the nearest rotation.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvertError {
    /// What is wrong, without naming the input (the caller puts its own name in front).
    pub message: String,
    /// For a matrix with orthonormality error below 0.1 and a positive determinant: the
    /// nearest rotation (`Mat3::nearest_rotation`, the polar factor).
    pub near_rotation: Option<Mat3<f64>>,
}

impl ConvertError {
    fn new(message: impl fmt::Display) -> Self {
        Self {
            message: message.to_string(),
            near_rotation: None,
        }
    }
}

impl fmt::Display for ConvertError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ConvertError {}

/// Every representation of one rotation.
#[derive(Clone, Debug, PartialEq)]
pub struct Conversion {
    /// Unit quaternion, canonical sign ([`Quat::canonical`]: w ≥ 0).
    pub quat: Quat<f64>,
    /// A typed quaternion normalized, before the sign was made canonical.
    pub typed_quat: Option<Quat<f64>>,
    /// |q| of a typed quaternion.
    pub typed_norm: Option<f64>,
    /// The matrix of `quat`.
    pub matrix: Mat3<f64>,
    /// Unit axis of `quat` (`(1, 0, 0)` for the identity).
    pub axis: Vec3<f64>,
    /// Angle about `axis`, radians, in [0, π].
    pub angle: f64,
    /// `axis × angle`, radians.
    pub rotvec: Vec3<f64>,
    /// The Euler angles the [`EulerTarget`] asked for.
    pub euler: Euler<f64>,
    /// `euler`'s angles in degrees: exactly the typed numbers when typed degrees are reported
    /// as typed (so `30` stays `30`, not `30.000000000000004`), else `euler.angles_deg()`.
    pub euler_deg: [f64; 3],
    /// The gimbal-lock analysis of `euler`.
    pub gimbal: GimbalAnalysis,
    /// For Euler input: the typed angles (radians) and their analysis.
    pub input_euler: Option<(Euler<f64>, GimbalAnalysis)>,
}

/// Converts one representation into all the others: the quaternion of the input, normalized,
/// canonical sign; its matrix and axis–angle; the Euler angles `target` asks for, with their
/// gimbal-lock analysis.
///
/// ```
/// use rotmath::{convert, EulerOrder, EulerTarget, Frame, Quat, RotationInput};
/// let c = convert(
///     &RotationInput::Quat(Quat::new(-2.0, 0.0, 0.0, -2.0)),
///     EulerTarget::Extract(EulerOrder::ZYX, Frame::Intrinsic),
/// )
/// .unwrap();
/// let h = 0.5_f64.sqrt();
/// assert!((c.quat.w - h).abs() < 1e-15 && (c.quat.z - h).abs() < 1e-15);
/// assert!((c.euler_deg[0] - 90.0).abs() < 1e-12);
/// ```
pub fn convert(input: &RotationInput, target: EulerTarget) -> Result<Conversion, ConvertError> {
    let mut typed_quat = None;
    let mut typed_norm = None;
    let mut typed_euler = None;
    let q = match *input {
        RotationInput::Euler {
            order,
            frame,
            angles,
            unit,
        } => {
            let rad = angles.map(|a| unit.to_radians(a));
            if rad.iter().any(|a| !a.is_finite()) {
                return Err(ConvertError::new("angle out of range"));
            }
            let e = Euler::new(order, frame, rad);
            typed_euler = Some((e, angles, unit));
            e.to_quat()
        }
        RotationInput::Quat(q) => {
            let unit = q.normalize().map_err(ConvertError::new)?;
            typed_norm = Some(q.norm());
            typed_quat = Some(unit);
            unit
        }
        RotationInput::AxisAngle { axis, angle, unit } => {
            let angle = unit.to_radians(angle);
            if !angle.is_finite() {
                return Err(ConvertError::new("angle out of range"));
            }
            Quat::from_axis_angle(axis, angle).map_err(ConvertError::new)?
        }
        RotationInput::RotationVector(v) => {
            let angle = v.length();
            if !angle.is_finite() {
                return Err(ConvertError::new("too large"));
            }
            if angle == 0.0 {
                Quat::IDENTITY
            } else {
                Quat::from_axis_angle(v, angle).map_err(ConvertError::new)?
            }
        }
        RotationInput::Matrix(m) => Quat::from_mat3(&m).map_err(|e| ConvertError {
            message: e.to_string(),
            near_rotation: if m.orthonormality_error() < 0.1 && m.determinant() > 0.0 {
                m.nearest_rotation().ok()
            } else {
                None
            },
        })?,
    };
    let quat = q.normalize().map_err(ConvertError::new)?.canonical();
    let matrix = quat.to_mat3();
    let (axis, angle) = quat.to_axis_angle();
    let (order, frame, keep_typed) = match target {
        EulerTarget::Extract(o, f) => (o, f, false),
        EulerTarget::PreferTyped(o, f) => (o, f, true),
    };
    let (euler, euler_deg) = match typed_euler {
        Some((e, typed, unit)) if keep_typed && e.order == order && e.frame == frame => {
            let deg = match unit {
                AngleUnit::Degrees => typed,
                AngleUnit::Radians => e.angles_deg(),
            };
            (e, deg)
        }
        _ => {
            let e = Euler::from_mat3(&matrix, order, frame);
            (e, e.angles_deg())
        }
    };
    Ok(Conversion {
        quat,
        typed_quat,
        typed_norm,
        matrix,
        axis,
        angle,
        rotvec: axis * angle,
        euler,
        euler_deg,
        gimbal: analyze_gimbal(&euler),
        input_euler: typed_euler.map(|(e, _, _)| (e, analyze_gimbal(&e))),
    })
}
