//! One slide's S³ picture as data: a scene lists what it shows (shells, fibres, curves, dots,
//! labels) in drawing order, and [`S3Scene::draw`] draws the list into a view and places its
//! labels. Order is kept as given: later marks draw over earlier ones.

use super::{FibreCache, Labels, S3Picture, great_circle_points};
use crate::math::{self, S3Projection, S3Side};
use crate::render::draw::Stroke;
use crate::render::{Color, DrawData};
use crate::ui::Theme;
use crate::ui::viewport::{View, ViewLabel};
use egui::{Align2, Vec2};
use glam::{DQuat, DVec3};

/// Where every label of the picture goes from its point (above right).
const LABEL_OFFSET: Vec2 = Vec2::new(8.0, -6.0);

/// Marks on the far side (antipodes, moving dots) beyond this radius are left out: they would
/// crowd the edge of the view.
pub const NEAR: f64 = 4.0;

/// A place in the picture: the centre of the view, or where a quaternion projects.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spot {
    Centre,
    /// Projected through the picture; any length (a raw chord's midpoint too).
    Of(DQuat),
}

/// A dot on S³, optionally hollow (a disc of the background in it) and labelled.
#[derive(Clone, Debug, PartialEq)]
pub struct S3Dot {
    pub at: Spot,
    pub color: Color,
    pub size: f32,
    /// The hole's diameter (points), drawn in the background colour.
    pub hole: Option<f32>,
    pub label: Option<(String, Color)>,
    /// Left out when it projects beyond [`NEAR`].
    pub near_only: bool,
}

impl S3Dot {
    pub fn new(at: Spot, color: Color, size: f32) -> Self {
        Self { at, color, size, hole: None, label: None, near_only: false }
    }

    /// The dot of unit `q`.
    pub fn of(q: DQuat, color: Color, size: f32) -> Self {
        Self::new(Spot::Of(q), color, size)
    }

    pub fn hole(self, size: f32) -> Self {
        Self { hole: Some(size), ..self }
    }

    /// Labelled in the dot's own colour.
    pub fn label(self, text: impl Into<String>) -> Self {
        let color = self.color;
        self.label_in(text, color)
    }

    pub fn label_in(self, text: impl Into<String>, color: Color) -> Self {
        Self { label: Some((text.into(), color)), ..self }
    }

    /// Only drawn within [`NEAR`] of the centre.
    pub fn near(self) -> Self {
        Self { near_only: true, ..self }
    }
}

/// One thing the picture shows.
#[derive(Clone, Debug, PartialEq)]
enum Item {
    /// [`draw_reference`]: the 180° shell, the axis circles and the identity.
    Reference {
        proj: S3Projection,
        identity: String,
    },
    /// Shells of equal rotation angle (degrees) about the pole.
    Shells(Vec<f64>),
    /// The 180° shell as a plain faint ball, unlabelled.
    Ball,
    Fibres {
        n: usize,
        side: S3Side,
        axis: DVec3,
    },
    /// A curve on S³, split where it leaves for infinity.
    Curve {
        points: Vec<DQuat>,
        stroke: Stroke,
    },
    /// A polyline through the points that fades from `fade` alpha at its start.
    Trail {
        points: Vec<DQuat>,
        stroke: Stroke,
        fade: f32,
    },
    /// A straight segment; the end `b` pulled in to [`NEAR`] with `clamp`.
    Segment {
        a: Spot,
        b: Spot,
        stroke: Stroke,
        clamp: bool,
    },
    Dot(S3Dot),
    Label {
        at: Spot,
        text: String,
        color: Color,
    },
}

/// The S³ picture of one slide: what to show, in drawing order, seen through `picture`.
#[derive(Clone, Debug, PartialEq)]
pub struct S3Scene {
    pub picture: S3Picture,
    items: Vec<Item>,
}

impl S3Scene {
    pub fn new(picture: S3Picture) -> Self {
        Self { picture, items: Vec::new() }
    }

    fn with(mut self, item: Item) -> Self {
        self.items.push(item);
        self
    }

