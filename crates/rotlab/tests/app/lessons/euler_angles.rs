//! The Euler angles lesson (§2.3): presets and proper orders, checked against glam.

use crate::common::*;
use rotmath::Mat3;

#[test]
fn euler_frame_change_shows_the_products_matrix() {
    let mut h = app("euler-angles", DESKTOP, false);
    click_on_screen(&mut h, "extrinsic (fixed axes)");
    let s = state(&h);
    assert_eq!(s["order"], serde_json::json!("ZYX"));
    let (yaw, pitch, roll) = attitude(&h);
    // Extrinsic ZYX: z first about fixed axes, so R = Rx(pitch)·Ry(roll)·Rz(yaw), by glam.
    let glam_m = glam::DMat3::from_rotation_x(pitch)
        * glam::DMat3::from_rotation_y(roll)
        * glam::DMat3::from_rotation_z(yaw);
    assert!(shows_matrix(&h, &Mat3::from(glam_m)));
}

#[test]
fn euler_lesson_takes_proper_euler_orders_too() {
    let mut h = app("euler-angles", DESKTOP, false);
    set_state(
        &mut h,
        serde_json::json!({"order": "ZXZ", "frame": "Intrinsic", "proper_deg": [30.0, 40.0, -20.0]}),
    )
    .unwrap();
    assert!(has_label_containing(&h, "R = Rz(1st) · Rx(2nd) · Rz(3rd)"));
    let glam_m = glam::DMat3::from_euler(
        glam::EulerRot::ZXZ,
        30f64.to_radians(),
        40f64.to_radians(),
        (-20f64).to_radians(),
    );
    assert!(shows_matrix(&h, &Mat3::from(glam_m)));
}

/// A matrix from its rows (glam stores columns).
fn rows(r: [[f64; 3]; 3]) -> glam::DMat3 {
    glam::DMat3::from_cols_array_2d(&r).transpose()
}

/// Yaw, pitch and roll in radians, as the lesson's state holds them (degrees).
fn attitude(h: &H) -> (f64, f64, f64) {
    let a = &state(h)["attitude"];
    let deg = |k: &str| a[k].as_f64().unwrap().to_radians();
    (deg("yaw_deg"), deg("pitch_deg"), deg("roll_deg"))
}

