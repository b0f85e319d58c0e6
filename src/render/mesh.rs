//! CPU-side mesh builders. Every built-in mesh is made once when the renderer starts; scenes
//! place them with per-instance transforms (see [`super::MeshInstance`]).

use glam::Vec3;
use std::f32::consts::{PI, TAU};

/// One mesh vertex. Keep in sync with `VertexIn` in shaders/mesh.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    /// Object space.
    pub position: [f32; 3],
    /// Object space, unit length.
    pub normal: [f32; 3],
    /// 0 = the instance's main colour, 1 = its accent colour.
    pub accent: f32,
}

/// An indexed triangle list.
#[derive(Clone, Debug, Default)]
pub struct MeshData {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
}

/// Handle of a mesh in the renderer's library.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct MeshId(pub u32);

impl MeshId {
    /// Airplane-like body: nose along +x, fin along +y, left wing along +z; about 2 long.
    pub const AIRPLANE: Self = Self(0);
    /// Unit sphere at the origin.
    pub const SPHERE: Self = Self(1);
    /// Ring in the xy-plane about +z: centre-line radius 1, tube radius [`TORUS_TUBE`].
    pub const TORUS: Self = Self(2);
    /// Cylinder of radius 1 from y = 0 to y = 1.
    pub const CYLINDER: Self = Self(3);
    /// Cone with base radius 1 at y = 0 and tip at y = 1.
    pub const CONE: Self = Self(4);
    /// Double-sided unit disc in the xz-plane (normal ±y).
    pub const DISC: Self = Self(5);
    /// Cube from −1 to 1.
    pub const CUBE: Self = Self(6);
}

/// Tube radius of [`MeshId::TORUS`] relative to its centre-line radius.
pub const TORUS_TUBE: f32 = 0.028;

impl MeshData {
    fn push(&mut self, p: Vec3, n: Vec3, accent: f32) -> u32 {
        let i = self.vertices.len() as u32;
        self.vertices.push(Vertex { position: p.to_array(), normal: n.normalize_or_zero().to_array(), accent });
        i
    }

