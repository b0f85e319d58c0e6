//! What the squad scene computes from its keys and times: the four curves (rebuilt only when
//! the keys or times change), their samples and rates, and each one's `∫‖dω/dt‖²`.

use std::rc::Rc;

use super::{Method, SEG_SAMPLES, Squad};
use crate::math::{self, MinAccelSpline, Motion, RotationPath, RotationSpline, SquadSpline};
use glam::{DQuat, DVec3};

/// Everything derived from the keys and times, rebuilt only when they change (min-accel is a
/// solve).
#[derive(Debug)]
pub(super) struct Curves {
    keys: Vec<DQuat>,
    times: Vec<f64>,
    /// Squad's (sign-aligned keys, control points).
    squad: SquadSpline,
    /// Squad with its keys at `times`.
    squad_path: RotationPath,
    spline: Option<RotationSpline>,
    pub(super) min: Option<MinAccelSpline>,
}

impl Curves {
    fn new(keys: &[DQuat], times: &[f64]) -> Option<Curves> {
        let squad = SquadSpline::new(keys)?;
        let uniform = times == math::uniform_times(keys.len()).as_slice();
        let squad_path = if uniform {
            RotationPath::Squad(squad.clone())
        } else {
            RotationPath::Squad(squad.clone()).with_times(times).ok()?
        };
        Some(Curves {
            keys: keys.to_vec(),
            times: times.to_vec(),
            squad,
            squad_path,
            spline: RotationSpline::new(times, keys).ok(),
            min: MinAccelSpline::new(times, keys).ok(),
        })
    }

    /// Segment `i` and local `h ∈ [0, 1]` of `t` under the key times.
    fn locate(&self, t: f64) -> (usize, f64) {
        let (i, tau) = math::locate(&self.times, t);
        (i, (tau / (self.times[i + 1] - self.times[i])).clamp(0.0, 1.0))
    }

    /// Rotation, world ω (rad/t) and dω/dt (rad/t²) of `method` at `t`. Slerp's rates are
    /// constant on each segment (ω = 2Ω/Δt along the arc's axis); at a key, the segment to the
    /// right.
    fn motion(&self, method: Method, t: f64) -> Motion {
        let fallback = || Motion { quat: self.squad.eval(t), omega: DVec3::ZERO, alpha: DVec3::ZERO };
        match method {
            Method::Slerp => {
                let (i, h) = self.locate(t);
                let k = &self.squad.keys;
                let dt = self.times[i + 1] - self.times[i];
                let path = RotationPath::Slerp { a: k[i], b: k[i + 1] };
                let m = path.motion(h);
                Motion { quat: math::slerp_raw(k[i], k[i + 1], h), omega: m.omega / dt, alpha: DVec3::ZERO }
            }
            Method::Squad => self.squad_path.motion(t),
            Method::Spline => self.spline.as_ref().map_or_else(fallback, |s| s.motion(t)),
            Method::MinAccel => self.min.as_ref().map_or_else(fallback, |m| m.motion(t)),
        }
    }

    fn eval(&self, method: Method, t: f64) -> DQuat {
        match method {
            Method::Slerp => {
                let (i, h) = self.locate(t);
                math::slerp_raw(self.squad.keys[i], self.squad.keys[i + 1], h)
            }
            Method::Squad => self.squad_path.eval(t),
            Method::Spline => self.spline.as_ref().map_or_else(|| self.squad.eval(t), |s| s.eval(t)),
            Method::MinAccel => self.min.as_ref().map_or_else(|| self.squad.eval(t), |m| m.eval(t)),
        }
    }

