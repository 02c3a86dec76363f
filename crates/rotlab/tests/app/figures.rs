//! Figures are controls (#27): the keyboard reaches a figure and turns, zooms and resets its
//! view in round steps, without the arrows changing lesson; what a figure shows is its
//! description, and its polite live region says it once it has settled, not while it changes.

use crate::common::{app, set_number, state, DESKTOP, H};
use egui::accesskit::{Live, Role};
use egui::{Key, Modifiers};
use egui_kittest::kittest::{By, NodeT, Queryable};
use rotlab::RotlabApp;

const BASIS_FIGURE: &str = "3D view of the rotated basis vectors";

/// The camera's yaw and pitch in degrees, and its distance, as the lesson's state has them.
fn camera(h: &H) -> (f64, f64, f64) {
    let c = &state(h)["camera"];
    let f = |k: &str| c[k].as_f64().unwrap_or_else(|| panic!("camera.{k} in {c}"));
    (
        f("yaw").to_degrees(),
        f("pitch").to_degrees(),
        f("distance"),
    )
}

/// A 2D point of the lesson's state, e.g. `x_image`.
fn point(h: &H, key: &str) -> [f64; 2] {
    let p = &state(h)[key];
    [0, 1].map(|i| {
        p[i].as_f64()
            .unwrap_or_else(|| panic!("{key} in the state: {p}"))
    })
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-3
}

/// The text of the figure's live region (the one at the figure's corner; the practice verdict
/// has its own): what a screen reader was last told.
fn announced(h: &H) -> String {
    let figure = h.get_by_role(Role::Figure).rect().min;
    let live = h
        .query_all(By::new().predicate(|n| n.role() == Role::Label && n.live() == Live::Polite))
        .filter(|n| n.rect().min == figure)
        .collect::<Vec<_>>();
    assert_eq!(live.len(), 1, "one polite live region at the figure");
    let node = live[0].accesskit_node();
    node.label().or_else(|| node.value()).unwrap_or_default()
}

#[test]
fn the_keyboard_turns_zooms_and_resets_a_focused_figure_in_round_steps() {
    let mut h = app("basis-3d", DESKTOP, false);
    // The default view: yaw −62°, pitch 24°, distance 4.2 (rotrender's OrbitCamera).
    let (yaw, pitch, distance) = camera(&h);
    assert!(close(yaw, -62.0) && close(pitch, 24.0) && close(distance, 4.2));
    h.get_by_role_and_label(Role::Figure, BASIS_FIGURE).focus();
    h.run();

    // → as a drag to the right: −62° snaps to −60°, one 15° step on is −75°, kept as 285°.
    h.key_press(Key::ArrowRight);
    h.run();
    assert_eq!(
        h.state().current_lesson().id(),
        "basis-3d",
        "→ turned the view, not the page"
    );
    let (yaw, pitch, _) = camera(&h);
    assert!(close(yaw, 285.0), "yaw {yaw}");
    assert!(
        close(pitch, 24.0),
        "a turn sideways leaves the elevation: {pitch}"
    );
    // Shift+↑: a fine step of 5°, 24° snaps to 25°, then 30°.
    h.key_press_modifiers(Modifiers::SHIFT, Key::ArrowUp);
    h.run();
    assert!(close(camera(&h).1, 30.0), "pitch {}", camera(&h).1);
    // ↓ twice: 30° − 2·15° = 0°.
    h.key_press(Key::ArrowDown);
    h.key_press(Key::ArrowDown);
    h.run();
    assert!(close(camera(&h).1, 0.0), "pitch {}", camera(&h).1);
    // + zooms in by 1.25: 4.2 / 1.25 = 3.36; − back out.
    h.key_press(Key::Plus);
    h.run();
    assert!(close(camera(&h).2, 3.36), "distance {}", camera(&h).2);
    h.key_press(Key::Minus);
    h.run();
    assert!(close(camera(&h).2, 4.2), "distance {}", camera(&h).2);
    // Home: the default view again.
    h.key_press(Key::Home);
    h.run();
    let (yaw, pitch, distance) = camera(&h);
    assert!(close(yaw, -62.0) && close(pitch, 24.0) && close(distance, 4.2));
    assert_eq!(h.state().current_lesson().id(), "basis-3d");
}

