//! The keyboard alone reaches every control (WCAG 2.2, 2.1.1, 2.1.2 and 2.4.3): in every lesson,
//! Tab from the top visits each focusable thing once, in the order the accessibility tree (and
//! so a screen reader, and the web page's parallel DOM) reads them, then comes back round to
//! the first: none is skipped, none traps the focus.

use crate::common::{app, show_whole_lesson, H};
use egui::accesskit::Action;
use egui::Key;
use egui_kittest::kittest::NodeT;
use egui_kittest::Node;
use rotlab::RotlabApp;

/// A node as the test reports it: role, name and where it is (two controls may share a name).
fn key(n: &Node<'_>) -> String {
    let a = n.accesskit_node();
    let r = n.rect();
    format!(
        "{:?} {:?} at ({:.0}, {:.0})",
        a.role(),
        a.label().or_else(|| a.value()).unwrap_or_default(),
        r.min.x,
        r.min.y
    )
}

/// Every node the keyboard can focus, in the tree's reading order (depth first).
fn focusable(h: &H) -> Vec<String> {
    h.root()
        .children_recursive()
        .filter(|n| {
            let a = n.accesskit_node();
            a.data().supports_action(Action::Focus) && !a.is_hidden() && !a.is_disabled()
        })
        .map(|n| key(&n))
        .collect()
}

/// The node with the keyboard focus, or "nothing".
fn focused(h: &H) -> String {
    h.root()
        .children_recursive()
        .find(|n| n.accesskit_node().is_focused())
        .map_or_else(|| "nothing".to_owned(), |n| key(&n))
}

#[test]
fn tab_visits_every_control_once_in_reading_order_and_comes_back_round() {
    let mut problems = Vec::new();
    for id in RotlabApp::lesson_ids() {
        let mut h = app(id, [1280.0, 800.0], false);
        show_whole_lesson(&mut h);
        let order = focusable(&h);
        assert!(
            order.len() > 5,
            "{id}: only {} focusable things",
            order.len()
        );
        let mut visited = Vec::new();
        for _ in 0..=order.len() {
            h.key_press(Key::Tab);
            h.run_ok();
            visited.push(focused(&h));
        }
        if let Some(k) = (0..order.len()).find(|&k| visited[k] != order[k]) {
            problems.push(format!(
                "{id}: Tab number {} focuses {}, where the reading order has {}; the {} before: {:?}",
                k + 1,
                visited[k],
                order[k],
                k.min(3),
                &visited[k.saturating_sub(3)..k]
            ));
        } else if visited[order.len()] != order[0] {
            problems.push(format!(
                "{id}: after the last control, Tab goes to {}, not back to the first ({})",
                visited[order.len()],
                order[0]
            ));
        }
    }
    assert!(problems.is_empty(), "\n{}\n", problems.join("\n"));
}
