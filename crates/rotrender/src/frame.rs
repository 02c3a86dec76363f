//! Per-frame lifetime: packing a [`Scene`] seen by an [`OrbitCamera`] into the bytes the
//! GPU reads. Pure (no device, no queue), so it is tested without a GPU.

use crate::camera::OrbitCamera;
use crate::mesh::Detail;
use crate::scene::{MeshKind, Scene};
use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Vec3};

/// The uniforms of one view, as `scene.wgsl`'s `Globals` lays them out.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub(crate) struct Globals {
    pub view_proj: [[f32; 4]; 4],
    pub light_dir: [f32; 4],
}

/// One mesh instance, as `scene.wgsl`'s `Instance` vertex attributes lay it out.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub(crate) struct InstanceRaw {
    pub model: [[f32; 4]; 4],
    /// Inverse transpose of the model's 3×3 part, so normals survive non-uniform scale.
    pub normal: [[f32; 4]; 3],
    pub color: [f32; 4],
}

/// One end of a line segment, as `scene.wgsl`'s `LineVertex` lays it out.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub(crate) struct LineVertex {
    pub position: [f32; 3],
    pub color: [f32; 4],
}

/// A contiguous run of instances of one mesh: one draw call.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Batch {
    pub mesh: MeshKind,
    pub detail: Detail,
    pub translucent: bool,
    pub range: std::ops::Range<u32>,
}

/// One view's frame, ready to upload. Kept per view and refilled every frame, so that once
/// warm, packing a frame allocates nothing.
#[derive(Debug, Default)]
pub(crate) struct FrameData {
    pub globals: Globals,
    /// Opaque instances first, then translucent; within each, grouped by mesh.
    pub instances: Vec<InstanceRaw>,
    /// Two vertices per line segment (a line list).
    pub lines: Vec<LineVertex>,
    pub batches: Vec<Batch>,
    order: Vec<usize>,
    /// Each scene instance's [`Detail`], by the scene's order.
    details: Vec<Detail>,
}

impl FrameData {
    /// Whether `self` draws exactly what `other` draws (the same uniforms, instances, lines and
    /// draw calls, compared bit for bit): then a figure's last picture can be shown again.
    #[must_use]
    pub fn draws_the_same_as(&self, other: &FrameData) -> bool {
        bytemuck::bytes_of(&self.globals) == bytemuck::bytes_of(&other.globals)
            && bytemuck::cast_slice::<_, u8>(&self.instances)
                == bytemuck::cast_slice::<_, u8>(&other.instances)
            && bytemuck::cast_slice::<_, u8>(&self.lines)
                == bytemuck::cast_slice::<_, u8>(&other.lines)
            && self.batches == other.batches
    }

