//! The assignment page: a set read from its link, the student's progress on it, the teacher's
//! "Add", and bad items left out with a message that says why.

use crate::common::*;
use egui_kittest::kittest::Queryable;
use rotlab::lessons::assignment::read;

#[test]
fn a_set_reads_its_items_and_says_what_it_leaves_out() {
    let (items, bad) =
        read("rotation-2d:1:12, nope:1:1; cost:9:1, slerp:2:x\nconverter:1:0, just text,");
    assert_eq!(items.len(), 1);
    assert_eq!(
        (items[0].lesson, items[0].kind, items[0].number),
        ("rotation-2d", 0, 12)
    );
    assert_eq!(items[0].kind_name, "read the angle");
    assert_eq!(
        bad,
        [
            "item 2: there is no lesson called 'nope'",
            "item 3: 'cost' has kinds 1 to 3, not '9'",
            "item 4: the exercise number is a whole number, not 'x'",
            "item 5: 'converter' has no exercises",
            "item 6, 'just text': write lesson:kind:number",
        ]
    );
    let many = vec!["cost:1:0"; 45].join(",");
    let (items, bad) = read(&many);
    assert_eq!(items.len(), rotlab::lessons::assignment::MOST);
    assert_eq!(bad.len(), 1, "{bad:?}");
}

/// A student's path through a set: progress counted from what they answered, "Open" opening
/// each exercise in its lesson, and "the next one not tried" moving on.
#[test]
fn a_student_sees_their_progress_and_opens_each_exercise() {
    let link = "#assignment?v=1&title=Homework%203&items=rotation-2d:1:0,basis-3d:4:2";
    let mut h = app(link, DESKTOP, false);
    let heading = h
        .query_all_by_role(egui::accesskit::Role::Heading)
        .any(|n| {
            use egui_kittest::kittest::NodeT;
            let node = n.accesskit_node();
            node.label().as_deref() == Some("Homework 3")
                || node.value().as_deref() == Some("Homework 3")
        });
    assert!(heading, "the set's title is a heading");
    assert!(has_label(&h, "0 of 2 tried, 0 right the first time."));
    click(&mut h, "Open 1");
    assert_eq!(h.state().current_lesson().id(), "rotation-2d");
    assert_eq!(state(&h)["practice"]["kind"], 0);
    assert_eq!(state(&h)["practice"]["number"], 0);
    // Answered right (θ of exercise 0 of "read the angle", by glam).
    let ex = kinds("rotation-2d")[0].exercise("rotation-2d", 0, 0);
    let theta: f64 = ex.summary.trim_start_matches("theta=").parse().unwrap();
    let field = h.get_by_role_and_label(egui::accesskit::Role::TextInput, "θ in degrees:");
    field.set_text_value_accesskit(&theta.to_string());
    h.run();
    click(&mut h, "Check");
    assert!(has_label_containing(&h, "Right."));
    h.state_mut().open_fragment(link);
    h.run();
    assert!(has_label(&h, "1 of 2 tried, 1 right the first time."));
    assert!(has_label_containing(
        &h,
        "1. §2.1 read the angle, exercise 1: right the first time"
    ));
    assert!(has_label_containing(
        &h,
        "2. §2.2, §2.3.2 A then B, exercise 3: not tried"
    ));
    click(&mut h, "Open the next one not tried");
    assert_eq!(h.state().current_lesson().id(), "basis-3d");
    assert_eq!(state(&h)["practice"]["kind"], 3);
    assert_eq!(state(&h)["practice"]["number"], 2);
}

/// The teacher opens an exercise, comes back, and adds it; a bad item is left out with why.
#[test]
fn the_teacher_adds_the_exercise_last_open() {
    let mut h = app(
        "#slerp?v=1&practice.kind=1&practice.number=20",
        DESKTOP,
        false,
    );
    h.get_by_label("Next exercise").scroll_to_me();
    h.run();
    h.state_mut()
        .open_fragment("#assignment?v=1&items=cost:7:1");
    h.run();
    assert!(has_label_containing(
        &h,
        "Left out: item 1: 'cost' has kinds 1 to 3, not '7'."
    ));
    click(&mut h, "Add the exercise last open");
    assert!(has_label(&h, "Added slerp:2:20."));
    assert_eq!(state(&h)["items"], "cost:7:1,slerp:2:20");
    assert!(has_label_containing(
        &h,
        "1. §3.7 which method, exercise 21: not tried"
    ));
}

/// Typed in the page, item by item: a comma just typed stays while the field is in use.
#[test]
fn the_teacher_types_the_set_comma_by_comma() {
    let mut h = app("assignment", DESKTOP, false);
    fn field(h: &H) -> egui_kittest::Node<'_> {
        h.get_by_role_and_label(
            egui::accesskit::Role::MultilineTextInput,
            "Exercises (lesson:kind:number, …):",
        )
    }
    field(&h).click();
    h.run();
    for text in ["cost:1:4", "cost:1:4,", "cost:1:4, slerp:3:9"] {
        field(&h).set_text_value_accesskit(text);
        h.run();
        use egui_kittest::kittest::NodeT;
        assert_eq!(field(&h).accesskit_node().value().as_deref(), Some(text));
    }
    assert_eq!(state(&h)["items"], "cost:1:4, slerp:3:9");
    assert!(has_label_containing(
        &h,
        "2. §3.7 short or long, exercise 10: not tried"
    ));
}

/// With nothing open before, "Add" says what to do and adds nothing.
#[test]
fn add_with_no_exercise_open_says_so() {
    let mut h = app("assignment", DESKTOP, false);
    click(&mut h, "Add the exercise last open");
    assert!(has_label_containing(&h, "No exercise has been open yet"));
    assert_eq!(state(&h)["items"], "");
}

/// A student works through a set inside the lessons: a bar above the Practice part says where
/// they are and their progress, and takes them to the next item and back to the set.
#[test]
fn a_student_walks_through_the_set_from_lesson_to_lesson() {
    let link = "#assignment?v=1&title=Homework%203&items=rotation-2d:1:0,basis-3d:4:2";
    let mut h = app(link, DESKTOP, false);
    let bar = |n: usize| {
        format!("Assignment \"Homework 3\": exercise {n} of 2; 0 tried, 0 right the first time.")
    };
    click(&mut h, "Open 1");
    assert_eq!(h.state().current_lesson().id(), "rotation-2d");
    assert!(has_label(&h, &bar(1)), "the bar says where the student is");
    click(&mut h, "Next in the set (2)");
    assert_eq!(h.state().current_lesson().id(), "basis-3d");
    assert_eq!(state(&h)["practice"]["kind"], 3);
    assert_eq!(state(&h)["practice"]["number"], 2);
    assert!(has_label(&h, &bar(2)));
    assert!(
        !has_label_containing(&h, "Next in the set"),
        "the last item has no next"
    );
    // Elsewhere (a lesson not in the set) the bar is not shown; back in the set it is.
    h.state_mut().open_fragment("#slerp");
    h.run();
    assert!(!has_label_containing(&h, "Assignment \"Homework 3\""));
    h.state_mut().open_fragment("#basis-3d");
    h.run();
    assert!(has_label(&h, &bar(2)));
    click(&mut h, "Back to the set");
    assert_eq!(h.state().current_lesson().id(), "assignment");
    click(&mut h, "Open 2");
    click(&mut h, "Leave the set");
    assert!(!has_label_containing(&h, "Assignment \"Homework 3\""));
    assert_eq!(h.state().current_lesson().id(), "basis-3d");
}