#[test]
fn a_figure_describes_what_it_shows_and_announces_it_once_settled() {
    let mut h = app("basis-3d?v=1&axis=Z&theta_deg=45", DESKTOP, false);
    // Rz(45°) by hand: its columns, cos 45° = sin 45° = 0.71 to 2 decimals.
    let rz45 = "Rz(45°): x_r points to (0.71, 0.71, 0), y_r to (−0.71, 0.71, 0), z_r to (0, 0, 1)";
    let figure = h.get_by_role_and_label(Role::Figure, BASIS_FIGURE);
    assert_eq!(figure.accesskit_node().description().as_deref(), Some(rz45));
    for _ in 0..4 {
        h.step(); // kittest's steps are 0.25 s: 1 s, past the 0.7 s a description must rest
    }
    assert_eq!(announced(&h), rz45);

    // A change: the description follows at once, the announcement only once it rests.
    set_number(&mut h, "θ", 90.0);
    let rz90 = "Rz(90°): x_r points to (0, 1, 0), y_r to (−1, 0, 0), z_r to (0, 0, 1)";
    let figure = h.get_by_role_and_label(Role::Figure, BASIS_FIGURE);
    assert_eq!(figure.accesskit_node().description().as_deref(), Some(rz90));
    assert_eq!(
        announced(&h),
        rz45,
        "nothing is said while the value may still move"
    );
    for _ in 0..4 {
        h.step();
    }
    assert_eq!(announced(&h), rz90);
}

#[test]
fn the_2d_basis_figure_gives_each_tip_with_its_direction() {
    let h = app(
        "rotation-2d?v=1&x_image=0.7071,0.7071&y_image=0,0",
        DESKTOP,
        false,
    );
    let figure = h.get_by_role_and_label(
        Role::Figure,
        "Figure 3: drag the tips of the transformed basis vectors",
    );
    assert_eq!(
        figure.accesskit_node().description().as_deref(),
        Some("x-axis tip at (0.71, 0.71): 45°; y-axis tip at (0, 0), the origin: no direction")
    );
}

#[test]
fn the_gimbal_figure_says_when_it_is_locked() {
    let h = app("gimbal-lock?v=1&angles_deg=30,90,20", DESKTOP, false);
    let figure = h.get_by_role_and_label(
        Role::Figure,
        "3D view of a three-ring gimbal holding the aircraft",
    );
    // Intrinsic ZYX with the middle angle at 90°: the first and third rings line up.
    assert_eq!(
        figure.accesskit_node().description().as_deref(),
        Some(
            "Gimbal locked. Order ZYX intrinsic, angles 30°, 90°, 20°: the rings of angles 1 \
             and 3 turn about the same axis, so only 2 of 3 degrees of freedom are left"
        )
    );
}

#[test]
fn the_2d_basis_tips_are_controls_the_arrow_keys_move_in_round_steps() {
    let mut h = app("rotation-2d?v=1&x_image=0.87,0.5", DESKTOP, false);
    let tip = h.get_by_role_and_label(Role::Application, "x-axis tip");
    assert_eq!(
        tip.accesskit_node().description().as_deref(),
        Some("at (0.87, 0.5): 29.9°"),
        "atan2(0.5, 0.87) = 29.89°"
    );
    tip.focus();
    h.run();
    // ← from 0.87: snapped to 0.9 (steps of 0.1), one step left, 0.8; ↑ twice: 0.5 to 0.7.
    h.key_press(Key::ArrowLeft);
    h.key_press(Key::ArrowUp);
    h.key_press(Key::ArrowUp);
    h.run();
    let x = point(&h, "x_image");
    assert!(close(x[0], 0.8) && close(x[1], 0.7), "x_image {x:?}");
    // Shift: a step of 0.01.
    h.key_press_modifiers(Modifiers::SHIFT, Key::ArrowRight);
    h.run();
    let x = point(&h, "x_image");
    assert!(close(x[0], 0.81), "x_image {x:?}");
    assert_eq!(
        h.state().current_lesson().id(),
        "rotation-2d",
        "the arrows kept the lesson"
    );
    let tip = h.get_by_role_and_label(Role::Application, "x-axis tip");
    assert_eq!(
        tip.accesskit_node().description().as_deref(),
        Some("at (0.81, 0.7): 40.8°"),
        "atan2(0.7, 0.81) = 40.83°"
    );
}

