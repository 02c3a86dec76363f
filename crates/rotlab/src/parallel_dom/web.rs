//! The parallel DOM in the page: applies [`ParallelDom`]'s ops inside `<div id="a11y">` (over
//! the canvas, invisible but present: style.css), and hands what the browser does there (a
//! click, Enter or Space on a button, an arrow key on a slider, text typed, focus) back to
//! egui as AccessKit action requests, the way a native screen reader's actions arrive. Keys
//! pressed on a figure (an application region: its arrow keys turn the view) go to egui as
//! key events, since no element of the page acts on them.

use std::cell::{Cell, RefCell};
use std::collections::HashMap;
use std::rc::Rc;

use egui::accesskit::{Action, ActionData, ActionRequest, NodeId, TreeId};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::{DomOp, ParallelDom};

const CONTAINER: &str = "a11y";

thread_local! {
    /// The learner's last input was a key, not a pointer: egui's focus moved by the keyboard
    /// on the canvas (Tab) takes the page's focus into the mirror, so a screen reader follows
    /// it; a click on the canvas leaves the page's focus where it is.
    static BY_KEYBOARD: Cell<bool> = const { Cell::new(false) };
}

fn element_id(node: NodeId) -> String {
    format!("a11y-{}", node.0)
}

/// An egui plugin: after each frame, the tree egui built goes into the page. (eframe's web
/// runner drops `PlatformOutput::accesskit_update`; a plugin sees it first.)
#[derive(Default)]
pub struct MirrorPlugin {
    dom: ParallelDom,
}

impl egui::plugin::Plugin for MirrorPlugin {
    fn debug_name(&self) -> &'static str {
        "rotlab parallel DOM"
    }

    fn output_hook(&mut self, _ctx: &egui::Context, output: &mut egui::FullOutput) {
        if let Some(update) = &output.platform_output.accesskit_update {
            let ops = self.dom.update(update);
            if !ops.is_empty() {
                apply(&ops);
            }
        }
    }
}

/// What the page did, as egui input waiting for the next frame: action requests, and keys
/// pressed on a figure.
pub type InputQueue = Rc<RefCell<Vec<egui::Event>>>;

/// An event listener the page calls; it must live as long as the page.
pub type Listener = Closure<dyn FnMut(web_sys::Event)>;

/// Listens on the container for the browser's actions and queues them for egui.
pub fn listen(ctx: &egui::Context, queue: &InputQueue) -> Result<Vec<Listener>, JsValue> {
    let container = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(CONTAINER))
        .ok_or("the page has no #a11y")?;
    let mut closures = Vec::new();
    for event in ["click", "input", "focusin"] {
        let (ctx, queue) = (ctx.clone(), Rc::clone(queue));
        let root = container.clone();
        let closure = Listener::new(move |e: web_sys::Event| {
            if let Some(request) = request_for(event, &e) {
                let mut queue = queue.borrow_mut();
                if event == "focusin" {
                    // A sighted keyboard user sees the focus (WCAG 2.4.11): egui scrolls the
                    // widget into view, and the mirror, which the browser scrolled to show the
                    // element, goes back over the canvas, where the next frame places it.
                    queue.push(egui::Event::AccessKitActionRequest(ActionRequest {
                        action: Action::ScrollIntoView,
                        ..request.clone()
                    }));
                    unscroll(e.target().and_then(|t| t.dyn_into().ok()), &root);
                }
                queue.push(egui::Event::AccessKitActionRequest(request));
                ctx.request_repaint();
            }
        });
        container.add_event_listener_with_callback(event, closure.as_ref().unchecked_ref())?;
        closures.push(closure);
    }
    for event in ["keydown", "keyup"] {
        let (ctx, queue) = (ctx.clone(), Rc::clone(queue));
        let closure = Listener::new(move |e: web_sys::Event| {
            if let Some(key) = figure_key(&e, event == "keydown") {
                e.prevent_default();
                queue.borrow_mut().push(key);
                ctx.request_repaint();
            }
        });
        container.add_event_listener_with_callback(event, closure.as_ref().unchecked_ref())?;
        closures.push(closure);
    }
    // Which kind of input came last, seen before anything acts on it (the capture phase).
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    for (event, by_keyboard) in [("keydown", true), ("pointerdown", false)] {
        let closure = Listener::new(move |_: web_sys::Event| BY_KEYBOARD.set(by_keyboard));
        document.add_event_listener_with_callback_and_bool(
            event,
            closure.as_ref().unchecked_ref(),
            true,
        )?;
        closures.push(closure);
    }
    Ok(closures)
}

