//! The 3D basis lesson (§2.2): its fields refuse bad input and keep their state.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;

#[test]
fn bad_state_is_rejected_and_the_lesson_keeps_its_state() {
    let mut h = app("basis-3d", DESKTOP, false);
    let before = h.state().current_lesson().state();
    let err = h
        .state_mut()
        .current_lesson_mut()
        .set_state(serde_json::json!({"theta_deg": "ninety"}));
    assert!(err.is_err());
    assert_eq!(h.state().current_lesson().state(), before);
}

#[test]
fn typed_nan_is_refused_and_the_last_good_value_stays() {
    let mut h = app("basis-3d", DESKTOP, false);
    let point = |h: &egui_kittest::Harness<'_, rotlab::RotlabApp>| {
        h.state().current_lesson().state()["point"][0]
            .as_f64()
            .unwrap()
    };
    let theta = |h: &egui_kittest::Harness<'_, rotlab::RotlabApp>| {
        h.state().current_lesson().state()["theta_deg"]
            .as_f64()
            .unwrap()
    };
    let (x0, t0) = (point(&h), theta(&h));
    // The real typing path into the point's x field.
    let field = || egui::accesskit::Role::SpinButton;
    h.get_by_role_and_label(field(), "x").click();
    h.run();
    h.get_by_role_and_label(field(), "x").type_text("nan");
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    assert_eq!(point(&h), x0, "x kept after typing nan");
    // And through accessibility, on the angle field.
    h.get_by_role_and_label(field(), "θ")
        .set_value_accesskit(f64::INFINITY);
    h.run();
    assert_eq!(theta(&h), t0, "θ kept after ∞");
    h.get_by_role_and_label(field(), "θ")
        .set_value_accesskit(12.5);
    h.run();
    assert_eq!(theta(&h), 12.5, "a good value is taken");
}
