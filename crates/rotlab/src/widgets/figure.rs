//! The 3D figure as a widget, and the one layout every figure lesson uses: figure beside its
//! controls on a wide screen, stacked on a phone.

use egui::{Align2, FontId, Response, Sense, Ui, Vec2};
use rotrender::{OrbitCamera, Scene, SceneCallback};

use super::colour::color32;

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
    for label in &labels {
        if let Some([x, y]) = camera.project(label.position, rect.width(), rect.height()) {
            let pos = rect.min + Vec2::new(x, y);
            if rect.shrink(4.0).contains(pos) {
                painter.text(
                    pos,
                    Align2::CENTER_CENTER,
                    &label.text,
                    FontId::proportional(16.0),
                    color32(label.color),
                );
            }
        }
    }
    response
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
