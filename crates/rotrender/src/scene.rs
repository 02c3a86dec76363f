//! What to draw, in world coordinates. Lessons build a [`Scene`] every frame; the
//! renderer turns it into instance data without allocating GPU resources.

use glam::{Mat3, Mat4, Quat, Vec3};

/// sRGB colours shared by the whole app: x red, y green, z blue, everywhere.
///
/// Every colour here keeps WCAG's 3:1 for graphical objects (1.4.11) on the light scene at full
/// light (the face of an arrow turned to the light, the lightest it is drawn). On the dark
/// scene the worst face is the one turned away, drawn [`DARKEST_SHADE`](colors::DARKEST_SHADE)
/// as bright: [`Scene::instance`] draws every opaque mark lighter there, just enough
/// ([`visible_on`](colors::visible_on)), as dark themes do.
pub mod colors {
    pub const X: [f32; 4] = [0.89, 0.16, 0.17, 1.0];
    pub const Y: [f32; 4] = [0.15, 0.62, 0.21, 1.0];
    pub const Z: [f32; 4] = [0.15, 0.38, 0.92, 1.0];
    pub const AXES: [[f32; 4]; 3] = [X, Y, Z];
    /// Unrotated reference axes: the same hues, greyed (pale ones vanish on the light scene).
    pub const X_FAINT: [f32; 4] = [0.73, 0.47, 0.47, 1.0];
    pub const Y_FAINT: [f32; 4] = [0.42, 0.58, 0.43, 1.0];
    pub const Z_FAINT: [f32; 4] = [0.46, 0.54, 0.73, 1.0];
    pub const AXES_FAINT: [[f32; 4]; 3] = [X_FAINT, Y_FAINT, Z_FAINT];
    /// A vector being transformed (the essay's "point vector").
    pub const VECTOR: [f32; 4] = [0.78, 0.30, 0.85, 1.0];
    pub const VECTOR_RESULT: [f32; 4] = [0.80, 0.46, 0.08, 1.0];

    /// WCAG 2's relative luminance of an sRGB colour (0 black, 1 white; alpha ignored).
    #[must_use]
    pub fn luminance(c: [f32; 4]) -> f32 {
        let channel = |s: f32| {
            if s <= 0.04045 {
                s / 12.92
            } else {
                ((s + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * channel(c[0]) + 0.7152 * channel(c[1]) + 0.0722 * channel(c[2])
    }

    /// WCAG 2's contrast ratio of two opaque colours: (L1 + 0.05) / (L2 + 0.05), 1 to 21.
    #[must_use]
    pub fn contrast(a: [f32; 4], b: [f32; 4]) -> f32 {
        let (la, lb) = (luminance(a), luminance(b));
        (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
    }

    /// How bright the face of a mesh turned away from the light is drawn, at the least, as a
    /// fraction of its colour (shaders/scene.wgsl: `0.65 + 0.4 × max(n·l, 0)`, at most 1).
    pub const DARKEST_SHADE: f32 = 0.65;

    /// `c` as a mark of a figure on `background`: [`with_contrast`] 3:1, WCAG's ratio for
    /// graphical objects, with a little to spare, on its worst-lit face: fully lit on a light
    /// background, at [`DARKEST_SHADE`] on a dark one.
    ///
    /// ```
    /// use rotrender::colors::{contrast, visible_on, X};
    /// let white = [1.0; 4];
    /// let yellow = visible_on([1.0, 0.9, 0.0, 1.0], white);
    /// assert!(contrast(yellow, white) >= 3.0);
    /// assert_eq!(visible_on(X, white), X);
    /// ```
    #[must_use]
    pub fn visible_on(c: [f32; 4], background: [f32; 4]) -> [f32; 4] {
        let shade = if luminance(background) > 0.18 {
            1.0
        } else {
            DARKEST_SHADE
        };
        shaded_with_contrast(c, background, 3.1, shade)
    }

    /// `c` with at least `wanted`:1 on `background`: the same hue, mixed toward black on a light
    /// background (toward white on a dark one) in 32 steps, stopping at the first that has it.
    /// A colour that has it already comes back unchanged; alpha is kept, both taken as opaque.
    #[must_use]
    pub fn with_contrast(c: [f32; 4], background: [f32; 4], wanted: f32) -> [f32; 4] {
        shaded_with_contrast(c, background, wanted, 1.0)
    }

    /// [`with_contrast`], where the colour is drawn `shade` as bright (a lit face's fraction).
    fn shaded_with_contrast(
        c: [f32; 4],
        background: [f32; 4],
        wanted: f32,
        shade: f32,
    ) -> [f32; 4] {
        let toward = if luminance(background) > 0.18 {
            0.0
        } else {
            1.0
        };
        (0..=32)
            .map(|step| {
                let t = step as f32 / 32.0;
                let mix = |v: f32| v + (toward - v) * t;
                [mix(c[0]), mix(c[1]), mix(c[2]), c[3]]
            })
            .find(|&m| contrast(m.map(|v| v * shade), background) >= wanted)
            .unwrap_or([toward, toward, toward, c[3]])
    }
}

/// The meshes a scene can instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MeshKind {
    Cylinder,
    Cone,
    Sphere,
    Torus,
    Quad,
    Aircraft,
}

impl MeshKind {
    pub const ALL: [MeshKind; 6] = [
        MeshKind::Cylinder,
        MeshKind::Cone,
        MeshKind::Sphere,
        MeshKind::Torus,
        MeshKind::Quad,
        MeshKind::Aircraft,
    ];
}

/// One instance of a mesh: a model matrix and a colour (alpha < 1 draws it translucent).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    pub mesh: MeshKind,
    pub model: Mat4,
    pub color: [f32; 4],
}

/// A coloured line segment (grids, tick marks).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    pub from: Vec3,
    pub to: Vec3,
    pub color: [f32; 4],
}

/// Text to draw at a world position (drawn by the UI on top of the figure, so it stays crisp).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub position: Vec3,
    pub text: String,
    pub color: [f32; 4],
}

/// Everything one 3D figure shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub background: [f32; 4],
    pub instances: Vec<Instance>,
    pub lines: Vec<Line>,
    pub labels: Vec<Label>,
}

