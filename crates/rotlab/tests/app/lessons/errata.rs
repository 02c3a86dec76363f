//! The errata page: every entry of docs/errata.md, each button opening its lesson's state.

use crate::common::*;
use rotlab::lessons::{rotating_vectors, slerp};
use serde_json::Value;

// ---------------------------------------------------------------------------------------------
// errata

#[test]
fn errata_buttons_open_the_lessons_in_their_states() {
    let mut h = app("errata", DESKTOP, false);
    let cases: Vec<(&str, &str, Option<Value>)> = vec![
        (
            "Show the long way (q_a·q_b < 0)",
            "slerp",
            Some(as_state(&slerp::Slerp::far_apart())),
        ),
        (
            "Show NaN for equal ends",
            "slerp",
            Some(as_state(&slerp::Slerp::equal())),
        ),
        (
            "Show v perpendicular to the axis",
            "rotating-vectors",
            Some(as_state(&rotating_vectors::RotatingVectors::perpendicular())),
        ),
        (
            "Show the two tables side by side",
            "quaternions",
            Some(as_state(
                &rotlab::lessons::quaternions::Quaternions::essay_table(),
            )),
        ),
        ("Show the counts", "cost", None),
        ("Open: Rotation in two dimensions", "rotation-2d", None),
    ];
    for (button, lesson, want) in cases {
        h.state_mut().select("errata").unwrap();
        h.run();
        click(&mut h, button);
        assert_eq!(h.state().current_lesson().id(), lesson, "{button}");
        if let Some(want) = want {
            assert_eq!(state(&h), want, "{button}");
        }
    }
    // and the page that opened shows the mistake
    h.state_mut().select("errata").unwrap();
    h.run();
    click(&mut h, "Show NaN for equal ends");
    assert_shows(&h, "NaN: the two quaternions are equal");
}

#[test]
fn errata_counts_and_lerp_entries_say_what_is_true() {
    let h = app("errata", DESKTOP, false);
    // docs/errata.md, erratum 13's table (counted by rotmath's own test of cost_table).
    assert_shows(
        &h,
        "quaternion → matrix 18 ×, 12 +; Euler → matrix 14 ×, 4 +, 6 trig (closed form) or 54 ×, \
         36 +, 6 trig (three products).",
    );
    assert_shows(
        &h,
        "Without that sign check, between nearly opposite quaternions",
    );
    assert_shows(&h, "or θ is a multiple of 360°, q = ±1");
}

#[test]
fn errata_lists_every_entry_of_docs_errata_md() {
    // One list, numbered once: the page's numbered entries are docs/errata.md's headings, in
    // order, word for word.
    let doc = include_str!("../../../../../docs/errata.md");
    let in_doc: Vec<&str> = doc
        .lines()
        .filter(|l| {
            l.starts_with("## ") && l[3..].chars().next().is_some_and(|c| c.is_ascii_digit())
        })
        .collect();
    let on_page: Vec<String> = rotlab::lessons::errata::errata()
        .iter()
        .filter(|e| e.number > 0)
        .map(|e| format!("## {}. {} — {}", e.number, e.section, e.title))
        .collect();
    assert_eq!(
        on_page, in_doc,
        "the page and docs/errata.md list the same errata"
    );
    let numbers: Vec<usize> = (1..=on_page.len()).collect();
    let page_numbers: Vec<usize> = rotlab::lessons::errata::errata()
        .iter()
        .filter(|e| e.number > 0)
        .map(|e| e.number)
        .collect();
    assert_eq!(page_numbers, numbers, "numbered 1, 2, 3, … once each");
}
