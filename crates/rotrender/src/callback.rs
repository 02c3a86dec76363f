//! The figure inside an egui panel, through egui_wgpu's paint callback, as in egui's
//! `custom3d_wgpu` example: the renderer lives in the callback resources (created once);
//! `prepare` writes this frame's data and records the offscreen pass; `paint` only draws.

use crate::pipelines::best_sample_count;
use crate::renderer::SceneRenderer;
use crate::view::SceneCallback;
use egui_wgpu::wgpu;

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(slot) = resources.get_mut::<RendererSlot>() {
            let RendererSlot {
                target_format,
                adapter,
                renderer,
            } = slot;
            renderer
                .get_or_insert_with(|| {
                    SceneRenderer::new(device, *target_format, best_sample_count(adapter))
                })
                .prepare(device, queue, encoder, self);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = resources
            .get::<RendererSlot>()
            .and_then(|s| s.renderer.as_ref())
        {
            renderer.paint(self.view, pass);
        }
    }
}

/// Where the renderer lives in egui_wgpu's callback resources. It is made, its sample count
/// chosen and its pipelines compiled, on the first frame that shows a figure, not at start-up:
/// in a browser without a GPU every shader compiles on the CPU, the first lesson may have no
/// 3D figure at all, and even asking WebGL2 which formats take 4× MSAA was 3–4 ms of the
/// start.
struct RendererSlot {
    target_format: wgpu::TextureFormat,
    adapter: wgpu::Adapter,
    renderer: Option<SceneRenderer>,
}

/// Makes room for the figure renderer in egui_wgpu's callback resources, once; the
/// renderer itself is created by the first figure's `prepare`.
pub fn install(render_state: &egui_wgpu::RenderState) {
    let mut renderer = render_state.renderer.write();
    if renderer.callback_resources.get::<RendererSlot>().is_none() {
        renderer.callback_resources.insert(RendererSlot {
            target_format: render_state.target_format,
            adapter: render_state.adapter.clone(),
            renderer: None,
        });
    }
}
