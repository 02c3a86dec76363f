//! Renders the app offscreen, without a window: `rotlab render` (handouts, PNGs), and the
//! frames `rotlab-bench` times (crates/bench). Uses the same `RotlabApp` and the same renderer
//! as the window, through egui_wgpu's `Renderer`, so the pixels are the app's.

use crate::app::{RotlabApp, StartOptions};
use egui_wgpu::wgpu;
use std::time::{Duration, Instant};

/// CPU time of one frame, split into egui's work and the 3D figures' work.
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameTimes {
    /// Building the UI (lesson code included) and tessellating it.
    pub egui: Duration,
    /// Uploading egui's buffers and preparing the 3D figures (instances, uniforms, passes).
    pub prepare: Duration,
    /// Submitting and waiting for the GPU; on lavapipe this is CPU rasterization.
    pub gpu: Duration,
}

impl FrameTimes {
    #[must_use]
    pub fn total(&self) -> Duration {
        self.egui + self.prepare + self.gpu
    }
}

/// An app rendering into an offscreen texture.
pub struct Headless {
    render_state: egui_wgpu::RenderState,
    ctx: egui::Context,
    pub app: RotlabApp,
    size_px: [u32; 2],
    pixels_per_point: f32,
    target: wgpu::Texture,
}

impl Headless {
    /// Starts a GPU device (honouring `WGPU_BACKEND`), and the app at `link`: a lesson id, or a
    /// link as [`crate::link`] reads it. A link that names no lesson, or that the app could
    /// not follow in full, is an error (a handout must show what the link says).
    ///
    /// `predictable`: egui_wgpu's predictable texture filtering, as the image tests use (so a
    /// `rotlab render` PNG matches them); otherwise the same options as the native window.
    pub fn new(
        link: &str,
        size_points: [u32; 2],
        dark: bool,
        predictable: bool,
    ) -> Result<Self, String> {
        let setup = egui_wgpu::WgpuSetup::without_display_handle();
        let instance = pollster::block_on(setup.new_instance());
        let config = egui_wgpu::WgpuConfiguration {
            wgpu_setup: setup,
            ..Default::default()
        };
        let render_state = pollster::block_on(egui_wgpu::RenderState::create(
            &config,
            &instance,
            None,
            if predictable {
                egui_wgpu::RendererOptions::PREDICTABLE
            } else {
                egui_wgpu::RendererOptions::default()
            },
        ))
        .map_err(|e| format!("could not start a GPU device for offscreen rendering: {e}"))?;
        let lesson = crate::link::split(crate::link::fragment_of(link)).id;
        if !RotlabApp::lesson_ids().contains(&lesson) {
            return Err(format!(
                "unknown lesson '{lesson}'; lessons are: {}",
                RotlabApp::lesson_ids().join(", ")
            ));
        }
        let mut app = RotlabApp::new(
            Some(&render_state),
            StartOptions {
                link: Some(link.to_owned()),
                dark,
                ..Default::default()
            },
        );
        if let Some(notice) = app.notice() {
            return Err(format!("the link could not be followed in full: {notice}"));
        }
        let pixels_per_point = 1.0;
        let size_px = size_points;
        let target = render_state
            .device
            .create_texture(&wgpu::TextureDescriptor {
                label: Some("rotlab headless frame"),
                size: wgpu::Extent3d {
                    width: size_px[0],
                    height: size_px[1],
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: render_state.target_format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
        let ctx = egui::Context::default();
        crate::fonts::install(&ctx);
        app.apply_style(&ctx);
        Ok(Self {
            render_state,
            ctx,
            app,
            size_px,
            pixels_per_point,
            target,
        })
    }

    /// The adapter in use, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) on Vulkan".
    #[must_use]
    pub fn adapter(&self) -> String {
        let info = self.render_state.adapter.get_info();
        format!("{} on {:?}", info.name, info.backend)
    }

    /// Runs one frame of the app and draws it.
    pub fn frame(&mut self) -> Result<FrameTimes, String> {
        self.frame_with(Vec::new(), |ui, app| app.show(ui), |_| {})
    }

    /// Runs one frame with `events` as its input, built by `build` (the app's own is
    /// `app.show(ui)`), and draws what it painted after `shapes` has seen it (and maybe
    /// changed it): what a measurement needs to draw something else or to count what was drawn.
    pub fn frame_with(
        &mut self,
        events: Vec<egui::Event>,
        mut build: impl FnMut(&mut egui::Ui, &mut RotlabApp),
        shapes: impl FnOnce(&mut Vec<egui::epaint::ClippedShape>),
    ) -> Result<FrameTimes, String> {
        let t0 = Instant::now();
        let size =
            egui::vec2(self.size_px[0] as f32, self.size_px[1] as f32) / self.pixels_per_point;
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
            events,
            ..Default::default()
        };
        let app = &mut self.app;
        let mut output = self.ctx.run_ui(input, |ui| build(ui, app));
        shapes(&mut output.shapes);
        let primitives = self
            .ctx
            .tessellate(std::mem::take(&mut output.shapes), self.pixels_per_point);
        let t1 = Instant::now();

        let rs = &self.render_state;
        let mut renderer = rs.renderer.write();
        for (id, deltas) in output.textures_delta.set.drain() {
            for delta in &deltas {
                renderer.update_texture(&rs.device, &rs.queue, id, delta);
            }
        }
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: self.size_px,
            pixels_per_point: self.pixels_per_point,
        };
        let mut encoder = rs.device.create_command_encoder(&Default::default());
        let user =
            renderer.update_buffers(&rs.device, &rs.queue, &mut encoder, &primitives, &screen);
        let view = self.target.create_view(&Default::default());
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("rotlab headless egui"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    ..Default::default()
                })
                .forget_lifetime();
            renderer.render(&mut pass, &primitives, &screen);
        }
        for id in output.textures_delta.free.drain() {
            renderer.free_texture(&id);
        }
        drop(renderer);
        let t2 = Instant::now();
        let submission = rs
            .queue
            .submit(user.into_iter().chain(Some(encoder.finish())));
        rs.device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(submission),
                timeout: Some(Duration::from_secs(30)),
            })
            .map_err(|e| format!("the GPU did not finish the frame: {e}"))?;
        let t3 = Instant::now();
        Ok(FrameTimes {
            egui: t1 - t0,
            prepare: t2 - t1,
            gpu: t3 - t2,
        })
    }

    /// Runs a few frames (egui lays out over two) and reads the last one back as RGBA.
    pub fn render_image(&mut self) -> Result<image::RgbaImage, String> {
        self.render_frames(3)
    }

    /// Runs `frames` frames (at least one) and reads the last one back as RGBA.
    pub fn render_frames(&mut self, frames: usize) -> Result<image::RgbaImage, String> {
        for _ in 0..frames.max(1) {
            self.frame()?;
        }
        self.read_back()
    }

    fn read_back(&self) -> Result<image::RgbaImage, String> {
        let rs = &self.render_state;
        let [w, h] = self.size_px;
        let mut pixels = rotrender::read_texture_rgba(&rs.device, &rs.queue, &self.target)?;
        // A window is opaque whatever alpha egui leaves behind, and so is the saved image.
        for px in pixels.chunks_exact_mut(4) {
            px[3] = 255;
        }
        image::RgbaImage::from_raw(w, h, pixels).ok_or_else(|| "bad image size".to_owned())
    }
}
