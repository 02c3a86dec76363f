//! How the converter's results read: six decimals for the page, exact numbers in common
//! notations for the copy buttons.

use rotmath::{Conversion, Frame, Vec3};

/// A number for copying: shortest exact form, no `-0`.
pub(super) fn c(v: f64) -> String {
    if v == 0.0 {
        "0".to_owned()
    } else {
        format!("{v}")
    }
}

/// Six fixed decimals for reading (the app's one formatter: a real minus sign, no "−0.000000").
pub fn f6(v: f64) -> String {
    crate::widgets::fmt_fixed(v, 6)
}

/// `(x, y, z)`, each with [`f6`].
pub fn vec6(v: Vec3<f64>) -> String {
    format!("({}, {}, {})", f6(v.x), f6(v.y), f6(v.z))
}

fn join(vals: &[f64]) -> String {
    vals.iter().map(|v| c(*v)).collect::<Vec<_>>().join(", ")
}

/// The copy texts for a conversion: (button label, text).
#[must_use]
pub fn copy_texts(conv: &Conversion) -> Vec<(&'static str, String)> {
    let q = conv.quat;
    let rows = conv.matrix.to_rows();
    let row_major: Vec<f64> = rows.iter().flatten().copied().collect();
    let col_major: Vec<f64> = (0..3)
        .flat_map(|c| (0..3).map(move |r| rows[r][c]))
        .collect();
    let e = conv.euler;
    vec![
        ("Copy w, x, y, z", join(&[q.w, q.x, q.y, q.z])),
        ("Copy x, y, z, w", join(&[q.x, q.y, q.z, q.w])),
        (
            "Copy glam",
            format!("Quat::from_xyzw({})", join(&[q.x, q.y, q.z, q.w])),
        ),
        (
            "Copy three.js",
            format!("new THREE.Quaternion({})", join(&[q.x, q.y, q.z, q.w])),
        ),
        (
            "Copy scipy",
            format!("Rotation.from_quat([{}])", join(&[q.x, q.y, q.z, q.w])),
        ),
        ("Copy matrix row-major", join(&row_major)),
        ("Copy matrix column-major", join(&col_major)),
        (
            "Copy matrix as rows",
            format!(
                "[[{}], [{}], [{}]]",
                join(&rows[0]),
                join(&rows[1]),
                join(&rows[2])
            ),
        ),
        (
            "Copy glam matrix",
            format!("Mat3::from_cols_array(&[{}])", join(&col_major)),
        ),
        (
            "Copy axis–angle",
            format!(
                "axis [{}], angle {} rad",
                join(&conv.axis.to_array()),
                c(conv.angle)
            ),
        ),
        ("Copy rotation vector", join(&conv.rotvec.to_array())),
        (
            "Copy Euler angles",
            format!(
                "{} {}: {} (degrees)",
                e.order,
                frame_name(e.frame),
                join(&e.angles_deg())
            ),
        ),
    ]
}

pub(super) fn frame_name(f: Frame) -> &'static str {
    match f {
        Frame::Intrinsic => "intrinsic",
        Frame::Extrinsic => "extrinsic",
    }
}
