//! A rotation as code for other libraries, so students can paste it where they work. Each
//! snippet builds the same active rotation; the quaternion order differs per library.

use glam::DQuat;

/// Libraries a rotation can be copied for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CodeTarget {
    /// scipy.spatial.transform.Rotation (scalar-last quaternion).
    Scipy,
    /// Rust glam (`DQuat::from_xyzw`).
    Glam,
    /// three.js (`THREE.Quaternion(x, y, z, w)`).
    ThreeJs,
    /// C++ Eigen (`Eigen::Quaterniond(w, x, y, z)`: scalar first in the constructor).
    Eigen,
}

impl CodeTarget {
    pub const ALL: [CodeTarget; 4] = [CodeTarget::Scipy, CodeTarget::Glam, CodeTarget::ThreeJs, CodeTarget::Eigen];

    pub fn name(self) -> &'static str {
        match self {
            CodeTarget::Scipy => "scipy",
            CodeTarget::Glam => "glam",
            CodeTarget::ThreeJs => "three.js",
            CodeTarget::Eigen => "Eigen",
        }
    }
}

/// `q` (unit; printed with the canonical sign) as a line of code for `target`.
pub fn rotation_code(target: CodeTarget, q: DQuat) -> String {
    let q = crate::math::to_canonical(q);
    let n = |x: f64| {
        let s = format!("{x:.9}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" { "0".to_owned() } else { s.to_owned() }
    };
    let (x, y, z, w) = (n(q.x), n(q.y), n(q.z), n(q.w));
    match target {
        CodeTarget::Scipy => format!("Rotation.from_quat([{x}, {y}, {z}, {w}])  # x, y, z, w"),
        CodeTarget::Glam => format!("DQuat::from_xyzw({x}, {y}, {z}, {w})"),
        CodeTarget::ThreeJs => format!("new THREE.Quaternion({x}, {y}, {z}, {w})"),
        CodeTarget::Eigen => format!("Eigen::Quaterniond q({w}, {x}, {y}, {z});  // w, x, y, z"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_snippets() {
        let q = DQuat::from_xyzw(0.5, 0.5, 0.5, 0.5);
        assert_eq!(rotation_code(CodeTarget::Scipy, q), "Rotation.from_quat([0.5, 0.5, 0.5, 0.5])  # x, y, z, w");
        let z90 = DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2);
        assert_eq!(rotation_code(CodeTarget::Glam, z90), "DQuat::from_xyzw(0, 0, 0.707106781, 0.707106781)");
        assert_eq!(rotation_code(CodeTarget::ThreeJs, -z90), "new THREE.Quaternion(0, 0, 0.707106781, 0.707106781)");
        assert_eq!(
            rotation_code(CodeTarget::Eigen, DQuat::IDENTITY),
            "Eigen::Quaterniond q(1, 0, 0, 0);  // w, x, y, z"
        );
    }
}
