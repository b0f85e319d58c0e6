//! What a correct answer is ([`Target`]) and the one checker for every exercise: parse the
//! answer text (a bad one is an [`AnswerError`], never an attempt), compare with tolerances
//! that fit the question, and say how far off it is.

use glam::{DQuat, DVec3};

use super::{AnswerError, Verdict};
use crate::math::{
    EulerSeq, OrthoMethod, euler_from_quat_deg, matrix_from_rows, orthonormality_error, quat_angle_between,
    quat_from_euler_deg, quat_from_wxyz, quat_normalize, to_canonical,
};
use crate::spec::hash::HashState;
use crate::spec::rotation::{
    ParseOptions, ParsedRotation, SpecForm, excerpt, format_axis_angle_spec, format_euler_spec, format_matrix_spec,
    format_number, format_quat_spec, format_rotvec_spec, parse_number, parse_rotation, parse_rotation_list,
    parse_rotation_with,
};

/// How a rotation answer is compared.
#[derive(Clone, Debug, PartialEq)]
pub enum RotRule {
    /// Any spec form; `q` and `−q` are the same answer.
    Any,
    /// Any spec form except this prefix (the form the question was given in).
    NotForm(&'static str),
    /// A quaternion (`wxyz:` / `xyzw:`) whose sign matters (a point of S³, not a rotation).
    Signed,
}

/// A wrong answer worth naming: within the tolerance of `q`, the message says what it is.
#[derive(Clone, Debug, PartialEq)]
pub struct Trap {
    pub q: DQuat,
    pub message: String,
}

/// What a correct answer is, with its tolerance.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// A rotation in any spec form, within `tol_deg` (rotation distance).
    Rotation { q: DQuat, tol_deg: f64, rule: RotRule, traps: Vec<Trap> },
    /// A vector `x,y,z` within `tol` (Euclidean distance).
    Vector { v: DVec3, tol: f64 },
    /// A number within `tol`; `degrees`: an angle (`°`/`deg` allowed, `rad` converted); `period`:
    /// values that differ by a multiple of it are the same answer; `traps`: wrong values worth
    /// naming (within `tol` of one, its message is the verdict's).
    Number { x: f64, tol: f64, degrees: bool, period: Option<f64>, traps: Vec<(f64, String)> },
    /// One of `options` (case-insensitive); `why_not[i]`: why option `i` is wrong, the
    /// misconception it matches (said when it is chosen; empty for the correct one).
    Choice { options: Vec<&'static str>, correct: usize, why_not: Vec<String> },
    /// Another Euler triple in `seq` of the rotation that `given` (degrees) is.
    EulerOther { seq: EulerSeq, given: [f64; 3], tol_deg: f64 },
    /// A gimbal state (`scene=gimbal&seq=…&rot=…`) at lock in `seq`, reached by turning only the
    /// middle ring from `start` (degrees).
    GimbalLock { seq: EulerSeq, start: [f64; 3], tol_deg: f64 },
    /// A state of `scene` whose `key` (first spec of a `;` list) is `q` within `tol_deg`.
    StateRotation { scene: &'static str, key: &'static str, q: DQuat, tol_deg: f64 },
}

fn bad(part: impl Into<String>, message: impl Into<String>) -> AnswerError {
    AnswerError { part: part.into(), message: message.into() }
}

/// "12.3°" (one decimal below 100°, whole degrees above).
pub fn deg_text(d: f64) -> String {
    if d.abs() >= 100.0 { format!("{d:.0}°") } else { format!("{d:.1}°") }
}

/// The score of a wrong answer `err` away, with tolerance `tol`: `tol / err` (half at twice
/// the tolerance), below 1.
fn partial(err: f64, tol: f64) -> f64 {
    if err.is_finite() && err > 0.0 { (tol / err).clamp(0.0, 0.99) } else { 0.0 }
}

fn verdict(correct: bool, score: f64, message: impl Into<String>, off: Option<String>, norm: String) -> Verdict {
    Verdict {
        correct,
        score: if correct { 1.0 } else { score },
        message: message.into(),
        off_by: off,
        normalized: norm,
    }
}

/// How far from orthonormal a typed answer matrix may be (`‖MᵀM − I‖_F`): a matrix rounded to
/// 4 decimals is accepted (projected onto the nearest rotation), a wrong one is still an error.
pub const ANSWER_MATRIX_TOL: f64 = 1e-3;

fn rot_answer(text: &str) -> Result<ParsedRotation, AnswerError> {
    let strict = parse_rotation(text);
    let Err(e) = strict else { return strict.map_err(|e| bad(e.part, e.message)) };
    let opts = ParseOptions { orthonormalize: Some(OrthoMethod::Polar) };
    match parse_rotation_with(text, &opts) {
        Ok(r) => match &r.form {
            SpecForm::Matrix { rows, .. } if orthonormality_error(matrix_from_rows(*rows)) <= ANSWER_MATRIX_TOL => {
                Ok(r)
            }
            _ => Err(bad(e.part, e.message)),
        },
        Err(_) => Err(bad(e.part, e.message)),
    }
}

/// The quaternion exactly as typed, sign kept (normalized).
fn signed_quat(r: &ParsedRotation) -> Option<DQuat> {
    match &r.form {
        SpecForm::Quat { raw, .. } => quat_normalize(quat_from_wxyz(*raw)),
        _ => None,
    }
}

/// `wxyz:` of `q` with its sign kept.
pub fn signed_spec(q: DQuat) -> String {
    crate::spec::rotation::format_signed_quat_spec(q)
}

/// The angle on S³ turned into a rotation distance that keeps the sign: `2 acos(p·q)` in
/// degrees, 0..360 (`−q` is 360° away).
fn signed_distance_deg(p: DQuat, q: DQuat) -> f64 {
    let d = p.dot(q).clamp(-1.0, 1.0);
    let v = (p - q * d).length();
    2.0 * v.atan2(d).to_degrees()
}

/// Parses `x,y,z`, optionally in `( )` or `[ ]`, spaces allowed.
pub fn parse_vector(text: &str) -> Result<DVec3, AnswerError> {
    let t = text.trim();
    let t = t
        .strip_prefix('(')
        .and_then(|s| s.strip_suffix(')'))
        .or_else(|| t.strip_prefix('[').and_then(|s| s.strip_suffix(']')))
        .unwrap_or(t);
    if t.len() > 400 {
        return Err(bad("vector", "too long"));
    }
    let parts: Vec<&str> = t.split(',').collect();
    if parts.len() != 3 {
        let n = if t.trim().is_empty() { 0 } else { parts.len() };
        return Err(bad(format!("vector {}", excerpt(text)), format!("expected 3 numbers x,y,z, got {n}")));
    }
    let mut v = [0.0; 3];
    for (i, p) in parts.iter().enumerate() {
        v[i] = parse_number(p, &format!("vector component {} of 3", i + 1)).map_err(|e| bad(e.part, e.message))?;
    }
    Ok(DVec3::from_array(v))
}

/// Parses a number; with `degrees`, an optional `°`/`deg` suffix, or `rad` (converted).
pub fn parse_answer_number(text: &str, degrees: bool) -> Result<f64, AnswerError> {
    let t = text.trim();
    if t.len() > 200 {
        return Err(bad("number", "too long"));
    }
    let (body, scale) = if degrees {
        if let Some(b) = t.strip_suffix("rad") {
            (b, 180.0 / std::f64::consts::PI)
        } else if let Some(b) = t.strip_suffix('°').or_else(|| t.strip_suffix("deg")) {
            (b, 1.0)
        } else {
            (t, 1.0)
        }
    } else {
        (t, 1.0)
    };
    parse_number(body, "number").map(|x| x * scale).map_err(|e| {
        let unit = if degrees { " (degrees; add rad for radians)" } else { "" };
        bad(e.part, format!("{}{unit}", e.message))
    })
}

fn choice_key(s: &str) -> String {
    let s = s.trim().replace('−', "-").to_lowercase();
    // `x` means `+x` where the options are signed axes.
    if s.len() == 1 && "xyz".contains(s.as_str()) { format!("+{s}") } else { s }
}

fn state_of(text: &str, scene: &str) -> Result<HashState, AnswerError> {
    if text.len() > 8192 {
        return Err(bad("state", "too long"));
    }
    let st = HashState::parse(text.trim());
    match st.get("scene") {
        Some(s) if s == scene => Ok(st),
        Some(s) => Err(bad(format!("state scene={}", excerpt(s)), format!("expected a state of the {scene} scene"))),
        None => Err(bad("state", format!("no scene= (expected scene={scene}&…)"))),
    }
}

fn wrap180(a: f64) -> f64 {
    let r = (a + 180.0).rem_euclid(360.0) - 180.0;
    if r == -180.0 { 180.0 } else { r }
}

/// Distance of `x` from `y` modulo `period` (or plain).
fn num_distance(x: f64, y: f64, period: Option<f64>) -> f64 {
    match period {
        Some(p) => {
            let d = (x - y).rem_euclid(p);
            d.min(p - d)
        }
        None => (x - y).abs(),
    }
}

impl Target {
    /// Checks `answer` (see the module docs).
    pub fn check(&self, answer: &str) -> Result<Verdict, AnswerError> {
        match self {
            Target::Rotation { q, tol_deg, rule, traps } => check_rotation(answer, *q, *tol_deg, rule, traps),
            Target::Vector { v, tol } => check_vector(answer, *v, *tol),
            Target::Number { x, tol, degrees, period, traps } => {
                check_number(answer, *x, *tol, *degrees, *period, traps)
            }
            Target::Choice { options, correct, why_not } => check_choice(answer, options, *correct, why_not),
            Target::EulerOther { seq, given, tol_deg } => check_euler_other(answer, *seq, *given, *tol_deg),
            Target::GimbalLock { seq, start, tol_deg } => check_gimbal_lock(answer, *seq, *start, *tol_deg),
            Target::StateRotation { scene, key, q, tol_deg } => check_state_rotation(answer, scene, key, *q, *tol_deg),
        }
    }

