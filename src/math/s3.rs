//! Pictures of S³ (the unit quaternions) in 3-D, and its structure: projections, the shells of
//! equal rotation angle, re-centring on a pole, and Hopf fibres.
//!
//! Convention: a unit quaternion `q = (w, x, y, z)` is a point of S³ ⊂ R⁴. Stereographic
//! projection is from `−1` (the identity lands at the origin, `−1` at infinity); orthographic
//! drops `w` (so `q` and `−q` land at opposite points). Angles are radians.

use glam::{DQuat, DVec3};

use super::quat::{quat_normalize, quat_rotate_vector};

/// How S³ is squashed into 3-D (`proj` in the URL).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum S3Projection {
    /// From `−1`: conformal, great circles become circles or lines.
    Stereo,
    /// Drop `w`: q and −q land at opposite points of the unit ball.
    Ortho,
}

/// `1 + w` below this is "at infinity" for the stereographic picture (|p| > ~63).
pub const STEREO_INFINITY_TOL: f64 = 1e-3;

/// Stereographic projection of unit `q` from `−1`: `v / (1 + w)`. The identity goes to the
/// origin, 180° rotations to the unit sphere; `None` near `−1` (at infinity).
#[must_use]
pub fn stereographic_from_s3(q: DQuat) -> Option<DVec3> {
    let d = 1.0 + q.w;
    (d > STEREO_INFINITY_TOL).then(|| DVec3::new(q.x, q.y, q.z) / d)
}

/// The inverse stereographic map: `(2p, 1 − |p|²) / (1 + |p|²)` as `(v, w)`, a unit quaternion
/// for every finite `p`.
#[must_use]
pub fn s3_from_stereographic(p: DVec3) -> DQuat {
    let n2 = p.length_squared();
    let v = p * (2.0 / (1.0 + n2));
    DQuat::from_xyzw(v.x, v.y, v.z, (1.0 - n2) / (1.0 + n2))
}

/// Orthographic projection of `q`: drop `w` (q and −q land at opposite points).
#[must_use]
pub fn orthographic_from_s3(q: DQuat) -> DVec3 {
    DVec3::new(q.x, q.y, q.z)
}

/// The point of S³ over `p` on the side of `w`'s sign (`w_negative`): `w = ±√(1 − |p|²)`. `p` is
/// first pulled inside the ball of radius 0.999 (outside it there is no point, and at the rim the
/// two sheets meet).
#[must_use]
pub fn s3_from_orthographic(p: DVec3, w_negative: bool) -> DQuat {
    let n = p.length();
    let p = if n > 0.999 { p * (0.999 / n) } else { p };
    let w = (1.0 - p.length_squared()).sqrt();
    DQuat::from_xyzw(p.x, p.y, p.z, if w_negative { -w } else { w })
}

/// `q` projected to 3-D by `proj`; `None` at infinity (stereographic, near −1).
#[must_use]
pub fn project_s3(proj: S3Projection, q: DQuat) -> Option<DVec3> {
    match proj {
        S3Projection::Stereo => stereographic_from_s3(q),
        S3Projection::Ortho => Some(orthographic_from_s3(q)),
    }
}

/// The unit quaternion that `proj` puts at `p`; orthographically on the sheet of `near`'s `w`
/// sign. `None` only for non-finite `p`.
#[must_use]
pub fn unproject_s3(proj: S3Projection, p: DVec3, near: DQuat) -> Option<DQuat> {
    if !p.is_finite() {
        return None;
    }
    let q = match proj {
        S3Projection::Stereo => s3_from_stereographic(p),
        S3Projection::Ortho => s3_from_orthographic(p, near.w < 0.0),
    };
    quat_normalize(q)
}

/// Radius of the stereographic shell of rotations by `angle` (radians, in `[0, 2π)`):
/// `|v| / (1 + w)` with `w = cos(angle/2)`, `|v| = sin(angle/2)`, i.e. `tan(angle/4)`
/// (90° → tan 22.5°, 180° → 1).
#[must_use]
pub fn stereographic_shell_radius(angle: f64) -> f64 {
    (angle / 4.0).tan()
}

