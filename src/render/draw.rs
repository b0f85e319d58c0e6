//! Per-frame draw data: what a scene wants drawn this frame, in f64 world units. Converted to
//! f32 only when uploaded ([`super::gpu`]); anything non-finite is dropped there.

use super::mesh::MeshId;
use super::{Camera, Color};
use glam::{DMat3, DMat4, DQuat, DVec3};

/// One placed mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshInstance {
    pub mesh: MeshId,
    /// Affine transform, object to world (may shear or scale: the matrix-drift scene does).
    pub world_from_object: DMat4,
    /// Main colour (alpha < 1 draws it translucent, after opaque geometry).
    pub color: Color,
    /// Colour of vertices marked as accent (airplane canopy and fin).
    pub accent: Color,
    /// Rim opacity added at grazing angles (0 = none), for translucent shells.
    pub rim: f32,
    /// Draw with flat colour, no lighting.
    pub unlit: bool,
}

/// One straight piece of a thick screen-space line (or a point when `a == b`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub a: DVec3,
    pub b: DVec3,
    pub color: Color,
    /// Width in points (scaled by pixels-per-point on the GPU).
    pub width: f32,
    /// Dash period in world units; 0 = solid.
    pub dash: f32,
    /// Arc length (world units) at `a` and `b`, so dashes run on across a polyline.
    pub arc: [f32; 2],
    /// Pulled towards the eye by this much NDC depth: lines drawn on a surface stay visible;
    /// 1.0 puts them on top of everything.
    pub depth_bias: f32,
}

/// Everything one view draws in one frame.
#[derive(Clone, Debug, Default)]
pub struct DrawData {
    pub camera: Camera,
    /// Background, linear.
    pub clear: Option<Color>,
    pub meshes: Vec<MeshInstance>,
    pub segments: Vec<Segment>,
}

/// Line style for [`DrawData::polyline`] and friends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    pub color: Color,
    /// Points.
    pub width: f32,
    /// Dash period, world units; 0 = solid.
    pub dash: f32,
    pub depth_bias: f32,
}

impl Stroke {
    pub fn new(color: Color, width: f32) -> Self {
        Self { color, width, dash: 0.0, depth_bias: 0.002 }
    }

    pub fn dashed(self, period: f32) -> Self {
        Self { dash: period, ..self }
    }

    /// Drawn over everything (labels' leader lines, the drag arc on the trackball).
    pub fn on_top(self) -> Self {
        Self { depth_bias: 1.0, ..self }
    }
}

/// Scale (per axis), then `rotation`, then `translation`.
fn place(rotation: DQuat, scale: DVec3, translation: DVec3) -> DMat4 {
    DMat4::from_scale_rotation_translation(scale, rotation, translation)
}

/// Rotation taking +y to the unit vector `dir` (any twist), for placing y-aligned meshes.
fn rotation_y_to(dir: DVec3) -> DQuat {
    DQuat::from_rotation_arc(DVec3::Y, dir.normalize_or(DVec3::Y))
}

impl DrawData {
    pub fn new(camera: Camera, clear: Color) -> Self {
        Self { camera, clear: Some(clear), ..Default::default() }
    }

    /// A lit, opaque (or translucent, if `color.a < 1`) mesh.
    pub fn mesh(&mut self, mesh: MeshId, world_from_object: DMat4, color: Color) -> &mut MeshInstance {
        self.meshes.push(MeshInstance { mesh, world_from_object, color, accent: color, rim: 0.0, unlit: false });
        let last = self.meshes.len() - 1;
        &mut self.meshes[last]
    }

    /// The airplane-like object turned by `rotation` about the origin, `scale` times its
    /// natural size (about 2 long).
    pub fn airplane(&mut self, rotation: DQuat, scale: f64, body: Color, accent: Color) {
        self.mesh(MeshId::AIRPLANE, place(rotation, DVec3::splat(scale), DVec3::ZERO), body).accent = accent;
    }

    /// A ring of centre-line `radius` about `axis` through `centre`; its tube is
    /// `radius * TORUS_TUBE` thick.
    pub fn ring(&mut self, centre: DVec3, axis: DVec3, radius: f64, color: Color) -> &mut MeshInstance {
        let rot = DQuat::from_rotation_arc(DVec3::Z, axis.normalize_or(DVec3::Z));
        self.mesh(MeshId::TORUS, place(rot, DVec3::splat(radius), centre), color)
    }