    fn append(&mut self, other: &MeshData) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.indices.extend(other.indices.iter().map(|i| i + base));
    }

    /// Applies `f` to positions and `g` to normals (for building parts in place).
    fn transformed(mut self, f: impl Fn(Vec3) -> Vec3, g: impl Fn(Vec3) -> Vec3) -> Self {
        for v in &mut self.vertices {
            v.position = f(Vec3::from(v.position)).to_array();
            v.normal = g(Vec3::from(v.normal)).normalize_or_zero().to_array();
        }
        self
    }

    fn with_accent(mut self, accent: f32) -> Self {
        for v in &mut self.vertices {
            v.accent = accent;
        }
        self
    }

    /// Grid of `(u, v)` samples joined into quads; `f(u, v)` gives position and normal. Closed
    /// surfaces repeat their seam vertices (u = 0 and u = 1), which keeps normals right there.
    fn grid(nu: u32, nv: u32, f: impl Fn(f32, f32) -> (Vec3, Vec3)) -> Self {
        let mut m = MeshData::default();
        for j in 0..=nv {
            for i in 0..=nu {
                let (p, n) = f(i as f32 / nu as f32, j as f32 / nv as f32);
                m.push(p, n, 0.0);
            }
        }
        let row = nu + 1;
        for j in 0..nv {
            for i in 0..nu {
                let a = j * row + i;
                let b = a + 1;
                let c = a + row;
                let d = c + 1;
                m.indices.extend_from_slice(&[a, b, d, a, d, c]);
            }
        }
        m
    }

    pub fn sphere(segments: u32, rings: u32) -> Self {
        Self::grid(segments, rings, |u, v| {
            let theta = u * TAU;
            let phi = v * PI;
            let n = Vec3::new(phi.sin() * theta.cos(), phi.cos(), -phi.sin() * theta.sin());
            (n, n)
        })
    }

    /// Ring in the xy-plane: centre-line radius 1, tube radius `tube`.
    pub fn torus(tube: f32, segments: u32, sides: u32) -> Self {
        Self::grid(segments, sides, |u, v| {
            let a = u * TAU;
            let b = v * TAU;
            let centre = Vec3::new(a.cos(), a.sin(), 0.0);
            let n = centre * b.cos() + Vec3::Z * b.sin();
            (centre + n * tube, n)
        })
    }

    /// Closed cylinder of radius 1 from y = 0 to y = 1.
    pub fn cylinder(segments: u32) -> Self {
        let mut m = Self::grid(segments, 1, |u, v| {
            let a = u * TAU;
            let n = Vec3::new(a.cos(), 0.0, -a.sin());
            (n + Vec3::Y * v, n)
        });
        m.append(&Self::disc_one_sided(segments, Vec3::ZERO, -Vec3::Y));
        m.append(&Self::disc_one_sided(segments, Vec3::Y, Vec3::Y));
        m
    }

    /// Cone: base radius 1 at y = 0, tip at y = 1, with its base closed.
    pub fn cone(segments: u32) -> Self {
        let mut m = Self::grid(segments, 1, |u, v| {
            let a = u * TAU;
            let radial = Vec3::new(a.cos(), 0.0, -a.sin());
            let n = (radial + Vec3::Y).normalize();
            (radial * (1.0 - v) + Vec3::Y * v, n)
        });
        m.append(&Self::disc_one_sided(segments, Vec3::ZERO, -Vec3::Y));
        m
    }

    fn disc_one_sided(segments: u32, centre: Vec3, normal: Vec3) -> Self {
        let mut m = MeshData::default();
        let c = m.push(centre, normal, 0.0);
        for i in 0..=segments {
            let a = i as f32 / segments as f32 * TAU;
            m.push(centre + Vec3::new(a.cos(), 0.0, -a.sin()), normal, 0.0);
        }
        for i in 0..segments {
            // Counter-clockwise seen from the side the normal points to.
            if normal.y > 0.0 {
                m.indices.extend_from_slice(&[c, c + 1 + i, c + 2 + i]);
            } else {
                m.indices.extend_from_slice(&[c, c + 2 + i, c + 1 + i]);
            }
        }
        m
    }

    /// Unit disc in the xz-plane, both faces.
    pub fn disc(segments: u32) -> Self {
        let mut m = Self::disc_one_sided(segments, Vec3::ZERO, Vec3::Y);
        m.append(&Self::disc_one_sided(segments, Vec3::ZERO, -Vec3::Y));
        m
    }

    /// Axis-aligned box with half extents `h`, centred at `c`, flat-shaded.
    pub fn cuboid(c: Vec3, h: Vec3) -> Self {
        let mut m = MeshData::default();
        let faces = [
            (Vec3::X, Vec3::Y, Vec3::Z),
            (-Vec3::X, Vec3::Z, Vec3::Y),
            (Vec3::Y, Vec3::Z, Vec3::X),
            (-Vec3::Y, Vec3::X, Vec3::Z),
            (Vec3::Z, Vec3::X, Vec3::Y),
            (-Vec3::Z, Vec3::Y, Vec3::X),
        ];
        for (n, a, b) in faces {
            let corner = |sa: f32, sb: f32| c + (n + a * sa + b * sb) * h;
            let i = m.push(corner(-1.0, -1.0), n, 0.0);
            m.push(corner(1.0, -1.0), n, 0.0);
            m.push(corner(1.0, 1.0), n, 0.0);
            m.push(corner(-1.0, 1.0), n, 0.0);
            // a × b = n for every face above, so this order is counter-clockwise from outside.
            m.indices.extend_from_slice(&[i, i + 1, i + 2, i, i + 2, i + 3]);
        }
        m
    }

    /// A flat, tapered plate (wing, stabiliser or fin) built as a thin prism from an outline
    /// in the plate's own (along, span) coordinates; `span_dir` is where span points.
    fn plate(outline: &[(f32, f32)], thickness: f32, span_dir: Vec3, normal_dir: Vec3, accent: f32) -> Self {
        let mut m = MeshData::default();
        let point = |(x, s): (f32, f32), side: f32| Vec3::X * x + span_dir * s + normal_dir * side * thickness * 0.5;
        for side in [1.0f32, -1.0] {
            let n = normal_dir * side;
            let base = m.vertices.len() as u32;
            for &p in outline {
                m.push(point(p, side), n, accent);
            }
            for i in 1..outline.len() as u32 - 1 {
                // Fan; orientation fixed up by the flip below so faces point along their normal.
                let (b, c) = if side > 0.0 { (i, i + 1) } else { (i + 1, i) };
                m.indices.extend_from_slice(&[base, base + b, base + c]);
            }
        }
        // Rim.
        let k = outline.len();
        for i in 0..k {
            let p0 = outline[i];
            let p1 = outline[(i + 1) % k];
            let edge = point(p1, 0.0) - point(p0, 0.0);
            let n = edge.cross(normal_dir).normalize_or_zero();
            let a = m.push(point(p0, 1.0), n, accent);
            m.push(point(p1, 1.0), n, accent);
            m.push(point(p1, -1.0), n, accent);
            m.push(point(p0, -1.0), n, accent);
            m.indices.extend_from_slice(&[a, a + 3, a + 2, a, a + 2, a + 1]);
        }
        m.fix_winding();
        m
    }

    /// Makes every triangle counter-clockwise when seen from the side its vertex normals point.
    fn fix_winding(&mut self) {
        for tri in self.indices.chunks_exact_mut(3) {
            let [a, b, c] = [tri[0], tri[1], tri[2]].map(|i| Vec3::from(self.vertices[i as usize].position));
            let n = Vec3::from(self.vertices[tri[0] as usize].normal);
            if (b - a).cross(c - a).dot(n) < 0.0 {
                tri.swap(1, 2);
            }
        }
    }

    /// The airplane-like body that shows orientation at a glance: nose along +x, vertical fin
    /// along +y, left wing along +z. The canopy and fin tip use the accent colour, so "up" and
    /// "forward" read even in silhouette-poor views.
    pub fn airplane() -> Self {
        let mut m = MeshData::default();
        // Fuselage: a body of revolution about x, from the tail (x = −1) to the nose (x = 1).
        let profile = |t: f32| -> f32 {
            // t in [0, 1] from tail to nose: slim tail, full middle, rounded nose.
            let x = t * 2.0 - 1.0;
            if x > 0.55 {
                let u = (x - 0.55) / 0.45;
                0.17 * (1.0 - u * u).max(0.0).sqrt()
            } else if x < -0.6 {
                let u = (-0.6 - x) / 0.4;
                0.17 - 0.11 * u
            } else {
                0.17
            }
        };
        let body = Self::grid(40, 24, |u, v| {
            let x = u * 2.0 - 1.0;
            let r = profile(u);
            let a = v * TAU;
            let dir = Vec3::new(0.0, a.cos(), a.sin());
            let dr = (profile((u + 0.005).min(1.0)) - profile((u - 0.005).max(0.0))) / 0.02;
            let n = (dir - Vec3::X * dr).normalize_or_zero();
            (Vec3::X * x + dir * r, if r < 1e-4 { Vec3::X } else { n })
        });
        m.append(&body);
        // Canopy: a squashed sphere on top, towards the nose.
        let canopy = Self::sphere(24, 12)
            .transformed(
                |p| Vec3::new(0.42, 0.13, 0.0) + p * Vec3::new(0.28, 0.11, 0.11),
                |n| n / Vec3::new(0.28, 0.11, 0.11),
            )
            .with_accent(1.0);
        m.append(&canopy);
        // Main wings (swept), both sides in one outline along z.
        let wing = [(0.25, 0.0), (-0.2, 1.05), (-0.42, 1.05), (-0.3, 0.0), (-0.42, -1.05), (-0.2, -1.05)];
        m.append(&Self::plate(&wing, 0.05, Vec3::Z, Vec3::Y, 0.0));
        // Horizontal stabiliser.
        let tail = [(-0.72, 0.0), (-0.9, 0.42), (-1.0, 0.42), (-0.95, 0.0), (-1.0, -0.42), (-0.9, -0.42)];
        m.append(&Self::plate(&tail, 0.035, Vec3::Z, Vec3::Y, 0.0));
        // Vertical fin, up along +y, accent-coloured so "up" is unmistakable.
        let fin = [(-0.62, 0.05), (-0.92, 0.5), (-1.02, 0.5), (-0.98, 0.05)];
        m.append(&Self::plate(&fin, 0.035, Vec3::Y, Vec3::Z, 1.0));
        m
    }

    /// Every built-in mesh, indexed by [`MeshId`].
    pub fn builtin() -> Vec<MeshData> {
        let mut meshes = vec![
            Self::airplane(),
            Self::sphere(64, 32),
            Self::torus(TORUS_TUBE, 128, 12),
            Self::cylinder(24),
            Self::cone(32),
            Self::disc(96),
            Self::cuboid(Vec3::ZERO, Vec3::ONE),
        ];
        // Back faces are culled, so every triangle must face outwards.
        meshes.iter_mut().for_each(Self::fix_winding);
        meshes
    }
}