/// `q` seen from `pole`: `pole⁻¹ q` (unit quaternions). An isometry of S³ that takes `pole` to
/// the identity, so after it the stereographic picture has `pole` at the centre and every great
/// circle through `pole` (slerp from it included) as a straight line through the origin.
#[must_use]
pub fn s3_from_pole(pole: DQuat, q: DQuat) -> DQuat {
    pole.conjugate() * q
}

/// The Hopf map S³ → S²: where `q` sends the z axis (`q k q*`). Unit `q`.
#[must_use]
pub fn hopf_base(q: DQuat) -> DVec3 {
    quat_rotate_vector(q, DVec3::Z)
}

/// Which side a unit quaternion multiplies on: `p q` (left) or `q p` (right). Each side, with an
/// axis `u`, has its family of Hopf fibres: the circles `exp(uφ) q` (left) or `q exp(uφ)` (right).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum S3Side {
    Left,
    Right,
}

/// `exp(uφ) = cos φ + u sin φ` for the unit pure quaternion `u` (a rotation by `2φ` about `u`).
/// `None` for a zero or non-finite `axis`.
#[must_use]
pub fn quat_exp_axis(axis: DVec3, phi: f64) -> Option<DQuat> {
    let u = axis.try_normalize()?;
    let s = phi.sin();
    phi.is_finite().then(|| DQuat::from_xyzw(u.x * s, u.y * s, u.z * s, phi.cos()))
}

/// The shortest rotation taking the direction `from` to the direction `to` (any lengths but 0);
/// when they are opposite, a half-turn about an axis perpendicular to both. `None` for zero or
/// non-finite input.
#[must_use]
pub fn quat_from_arc(from: DVec3, to: DVec3) -> Option<DQuat> {
    Some(DQuat::from_rotation_arc(from.try_normalize()?, to.try_normalize()?))
}

/// The point at `phi` (radians, period 2π) of the great circle that `side` multiplication by
/// `exp(axis φ)` traces from `through`: `exp(uφ) q` (left) or `q exp(uφ)` (right). Each such circle
/// is a Hopf fibre of its side's family. `None` for a zero `axis`.
#[must_use]
pub fn s3_fibre_point(side: S3Side, axis: DVec3, through: DQuat, phi: f64) -> Option<DQuat> {
    let e = quat_exp_axis(axis, phi)?;
    Some(match side {
        S3Side::Left => e * through,
        S3Side::Right => through * e,
    })
}

/// A point on the fibre of `side`'s family for `axis` labelled by the unit vector `base`: right
/// fibres `q exp(uφ)` are the points with `q u q* = base` (where `q` sends `u`), left fibres
/// `exp(uφ) q` those with `q* u q = base` (what `q` pulls back to `u`). `None` for zero input.
#[must_use]
pub fn s3_fibre_seed(side: S3Side, axis: DVec3, base: DVec3) -> Option<DQuat> {
    match side {
        S3Side::Right => quat_from_arc(axis, base),
        S3Side::Left => quat_from_arc(base, axis),
    }
}

/// The point at parameter `phi` (radians, period 2π) on the Hopf fibre over the unit vector
/// `base`: `q₀ (cos φ + k sin φ)`, `q₀` the shortest rotation taking z to `base`. Every fibre is a
/// great circle of S³ (right multiplication by the circle through 1 and k), and all of its points
/// send z to `base`. `None` for a zero or non-finite `base`.
#[must_use]
pub fn hopf_fibre_point(base: DVec3, phi: f64) -> Option<DQuat> {
    let q0 = s3_fibre_seed(S3Side::Right, DVec3::Z, base)?;
    s3_fibre_point(S3Side::Right, DVec3::Z, q0, phi)
}

