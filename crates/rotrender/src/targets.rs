//! Size lifetime: the offscreen textures of one figure view, re-created only when the
//! figure's size in pixels changes, and freed with the view when it leaves the screen.

use crate::pipelines::{Pipelines, COLOR_FORMAT, DEPTH_FORMAT};
use egui_wgpu::wgpu;

/// Render targets of one view at one size.
pub(crate) struct Targets {
    pub size: [u32; 2],
    /// The multisampled colour drawn into; `None` without MSAA, where `resolve` is drawn into.
    pub msaa: Option<wgpu::TextureView>,
    /// The single-sampled colour the blit reads.
    pub resolve: wgpu::TextureView,
    pub depth: wgpu::TextureView,
    /// `resolve` and the sampler, bound for the blit.
    pub blit_group: wgpu::BindGroup,
}

impl Targets {
    pub fn new(device: &wgpu::Device, pipelines: &Pipelines, size: [u32; 2]) -> Self {
        let samples = pipelines.sample_count;
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label, format, sample_count, usage| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&Default::default())
        };
        let msaa = (samples > 1).then(|| {
            texture(
                "rotrender msaa colour",
                COLOR_FORMAT,
                samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
        });
        let resolve = texture(
            "rotrender colour",
            COLOR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let depth = texture(
            "rotrender depth",
            DEPTH_FORMAT,
            samples,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let blit_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rotrender blit"),
            layout: &pipelines.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&resolve),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&pipelines.sampler),
                },
            ],
        });
        Self {
            size,
            msaa,
            resolve,
            depth,
            blit_group,
        }
    }

    /// The attachment to draw into and, with MSAA, the texture it resolves to.
    pub fn color_attachment(&self) -> (&wgpu::TextureView, Option<&wgpu::TextureView>) {
        match &self.msaa {
            Some(msaa) => (msaa, Some(&self.resolve)),
            None => (&self.resolve, None),
        }
    }
}
