//! What one figure shows in one frame: the data a paint callback carries from the UI to the
//! renderer. A leaf module, so the callback and the renderer both use it without using each
//! other in a circle.

use crate::camera::OrbitCamera;
use crate::scene::Scene;

/// Identifies one 3D figure (a lesson may show several side by side).
pub type ViewId = u64;

/// One frame of one figure.
pub struct SceneCallback {
    pub view: ViewId,
    pub scene: Scene,
    pub camera: OrbitCamera,
    /// The figure's size in physical pixels (prepare is not told the rectangle).
    pub size_px: [u32; 2],
    /// The UI frame number (`egui::Context::cumulative_frame_nr`), so unused views are freed.
    pub frame: u64,
}
