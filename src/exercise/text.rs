//! Numbers, vectors and rotations in question and answer text.

use glam::{DQuat, DVec3};

use crate::spec::rotation::format_number;

/// A number as in specs (about 6 significant digits).
pub fn num(x: f64) -> String {
    format_number(x)
}

/// A number rounded to `d` decimals, trailing zeros trimmed.
pub fn round(x: f64, d: usize) -> String {
    let s = format!("{x:.d$}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s };
    if s == "-0" { "0".to_owned() } else { s }
}

/// `30°`.
pub fn deg(x: f64) -> String {
    format!("{}°", format_number(x))
}

/// `(x, y, z)`.
pub fn vec3(v: DVec3) -> String {
    format!("({}, {}, {})", format_number(v.x), format_number(v.y), format_number(v.z))
}

/// `(x, y, z)` rounded to `d` decimals.
pub fn vec3r(v: DVec3, d: usize) -> String {
    format!("({}, {}, {})", round(v.x, d), round(v.y, d), round(v.z, d))
}

/// `x,y,z` (a URL value or a vector answer).
pub fn csv3(v: DVec3) -> String {
    format!("{},{},{}", format_number(v.x), format_number(v.y), format_number(v.z))
}

/// `(w, x, y, z)` rounded to 4 decimals.
pub fn quat4(q: DQuat) -> String {
    format!("({}, {}, {}, {})", round(q.w, 4), round(q.x, 4), round(q.y, 4), round(q.z, 4))
}

/// `axis-angle:X,Y,Z,DEG` as typed (axis not normalized).
pub fn axis_angle(axis: DVec3, deg: f64) -> String {
    format!("axis-angle:{},{}", csv3(axis), format_number(deg))
}

/// `θ about (x, y, z)`.
pub fn about(axis: DVec3, d: f64) -> String {
    format!("{} about {}", deg(d), vec3(axis))
}

/// Tait–Bryan or proper Euler, extrinsic or intrinsic, in words.
pub fn seq_words(seq: crate::math::EulerSeq) -> String {
    format!("{} {}", if seq.is_extrinsic() { "extrinsic (fixed axes)" } else { "intrinsic (moving axes)" }, seq.name())
}