    /// The reference picture under `proj` (pole at 1), the identity labelled `identity`.
    pub fn reference(self, proj: S3Projection, identity: &str) -> Self {
        self.with(Item::Reference { proj, identity: identity.to_owned() })
    }

    /// Shells of equal rotation angle about the pole, `angles` in degrees.
    pub fn shells(self, angles: &[f64]) -> Self {
        self.with(Item::Shells(angles.to_vec()))
    }

    /// The 180° shell alone, faint and unlabelled (where shells are turned off).
    pub fn ball(self) -> Self {
        self.with(Item::Ball)
    }

    /// `n` Hopf fibres of `side`'s family for `axis` (see [`FibreCache::draw`]).
    pub fn fibres(self, n: usize, side: S3Side, axis: DVec3) -> Self {
        self.with(Item::Fibres { n, side, axis })
    }

    pub fn curve(self, points: impl IntoIterator<Item = DQuat>, stroke: Stroke) -> Self {
        self.with(Item::Curve { points: points.into_iter().collect(), stroke })
    }

    /// The rest of the great circle through `a` and `b` (through `−a` and `−b`).
    pub fn long_arc(self, a: DQuat, b: DQuat, stroke: Stroke) -> Self {
        self.curve(great_circle_points(a, b).1, stroke)
    }

    pub fn trail(self, points: impl IntoIterator<Item = DQuat>, stroke: Stroke, fade: f32) -> Self {
        self.with(Item::Trail { points: points.into_iter().collect(), stroke, fade })
    }

    pub fn segment(self, a: Spot, b: Spot, stroke: Stroke) -> Self {
        self.with(Item::Segment { a, b, stroke, clamp: false })
    }

    /// `q` and `−q` (one rotation), joined by a dashed line through the centre: `q` a full dot
    /// named `a`, `−q` a hollow one named `b` (left out beyond [`NEAR`]).
    pub fn pair(self, q: DQuat, color: Color, (a, b): (&str, &str)) -> Self {
        let line = Stroke::new(color.with_alpha(0.5), 1.5).dashed(0.05);
        self.with(Item::Segment { a: Spot::Of(q), b: Spot::Of(-q), stroke: line, clamp: true })
            .dot(S3Dot::of(q, color, 15.0).label(a))
            .dot(S3Dot::of(-q, color.with_alpha(0.6), 11.0).near().hole(5.0).label_in(b, color))
    }

    /// The moving point: a large hollow dot.
    pub fn marker(self, q: DQuat, theme: &Theme, size: (f32, f32), label: Option<String>) -> Self {
        let dot = S3Dot::of(q, theme.foreground(), size.0).hole(size.1);
        self.dot(match label {
            Some(text) => dot.label(text),
            None => dot,
        })
    }

    pub fn dot(self, dot: S3Dot) -> Self {
        self.with(Item::Dot(dot))
    }

    pub fn label(self, at: Spot, text: impl Into<String>, color: Color) -> Self {
        self.with(Item::Label { at, text: text.into(), color })
    }

    /// Draws the list into `v` (Hopf fibres through `fibres`, so they are projected once) and
    /// places the labels above right of their points.
    pub fn draw(&self, v: &mut View, theme: &Theme, fibres: &mut FibreCache) {
        let mut labels = Vec::new();
        for item in &self.items {
            self.draw_item(item, &mut v.draw, &mut labels, theme, fibres);
        }
        for l in labels {
            v.place(l, LABEL_OFFSET, Align2::LEFT_BOTTOM);
        }
    }

    fn spot(&self, s: Spot) -> Option<DVec3> {
        match s {
            Spot::Centre => Some(DVec3::ZERO),
            Spot::Of(q) => self.picture.project(q),
        }
    }

