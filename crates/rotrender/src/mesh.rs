//! Meshes built in code, once, at start-up: no downloaded assets.

use crate::scene::MeshKind;
use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use std::f32::consts::{PI, TAU};

/// One mesh vertex: position, normal and a colour that multiplies the instance colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct MeshVertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub color: [f32; 4],
}

/// An indexed triangle list.
#[derive(Clone, Debug, Default)]
pub struct MeshData {
    pub vertices: Vec<MeshVertex>,
    pub indices: Vec<u32>,
}

const WHITE: [f32; 4] = [1.0; 4];

impl MeshData {
    fn push(&mut self, position: Vec3, normal: Vec3, color: [f32; 4]) -> u32 {
        let index = self.vertices.len() as u32;
        self.vertices.push(MeshVertex {
            position: position.to_array(),
            normal: normal.normalize_or_zero().to_array(),
            color,
        });
        index
    }

    /// A flat-shaded triangle (its own three vertices), wound anticlockwise seen from outside.
    fn flat_triangle(&mut self, a: Vec3, b: Vec3, c: Vec3, color: [f32; 4]) {
        let n = (b - a).cross(c - a);
        let i = self.push(a, n, color);
        self.push(b, n, color);
        self.push(c, n, color);
        self.indices.extend_from_slice(&[i, i + 1, i + 2]);
    }

    fn flat_quad(&mut self, a: Vec3, b: Vec3, c: Vec3, d: Vec3, color: [f32; 4]) {
        self.flat_triangle(a, b, c, color);
        self.flat_triangle(a, c, d, color);
    }

    /// A smooth surface over a (rows + 1) × (cols + 1) grid of vertices, `vertex(r, c)` giving
    /// each one's position and normal, row by row; two triangles per cell.
    fn grid(rows: u32, cols: u32, vertex: impl Fn(u32, u32) -> (Vec3, Vec3)) -> MeshData {
        let mut m = MeshData::default();
        for r in 0..=rows {
            for c in 0..=cols {
                let (position, normal) = vertex(r, c);
                m.push(position, normal, WHITE);
            }
        }
        let row = cols + 1;
        for r in 0..rows {
            for c in 0..cols {
                let a = r * row + c;
                let b = a + row;
                m.indices.extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
            }
        }
        m
    }

    /// An axis-aligned box, flat shaded.
    fn cuboid(&mut self, center: Vec3, half: Vec3, color: [f32; 4]) {
        let p = |sx: f32, sy: f32, sz: f32| center + half * Vec3::new(sx, sy, sz);
        let (a, b, c, d) = (
            p(-1., -1., -1.),
            p(1., -1., -1.),
            p(1., 1., -1.),
            p(-1., 1., -1.),
        );
        let (e, f, g, h) = (
            p(-1., -1., 1.),
            p(1., -1., 1.),
            p(1., 1., 1.),
            p(-1., 1., 1.),
        );
        self.flat_quad(a, d, c, b, color); // bottom
        self.flat_quad(e, f, g, h, color); // top
        self.flat_quad(a, b, f, e, color); // -y
        self.flat_quad(c, d, h, g, color); // +y
        self.flat_quad(b, c, g, f, color); // +x
        self.flat_quad(d, a, e, h, color); // -x
    }
}

/// How finely a round mesh is cut: chosen per instance from its radius on screen, so a joint
/// sphere a few pixels across is not drawn with the thousand triangles of a globe. On a
/// software rasterizer the cost of a figure follows its triangle count.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Detail {
    Low,
    Medium,
    High,
}

impl Detail {
    pub const ALL: [Detail; 3] = [Detail::Low, Detail::Medium, Detail::High];

    /// The coarsest level at which `kind`'s largest circle, `radius_px` pixels on screen,
    /// strays from the true circle by at most half a pixel. A chord of a circle of radius r
    /// cut into n segments lies r (1 − cos(π/n)) ≈ π² r / (2 n²) inside it, so n ≥ π √r.
    /// Meshes with a single level (the quad, the aircraft) are always [`Detail::High`].
    #[must_use]
    pub fn for_radius(kind: MeshKind, radius_px: f32) -> Detail {
        let needed = PI * radius_px.max(0.0).sqrt();
        Detail::ALL
            .into_iter()
            .find(|&d| segments(kind, d).is_some_and(|n| n as f32 >= needed))
            .unwrap_or(Detail::High)
    }
}

/// Segments around `kind`'s largest circle at `detail` (for a torus, around its ring);
/// `None` for meshes that have one level only.
#[must_use]
pub(crate) fn segments(kind: MeshKind, detail: Detail) -> Option<u32> {
    let [low, medium, high] = match kind {
        // The high levels are the counts used before levels existed, so large figures look
        // as they did.
        MeshKind::Cylinder | MeshKind::Cone => [8, 16, 20],
        MeshKind::Sphere => [8, 16, 32],
        MeshKind::Torus => [24, 48, 96],
        MeshKind::Quad | MeshKind::Aircraft => return None,
    };
    Some(match detail {
        Detail::Low => low,
        Detail::Medium => medium,
        Detail::High => high,
    })
}

