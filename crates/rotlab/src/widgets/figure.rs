//! The 3D figure as a widget, and the one layout every figure lesson uses: figure beside its
//! controls on a wide screen, stacked on a phone.

use egui::{Align2, FontId, Response, Sense, Ui, Vec2};
use rotrender::{OrbitCamera, Scene, SceneCallback};

use super::color::color32;

/// Whether a wgpu renderer was installed; without it figures show an explanation instead.
pub fn set_gpu_available(ctx: &egui::Context, available: bool) {
    ctx.data_mut(|d| d.insert_temp(egui::Id::unique("rotlab-gpu"), available));
}

fn gpu_available(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp(egui::Id::unique("rotlab-gpu")).unwrap_or(false))
}

/// A 3D figure: a [`Scene`] drawn by the GPU at the width available, 4:3 up to a maximum
/// height. The user orbits the [`OrbitCamera`] by dragging, zooms with the wheel or a pinch and
/// double-clicks to reset it; the axis labels are painted by egui on top, so they stay crisp.
///
/// The figure is a control too: Tab reaches it, the arrow keys turn the view by 15° (5° with
/// Shift), + and − zoom, Home resets. What it shows, in words ([`Figure::describe`]), is its
/// accessible description, and is announced politely once it has settled (never while a drag
/// or a held key changes it).
///
/// ```ignore
/// Figure::new(scene, "3D view of the rotated basis vectors")
///     .describe(format!("Rz({θ}°): x_r points to …"))
///     .show(ui, &mut self.camera);
/// ```
#[must_use = "call .show(ui, camera)"]
pub struct Figure<'a> {
    scene: Scene,
    name: &'a str,
    description: String,
    max_height: f32,
}

impl<'a> Figure<'a> {
    /// `name` is the figure's accessible name: what it is, not what it shows now.
    pub fn new(scene: Scene, name: &'a str) -> Self {
        Self {
            scene,
            name,
            description: String::new(),
            max_height: 460.0,
        }
    }

    /// What the figure shows now, in words, made from the same numbers the page shows.
    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.description = description.into();
        self
    }

    /// The tallest the figure may be (points); it is 4:3 below that.
    pub fn max_height(mut self, max_height: f32) -> Self {
        self.max_height = max_height;
        self
    }

    pub fn show(self, ui: &mut Ui, camera: &mut OrbitCamera) -> Response {
        let w = ui.available_width().max(120.0);
        let size = Vec2::new(w, (w * 0.75).min(self.max_height).max(160.0));
        show_figure(ui, camera, self.scene, size, self.name, &self.description)
    }
}

/// How long a description must stay the same before it is announced.
const SETTLE: std::time::Duration = std::time::Duration::from_millis(700);

/// Keys that turn, zoom and reset the view of a figure that has the keyboard focus; returns
/// whether it has it.
fn keyboard(ui: &Ui, response: &Response, camera: &mut OrbitCamera) -> bool {
    let Some(arrows) = super::keys::arrows(ui, response.id) else {
        return false;
    };
    // → turns the view as a drag to the right would: the yaw goes down.
    for (steps, step_deg) in [(arrows.fine, 5.0), (arrows.coarse, 15.0)] {
        if steps != [0, 0] {
            camera.step(-steps[0], steps[1], step_deg);
        }
    }
    use egui::{Key, Modifiers};
    ui.input_mut(|i| {
        let zoom_in = i.count_and_consume_key(Modifiers::NONE, Key::Plus)
            + i.count_and_consume_key(Modifiers::NONE, Key::Equals);
        let zoom_out = i.count_and_consume_key(Modifiers::NONE, Key::Minus);
        let (zoom_in, zoom_out) = (zoom_in as i32, zoom_out as i32);
        if zoom_in != zoom_out {
            camera.zoom(1.25f32.powi(zoom_in - zoom_out));
        }
        if i.consume_key(Modifiers::NONE, Key::Home) {
            reset(camera);
        }
    });
    true
}

/// The default view, around the same target.
fn reset(camera: &mut OrbitCamera) {
    *camera = OrbitCamera {
        target: camera.target,
        ..OrbitCamera::default()
    };
}

/// Gives the figure whose `response` this is its `description` (what it shows now, in words),
/// and a polite live region that says the description once it has rested for [`SETTLE`]: a
/// screen reader hears the result of a drag, not each of its frames. Nothing for "".
pub fn describe(ui: &Ui, response: &Response, description: &str) {
    if description.is_empty() {
        return;
    }
    ui.ctx()
        .accesskit_node_builder(response.id, |node| node.set_description(description));
    let live_id = response.id.with("live");
    let said = settled(ui, live_id, description);
    super::live_region(ui, live_id, response.rect, &said);
}

