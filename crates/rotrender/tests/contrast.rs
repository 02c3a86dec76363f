//! The 3D figures' marks keep WCAG's 3:1 for graphical objects (1.4.11) on both themes' scene
//! backgrounds, each on its worst-lit face: fully lit on the light scene, turned from the
//! light (drawn `DARKEST_SHADE` as bright, shaders/scene.wgsl) on the dark one. The palette as
//! written keeps it on the light scene; any colour a lesson passes, through
//! `Scene::instance`, keeps it on both.

use glam::{Mat4, Quat, Vec3};
use rotrender::colors::{self, contrast, DARKEST_SHADE};
use rotrender::{MeshKind, Scene};

const THEMES: [(&str, bool); 2] = [("light", false), ("dark", true)];

/// A colour as its worst-lit face is drawn on the scene of that theme.
fn worst_face(c: [f32; 4], dark: bool) -> [f32; 4] {
    let shade = if dark { DARKEST_SHADE } else { 1.0 };
    c.map(|v| v * shade)
}

#[test]
fn the_darkest_shade_is_the_shaders() {
    // shade = min(A + B × max(n·l, 0), 1): a face turned away (n·l ≤ 0) is drawn A as bright.
    let shader = include_str!("../../../shaders/scene.wgsl");
    let formula = shader
        .lines()
        .find(|l| l.contains("let shade = min("))
        .expect("scene.wgsl computes the shade");
    let a: f32 = formula
        .split("min(")
        .nth(1)
        .and_then(|rest| rest.split('+').next())
        .and_then(|a| a.trim().parse().ok())
        .unwrap_or_else(|| panic!("no constant term in {formula:?}"));
    assert_eq!(a, DARKEST_SHADE, "{formula}");
}

#[test]
fn the_contrast_ratio_is_wcags() {
    // WCAG's own examples: #767676 on white is 4.54:1, #777777 4.48:1, pure red 4.0:1.
    let grey = |v: f32| [v / 255.0, v / 255.0, v / 255.0, 1.0];
    assert!((contrast(grey(118.0), [1.0; 4]) - 4.54).abs() < 0.005);
    assert!((contrast(grey(119.0), [1.0; 4]) - 4.48).abs() < 0.005);
    assert!((contrast([1.0, 0.0, 0.0, 1.0], [1.0; 4]) - 4.0).abs() < 0.005);
    assert!((contrast([0.0, 0.0, 0.0, 1.0], [1.0; 4]) - 21.0).abs() < 1e-4);
}

#[test]
fn every_palette_colour_keeps_three_to_one_on_both_scenes() {
    let palette = [
        ("X", colors::X),
        ("Y", colors::Y),
        ("Z", colors::Z),
        ("X_FAINT", colors::X_FAINT),
        ("Y_FAINT", colors::Y_FAINT),
        ("Z_FAINT", colors::Z_FAINT),
        ("VECTOR", colors::VECTOR),
        ("VECTOR_RESULT", colors::VECTOR_RESULT),
    ];
    let model = Mat4::IDENTITY;
    let mut faint = Vec::new();
    for (theme, dark) in THEMES {
        for (name, c) in palette {
            let mut scene = Scene::themed(dark);
            scene.instance(MeshKind::Cylinder, model, c);
            let drawn = scene.instances[0].color;
            if !dark {
                assert_eq!(drawn, c, "{name} is drawn as written on the light scene");
            }
            let ratio = contrast(worst_face(drawn, dark), scene.background);
            if ratio < 3.0 {
                faint.push(format!("{name} on the {theme} scene: {ratio:.2}:1"));
            }
        }
    }
    assert!(faint.is_empty(), "below 3:1: {faint:?}");
}