/// `kind`'s mesh at `detail` (see [`segments`]).
#[must_use]
pub(crate) fn build(kind: MeshKind, detail: Detail) -> MeshData {
    let n = segments(kind, detail).unwrap_or(0);
    match kind {
        MeshKind::Cylinder => cylinder(n),
        MeshKind::Cone => cone(n),
        // Stacks about half the slices: square-ish cells at the equator.
        MeshKind::Sphere => sphere(n, n / 2 + 2),
        // The tube is 0.035 of the ring's radius: an eighth of the ring's segments round it
        // (at least six) keep it as smooth as the ring.
        MeshKind::Torus => torus(0.035, n, (n / 8).max(6)),
        MeshKind::Quad => quad(),
        MeshKind::Aircraft => aircraft(),
    }
}

/// Cylinder of radius 1 from z = 0 to z = 1, with caps.
#[must_use]
pub fn cylinder(segments: u32) -> MeshData {
    let mut m = MeshData::default();
    for i in 0..=segments {
        let a = TAU * i as f32 / segments as f32;
        let n = Vec3::new(a.cos(), a.sin(), 0.0);
        m.push(n, n, WHITE);
        m.push(n + Vec3::Z, n, WHITE);
    }
    for i in 0..segments {
        let k = 2 * i;
        m.indices
            .extend_from_slice(&[k, k + 2, k + 1, k + 1, k + 2, k + 3]);
    }
    for (z, normal) in [(0.0, -Vec3::Z), (1.0, Vec3::Z)] {
        let center = m.push(Vec3::new(0.0, 0.0, z), normal, WHITE);
        let first = m.vertices.len() as u32;
        for i in 0..segments {
            let a = TAU * i as f32 / segments as f32;
            m.push(Vec3::new(a.cos(), a.sin(), z), normal, WHITE);
        }
        for i in 0..segments {
            let (p, q) = (first + i, first + (i + 1) % segments);
            if z == 0.0 {
                m.indices.extend_from_slice(&[center, q, p]);
            } else {
                m.indices.extend_from_slice(&[center, p, q]);
            }
        }
    }
    m
}

/// Cone with a base of radius 1 at z = 0 and its tip at z = 1.
#[must_use]
pub fn cone(segments: u32) -> MeshData {
    let mut m = MeshData::default();
    for i in 0..segments {
        let a0 = TAU * i as f32 / segments as f32;
        let a1 = TAU * (i + 1) as f32 / segments as f32;
        let am = 0.5 * (a0 + a1);
        let rim = |a: f32| Vec3::new(a.cos(), a.sin(), 0.0);
        // Slant normal: (cos a, sin a, 1) for a cone of height 1 and radius 1.
        let n = |a: f32| Vec3::new(a.cos(), a.sin(), 1.0);
        let p = m.push(rim(a0), n(a0), WHITE);
        m.push(rim(a1), n(a1), WHITE);
        m.push(Vec3::Z, n(am), WHITE);
        m.indices.extend_from_slice(&[p, p + 1, p + 2]);
        let c = m.push(Vec3::ZERO, -Vec3::Z, WHITE);
        m.push(rim(a1), -Vec3::Z, WHITE);
        m.push(rim(a0), -Vec3::Z, WHITE);
        m.indices.extend_from_slice(&[c, c + 1, c + 2]);
    }
    m
}

/// UV sphere of radius 1 centred at the origin.
#[must_use]
pub fn sphere(slices: u32, stacks: u32) -> MeshData {
    MeshData::grid(stacks, slices, |j, i| {
        let v = PI * j as f32 / stacks as f32;
        let u = TAU * i as f32 / slices as f32;
        let p = Vec3::new(v.sin() * u.cos(), v.sin() * u.sin(), v.cos());
        (p, p)
    })
}

/// Torus in the XY plane (its axis is Z), major radius 1, tube radius `minor`.
#[must_use]
pub fn torus(minor: f32, rings: u32, sides: u32) -> MeshData {
    MeshData::grid(rings, sides, |i, j| {
        let u = TAU * i as f32 / rings as f32;
        let center = Vec3::new(u.cos(), u.sin(), 0.0);
        let v = TAU * j as f32 / sides as f32;
        let n = center * v.cos() + Vec3::Z * v.sin();
        (center + minor * n, n)
    })
}

/// Square from (−1, −1, 0) to (1, 1, 0), normal +Z.
#[must_use]
pub fn quad() -> MeshData {
    let mut m = MeshData::default();
    m.flat_quad(
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(-1.0, 1.0, 0.0),
        WHITE,
    );
    m
}