    /// Replaces the contents with `scene` seen by `camera` in a `size` (pixels) target.
    /// The result depends only on the arguments; `self` only lends its allocations.
    pub fn pack(&mut self, scene: &Scene, camera: &OrbitCamera, size: [u32; 2]) {
        let aspect = size[0] as f32 / size[1] as f32;
        let eye_dir = (camera.eye() - Vec3::from(camera.target)).normalize_or_zero();
        // Light from over the viewer's shoulder and above: faces towards the viewer are lit.
        let light =
            (eye_dir + Vec3::new(0.0, 0.0, 0.9) + eye_dir.cross(Vec3::Z) * 0.4).normalize_or_zero();
        self.globals = Globals {
            view_proj: camera.view_proj(aspect).to_cols_array_2d(),
            light_dir: light.extend(0.0).to_array(),
        };

        // Each round mesh is cut as finely as its radius on screen needs: the radius is the
        // model's x scale (a sphere's or ring's radius, a shaft's or head's), times the focal
        // length in pixels over the depth of its centre.
        let focal_px = size[1] as f32 * 0.5 / (camera.fov_y * 0.5).tan();
        let eye = camera.eye();
        let forward = -eye_dir;
        self.details.clear();
        self.details.extend(scene.instances.iter().map(|inst| {
            let radius = inst.model.x_axis.truncate().length();
            let depth = (inst.model.w_axis.truncate() - eye).dot(forward).max(0.05);
            Detail::for_radius(inst.mesh, radius * focal_px / depth)
        }));

        // Opaque first (they fill the depth buffer), then translucent (blended over them).
        // Opaque instances are grouped by mesh and detail, so each group is one draw.
        // Translucent ones are grouped by mesh only: the sort is stable, so they blend in the
        // order the lesson added them (a joint sphere added after the unit sphere stays over
        // it), and a change of detail within the group starts a new draw.
        self.order.clear();
        self.order.extend(0..scene.instances.len());
        self.order.sort_by_key(|&i| {
            let inst = &scene.instances[i];
            let translucent = inst.color[3] < 1.0;
            let detail = if translucent {
                Detail::High
            } else {
                self.details[i]
            };
            (translucent, inst.mesh, detail)
        });
        self.instances.clear();
        self.batches.clear();
        for &i in &self.order {
            let inst = &scene.instances[i];
            let detail = self.details[i];
            let translucent = inst.color[3] < 1.0;
            let m3 = Mat3::from_mat4(inst.model);
            let normal = if m3.determinant().abs() > 1e-12 {
                m3.inverse().transpose()
            } else {
                m3
            };
            let index = self.instances.len() as u32;
            self.instances.push(InstanceRaw {
                model: inst.model.to_cols_array_2d(),
                normal: [
                    normal.x_axis.extend(0.0).to_array(),
                    normal.y_axis.extend(0.0).to_array(),
                    normal.z_axis.extend(0.0).to_array(),
                ],
                color: inst.color,
            });
            match self.batches.last_mut() {
                Some(b)
                    if b.mesh == inst.mesh
                        && b.detail == detail
                        && b.translucent == translucent =>
                {
                    b.range.end = index + 1;
                }
                _ => self.batches.push(Batch {
                    mesh: inst.mesh,
                    detail,
                    translucent,
                    range: index..index + 1,
                }),
            }
        }

        self.lines.clear();
        for line in &scene.lines {
            self.lines.push(LineVertex {
                position: line.from.to_array(),
                color: line.color,
            });
            self.lines.push(LineVertex {
                position: line.to.to_array(),
                color: line.color,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_scene_and_camera_draw_the_same_and_a_turned_camera_does_not() {
        let mut scene = Scene::default();
        scene.arrow(Vec3::ZERO, Vec3::X, 0.03, [1.0, 0.0, 0.0, 1.0]);
        let camera = OrbitCamera::default();
        let (mut a, mut b) = (FrameData::default(), FrameData::default());
        a.pack(&scene, &camera, [200, 100]);
        b.pack(&scene, &camera, [200, 100]);
        assert!(a.draws_the_same_as(&b));
        let mut turned = camera;
        turned.orbit(5.0, 0.0);
        b.pack(&scene, &turned, [200, 100]);
        assert!(!a.draws_the_same_as(&b));
        scene.arrow(Vec3::ZERO, Vec3::Y, 0.03, [0.0, 1.0, 0.0, 1.0]);
        b.pack(&scene, &camera, [200, 100]);
        assert!(!a.draws_the_same_as(&b));
    }
    use crate::scene::colors;

    fn packed(scene: &Scene) -> FrameData {
        let mut frame = FrameData::default();
        frame.pack(scene, &OrbitCamera::default(), [400, 300]);
        frame
    }

    fn assert_close(actual: &[f32], expected: &[f32]) {
        assert_eq!(actual.len(), expected.len());
        for (a, e) in actual.iter().zip(expected) {
            assert!(
                (a - e).abs() < 1e-5 * e.abs().max(1.0),
                "{actual:?} != {expected:?}"
            );
        }
    }

    #[test]
    fn an_arrow_along_x_packs_a_turned_shaft_and_head() {
        // Length 2, radius 0.1: the head is min(4.5 · 0.1, 0.45 · 2) = 0.45 long, the shaft
        // 1.55. The mesh axis +Z is turned onto +X (a quarter turn about +Y: x → −z).
        let mut scene = Scene::default();
        scene.arrow(
            Vec3::new(1.0, 2.0, 3.0),
            Vec3::new(3.0, 2.0, 3.0),
            0.1,
            colors::X,
        );
        let frame = packed(&scene);
        assert_eq!(frame.instances.len(), 2, "a shaft and a head");

        let shaft = &frame.instances[0]; // Cylinder sorts before Cone
        assert_close(
            shaft.model.as_flattened(),
            &along_x(0.1, 1.55, [1.0, 2.0, 3.0]),
        );
        // Inverse transpose of R·S is R·S⁻¹: the same turn, the scales inverted.
        assert_close(
            shaft.normal.as_flattened(),
            &along_x(1.0 / 0.1, 1.0 / 1.55, [0.0; 3])[..12],
        );
        assert_eq!(shaft.color, colors::X);

        let head = &frame.instances[1]; // radius 2.4 · 0.1, starts where the shaft ends
        assert_close(
            head.model.as_flattened(),
            &along_x(0.24, 0.45, [2.55, 2.0, 3.0]),
        );
        assert_eq!(head.color, colors::X);
    }

    /// By columns, the model of a mesh along +Z scaled to `radius` across and `length` along,
    /// turned onto +X (a quarter turn about +Y: x → −z, z → x) and moved to `origin`.
    fn along_x(radius: f32, length: f32, origin: [f32; 3]) -> [f32; 16] {
        let [x, y, z] = origin;
        [
            0.0, 0.0, -radius, 0.0, //
            0.0, radius, 0.0, 0.0, //
            length, 0.0, 0.0, 0.0, //
            x, y, z, 1.0,
        ]
    }

    #[test]
    fn n_arrows_give_two_instances_each_in_two_draws() {
        let mut scene = Scene::default();
        let n = 7;
        for i in 0..n {
            let tip = Vec3::new(1.0, i as f32, 0.5);
            scene.arrow(Vec3::ZERO, tip, 0.02, colors::AXES[i % 3]);
        }
        let frame = packed(&scene);
        assert_eq!(frame.instances.len(), 2 * n);
        let mesh = |k| Batch {
            mesh: k,
            detail: Detail::Low,
            translucent: false,
            range: 0..0,
        };
        let n = n as u32;
        assert_eq!(
            frame.batches,
            [
                Batch {
                    range: 0..n,
                    ..mesh(MeshKind::Cylinder)
                },
                Batch {
                    range: n..2 * n,
                    ..mesh(MeshKind::Cone)
                },
            ]
        );
        // Within a batch the lesson's order is kept: arrow i's shaft is instance i.
        for i in 0..n as usize {
            assert_eq!(frame.instances[i].color, colors::AXES[i % 3]);
        }
    }

    /// The default camera is 4.2 units from the target with a 38° field of view: in a target
    /// 300 pixels tall the focal length is 150 / tan 19° ≈ 435.6 px, so a sphere of radius
    /// 0.01 at the target has a radius of 1.04 px on screen (8 slices suffice, π √1.04 ≈ 3.2),
    /// one of 0.1 is 10.4 px (16 slices, π √10.4 ≈ 10.1) and the unit sphere 104 px (the
    /// finest, 32).
    #[test]
    fn each_instance_is_cut_as_finely_as_its_size_on_screen_needs() {
        let mut scene = Scene::default();
        scene.unit_sphere();
        scene.sphere(Vec3::ZERO, 0.1, colors::Y);
        scene.sphere(Vec3::ZERO, 0.01, colors::X);
        scene.sphere(Vec3::new(0.0, 0.0, 0.02), 0.01, colors::Z);
        let frame = packed(&scene);
        let opaque: Vec<(Detail, std::ops::Range<u32>)> = frame
            .batches
            .iter()
            .filter(|b| !b.translucent)
            .map(|b| (b.detail, b.range.clone()))
            .collect();
        assert_eq!(opaque, [(Detail::Low, 0..2), (Detail::Medium, 2..3)]);
        assert_eq!(frame.instances[2].color, colors::Y);
        let last = frame.batches.last().unwrap();
        assert!(last.translucent && last.detail == Detail::High);

        // Translucent instances of one mesh keep the lesson's order whatever their detail: a
        // small sphere added after the unit sphere is blended over it, in a draw of its own.
        let mut scene = Scene::default();
        scene.unit_sphere();
        scene.sphere(Vec3::X, 0.01, [0.9, 0.5, 0.1, 0.9]);
        let frame = packed(&scene);
        let order: Vec<(Detail, std::ops::Range<u32>)> = frame
            .batches
            .iter()
            .map(|b| (b.detail, b.range.clone()))
            .collect();
        assert_eq!(order, [(Detail::High, 0..1), (Detail::Low, 1..2)]);
        // The same sphere ten times farther away is ten times smaller on screen.
        let mut far = OrbitCamera::default();
        far.distance *= 10.0;
        let mut frame = FrameData::default();
        frame.pack(&scene, &far, [400, 300]);
        assert!(frame.batches.iter().all(|b| b.detail <= Detail::Medium));
    }

    #[test]
    fn translucent_instances_come_last_in_their_own_draw() {
        let mut scene = Scene::default();
        scene.unit_sphere(); // translucent, added first
        scene.sphere(Vec3::X, 0.1, colors::Y);
        let frame = packed(&scene);
        assert_eq!(frame.batches.len(), 2);
        assert!(!frame.batches[0].translucent && frame.batches[1].translucent);
        assert_eq!(frame.instances[0].color, colors::Y);
        assert!(frame.instances[1].color[3] < 1.0);
    }

    #[test]
    fn lines_become_a_line_list_and_globals_follow_the_camera() {
        let mut scene = Scene::default();
        scene.line(Vec3::ZERO, Vec3::X, colors::X);
        scene.line(Vec3::Y, Vec3::Z, colors::Z);
        let camera = OrbitCamera::default();
        let mut frame = FrameData::default();
        frame.pack(&scene, &camera, [400, 200]);
        assert_eq!(frame.lines.len(), 4);
        assert_eq!(frame.lines[2].position, [0.0, 1.0, 0.0]);
        assert_eq!(frame.lines[3].color, colors::Z);
        assert_eq!(
            frame.globals.view_proj,
            camera.view_proj(2.0).to_cols_array_2d()
        );
        let light = Vec3::from_slice(&frame.globals.light_dir[..3]);
        assert!((light.length() - 1.0).abs() < 1e-6 && frame.globals.light_dir[3] == 0.0);
        assert!(light.z > 0.0, "lit from above");

        // Packing again reuses the frame: nothing of the previous scene is left over.
        frame.pack(&Scene::default(), &camera, [400, 200]);
        assert!(frame.lines.is_empty() && frame.instances.is_empty() && frame.batches.is_empty());
    }
}