    /// A sphere of `radius` at `centre`.
    pub fn sphere(&mut self, centre: DVec3, radius: f64, color: Color) -> &mut MeshInstance {
        self.mesh(MeshId::SPHERE, place(DQuat::IDENTITY, DVec3::splat(radius), centre), color)
    }

    /// A solid arrow from `from` to `to`: shaft of `radius`, head 3.2× as wide.
    pub fn arrow(&mut self, from: DVec3, to: DVec3, radius: f64, color: Color) {
        let d = to - from;
        let len = d.length();
        if len.is_nan() || len <= 1e-9 {
            return;
        }
        let dir = d / len;
        let head = (radius * 7.0).min(len * 0.45);
        let rot = rotation_y_to(dir);
        self.mesh(MeshId::CYLINDER, place(rot, DVec3::new(radius, len - head, radius), from), color);
        self.mesh(
            MeshId::CONE,
            place(rot, DVec3::new(radius * 3.2, head, radius * 3.2), from + dir * (len - head)),
            color,
        );
    }

    /// A flat disc of `radius` at `centre` with normal `normal`.
    pub fn disc(&mut self, centre: DVec3, normal: DVec3, radius: f64, color: Color) -> &mut MeshInstance {
        let rot = rotation_y_to(normal);
        self.mesh(MeshId::DISC, place(rot, DVec3::new(radius, 1.0, radius), centre), color)
    }

    /// A round dot of `diameter` points.
    pub fn point(&mut self, p: DVec3, color: Color, diameter: f32) {
        self.segments.push(Segment {
            a: p,
            b: p,
            color,
            width: diameter,
            dash: 0.0,
            arc: [0.0, 0.0],
            depth_bias: 0.004,
        });
    }

    /// A straight line.
    pub fn line(&mut self, a: DVec3, b: DVec3, stroke: Stroke) {
        self.polyline(&[a, b], stroke);
    }

    /// A connected line through `points`.
    pub fn polyline(&mut self, points: &[DVec3], stroke: Stroke) {
        let mut arc = 0.0f64;
        for w in points.windows(2) {
            let len = (w[1] - w[0]).length();
            self.segments.push(Segment {
                a: w[0],
                b: w[1],
                color: stroke.color,
                width: stroke.width,
                dash: stroke.dash,
                arc: [arc as f32, (arc + len) as f32],
                depth_bias: stroke.depth_bias,
            });
            arc += len;
        }
    }

    /// A polyline whose alpha fades from `min_alpha` at the first point to the stroke's alpha
    /// at the last: a trail that fades with age.
    pub fn trail(&mut self, points: &[DVec3], stroke: Stroke, min_alpha: f32) {
        let n = points.len().max(2) - 1;
        let first = self.segments.len();
        self.polyline(points, stroke);
        for (i, s) in self.segments[first..].iter_mut().enumerate() {
            let age = (i + 1) as f32 / n as f32;
            s.color = s.color.with_alpha(stroke.color.a * (min_alpha + (1.0 - min_alpha) * age));
        }
    }

    /// A circle of `radius` about `axis` through `centre`, as a polyline of `n` segments.
    pub fn circle(&mut self, centre: DVec3, axis: DVec3, radius: f64, n: usize, stroke: Stroke) {
        let rot = DQuat::from_rotation_arc(DVec3::Z, axis.normalize_or(DVec3::Z));
        let n = n.max(3);
        let pts: Vec<DVec3> = (0..=n)
            .map(|i| {
                let a = i as f64 / n as f64 * std::f64::consts::TAU;
                centre + rot * DVec3::new(a.cos(), a.sin(), 0.0) * radius
            })
            .collect();
        self.polyline(&pts, stroke);
    }

    /// The world axes as arrows of `length` in the axis colours (x, y, z).
    pub fn world_axes(&mut self, length: f64, radius: f64) {
        for (i, hex) in super::color::palette::AXES.iter().enumerate() {
            let dir = DMat3::IDENTITY.col(i);
            self.arrow(DVec3::ZERO, dir * length, radius, Color::from_srgb_hex(*hex));
        }
    }
}