/// Colours of the aircraft's parts, in sRGB.
pub mod aircraft_colors {
    pub const FUSELAGE: [f32; 4] = [0.86, 0.87, 0.90, 1.0];
    pub const WING: [f32; 4] = [0.58, 0.63, 0.72, 1.0];
    /// The nose is bright yellow so "where the aircraft points" is never in doubt.
    pub const NOSE: [f32; 4] = [0.98, 0.80, 0.10, 1.0];
    /// The canopy sits on top (+z): it shows which way is up.
    pub const CANOPY: [f32; 4] = [0.16, 0.22, 0.36, 1.0];
    /// The fin stands up at the tail: orange.
    pub const FIN: [f32; 4] = [0.93, 0.46, 0.16, 1.0];
}

/// A low-poly aircraft about 2 units long, in its body frame as the essay puts it:
/// nose along +y (forward), wings along x (right wing at +x), canopy and fin up (+z).
/// So a turn about z is yaw, about x pitch, about y roll.
#[must_use]
pub fn aircraft() -> MeshData {
    use aircraft_colors::*;
    let mut m = MeshData::default();
    // Fuselage: an octagonal prism from y = −0.9 to y = 0.55, then a tapered nose to y = 1.0.
    let sides = 8;
    let ring = |y: f32, r: f32, i: u32| {
        let a = TAU * (i as f32 + 0.5) / sides as f32;
        Vec3::new(r * a.cos(), y, r * a.sin() * 0.85)
    };
    for i in 0..sides {
        let j = (i + 1) % sides;
        // Body: tail end is narrower.
        m.flat_quad(
            ring(-0.9, 0.07, i),
            ring(-0.9, 0.07, j),
            ring(0.55, 0.15, j),
            ring(0.55, 0.15, i),
            FUSELAGE,
        );
        // Nose cone to a point.
        m.flat_triangle(
            ring(0.55, 0.15, i),
            ring(0.55, 0.15, j),
            Vec3::new(0.0, 1.0, 0.0),
            NOSE,
        );
        // Close the tail.
        m.flat_triangle(
            ring(-0.9, 0.07, j),
            ring(-0.9, 0.07, i),
            Vec3::new(0.0, -0.9, 0.0),
            FUSELAGE,
        );
    }
    // Main wing: swept, flat, along x.
    let t = 0.018;
    for side in [-1.0f32, 1.0] {
        let root_front = Vec3::new(0.0, 0.25, 0.0);
        let root_back = Vec3::new(0.0, -0.2, 0.0);
        let tip_front = Vec3::new(side * 1.0, -0.12, 0.0);
        let tip_back = Vec3::new(side * 1.0, -0.32, 0.0);
        wing_slab(
            &mut m,
            [root_front, tip_front, tip_back, root_back],
            t,
            side,
            WING,
        );
        // Tail plane.
        let r_f = Vec3::new(0.0, -0.62, 0.02);
        let r_b = Vec3::new(0.0, -0.9, 0.02);
        let t_f = Vec3::new(side * 0.38, -0.8, 0.02);
        let t_b = Vec3::new(side * 0.38, -0.92, 0.02);
        wing_slab(&mut m, [r_f, t_f, t_b, r_b], t, side, WING);
    }
    // Vertical fin at the tail, standing up.
    let fin = [
        Vec3::new(0.0, -0.6, 0.06),
        Vec3::new(0.0, -0.86, 0.42),
        Vec3::new(0.0, -0.98, 0.42),
        Vec3::new(0.0, -0.92, 0.06),
    ];
    let off = Vec3::new(t, 0.0, 0.0);
    m.flat_quad(fin[0] + off, fin[3] + off, fin[2] + off, fin[1] + off, FIN);
    m.flat_quad(fin[0] - off, fin[1] - off, fin[2] - off, fin[3] - off, FIN);
    m.flat_quad(fin[1] - off, fin[1] + off, fin[2] + off, fin[2] - off, FIN);
    // Canopy on top, towards the nose.
    m.cuboid(
        Vec3::new(0.0, 0.32, 0.13),
        Vec3::new(0.06, 0.16, 0.045),
        CANOPY,
    );
    m
}

