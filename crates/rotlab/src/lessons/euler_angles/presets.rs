//! Game engines' Euler conventions, as presets of the Euler lesson.

use rotmath::{Axis, EulerOrder};

/// Which of the aircraft's three angles an engine's field holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Turn {
    Yaw,
    Pitch,
    Roll,
}

impl Turn {
    /// The app axis this turn is about (z up, x the right wing, y the nose).
    #[must_use]
    pub const fn app_axis(self) -> Axis {
        match self {
            Turn::Yaw => Axis::Z,
            Turn::Pitch => Axis::X,
            Turn::Roll => Axis::Y,
        }
    }
}

/// An engine's Euler convention, mapped onto this app's axes (see docs/sources.md §1 for every
/// fact and its citation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preset {
    pub name: &'static str,
    /// The axis map P (engine coordinates = P · app coordinates), row by row: engine axis X, Y, Z
    /// as (app axis, sign). det P = −1 for a left-handed engine.
    pub axes: [(Axis, f64); 3],
    /// The engine's own matrix in its own axes, R_E = R_A(±a)·R_B(±b)·R_C(±c), left to right:
    /// (engine axis, the angle its field holds, sign in the engine's formula).
    pub product: [(Axis, Turn, f64); 3],
    /// Which engine axis is up and which forward, and how the order reads in its own names.
    pub line: &'static str,
}

impl Preset {
    /// det P: ±1 (the sign of the permutation times the three signs).
    #[must_use]
    pub fn det(&self) -> f64 {
        let [(a, sa), (b, sb), (c, sc)] = self.axes;
        let even = matches!(
            (a, b, c),
            (Axis::X, Axis::Y, Axis::Z) | (Axis::Y, Axis::Z, Axis::X) | (Axis::Z, Axis::X, Axis::Y)
        );
        let parity = if even { 1.0 } else { -1.0 };
        parity * sa * sb * sc
    }

    /// The engine's turn written in this app's axes, Pᵀ·R_E·P, as an intrinsic order in the
    /// app's letters and the sign each app axis's angle takes: conjugating R_K(θ) by P gives
    /// R_a(s·det P·θ) where engine axis K points along s·a (a mirror reverses every turn).
    #[must_use]
    pub fn app_form(&self) -> (EulerOrder, [f64; 3]) {
        let det = self.det();
        let mut axes = [Axis::X; 3];
        let mut signs = [1.0; 3];
        for (k, (engine_axis, turn, sign)) in self.product.into_iter().enumerate() {
            let (a, s) = self.axes[engine_axis as usize];
            debug_assert_eq!(
                a,
                turn.app_axis(),
                "{}: the field must turn about its app axis",
                self.name
            );
            axes[k] = a;
            signs[a as usize] = sign * s * det;
        }
        let order = EulerOrder::new(axes).expect("three different axes");
        (order, signs)
    }
}

/// Engine presets, each with the engine's axes mapped onto the app's so that the aircraft turns
/// as that engine would turn it for the same yaw, pitch and roll typed into its fields.
pub const PRESETS: [Preset; 5] = [
    // Unity Manual [U1], Quaternion.Euler [U2]: "z ... x ... y ..., applied in that order",
    // extrinsic; axes [U5]: X right, Y up, Z forward; left-handed [U1].
    Preset {
        name: "Unity",
        axes: [(Axis::X, 1.0), (Axis::Z, 1.0), (Axis::Y, 1.0)],
        product: [(Axis::Y, Turn::Yaw, 1.0), (Axis::X, Turn::Pitch, 1.0), (Axis::Z, Turn::Roll, 1.0)],
        line: "Y up, Z forward, X right, left-handed; applies Z (roll), then X (pitch), then Y (yaw) about fixed axes: R = Ry(yaw)·Rx(pitch)·Rz(roll) in Unity's axes.",
    },
    // FRotator [E1], FRotationTranslationMatrix [E2] transposed = Rz(Yaw)·Ry(−Pitch)·Rx(−Roll);
    // axes [E4]: X forward, Y right, Z up, left-handed.
    Preset {
        name: "Unreal",
        axes: [(Axis::Y, 1.0), (Axis::X, 1.0), (Axis::Z, 1.0)],
        product: [(Axis::Z, Turn::Yaw, 1.0), (Axis::Y, Turn::Pitch, -1.0), (Axis::X, Turn::Roll, -1.0)],
        line: "Z up, X forward, Y right, left-handed; applies X (roll), then Y (pitch), then Z (yaw) about fixed axes: R = Rz(Yaw)·Ry(−Pitch)·Rx(−Roll) in Unreal's axes (FRotator: +Pitch nose up, +Roll clockwise).",
    },
    // Godot Node3D.rotation [G1], set_euler YXZ = ymat * xmat * zmat [G3]; Y up, −Z forward,
    // X right [G1]; right-handed (derived).
    Preset {
        name: "Godot",
        axes: [(Axis::X, 1.0), (Axis::Z, 1.0), (Axis::Y, -1.0)],
        product: [(Axis::Y, Turn::Yaw, 1.0), (Axis::X, Turn::Pitch, 1.0), (Axis::Z, Turn::Roll, 1.0)],
        line: "Y up, −Z forward, X right, right-handed; EULER_ORDER_YXZ applies Z (roll), then X (pitch), then Y (yaw) about fixed axes: R = Ry(y)·Rx(x)·Rz(z) in Godot's axes.",
    },
    // Blender eul_to_mat3 [B3]: R = Rz·Ry·Rx for 'XYZ Euler' [B1]; Z up, Y forward (manual,
    // import/export axis settings [B5]), X right; right-handed.
    Preset {
        name: "Blender",
        axes: [(Axis::X, 1.0), (Axis::Y, 1.0), (Axis::Z, 1.0)],
        product: [(Axis::Z, Turn::Yaw, 1.0), (Axis::Y, Turn::Roll, 1.0), (Axis::X, Turn::Pitch, 1.0)],
        line: "Z up, Y forward, X right, right-handed (the app's own axes); 'XYZ Euler' applies X (pitch), then Y (roll), then Z (yaw) about fixed axes: R = Rz·Ry·Rx.",
    },
    // three.js makeRotationFromEuler 'XYZ' [T2]: R = Rx·Ry·Rz, intrinsic [T1]; Y up [T3]; an
    // object's lookAt turns its +Z to the target [T5], so +Z forward and X the left side.
    Preset {
        name: "three.js",
        axes: [(Axis::X, -1.0), (Axis::Z, 1.0), (Axis::Y, 1.0)],
        product: [(Axis::X, Turn::Pitch, 1.0), (Axis::Y, Turn::Yaw, 1.0), (Axis::Z, Turn::Roll, 1.0)],
        line: "Y up, Z forward (an object's lookAt turns +Z to the target; a camera looks down −Z), X to the left, right-handed; 'XYZ' applies X (pitch), then Y (yaw), then Z (roll) about moving axes: R = Rx·Ry·Rz in three.js's axes.",
    },
];
