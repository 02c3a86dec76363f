//! The 2D rotation lesson (§2.1) driven through its controls.

use crate::common::*;
use egui_kittest::kittest::Queryable;

#[test]
fn rotation_2d_classifies_what_the_learner_builds() {
    let mut h = app("rotation-2d", DESKTOP, false);
    assert!(
        h.query_by_label("a shear (or uneven stretch)").is_some(),
        "the essay's 30°/45° axes are not a rotation: the badge names a shear or uneven stretch"
    );
    assert_shows(&h, "and det M = cos 15°, not 1.");
    // Rotating the axes (30°): v = (1, 0) read in the turned axes is R v = (cos 30°, sin 30°).
    assert_shows(
        &h,
        &format!(
            "The coordinates (1.000, 0.000) read in the turned axes give R v = ({}, {}) in the \
             original ones; read in the original axes they give v.",
            fixed3(30f64.to_radians().cos()),
            fixed3(30f64.to_radians().sin())
        ),
    );
    h.get_by_label("Make it a rotation (30°)").scroll_to_me();
    h.run();
    click_on_screen(&mut h, "Make it a rotation (30°)");
    assert!(has_label(&h, "a rotation"));
    let x = state(&h)["x_image"][0].as_f64().unwrap();
    assert!((x - 30f64.to_radians().cos()).abs() < 1e-12);
}

/// Erratum 1 shown: a tap in the figure moves the centre c, and the origin's image is glam's
/// c + R(0 − c), printed beside the figure.
#[test]
fn turning_about_a_point_moves_the_origin() {
    let mut h = app("rotation-2d", DESKTOP, false);
    let name = "Figure: the letter F turned about a centre c; drag to move c";
    h.get_by_label(name).scroll_to_me();
    h.run();
    let rect = h.get_by_label(name).rect();
    // The plot shows −2.4..2.4 on both axes: a tap at a quarter of the width from the left
    // and a quarter of the height from the top is at (−1.2, 1.2).
    let tap = rect.min + egui::vec2(rect.width() * 0.25, rect.height() * 0.25);
    h.drag_at(tap);
    h.run();
    h.drop_at(tap);
    h.run();
    let c = f64s(&state(&h)["pivot"]);
    assert!(
        (c[0] + 1.2).abs() < 0.03 && (c[1] - 1.2).abs() < 0.03,
        "the tap put c at {c:?}"
    );
    let turn = state(&h)["pivot_deg"].as_f64().unwrap().to_radians();
    let c = glam::DVec2::new(c[0], c[1]);
    let origin = c + glam::DMat2::from_angle(turn) * (glam::DVec2::ZERO - c);
    assert!(origin.length() > 0.5, "the origin moves: {origin:?}");
    assert_shows(
        &h,
        &format!(
            "The origin goes to ({}, {}); c stays at ({}, {}).",
            fixed3(origin.x),
            fixed3(origin.y),
            fixed3(c.x),
            fixed3(c.y)
        ),
    );
}
