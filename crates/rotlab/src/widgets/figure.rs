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
/// ```ignore
/// Figure::new(scene, "3D view of the rotated basis vectors").max_height(460.0).show(ui, &mut self.camera);
/// ```
#[must_use = "call .show(ui, camera)"]
pub struct Figure<'a> {
    scene: Scene,
    description: &'a str,
    max_height: f32,
}

impl<'a> Figure<'a> {
    /// `description` is the figure's accessible name.
    pub fn new(scene: Scene, description: &'a str) -> Self {
        Self {
            scene,
            description,
            max_height: 460.0,
        }
    }

    /// The tallest the figure may be (points); it is 4:3 below that.
    pub fn max_height(mut self, max_height: f32) -> Self {
        self.max_height = max_height;
        self
    }

    pub fn show(self, ui: &mut Ui, camera: &mut OrbitCamera) -> Response {
        let w = ui.available_width().max(120.0);
        let size = Vec2::new(w, (w * 0.75).min(self.max_height).max(160.0));
        show_figure(ui, camera, self.scene, size, self.description)
    }
}

fn show_figure(
    ui: &mut Ui,
    camera: &mut OrbitCamera,
    mut scene: Scene,
    size: Vec2,
    description: &str,
) -> Response {
    let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
    let response = response
        .on_hover_text("Drag to turn the view, scroll or pinch to zoom, double-click to reset");
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Figure, true, description));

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
        let target = camera.target;
        *camera = OrbitCamera {
            target,
            ..OrbitCamera::default()
        };
    }

    let painter = ui.painter_at(rect);
    if !gpu_available(ui.ctx()) {
        painter.rect_filled(rect, 6.0, ui.visuals().extreme_bg_color);
        painter.text(
            rect.center(),
            Align2::CENTER_CENTER,
            "3D figures need a GPU (WebGPU, WebGL2 or Vulkan),\nand none could be started here.",
            FontId::proportional(15.0),
            ui.visuals().warn_fg_color,
        );
        return response;
    }

    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        (rect.width() * ppp).round() as u32,
        (rect.height() * ppp).round() as u32,
    ];
    // The labels are painted by egui, not the GPU: move them out instead of copying.
    let labels = std::mem::take(&mut scene.labels);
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
                let galley = painter.layout_no_wrap(
                    label.text.clone(),
                    FontId::proportional(16.0),
                    color32(label.color),
                );
                let at = place_label(
                    Align2::CENTER_CENTER.anchor_size(pos, galley.size()),
                    &placed,
                );
                placed.push(at);
                painter.galley(at.min, galley, color32(label.color));
            }
        }
    }
    response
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
