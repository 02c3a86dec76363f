//! The 3D basis lesson (§2.2): its fields refuse bad input and keep their state.

use crate::common::*;

#[test]
fn bad_state_is_rejected_and_the_lesson_keeps_its_state() {
    let mut h = app("basis-3d", DESKTOP, false);
    let before = state(&h);
    let err = set_state(&mut h, serde_json::json!({"theta_deg": "ninety"}));
    assert!(err.is_err());
    assert_eq!(state(&h), before);
}

#[test]
fn typed_nan_is_refused_and_the_last_good_value_stays() {
    let mut h = app("basis-3d", DESKTOP, false);
    let point = |h: &H| state(h)["point"][0].as_f64().unwrap();
    let theta = |h: &H| state(h)["theta_deg"].as_f64().unwrap();
    let (x0, t0) = (point(&h), theta(&h));
    // The real typing path into the point's x field.
    type_number(&mut h, "x", "nan");
    assert_eq!(point(&h), x0, "x kept after typing nan");
    // And through accessibility, on the angle field.
    set_number(&mut h, "θ", f64::INFINITY);
    assert_eq!(theta(&h), t0, "θ kept after ∞");
    set_number(&mut h, "θ", 12.5);
    assert_eq!(theta(&h), 12.5, "a good value is taken");
}
