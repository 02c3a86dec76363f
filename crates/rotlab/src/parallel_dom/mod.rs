//! The parallel DOM: egui's accessibility tree (AccessKit), mirrored into real, invisible HTML
//! over the canvas, so that a screen reader, the browser's find and a keyboard alone reach
//! every heading, number, slider and button the canvas draws (PhET's design).
//!
//! This part is pure and runs natively (tests/app/parallel_dom.rs feeds it the real app's
//! tree): [`ParallelDom::update`] turns each frame's [`accesskit::TreeUpdate`] (egui sends the
//! whole tree every frame) into the few [`DomOp`]s that change the page, by difference with
//! the last frame. `web.rs` in this folder applies them and sends the browser's actions (a
//! click, a new slider value, focus) back to egui as [`accesskit::ActionRequest`]s.
//!
//! Every text goes into the page as text (`textContent`, attribute values), never as markup.

use std::collections::{BTreeMap, HashMap, HashSet};

use egui::accesskit::{self, Node, NodeId, Role, Toggled, TreeUpdate};

#[cfg(target_arch = "wasm32")]
pub mod web;

/// The element one AccessKit node becomes.
#[derive(Clone, Debug, PartialEq)]
struct Element {
    /// The HTML tag: `button`, `input`, `textarea`, `a`, `h1`…`h6`, `p` or `div`.
    tag: &'static str,
    /// Its attributes. For an `input`, `value` and `checked` are also set as properties (the
    /// browser's own state, once the learner has used the control).
    attributes: BTreeMap<&'static str, String>,
    /// Its text, for elements whose name is their text (buttons, headings, text).
    text: Option<String>,
    /// Its place, in CSS pixels from its parent element's corner: `[x, y, width, height]`.
    bounds: Option<[f32; 4]>,
    /// The nodes inside it, in reading order.
    children: Vec<NodeId>,
}

/// One change to the page. Elements are named by their node (`id="a11y-N"`).
#[derive(Clone, Debug, PartialEq)]
pub enum DomOp {
    /// A new element, not yet in the page.
    Create {
        node: NodeId,
        tag: &'static str,
    },
    SetAttribute {
        node: NodeId,
        name: &'static str,
        value: String,
    },
    RemoveAttribute {
        node: NodeId,
        name: &'static str,
    },
    SetText {
        node: NodeId,
        text: String,
    },
    Place {
        node: NodeId,
        bounds: [f32; 4],
    },
    /// `parent` (or, for `None`, the container) holds exactly these elements, in this order.
    Children {
        parent: Option<NodeId>,
        children: Vec<NodeId>,
    },
    /// The element leaves the page for good.
    Remove {
        node: NodeId,
    },
    /// The node egui has focused (the page moves focus only while it is inside the mirror).
    Focus {
        node: NodeId,
    },
}

/// The mirror's memory of what the page holds.
#[derive(Debug, Default)]
pub struct ParallelDom {
    elements: HashMap<NodeId, Element>,
    root: Option<NodeId>,
    focus: Option<NodeId>,
}

