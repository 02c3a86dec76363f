//! The slerp lesson (§3.7): values, speed, the long way, the essay's formula.

use crate::common::*;
use egui_kittest::kittest::Queryable;
use rotlab::lessons::slerp;
use rotmath::{Arc, Quat};
use serde_json::{json, Value};

// ---------------------------------------------------------------------------------------------
// slerp

/// The lesson's two ends, built with glam (yaw about z, then pitch about the new x, then roll
/// about the newest y: intrinsic ZXY), with w ≥ 0.
fn slerp_quats(s: &Value) -> (Quat<f64>, Quat<f64>) {
    let end = |key: &str| {
        let [yaw, pitch, roll]: [f64; 3] = f64s(&s[key]).try_into().unwrap();
        let q = glam::DQuat::from_euler(
            glam::EulerRot::ZXY,
            yaw.to_radians(),
            pitch.to_radians(),
            roll.to_radians(),
        );
        let q = if q.w < 0.0 { -q } else { q };
        Quat::new(q.w, q.x, q.y, q.z)
    };
    (end("from"), end("to"))
}

fn glam(q: Quat<f64>) -> glam::DQuat {
    glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w)
}

#[test]
fn slerp_values_are_rotmaths_and_slerp_speed_is_constant() {
    let h = app("slerp", DESKTOP, false);
    let s = state(&h);
    assert_eq!(s["t"], json!(0.5));
    let (a, b) = slerp_quats(&s);
    // glam's own slerp, normalized lerp and raw lerp at t = ½ (the ends are on the same side).
    let (ga, gb) = (glam(a), glam(b));
    assert!(ga.dot(gb) > 0.0);
    let lerp = (ga + gb) * 0.5;
    assert_shows(&h, &quat_text(wxyz(ga.slerp(gb, 0.5))));
    assert_shows(&h, &quat_text(wxyz(lerp.normalize())));
    assert_shows(&h, &quat_text(wxyz(lerp)));
    assert_shows(&h, &format!("|q| = {}", trimmed(lerp.length(), 4)));
    let st: slerp::Slerp = serde_json::from_value(s).unwrap();
    let speed = slerp::angular_speed(&st, slerp::Interpolation::Slerp, 200);
    let (lo, hi) = speed
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p[1]), h.max(p[1])));
    assert!(hi - lo < 1e-6, "slerp's speed is constant");
    // Constant, and equal to the whole turn from A to B per unit t (the angle glam measures).
    let total = glam(a).angle_between(glam(b)).to_degrees();
    assert!((lo - total).abs() < 1e-6, "{lo} vs {total}");
    let lerp_speed = slerp::angular_speed(&st, slerp::Interpolation::Lerp, 200);
    let (llo, lhi) = lerp_speed
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p[1]), h.max(p[1])));
    assert!(lhi - llo > 10.0, "lerp's speed varies");
    assert_shows(&h, "non-smooth and unexpected jumps");
}

#[test]
fn slerp_far_apart_preset_shows_the_long_way() {
    let mut h = app("slerp", DESKTOP, false);
    click(&mut h, "Across ±180° yaw");
    let s = state(&h);
    assert_eq!(f64s(&s["from"]), vec![170.0, 0.0, 0.0]);
    let (a, b) = slerp_quats(&s);
    assert!(a.dot(b) < 0.0);
    let essay_turn = 2.0 * a.dot(b).acos().to_degrees();
    assert!((essay_turn - 340.0).abs() < 1e-9);
    assert_shows(&h, "q_a·q_b < 0");
    assert_shows(&h, "by 2θ = 340°, the long way");
    // glam: the rotations themselves are 20° apart (yaw 170° and −170°)
    assert!((glam(a).angle_between(glam(b)).to_degrees() - 20.0).abs() < 1e-9);
    assert_shows(&h, "only 20° apart");
    // the essay's formula at t = ½ is rotmath's slerp along the long arc
    let essay = rotmath::essay::slerp(a, b, 0.5);
    assert!(essay.is_same_rotation(rotmath::slerp(a, b, 0.5, Arc::Long), 1e-9));
    // The long way round from yaw 170° to yaw −170° passes yaw 0°: its midpoint is the identity,
    // (a + b)·sin 85°/sin 170° = (2 cos 85° sin 85°/sin 170°, 0, 0, 0) = (1, 0, 0, 0).
    assert!((glam(essay) - glam::DQuat::IDENTITY).length() < 1e-9);
    assert_shows(&h, "1 + 0i + 0j + 0k");
    click(&mut h, "the long arc");
    assert_eq!(state(&h)["arc"], json!("Long"));
    let long = rotmath::slerp(a, b, 0.5, Arc::Long);
    assert!((glam(long) - glam::DQuat::IDENTITY).length() < 1e-9);
}

