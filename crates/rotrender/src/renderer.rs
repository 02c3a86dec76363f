//! The renderer kept in egui_wgpu's callback resources: the device-lifetime [`Pipelines`]
//! plus, per figure on screen, its buffers and size-lifetime [`Targets`].

use crate::frame::{FrameData, Globals};
use crate::pipelines::Pipelines;
use crate::targets::Targets;
use crate::view::{SceneCallback, ViewId};
use egui_wgpu::wgpu;
use std::collections::HashMap;

/// A growable vertex buffer: re-created only when the data outgrows it (doubling), so a
/// steady scene writes into the same buffer every frame.
struct GrowBuffer {
    buffer: wgpu::Buffer,
    capacity: u64,
    label: &'static str,
}

impl GrowBuffer {
    fn new(device: &wgpu::Device, label: &'static str, capacity: u64) -> Self {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: capacity,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            buffer,
            capacity,
            label,
        }
    }

    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let needed = bytes.len() as u64;
        if needed > self.capacity {
            *self = Self::new(device, self.label, needed.next_power_of_two());
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
    }
}

/// Everything one figure on screen owns.
struct View {
    globals: wgpu::Buffer,
    globals_group: wgpu::BindGroup,
    instances: GrowBuffer,
    lines: GrowBuffer,
    /// `None` until the first frame tells the size.
    targets: Option<Targets>,
    /// The UI frame that last drew this view; views unused for a few frames are freed.
    last_frame: u64,
    /// This frame's packed data, kept so the next frame reuses its allocations.
    frame: FrameData,
    /// The frame drawn before, to tell whether anything changed.
    previous: FrameData,
    /// The background and size the targets last drew with; `None` when they hold no picture
    /// (new or resized).
    drawn: Option<([f32; 4], [u32; 2])>,
}

impl View {
    fn new(device: &wgpu::Device, pipelines: &Pipelines, frame: u64) -> Self {
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("rotrender globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let globals_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rotrender globals"),
            layout: &pipelines.globals_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });
        Self {
            globals,
            globals_group,
            instances: GrowBuffer::new(device, "rotrender instances", 64 * 1024),
            lines: GrowBuffer::new(device, "rotrender lines", 16 * 1024),
            targets: None,
            last_frame: frame,
            frame: FrameData::default(),
            previous: FrameData::default(),
            drawn: None,
        }
    }

    /// Records the offscreen 3D pass: opaque meshes, then lines, then translucent meshes.
    fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        pipelines: &Pipelines,
        background: [f32; 4],
    ) {
        let Some(targets) = &self.targets else {
            return;
        };
        let [r, g, b, a] = background.map(f64::from);
        let (attachment, resolve_target) = targets.color_attachment();
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("rotrender scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: attachment,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &targets.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.globals_group, &[]);
        let draw_batches = |pass: &mut wgpu::RenderPass, translucent: bool| {
            for batch in self
                .frame
                .batches
                .iter()
                .filter(|b| b.translucent == translucent)
            {
                let mesh = &pipelines.meshes[&(batch.mesh, batch.detail)];
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_vertex_buffer(1, self.instances.buffer.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, batch.range.clone());
            }
        };
        pass.set_pipeline(&pipelines.mesh);
        draw_batches(&mut pass, false);
        let line_vertices = self.frame.lines.len() as u32;
        if line_vertices > 0 {
            pass.set_pipeline(&pipelines.line);
            pass.set_vertex_buffer(0, self.lines.buffer.slice(..));
            pass.draw(0..line_vertices, 0..1);
        }
        pass.set_pipeline(&pipelines.translucent);
        draw_batches(&mut pass, true);
    }
}

/// Draws [`SceneCallback`]s: created once (by the first figure) in egui_wgpu's callback
/// resources; [`SceneRenderer::prepare`] renders a figure offscreen, [`SceneRenderer::paint`]
/// blits it.
pub(crate) struct SceneRenderer {
    pipelines: Pipelines,
    views: HashMap<ViewId, View>,
    newest_frame: u64,
}

impl SceneRenderer {
    /// See [`Pipelines::new`].
    pub fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        sample_count: u32,
    ) -> Self {
        Self {
            pipelines: Pipelines::new(device, target_format, sample_count),
            views: HashMap::new(),
            newest_frame: 0,
        }
    }

    /// Writes this frame's data for the callback's view and records its offscreen pass
    /// into `encoder`. Creates the view's buffers the first time, its targets on resize.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        callback: &SceneCallback,
    ) {
        let size = callback.size_px.map(|s| s.clamp(1, 8192));
        let frame = callback.frame;
        // Free the targets of figures no longer on screen (a lesson change, say): each large
        // view holds tens of MB of multisampled colour and depth.
        if frame > self.newest_frame {
            self.newest_frame = frame;
            self.views.retain(|_, v| v.last_frame + 2 >= frame);
        }
        let pipelines = &self.pipelines;
        let view = self
            .views
            .entry(callback.view)
            .or_insert_with(|| View::new(device, pipelines, frame));
        view.last_frame = frame;
        if view.targets.as_ref().map(|t| t.size) != Some(size) {
            view.targets = Some(Targets::new(device, pipelines, size));
            view.drawn = None;
        }

        std::mem::swap(&mut view.frame, &mut view.previous);
        view.frame.pack(&callback.scene, &callback.camera, size);
        // egui repaints on hover, typing and animation elsewhere on the page: when this figure's
        // content did not change, its targets still hold the picture and paint blits it again.
        let background = callback.scene.background;
        if view.drawn == Some((background, size)) && view.frame.draws_the_same_as(&view.previous) {
            return;
        }
        queue.write_buffer(&view.globals, 0, bytemuck::bytes_of(&view.frame.globals));
        view.instances
            .write(device, queue, bytemuck::cast_slice(&view.frame.instances));
        view.lines
            .write(device, queue, bytemuck::cast_slice(&view.frame.lines));
        view.record(encoder, pipelines, background);
        view.drawn = Some((background, size));
    }

    /// Blits the prepared figure of `view` into egui's pass (egui has set the viewport to
    /// the figure's rectangle).
    pub fn paint(&self, view: ViewId, pass: &mut wgpu::RenderPass<'static>) {
        let Some(targets) = self.views.get(&view).and_then(|v| v.targets.as_ref()) else {
            return;
        };
        pass.set_pipeline(&self.pipelines.blit);
        pass.set_bind_group(0, &targets.blit_group, &[]);
        pass.draw(0..3, 0..1);
    }
}
