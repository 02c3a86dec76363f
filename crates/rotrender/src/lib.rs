//! rotrender: draws rotlab's 3D figures with wgpu.
//!
//! A lesson describes what to show as a [`Scene`] (arrows, axis triads, grids, planes, a
//! translucent sphere, thick polylines, gimbal rings, an aircraft) seen by an
//! [`OrbitCamera`], and hands both to egui as a [`SceneCallback`] (after [`install`]).
//! egui's render pass has no depth buffer or MSAA, so each figure is rendered offscreen
//! with both, then blitted into egui's pass.
//! Conventions: world +Z is up; x red, y green, z blue ([`colors`]).
//!
//! Modules follow resource lifetimes: `pipelines` (created once per device), `targets`
//! (per figure, re-created on resize), `frame` (packed every frame, pure), `renderer`
//! (ties them together), `callback` (egui_wgpu's hooks). Names are re-exported here.

mod callback;
mod camera;
mod frame;
mod mesh;
mod pipelines;
mod readback;
mod renderer;
mod scene;
mod targets;
mod view;

pub use callback::install;
pub use camera::OrbitCamera;
pub use pipelines::SHADERS;
pub use readback::read_texture_rgba;
pub use scene::{colors, Instance, Label, Line, MeshKind, Scene, ARROW_RADIUS};
pub use view::{SceneCallback, ViewId};
