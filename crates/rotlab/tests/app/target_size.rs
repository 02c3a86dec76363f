//! Pointer targets are at least 24 × 24 points (WCAG 2.2, 2.5.8), or spaced so that a circle
//! of 24 points across, centred on a smaller target, touches no other target and no other
//! small target's circle (the criterion's spacing exception). Every lesson, at a desktop width
//! and at a phone's, where the rows are tightest.

use crate::common::{app, show_whole_lesson, H};
use egui::accesskit::{Action, Role};
use egui::{Pos2, Rect};
use egui_kittest::kittest::NodeT;
use rotlab::RotlabApp;

const MIN: f32 = 24.0;

/// Every target a pointer can press: the focusable nodes that act on a click or take a value,
/// with their names for the report. Figures are whole panes, far larger than 24 points.
fn targets(h: &H) -> Vec<(String, Rect)> {
    h.root()
        .children_recursive()
        .filter(|n| {
            let a = n.accesskit_node();
            a.data().supports_action(Action::Focus)
                && !a.is_hidden()
                && !a.is_disabled()
                && a.role() != Role::Figure
        })
        .map(|n| {
            let a = n.accesskit_node();
            let name = format!(
                "{:?} {:?}",
                a.role(),
                a.label().or_else(|| a.value()).unwrap_or_default()
            );
            (name, n.rect())
        })
        .collect()
}

fn distance_to_rect(p: Pos2, r: Rect) -> f32 {
    let dx = (r.min.x - p.x).max(p.x - r.max.x).max(0.0);
    let dy = (r.min.y - p.y).max(p.y - r.max.y).max(0.0);
    dx.hypot(dy)
}

/// The targets that are too small and too close, each with what it is too close to.
fn crowded(targets: &[(String, Rect)]) -> Vec<String> {
    let small = |r: &Rect| r.width() < MIN - 0.01 || r.height() < MIN - 0.01;
    let mut found = Vec::new();
    for (i, (name, r)) in targets.iter().enumerate() {
        if !small(r) {
            continue;
        }
        let c = r.center();
        let near = targets.iter().enumerate().find(|(j, (_, other))| {
            *j != i
                && (distance_to_rect(c, *other) < MIN / 2.0 - 0.01
                    || (small(other) && c.distance(other.center()) < MIN - 0.01))
        });
        if let Some((_, (other, o))) = near {
            found.push(format!(
                "{name} ({:.0} × {:.0} at {:.0}, {:.0}) is too close to {other} ({:.0} × {:.0})",
                r.width(),
                r.height(),
                r.min.x,
                r.min.y,
                o.width(),
                o.height()
            ));
        }
    }
    found
}

#[test]
fn every_target_is_24_points_or_spaced_as_if_it_were() {
    let mut problems = Vec::new();
    for id in RotlabApp::lesson_ids() {
        for size in [[1280.0, 800.0], [360.0, 740.0]] {
            let mut h = app(id, size, false);
            show_whole_lesson(&mut h);
            let all = targets(&h);
            assert!(all.len() > 5, "{id}: only {} targets", all.len());
            for problem in crowded(&all) {
                problems.push(format!("{id} at {} wide: {problem}", size[0]));
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} targets are smaller than 24 × 24 points and crowded:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn the_spacing_rule_is_wcags() {
    let at = |x: f32, y: f32, w: f32, h: f32| {
        (
            "t".to_owned(),
            Rect::from_min_size(Pos2::new(x, y), egui::vec2(w, h)),
        )
    };
    // Two 24-point buttons side by side touch and pass.
    assert!(crowded(&[at(0.0, 0.0, 24.0, 24.0), at(24.0, 0.0, 24.0, 24.0)]).is_empty());
    // Two 18-point boxes 24 points apart, centre to centre, pass; 21 apart fail, both.
    assert!(crowded(&[at(0.0, 0.0, 18.0, 18.0), at(0.0, 24.0, 18.0, 18.0)]).is_empty());
    assert_eq!(
        crowded(&[at(0.0, 0.0, 18.0, 18.0), at(0.0, 21.0, 18.0, 18.0)]).len(),
        2
    );
    // A small box whose centre is 11 points from a large button fails; 12 passes.
    assert_eq!(
        crowded(&[at(0.0, 0.0, 18.0, 18.0), at(20.0, 0.0, 60.0, 30.0)]).len(),
        1
    );
    assert!(crowded(&[at(0.0, 0.0, 18.0, 18.0), at(21.0, 0.0, 60.0, 30.0)]).is_empty());
}
