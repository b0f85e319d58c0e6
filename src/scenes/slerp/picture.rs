//! What the slerp scene shows on S³, as data for `ui::s3`: the reference or the shells about
//! the pole, the keys and their antipodes, slerp's arc with its ticks, nlerp's uneven ticks,
//! lerp's chord (orthographic) and q(t).

use super::{Projection, Slerp, TICKS};
use crate::math::{InterpMethod, S3Side};
use crate::render::draw::Stroke;
use crate::ui::Theme;
use crate::ui::s3::{S3Dot, S3Scene, Spot};
use crate::ui::widgets::fmt_num;
use glam::{DQuat, DVec3};

impl Slerp {
    /// The S³ view's picture.
    pub(super) fn s3_scene(&self, theme: &Theme) -> S3Scene {
        let s = S3Scene::new(self.picture());
        let s = if self.has_pole() { self.pole_backdrop(s, theme) } else { self.reference_backdrop(s) };
        let s = if self.fibres > 0 { s.fibres(self.fibres, S3Side::Right, DVec3::Z) } else { s };
        let s = self.keys(s, theme);
        if self.answers_hidden {
            // Which way round is the open question: the whole great circle, evenly dashed.
            let Some(slerp) = self.path(InterpMethod::Slerp) else { return s };
            let dashed = Stroke::new(theme.foreground().with_alpha(0.45), 1.5).dashed(0.06);
            return s.curve(self.arc(&slerp), dashed).marker(self.current(), theme, (16.0, 7.0), None);
        }
        let s = self.slerp_arc(s, theme);
        let s = self.nlerp_ticks(s, theme);
        self.chord(s, theme).marker(self.current(), theme, (16.0, 7.0), None)
    }

    /// Seen from another pole: the shells are about the pole; the identity is a point.
    fn pole_backdrop(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        let fg = theme.foreground();
        let s = s.shells(if self.shells { &[45.0, 90.0, 135.0, 180.0] } else { &[180.0] });
        let s = s.dot(S3Dot::new(Spot::Centre, fg, 7.0));
        let s = if self.pole.dot(self.from).abs() < 1.0 - 1e-9 { s.label(Spot::Centre, "pole", fg) } else { s };
        s.dot(S3Dot::of(DQuat::IDENTITY, fg, 9.0).near().label("1 (identity)"))
    }

    /// The reference picture about 1, with the 45° and 135° shells if asked (stereographic).
    fn reference_backdrop(&self, s: S3Scene) -> S3Scene {
        let s = s.reference(self.proj, "1 (identity)");
        if self.shells && self.proj == Projection::Stereo { s.shells(&[45.0, 135.0]) } else { s }
    }

    /// The rest of the great circle (through −q0 and −q1) dashed, and the keys with their
    /// antipodes (the double cover).
    fn keys(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        // While the way is asked, q1 stands as given: which end the arc takes is the answer.
        let to_drawn = if self.answers_hidden { self.to } else { self.to_drawn() };
        let mut s = s.long_arc(self.from, to_drawn, Stroke::new(theme.foreground().with_alpha(0.45), 1.5).dashed(0.06));
        // The end of the arc is q1 as given or its antipode: each dot says which it is.
        let end = if to_drawn.dot(self.to) >= 0.0 { ("q1", "−q1") } else { ("−q1", "q1") };
        for (q, (name, anti), color) in
            [(self.from, ("q0", "−q0"), theme.key_start()), (to_drawn, end, theme.key_end())]
        {
            s = s.dot(S3Dot::of(q, color, 14.0).label(name));
            // While the way is asked the antipodes wait too: −q1 beside q0 says "the long way".
            if !self.answers_hidden {
                s = s.dot(S3Dot::of(-q, color.with_alpha(0.55), 10.0).near().label_in(anti, color));
            }
        }
        s
    }

    /// Slerp's arc with equal-t ticks.
    fn slerp_arc(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        let Some(slerp) = self.path(InterpMethod::Slerp) else { return s };
        let fg = theme.foreground();
        let s = s.curve(self.arc(&slerp), Stroke::new(fg, 3.0));
        (0..=TICKS).fold(s, |s, k| s.dot(S3Dot::of(slerp.eval(k as f64 / TICKS as f64), fg, 7.0)))
    }

    /// Nlerp's ticks on the same arc, uneven.
    fn nlerp_ticks(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        let Some(nlerp) = self.path(InterpMethod::Nlerp) else { return s };
        (1..TICKS)
            .fold(s, |s, k| s.dot(S3Dot::of(nlerp.eval(k as f64 / TICKS as f64).normalize(), theme.warning(), 6.0)))
    }

    /// Orthographic only: the raw 4-D chord, a straight segment here (orthographic keeps
    /// straight lines straight, from any pole), labelled with its midpoint's length.
    fn chord(&self, s: S3Scene, theme: &Theme) -> S3Scene {
        let Some(lerp) = self.path(InterpMethod::Lerp).filter(|_| self.proj == Projection::Ortho) else { return s };
        let fg = theme.foreground();
        let mid = lerp.eval(0.5);
        s.segment(Spot::Of(lerp.eval(0.0)), Spot::Of(lerp.eval(1.0)), Stroke::new(fg.with_alpha(0.6), 2.0).dashed(0.06))
            .label(Spot::Of(mid), format!("chord |q| = {}", fmt_num(mid.length(), 3)), fg)
    }
}