impl ParallelDom {
    /// Takes a frame's tree and returns what to change in the page: new elements first, then
    /// changed attributes, text and places, then the new order of children, then removals.
    pub fn update(&mut self, update: &TreeUpdate) -> Vec<DomOp> {
        let nodes: HashMap<NodeId, &Node> = update.nodes.iter().map(|(id, n)| (*id, n)).collect();
        let root = update.tree.as_ref().map(|t| t.root).or(self.root);
        let Some(root) = root.filter(|r| nodes.contains_key(r)) else {
            return Vec::new();
        };
        let mut next = HashMap::with_capacity(nodes.len());
        mirror(&nodes, root, [0.0, 0.0], &mut HashSet::new(), &mut next);
        // egui's root is the whole window: a plain container, not a dialog.
        if let Some(e) = next.get_mut(&root) {
            e.attributes.remove("role");
        }

        let mut creates = Vec::new();
        let mut changes = Vec::new();
        let mut orders = Vec::new();
        let mut removes = Vec::new();
        if self.root != Some(root) {
            orders.push(DomOp::Children {
                parent: None,
                children: vec![root],
            });
        }
        // In reading order, so that a test (or a person reading the ops) sees the page's order.
        let mut ids: Vec<NodeId> = next.keys().copied().collect();
        ids.sort_unstable();
        // Made anew with another tag: the parent must take the new element in.
        let replaced: HashSet<NodeId> = (ids.iter().copied())
            .filter(|id| {
                self.elements
                    .get(id)
                    .is_some_and(|old| old.tag != next[id].tag)
            })
            .collect();
        for id in ids {
            let new = &next[&id];
            let kept = self.elements.get(&id).filter(|old| old.tag == new.tag);
            match kept {
                Some(old) => diff(id, old, new, &mut changes),
                None => {
                    if self.elements.contains_key(&id) {
                        removes.push(DomOp::Remove { node: id }); // another tag: made anew
                    }
                    creates.push(DomOp::Create {
                        node: id,
                        tag: new.tag,
                    });
                    diff(id, &Element::empty(new.tag), new, &mut changes);
                }
            }
            let reorder = match kept {
                Some(old) => {
                    old.children != new.children
                        || new.children.iter().any(|c| replaced.contains(c))
                }
                None => !new.children.is_empty(),
            };
            if reorder {
                orders.push(DomOp::Children {
                    parent: Some(id),
                    children: new.children.clone(),
                });
            }
        }
        let mut gone: Vec<NodeId> = (self.elements.keys())
            .filter(|id| !next.contains_key(id))
            .copied()
            .collect();
        gone.sort_unstable();
        removes.extend(gone.into_iter().map(|node| DomOp::Remove { node }));
        // Removals of replaced elements come before they are made anew.
        let (replaced, left): (Vec<_>, Vec<_>) = removes
            .into_iter()
            .partition(|op| matches!(op, DomOp::Remove { node } if next.contains_key(node)));

        let mut ops = replaced;
        ops.extend(creates);
        ops.extend(changes);
        ops.extend(orders);
        ops.extend(left);
        let focus = Some(update.focus).filter(|f| next.contains_key(f) && *f != root);
        if focus != self.focus {
            if let Some(node) = focus {
                ops.push(DomOp::Focus { node });
            }
            self.focus = focus;
        }
        self.elements = next;
        self.root = Some(root);
        ops
    }
}

impl Element {
    fn empty(tag: &'static str) -> Self {
        Self {
            tag,
            attributes: BTreeMap::new(),
            text: None,
            bounds: None,
            children: Vec::new(),
        }
    }
}

/// The ops that turn `old` into `new` (the same tag).
fn diff(id: NodeId, old: &Element, new: &Element, ops: &mut Vec<DomOp>) {
    for (name, value) in &new.attributes {
        if old.attributes.get(name) != Some(value) {
            ops.push(DomOp::SetAttribute {
                node: id,
                name,
                value: value.clone(),
            });
        }
    }
    for name in old.attributes.keys() {
        if !new.attributes.contains_key(name) {
            ops.push(DomOp::RemoveAttribute { node: id, name });
        }
    }
    if old.text != new.text {
        ops.push(DomOp::SetText {
            node: id,
            text: new.text.clone().unwrap_or_default(),
        });
    }
    if let Some(bounds) = new.bounds.filter(|b| old.bounds != Some(*b)) {
        ops.push(DomOp::Place { node: id, bounds });
    }
}

