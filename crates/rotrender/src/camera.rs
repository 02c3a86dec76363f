//! The orbit camera: it circles a target point with world +Z up (the essay's convention:
//! x right, y forward, z up).

use glam::{Mat4, Vec3, Vec4Swizzles};
use serde::{Deserialize, Serialize};

/// A camera orbiting `target` at `distance`, at azimuth `yaw` (radians, from +X towards +Y)
/// and elevation `pitch` (radians above the XY plane).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OrbitCamera {
    pub yaw: f32,
    pub pitch: f32,
    pub distance: f32,
    pub target: [f32; 3],
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Default for OrbitCamera {
    /// Looks at the origin from the front right, slightly above: x points to the lower
    /// right, y away to the upper right, z up, so all three axes read clearly.
    fn default() -> Self {
        Self {
            yaw: (-62.0f32).to_radians(),
            pitch: 24.0f32.to_radians(),
            distance: 4.2,
            target: [0.0, 0.0, 0.0],
            fov_y: 38.0f32.to_radians(),
        }
    }
}

/// The steepest elevation allowed: just short of the pole, where "up" would be undefined.
const MAX_PITCH: f32 = 1.54;

impl OrbitCamera {
    /// A default camera at another distance.
    #[must_use]
    pub fn with_distance(distance: f32) -> Self {
        Self {
            distance,
            ..Self::default()
        }
    }

