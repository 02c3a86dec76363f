//! §3.6's experiment through the page: a trial run with the Euler sliders to the target glam
//! gives, timed and counted into the reader's table; the Arcball's keys turn by twice their
//! arc; the table is copied as CSV and cleared by Start over.

use crate::common::*;
use egui_kittest::kittest::Queryable;
use rotlab::lessons::usability::{self, target, Handle};

#[test]
fn a_trial_matched_with_the_euler_sliders_fills_the_table() {
    let mut h = app("usability", DESKTOP, false);
    assert!(has_label_containing(&h, "Trial 1: Euler sliders"));
    click(&mut h, "Start the trial");
    // The target's intrinsic Z, Y, X angles, by glam.
    let q = target(0);
    let g = glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w);
    let (yaw, pitch, roll) = g.to_euler(glam::EulerRot::ZYX);
    set_number(&mut h, "Yaw (about z)", yaw.to_degrees());
    set_number(&mut h, "Pitch (about y)", pitch.to_degrees());
    set_number(&mut h, "Roll (about x)", roll.to_degrees());
    assert!(has_label_containing(
        &h,
        "Trial 1 with Euler sliders: matched in"
    ));
    assert!(
        has_label_containing(&h, "3 adjustments"),
        "one per slider set"
    );
    assert!(has_label_containing(
        &h,
        "Next: trial 2 with axis and angle"
    ));
    let trials = &h.state().progress()["usability"].trials;
    assert_eq!(trials.len(), 1);
    assert!(trials[0].matched && trials[0].error_deg <= usability::TOLERANCE_DEG);
    assert_eq!(trials[0].handle, Handle::Euler.name());
    assert!(has_label(&h, "Euler sliders"), "the table's row");
    let csv = usability::csv(trials);
    assert!(csv.starts_with(
        "trial,handle,target,seconds,adjustments,error_deg,matched\n1,Euler sliders,0,"
    ));
    assert!(
        csv.trim_end().ends_with(",3,0.00,true") || csv.contains(",3,"),
        "{csv}"
    );
    // §4's table takes the reader's result into its last row.
    h.state_mut().open_fragment("#conclusion");
    h.run();
    assert!(has_label_containing(&h, "Euler sliders: "));
    assert!(has_label_containing(&h, "s (1 matched)"));
    h.state_mut().start_over();
    h.run();
    assert!(h
        .state()
        .progress()
        .get("usability")
        .is_none_or(|p| p.trials.is_empty()));
}

/// Each arrow press on the Arcball drags 5° of arc from the centre: the object turns 10°.
#[test]
fn the_arcball_turns_by_twice_the_arc_from_the_keyboard() {
    let mut h = app("#usability?v=1&trial=3", DESKTOP, false);
    assert!(has_label_containing(&h, "Trial 4: Arcball"));
    click(&mut h, "Start the trial");
    h.get_by_label("Arcball").focus();
    h.run();
    h.key_press(egui::Key::ArrowRight);
    h.run();
    let ball = state(&h)["ball"].clone();
    let w = ball[0].as_f64().unwrap();
    let turned = 2.0 * w.clamp(-1.0, 1.0).acos().to_degrees();
    // The view's axes come from the f32 camera: 10° to a few parts in 10⁸.
    assert!((turned - 10.0).abs() < 1e-5, "turned {turned}°");
    h.key_press(egui::Key::ArrowRight);
    h.run();
    let w = state(&h)["ball"][0].as_f64().unwrap();
    assert!((2.0 * w.acos().to_degrees() - 20.0).abs() < 1e-5);
}

#[test]
fn giving_up_records_the_trial_as_not_matched() {
    let mut h = app("#usability?v=1&trial=2", DESKTOP, false);
    click(&mut h, "Start the trial");
    click(&mut h, "Give up");
    let trials = &h.state().progress()["usability"].trials;
    assert_eq!(trials.len(), 1);
    assert!(!trials[0].matched && trials[0].handle == "quaternion sliders");
    assert_eq!(state(&h)["trial"], 3);
}

#[test]
fn a_quaternion_slider_keeps_q_unit_and_the_others_in_proportion() {
    let q = [0.5, 0.5, 0.5, 0.5];
    let out = usability::renormalize_others(q, 1, 0.8);
    let norm: f64 = out.iter().map(|x| x * x).sum();
    assert!((norm - 1.0).abs() < 1e-12);
    assert_eq!(out[1], 0.8);
    // By hand: the other three share 1 − 0.64 = 0.36 equally: 0.12 each, √0.12.
    for k in [0, 2, 3] {
        assert!((out[k] - 0.12f64.sqrt()).abs() < 1e-12);
    }
}
