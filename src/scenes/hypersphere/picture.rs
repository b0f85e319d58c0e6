//! What the hypersphere scene shows on S³, as data for `ui::s3`: the step's points, curves and
//! fibres over the shells and the pole.

use super::{Hypersphere, NOSE, TURN_START};
use crate::math::{self, S3Side};
use crate::render::draw::Stroke;
use crate::ui::Theme;
use crate::ui::s3::{CIRCLE_SAMPLES, S3Dot, S3Picture, S3Scene, Spot, fibre_labels};
use crate::ui::widgets::fmt_num;
use glam::DQuat;
use std::f64::consts::TAU;

impl Hypersphere {
    /// Steps 2–6: the shells and the pole, then the step's own marks.
    pub(super) fn s3_scene(&self, theme: &Theme) -> S3Scene {
        let backdrop = self.backdrop(theme);
        match self.step {
            3 => self.fibre_marks(backdrop, theme),
            4 => self.turn_marks(backdrop, theme),
            5 => self.act_marks(backdrop, theme),
            _ => self.drag_marks(backdrop, theme),
        }
    }

    /// Shells of equal angle (or the plain 180° ball) and the pole at the centre.
    fn backdrop(&self, theme: &Theme) -> S3Scene {
        let s = S3Scene::new(self.picture());
        let s = if !self.shells {
            s.ball()
        } else if self.step == 3 && !self.compact {
            s.shells(&[45.0, 90.0, 135.0, 180.0])
        } else {
            s.shells(&[90.0, 180.0])
        };
        let name = if self.pole.dot(DQuat::IDENTITY).abs() > 1.0 - 1e-12 { "1 (identity)" } else { "pole" };
        s.dot(S3Dot::of(self.pole, theme.foreground(), 8.0).label(name))
    }

    /// Step 3: the fibres, q's own fibre (every rotation that points the nose where q does)
    /// dashed, and q with −q.
    fn fibre_marks(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        let own = (0..=CIRCLE_SAMPLES).filter_map(|k| {
            let phi = k as f64 / CIRCLE_SAMPLES as f64 * TAU;
            math::s3_fibre_point(S3Side::Right, NOSE, self.rot, phi)
        });
        s.fibres(self.fibres, S3Side::Right, NOSE).curve(own, Stroke::new(theme.foreground(), 2.5).dashed(0.07)).pair(
            self.rot,
            theme.key_end(),
            ("q", "−q"),
        )
    }

    /// Step 4: the 720° turn's great circle, the part done so far, q and −q at 0° and 360°,
    /// and where the turn is now.
    fn turn_marks(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        const N: usize = 240;
        let (angle, q) = self.turn();
        let axis = math::axis_angle_from_quat(self.rot).axis;
        let point = |k: usize| math::quat_exp_axis(axis, k as f64 / N as f64 * 2.0 * TAU * 0.5).map(|e| e * TURN_START);
        let done = ((angle / (2.0 * TAU)) * N as f64).round() as usize;
        let (start, anti) = (theme.key_start(), theme.key_end());
        s.curve((0..=N).filter_map(point), Stroke::new(theme.faint(), 1.5).dashed(0.06))
            .curve((0..=done).filter_map(point), Stroke::new(theme.foreground(), 3.0))
            .dot(S3Dot::of(TURN_START, start, 14.0).label("q at 0° and 720°"))
            .dot(S3Dot::of(-TURN_START, anti, 14.0).label("−q at 360°"))
            .marker(q, theme, (16.0, 7.0), Some(format!("turned {}°", fmt_num(angle.to_degrees(), 0))))
    }

    /// Step 5: dots on every fibre multiplied by q(t), sliding along their own circles, each
    /// with a trail of where it has been since t = 0 (q(t) = exp(u θt/2): the arc θt/2 long);
    /// the identity goes to q(t) either way.
    fn act_marks(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        const DOTS: usize = 6;
        const TRAIL: usize = 12;
        let (side, axis, by) = (self.act.side(), self.act_axis(), self.acting());
        let n = self.fibres.max(1);
        let turn = math::axis_angle_from_quat(math::align_sign(DQuat::IDENTITY, self.rot));
        let travelled = turn.angle * 0.5 * self.t;
        let mut s = s.fibres(n, side, axis);
        for (base, color) in fibre_labels(n, axis, theme) {
            let Some(seed) = math::s3_fibre_seed(side, axis, base) else { continue };
            for j in 0..DOTS {
                let Some(x) = math::s3_fibre_point(side, axis, seed, j as f64 / DOTS as f64 * TAU) else { continue };
                let trail = (0..=TRAIL)
                    .filter_map(|k| math::s3_fibre_point(side, turn.axis, x, travelled * k as f64 / TRAIL as f64));
                let moved = if side == S3Side::Left { by * x } else { x * by };
                s = s.curve(trail, Stroke::new(color.with_alpha(0.55), 5.0)).dot(S3Dot::of(moved, color, 9.0).near());
            }
        }
        let name = if side == S3Side::Left { "q(t)·1" } else { "1·q(t)" };
        s.marker(by, theme, (15.0, 6.0), Some(name.to_owned()))
    }

    /// Steps 2 and 6: the fading trail of a drag, and q with −q.
    fn drag_marks(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        s.trail(self.trail.iter().copied(), Stroke::new(theme.key_end(), 2.5), 0.1).pair(
            self.rot,
            theme.key_end(),
            ("q", "−q"),
        )
    }
}

/// Step 1's S³ view: a point `psi` along the rotation's axis (a turn by 2ψ) and its ray from
/// the centre, over the 90° and 180° shells.
pub(super) fn down_scene(q: DQuat, psi: f64, theme: &Theme) -> S3Scene {
    let (fg, end) = (theme.foreground(), theme.key_end());
    S3Scene::new(S3Picture::default())
        .shells(&[90.0, 180.0])
        .segment(Spot::Centre, Spot::Of(q), Stroke::new(end, 2.0).dashed(0.05))
        .dot(S3Dot::of(q, end, 14.0).label(format!("{}° turn", fmt_num((2.0 * psi).to_degrees(), 0))))
        .dot(S3Dot::new(Spot::Centre, fg, 9.0).label("1"))
}
