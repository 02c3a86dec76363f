//! Renders the app offscreen, without a window: `rotlab render` (handouts, PNGs) and
//! `rotlab bench-frames` (the frame-time harness). Uses the same `RotlabApp` and the same
//! renderer as the window, through egui_wgpu's `Renderer`, so the pixels are the app's.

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

/// A frame with the app's shell and no lesson code: what `bench-frames` measures lessons
/// against (the floor of egui on this machine, measured in the same run).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Floor {
    /// The top bar and the 230-point side panel, as the app lays them out, and one short label.
    Shell,
    /// The shell around a page of plain paragraphs of this many characters (`bench-frames`
    /// takes the longest lesson's count).
    TextPage(usize),
}

impl Floor {
    fn show(&self, ui: &mut egui::Ui) {
        egui::Panel::top("floor-top").show(ui, |ui| {
            ui.label(egui::RichText::new("rotlab").strong().size(18.0));
        });
        egui::Panel::left("floor-side")
            .resizable(false)
            .exact_size(230.0)
            .show(ui, |ui| {
                ui.label("lessons");
            });
        egui::CentralPanel::default().show(ui, |ui| match self {
            Floor::Shell => {
                ui.label("A short label.");
            }
            Floor::TextPage(chars) => {
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| {
                        let sentence = "A rotation turns every vector about one axis through the                                         origin, keeping lengths and angles. ";
                        let mut left = *chars;
                        while left > 0 {
                            let n = left.min(480);
                            let paragraph: String = sentence.chars().cycle().take(n).collect();
                            ui.label(paragraph);
                            left -= n;
                        }
                    });
            }
        });
    }
}

/// An app rendering into an offscreen texture.
pub struct Headless {
    render_state: egui_wgpu::RenderState,
    ctx: egui::Context,
    pub app: RotlabApp,
    /// Draw this instead of the app (`bench-frames`' floors).
    floor: Option<Floor>,
    size_px: [u32; 2],
    pixels_per_point: f32,
    target: wgpu::Texture,
    /// Characters of text egui laid out in the last frame (every galley, shown or clipped).
    text_chars: usize,
    /// 3D figures (paint callbacks) in the last frame.
    figures: usize,
    /// Where the pointer is, for the next frame (`None`: not over the window).
    pub pointer: Option<egui::Pos2>,
    /// Drop the 3D figures' paint callbacks before drawing: the same frame with the figures'
    /// rectangles left empty (`bench-frames --idle-pair`'s "figure off-screen" side).
    pub drop_figures: bool,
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
            floor: None,
            size_px,
            pixels_per_point,
            target,
            text_chars: 0,
            figures: 0,
            pointer: None,
            drop_figures: false,
        })
    }

    /// The same device and target, drawing `floor` instead of the app.
    pub fn floor(floor: Floor, size_points: [u32; 2]) -> Result<Self, String> {
        let mut h = Self::new(RotlabApp::lesson_ids()[0], size_points, false, false)?;
        h.floor = Some(floor);
        Ok(h)
    }

    /// Characters of text laid out in the last frame.
    #[must_use]
    pub fn text_chars(&self) -> usize {
        self.text_chars
    }

    /// 3D figures the last frame showed (counted before [`Self::drop_figures`] removes them).
    #[must_use]
    pub fn figures(&self) -> usize {
        self.figures
    }

    /// The adapter in use, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) on Vulkan".
    #[must_use]
    pub fn adapter(&self) -> String {
        let info = self.render_state.adapter.get_info();
        format!("{} on {:?}", info.name, info.backend)
    }

    /// Runs one frame of the app and draws it.
    pub fn frame(&mut self) -> Result<FrameTimes, String> {
        let t0 = Instant::now();
        let size =
            egui::vec2(self.size_px[0] as f32, self.size_px[1] as f32) / self.pixels_per_point;
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
            events: self
                .pointer
                .map(egui::Event::PointerMoved)
                .into_iter()
                .collect(),
            ..Default::default()
        };
        let (app, floor) = (&mut self.app, &self.floor);
        let mut output = self.ctx.run_ui(input, |ui| match floor {
            Some(floor) => floor.show(ui),
            None => app.show(ui),
        });
        self.text_chars = output.shapes.iter().map(|c| text_chars(&c.shape)).sum();
        let is_figure =
            |c: &egui::epaint::ClippedShape| matches!(c.shape, egui::Shape::Callback(_));
        self.figures = output.shapes.iter().filter(|c| is_figure(c)).count();
        if self.drop_figures {
            output.shapes.retain(|c| !is_figure(c));
        }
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

fn text_chars(shape: &egui::Shape) -> usize {
    match shape {
        egui::Shape::Text(t) => t.galley.text().chars().count(),
        egui::Shape::Vec(shapes) => shapes.iter().map(text_chars).sum(),
        _ => 0,
    }
}

/// Summary statistics of a series of frame times, in milliseconds.
#[derive(Clone, Copy, Debug)]
pub struct Stats {
    pub median_ms: f64,
    pub p95_ms: f64,
}

/// Median and 95th percentile of `samples`.
#[must_use]
pub fn stats(samples: &[Duration]) -> Stats {
    let mut ms: Vec<f64> = samples.iter().map(|d| d.as_secs_f64() * 1e3).collect();
    ms.sort_by(f64::total_cmp);
    let pick = |q: f64| {
        if ms.is_empty() {
            0.0
        } else {
            ms[((ms.len() - 1) as f64 * q).round() as usize]
        }
    };
    Stats {
        median_ms: pick(0.5),
        p95_ms: pick(0.95),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_known_samples() {
        let s: Vec<Duration> = (1..=100).map(Duration::from_millis).collect();
        let st = stats(&s);
        assert!((st.median_ms - 50.0).abs() <= 1.0, "{st:?}");
        assert!((st.p95_ms - 95.0).abs() <= 1.0, "{st:?}");
    }
}