/// The description as last announced: `now` once it has stayed the same for [`SETTLE`].
fn settled(ui: &Ui, id: egui::Id, now: &str) -> String {
    #[derive(Clone, Default)]
    struct Announce {
        seen: String,
        since: f64,
        said: String,
    }
    let time = ui.input(|i| i.time);
    // In place: a frame where nothing changed copies only what is said.
    let (said, changed) = ui.data_mut(|d| {
        let a = d.get_temp_mut_or_default::<Announce>(id);
        let changed = a.seen != now;
        if changed {
            now.clone_into(&mut a.seen);
            a.since = time;
        } else if a.said != now && time - a.since >= SETTLE.as_secs_f64() {
            now.clone_into(&mut a.said);
        }
        (a.said.clone(), changed)
    });
    if changed {
        ui.ctx().request_repaint_after(SETTLE);
    }
    said
}

fn show_figure(
    ui: &mut Ui,
    camera: &mut OrbitCamera,
    mut scene: Scene,
    size: Vec2,
    name: &str,
    description: &str,
) -> Response {
    let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
    let response = response.on_hover_text(
        "Drag or use the arrow keys to turn the view, scroll, pinch or +/− to zoom, \
         double-click or Home to reset",
    );
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Figure, true, name));
    describe(ui, &response, description);
    let focused = keyboard(ui, &response, camera);

    if response.dragged() {
        let d = response.drag_delta();
        camera.orbit(d.x, d.y);
    }
    if response.hovered() {
        let (zoom, scroll) = ui.input(|i| (i.zoom_delta(), i.smooth_scroll_delta.y));
        let factor = zoom * (scroll * 0.003).exp();
        if (factor - 1.0).abs() > 1e-4 {
            camera.zoom(factor);
        }
    }
    if response.double_clicked() {
        reset(camera);
    }

    let painter = ui.painter_at(rect);
    // The keyboard's focus, drawn last so it stays on top: a focused figure must look focused.
    let ring_color = ui.visuals().selection.stroke.color;
    let focus_ring = |painter: &egui::Painter| {
        if focused {
            let stroke = egui::Stroke::new(2.0, ring_color);
            painter.rect_stroke(rect.shrink(1.0), 6.0, stroke, egui::StrokeKind::Inside);
        }
    };
    if !gpu_available(ui.ctx()) {
        painter.rect_filled(rect, 6.0, ui.visuals().extreme_bg_color);
        painter.text(
            rect.center(),
            Align2::CENTER_CENTER,
            "3D figures need a GPU (WebGPU, WebGL2 or Vulkan),\nand none could be started here.",
            FontId::proportional(15.0),
            ui.visuals().warn_fg_color,
        );
        focus_ring(&painter);
        return response;
    }

    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        (rect.width() * ppp).round() as u32,
        (rect.height() * ppp).round() as u32,
    ];
    // The labels are painted by egui, not the GPU: move them out instead of copying.
    let labels = std::mem::take(&mut scene.labels);
    let background = color32(scene.background);
    painter.add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SceneCallback {
            view: response.id.value(),
            scene,
            camera: *camera,
            size_px,
            frame: ui.ctx().cumulative_frame_nr(),
        },
    ));
    let mut placed = Vec::new();
    for label in &labels {
        if let Some([x, y]) = camera.project(label.position, rect.width(), rect.height()) {
            let pos = rect.min + Vec2::new(x, y);
            if rect.shrink(4.0).contains(pos) {
                // Faint axes are drawn faint; their names must still be read (4.5:1).
                let text_color = super::readable_on(color32(label.color), background);
                let galley = painter.layout_no_wrap(
                    label.text.clone(),
                    FontId::proportional(16.0),
                    text_color,
                );
                let at = place_label(
                    Align2::CENTER_CENTER.anchor_size(pos, galley.size()),
                    &placed,
                );
                placed.push(at);
                painter.galley(at.min, galley, text_color);
            }
        }
    }
    view_buttons(ui, rect, camera);
    focus_ring(&painter);
    response
}