    /// The canonical correct answer (text that [`Target::check`] accepts).
    pub fn solution(&self) -> String {
        match self {
            Target::Rotation { q, rule, .. } => match rule {
                RotRule::Signed => signed_spec(*q),
                RotRule::NotForm("axis-angle") => format_quat_spec(*q),
                _ => format_axis_angle_spec(*q),
            },
            Target::Vector { v, .. } => fmt_vec(*v),
            Target::Number { x, .. } => format_number(*x),
            Target::Choice { options, correct, .. } => options.get(*correct).copied().unwrap_or_default().to_owned(),
            Target::EulerOther { seq, given, .. } => format_euler_spec(*seq, other_triple(*seq, *given)),
            Target::GimbalLock { seq, start, .. } => gimbal_state(*seq, locked_triple(*seq, *start, false)),
            Target::StateRotation { scene, key, q, .. } => format!("scene={scene}&{key}={}", format_quat_spec(*q)),
        }
    }

    /// Other answers the exercise promises to accept (other spec forms, `−q`, the other Euler
    /// triple, degrees/radians, …): each checks correct.
    pub fn equivalents(&self) -> Vec<String> {
        match self {
            Target::Rotation { q, rule: RotRule::Signed, .. } => signed_equivalents(*q),
            Target::Rotation { q, rule, .. } => rotation_equivalents(*q, rule),
            Target::Vector { v, .. } => vec![
                format!("({}, {}, {})", format_number(v.x), format_number(v.y), format_number(v.z)),
                format!("[{} {} {}]", format_number(v.x), format_number(v.y), format_number(v.z)).replace(' ', ","),
            ],
            Target::Number { x, degrees, period, .. } => {
                let mut v = vec![format!(" {} ", format_number(*x))];
                if *degrees {
                    v.push(format!("{}°", format_number(*x)));
                    v.push(format!("{}rad", format_number(x.to_radians())));
                }
                if let Some(p) = period {
                    v.push(format_number(*x - p));
                }
                v
            }
            Target::Choice { options, correct, .. } => {
                let o = options.get(*correct).copied().unwrap_or_default();
                vec![o.to_uppercase(), format!("  {o} ")]
            }
            Target::EulerOther { seq, given, .. } => {
                let o = other_triple(*seq, *given);
                vec![
                    format_euler_spec(*seq, [o[0] + 360.0, o[1], o[2] - 360.0]),
                    format!("euler-rad:{}:{}", seq.name(), o.map(|a| format_number(a.to_radians())).join(",")),
                ]
            }
            Target::GimbalLock { seq, start, .. } => vec![gimbal_state(*seq, locked_triple(*seq, *start, true)), {
                let a = locked_triple(*seq, *start, false);
                gimbal_state(*seq, [a[0] + 360.0, a[1], a[2] - 360.0])
            }],
            Target::StateRotation { scene, key, q, .. } => state_rotation_equivalents(scene, key, *q),
        }
    }