/// The point at `phi` (radians) on the great circle of S³ from unit `a` towards unit `b`:
/// `cos φ a + sin φ b⊥`, `b⊥` the unit part of `b` orthogonal to `a`. `phi` = the angle between
/// them reaches `b`, `π` reaches `−a`. `None` when `b = ±a` (no single circle).
#[must_use]
pub fn great_circle_point(a: DQuat, b: DQuat, phi: f64) -> Option<DQuat> {
    let perp = b - a * a.dot(b);
    let n = perp.length();
    (n > 1e-9 && phi.is_finite()).then(|| a * phi.cos() + perp * (phi.sin() / n))
}

/// The picture of `q` part-way between stereographic (`ortho = 0`, from `−1`) and orthographic
/// (`ortho = 1`, drop `w`): `v / (1 + (1 − ortho) w)`, for animating from one to the other (every
/// step in between is finite except at `−1` when `ortho` is 0). `None` at infinity.
#[must_use]
pub fn blended_from_s3(q: DQuat, ortho: f64) -> Option<DVec3> {
    let m = ortho.clamp(0.0, 1.0);
    let d = 1.0 + (1.0 - m) * q.w;
    (d > STEREO_INFINITY_TOL && q.is_finite()).then(|| DVec3::new(q.x, q.y, q.z) / d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::testing::unit_rng as rng;
    use crate::math::{quat_angle_between, quat_from_axis_angle, slerp};
    use std::f64::consts::{PI, TAU};

    fn random_quat(next: &mut impl FnMut() -> f64) -> DQuat {
        let v = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5);
        quat_from_axis_angle(v, next() * TAU).unwrap_or(DQuat::IDENTITY)
    }

    #[test]
    fn stereographic_known_values() {
        let q = DQuat::from_rotation_z(90f64.to_radians());
        let p = stereographic_from_s3(q).expect("finite");
        assert!((p - DVec3::new(0.0, 0.0, 22.5f64.to_radians().tan())).length() < 1e-12);
        for axis in [DVec3::X, DVec3::new(1.0, 2.0, -3.0).normalize()] {
            let half_turn = DQuat::from_axis_angle(axis, PI);
            let p = stereographic_from_s3(half_turn).expect("finite");
            assert!((p.length() - 1.0).abs() < 1e-12, "180° rotations land on the unit sphere");
        }
        assert_eq!(stereographic_from_s3(DQuat::IDENTITY), Some(DVec3::ZERO));
        assert!(stereographic_from_s3(-DQuat::IDENTITY).is_none(), "−1 is at infinity");
    }

    #[test]
    fn shells_of_equal_angle_are_spheres_of_radius_tan_quarter_angle() {
        let mut next = rng(7);
        for deg in [45.0f64, 90.0, 135.0, 180.0, 270.0] {
            let r = stereographic_shell_radius(deg.to_radians());
            for _ in 0..20 {
                let axis = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5);
                let q = quat_from_axis_angle(axis, deg.to_radians()).expect("axis");
                let p = stereographic_from_s3(q).expect("finite");
                assert!((p.length() - r).abs() < 1e-12, "{deg}°: |p| = {} vs {r}", p.length());
            }
        }
        assert!((stereographic_shell_radius(PI) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn projections_invert() {
        let mut next = rng(11);
        for _ in 0..500 {
            let q = random_quat(&mut next);
            let q = if next() < 0.5 { -q } else { q };
            if let Some(p) = stereographic_from_s3(q) {
                let back = s3_from_stereographic(p);
                assert!((back - q).length() < 1e-11, "{q:?} → {p:?} → {back:?}");
                assert_eq!(unproject_s3(S3Projection::Stereo, p, q).map(|b| (b - q).length() < 1e-11), Some(true));
            }
            let p = orthographic_from_s3(q);
            if p.length() < 0.99 {
                let back = unproject_s3(S3Projection::Ortho, p, q).expect("finite");
                assert!((back - q).length() < 1e-12, "{q:?} → {p:?} → {back:?}");
            }
            // Every finite point has a unit preimage.
            let far = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5) * 1e6;
            let u = s3_from_stereographic(far);
            assert!((u.length() - 1.0).abs() < 1e-12);
        }
        assert_eq!(unproject_s3(S3Projection::Stereo, DVec3::NAN, DQuat::IDENTITY), None);
        // Orthographic: outside the ball the point is pulled to the rim, on the asked-for sheet.
        let rim = s3_from_orthographic(DVec3::new(3.0, 0.0, 0.0), true);
        assert!((rim.length() - 1.0).abs() < 1e-12 && rim.w < 0.0);
    }

    #[test]
    fn orthographic_puts_q_and_minus_q_opposite() {
        let mut next = rng(3);
        for _ in 0..50 {
            let q = random_quat(&mut next);
            assert!((orthographic_from_s3(q) + orthographic_from_s3(-q)).length() < 1e-15);
        }
    }

    #[test]
    fn recentred_great_circles_through_the_pole_are_straight_lines() {
        let mut next = rng(5);
        for _ in 0..50 {
            let (pole, other) = (random_quat(&mut next), random_quat(&mut next));
            assert!(quat_angle_between(s3_from_pole(pole, pole), DQuat::IDENTITY) < 1e-12);
            // An isometry of S³: 4-D dot products are kept.
            let (a, b) = (random_quat(&mut next), random_quat(&mut next));
            assert!((s3_from_pole(pole, a).dot(s3_from_pole(pole, b)) - a.dot(b)).abs() < 1e-12);
            // Slerp from the pole, seen from the pole: every point on one line through 0.
            let dir = stereographic_from_s3(s3_from_pole(pole, slerp(pole, other, 0.5))).expect("finite");
            for k in 1..10 {
                let q = s3_from_pole(pole, slerp(pole, other, f64::from(k) / 10.0));
                let Some(p) = stereographic_from_s3(q) else { continue };
                assert!(p.cross(dir).length() < 1e-9 * (1.0 + p.length()), "{p:?} not along {dir:?}");
            }
        }
    }

    #[test]
    fn hopf_fibres_are_great_circles_over_one_base_point() {
        let mut next = rng(9);
        let bases = [DVec3::Z, -DVec3::Z, DVec3::X, DVec3::new(0.3, -0.5, 0.8)];
        for b in bases.iter().copied().chain((0..20).map(|_| DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5))) {
            let b = b.normalize();
            let q0 = hopf_fibre_point(b, 0.0).expect("base");
            let q1 = hopf_fibre_point(b, PI / 2.0).expect("base");
            // q0 ⊥ q1: the fibre is the great circle cos φ q0 + sin φ q1 of the plane they span.
            assert!(q0.dot(q1).abs() < 1e-12);
            for k in 0..24 {
                let phi = f64::from(k) / 24.0 * TAU;
                let q = hopf_fibre_point(b, phi).expect("base");
                assert!((q.length() - 1.0).abs() < 1e-12);
                assert!((q - (q0 * phi.cos() + q1 * phi.sin())).length() < 1e-12, "on the great circle");
                assert!((hopf_base(q) - b).length() < 1e-12, "over the base point");
            }
        }
        assert_eq!(hopf_fibre_point(DVec3::ZERO, 0.0), None);
        // Fibres over different points never meet.
        let (a, c) = (DVec3::X, DVec3::Y);
        for i in 0..36 {
            for j in 0..36 {
                let p = hopf_fibre_point(a, f64::from(i) * 0.17).expect("a");
                let q = hopf_fibre_point(c, f64::from(j) * 0.17).expect("c");
                assert!((p - q).length() > 0.5);
            }
        }
    }

    /// The 4-D points lie on one great circle: unit, and in the plane of the first two (orthonormal).
    fn assert_great_circle(points: &[DQuat], what: &str) {
        let a = points[0];
        let b = points.iter().map(|p| *p - a * a.dot(*p)).find(|p| p.length() > 1e-3).expect("not all one point");
        let b = b.normalize();
        for p in points {
            assert!((p.length() - 1.0).abs() < 1e-12, "{what}: not unit");
            let in_plane = a * a.dot(*p) + b * b.dot(*p);
            assert!((*p - in_plane).length() < 1e-12, "{what}: off the plane through 0 of the first points");
        }
    }

    #[test]
    fn fibres_of_both_sides_are_great_circles_and_multiplication_slides_along_its_own() {
        let mut next = rng(21);
        for _ in 0..30 {
            let axis = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5);
            let u = axis.normalize();
            let base = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5).normalize();
            for side in [S3Side::Left, S3Side::Right] {
                let seed = s3_fibre_seed(side, axis, base).expect("seed");
                let fibre: Vec<DQuat> = (0..48)
                    .map(|k| s3_fibre_point(side, axis, seed, f64::from(k) / 48.0 * TAU).expect("point"))
                    .collect();
                assert_great_circle(&fibre, "fibre");
                // Every point carries the same label: the base point.
                for q in &fibre {
                    let label = match side {
                        S3Side::Right => quat_rotate_vector(*q, u),
                        S3Side::Left => quat_rotate_vector(q.conjugate(), u),
                    };
                    assert!((label - base).length() < 1e-9, "{side:?}: label {label:?} vs {base:?}");
                }
                // Multiplying by exp(uα) on this side maps the fibre to itself (slides along it).
                let alpha = next() * TAU;
                let e = quat_exp_axis(axis, alpha).expect("axis");
                for q in &fibre {
                    let moved = if side == S3Side::Left { e * *q } else { *q * e };
                    let on = fibre.iter().map(|p| p.dot(moved)).fold(f64::MIN, f64::max);
                    // The nearest sample is within half a step of 2π/48: cos ≥ cos(π/48).
                    assert!(on > (PI / 48.0).cos() - 1e-12, "{side:?}: moved off its fibre ({on})");
                    let label = match side {
                        S3Side::Right => quat_rotate_vector(moved, u),
                        S3Side::Left => quat_rotate_vector(moved.conjugate(), u),
                    };
                    assert!((label - base).length() < 1e-9, "{side:?}: moved to another fibre");
                }
                // The other side's multiplication moves it to another fibre (u not parallel to the label).
                let moved = if side == S3Side::Left { seed * e } else { e * seed };
                let label = match side {
                    S3Side::Right => quat_rotate_vector(moved, u),
                    S3Side::Left => quat_rotate_vector(moved.conjugate(), u),
                };
                let expect_fixed = (alpha.sin()).abs() < 1e-6 || base.cross(u).length() < 1e-6;
                assert!(expect_fixed || (label - base).length() > 1e-6, "{side:?}: other side kept the fibre");
            }
        }
        assert_eq!(quat_exp_axis(DVec3::ZERO, 1.0), None);
        assert_eq!(s3_fibre_seed(S3Side::Left, DVec3::Z, DVec3::ZERO), None);
    }

    #[test]
    fn arc_rotation_takes_one_direction_to_the_other() {
        let mut next = rng(4);
        let mut cases: Vec<(DVec3, DVec3)> =
            vec![(DVec3::Z, -DVec3::Z), (DVec3::X, DVec3::X), (DVec3::Y, -DVec3::Y * 3.0)];
        cases.extend((0..50).map(|_| {
            (DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5), DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5))
        }));
        for (a, b) in cases {
            let q = quat_from_arc(a, b).expect("arc");
            assert!((q.length() - 1.0).abs() < 1e-12);
            assert!((quat_rotate_vector(q, a.normalize()) - b.normalize()).length() < 1e-9, "{a:?} → {b:?}");
            // Shortest: the angle turned is the angle between them.
            let turned = crate::math::quat_rotation_angle(q);
            assert!((turned - a.angle_between(b)).abs() < 1e-6, "{turned} vs {}", a.angle_between(b));
        }
        assert_eq!(quat_from_arc(DVec3::ZERO, DVec3::X), None);
        assert_eq!(quat_from_arc(DVec3::X, DVec3::NAN), None);
    }

    #[test]
    fn great_circle_through_two_points_reaches_them_and_their_antipodes() {
        let mut next = rng(8);
        for _ in 0..50 {
            let (a, b) = (random_quat(&mut next), random_quat(&mut next));
            let omega = a.dot(b).clamp(-1.0, 1.0).acos();
            let at = |phi: f64| great_circle_point(a, b, phi).expect("circle");
            assert!((at(0.0) - a).length() < 1e-12);
            assert!((at(omega) - b).length() < 1e-9, "φ = Ω reaches b");
            assert!((at(PI) + a).length() < 1e-12, "φ = π reaches −a");
            assert!((at(omega + PI) + b).length() < 1e-9, "φ = Ω + π reaches −b");
            let pts: Vec<DQuat> = (0..40).map(|k| at(f64::from(k) * 0.157)).collect();
            assert_great_circle(&pts, "great circle");
            // Its short arc is slerp's.
            assert!((at(omega * 0.3) - slerp(a, b, 0.3)).length() < 1e-9 || a.dot(b) < 0.0);
        }
        assert_eq!(great_circle_point(DQuat::IDENTITY, -DQuat::IDENTITY, 1.0), None);
    }

    #[test]
    fn antipodes_project_by_inversion_and_circles_through_minus_one_are_lines() {
        let mut next = rng(13);
        for _ in 0..200 {
            let q = random_quat(&mut next);
            // q ↦ −q is p ↦ −p / |p|² stereographically (inversion in the 180° shell, then negation).
            let (Some(p), Some(m)) = (stereographic_from_s3(q), stereographic_from_s3(-q)) else { continue };
            if p.length() < 1e-6 {
                continue;
            }
            assert!((m + p / p.length_squared()).length() < 1e-9 * (1.0 + m.length()), "{p:?} vs {m:?}");
            // Orthographically, the antipode is the opposite point.
            assert!((orthographic_from_s3(-q) + orthographic_from_s3(q)).length() < 1e-15);
        }
        // A great circle through −pole, seen from pole: a straight line (not through 0 in general).
        for _ in 0..50 {
            let (pole, other) = (random_quat(&mut next), random_quat(&mut next));
            let pts: Vec<DVec3> = (1..30)
                .filter_map(|k| great_circle_point(-pole, other, f64::from(k) * 0.2))
                .filter_map(|q| stereographic_from_s3(s3_from_pole(pole, q)))
                .filter(|p| p.length() < 1e3)
                .collect();
            let dir = (pts[1] - pts[0]).normalize();
            for p in &pts[2..] {
                let off = (*p - pts[0]).cross(dir).length();
                assert!(off < 1e-7 * (1.0 + p.length()), "off the line by {off}");
            }
        }
    }

    #[test]
    fn blended_projection_runs_from_stereographic_to_orthographic() {
        let mut next = rng(17);
        for _ in 0..100 {
            let q = random_quat(&mut next);
            let q = if next() < 0.5 { -q } else { q };
            if let Some(p) = stereographic_from_s3(q) {
                assert!((blended_from_s3(q, 0.0).expect("finite") - p).length() < 1e-12);
            }
            assert!((blended_from_s3(q, 1.0).expect("finite") - orthographic_from_s3(q)).length() < 1e-15);
            for k in 1..10 {
                let m = f64::from(k) / 10.0;
                let p = blended_from_s3(q, m).expect("finite part-way");
                // The same direction as v: the blend only changes how far out a point sits.
                assert!(p.cross(orthographic_from_s3(q)).length() < 1e-12);
                assert!(p.length() <= 1.0 / m + 1e-12);
            }
        }
        assert!(blended_from_s3(-DQuat::IDENTITY, 0.0).is_none());
        assert_eq!(blended_from_s3(-DQuat::IDENTITY, 0.5), Some(DVec3::ZERO));
    }
}
