//! The app driven as a person would: click through every lesson, use the keyboard.

use crate::common::{app, labels_past_the_edges, shows_matrix, state, DESKTOP, PHONE};
use egui_kittest::kittest::Queryable;
use rotlab::RotlabApp;

/// A lesson's title, from the registry.
fn title_of(id: &str) -> &'static str {
    rotlab::lessons::all()
        .iter()
        .find(|l| l.id() == id)
        .map(|l| l.title())
        .expect("a lesson with that id")
}

#[test]
fn clicking_the_lesson_list_opens_every_lesson() {
    let mut h = app("rotation-2d", DESKTOP, false);
    let ids = RotlabApp::lesson_ids();
    for id in ids.iter().rev() {
        let title = title_of(id);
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
    let second = title_of(RotlabApp::lesson_ids()[1]);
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

/// The About box opens from the top bar, fits a 320-point phone, and closes with its Close
/// button and with Escape; it is modal, so the lesson behind it keeps its keys (Page Down).
#[test]
fn the_about_box_fits_a_phone_and_closes_with_its_button_or_escape() {
    let mut h = app("rotation-2d", [320.0, 640.0], false);
    let is_open = |h: &crate::common::H| h.query_by_label("Start over").is_some();
    assert!(!is_open(&h), "closed at start");
    h.get_by_label("About").click();
    h.run();
    assert!(is_open(&h), "the About button opens it");
    let problems = labels_past_the_edges(&h, 320.0);
    assert!(problems.is_empty(), "cut off at 320 points: {problems:?}");
    // It names the adapter the figures run on (lavapipe gives a name; a browser may not).
    let adapter = h.state().gpu().expect("a GPU").adapter.clone();
    assert!(!adapter.trim().is_empty(), "lavapipe names its adapter");
    assert!(h.query_by_label(&format!("Adapter: {adapter}")).is_some());
    h.key_press(egui::Key::PageDown);
    h.run();
    assert_eq!(
        h.state().current_lesson().id(),
        "rotation-2d",
        "the lesson behind the box keeps its keys"
    );
    h.get_by_label("Close").click();
    h.run();
    assert!(!is_open(&h), "Close closes it");
    h.get_by_label("About").click();
    h.run();
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!is_open(&h), "Escape closes it");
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
        .get_by_role_and_label(egui::accesskit::Role::Slider, "θ slider")
        .rect();
    h.drag_at(slider.center());
    h.run();
    h.drop_at(slider.lerp_inside(egui::vec2(0.85, 0.5)));
    h.run();
    let end = theta(&h);
    assert!(end > start + 10.0, "the angle grew: {start} → {end}");
    // The matrix shown is Rx(θ) for the new angle, computed here by glam.
    let expected = glam::DMat3::from_rotation_x(end.to_radians());
    assert!(
        shows_matrix(&h, &rotmath::Mat3::from(expected)),
        "the matrix shows Rx({end}°)"
    );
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
    match std::env::var("ROTLAB_EXPECT_BACKEND") {
        Ok(expected) => assert!(
            gpu.backend.eq_ignore_ascii_case(&expected),
            "figures render on {} ({}), expected {expected}",
            gpu.backend,
            gpu.adapter
        ),
        // Said out loud: a plain `cargo test` does not check the backend.
        Err(_) => eprintln!(
            "skipped: ROTLAB_EXPECT_BACKEND is not set, so the backend ({}, {}) is not checked; \
             scripts/test.sh sets it to Vulkan",
            gpu.backend, gpu.adapter
        ),
    }
}

// ---------------------------------------------------------------------------------------------
// every page, phone and dark: draws, and every control is named (kittest checks on each run)

#[test]
fn every_tool_and_quaternion_page_draws_on_a_phone_and_in_dark() {
    for id in [
        "quaternions",
        "rotating-vectors",
        "cost",
        "slerp",
        "converter",
        "errata",
    ] {
        let mut h = app(id, PHONE, true);
        h.run();
        assert_eq!(h.state().current_lesson().id(), id);
        let before = state(&h);
        h.state_mut().current_lesson_mut().reset();
        h.run();
        assert_eq!(
            state(&h),
            before,
            "{id}: reset returns to the starting figure"
        );
    }
}

/// `prefers-reduced-motion` (StartOptions::reduced_motion, which the web entry reads from the
/// browser) turns egui's animations off: a section opens and a scroll reaches the focus at
/// once. By default they keep egui's times. (On a plain context: kittest turns animations
/// off for every test.)
#[test]
fn reduced_motion_turns_egui_animations_off() {
    for reduced in [false, true] {
        let ctx = egui::Context::default();
        let mut app = rotlab::RotlabApp::new(
            None,
            rotlab::StartOptions {
                reduced_motion: reduced,
                ..Default::default()
            },
        );
        app.apply_style(&ctx);
        let style = ctx.global_style();
        let scroll = style.scroll_animation.duration;
        if reduced {
            assert_eq!(style.animation_time, 0.0);
            assert_eq!((scroll.min, scroll.max), (0.0, 0.0));
        } else {
            assert!(style.animation_time > 0.05, "{}", style.animation_time);
            assert!(scroll.max > 0.0, "{scroll:?}");
        }
    }
}