#[test]
fn the_centre_c_moves_from_the_keyboard() {
    // Centre c starts at (1, 0.5); → twice and ↓ once: (1.2, 0.4).
    let mut h = app("rotation-2d", DESKTOP, false);
    h.get_by_role_and_label(Role::Application, "centre c")
        .focus();
    h.run();
    h.key_press(Key::ArrowRight);
    h.key_press(Key::ArrowRight);
    h.key_press(Key::ArrowDown);
    h.run();
    let c = point(&h, "pivot");
    assert!(close(c[0], 1.2) && close(c[1], 0.4), "pivot {c:?}");
}

#[test]
fn each_comparison_figure_of_the_euler_lesson_says_where_the_nose_points() {
    // Yaw alone, 90° about z: in every order that is Rz(90°), which sends y (the nose) to
    // (−1, 0, 0) and x (the right wing) to (0, 1, 0).
    let h = app(
        "euler-angles?v=1&attitude.yaw_deg=90&attitude.pitch_deg=0&attitude.roll_deg=0",
        DESKTOP,
        false,
    );
    let compared: Vec<String> = h
        .query_all(By::new().predicate(|n| n.role() == Role::Figure))
        .filter(|n| {
            n.accesskit_node()
                .label()
                .is_some_and(|l| l.starts_with("3D view of the aircraft in order "))
        })
        .map(|n| n.accesskit_node().description().unwrap_or_default())
        .collect();
    assert_eq!(compared.len(), 2, "two orders compared: {compared:?}");
    for d in &compared {
        assert!(
            d.ends_with(": the nose points to (−1, 0, 0), the right wing to (0, 1, 0)"),
            "{d}"
        );
    }
}

#[test]
fn the_other_2d_figures_of_section_2_1_describe_themselves() {
    // Worked by hand: axes turned 90° send x to (0, 1) and y to (−1, 0), and R v for v = (1, 0)
    // is (0, 1). A half turn about c = (1, 0) sends the origin to 2c = (2, 0). With T₁ the
    // quarter turn [[0, −1], [1, 0]] and T₂ the shear [[1, 1], [0, 1]]: T₂T₁ = [[1, −1], [1, 0]]
    // and T₁T₂ = [[0, −1], [1, 1]], whose columns are where x and y go.
    let h = app(
        "rotation-2d?v=1&frame_deg=90&coords=1,0&pivot_deg=180&pivot=1,0",
        DESKTOP,
        false,
    );
    let said = |name: &str| {
        h.get_by_role_and_label(Role::Figure, name)
            .accesskit_node()
            .description()
            .unwrap_or_default()
    };
    assert_eq!(
        said("Figure 2: the axes rotated, and a vector in both frames"),
        "v = (1, 0) in the fixed axes; R v = (0, 1); the axes turned by 90°: x' points to \
         (0, 1), y' to (−1, 0)"
    );
    assert_eq!(
        said("Figure: the letter F turned about a centre c; drag to move c"),
        "The letter F turned by 180° about c = (1, 0); the origin moves to (2, 0)"
    );
    assert_eq!(
        said("T₂T₁: T₁ first"),
        "The letter F, and F mapped by T₂T₁: T₁ first: x goes to (1, 1), y to (−1, 0)"
    );
    assert_eq!(
        said("T₁T₂: T₂ first"),
        "The letter F, and F mapped by T₁T₂: T₂ first: x goes to (0, 1), y to (−1, 1)"
    );
}

