//! The 2D rotation lesson (§2.1) driven through its controls.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;

#[test]
fn rotation_2d_classifies_what_the_learner_builds() {
    let mut h = app("rotation-2d", DESKTOP, false);
    assert!(
        h.query_by_label("a shear (or uneven stretch)").is_some(),
        "the essay's 30°/45° axes are a shear"
    );
    h.get_by_label("Make it a rotation (30°)").scroll_to_me();
    h.run();
    click_on_screen(&mut h, "Make it a rotation (30°)");
    assert!(has_label(&h, "a rotation"));
    let x = state(&h)["x_image"][0].as_f64().unwrap();
    assert!((x - 30f64.to_radians().cos()).abs() < 1e-12);
}