/// Each engine's documented formula in its own axes (docs/sources.md §1), written here with
/// glam, and the axis map P (engine coordinates = P · app coordinates, app x right wing, y nose,
/// z up) as an explicit signed permutation.
fn engine(name: &str, yaw: f64, pitch: f64, roll: f64) -> (glam::DMat3, glam::DMat3) {
    use glam::{DMat3, DQuat, EulerRot};
    match name {
        // "Z, then X, then Y", extrinsic, with .x pitch, .y yaw, .z roll; X right, Y up, Z forward.
        "Unity" => (
            DMat3::from_quat(DQuat::from_euler(EulerRot::ZXYEx, roll, pitch, yaw)),
            rows([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]),
        ),
        // FRotationTranslationMatrix, as quoted (row vectors: transpose for column vectors);
        // X forward, Y right, Z up.
        "Unreal" => {
            let (sp, cp) = pitch.sin_cos();
            let (sy, cy) = yaw.sin_cos();
            let (sr, cr) = roll.sin_cos();
            let m = rows([
                [cp * cy, cp * sy, sp],
                [sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, -sr * cp],
                [-(cr * sp * cy + sr * sy), cy * sr - cr * sp * sy, cr * cp],
            ]);
            (
                m.transpose(),
                rows([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
            )
        }
        // set_euler YXZ: ymat * xmat * zmat; X right, Y up, −Z forward.
        "Godot" => (
            DMat3::from_rotation_y(yaw)
                * DMat3::from_rotation_x(pitch)
                * DMat3::from_rotation_z(roll),
            rows([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]),
        ),
        // eul_to_mat3 'XYZ': Rz(z)·Ry(y)·Rx(x); X right, Y forward, Z up.
        "Blender" => (
            DMat3::from_rotation_z(yaw)
                * DMat3::from_rotation_y(roll)
                * DMat3::from_rotation_x(pitch),
            DMat3::IDENTITY,
        ),
        // makeRotationFromEuler 'XYZ': Rx·Ry·Rz; X left, Y up, Z forward.
        "three.js" => (
            DMat3::from_rotation_x(pitch)
                * DMat3::from_rotation_y(yaw)
                * DMat3::from_rotation_z(roll),
            rows([[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]),
        ),
        _ => unreachable!("{name}"),
    }
}

const ENGINES: [&str; 5] = ["Unity", "Unreal", "Godot", "Blender", "three.js"];

/// Clicking each preset shows the turn that engine makes for the lesson's yaw, pitch and roll,
/// in this app's axes: Pᵀ·R_engine·P.
#[test]
fn each_preset_shows_the_engines_own_turn_in_the_apps_axes() {
    for (i, name) in ENGINES.into_iter().enumerate() {
        let mut h = app("euler-angles", DESKTOP, false);
        click_on_screen(&mut h, name);
        let s = state(&h);
        assert_eq!(s["preset"], serde_json::json!(i), "{name}");
        assert_eq!(s["frame"], serde_json::json!("Intrinsic"), "{name}");
        let (yaw, pitch, roll) = attitude(&h);
        let (r, p) = engine(name, yaw, pitch, roll);
        assert!((p.determinant().abs() - 1.0).abs() < 1e-12);
        let expected = p.transpose() * r * p;
        assert!(
            shows_matrix(&h, &Mat3::from(expected)),
            "{name}: the matrix shown is not Pᵀ·R·P"
        );
        assert!(has_label_containing(&h, &format!("{name}: ")), "{name}");
    }
}

/// The lines say which engine axis is up and which forward, and the order in its own names.
#[test]
fn presets_say_up_forward_handedness_and_order() {
    let cases = [
        ("Unity", "Unity: Y up, Z forward, X right, left-handed; applies Z (roll), then X (pitch), then Y (yaw) about fixed axes"),
        ("Unreal", "Unreal: Z up, X forward, Y right, left-handed; applies X (roll), then Y (pitch), then Z (yaw) about fixed axes"),
        ("Godot", "Godot: Y up, −Z forward, X right, right-handed"),
        ("Blender", "Blender: Z up, Y forward, X right, right-handed"),
        ("three.js", "three.js: Y up, Z forward"),
    ];
    for (name, line) in cases {
        let mut h = app("euler-angles", DESKTOP, false);
        click_on_screen(&mut h, name);
        assert!(has_label_containing(&h, line), "{name}");
        if name == "Unity" {
            assert!(has_label_containing(
                &h,
                "R = Rz(−yaw) · Rx(−pitch) · Ry(−roll)"
            ));
            assert!(has_label_containing(
                &h,
                "Read on moving axes: yaw −40°, then pitch −25°"
            ));
        }
        let mirror = shows(&h, "mirror-image conjugation");
        assert_eq!(mirror, name == "Unity" || name == "Unreal", "{name}");
    }
}

/// The sense, by hand: a yaw of +90° alone. Unity and Unreal (left-handed, +yaw turns right)
/// swing the nose (app y) to the right wing (+x); Godot, Blender and three.js (right-handed)
/// to the left (−x). Columns are where the wing, nose and up go.
#[test]
fn preset_yaw_turns_the_nose_the_engines_way() {
    for name in ENGINES {
        let mut h = app("euler-angles", DESKTOP, false);
        click_on_screen(&mut h, name);
        set_number(&mut h, "Yaw (about z, up)", 90.0);
        set_number(&mut h, "Pitch (about x, wing)", 0.0);
        set_number(&mut h, "Roll (about y, nose)", 0.0);
        assert_eq!(
            state(&h)["preset"].as_u64(),
            Some(name_index(name)),
            "{name}"
        );
        let right = name == "Unity" || name == "Unreal";
        let s = if right { 1.0 } else { -1.0 };
        let m = rows([[0.0, s, 0.0], [-s, 0.0, 0.0], [0.0, 0.0, 1.0]]);
        assert!(shows_matrix(&h, &Mat3::from(m)), "{name}");
    }
}

fn name_index(name: &str) -> u64 {
    ENGINES.iter().position(|n| *n == name).unwrap() as u64
}

/// Changing the order by hand ends the preset, and its signs with it.
#[test]
fn changing_the_frame_ends_the_preset() {
    let mut h = app("euler-angles", DESKTOP, false);
    click_on_screen(&mut h, "Unity");
    click_on_screen(&mut h, "extrinsic (fixed axes)");
    assert_eq!(state(&h)["preset"], serde_json::Value::Null);
    assert!(!shows(&h, "Unity: Y up"));
}

/// Reference image of a preset in force (the lines under the presets, the signed product).
#[test]
fn unity_preset_reference_image() {
    let mut h = app("euler-angles", DESKTOP, false);
    click_on_screen(&mut h, "Unity");
    show_whole_lesson(&mut h);
    h.snapshot_options("euler-angles-preset-unity", &snapshot_options());
}