#[test]
fn the_axis_handle_of_section_3_4_turns_the_axis_from_the_keyboard() {
    // The axis starts at (1, 1, 1): azimuth 45°, elevation asin(1/√3) = 35.26°. → twice gives
    // azimuth 45° + 2 × 15° = 75°; ↑ once moves the elevation onto the next multiple of 15°
    // above 30°, 45°. By hand: (cos 45° cos 75°, cos 45° sin 75°, sin 45°)
    // = (0.183, 0.683, 0.707).
    let mut h = app("rotating-vectors", DESKTOP, false);
    let handle = h.get_by_role_and_label(Role::Application, "axis handle");
    assert_eq!(
        handle.accesskit_node().description().as_deref(),
        Some("points to (1, 1, 1): azimuth 45°, elevation 35°")
    );
    handle.focus();
    h.run();
    h.key_press(Key::ArrowRight);
    h.key_press(Key::ArrowRight);
    h.key_press(Key::ArrowUp);
    h.run();
    let axis = crate::common::f64s(&crate::common::state(&h)["axis"]);
    assert_eq!(axis, [0.183, 0.683, 0.707], "axis");
    // Shift+↓ is 5° down: 40°.
    h.key_press_modifiers(egui::Modifiers::SHIFT, Key::ArrowDown);
    h.run();
    let axis = crate::common::f64s(&crate::common::state(&h)["axis"]);
    let el = axis[2].asin().to_degrees();
    assert!((el - 40.0).abs() < 0.1, "elevation {el}");
}

/// Every figure of every lesson says what it shows, in words (the description a screen reader
/// reads after its name): 3D views and 2D plots their state, charts their data.
#[test]
fn every_figure_of_every_lesson_has_a_description() {
    let mut silent = Vec::new();
    for id in RotlabApp::lesson_ids() {
        let mut h = app(id, DESKTOP, false);
        crate::common::show_whole_lesson(&mut h);
        for n in h.query_all(By::new().predicate(|n| n.role() == Role::Figure)) {
            let a = n.accesskit_node();
            if a.description().is_none_or(|d| d.trim().is_empty()) {
                silent.push(format!("{id}: {:?}", a.label().unwrap_or_default()));
            }
        }
    }
    assert!(
        silent.is_empty(),
        "figures with no description:\n{}",
        silent.join("\n")
    );
}

/// The buttons over a figure do what a drag, a pinch or the keys do, a tap each (WCAG 2.5.7,
/// 2.5.1): values worked by hand from the default view (yaw −62°, pitch 24°, distance 4.2).
#[test]
fn the_view_buttons_turn_and_zoom_without_a_drag() {
    let mut h = app("basis-3d", DESKTOP, false);
    let press = |h: &mut H, name: &str| {
        h.get_by_role_and_label(Role::Button, name).click();
        h.run();
    };
    // ← as a drag to the left: −62° snaps to −60°, one step on, −45°, kept as 315°.
    press(&mut h, "Turn the view left");
    let (yaw, pitch, distance) = camera(&h);
    assert!(close(yaw, 315.0) && close(pitch, 24.0), "{yaw} {pitch}");
    // → twice: 300°, 285°.
    press(&mut h, "Turn the view right");
    press(&mut h, "Turn the view right");
    assert!(close(camera(&h).0, 285.0), "{:?}", camera(&h));
    // ↑: 24° snaps to the nearest multiple of 15°, 30°, and goes one step on, 45°; ↓: 30°.
    press(&mut h, "Raise the eye");
    let raised = camera(&h).1;
    press(&mut h, "Lower the eye");
    assert!(
        close(raised, 45.0) && close(camera(&h).1, 30.0),
        "{raised} {:?}",
        camera(&h)
    );
    press(&mut h, "Zoom in");
    assert!(close(camera(&h).2, distance / 1.25), "{:?}", camera(&h));
    press(&mut h, "Zoom out");
    press(&mut h, "Zoom out");
    assert!(close(camera(&h).2, distance * 1.25), "{:?}", camera(&h));
    assert_eq!(h.state().current_lesson().id(), "basis-3d");
}