/// Scrolls `element` and every box around it up to `container` back to the top left: the
/// browser scrolls them (overflow: hidden still scrolls) to show an element it focuses, and
/// the mirror must stay where egui's bounds place it.
fn unscroll(mut element: Option<web_sys::Element>, container: &web_sys::Element) {
    while let Some(el) = element {
        el.set_scroll_top(0);
        el.set_scroll_left(0);
        if &el == container {
            break;
        }
        element = el.parent_element();
    }
}

/// Names eframe's text agent, the hidden `<input>` it appends to `<body>` to receive typed text
/// (and to raise a phone's keyboard) while an egui text field has the focus: a form field with
/// no name fails WCAG 4.1.2, and it is what a screen reader finds focused while the learner
/// types into a field on the canvas.
pub fn name_text_agent() {
    let agent = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.query_selector("body > input[type=text]").ok().flatten());
    if let Some(agent) = agent {
        let _ = agent.set_attribute("aria-label", "Text typed into the field being edited");
    }
}

/// A key pressed or released on a figure's element, as egui's key event; `None` for any other
/// element (a button, a slider and a text field act on their keys themselves) and for keys
/// egui does not know.
fn figure_key(e: &web_sys::Event, pressed: bool) -> Option<egui::Event> {
    let e = e.dyn_ref::<web_sys::KeyboardEvent>()?;
    let target: web_sys::Element = e.target()?.dyn_into().ok()?;
    if target.get_attribute("role").as_deref() != Some("application") {
        return None;
    }
    // Tab moves the page's focus, and the focus then comes to egui as an action.
    let key = egui::Key::from_name(&e.key()).filter(|k| *k != egui::Key::Tab)?;
    Some(egui::Event::Key {
        key,
        physical_key: None,
        pressed,
        repeat: e.repeat(),
        modifiers: egui::Modifiers {
            alt: e.alt_key(),
            ctrl: e.ctrl_key(),
            shift: e.shift_key(),
            mac_cmd: e.meta_key(),
            command: e.ctrl_key() || e.meta_key(),
        },
    })
}

/// The request a browser event on a mirrored element stands for.
fn request_for(event: &str, e: &web_sys::Event) -> Option<ActionRequest> {
    let target: web_sys::Element = e.target()?.dyn_into().ok()?;
    let element = target.closest("[data-node]").ok()??;
    let node = NodeId(element.get_attribute("data-node")?.parse().ok()?);
    let request = |action, data| ActionRequest {
        action,
        target_tree: TreeId::ROOT,
        target_node: node,
        data,
    };
    match event {
        "click" => {
            // egui toggles and follows links itself; the next frame mirrors what it did.
            e.prevent_default();
            Some(request(Action::Click, None))
        }
        "focusin" => Some(request(Action::Focus, None)),
        "input" => {
            if let Some(input) = element.dyn_ref::<web_sys::HtmlInputElement>() {
                if matches!(input.type_().as_str(), "range" | "number") {
                    let v = input.value_as_number();
                    return v
                        .is_finite()
                        .then(|| request(Action::SetValue, Some(ActionData::NumericValue(v))));
                }
                return Some(request(
                    Action::SetValue,
                    Some(ActionData::Value(input.value().into())),
                ));
            }
            let text = element.dyn_ref::<web_sys::HtmlTextAreaElement>()?.value();
            Some(request(
                Action::SetValue,
                Some(ActionData::Value(text.into())),
            ))
        }
        _ => None,
    }
}

