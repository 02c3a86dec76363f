//! Device lifetime: shaders, pipelines, the blit sampler and the meshes, created once by
//! the first frame that shows a figure and kept for as long as the app runs.

use crate::frame::{InstanceRaw, LineVertex};
use crate::mesh::{self, Detail, MeshData, MeshVertex};
use crate::scene::MeshKind;
use egui_wgpu::wgpu;
use std::collections::HashMap;
use wgpu::util::DeviceExt;

// The WGSL stays in the workspace's shaders/ (the project's layout keeps every shader there,
// docs/decisions.md); this crate is its only user, so nothing is published (publish = false).
const SCENE_WGSL: &str = include_str!("../../../shaders/scene.wgsl");
const BLIT_WGSL: &str = include_str!("../../../shaders/blit.wgsl");

/// Every WGSL file the renderer includes, by file name (the shader test checks them all).
pub const SHADERS: [(&str, &str); 2] = [("scene.wgsl", SCENE_WGSL), ("blit.wgsl", BLIT_WGSL)];

/// Offscreen colour format. Not sRGB: the shaders write gamma-space colours like egui does.
pub(crate) const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The figures' MSAA sample count: 4 on a GPU that can multisample [`COLOR_FORMAT`] and
/// [`DEPTH_FORMAT`] 4×, 1 on a software rasterizer (lavapipe, SwiftShader, WARP: adapter type
/// CPU), where 4× made a figure's frame about 1.5–2× slower for smoother edges
/// (docs/decisions.md). `ROTLAB_MSAA=1` or `=4` chooses, e.g. to see or test the other path.
#[must_use]
pub(crate) fn best_sample_count(adapter: &wgpu::Adapter) -> u32 {
    let info = adapter.get_info();
    sample_count_for(
        info.device_type,
        |f| {
            adapter
                .get_texture_format_features(f)
                .flags
                .sample_count_supported(4)
        },
        requested_sample_count(),
    )
}

/// `ROTLAB_MSAA` when it is 1 or 4 (natively; the browser has no environment).
fn requested_sample_count() -> Option<u32> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        match std::env::var("ROTLAB_MSAA").ok()?.trim() {
            "1" => Some(1),
            "4" => Some(4),
            _ => None,
        }
    }
    #[cfg(target_arch = "wasm32")]
    {
        None
    }
}

/// The choice itself: `requested` if the adapter can do it, else 4 on GPUs that can, else 1.
fn sample_count_for(
    device_type: wgpu::DeviceType,
    supports_4x: impl Fn(wgpu::TextureFormat) -> bool,
    requested: Option<u32>,
) -> u32 {
    let can_4x = supports_4x(COLOR_FORMAT) && supports_4x(DEPTH_FORMAT);
    match requested {
        Some(4) if can_4x => 4,
        Some(_) => 1,
        None if can_4x && device_type != wgpu::DeviceType::Cpu => 4,
        None => 1,
    }
}

/// One uploaded mesh.
pub(crate) struct GpuMesh {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
}

/// What differs between the three pipelines that draw into the offscreen target; they
/// share the shader module, the layout, the formats and the sample count.
struct ScenePipelineDesc<'a> {
    label: &'a str,
    vs_entry: &'a str,
    fs_entry: &'a str,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    topology: wgpu::PrimitiveTopology,
    cull_mode: Option<wgpu::Face>,
    blend: Option<wgpu::BlendState>,
    /// Translucent surfaces test depth but do not write it, so what is behind them shows.
    depth_write: bool,
}

/// The device-lifetime half of the renderer: nothing here depends on a figure or its size.
pub(crate) struct Pipelines {
    pub mesh: wgpu::RenderPipeline,
    pub translucent: wgpu::RenderPipeline,
    pub line: wgpu::RenderPipeline,
    pub blit: wgpu::RenderPipeline,
    pub globals_layout: wgpu::BindGroupLayout,
    pub blit_layout: wgpu::BindGroupLayout,
    pub sampler: wgpu::Sampler,
    /// Every mesh at every [`Detail`] it has.
    pub meshes: HashMap<(MeshKind, Detail), GpuMesh>,
    pub sample_count: u32,
}

