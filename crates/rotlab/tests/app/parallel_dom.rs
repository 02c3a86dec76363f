//! The parallel DOM (src/parallel_dom/), fed the real app's accessibility tree, lesson by
//! lesson: every lesson has its heading, every control a name and a value, sliders their
//! range; and the ops, applied one frame after another to a model of the page, leave exactly
//! what a fresh mirror of the last frame makes (updating by difference loses nothing).

use std::collections::{BTreeMap, HashMap};

use egui::accesskit::{NodeId, TreeUpdate};
use rotlab::parallel_dom::{DomOp, ParallelDom};
use rotlab::{RotlabApp, StartOptions};

/// The accessibility tree of `app`'s next frame, as egui sends it to a screen reader.
fn frame(ctx: &egui::Context, app: &mut RotlabApp, size: [f32; 2]) -> TreeUpdate {
    frame_at(ctx, app, size, None)
}

/// [`frame`] at a chosen `time` (seconds), for what waits on the clock.
fn frame_at(
    ctx: &egui::Context,
    app: &mut RotlabApp,
    size: [f32; 2],
    time: Option<f64>,
) -> TreeUpdate {
    let input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size.into())),
        time,
        ..Default::default()
    };
    let mut output = ctx.run_ui(input, |ui| app.show(ui));
    output.textures_delta.clear(); // no painter here: the tree is what is tested
    output
        .platform_output
        .accesskit_update
        .expect("egui sends a tree once accesskit is on")
}

fn context() -> egui::Context {
    let ctx = egui::Context::default();
    rotlab::fonts::install(&ctx);
    ctx.enable_accesskit();
    ctx
}

/// One element of the model: its tag, attributes, text and children.
type PageElement = (String, BTreeMap<String, String>, String, Vec<NodeId>);

/// A model of the page: what applying the ops leaves, element by element.
#[derive(Debug, Default, PartialEq)]
struct Page {
    elements: HashMap<NodeId, PageElement>,
    top: Vec<NodeId>,
}

impl Page {
    fn apply(&mut self, ops: &[DomOp]) {
        for op in ops {
            match op {
                DomOp::Create { node, tag } => {
                    self.elements.insert(
                        *node,
                        (
                            (*tag).to_owned(),
                            BTreeMap::new(),
                            String::new(),
                            Vec::new(),
                        ),
                    );
                }
                DomOp::SetAttribute { node, name, value } => {
                    self.el(*node).1.insert((*name).to_owned(), value.clone());
                }
                DomOp::RemoveAttribute { node, name } => {
                    self.el(*node).1.remove(*name);
                }
                DomOp::SetText { node, text } => self.el(*node).2 = text.clone(),
                DomOp::Place { .. } | DomOp::Focus { .. } => {}
                DomOp::Children {
                    parent: None,
                    children,
                } => self.top = children.clone(),
                DomOp::Children {
                    parent: Some(p),
                    children,
                } => self.el(*p).3 = children.clone(),
                DomOp::Remove { node } => {
                    assert!(
                        self.elements.remove(node).is_some(),
                        "removed {node:?}, which the page did not hold"
                    );
                }
            }
        }
    }

    fn el(&mut self, node: NodeId) -> &mut PageElement {
        self.elements
            .get_mut(&node)
            .unwrap_or_else(|| panic!("an op on {node:?}, which the page does not hold"))
    }

    /// Elements reachable from the top, in document order.
    fn in_order(&self) -> Vec<NodeId> {
        let mut out = Vec::new();
        let mut stack: Vec<NodeId> = self.top.iter().rev().copied().collect();
        while let Some(id) = stack.pop() {
            out.push(id);
            stack.extend(self.elements[&id].3.iter().rev());
        }
        out
    }
}

/// The accessible name an element gives a screen reader: its text or its `aria-label`.
fn name(attributes: &BTreeMap<String, String>, text: &str) -> String {
    attributes
        .get("aria-label")
        .cloned()
        .unwrap_or_else(|| text.to_owned())
}