    /// `∫‖dω/dt‖² dt` (rad²/t³) of `method`; infinite where ω itself jumps at a key (slerp
    /// always, squad with uneven key times), which is an impulse of acceleration.
    fn energy(&self, method: Method) -> f64 {
        let k = self.keys.len();
        let jumps = (1..k - 1).any(|i| {
            let t = self.times[i];
            let (a, b) = (self.motion(method, t - 1e-9), self.motion(method, t));
            (a.omega - b.omega).length() > 1e-5 * (1.0 + b.speed())
        });
        if jumps {
            return f64::INFINITY;
        }
        let breaks = match (method, &self.min) {
            (Method::MinAccel, Some(m)) => m.sample_times().to_vec(),
            (Method::MinAccel, None) | (Method::Slerp | Method::Squad | Method::Spline, _) => self.times.clone(),
        };
        let per = if method == Method::MinAccel { 2 } else { 16 };
        math::accel_energy(|t| self.motion(method, t).alpha, &breaks, per)
    }
}

/// What the panel shows per curve, computed with the curves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Energies(pub(super) [f64; 4]);

impl Squad {
    /// The curves for the current keys and times (rebuilt when those changed).
    pub(super) fn curves(&self) -> Option<(Rc<Curves>, Energies)> {
        let mut cache = self.cache.borrow_mut();
        if let Some((c, e)) = cache.as_ref()
            && c.keys == self.keys
            && c.times == self.times
        {
            return Some((c.clone(), *e));
        }
        let c = Rc::new(Curves::new(&self.keys, &self.times)?);
        let e = Energies(Method::ALL.map(|m| c.energy(m)));
        *cache = Some((c.clone(), e));
        Some((c, e))
    }

    pub(super) fn spline(&self) -> Option<SquadSpline> {
        self.curves().map(|(c, _)| c.squad.clone())
    }

    /// The rotation of `method` at `t`.
    pub(super) fn eval_method(&self, method: Method, t: f64) -> DQuat {
        self.curves().map_or(DQuat::IDENTITY, |(c, _)| c.eval(method, t))
    }

    pub(super) fn current(&self) -> DQuat {
        self.eval_method(self.method, self.t)
    }

    /// The drawn samples of `method`, segment by segment (`SEG_SAMPLES` steps each), as
    /// `(t, q)`; consecutive segments share their key.
    pub(super) fn samples(&self, method: Method) -> Vec<(f64, DQuat)> {
        let Some((c, _)) = self.curves() else { return Vec::new() };
        let segs = self.keys.len() - 1;
        let mut out = Vec::with_capacity(segs * SEG_SAMPLES + 1);
        for i in 0..segs {
            let (t0, t1) = (self.times[i], self.times[i + 1]);
            for j in 0..SEG_SAMPLES + usize::from(i + 1 == segs) {
                let t = t0 + (t1 - t0) * j as f64 / SEG_SAMPLES as f64;
                out.push((t, c.eval(method, t)));
            }
        }
        out
    }

    /// Angular speed (°/t) or acceleration (°/t², `accel`) of `method` against t, sampled a
    /// hair inside each segment so that a jump at a key is a vertical piece there.
    pub(super) fn rate_curve(&self, method: Method, accel: bool) -> Vec<(f64, f64)> {
        let Some((c, _)) = self.curves() else { return Vec::new() };
        let segs = self.keys.len() - 1;
        let mut out = Vec::with_capacity(segs * (SEG_SAMPLES + 1));
        for i in 0..segs {
            let (t0, t1) = (self.times[i], self.times[i + 1]);
            for j in 0..=SEG_SAMPLES {
                let h = (j as f64 / SEG_SAMPLES as f64).clamp(1e-9, 1.0 - 1e-9);
                let t = t0 + (t1 - t0) * h;
                let m = c.motion(method, t);
                out.push((t, if accel { m.accel() } else { m.speed() }.to_degrees()));
            }
        }
        out
    }

    /// Speeds (°/t) just before and just after interior key `i` for piecewise slerp and squad.
    pub(super) fn speeds_at_key(&self, i: usize) -> ([f64; 2], [f64; 2]) {
        let t = self.key_t(i);
        let eps = 1e-7;
        let Some((c, _)) = self.curves() else { return ([0.0; 2], [0.0; 2]) };
        let f = |m| [c.motion(m, t - eps).speed(), c.motion(m, t + eps).speed()].map(f64::to_degrees);
        (f(Method::Slerp), f(Method::Squad))
    }
}