    fn draw_item(&self, item: &Item, d: &mut DrawData, labels: &mut Labels, theme: &Theme, fibres: &mut FibreCache) {
        let pic = &self.picture;
        match item {
            Item::Reference { proj, identity } => draw_reference(d, labels, theme, *proj, identity),
            Item::Shells(angles) => pic.shells(d, labels, theme, angles),
            Item::Ball => {
                d.sphere(DVec3::ZERO, pic.shell_radius(std::f64::consts::PI), theme.faint().with_alpha(0.06)).rim = 0.3
            }
            Item::Fibres { n, side, axis } => {
                fibres.draw(pic, d, theme, *n, *side, *axis);
            }
            Item::Curve { points, stroke } => pic.curve(d, points.iter().copied(), *stroke),
            Item::Trail { points, stroke, fade } => {
                let pts: Vec<DVec3> = points.iter().filter_map(|q| pic.project(*q)).collect();
                if pts.len() > 1 {
                    d.trail(&pts, *stroke, *fade);
                }
            }
            Item::Segment { a, b, stroke, clamp } => {
                if let (Some(a), Some(b)) = (self.spot(*a), self.spot(*b)) {
                    let b = if *clamp && b.length() > NEAR { b * (NEAR / b.length()) } else { b };
                    d.line(a, b, *stroke);
                }
            }
            Item::Dot(dot) => self.draw_dot(dot, d, labels, theme),
            Item::Label { at, text, color } => {
                if let Some(p) = self.spot(*at) {
                    labels.push(ViewLabel::new(p, text.clone(), *color));
                }
            }
        }
    }

    fn draw_dot(&self, dot: &S3Dot, d: &mut DrawData, labels: &mut Labels, theme: &Theme) {
        let Some(p) = self.spot(dot.at).filter(|p| !dot.near_only || p.length() < NEAR) else { return };
        d.point(p, dot.color, dot.size);
        if let Some(hole) = dot.hole {
            d.point(p, theme.background(), hole);
        }
        if let Some((text, color)) = &dot.label {
            labels.push(ViewLabel::new(p, text.clone(), *color));
        }
    }
}

/// The S³ reference picture under `proj` (the slerp and squad scenes): the shell (180°
/// rotations, stereographic; or |v| = 1 where w = 0, orthographic) with the 90° shell, the
/// rotations about x, y, z through the identity as axis lines, and the identity itself,
/// labelled `identity` (short where keys crowd round it). The shells' labels are reference
/// labels; the identity's is not.
pub fn draw_reference(d: &mut DrawData, labels: &mut Labels, theme: &Theme, proj: S3Projection, identity: &str) {
    let fg = theme.foreground();
    d.sphere(DVec3::ZERO, 1.0, theme.faint().with_alpha(0.08)).rim = 0.35;
    d.circle(DVec3::ZERO, DVec3::Y, 1.0, 96, Stroke::new(theme.faint(), 1.5));
    if proj == S3Projection::Stereo {
        // 90° rotations lie on the sphere of radius tan(22.5°).
        let r = math::stereographic_shell_radius(std::f64::consts::FRAC_PI_2);
        d.circle(DVec3::ZERO, DVec3::Y, r, 64, Stroke::new(theme.faint().with_alpha(0.8), 1.0).dashed(0.05));
        labels.push(ViewLabel::reference(DVec3::new(r * 0.72, 0.0, r * 0.72), "90°", theme.faint()));
        labels.push(ViewLabel::reference(DVec3::new(0.72, 0.0, 0.72), "180°", theme.faint()));
    }
    // Rotations about x, y, z through the identity: great circles, drawn as axis lines.
    for i in 0..3 {
        let c = theme.axis(i).with_alpha(0.55);
        let pts: Vec<DVec3> = (0..=64)
            .filter_map(|k| {
                let a = -std::f64::consts::PI + k as f64 / 64.0 * std::f64::consts::TAU;
                math::project_s3(proj, math::quat_from_elementary(i, a * 2.0 * 0.999))
            })
            .filter(|p| p.length() < 1.001)
            .collect();
        d.polyline(&pts, Stroke::new(c, 1.5));
    }
    d.point(DVec3::ZERO, fg, 9.0);
    labels.push(ViewLabel::new(DVec3::ZERO, identity, fg));
}