impl Default for Scene {
    fn default() -> Self {
        Self::new([0.97, 0.97, 0.98, 1.0])
    }
}

/// Radius of an arrow's shaft relative to the default scale of a unit basis vector.
pub const ARROW_RADIUS: f32 = 0.025;

impl Scene {
    #[must_use]
    pub fn new(background: [f32; 4]) -> Self {
        Self {
            background,
            instances: Vec::new(),
            lines: Vec::new(),
            labels: Vec::new(),
        }
    }

    /// A light or dark background, to match the UI theme.
    #[must_use]
    pub fn themed(dark: bool) -> Self {
        if dark {
            Self::new([0.11, 0.12, 0.14, 1.0])
        } else {
            Self::default()
        }
    }

    /// [`themed`](Self::themed), with the ground grid and the fixed world axes (faint, with
    /// `labels`, `length` long) that most figures start from.
    #[must_use]
    pub fn with_world_axes(dark: bool, length: f32, labels: [&str; 3]) -> Self {
        let mut scene = Self::themed(dark);
        scene.ground_grid(1.5, 0.25);
        scene.axis_triad(
            Vec3::ZERO,
            Mat3::IDENTITY,
            length,
            colors::AXES_FAINT,
            labels,
        );
        scene
    }

    #[must_use]
    pub fn is_dark(&self) -> bool {
        self.background[0] < 0.5
    }

    /// Adds one mesh. An opaque mark (an arrow, a point, a ring, a path) keeps 3:1 on the
    /// background ([`colors::visible_on`]); translucent fills and the aircraft, whose colours
    /// are its own, are drawn as given.
    pub fn instance(&mut self, mesh: MeshKind, model: Mat4, color: [f32; 4]) {
        let mark = color[3] >= 1.0 && !matches!(mesh, MeshKind::Aircraft | MeshKind::Quad);
        let color = if mark {
            colors::visible_on(color, self.background)
        } else {
            color
        };
        if model.is_finite() {
            self.instances.push(Instance { mesh, model, color });
        }
    }

    /// An arrow from `from` to `to`: a shaft of `radius` and a cone head.
    /// Degenerate (zero-length or non-finite) arrows are skipped.
    pub fn arrow(&mut self, from: Vec3, to: Vec3, radius: f32, color: [f32; 4]) {
        let d = to - from;
        let len = d.length();
        if !len.is_finite() || len < 1e-5 {
            return;
        }
        let dir = d / len;
        let head = (radius * 4.5).min(len * 0.45);
        let rot = Quat::from_rotation_arc(Vec3::Z, dir);
        let shaft =
            Mat4::from_scale_rotation_translation(Vec3::new(radius, radius, len - head), rot, from);
        self.instance(MeshKind::Cylinder, shaft, color);
        let cone = Mat4::from_scale_rotation_translation(
            Vec3::new(radius * 2.4, radius * 2.4, head),
            rot,
            from + dir * (len - head),
        );
        self.instance(MeshKind::Cone, cone, color);
    }

