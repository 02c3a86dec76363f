//! The converter's serialized state (what is typed, and how its figure is viewed) and how it
//! becomes a [`Conversion`]: rotmath's strict number parser for the text fields, rotmath's
//! conversion pipeline for the rest.

use rotmath::{
    AngleUnit, Conversion, ConvertError, EulerOrder, EulerTarget, Frame, ListSyntax, Mat3, Quat,
    RotationInput, Vec3,
};
use rotrender::OrbitCamera;
use serde::{Deserialize, Serialize};

/// Which representation is typed in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum InputKind {
    #[default]
    Euler,
    Quaternion,
    AxisAngle,
    RotationVector,
    Matrix,
}

impl InputKind {
    pub const ALL: [InputKind; 5] = [
        InputKind::Euler,
        InputKind::Quaternion,
        InputKind::AxisAngle,
        InputKind::RotationVector,
        InputKind::Matrix,
    ];

    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            InputKind::Euler => "Euler angles",
            InputKind::Quaternion => "Quaternion",
            InputKind::AxisAngle => "Axis–angle",
            InputKind::RotationVector => "Rotation vector",
            InputKind::Matrix => "Matrix",
        }
    }
}

/// Where the real part of a typed quaternion is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum QuatOrder {
    /// `w, x, y, z` (rotmath, Eigen's constructor, the essay).
    #[default]
    WFirst,
    /// `x, y, z, w` (glam's and three.js's storage, scipy, Unity).
    WLast,
}

/// The converter's serialized state: everything typed into it, and how its figure is viewed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ConverterInput {
    pub kind: InputKind,
    pub euler_text: String,
    pub euler_order: EulerOrder,
    pub euler_frame: Frame,
    pub euler_unit: AngleUnit,
    pub quat_text: String,
    pub quat_order: QuatOrder,
    pub axis_text: String,
    pub angle_text: String,
    pub angle_unit: AngleUnit,
    pub rotvec_text: String,
    pub matrix_text: String,
    /// The order and frame the Euler angles are shown in.
    pub out_order: EulerOrder,
    pub out_frame: Frame,
    pub camera: OrbitCamera,
}

impl Default for ConverterInput {
    fn default() -> Self {
        Self {
            kind: InputKind::Euler,
            euler_text: "30, 45, 60".into(),
            euler_order: EulerOrder::ZYX,
            euler_frame: Frame::Intrinsic,
            euler_unit: AngleUnit::Degrees,
            quat_text: "0.5, 0.5, 0.5, 0.5".into(),
            quat_order: QuatOrder::WFirst,
            axis_text: "1, 1, 1".into(),
            angle_text: "120".into(),
            angle_unit: AngleUnit::Degrees,
            rotvec_text: "0, 0, 1.5707963267948966".into(),
            matrix_text: "0 -1 0\n1 0 0\n0 0 1".into(),
            out_order: EulerOrder::ZYX,
            out_frame: Frame::Intrinsic,
            camera: OrbitCamera::with_distance(4.4),
        }
    }
}

impl ConverterInput {
    /// Euler angles at gimbal lock (ZYX with the middle angle 90°): the converter's warning.
    #[must_use]
    pub fn gimbal_lock() -> Self {
        Self {
            euler_text: "30, 90, 10".into(),
            ..Self::default()
        }
    }
}

/// `N` numbers typed in a text field (rotmath's strict parser, [`ListSyntax::Free`]), the error
/// naming the field.
fn numbers<const N: usize>(text: &str, what: &str) -> Result<[f64; N], ConvertError> {
    let v = rotmath::parse_list(text, N, ListSyntax::Free).map_err(|e| ConvertError {
        message: format!("{what}: {e}"),
        near_rotation: None,
    })?;
    Ok(std::array::from_fn(|i| v[i]))
}

/// Converts what is typed into every representation (also used by the tests against
/// `rotlab convert`): the text fields are read with rotmath's strict parser, then rotmath's
/// pipeline does the rest. Euler angles typed in are kept as typed when the output order and
/// frame are the input's.
pub fn convert_input(input: &ConverterInput) -> Result<Conversion, ConvertError> {
    let (rotation, what) = match input.kind {
        InputKind::Euler => {
            let angles = numbers(&input.euler_text, "Euler angles")?;
            let (order, frame, unit) = (input.euler_order, input.euler_frame, input.euler_unit);
            let e = RotationInput::Euler {
                order,
                frame,
                angles,
                unit,
            };
            (e, "Euler angles")
        }
        InputKind::Quaternion => {
            let [a, b, c, d] = numbers(&input.quat_text, "Quaternion")?;
            let q = match input.quat_order {
                QuatOrder::WFirst => Quat::new(a, b, c, d),
                QuatOrder::WLast => Quat::new(d, a, b, c),
            };
            (RotationInput::Quat(q), "Quaternion")
        }
        InputKind::AxisAngle => {
            let [x, y, z] = numbers(&input.axis_text, "Axis")?;
            let [angle] = numbers(&input.angle_text, "Angle")?;
            let (axis, unit) = (Vec3::new(x, y, z), input.angle_unit);
            (RotationInput::AxisAngle { axis, angle, unit }, "Axis–angle")
        }
        InputKind::RotationVector => {
            let [x, y, z] = numbers(&input.rotvec_text, "Rotation vector")?;
            (
                RotationInput::RotationVector(Vec3::new(x, y, z)),
                "Rotation vector",
            )
        }
        InputKind::Matrix => {
            let a: [f64; 9] = numbers(&input.matrix_text, "Matrix")?;
            let m = Mat3::from_rows([[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]]);
            (RotationInput::Matrix(m), "Matrix")
        }
    };
    let target = EulerTarget::PreferTyped(input.out_order, input.out_frame);
    rotmath::convert(&rotation, target).map_err(|e| ConvertError {
        message: format!("{what}: {}", e.message),
        ..e
    })
}
