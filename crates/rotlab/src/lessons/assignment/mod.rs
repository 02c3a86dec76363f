//! An assignment: a teacher's set of exercises, by lesson, kind and number, in order. Its link
//! (the page's "Copy link") gives a class the same set; each student sees the exercises in
//! order with their own progress on them, and opens each in its lesson. The teacher builds the
//! set by adding the exercise last open, or by typing `lesson:kind:number` items.

use std::collections::BTreeMap;

use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};
use serde_json::json;

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::Progress;
use crate::widgets as w;

/// The most items a set holds: a link stays short enough to send.
pub const MOST: usize = 40;

/// The page's state: what a link carries.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct Assignment {
    /// A title for the class, e.g. "Homework 3".
    pub title: String,
    /// The set, as typed: `lesson:kind:number` items (kind numbered from 1, as Practice shows
    /// them) separated by commas. Kept as the text, so what is typed stays as typed (a comma
    /// just typed included), and a link writes it as it reads:
    /// `items=rotation-2d:1:0,basis-3d:4:2`.
    pub items: String,
    /// What "Add" did, until the page is left.
    #[serde(skip)]
    note: Option<String>,
}

const EXAMPLES: &[Example] = &[Example::new(
    "assignment-three-exercises",
    r#"{"title": "Homework 3", "items": "rotation-2d:1:0,basis-3d:4:2,slerp:1:20"}"#,
)];

/// One exercise of the set, read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Item {
    pub lesson: &'static str,
    pub section: &'static str,
    pub kind_name: &'static str,
    /// The kind's index (0-based).
    pub kind: usize,
    pub number: u64,
}

/// Reads `items` (split at commas, semicolons and line ends): the items that name a real
/// exercise, in order, and a message for each that does not (with its place in the list).
#[must_use]
pub fn read(items: &str) -> (Vec<Item>, Vec<String>) {
    let lessons = super::all();
    let mut good = Vec::new();
    let mut bad = Vec::new();
    let list: Vec<&str> = items
        .split([',', ';', '\n'])
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    for (i, text) in list.iter().enumerate() {
        let place = i + 1;
        if good.len() == MOST {
            bad.push(format!(
                "a set holds {MOST} exercises: item {place} and after are left out"
            ));
            break;
        }
        let parts: Vec<&str> = text.split(':').map(str::trim).collect();
        let [id, kind, number] = parts.as_slice() else {
            bad.push(format!(
                "item {place}, '{}': write lesson:kind:number",
                clip(text)
            ));
            continue;
        };
        let Some(lesson) = lessons.iter().find(|l| l.id() == *id) else {
            bad.push(format!(
                "item {place}: there is no lesson called '{}'",
                clip(id)
            ));
            continue;
        };
        let kinds = lesson.kinds();
        let Some(k) = kind
            .parse::<usize>()
            .ok()
            .filter(|k| (1..=kinds.len()).contains(k))
        else {
            bad.push(match kinds.len() {
                0 => format!("item {place}: '{id}' has no exercises"),
                n => format!(
                    "item {place}: '{id}' has kinds 1 to {n}, not '{}'",
                    clip(kind)
                ),
            });
            continue;
        };
        let Some(number) = number.parse::<u64>().ok().filter(|n| *n <= 1_000_000_000) else {
            bad.push(format!(
                "item {place}: the exercise number is a whole number, not '{}'",
                clip(number)
            ));
            continue;
        };
        good.push(Item {
            lesson: lesson.id(),
            section: lesson.section(),
            kind_name: kinds[k - 1].name,
            kind: k - 1,
            number,
        });
    }
    (good, bad)
}

/// At most 24 characters of what was typed, for a message.
fn clip(s: &str) -> String {
    let short: String = s.chars().take(24).collect();
    if short.len() < s.len() {
        format!("{short}…")
    } else {
        short
    }
}

/// Whether the exercise was tried, and right at the first check.
fn status(progress: &BTreeMap<String, Progress>, item: &Item) -> Option<bool> {
    progress
        .get(item.lesson)
        .and_then(|p| p.tried.get(&format!("{}-{}", item.kind, item.number)))
        .copied()
}

/// A student working through a set: the set, and the item they opened last. The app keeps it
/// while they are in the set's lessons, and shows [`walk_bar`] above the Practice part.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Walk {
    pub title: String,
    pub items: Vec<Item>,
    pub at: usize,
}

/// What the learner asked of the [`walk_bar`].
#[derive(Clone, Debug, PartialEq)]
pub enum WalkStep {
    /// Open this state (lesson id, its state): the next item of the set, or the set's page.
    Open(String, Option<serde_json::Value>),
    /// Leave the set: the bar goes.
    Leave,
}