impl Pipelines {
    /// `target_format`: the format of the pass the figure is finally blitted into (egui's).
    /// `sample_count`: from [`best_sample_count`].
    pub fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        sample_count: u32,
    ) -> Self {
        let scene_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("rotrender scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(SCENE_WGSL.into()),
        });
        let globals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("rotrender globals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let scene_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("rotrender scene layout"),
            bind_group_layouts: &[Some(&globals_layout)],
            immediate_size: 0,
        });

        let mesh_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4];
        let instance_attrs = wgpu::vertex_attr_array![
            3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4,
            7 => Float32x4, 8 => Float32x4, 9 => Float32x4, 10 => Float32x4
        ];
        let line_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4];
        let mesh_buffers = [
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<MeshVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &mesh_attrs,
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<InstanceRaw>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &instance_attrs,
            }),
        ];
        let line_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<LineVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &line_attrs,
        })];

        let scene_pipeline = |desc: ScenePipelineDesc| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(desc.label),
                layout: Some(&scene_layout),
                vertex: wgpu::VertexState {
                    module: &scene_module,
                    entry_point: Some(desc.vs_entry),
                    compilation_options: Default::default(),
                    buffers: desc.buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology: desc.topology,
                    cull_mode: desc.cull_mode,
                    front_face: wgpu::FrontFace::Ccw,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(desc.depth_write),
                    depth_compare: Some(wgpu::CompareFunction::LessEqual),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: sample_count,
                    mask: !0,
                    alpha_to_coverage_enabled: false,
                },
                fragment: Some(wgpu::FragmentState {
                    module: &scene_module,
                    entry_point: Some(desc.fs_entry),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: COLOR_FORMAT,
                        blend: desc.blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let mesh = scene_pipeline(ScenePipelineDesc {
            label: "rotrender opaque meshes",
            vs_entry: "vs_mesh",
            fs_entry: "fs_mesh",
            buffers: &mesh_buffers,
            topology: wgpu::PrimitiveTopology::TriangleList,
            cull_mode: None,
            blend: None,
            depth_write: true,
        });
        let translucent = scene_pipeline(ScenePipelineDesc {
            label: "rotrender translucent meshes",
            vs_entry: "vs_mesh",
            fs_entry: "fs_mesh",
            buffers: &mesh_buffers,
            topology: wgpu::PrimitiveTopology::TriangleList,
            // Back faces culled: a translucent sphere blends its near half only, once.
            cull_mode: Some(wgpu::Face::Back),
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            depth_write: false,
        });
        let line = scene_pipeline(ScenePipelineDesc {
            label: "rotrender lines",
            vs_entry: "vs_line",
            fs_entry: "fs_line",
            buffers: &line_buffers,
            topology: wgpu::PrimitiveTopology::LineList,
            cull_mode: None,
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            depth_write: true,
        });

        let (blit, blit_layout) = blit_pipeline(device, target_format);
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("rotrender blit sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });

        let meshes = MeshKind::ALL
            .into_iter()
            .flat_map(|kind| {
                let details: &[Detail] = if mesh::segments(kind, Detail::High).is_some() {
                    &Detail::ALL
                } else {
                    &[Detail::High]
                };
                details.iter().map(move |&d| (kind, d))
            })
            .map(|(kind, detail)| ((kind, detail), upload(device, &mesh::build(kind, detail))))
            .collect();

        Self {
            mesh,
            translucent,
            line,
            blit,
            globals_layout,
            blit_layout,
            sampler,
            meshes,
            sample_count,
        }
    }
}

/// The pipeline that copies a finished figure into egui's pass, and its bind group layout
/// (the figure's texture and a sampler).
fn blit_pipeline(
    device: &wgpu::Device,
    target_format: wgpu::TextureFormat,
) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout) {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("rotrender blit.wgsl"),
        source: wgpu::ShaderSource::Wgsl(BLIT_WGSL.into()),
    });
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("rotrender blit"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("rotrender blit layout"),
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("rotrender blit"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_blit"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        // egui's pass has neither depth nor multisampling.
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_blit"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: target_format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    });
    (pipeline, layout)
}

fn upload(device: &wgpu::Device, data: &MeshData) -> GpuMesh {
    let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("rotrender mesh"),
        contents: bytemuck::cast_slice(&data.vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
    let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("rotrender mesh"),
        contents: bytemuck::cast_slice(&data.indices),
        usage: wgpu::BufferUsages::INDEX,
    });
    GpuMesh {
        vertices,
        indices,
        index_count: data.indices.len() as u32,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn software_rasterizers_draw_figures_without_msaa() {
        let yes = |_| true;
        let no = |_| false;
        use wgpu::DeviceType::*;
        assert_eq!(sample_count_for(DiscreteGpu, yes, None), 4);
        assert_eq!(sample_count_for(IntegratedGpu, yes, None), 4);
        assert_eq!(sample_count_for(Cpu, yes, None), 1);
        assert_eq!(sample_count_for(DiscreteGpu, no, None), 1);
        assert_eq!(sample_count_for(Cpu, yes, Some(4)), 4);
        assert_eq!(sample_count_for(DiscreteGpu, yes, Some(1)), 1);
        assert_eq!(
            sample_count_for(Cpu, no, Some(4)),
            1,
            "never more than the adapter can"
        );
    }
}
