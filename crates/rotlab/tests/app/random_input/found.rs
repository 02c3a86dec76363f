//! What the random input found, replayed directly.

use super::*;

/// Each bug the tests above found, as a plain case: fixed, and kept fixed.
#[test]
fn what_random_input_found_stays_fixed() {
    let mut scratch = Scratch::new();
    let opened = |fragment: &str| {
        let mut app = RotlabApp::new(None, StartOptions::default());
        app.open_fragment(fragment);
        app
    };
    // app.rs, percent_decode: a character of more than one byte after '%' panicked.
    assert!(opened("#slerp?%€1").notice().is_some());
    // A camera distance of 1e39 became an f32 ∞, which serializes as null: refused now.
    let app = opened(r#"#basis-3d?{"camera":{"distance":1e39}}"#);
    assert!(app.notice().is_some(), "a camera at 1e39 is refused");
    round_trip(app.current_lesson(), &mut scratch).unwrap();
    for fragment in [
        // quaternions.rs: the debug assertion q₁q₂ − q₂q₁ = 2(v₁ × v₂) had a bound that
        // rounding broke for large w.
        r#"#quaternions?{"q1":[1e8,0.1,0.2,0.3],"q2":[1e8,0.3,0.2,0.1]}"#,
        // rotmath, Quat::norm of a subnormal quaternion was NaN: "NaN° from A" on the long arc
        // at equal ends, t = 5e-324.
        r#"#slerp?{"from":[0,0,0],"to":[0,0,0],"arc":"Long","t":5e-324}"#,
    ] {
        let h = app_at(fragment, BASE);
        assert_eq!(h.state().notice(), None, "{fragment}");
        check(&h, &mut scratch).unwrap_or_else(|e| panic!("{fragment}: {e}"));
    }
    // field.rs: −1.8e308 in a coordinate gave det M = −∞; the field stops at −1e12.
    let mut h = app_at("rotation-2d", BASE);
    h.query_all_by_role_and_label(Role::SpinButton, "x")
        .next()
        .expect("the image of (1, 0)'s x field")
        .set_value_accesskit(-f64::MAX);
    h.run_ok();
    assert_eq!(crate::common::state(&h)["x_image"][0], json!(-1e12));
    check(&h, &mut scratch).unwrap();
}
