//! A rotation together with its rates: what every path in [`super::interp`] and
//! [`super::spline`] evaluates to.

use glam::{DQuat, DVec3};

/// A rotation on a path with its world angular velocity and angular acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// The rotation (unit, except for the raw chord of [`super::RotationPath::Lerp`]).
    pub quat: DQuat,
    /// World angular velocity `ω` (`q' = ½ ω q`), radians per unit t.
    pub omega: DVec3,
    /// `dω/dt`, radians per unit t².
    pub alpha: DVec3,
}

impl Motion {
    /// `|ω|`, radians per unit t.
    #[must_use]
    pub fn speed(&self) -> f64 {
        self.omega.length()
    }

    /// `|dω/dt|`, radians per unit t².
    #[must_use]
    pub fn accel(&self) -> f64 {
        self.alpha.length()
    }

    /// Rates scaled for a parameter change `u = u(t)` with `du/dt = k` constant: `ω k`, `α k²`.
    #[must_use]
    pub fn rescaled(self, k: f64) -> Motion {
        Motion { quat: self.quat, omega: self.omega * k, alpha: self.alpha * (k * k) }
    }
}