/// Mirrors `id` and everything under it into `out`; `origin` is the corner of the nearest
/// placed ancestor, in points. A node seen twice (a malformed tree) is mirrored once.
fn mirror(
    nodes: &HashMap<NodeId, &Node>,
    id: NodeId,
    origin: [f64; 2],
    seen: &mut HashSet<NodeId>,
    out: &mut HashMap<NodeId, Element>,
) {
    if !seen.insert(id) {
        return;
    }
    let node = nodes[&id];
    let mut element = element(node, name(nodes, node));
    let mut inner = origin;
    if let Some(r) = node.bounds() {
        element.bounds =
            Some([r.x0 - origin[0], r.y0 - origin[1], r.width(), r.height()].map(|v| v as f32));
        inner = [r.x0, r.y0];
    }
    // A label's text runs (egui's, for selecting text) repeat what the label says.
    element.children = (node.children().iter())
        .filter(|c| nodes.get(c).is_some_and(|n| n.role() != Role::TextRun) && !seen.contains(c))
        .copied()
        .collect();
    for &child in &element.children.clone() {
        mirror(nodes, child, inner, seen, out);
    }
    // A child that was already mirrored elsewhere (the malformed case) is not held twice.
    element.children.retain(|c| out.contains_key(c));
    out.insert(id, element);
}

/// A node's accessible name: its label, or the text of the nodes that label it (a visible
/// label beside the control: egui's `labelled_by`).
fn name(nodes: &HashMap<NodeId, &Node>, node: &Node) -> Option<String> {
    if let Some(label) = node.label() {
        return Some(label.to_owned());
    }
    let parts: Vec<&str> = (node.labelled_by().iter())
        .filter_map(|id| nodes.get(id))
        .filter_map(|n| n.label().or(n.value()))
        .collect();
    (!parts.is_empty()).then(|| parts.join(" "))
}

/// The element for one node, named `name`: its tag, role, name and state.
fn element(node: &Node, name: Option<String>) -> Element {
    let value = node.value().map(str::to_owned);
    let mut a: BTreeMap<&'static str, String> = BTreeMap::new();
    let mut text = None;
    let tag = match node.role() {
        // A collapsing header is a disclosure button: a <button> with aria-expanded (below).
        Role::Button | Role::DefaultButton | Role::DisclosureTriangle => {
            text = name.clone().or(value.clone());
            if let Some(t) = node.toggled() {
                a.insert("aria-pressed", toggled(t).to_owned());
            }
            "button"
        }
        Role::ComboBox => {
            text = join(&name, &value);
            a.insert("aria-haspopup", "listbox".to_owned());
            "button"
        }
        Role::CheckBox | Role::Switch | Role::RadioButton => {
            let kind = if node.role() == Role::RadioButton {
                "radio"
            } else {
                "checkbox"
            };
            a.insert("type", kind.to_owned());
            let checked = node.toggled() == Some(Toggled::True);
            a.insert("checked", checked.to_string());
            if node.toggled() == Some(Toggled::Mixed) {
                a.insert("aria-checked", "mixed".to_owned());
            }
            if let Some(n) = &name {
                a.insert("aria-label", n.clone());
            }
            "input"
        }
        Role::Slider | Role::SpinButton => {
            let kind = if node.role() == Role::Slider {
                "range"
            } else {
                "number"
            };
            a.insert("type", kind.to_owned());
            if let Some(v) = node.min_numeric_value() {
                a.insert("min", number(v));
            }
            if let Some(v) = node.max_numeric_value() {
                a.insert("max", number(v));
            }
            let step = node.numeric_value_step().filter(|s| *s > 0.0);
            a.insert("step", step.map_or_else(|| "any".to_owned(), number));
            if let Some(v) = node.numeric_value() {
                a.insert("value", number(v));
            }
            if let Some(v) = &value {
                a.insert("aria-valuetext", v.clone());
            }
            if let Some(n) = &name {
                a.insert("aria-label", n.clone());
            }
            "input"
        }
        Role::TextInput | Role::SearchInput | Role::MultilineTextInput => {
            a.insert("value", value.clone().unwrap_or_default());
            if let Some(n) = &name {
                a.insert("aria-label", n.clone());
            }
            if let Some(p) = node.placeholder() {
                a.insert("placeholder", p.to_owned());
            }
            if node.role() == Role::MultilineTextInput {
                "textarea"
            } else {
                a.insert("type", "text".to_owned());
                "input"
            }
        }
        Role::Link => {
            text = name.clone().or(value.clone());
            if let Some(url) = node.url() {
                a.insert("href", url.to_owned());
            }
            "a"
        }
        Role::Heading => {
            text = name.clone().or(value.clone());
            match node.level().unwrap_or(2).clamp(1, 6) {
                1 => "h1",
                2 => "h2",
                3 => "h3",
                4 => "h4",
                5 => "h5",
                _ => "h6",
            }
        }
        Role::Label | Role::Paragraph => {
            text = join(&name, &value);
            "p"
        }
        // A figure that takes the keyboard (its arrow keys turn the view) is an application
        // region, so that a screen reader in browse mode hands it those keys; it is still
        // announced as a figure. One that does not is a plain figure.
        Role::Figure => {
            if node.supports_action(accesskit::Action::Focus) {
                a.insert("role", "application".to_owned());
                a.insert("aria-roledescription", "figure".to_owned());
            } else {
                a.insert("role", "figure".to_owned());
            }
            if let Some(n) = join(&name, &value) {
                a.insert("aria-label", n);
            }
            "div"
        }
        Role::Image => {
            a.insert("role", "img".to_owned());
            a.insert("aria-label", join(&name, &value).unwrap_or_default());
            "div"
        }
        role => {
            if let Some(aria) = aria_role(role) {
                a.insert("role", aria.to_owned());
            }
            if let Some(n) = join(&name, &value) {
                a.insert("aria-label", n);
            }
            "div"
        }
    };
    if node.is_disabled() {
        let native = matches!(tag, "button" | "input" | "textarea");
        let attr = if native { "disabled" } else { "aria-disabled" };
        a.insert(attr, "true".to_owned());
    }
    if let Some(expanded) = node.is_expanded() {
        a.insert("aria-expanded", expanded.to_string());
    }
    if let Some(d) = node.description() {
        a.insert("aria-description", d.to_owned());
    }
    if let Some(d) = node.role_description() {
        a.insert("aria-roledescription", d.to_owned());
    }
    match node.live() {
        Some(accesskit::Live::Polite) => _ = a.insert("aria-live", "polite".to_owned()),
        Some(accesskit::Live::Assertive) => _ = a.insert("aria-live", "assertive".to_owned()),
        Some(accesskit::Live::Off) | None => {}
    }
    if node.supports_action(accesskit::Action::Focus) && !is_native_focusable(tag) {
        a.insert("tabindex", "0".to_owned());
    }
    Element {
        tag,
        attributes: a,
        text,
        bounds: None,
        children: Vec::new(),
    }
}