/// A thin slab from a quad outline in the z = const plane (thickness `t`), wound so that
/// both faces point outwards whichever side (`side` = ±1) of the body it is on.
fn wing_slab(m: &mut MeshData, q: [Vec3; 4], t: f32, side: f32, color: [f32; 4]) {
    let up = Vec3::new(0.0, 0.0, t);
    let [a, b, c, d] = q;
    if side > 0.0 {
        m.flat_quad(a + up, d + up, c + up, b + up, color);
        m.flat_quad(a - up, b - up, c - up, d - up, color);
    } else {
        m.flat_quad(a + up, b + up, c + up, d + up, color);
        m.flat_quad(a - up, d - up, c - up, b - up, color);
    }
    for (p, q) in [(a, b), (b, c), (c, d), (d, a)] {
        m.flat_quad(p - up, q - up, q + up, p + up, color);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(mesh: &MeshData) {
        assert!(!mesh.indices.is_empty());
        assert_eq!(mesh.indices.len() % 3, 0);
        assert!(mesh
            .indices
            .iter()
            .all(|&i| (i as usize) < mesh.vertices.len()));
        assert!(mesh
            .vertices
            .iter()
            .all(|v| v.position.iter().all(|c| c.is_finite())));
    }

    #[test]
    fn every_mesh_is_well_formed() {
        for mesh in [
            cylinder(16),
            cone(16),
            sphere(16, 8),
            torus(0.05, 32, 8),
            quad(),
            aircraft(),
        ] {
            check(&mesh);
        }
    }

    /// The chosen level keeps every chord within half a pixel of the true circle (the exact
    /// sagitta r (1 − cos(π/n)), not the π √r estimate the choice uses), and the level below
    /// it would not; past the finest level the finest is used.
    #[test]
    fn the_chosen_detail_is_the_coarsest_within_half_a_pixel() {
        let sagitta = |r: f32, n: u32| r * (1.0 - (PI / n as f32).cos());
        for kind in [
            MeshKind::Cylinder,
            MeshKind::Cone,
            MeshKind::Sphere,
            MeshKind::Torus,
        ] {
            for tenth in 1..20_000 {
                let r = tenth as f32 / 10.0;
                let detail = Detail::for_radius(kind, r);
                let n = segments(kind, detail).unwrap();
                if detail != Detail::High {
                    assert!(sagitta(r, n) <= 0.5, "{kind:?} r = {r} px: {n} segments");
                }
                if let Some(coarser) = Detail::ALL.into_iter().rev().find(|&d| d < detail) {
                    let m = segments(kind, coarser).unwrap();
                    // The estimate is within 2 % of the exact sagitta at these counts.
                    assert!(sagitta(r, m) > 0.49, "{kind:?} r = {r} px: {m} would do");
                }
            }
        }
        assert_eq!(Detail::for_radius(MeshKind::Sphere, 2.0), Detail::Low);
        assert_eq!(Detail::for_radius(MeshKind::Sphere, 150.0), Detail::High);
        assert_eq!(Detail::for_radius(MeshKind::Torus, 150.0), Detail::Medium);
        assert_eq!(Detail::for_radius(MeshKind::Aircraft, 1.0), Detail::High);
        assert_eq!(segments(MeshKind::Quad, Detail::Low), None);
    }

    #[test]
    fn every_level_is_well_formed_and_finer_levels_have_more_triangles() {
        for kind in MeshKind::ALL {
            let counts: Vec<usize> = Detail::ALL
                .into_iter()
                .map(|d| {
                    let mesh = build(kind, d);
                    check(&mesh);
                    mesh.indices.len()
                })
                .collect();
            if segments(kind, Detail::High).is_some() {
                assert!(
                    counts.windows(2).all(|w| w[0] < w[1]),
                    "{kind:?}: {counts:?}"
                );
            }
        }
        // The finest levels are the counts used before levels existed.
        assert_eq!(
            build(MeshKind::Sphere, Detail::High).indices.len(),
            32 * 18 * 6
        );
        assert_eq!(
            build(MeshKind::Torus, Detail::High).indices.len(),
            96 * 12 * 6
        );
    }

    #[test]
    fn aircraft_points_along_y_with_the_fin_up() {
        let a = aircraft();
        let nose = a
            .vertices
            .iter()
            .map(|v| v.position[1])
            .fold(f32::MIN, f32::max);
        let top = a
            .vertices
            .iter()
            .map(|v| v.position[2])
            .fold(f32::MIN, f32::max);
        let span = a
            .vertices
            .iter()
            .map(|v| v.position[0].abs())
            .fold(0.0, f32::max);
        assert!((nose - 1.0).abs() < 1e-6, "nose at +y");
        assert!(top > 0.4, "fin stands up along +z");
        assert!((span - 1.0).abs() < 0.05, "wings span x");
    }

    /// Outward winding: for a closed convex mesh the signed volume is positive.
    #[test]
    fn sphere_and_cylinder_are_wound_outwards() {
        for mesh in [sphere(16, 8), cylinder(16), cone(16)] {
            let vol: f32 = mesh
                .indices
                .chunks_exact(3)
                .map(|t| {
                    let p = |i: u32| Vec3::from(mesh.vertices[i as usize].position);
                    p(t[0]).dot(p(t[1]).cross(p(t[2])))
                })
                .sum();
            assert!(vol > 0.0);
        }
    }
}