#[test]
fn every_lesson_has_its_heading_and_every_control_a_name_and_a_value() {
    let mut all_unnamed = Vec::new();
    for lesson in rotlab::lessons::all() {
        let ctx = context();
        let mut app = RotlabApp::new(
            None,
            StartOptions {
                link: Some(lesson.id().to_owned()),
                ..Default::default()
            },
        );
        let mut dom = ParallelDom::default();
        let mut page = Page::default();
        for _ in 0..3 {
            let tree = frame(&ctx, &mut app, [1280.0, 800.0]);
            page.apply(&dom.update(&tree));
        }
        let order = page.in_order();
        assert_eq!(
            order.len(),
            page.elements.len(),
            "{}: every element is in the page",
            lesson.id()
        );
        let headings: Vec<&str> = (order.iter().map(|id| &page.elements[id]))
            .filter(|(tag, ..)| tag.starts_with('h') && tag.len() == 2)
            .map(|(_, _, text, _)| text.as_str())
            .collect();
        assert!(
            headings.iter().any(|h| h.contains(lesson.title())),
            "{}: a heading says {:?}; the headings: {headings:?}",
            lesson.id(),
            lesson.title()
        );
        let mut controls = 0;
        let mut unnamed: Vec<String> = Vec::new();
        for id in &order {
            let (tag, attributes, text, _) = &page.elements[id];
            if !matches!(tag.as_str(), "button" | "input" | "textarea" | "a") {
                continue;
            }
            controls += 1;
            let name = name(attributes, text);
            if name.trim().is_empty() {
                unnamed.push(format!("{}: a {tag} {attributes:?}", lesson.id()));
            }
            if attributes.get("type").is_some_and(|t| t == "range") {
                let num = |k: &str| -> f64 {
                    attributes[k].parse().unwrap_or_else(|_| {
                        panic!(
                            "{}: slider {name:?}: {k} = {:?}",
                            lesson.id(),
                            attributes.get(k)
                        )
                    })
                };
                let (min, max, value) = (num("min"), num("max"), num("value"));
                assert!(
                    min <= value && value <= max,
                    "{}: slider {name:?}: {value} in [{min}, {max}]",
                    lesson.id()
                );
            }
            if tag == "input" && attributes.get("type").is_some_and(|t| t == "text") {
                assert!(
                    attributes.contains_key("value"),
                    "{}: text field {name:?} has its value",
                    lesson.id()
                );
            }
        }
        assert!(
            controls >= 3,
            "{}: {controls} controls mirrored",
            lesson.id()
        );
        all_unnamed.extend(unnamed);
        // The same frame again: nothing to change in the page.
        let tree = frame(&ctx, &mut app, [1280.0, 800.0]);
        let ops = dom.update(&tree);
        assert!(
            ops.is_empty(),
            "{}: an unchanged frame changed the page: {ops:?}",
            lesson.id()
        );
    }
    assert!(
        all_unnamed.is_empty(),
        "{} controls with no name:\n{}",
        all_unnamed.len(),
        all_unnamed.join("\n")
    );
}

#[test]
fn updating_by_difference_leaves_what_a_fresh_mirror_makes() {
    let ctx = context();
    let mut app = RotlabApp::new(None, StartOptions::default());
    let mut dom = ParallelDom::default();
    let mut page = Page::default();
    let sizes = [[1280.0, 800.0], [390.0, 844.0], [1280.0, 800.0]];
    for lesson in rotlab::lessons::all() {
        app.open_fragment(&format!("#{}", lesson.id()));
        for size in sizes {
            let tree = frame(&ctx, &mut app, size);
            page.apply(&dom.update(&tree));
            let mut fresh = Page::default();
            fresh.apply(&ParallelDom::default().update(&tree));
            assert_eq!(
                page,
                fresh,
                "{} at {size:?}: the page after the ops",
                lesson.id()
            );
        }
    }
}

#[test]
fn text_stays_text() {
    // A link can set a text field's content; it must reach the page as a value, never markup.
    let ctx = context();
    let mut app = RotlabApp::new(
        None,
        StartOptions {
            link: Some(
                "#converter?v=1&kind=Matrix&matrix_text=%3Cimg%20src=x%20onerror=alert(1)%3E"
                    .to_owned(),
            ),
            ..Default::default()
        },
    );
    let mut dom = ParallelDom::default();
    let _ = frame(&ctx, &mut app, [1280.0, 800.0]);
    let ops = dom.update(&frame(&ctx, &mut app, [1280.0, 800.0]));
    let carried = ops.iter().any(|op| {
        matches!(op, DomOp::SetAttribute { name: "value", value, .. } | DomOp::SetText { text: value, .. } if value.contains("<img"))
    });
    assert!(
        carried,
        "the typed markup is in the page, as a value or text"
    );
    for op in &ops {
        if let DomOp::Create { tag, .. } = op {
            assert_ne!(*tag, "img", "no element from the text");
        }
    }
}

#[test]
fn a_figure_is_focusable_described_and_announced_in_a_polite_live_region() {
    let ctx = context();
    let mut app = RotlabApp::new(
        None,
        StartOptions {
            link: Some("#basis-3d?v=1&axis=Z&theta_deg=45".to_owned()),
            ..Default::default()
        },
    );
    let mut dom = ParallelDom::default();
    let mut page = Page::default();
    // Frames a tenth of a second apart, for one second: past the 0.7 s a description rests.
    for step in 0..10 {
        let tree = frame_at(&ctx, &mut app, [1280.0, 800.0], Some(f64::from(step) * 0.1));
        page.apply(&dom.update(&tree));
    }
    let rz45 = "Rz(45°): x_r points to (0.71, 0.71, 0), y_r to (−0.71, 0.71, 0), z_r to (0, 0, 1)";
    let figure = page
        .elements
        .values()
        .find(|(_, a, ..)| {
            a.get("aria-label").map(String::as_str) == Some("3D view of the rotated basis vectors")
        })
        .expect("the figure is in the page");
    // An application region (a screen reader hands it the arrow keys), announced as a figure.
    assert_eq!(
        figure.1.get("role").map(String::as_str),
        Some("application")
    );
    assert_eq!(
        figure.1.get("aria-roledescription").map(String::as_str),
        Some("figure")
    );
    assert_eq!(
        figure.1.get("tabindex").map(String::as_str),
        Some("0"),
        "Tab reaches it"
    );
    assert_eq!(
        figure.1.get("aria-description").map(String::as_str),
        Some(rz45)
    );
    let live: Vec<&PageElement> = page
        .elements
        .values()
        .filter(|(_, a, ..)| a.get("aria-live").map(String::as_str) == Some("polite"))
        .collect();
    // The figure's, saying its description, and the practice verdict's, silent until Check.
    let mut said: Vec<String> = live.iter().map(|e| name(&e.1, &e.2)).collect();
    said.sort();
    assert_eq!(said, ["", rz45], "two live regions: {live:?}");
}