#[test]
fn slerp_equal_ends_make_the_essays_formula_nan() {
    let mut h = app("slerp", DESKTOP, false);
    click(&mut h, "Equal ends");
    let (a, b) = slerp_quats(&state(&h));
    assert_eq!(a, b);
    assert!(rotmath::essay::slerp(a, b, 0.5).w.is_nan());
    assert_eq!(rotmath::slerp(a, b, 0.5, Arc::Shortest), a);
    assert_shows(&h, "NaN: the two quaternions are equal");
    assert_shows(&h, "NaN + NaNi + NaNj + NaNk");
}

/// Equal ends over a grid of orientations: q_a·q_b rounds to 1, or a hair above it, where acos
/// has no value. The table's θ is 0 and sin θ 0, never NaN (it once printed "θ = NaN°").
#[test]
fn equal_ends_never_show_theta_as_nan() {
    let mut above_one = 0;
    for yaw in [0.0, 37.0, 120.0, -150.0] {
        for pitch in [0.0, 10.0, -45.0, 80.0] {
            for roll in [0.0, 33.3, 170.0] {
                let ends = format!("{yaw},{pitch},{roll}");
                let h = app(&format!("#slerp?v=1&from={ends}&to={ends}"), DESKTOP, false);
                let (a, b) = slerp_quats(&state(&h));
                above_one += usize::from(a.dot(b) > 1.0);
                assert!(has_label(&h, "0°"), "{ends}: θ is 0°");
                assert!(
                    h.query_by_label_contains("NaN°").is_none(),
                    "{ends}: θ shown as NaN (q_a·q_b = {})",
                    a.dot(b)
                );
            }
        }
    }
    assert!(above_one > 0, "no triple on the grid rounds q·q above 1");
}

#[test]
fn slerp_play_advances_t_and_stops_at_one() {
    let mut h = app("slerp", DESKTOP, false);
    set_number(&mut h, "t", 0.0);
    assert_eq!(state(&h)["t"], json!(0.0));
    h.get_by_label("▶ Play").click_accesskit();
    h.step();
    h.step();
    h.step();
    let t1 = state(&h)["t"].as_f64().unwrap();
    assert!(t1 > 0.0 && t1 < 1.0, "t = {t1}");
    let mut steps = 0;
    while state(&h)["t"].as_f64().unwrap() < 1.0 {
        h.step();
        steps += 1;
        assert!(steps < 2000, "never reached t = 1");
    }
    h.run(); // paused at the end: no more repaints
    assert!(has_label(&h, "▶ Play"));
    // typed NaN is refused
    set_number(&mut h, "A yaw", f64::NAN);
    assert_eq!(f64s(&state(&h)["from"])[0], 0.0);
    assert_shows(&h, "not a finite number");
    assert!(set_state(&mut h, json!({"t": 2.0})).is_err());
}

/// The text under the values follows the arc setting and the sign of q_a·q_b, and says when
/// the raw lerp happens to be a unit quaternion.
#[test]
fn slerp_path_text_follows_the_arc_setting() {
    let mut h = app("slerp", DESKTOP, false);
    let (a, b) = slerp_quats(&state(&h));
    let (ga, gb) = (glam(a), glam(b));
    assert!(ga.dot(gb) > 0.0);
    assert_shows(&h, "slerp, nlerp and lerp follow the same great circle");
    // The whole turn is the rotation angle, 2θ with cos θ = q_a·q_b (glam measures it).
    let turn = ga.angle_between(gb).to_degrees();
    assert!((turn - 2.0 * ga.dot(gb).acos().to_degrees()).abs() < 1e-9);
    assert_shows(&h, &format!("(2θ = {}° in all", trimmed(turn, 3)));
    assert_shows(&h, "Without that sign check");
    // At t = ½ the raw lerp is shorter than 1; at t = 0 it is q_a itself.
    assert_shows(&h, "The raw lerp has |q| = ");
    set_number(&mut h, "t", 0.0);
    assert_shows(&h, "At this t the raw lerp is a unit quaternion");
    assert!(!shows(&h, "The raw lerp has |q| = "));
    click(&mut h, "the long arc");
    assert_eq!(state(&h)["arc"], json!("Long"));
    assert_shows(
        &h,
        "slerp is set to the long arc, so it goes the other way round",
    );
    assert!(!shows(
        &h,
        "slerp, nlerp and lerp follow the same great circle"
    ));
    // q_a·q_b < 0 with the long arc: the raw lerp and slerp both go the long way.
    click(&mut h, "Across ±180° yaw");
    let (a, b) = slerp_quats(&state(&h));
    assert!(a.dot(b) < 0.0);
    assert_shows(
        &h,
        "goes the long way, as slerp (set to the long arc) and the essay's formula do.",
    );
    click(&mut h, "the shortest arc");
    assert_shows(&h, "nlerp (like slerp) first flips q_b");
}