    /// Three arrows along the columns of `basis` from `origin`, coloured x/y/z, with labels.
    pub fn axis_triad(
        &mut self,
        origin: Vec3,
        basis: Mat3,
        scale: f32,
        colors: [[f32; 4]; 3],
        names: [&str; 3],
    ) {
        for (i, color) in colors.iter().enumerate() {
            let tip = origin + basis.col(i) * scale;
            self.arrow(origin, tip, ARROW_RADIUS * scale, *color);
            if !names[i].is_empty() {
                self.label(origin + basis.col(i) * (scale * 1.2), names[i], *color);
            }
        }
    }

    pub fn label(&mut self, position: Vec3, text: impl Into<String>, color: [f32; 4]) {
        if position.is_finite() {
            self.labels.push(Label {
                position,
                text: text.into(),
                color,
            });
        }
    }

    pub fn line(&mut self, from: Vec3, to: Vec3, color: [f32; 4]) {
        if from.is_finite() && to.is_finite() {
            self.lines.push(Line { from, to, color });
        }
    }

    /// A square grid in the plane z = 0 from −`half` to `half`, a line every `step`.
    pub fn ground_grid(&mut self, half: f32, step: f32) {
        let color = if self.is_dark() {
            [0.30, 0.32, 0.36, 1.0]
        } else {
            [0.80, 0.81, 0.84, 1.0]
        };
        let n = (half / step).round() as i32;
        for i in -n..=n {
            let t = i as f32 * step;
            self.line(Vec3::new(t, -half, 0.0), Vec3::new(t, half, 0.0), color);
            self.line(Vec3::new(-half, t, 0.0), Vec3::new(half, t, 0.0), color);
        }
    }

    /// A translucent square through the origin spanned by two unit vectors `u`, `v` (half size `half`).
    pub fn plane(&mut self, u: Vec3, v: Vec3, half: f32, color: [f32; 4]) {
        let n = u.cross(v);
        let model = Mat4::from_cols(
            (u * half).extend(0.0),
            (v * half).extend(0.0),
            n.extend(0.0),
            glam::Vec4::W,
        );
        self.instance(MeshKind::Quad, model, color);
    }

    pub fn sphere(&mut self, center: Vec3, radius: f32, color: [f32; 4]) {
        self.instance(
            MeshKind::Sphere,
            Mat4::from_scale_rotation_translation(Vec3::splat(radius), Quat::IDENTITY, center),
            color,
        );
    }

    /// The translucent unit sphere that quaternion and slerp figures live on.
    pub fn unit_sphere(&mut self) {
        let color = if self.is_dark() {
            [0.55, 0.60, 0.70, 0.16]
        } else {
            [0.55, 0.62, 0.78, 0.14]
        };
        self.sphere(Vec3::ZERO, 1.0, color);
    }

    /// A thick polyline: a tube of `radius` through `points`, with round joints.
    pub fn polyline(&mut self, points: &[Vec3], radius: f32, color: [f32; 4]) {
        for pair in points.windows(2) {
            let d = pair[1] - pair[0];
            let len = d.length();
            if !len.is_finite() || len < 1e-6 {
                continue;
            }
            let rot = Quat::from_rotation_arc(Vec3::Z, d / len);
            self.instance(
                MeshKind::Cylinder,
                Mat4::from_scale_rotation_translation(Vec3::new(radius, radius, len), rot, pair[0]),
                color,
            );
        }
        for p in points {
            self.sphere(*p, radius, color);
        }
    }

    /// The arc of the circle of `radius` about `axis` through `start`, swept by `angle` radians.
    pub fn arc(
        &mut self,
        axis: Vec3,
        start: Vec3,
        angle: f32,
        radius: f32,
        thickness: f32,
        color: [f32; 4],
    ) {
        let axis = axis.normalize_or_zero();
        if axis == Vec3::ZERO || !angle.is_finite() {
            return;
        }
        let start = (start - axis * start.dot(axis)).normalize_or_zero() * radius;
        let steps = ((angle.abs() / 0.05).ceil() as usize).clamp(2, 400);
        let points: Vec<Vec3> = (0..=steps)
            .map(|i| Quat::from_axis_angle(axis, angle * i as f32 / steps as f32) * start)
            .collect();
        self.polyline(&points, thickness, color);
    }

    /// A gimbal ring: a torus of `radius` centred at the origin, whose axis is `orientation * Z`.
    pub fn ring(&mut self, orientation: Quat, radius: f32, color: [f32; 4]) {
        self.instance(
            MeshKind::Torus,
            Mat4::from_scale_rotation_translation(Vec3::splat(radius), orientation, Vec3::ZERO),
            color,
        );
    }

    /// The aircraft at the origin, turned by `orientation`, scaled by `scale`.
    pub fn aircraft(&mut self, orientation: Quat, scale: f32) {
        self.instance(
            MeshKind::Aircraft,
            Mat4::from_scale_rotation_translation(Vec3::splat(scale), orientation, Vec3::ZERO),
            [1.0; 4],
        );
    }
}
