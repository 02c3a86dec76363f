//! Image tests: every lesson rendered whole (the window grown until nothing scrolls) by the real
//! app on lavapipe, compared with the committed reference PNGs in tests/snapshots/. Any visible
//! change fails the test; to accept an intended change, run with UPDATE_SNAPSHOTS=1 and commit
//! the new PNGs.

use crate::common::{app, show_whole_lesson, snapshot_options, DESKTOP, PHONE};
use rotlab::RotlabApp;

#[test]
fn every_lesson_at_desktop_and_phone_size() {
    let mut results = egui_kittest::SnapshotResults::new();
    for id in RotlabApp::lesson_ids() {
        for (size, tag) in [(DESKTOP, "desktop"), (PHONE, "phone")] {
            let mut h = app(id, size, false);
            show_whole_lesson(&mut h);
            results.add(h.try_snapshot_options(format!("{id}-{tag}"), &snapshot_options()));
        }
    }
    results.unwrap();
}

#[test]
fn dark_theme() {
    let mut h = app("basis-3d", DESKTOP, true);
    show_whole_lesson(&mut h);
    h.snapshot_options("basis-3d-desktop-dark", &snapshot_options());
}

/// Each lesson's examples (`LessonInfo::examples`), set through its serialized state as a link
/// would; each must look different from the lesson's start, or the example shows nothing new.
#[test]
fn every_example() {
    let cases: Vec<_> = rotlab::lessons::all()
        .iter()
        .flat_map(|l| l.info().examples.iter().map(move |e| (l.id(), *e)))
        .collect();
    let mut results = egui_kittest::SnapshotResults::new();
    for (lesson, example) in cases {
        let name = example.name;
        let mut start = app(lesson, DESKTOP, false);
        show_whole_lesson(&mut start);
        let start = start.render().expect("renders");
        let mut h = app(lesson, DESKTOP, false);
        h.state_mut()
            .current_lesson_mut()
            .set_state(serde_json::from_str(example.changes).expect("an example is JSON"))
            .expect("a valid lesson state");
        h.run();
        show_whole_lesson(&mut h);
        let image = h.render().expect("renders");
        assert!(
            image.dimensions() != start.dimensions() || image.as_raw() != start.as_raw(),
            "{name} looks the same as the start of {lesson}"
        );
        results.add(h.try_snapshot_options(name, &snapshot_options()));
    }
    results.unwrap();
}

/// One exercise per essay lesson, as a learner sees it after a wrong answer: the question, the
/// answer with its feedback, and the worked solution (the first kind that takes numbers, each
/// input answered 1, 2, 3…, which none of those exercises accepts).
#[test]
fn practice_wrong_answer_and_solution() {
    use crate::common::kinds;
    use egui_kittest::kittest::{NodeT, Queryable};
    use rotlab::practice::{read_answers, Input};
    let mut results = egui_kittest::SnapshotResults::new();
    for id in RotlabApp::lesson_ids() {
        let Some((k, kind)) = kinds(id).iter().enumerate().find(|(k, kind)| {
            let ex = kind.exercise(id, *k, 0);
            ex.inputs.iter().all(|i| matches!(i, Input::Numbers { .. }))
        }) else {
            continue;
        };
        let ex = kind.exercise(id, k, 0);
        let answers: Vec<String> = ex
            .inputs
            .iter()
            .map(|i| match i {
                Input::Numbers { count, .. } => (1..=*count)
                    .map(|k| k.to_string())
                    .collect::<Vec<_>>()
                    .join(", "),
                Input::Choice { .. } | Input::Tips { .. } => String::new(),
            })
            .collect();
        let read = read_answers(&ex.inputs, &answers).expect("1, 2, 3… read");
        assert!(
            !(ex.check)(&read).correct,
            "{id}: 1, 2, 3… is a wrong answer"
        );
        let mut h = app(&format!("#{id}?v=1&practice.kind={k}"), DESKTOP, false);
        // Typed through the page: the practice part's fields are the lesson's only text boxes.
        let fields: Vec<_> = h
            .query_all_by_role(egui::accesskit::Role::TextInput)
            .map(|n| n.accesskit_node().id())
            .collect();
        assert_eq!(fields.len(), answers.len(), "{id}: one text box per input");
        for (field, text) in fields.into_iter().zip(&answers) {
            h.get_by(|n| n.id() == field).set_text_value_accesskit(text);
            h.run();
        }
        h.get_by_label("Check").scroll_to_me();
        h.run();
        h.get_by_label("Check").click();
        h.run();
        // The solution is opened on the page: no link carries it.
        h.get_by_label("Show solution").click_accesskit();
        h.run();
        // Its last step in view, with the question and the feedback above it.
        if let Some(last) = ex.solution.last() {
            h.get_by_label(last).scroll_to_me();
            h.run();
        }
        assert!(
            h.query_by_label_contains("Not yet.").is_some(),
            "{id}: the feedback is shown"
        );
        results.add(h.try_snapshot_options(format!("practice-{id}"), &snapshot_options()));
    }
    results.unwrap();
}

/// The kinds answered in several fields: a matrix row by row ("A then B", on a phone too), and
/// q p q* in two steps, the second carried on from a wrong first one.
#[test]
fn practice_answered_row_by_row_and_step_by_step() {
    use egui_kittest::kittest::{NodeT, Queryable};
    let mut results = egui_kittest::SnapshotResults::new();
    let views = [
        (
            "basis-3d",
            3,
            DESKTOP,
            ["0, 0, 1", "0, 1, 0", "-1, 0, 0"].as_slice(),
            "a-then-b",
        ),
        (
            "basis-3d",
            3,
            PHONE,
            ["0, 0, 1", "0, 1, 0", "-1, 0, 0"].as_slice(),
            "a-then-b-phone",
        ),
        (
            "rotating-vectors",
            6,
            DESKTOP,
            ["1, 0, 0, 1", "0, 1, 1, 1"].as_slice(),
            "two-steps",
        ),
    ];
    for (id, kind, size, answers, name) in views {
        let mut h = app(&format!("#{id}?v=1&practice.kind={kind}"), size, false);
        let fields: Vec<_> = h
            .query_all_by_role(egui::accesskit::Role::TextInput)
            .map(|n| n.accesskit_node().id())
            .collect();
        assert_eq!(fields.len(), answers.len(), "{id}: one text box per input");
        for (field, text) in fields.into_iter().zip(answers) {
            h.get_by(|n| n.id() == field).set_text_value_accesskit(text);
            h.run();
        }
        h.get_by_label("Check").scroll_to_me();
        h.run();
        h.get_by_label("Check").click();
        h.run();
        assert!(
            h.query_by_label_contains("Not yet.").is_some(),
            "{id}: the feedback is shown"
        );
        results.add(h.try_snapshot_options(format!("practice-{name}"), &snapshot_options()));
    }
    results.unwrap();
}