    /// The eye position in world space.
    #[must_use]
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        Vec3::from(self.target) + self.distance * Vec3::new(cp * cy, cp * sy, sp)
    }

    /// Projection × view, for wgpu's clip space (depth 0..1, right-handed world).
    #[must_use]
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        let view =
            glam::camera::rh::view::look_at_mat4(self.eye(), Vec3::from(self.target), Vec3::Z);
        let proj = glam::camera::rh::proj::directx::perspective(self.fov_y, aspect, 0.05, 100.0);
        proj * view
    }

    /// Turns the camera by whole steps of `step_deg` degrees, as the arrow keys do: `yaw_steps`
    /// as a drag to the left (+) or right (−) would, `pitch_steps` raising (+) or lowering (−)
    /// the eye. An angle that moves first snaps to a multiple of the step, so steps land on
    /// round values (15°, 30°, …) whatever a drag left; the elevation stays short of the poles.
    ///
    /// ```
    /// # use rotrender::OrbitCamera;
    /// let mut camera = OrbitCamera { yaw: 31f32.to_radians(), ..OrbitCamera::default() };
    /// camera.step(1, 0, 15.0);
    /// assert!((camera.yaw.to_degrees() - 45.0).abs() < 1e-4);
    /// ```
    pub fn step(&mut self, yaw_steps: i32, pitch_steps: i32, step_deg: f32) {
        if !(step_deg.is_finite() && step_deg > 0.0) {
            return;
        }
        let snap = |rad: f32, steps: i32| {
            ((rad.to_degrees() / step_deg).round() + steps as f32) * step_deg
        };
        if yaw_steps != 0 {
            self.yaw = snap(self.yaw, yaw_steps)
                .to_radians()
                .rem_euclid(std::f32::consts::TAU);
        }
        if pitch_steps != 0 {
            self.pitch = snap(self.pitch, pitch_steps)
                .to_radians()
                .clamp(-MAX_PITCH, MAX_PITCH);
        }
    }

    /// Turns the camera by a drag of `dx`, `dy` (in points): 0.01 rad per point.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        if !(dx.is_finite() && dy.is_finite()) {
            return;
        }
        self.yaw = (self.yaw - dx * 0.01).rem_euclid(std::f32::consts::TAU);
        self.pitch = (self.pitch + dy * 0.01).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// Zooms by `factor` (> 1 moves closer), keeping the distance within sane bounds.
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(1.2, 30.0);
        }
    }

    /// Projects a world point to pixel coordinates inside a `width` × `height` viewport
    /// (origin top left). `None` when the point is behind the camera.
    #[must_use]
    pub fn project(&self, point: Vec3, width: f32, height: f32) -> Option<[f32; 2]> {
        let clip = self.view_proj(width / height) * point.extend(1.0);
        if clip.w <= 1e-6 {
            return None;
        }
        let ndc = clip.xyz() / clip.w;
        Some([(ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height])
    }

    /// The point of the unit sphere at the origin under the pixel `pointer` of a `width` ×
    /// `height` viewport (origin top left): the front intersection of the view ray or, when the
    /// ray misses, the ray's closest point to the centre pushed onto the sphere. `None` for a
    /// degenerate ray. (For dragging a handle on a sphere.)
    #[must_use]
    pub fn unproject_to_unit_sphere(
        &self,
        pointer: [f32; 2],
        width: f32,
        height: f32,
    ) -> Option<Vec3> {
        let inv = self.view_proj(width / height).inverse();
        let x = pointer[0] / width * 2.0 - 1.0;
        let y = 1.0 - pointer[1] / height * 2.0;
        let near = inv.project_point3(Vec3::new(x, y, 0.0));
        let far = inv.project_point3(Vec3::new(x, y, 1.0));
        let d = (far - near).normalize_or_zero();
        if d == Vec3::ZERO || !near.is_finite() {
            return None;
        }
        let b = near.dot(d);
        let c = near.length_squared() - 1.0;
        let disc = b * b - c;
        let p = if disc >= 0.0 {
            near + d * (-b - disc.sqrt())
        } else {
            near - d * b
        };
        let p = p.normalize_or_zero();
        (p != Vec3::ZERO).then_some(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_land_on_multiples_of_the_step_and_stop_short_of_the_pole() {
        let deg = |rad: f32| rad.to_degrees();
        let mut camera = OrbitCamera::default(); // yaw −62°, pitch 24°
        camera.step(-1, 1, 15.0);
        // −62° snaps to −60°, one step right: −75°, that is 285°; 24° snaps to 30°, up: 45°.
        assert!(
            (deg(camera.yaw) - 285.0).abs() < 1e-3,
            "{}",
            deg(camera.yaw)
        );
        assert!(
            (deg(camera.pitch) - 45.0).abs() < 1e-3,
            "{}",
            deg(camera.pitch)
        );
        camera.step(0, 10, 15.0);
        assert_eq!(camera.pitch, MAX_PITCH);
        camera.step(0, -20, 15.0);
        assert_eq!(camera.pitch, -MAX_PITCH);
        let pitch = camera.pitch;
        camera.step(1, 0, 15.0);
        assert_eq!(
            camera.pitch, pitch,
            "a turn left or right leaves the elevation"
        );
        let before = camera;
        camera.step(1, 1, f32::NAN);
        camera.step(1, 1, 0.0);
        assert_eq!(camera, before, "a step that is no number changes nothing");
    }

    #[test]
    fn the_centre_of_the_view_picks_the_front_of_the_sphere() {
        let cam = OrbitCamera::default();
        let p = cam
            .unproject_to_unit_sphere([100.0, 50.0], 200.0, 100.0)
            .unwrap();
        // The front point faces the camera: it is the unit vector towards the eye.
        let eye = cam
            .view_proj(2.0)
            .inverse()
            .project_point3(Vec3::new(0.0, 0.0, 0.0));
        assert!((p.length() - 1.0).abs() < 1e-5);
        assert!(p.dot(eye.normalize()) > 0.999, "{p:?} vs {eye:?}");
    }

    #[test]
    fn target_projects_to_the_centre() {
        let cam = OrbitCamera::default();
        let p = cam.project(Vec3::ZERO, 200.0, 100.0).unwrap();
        assert!(
            (p[0] - 100.0).abs() < 1e-3 && (p[1] - 50.0).abs() < 1e-3,
            "{p:?}"
        );
    }

    #[test]
    fn up_is_up_on_screen() {
        let cam = OrbitCamera::default();
        let origin = cam.project(Vec3::ZERO, 100.0, 100.0).unwrap();
        let up = cam.project(Vec3::Z, 100.0, 100.0).unwrap();
        assert!(up[1] < origin[1], "world +Z must appear above the origin");
    }

    #[test]
    fn x_points_right_and_y_away() {
        let cam = OrbitCamera::default();
        let o = cam.project(Vec3::ZERO, 100.0, 100.0).unwrap();
        let x = cam.project(Vec3::X, 100.0, 100.0).unwrap();
        let y = cam.project(Vec3::Y, 100.0, 100.0).unwrap();
        assert!(
            x[1] > o[1],
            "x comes towards the viewer, drawn below the origin"
        );
        assert!(y[0] > o[0], "y goes away to the right");
        // Right-handed: x × y = z, so seen from above (z towards the eye) x turns to y anticlockwise.
        let cross = (x[0] - o[0]) * (o[1] - y[1]) - (o[1] - x[1]) * (y[0] - o[0]);
        assert!(cross > 0.0);
    }

    #[test]
    fn bad_input_keeps_a_sane_camera() {
        let mut cam = OrbitCamera::default();
        cam.orbit(f32::NAN, 1.0);
        cam.zoom(f32::INFINITY);
        cam.zoom(0.0);
        cam.orbit(0.0, 1e9);
        assert!(cam.pitch <= MAX_PITCH && cam.distance.is_finite() && cam.yaw.is_finite());
    }
}