/// Hues all round the circle, pale to deep: what a lesson might pass.
fn colour_sweep() -> Vec<[f32; 4]> {
    let mut out = Vec::new();
    for h in 0..24 {
        for &(s, v) in &[(1.0, 1.0), (0.4, 1.0), (1.0, 0.5), (0.2, 0.3), (0.0, 0.6)] {
            let h = h as f32 / 4.0; // sextant, 0 to 6
            let c = v * s;
            let x = c * (1.0 - ((h % 2.0) - 1.0).abs());
            let (r, g, b) = match h as u32 {
                0 => (c, x, 0.0),
                1 => (x, c, 0.0),
                2 => (0.0, c, x),
                3 => (0.0, x, c),
                4 => (x, 0.0, c),
                _ => (c, 0.0, x),
            };
            let m = v - c;
            out.push([r + m, g + m, b + m, 1.0]);
        }
    }
    out
}

#[test]
fn every_opaque_mark_a_scene_draws_keeps_three_to_one() {
    let model = Mat4::from_scale_rotation_translation(Vec3::splat(0.1), Quat::IDENTITY, Vec3::X);
    let mut faint = Vec::new();
    for (theme, dark) in THEMES {
        for colour in colour_sweep() {
            let mut scene = Scene::themed(dark);
            for mesh in [
                MeshKind::Cylinder,
                MeshKind::Cone,
                MeshKind::Sphere,
                MeshKind::Torus,
            ] {
                scene.instance(mesh, model, colour);
            }
            scene.arrow(Vec3::ZERO, Vec3::Y, 0.02, colour);
            for drawn in &scene.instances {
                let ratio = contrast(worst_face(drawn.color, dark), scene.background);
                if ratio < 3.0 {
                    faint.push(format!(
                        "{colour:?} on the {theme} scene drawn {:?}: {ratio:.2}:1",
                        drawn.color
                    ));
                }
            }
        }
    }
    assert!(
        faint.is_empty(),
        "{} marks below 3:1, e.g. {:?}",
        faint.len(),
        faint.first()
    );
}

#[test]
fn a_mark_keeps_its_hue_and_a_colour_that_has_contrast_is_unchanged() {
    let white = [1.0; 4];
    let orange = [0.95, 0.55, 0.10, 1.0];
    let darker = colors::visible_on(orange, white);
    // Mixed toward black: every channel scaled by the same factor, so the hue stays.
    let k = darker[0] / orange[0];
    assert!(k < 1.0, "{darker:?}");
    for i in 0..3 {
        assert!((darker[i] - orange[i] * k).abs() < 1e-5, "{darker:?}");
    }
    assert!(contrast(darker, white) >= 3.0);
    // Toward white on the dark scene: the distance to white scales instead.
    let dark = Scene::themed(true).background;
    let navy = [0.05, 0.05, 0.4, 1.0];
    let lighter = colors::visible_on(navy, dark);
    let k = (1.0 - lighter[2]) / (1.0 - navy[2]);
    for i in 0..3 {
        assert!(
            (1.0 - lighter[i] - (1.0 - navy[i]) * k).abs() < 1e-5,
            "{lighter:?}"
        );
    }
    assert!(contrast(lighter.map(|v| v * DARKEST_SHADE), dark) >= 3.0);
    // The pure blue of z is lit enough at full light, not on its dark side: a tint of it.
    let z = colors::visible_on(colors::Z, dark);
    assert!(z[0] > colors::Z[0] && z[2] >= colors::Z[2], "{z:?}");
    assert_eq!(colors::visible_on(colors::X, white), colors::X);
}

#[test]
fn fills_and_the_aircraft_are_drawn_as_given() {
    let mut scene = Scene::themed(false);
    let pale = [0.9, 0.9, 0.95, 1.0];
    scene.aircraft(Quat::IDENTITY, 1.0);
    scene.plane(Vec3::X, Vec3::Y, 1.0, pale);
    scene.sphere(Vec3::ZERO, 1.0, [0.9, 0.9, 0.95, 0.2]);
    let colours: Vec<[f32; 4]> = scene.instances.iter().map(|i| i.color).collect();
    assert_eq!(colours, [[1.0; 4], pale, [0.9, 0.9, 0.95, 0.2]]);
}