/// The bar a student working through a set sees above a lesson's Practice part: where they are
/// in the set, their progress on it, and the way to the next item and back to the set.
pub fn walk_bar(
    ui: &mut Ui,
    walk: &mut Walk,
    progress: &BTreeMap<String, Progress>,
) -> Option<WalkStep> {
    let mut step = None;
    let done: Vec<Option<bool>> = walk.items.iter().map(|i| status(progress, i)).collect();
    let tried = done.iter().filter(|s| s.is_some()).count();
    let first = done.iter().filter(|s| **s == Some(true)).count();
    let title = if walk.title.trim().is_empty() {
        "the set".to_owned()
    } else {
        format!("\"{}\"", walk.title.trim())
    };
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(
                RichText::new(format!(
                    "Assignment {title}: exercise {} of {}; {tried} tried, {first} right the \
                     first time.",
                    walk.at + 1,
                    walk.items.len()
                ))
                .strong(),
            );
            if let Some(next) = walk.items.get(walk.at + 1) {
                if ui
                    .button(format!("Next in the set ({})", walk.at + 2))
                    .clicked()
                {
                    let (id, state) = open(next);
                    walk.at += 1;
                    step = Some(WalkStep::Open(id, state));
                }
            }
            if ui.button("Back to the set").clicked() {
                step = Some(WalkStep::Open("assignment".to_owned(), None));
            }
            if ui.button("Leave the set").clicked() {
                step = Some(WalkStep::Leave);
            }
        });
    });
    ui.add_space(6.0);
    step
}

/// The state that opens `item` in its lesson.
fn open(item: &Item) -> (String, Option<serde_json::Value>) {
    (
        item.lesson.to_owned(),
        Some(json!({"practice": {"kind": item.kind, "number": item.number}})),
    )
}

impl Lesson for Assignment {
    fn info(&self) -> LessonInfo {
        LessonInfo::new("assignment", "Assignment", "tool").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label(
            "A set of exercises in order, for a class: \"Copy link\" gives everyone the same set, \
             and each student sees their own progress on it here (it is kept with the rest of \
             their practice).",
        );
        let (items, problems) = read(&self.items);
        ui.add_space(6.0);
        if !self.title.trim().is_empty() {
            w::heading(ui, RichText::new(self.title.trim()).size(18.0).strong(), 2);
        }
        if items.is_empty() {
            w::note(
                ui,
                "No exercises yet. Open a lesson's Practice part, come back, and press \"Add the \
                 exercise last open\"; or type them below.",
            );
        } else {
            let done: Vec<Option<bool>> = items.iter().map(|i| status(&cx.progress, i)).collect();
            let tried = done.iter().filter(|s| s.is_some()).count();
            let first = done.iter().filter(|s| **s == Some(true)).count();
            ui.label(
                RichText::new(format!(
                    "{tried} of {} tried, {first} right the first time.",
                    items.len()
                ))
                .strong(),
            );
            let walk = |at: usize| Walk {
                title: self.title.clone(),
                items: items.clone(),
                at,
            };
            if let Some(next) = done.iter().position(Option::is_none) {
                if ui.button("Open the next one not tried").clicked() {
                    cx.open_request = Some(open(&items[next]));
                    cx.walk = Some(walk(next));
                }
            }
            for (n, (item, state)) in items.iter().zip(&done).enumerate() {
                ui.horizontal_wrapped(|ui| {
                    let mark = match state {
                        None => "not tried",
                        Some(true) => "right the first time",
                        Some(false) => "tried",
                    };
                    ui.label(format!(
                        "{}. {} {}, exercise {}: {mark}",
                        n + 1,
                        item.section,
                        item.kind_name,
                        item.number + 1
                    ));
                    if ui
                        .button(format!("Open {}", n + 1))
                        .on_hover_text("Open this exercise in its lesson")
                        .clicked()
                    {
                        cx.open_request = Some(open(item));
                        cx.walk = Some(walk(n));
                    }
                });
            }
        }
        for problem in &problems {
            w::field_message(ui, &Some(format!("Left out: {problem}.")));
        }
        ui.add_space(10.0);
        w::section(ui, "For the teacher: make the set");
        ui.horizontal_wrapped(|ui| {
            let label = ui.label("Title:");
            ui.add(
                egui::TextEdit::singleline(&mut self.title)
                    .char_limit(80)
                    .hint_text("e.g. Homework 3")
                    .desired_width(240.0),
            )
            .labelled_by(label.id);
        });
        // One button whatever was open before: a link shows the same page to everyone.
        let last = cx
            .last_exercise
            .as_ref()
            .map(|(lesson, kind, number)| format!("{lesson}:{}:{number}", kind + 1));
        let add = ui.button("Add the exercise last open").on_hover_text(
            last.as_deref()
                .map_or("Open a lesson's Practice part first".to_owned(), |l| {
                    format!("Adds {l}")
                }),
        );
        if add.clicked() {
            self.note = match last {
                _ if items.len() >= MOST => Some(format!("A set holds {MOST} exercises.")),
                Some(text) => {
                    let note = format!("Added {text}.");
                    let before = self.items.trim_end().trim_end_matches(',');
                    self.items = if before.trim().is_empty() {
                        text
                    } else {
                        format!("{before},{text}")
                    };
                    Some(note)
                }
                None => Some(
                    "No exercise has been open yet: open a lesson's Practice part, then come back."
                        .to_owned(),
                ),
            };
        }
        if let Some(note) = &self.note {
            w::note(ui, note);
        }
        ui.horizontal_wrapped(|ui| {
            let label = ui.label("Exercises (lesson:kind:number, …):");
            ui.add(
                egui::TextEdit::multiline(&mut self.items)
                    .char_limit(MOST * 40)
                    .desired_rows(2)
                    .desired_width(ui.available_width().min(420.0)),
            )
            .labelled_by(label.id);
        });
        ui.label(
            RichText::new(
                "Kinds are numbered as each Practice part shows them; the exercise number is one \
                 less than the \"Exercise N\" it shows (the first is 0). Then \"Copy link\" at the \
                 top gives the set to the class.",
            )
            .weak(),
        );
    }
}