    /// The solution pushed past 2.5 times the tolerance (checks incorrect).
    pub fn near_miss(&self) -> String {
        match self {
            Target::Rotation { q, tol_deg, rule, .. } => {
                let p = nudge(*q, 2.5 * tol_deg);
                if *rule == RotRule::Signed { signed_spec(p) } else { format_quat_spec(p) }
            }
            Target::Vector { v, tol } => {
                let dir = if v.length() > 1e-9 { v.any_orthonormal_vector() } else { DVec3::X };
                fmt_vec(*v + dir * 2.5 * tol)
            }
            Target::Number { x, tol, .. } => format_number(*x + 2.5 * tol),
            Target::Choice { options, correct, .. } => {
                options.get((*correct + 1) % options.len().max(1)).copied().unwrap_or_default().to_owned()
            }
            Target::EulerOther { seq, given, tol_deg } => {
                let o = other_triple(*seq, *given);
                // Turning the middle angle by δ turns the rotation by exactly δ.
                format_euler_spec(*seq, [o[0], o[1] + 2.5 * tol_deg, o[2]])
            }
            Target::GimbalLock { seq, start, tol_deg } => {
                let a = locked_triple(*seq, *start, false);
                let toward = if start[1] > a[1] { 1.0 } else { -1.0 };
                gimbal_state(*seq, [a[0], a[1] + toward * 2.5 * tol_deg, a[2]])
            }
            Target::StateRotation { scene, key, q, tol_deg } => {
                format!("scene={scene}&{key}={}", format_quat_spec(nudge(*q, 2.5 * tol_deg)))
            }
        }
    }
}

/// `q` turned a further `deg` degrees about an axis not its own.
fn nudge(q: DQuat, deg: f64) -> DQuat {
    let axis = DVec3::new(0.3, -0.5, 0.81).normalize();
    q * DQuat::from_axis_angle(axis, deg.to_radians())
}

/// `x,y,z` with [`format_number`].
pub fn fmt_vec(v: DVec3) -> String {
    format!("{},{},{}", format_number(v.x), format_number(v.y), format_number(v.z))
}

/// The other Euler triple of the rotation `given` is (degrees, wrapped to (−180°, 180°]).
pub fn other_triple(seq: EulerSeq, given: [f64; 3]) -> [f64; 3] {
    let mid = if seq.is_proper() { -given[1] } else { 180.0 - given[1] };
    [wrap180(given[0] + 180.0), wrap180(mid), wrap180(given[2] + 180.0)]
}

/// `start` with its middle angle at the singular value nearest to it (or the other one).
pub fn locked_triple(seq: EulerSeq, start: [f64; 3], other: bool) -> [f64; 3] {
    let s = seq.singular_middle_angles().map(f64::to_degrees);
    let near = if (start[1] - s[0]).abs() <= (start[1] - s[1]).abs() { 0 } else { 1 };
    let i = if other { 1 - near } else { near };
    [start[0], s[i], start[2]]
}

/// `scene=gimbal&seq=SEQ&rot=euler:SEQ:a,b,c`.
pub fn gimbal_state(seq: EulerSeq, a: [f64; 3]) -> String {
    format!("scene=gimbal&seq={}&rot={}", seq.name(), format_euler_spec(seq, a))
}

/// [`Target::Vector`]'s check: within `tol` of `v`; a miss says how far off (and by what angle),
/// and names the opposite vector or a changed length.
fn check_vector(answer: &str, v: DVec3, tol: f64) -> Result<Verdict, AnswerError> {
    let a = parse_vector(answer)?;
    let err = (a - v).length();
    let norm = fmt_vec(a);
    if err <= tol {
        return Ok(verdict(true, 1.0, "correct", None, norm));
    }
    let mut off = format!("{} away", format_number(err));
    if a.length() > 1e-9 && v.length() > 1e-9 {
        let ang = a.normalize().dot(v.normalize()).clamp(-1.0, 1.0).acos().to_degrees();
        off.push_str(&format!(" ({} off in direction)", deg_text(ang)));
    }
    let msg = if (a + v).length() <= tol {
        "incorrect: the opposite vector (turned the other way round?)"
    } else if (a.length() - v.length()).abs() > tol {
        "incorrect: a rotation keeps lengths, and this vector's length is not the original's"
    } else {
        "incorrect"
    };
    Ok(verdict(false, partial(err, tol), msg, Some(off), norm))
}

/// [`Target::Number`]'s check: within `tol` of `x` (modulo `period`); a miss says how far off,
/// and which way or which slip ([`number_slip`]).
fn check_number(
    answer: &str,
    x: f64,
    tol: f64,
    degrees: bool,
    period: Option<f64>,
    traps: &[(f64, String)],
) -> Result<Verdict, AnswerError> {
    let a = parse_answer_number(answer, degrees)?;
    let err = num_distance(a, x, period);
    let norm = format_number(a);
    if err <= tol {
        return Ok(verdict(true, 1.0, "correct", None, norm));
    }
    let off = if degrees { format!("{} off", deg_text(err)) } else { format!("off by {}", format_number(err)) };
    let how = number_slip(a, err, x, tol, period, traps);
    Ok(verdict(false, partial(err, tol), format!("incorrect: {how}"), Some(off), norm))
}

/// What a wrong number `a` (`err` from `x`) is: the slips worth naming are the exercise's own
/// traps, the sign, or a factor of two (θ against θ/2); otherwise too small or too large.
fn number_slip(a: f64, err: f64, x: f64, tol: f64, period: Option<f64>, traps: &[(f64, String)]) -> String {
    let dir =
        if num_distance(a + err, x, period) < num_distance(a - err, x, period) { "too small" } else { "too large" };
    let near = |y: f64| num_distance(a, y, period) <= tol && num_distance(y, x, period) > tol;
    if let Some((_, m)) = traps.iter().find(|(y, _)| near(*y)) {
        m.clone()
    } else if near(-x) {
        "the right size with the wrong sign".to_owned()
    } else if near(x / 2.0) {
        format!("{dir}: half the right value")
    } else if near(2.0 * x) {
        format!("{dir}: twice the right value")
    } else {
        dir.to_owned()
    }
}

/// [`Target::Choice`]'s check: the answer must name one of `options` (else it is an
/// [`AnswerError`]); a wrong one gets its `why_not`.
fn check_choice(
    answer: &str,
    options: &[&'static str],
    correct: usize,
    why_not: &[String],
) -> Result<Verdict, AnswerError> {
    let k = choice_key(answer);
    let Some(i) = options.iter().position(|o| choice_key(o) == k) else {
        return Err(bad(format!("choice {}", excerpt(answer)), format!("expected one of {}", options.join(", "))));
    };
    let norm = options[i].to_owned();
    Ok(if i == correct {
        verdict(true, 1.0, "correct", None, norm)
    } else {
        let why = why_not.get(i).filter(|w| !w.is_empty()).map_or("incorrect", String::as_str);
        verdict(false, 0.0, why, None, norm)
    })
}

/// [`Target::StateRotation`]'s check: a state of `scene` whose `key` (its first spec) is `q`
/// within `tol` degrees.
fn check_state_rotation(answer: &str, scene: &str, key: &str, q: DQuat, tol: f64) -> Result<Verdict, AnswerError> {
    let st = state_of(answer, scene)?;
    let Some(v) = st.get(key) else {
        return Err(bad("state", format!("no {key}= in the state")));
    };
    let list = parse_rotation_list(v, &Default::default()).map_err(|e| bad(format!("{key}= {}", e.part), e.message))?;
    let Some(first) = list.first() else {
        return Err(bad(format!("{key}="), "empty"));
    };
    let err = quat_angle_between(first.quat, q).to_degrees();
    let norm = format!("scene={scene}&{key}={}", format_quat_spec(first.quat));
    Ok(if err <= tol {
        verdict(true, 1.0, "correct: it matches", None, norm)
    } else {
        verdict(false, partial(err, tol), "not yet", Some(format!("{} away", deg_text(err))), norm)
    })
}

/// Equivalent answers for a [`RotRule::Signed`] quaternion: the same point of S³ as `xyzw:`, and
/// scaled by two (answers are normalised, the sign is kept).
fn signed_equivalents(q: DQuat) -> Vec<String> {
    vec![
        format!("xyzw:{},{},{},{}", format_number(q.x), format_number(q.y), format_number(q.z), format_number(q.w)),
        format!(
            "wxyz:{},{},{},{}",
            format_number(2.0 * q.w),
            format_number(2.0 * q.x),
            format_number(2.0 * q.y),
            format_number(2.0 * q.z)
        ),
    ]
}

/// Equivalent answers for a rotation compared by `rule` (not [`RotRule::Signed`]): `−q`, and `q`
/// in every spec form (Euler in degrees and in radians), less the form a
/// [`RotRule::NotForm`] rules out.
fn rotation_equivalents(q: DQuat, rule: &RotRule) -> Vec<String> {
    let mut v = vec![
        signed_spec(-to_canonical(q)),
        format_quat_spec(q),
        format_rotvec_spec(q),
        format_matrix_spec(q),
        format_euler_spec(EulerSeq::ALL[5], euler_from_quat_deg(EulerSeq::ALL[5], q).angles),
        format!("euler-rad:ZXZ:{}", {
            let a = crate::math::euler_from_quat(EulerSeq::ALL[22], q).angles;
            a.map(format_number).join(",")
        }),
        format_axis_angle_spec(q),
    ];
    if let RotRule::NotForm(f) = rule {
        v.retain(|s| !s.starts_with(&format!("{f}:")));
    }
    v
}

/// Equivalent states for [`Target::StateRotation`]: `−q`, the keys in the other order with `q`
/// as XYZ Euler angles, and for the arcball scene a second (ignored) rotation after the first.
fn state_rotation_equivalents(scene: &str, key: &str, q: DQuat) -> Vec<String> {
    let xyz = EulerSeq::ALL[0];
    let mut v = vec![
        format!("scene={scene}&{key}={}", signed_spec(-to_canonical(q))),
        format!("{key}={}&scene={scene}", format_euler_spec(xyz, euler_from_quat_deg(xyz, q).angles)),
    ];
    if scene == "arcball" {
        // The arcball view's rotation first, then the gltb view's.
        v.push(format!("scene={scene}&{key}={};wxyz:1,0,0,0", format_axis_angle_spec(q)));
    }
    v
}

fn check_rotation(answer: &str, q: DQuat, tol: f64, rule: &RotRule, traps: &[Trap]) -> Result<Verdict, AnswerError> {
    let r = rot_answer(answer)?;
    let prefix = answer.trim().split(':').next().unwrap_or("").trim();
    match rule {
        RotRule::NotForm(f) if prefix == *f => {
            return Err(bad(format!("form {f}"), format!("give it in another form than {f}: (that is the point)")));
        }
        RotRule::Signed => {
            let Some(p) = signed_quat(&r) else {
                return Err(bad(
                    format!("form {}", excerpt(prefix)),
                    "give the quaternion itself (wxyz:… or xyzw:…): here the sign matters",
                ));
            };
            let err = signed_distance_deg(p, q);
            let norm = signed_spec(p);
            if err <= tol {
                return Ok(verdict(true, 1.0, "correct", None, norm));
            }
            if let Some(t) = traps.iter().find(|t| signed_distance_deg(p, t.q) <= tol) {
                return Ok(verdict(
                    false,
                    0.0,
                    t.message.clone(),
                    Some(format!("{} away on S³", deg_text(err / 2.0))),
                    norm,
                ));
            }
            if 360.0 - err <= tol {
                return Ok(verdict(
                    false,
                    0.5,
                    "the right rotation but the other quaternion: −q, the opposite point of S³",
                    Some("180° away on S³".to_owned()),
                    norm,
                ));
            }
            return Ok(verdict(false, partial(err, tol), "incorrect", Some(format!("{} away", deg_text(err))), norm));
        }
        _ => {}
    }
    let err = quat_angle_between(r.quat, q).to_degrees();
    let norm = format_quat_spec(r.quat);
    if err <= tol {
        return Ok(verdict(true, 1.0, "correct", None, norm));
    }
    if let Some(t) = traps.iter().find(|t| quat_angle_between(r.quat, t.q).to_degrees() <= tol) {
        return Ok(verdict(false, 0.0, t.message.clone(), Some(format!("{} away", deg_text(err))), norm));
    }
    Ok(verdict(false, partial(err, tol), "incorrect", Some(format!("{} away", deg_text(err))), norm))
}

fn check_euler_other(answer: &str, seq: EulerSeq, given: [f64; 3], tol: f64) -> Result<Verdict, AnswerError> {
    let r = rot_answer(answer)?;
    let Some((s, angles)) = r.euler() else {
        return Err(bad("form", format!("give Euler angles: euler:{0}:A,B,C (or euler-rad:{0}:…)", seq.name())));
    };
    if s != seq {
        return Err(bad(format!("euler sequence {}", s.name()), format!("give the triple in {} as asked", seq.name())));
    }
    let deg = angles.map(f64::to_degrees);
    let norm = format_euler_spec(seq, deg);
    let target = quat_from_euler_deg(seq, given);
    let err = quat_angle_between(r.quat, target).to_degrees();
    if err > tol {
        return Ok(verdict(
            false,
            partial(err, tol),
            "not the same orientation",
            Some(format!("{} away", deg_text(err))),
            norm,
        ));
    }
    let same = (0..3).all(|i| num_distance(deg[i], given[i], Some(360.0)) <= tol);
    if same {
        return Ok(verdict(false, 0.0, "that is the triple you were given (up to 360°): find another", None, norm));
    }
    Ok(verdict(true, 1.0, "correct: a second triple for the same orientation", None, norm))
}

fn check_gimbal_lock(answer: &str, seq0: EulerSeq, start: [f64; 3], tol: f64) -> Result<Verdict, AnswerError> {
    let st = state_of(answer, "gimbal")?;
    let seq = match st.get("seq") {
        None => seq0,
        Some(v) => EulerSeq::from_name(v).map_err(|e| bad(format!("seq={}", excerpt(v)), e.to_string()))?,
    };
    let Some(v) = st.get("rot") else {
        return Err(bad("state", "no rot= in the state"));
    };
    let r = parse_rotation(v).map_err(|e| bad(format!("rot= {}", e.part), e.message))?;
    let a = match r.euler() {
        Some((s, a)) if s == seq => a.map(f64::to_degrees),
        _ => euler_from_quat_deg(seq, r.quat).angles,
    };
    let norm = gimbal_state(seq, a);
    if seq != seq0 {
        return Ok(verdict(
            false,
            0.0,
            format!("this is the {} gimbal; the exercise is about {}", seq.name(), seq0.name()),
            None,
            norm,
        ));
    }
    let s = seq.singular_middle_angles().map(f64::to_degrees);
    let dist = s.iter().map(|x| num_distance(a[1], *x, Some(360.0))).fold(f64::INFINITY, f64::min);
    let moved = (num_distance(a[0], start[0], Some(360.0))).max(num_distance(a[2], start[2], Some(360.0)));
    if dist > tol {
        return Ok(verdict(
            false,
            partial(dist, tol),
            "not locked yet",
            Some(format!("middle angle {} from lock", deg_text(dist))),
            norm,
        ));
    }
    if moved > tol {
        return Ok(verdict(
            false,
            0.5,
            "locked, but the outer and inner rings moved too: turn only the middle ring",
            Some(format!("{} turned on the other rings", deg_text(moved))),
            norm,
        ));
    }
    Ok(verdict(true, 1.0, "correct: the outer and inner axes line up (gimbal lock)", None, norm))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_take_units_and_vectors_brackets() {
        assert_eq!(parse_answer_number("90°", true).unwrap(), 90.0);
        assert!((parse_answer_number("1.5707963267948966rad", true).unwrap() - 90.0).abs() < 1e-9);
        assert!(parse_answer_number("90°", false).is_err());
        assert_eq!(parse_vector("(1, 2, 3)").unwrap(), DVec3::new(1.0, 2.0, 3.0));
        assert_eq!(parse_vector("[1,2,3]").unwrap(), DVec3::new(1.0, 2.0, 3.0));
        let e = parse_vector("1,x,3").unwrap_err();
        assert!(e.part.contains("component 2"), "{e:?}");
        assert_eq!(wrap180(-180.0), 180.0);
        assert_eq!(num_distance(359.0, 1.0, Some(360.0)), 2.0);
    }

    #[test]
    fn signed_distance_is_zero_for_q_and_360_for_minus_q() {
        let q = DQuat::from_axis_angle(DVec3::Y, 1.0);
        assert!(signed_distance_deg(q, q) < 1e-6);
        assert!((signed_distance_deg(q, -q) - 360.0).abs() < 1e-6);
    }
}