/// Makes the changes in the page. An element made in this batch is found in `made` until it is
/// placed in the document.
fn apply(ops: &[DomOp]) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let Some(container) = document.get_element_by_id(CONTAINER) else {
        return;
    };
    let mut made: HashMap<NodeId, web_sys::Element> = HashMap::new();
    let find = |made: &HashMap<NodeId, web_sys::Element>, node: NodeId| {
        made.get(&node)
            .cloned()
            .or_else(|| document.get_element_by_id(&element_id(node)))
    };
    for op in ops {
        match op {
            DomOp::Create { node, tag } => {
                if let Ok(el) = document.create_element(tag) {
                    el.set_id(&element_id(*node));
                    let _ = el.set_attribute("data-node", &node.0.to_string());
                    made.insert(*node, el);
                }
            }
            DomOp::SetAttribute { node, name, value } => {
                if let Some(el) = find(&made, *node) {
                    set_attribute(&el, name, value);
                }
            }
            DomOp::RemoveAttribute { node, name } => {
                if let Some(el) = find(&made, *node) {
                    if *name == "checked" {
                        if let Some(input) = el.dyn_ref::<web_sys::HtmlInputElement>() {
                            input.set_checked(false);
                        }
                    }
                    let _ = el.remove_attribute(name);
                }
            }
            DomOp::SetText { node, text } => {
                if let Some(el) = find(&made, *node) {
                    el.set_text_content(Some(text));
                }
            }
            DomOp::Place { node, bounds } => {
                if let Some(el) =
                    find(&made, *node).and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok())
                {
                    let style = el.style();
                    for (property, v) in ["left", "top", "width", "height"].iter().zip(bounds) {
                        let _ = style.set_property(property, &format!("{v}px"));
                    }
                }
            }
            DomOp::Children { parent, children } => {
                let parent = match parent {
                    Some(p) => find(&made, *p),
                    None => Some(container.clone()),
                };
                if let Some(parent) = parent {
                    order_children(&parent, children.iter().filter_map(|c| find(&made, *c)));
                }
            }
            DomOp::Remove { node } => {
                if let Some(el) = document.get_element_by_id(&element_id(*node)) {
                    el.remove();
                }
            }
            DomOp::Focus { node } => {
                // While the learner is in the mirror, or tabs on the canvas: a pointer user
                // keeps the canvas (and a text field its text agent).
                let active = document.active_element();
                let inside = active.as_ref().is_some_and(|a| container.contains(Some(a)));
                let tabbed_on_canvas = BY_KEYBOARD.get()
                    && active
                        .as_ref()
                        .is_some_and(|a| a.tag_name().eq_ignore_ascii_case("canvas"));
                if inside || tabbed_on_canvas {
                    if let Some(el) =
                        find(&made, *node).and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok())
                    {
                        // egui scrolls its own view; the mirror must not scroll too.
                        let options = web_sys::FocusOptions::new();
                        options.set_prevent_scroll(true);
                        let _ = el.focus_with_options(&options);
                    }
                }
            }
        }
    }
}

/// Sets an attribute; `value` and `checked` of a control are its live properties too (and
/// `checked` only a property: the attribute means "checked" whatever its value).
fn set_attribute(el: &web_sys::Element, name: &str, value: &str) {
    if let Some(input) = el.dyn_ref::<web_sys::HtmlInputElement>() {
        match name {
            "checked" => return input.set_checked(value == "true"),
            "value" if input.value() != value => input.set_value(value),
            _ => {}
        }
    }
    if let Some(area) = el.dyn_ref::<web_sys::HtmlTextAreaElement>() {
        if name == "value" {
            if area.value() != value {
                area.set_value(value);
            }
            return;
        }
    }
    let value = if matches!(name, "disabled") {
        ""
    } else {
        value
    };
    let _ = el.set_attribute(name, value);
}

/// Puts `children` in `parent`, in order, moving only those out of place (moving an element
/// out and back would take the focus from it).
fn order_children(parent: &web_sys::Element, children: impl Iterator<Item = web_sys::Element>) {
    for (i, child) in children.enumerate() {
        let at = parent.children().item(i as u32);
        if at.as_ref() != Some(&child) {
            let _ = parent.insert_before(
                &child,
                at.as_ref().map(|e| e.unchecked_ref::<web_sys::Node>()),
            );
        }
    }
}
