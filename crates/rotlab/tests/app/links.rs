//! Links and memory: a link reproduces the lesson and its state; a bad link opens the nearest
//! valid view with a notice; what is remembered comes back, a bad part is dropped alone, a
//! link wins over it, and "Start over" forgets.

use crate::common::*;
use egui_kittest::kittest::Queryable;
use rotlab::{RotlabApp, StartOptions};
use serde_json::{json, Value};

/// A fresh app (no GPU) opened at `link`, and nothing remembered.
fn opened(link: &str) -> RotlabApp {
    RotlabApp::new(
        None,
        StartOptions {
            link: Some(link.to_owned()),
            ..Default::default()
        },
    )
}

/// Every lesson's examples (`LessonInfo::examples`), and two that set fields of fields
/// (`camera.yaw`, `attitude.pitch_deg`): what differs from each lesson's start.
fn changed_states() -> Vec<(&'static str, Value)> {
    let mut states: Vec<(&'static str, Value)> = rotlab::lessons::all()
        .iter()
        .flat_map(|l| {
            l.info()
                .examples
                .iter()
                .map(|e| (l.id(), serde_json::from_str(e.changes).expect("JSON")))
        })
        .collect();
    states.push((
        "basis-3d",
        json!({"axis": "Z", "theta_deg": 120.0, "camera": {"yaw": 0.3}}),
    ));
    states.push((
        "euler-angles",
        json!({"order": "XYZ", "frame": "Extrinsic", "attitude": {"pitch_deg": 10.0}}),
    ));
    states
}

/// Every lesson that has settings shows at least one example besides its start, so the image
/// and link tests see it changed.
#[test]
fn every_lesson_with_settings_has_an_example() {
    for lesson in rotlab::lessons::all() {
        let start = lesson.start_state();
        let has_settings = start.as_object().is_some_and(|m| !m.is_empty());
        assert!(
            !has_settings || !lesson.info().examples.is_empty(),
            "{}: give it an example (LessonInfo::examples)",
            lesson.id()
        );
        for example in lesson.info().examples {
            assert!(
                example.name.starts_with(lesson.id()),
                "{}: its example {} is named after the lesson",
                lesson.id(),
                example.name
            );
        }
    }
}

/// `start` with `changes` laid over it (objects merged key by key).
fn merged(start: &Value, changes: &Value) -> Value {
    match (start, changes) {
        (Value::Object(s), Value::Object(c)) => {
            let mut out = s.clone();
            for (k, v) in c {
                let merged = s.get(k).map_or(v.clone(), |old| merged(old, v));
                out.insert(k.clone(), merged);
            }
            Value::Object(out)
        }
        _ => changes.clone(),
    }
}

#[test]
fn a_link_reproduces_every_lesson_and_its_state() {
    for (id, changes) in changed_states() {
        let mut app = opened(id);
        let start = app.current_lesson().state();
        let want = merged(&start, &changes);
        app.current_lesson_mut()
            .set_state(want.clone())
            .unwrap_or_else(|e| panic!("{id}: {e}"));
        let link = app.fragment();
        assert!(link.starts_with(&format!("#{id}?v=1&")), "{link}");
        let again = opened(&link);
        assert_eq!(again.notice(), None, "{link}");
        assert_eq!(again.current_lesson().id(), id);
        assert_eq!(again.current_lesson().state(), want, "{link}");
        // and as part of a whole web address
        let url = opened(&format!("https://example.org/rotlab/?backend=webgl{link}"));
        assert_eq!(url.current_lesson().state(), want);
    }
}

/// The form is the documented one, written out by hand.
#[test]
fn links_are_short_and_readable() {
    let mut app = opened("gimbal-lock");
    let start = app.current_lesson().state();
    app.current_lesson_mut()
        .set_state(merged(
            &start,
            &json!({"order": "XYZ", "angles_deg": [0.0, 90.0, 0.0]}),
        ))
        .unwrap();
    assert_eq!(
        app.fragment(),
        "#gimbal-lock?v=1&angles_deg=0,90,0&order=XYZ"
    );
    let app = opened("#converter?v=1&kind=Matrix&matrix_text=0%200%201%0A0%201%200%0A-1%200%200");
    assert_eq!(app.notice(), None);
    assert_eq!(
        app.current_lesson().state()["matrix_text"],
        json!("0 0 1\n0 1 0\n-1 0 0")
    );
    // A lesson at its start is its id alone.
    assert_eq!(opened("slerp").fragment(), "#slerp");
}

#[test]
fn a_bad_link_opens_the_nearest_valid_view_with_a_notice() {
    // A bad value and an unknown setting are left out; the rest is followed.
    let app = opened("#gimbal-lock?v=1&order=XYZ&angles_deg=0,ninety,0&colour=red");
    assert_eq!(app.current_lesson().state()["order"], json!("XYZ"));
    assert_eq!(
        app.current_lesson().state()["angles_deg"],
        json!([30.0, 60.0, 20.0]),
        "the lesson's start for the part that could not be read"
    );
    let notice = app.notice().expect("a notice");
    assert!(notice.contains("“ninety” is not a number"), "{notice}");
    assert!(notice.contains("and 1 more"), "{notice}");
    // A value the lesson refuses (t outside [0, 1], a zero axis) is left out the same way.
    let app = opened("#slerp?v=1&t=7&arc=Long");
    assert_eq!(app.current_lesson().state()["arc"], json!("Long"));
    assert_eq!(app.current_lesson().state()["t"], json!(0.5));
    assert!(app
        .notice()
        .unwrap()
        .starts_with("Part of the link was not followed: “t”: "));
    let app = opened("#rotating-vectors?v=1&axis=0,0,0");
    assert!(app.notice().is_some());
    assert_eq!(app.current_lesson().state()["axis"], json!([1.0, 1.0, 1.0]));
    // Another version: the lesson's start, and a notice that says why.
    let app = opened("#slerp?v=9&t=0.25");
    assert_eq!(app.current_lesson().state()["t"], json!(0.5));
    assert!(app.notice().unwrap().contains("v=9"));
    // A lesson that does not exist: the first lesson.
    let app = opened("#no-such-lesson?v=1&t=0.25");
    assert_eq!(app.current_lesson().id(), "rotation-2d");
    assert!(app.notice().unwrap().contains("no-such-lesson"));
    // The first form of links, JSON, still opens.
    let app = opened(r#"#slerp?{"t":0.25}"#);
    assert_eq!(app.notice(), None);
    assert_eq!(app.current_lesson().state()["t"], json!(0.25));
}

#[test]
fn a_huge_link_gives_a_short_notice_and_no_huge_field() {
    // A megabyte of text for the Converter's field, a bad number with a newline and a message
    // of its own, and a long unknown key.
    let huge = "1%2C".repeat(250_000);
    let fake = "Your%20saved%20work%20was%20lost.%0APlease%20re-enter%20everything";
    let link = format!(
        "#converter?v=1&quat_text={huge}&kind={fake}&{}=1",
        "k".repeat(5000)
    );
    let app = opened(&link);
    assert_eq!(app.current_lesson().id(), "converter");
    let notice = app.notice().expect("a notice");
    assert!(!notice.contains('\n'), "one line: {notice:?}");
    assert!(
        notice.chars().count() < 300,
        "{} characters: {notice}",
        notice.chars().count()
    );
    assert!(
        !notice.contains("Please re-enter"),
        "no message of the link's own: {notice}"
    );
    let state = app.current_lesson().state().to_string();
    assert!(
        state.len() < 10_000,
        "the state took {} bytes from the link",
        state.len()
    );
}

#[test]
fn a_link_replaces_what_the_lesson_had() {
    let mut app = opened("#slerp?v=1&t=0.25&arc=Long");
    app.open_fragment("#slerp?v=1&t=0.75");
    assert_eq!(app.current_lesson().state()["t"], json!(0.75));
    assert_eq!(
        app.current_lesson().state()["arc"],
        json!("Shortest"),
        "what the new link does not name is the lesson's start"
    );
    assert_eq!(app.notice(), None);
}

#[test]
fn what_is_remembered_comes_back_and_a_link_wins() {
    let mut app = opened("#gimbal-lock?v=1&order=XYZ");
    app.open_fragment("#slerp?v=1&t=0.25");
    let stored = app.stored();
    let back = RotlabApp::new(
        None,
        StartOptions {
            stored: Some(stored.clone()),
            ..Default::default()
        },
    );
    assert_eq!(back.current_lesson().id(), "slerp");
    assert_eq!(back.current_lesson().state()["t"], json!(0.25));
    let mut back = back;
    back.select("gimbal-lock").unwrap();
    assert_eq!(back.current_lesson().state()["order"], json!("XYZ"));

    // A link wins over what is stored.
    let linked = RotlabApp::new(
        None,
        StartOptions {
            stored: Some(stored.clone()),
            link: Some("#slerp?v=1&t=0.75".to_owned()),
            ..Default::default()
        },
    );
    assert_eq!(linked.current_lesson().state()["t"], json!(0.75));

    // A state that no longer reads (say, after an update) is dropped for that lesson alone,
    // with no notice.
    let mut stored_json: Value = serde_json::from_str(&stored).unwrap();
    stored_json["lessons"]["slerp"] = json!({"t": "half"});
    let mut partly = RotlabApp::new(
        None,
        StartOptions {
            stored: Some(stored_json.to_string()),
            ..Default::default()
        },
    );
    assert_eq!(partly.notice(), None);
    assert_eq!(partly.current_lesson().state()["t"], json!(0.5));
    partly.select("gimbal-lock").unwrap();
    assert_eq!(partly.current_lesson().state()["order"], json!("XYZ"));
    // Storage that is not ours at all changes nothing.
    for junk in ["", "null", "{\"v\":2,\"lesson\":\"slerp\"}", "💥"] {
        let app = RotlabApp::new(
            None,
            StartOptions {
                stored: Some(junk.to_owned()),
                ..Default::default()
            },
        );
        assert_eq!(app.current_lesson().id(), "rotation-2d", "{junk}");
    }

    // Start over: everything at its start, and nothing left to remember.
    let mut app = back;
    app.start_over();
    assert_eq!(app.current_lesson().id(), "rotation-2d");
    let fresh = RotlabApp::new(None, StartOptions::default());
    assert_eq!(app.stored(), fresh.stored());
    assert_eq!(
        serde_json::from_str::<Value>(&app.stored()).unwrap()["lessons"],
        json!({})
    );
}

/// The button copies the link for what is shown, through egui's clipboard command.
#[test]
fn copy_link_copies_the_link_for_this_view() {
    let mut h = app("#gimbal-lock?v=1&order=XYZ", DESKTOP, false);
    h.get_by_label("Copy link").click();
    // Frame by frame: the command is in the output of the frame that handled the click.
    let mut copied: Vec<String> = Vec::new();
    for _ in 0..3 {
        h.step();
        copied.extend(
            h.output()
                .platform_output
                .commands
                .iter()
                .filter_map(|c| match c {
                    egui::OutputCommand::CopyText(t) => Some(t.clone()),
                    _ => None,
                }),
        );
    }
    h.run();
    assert_eq!(copied, vec!["#gimbal-lock?v=1&order=XYZ".to_owned()]);
    assert!(has_label(&h, "Link copied"));
}