fn is_native_focusable(tag: &str) -> bool {
    matches!(tag, "button" | "input" | "textarea" | "a")
}

fn toggled(t: Toggled) -> &'static str {
    match t {
        Toggled::True => "true",
        Toggled::False => "false",
        Toggled::Mixed => "mixed",
    }
}

/// "name: value", or whichever of them there is.
fn join(name: &Option<String>, value: &Option<String>) -> Option<String> {
    match (name, value) {
        (Some(n), Some(v)) if !v.is_empty() => Some(format!("{n}: {v}")),
        (Some(n), _) => Some(n.clone()),
        (None, v) => v.clone(),
    }
}

/// A number as an attribute: no `.0` on whole numbers.
fn number(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

/// The ARIA role for a container role, where one says more than a plain `div`.
fn aria_role(role: Role) -> Option<&'static str> {
    Some(match role {
        Role::Window | Role::Dialog => "dialog",
        Role::Group | Role::Pane => "group",
        Role::List => "list",
        Role::ListItem => "listitem",
        Role::Tab => "tab",
        Role::TabList => "tablist",
        Role::TabPanel => "tabpanel",
        Role::Menu => "menu",
        Role::MenuItem => "menuitem",
        Role::ProgressIndicator => "progressbar",
        Role::Table => "table",
        Role::Row => "row",
        Role::Cell => "cell",
        Role::Tooltip => "tooltip",
        Role::ScrollView => "region",
        Role::Application => "application",
        _ => return None,
    })
}