/// Buttons over the figure's lower right corner that turn and zoom the view a step at a time:
/// what a drag, a pinch or the arrow keys do, for a pointer that cannot drag or pinch (WCAG
/// 2.5.7 and 2.5.1: a tap each, 24 points square).
fn view_buttons(ui: &mut Ui, rect: egui::Rect, camera: &mut OrbitCamera) {
    const SIDE: f32 = 24.0;
    // As the keys step: ← and → as a drag would turn the view, 15° a press; zoom by 1.25.
    /// A button's face, its name, and what it does to the view.
    type ViewButton = (&'static str, &'static str, fn(&mut OrbitCamera));
    const BUTTONS: [ViewButton; 6] = [
        ("←", "Turn the view left", |c| c.step(1, 0, 15.0)),
        ("→", "Turn the view right", |c| c.step(-1, 0, 15.0)),
        ("↑", "Raise the eye", |c| c.step(0, 1, 15.0)),
        ("↓", "Lower the eye", |c| c.step(0, -1, 15.0)),
        ("+", "Zoom in", |c| c.zoom(1.25)),
        ("−", "Zoom out", |c| c.zoom(1.0 / 1.25)),
    ];
    // One row where it fits, two of three on a narrow figure.
    let per_row = if rect.width() >= 7.0 * SIDE { 6 } else { 3 };
    let rows = BUTTONS.len().div_ceil(per_row);
    let origin =
        rect.right_bottom() - Vec2::new(per_row as f32 * SIDE + 6.0, rows as f32 * SIDE + 6.0);
    for (i, (text, name, turn)) in BUTTONS.iter().enumerate() {
        let at = origin + Vec2::new((i % per_row) as f32 * SIDE, (i / per_row) as f32 * SIDE);
        let button = egui::Button::new(*text).min_size(Vec2::splat(SIDE));
        let pressed = ui
            .put(egui::Rect::from_min_size(at, Vec2::splat(SIDE)), button)
            .on_hover_text(*name)
            .accessible_name(*name)
            .clicked();
        if pressed {
            turn(camera);
            ui.ctx().request_repaint();
        }
    }
}

/// Where a label whose natural place is `want` goes so that it covers none of the labels
/// already `placed`: there, or moved down (then up) by whole label heights, up to three. Two
/// tips that coincide on screen (x₀ and x_r while turning about x) then read as two lines
/// instead of one smudge. When every place nearby is taken, the natural one is used.
fn place_label(want: egui::Rect, placed: &[egui::Rect]) -> egui::Rect {
    let step = want.height();
    [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0]
        .into_iter()
        .map(|k| want.translate(Vec2::new(0.0, k * step)))
        .find(|r| placed.iter().all(|p| !p.intersect(*r).is_positive()))
        .unwrap_or(want)
}

/// Lays out `figure` and `controls` side by side on wide screens, stacked on narrow ones. Both
/// get `state` in turn, so each may be a method of the lesson:
/// `figure_and_controls(ui, cx.narrow, self, Self::figure, Self::controls)`.
pub fn figure_and_controls<T: ?Sized>(
    ui: &mut Ui,
    narrow: bool,
    state: &mut T,
    figure: impl FnOnce(&mut T, &mut Ui),
    controls: impl FnOnce(&mut T, &mut Ui),
) {
    if narrow {
        figure(state, ui);
        ui.add_space(8.0);
        controls(state, ui);
    } else {
        ui.columns(2, |cols| {
            figure(state, &mut cols[0]);
            controls(state, &mut cols[1]);
        });
    }
}

/// Like [`figure_and_controls`], for a figure of a fixed `width` (a square 2D plot): on a wide
/// screen the figure takes `width` (at most half the row) and the controls all the rest, so no
/// empty band opens between a small figure and its text.
pub fn fixed_figure_and_controls<T: ?Sized>(
    ui: &mut Ui,
    narrow: bool,
    width: f32,
    state: &mut T,
    figure: impl FnOnce(&mut T, &mut Ui),
    controls: impl FnOnce(&mut T, &mut Ui),
) {
    if narrow {
        return figure_and_controls(ui, narrow, state, figure, controls);
    }
    // Twice the gap egui's `columns` leaves: the text then does not seem to touch the plot.
    let gap = 2.0 * ui.spacing().item_spacing.x;
    let width = width.min((ui.available_width() - gap) / 2.0);
    ui.horizontal_top(|ui| {
        ui.vertical(|ui| {
            ui.set_width(width);
            figure(state, ui);
        });
        ui.add_space(gap - ui.spacing().item_spacing.x);
        ui.vertical(|ui| {
            ui.set_width(ui.available_width());
            controls(state, ui);
        });
    });
}

/// A point of a figure as the renderer takes it: rotmath's `f64` vector in glam's `f32`.
#[must_use]
pub fn scene_point(v: rotmath::Vec3<f64>) -> glam::Vec3 {
    glam::Vec3::from(v.to_array().map(|c| c as f32))
}

#[cfg(test)]
mod tests {
    use super::place_label;
    use egui::{pos2, vec2, Rect};

    #[test]
    fn labels_on_the_same_tip_are_stacked_and_a_free_label_stays_put() {
        let at = |x, y| Rect::from_center_size(pos2(x, y), vec2(30.0, 20.0));
        let first = place_label(at(100.0, 100.0), &[]);
        assert_eq!(first, at(100.0, 100.0));
        // The same spot: one label height lower, touching but not covering.
        let second = place_label(at(100.0, 100.0), &[first]);
        assert_eq!(second, at(100.0, 120.0));
        assert!(!second.intersect(first).is_positive());
        // Below is taken too: above.
        let third = place_label(at(100.0, 100.0), &[first, second]);
        assert_eq!(third, at(100.0, 80.0));
        // Far from the others: where it was asked for.
        assert_eq!(
            place_label(at(300.0, 100.0), &[first, second]),
            at(300.0, 100.0)
        );
    }
}
