//! The app driven as a person would: click through every lesson, use the keyboard.

mod common;

use common::{app, DESKTOP, PHONE};
use egui_kittest::kittest::Queryable;
use rotlab::RotlabApp;

#[test]
fn clicking_the_lesson_list_opens_every_lesson() {
    let mut h = app("rotation-2d", DESKTOP, false);
    let ids = RotlabApp::lesson_ids();
    for id in ids.iter().rev() {
        let title = rotlab::lessons::all()
            .into_iter()
            .find(|l| l.id() == *id)
            .unwrap()
            .title();
        h.get_by_label_contains(title).click();
        h.run();
        assert_eq!(h.state().current_lesson().id(), *id);
    }
}

#[test]
fn page_down_and_arrow_keys_change_lesson() {
    let mut h = app("rotation-2d", DESKTOP, false);
    let ids = RotlabApp::lesson_ids();
    h.key_press(egui::Key::PageDown);
    h.run();
    assert_eq!(h.state().current_lesson().id(), ids[1]);
    h.key_press(egui::Key::ArrowRight);
    h.run();
    assert_eq!(h.state().current_lesson().id(), ids[2]);
    h.key_press(egui::Key::PageUp);
    h.key_press(egui::Key::ArrowLeft);
    h.run();
    assert_eq!(h.state().current_lesson().id(), ids[0]);
    h.key_press(egui::Key::ArrowLeft);
    h.run();
    assert_eq!(
        h.state().current_lesson().id(),
        *ids.last().unwrap(),
        "wraps around"
    );
}

#[test]
fn phone_layout_has_a_menu_instead_of_a_sidebar() {
    let mut h = app("rotation-2d", PHONE, false);
    let second = rotlab::lessons::all()[1].title();
    assert!(
        h.query_by_label_contains(second).is_none(),
        "no sidebar on a phone"
    );
    h.get_by_label_contains("Lessons (").click(); // the menu button, with the current section
    h.run();
    h.get_by_label_contains(second).click();
    h.run();
    assert_eq!(h.state().current_lesson().id(), RotlabApp::lesson_ids()[1]);
}

#[test]
fn dragging_a_slider_changes_the_state_and_the_frame() {
    let mut h = app("basis-3d", DESKTOP, false);
    let before = h.render().expect("renders");
    let theta = |h: &egui_kittest::Harness<'_, RotlabApp>| {
        h.state().current_lesson().state()["theta_deg"]
            .as_f64()
            .unwrap()
    };
    let start = theta(&h);
    // Drag the θ slider's handle to the right, as a person would with a mouse or a finger.
    let slider = h
        .get_by_role_and_label(egui::accesskit::Role::Slider, "θ")
        .rect();
    h.drag_at(slider.center());
    h.run();
    h.drop_at(slider.lerp_inside(egui::vec2(0.85, 0.5)));
    h.run();
    let end = theta(&h);
    assert!(end > start + 10.0, "the angle grew: {start} → {end}");
    // The matrix shown is the one rotmath computes for the new angle.
    let expected = rotmath::Mat3::from_rotation_x(end.to_radians());
    for (r, c) in [(1, 1), (1, 2), (2, 1)] {
        let shown = rotlab::widgets::num(expected.get(r, c));
        assert!(
            h.query_all_by_label(&shown).next().is_some(),
            "the matrix shows R[{r}][{c}] = {shown}"
        );
    }
    let after = h.render().expect("renders");
    assert_ne!(
        before.as_raw(),
        after.as_raw(),
        "the frame re-rendered with the new angle"
    );
}

/// The figures really run on the GPU backend the test command asked for. scripts/test.sh sets
/// ROTLAB_EXPECT_BACKEND=Vulkan (lavapipe): without it wgpu may fall back to GL silently and
/// render other pixels than the reference images.
#[test]
fn renders_on_the_expected_backend() {
    let h = app("basis-3d", DESKTOP, false);
    let gpu = h
        .state()
        .gpu()
        .expect("a wgpu device was created for the figures");
    if let Ok(expected) = std::env::var("ROTLAB_EXPECT_BACKEND") {
        assert!(
            gpu.backend.eq_ignore_ascii_case(&expected),
            "figures render on {} ({}), expected {expected}",
            gpu.backend,
            gpu.adapter
        );
    }
}
