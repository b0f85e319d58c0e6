//! A scene's URL keys, declared once: a table of [`Key`]s, each with its name, how its value
//! is read into the scene and how it is written back. Reading, writing, the notes for bad
//! values and the list of keys a scene knows all come from the table, so every scene treats
//! its keys the same way: an absent key keeps the default, a bad value is reported as
//! `key=value: why (using the default)` and changes nothing, a value with warnings (a
//! non-unit quaternion) is used and its warnings are shown.

use glam::DQuat;

use crate::math::{EulerSeq, InterpMethod, S3Projection};
use crate::spec::hash::{HashState, value};
use crate::spec::rotation::{ParseOptions, ParsedRotation, parse_rotation, parse_rotation_list};

/// What a key's `read` gets besides its value: the whole state (for the few keys whose
/// meaning depends on whether another was given) and a place for warnings.
pub struct Input<'a> {
    pub hash: &'a HashState,
    pub warnings: Vec<String>,
}

/// One URL key of a scene `S`.
pub struct Key<S: 'static> {
    pub name: &'static str,
    /// Reads the raw (decoded) value into the scene. On `Err` the scene must be left as it
    /// was (the key keeps its default). Keys are read in table order.
    pub read: fn(&mut S, &str, &mut Input<'_>) -> Result<(), String>,
    /// The value to write, or `None` to leave the key out (at its default or not in use).
    pub write: fn(&S) -> Option<String>,
}

/// Applies every key of `keys` present in `state` to `scene`, reporting bad values in `notes`.
pub fn read<S>(keys: &[Key<S>], scene: &mut S, state: &HashState, notes: &mut Vec<String>) {
    for k in keys {
        let Some(v) = state.get(k.name) else { continue };
        let mut input = Input { hash: state, warnings: Vec::new() };
        match (k.read)(scene, v, &mut input) {
            Ok(()) => notes.extend(input.warnings.into_iter().map(|w| format!("{}: {w}", k.name))),
            Err(e) => notes.push(format!("{}={}: {e} (using the default)", k.name, crate::spec::rotation::excerpt(v))),
        }
    }
}

/// Writes every key of `keys` that has a value.
pub fn write<S>(keys: &[Key<S>], scene: &S, state: &mut HashState) {
    for k in keys {
        if let Some(v) = (k.write)(scene) {
            state.set(k.name, &v);
        }
    }
}

/// The names of `keys`, in table order.
pub fn names<S>(keys: &[Key<S>]) -> Vec<&'static str> {
    keys.iter().map(|k| k.name).collect()
}

/// The URL keys of scene `S`, from its key table: what its `SceneInfo::keys` is.
pub fn names_of<S: super::Lesson>() -> Vec<&'static str> {
    names(S::keys())
}

// Value readers for the common kinds, for the tables' `read` functions.

/// A rotation spec (its warnings, e.g. "normalised", are reported).
pub fn rotation(v: &str, input: &mut Input<'_>) -> Result<DQuat, String> {
    Ok(parsed_rotation(v, input)?.quat)
}

/// A rotation spec as parsed (for keys that keep typed Euler angles), warnings reported.
pub fn parsed_rotation(v: &str, input: &mut Input<'_>) -> Result<ParsedRotation, String> {
    let r = parse_rotation(v).map_err(|e| e.to_string())?;
    input.warnings.extend(r.warnings.iter().cloned());
    Ok(r)
}

/// A rotation spec whose quaternion keeps the sign it was typed with (`wxyz:` / `xyzw:`; a
/// point of S³, for scenes about the double cover); other forms give the canonical sign.
pub fn signed_rotation(v: &str, input: &mut Input<'_>) -> Result<DQuat, String> {
    Ok(signed_quat(&parsed_rotation(v, input)?))
}

/// The rotation as typed: a quaternion form keeps its sign, other forms are canonical.
pub fn signed_quat(r: &ParsedRotation) -> DQuat {
    if let crate::spec::rotation::SpecForm::Quat { raw, .. } = &r.form
        && let Some(q) = crate::math::quat_normalize(crate::math::quat_from_wxyz(*raw))
    {
        return q;
    }
    r.quat
}

/// Rotation specs joined by `;` (warnings reported, each with its place in the list).
pub fn rotation_list(v: &str, input: &mut Input<'_>) -> Result<Vec<ParsedRotation>, String> {
    let list = parse_rotation_list(v, &ParseOptions::default()).map_err(|e| e.to_string())?;
    for (i, r) in list.iter().enumerate() {
        input.warnings.extend(r.warnings.iter().map(|w| format!("spec {}: {w}", i + 1)));
    }
    Ok(list)
}

/// A finite number in `range`.
pub fn f64_in(v: &str, range: std::ops::RangeInclusive<f64>) -> Result<f64, String> {
    value::f64_in(v, &range)
}

/// A whole number in `range`.
pub fn usize_in(v: &str, range: std::ops::RangeInclusive<usize>) -> Result<usize, String> {
    value::usize_in(v, &range)
}

/// A flag: `1` or `0`.
pub fn flag(v: &str) -> Result<bool, String> {
    value::flag(v)
}

/// One of `choices`.
pub fn choice(v: &str, choices: &[&'static str]) -> Result<&'static str, String> {
    value::choice(v, choices)
}

/// An Euler sequence (scipy's names).
pub fn seq(v: &str) -> Result<EulerSeq, String> {
    value::euler_seq(v)
}

/// An interpolation method.
pub fn method(v: &str) -> Result<InterpMethod, String> {
    value::method(v)
}

/// The `proj` of an S³ view: `stereo` or `ortho`.
pub fn projection(v: &str) -> Result<S3Projection, String> {
    Ok(if choice(v, &["stereo", "ortho"])? == "ortho" { S3Projection::Ortho } else { S3Projection::Stereo })
}

/// How [`projection`] spells `p`.
pub fn projection_name(p: S3Projection) -> Option<String> {
    Some(if p == S3Projection::Ortho { "ortho" } else { "stereo" }.to_owned())
}

/// A rotation's Euler angles (degrees) exactly as typed, when it was given as `euler:` in
/// `seq` (so 30, 90, 10 at lock stays so); `None` for any other form or sequence.
pub fn typed_euler_deg(r: &ParsedRotation, seq: EulerSeq) -> Option<[f64; 3]> {
    r.euler().filter(|(s, _)| *s == seq).map(|(_, a)| crate::math::to_degrees3(a))
}

/// Stores `value` in `slot`: the end of most tables' `read` functions.
pub fn set<T>(slot: &mut T, value: T) -> Result<(), String> {
    *slot = value;
    Ok(())
}

/// `Some("1")` when `on`: flags are written only when set.
pub fn write_flag(on: bool) -> Option<String> {
    on.then(|| "1".to_owned())
}

#[cfg(test)]
mod tests {
    use super::super::REGISTRY;
    use crate::spec::hash::HashState;

    /// The state a scene writes when read from `hash`, and the notes it gave.
    fn read_back(i: usize, hash: &str) -> (String, Vec<String>) {
        let mut scene = (REGISTRY[i].make)();
        let mut notes = Vec::new();
        scene.read_state(&HashState::parse(hash), &mut notes);
        let mut out = HashState::new();
        scene.write_state(&mut out);
        (out.to_hash_string(), notes)
    }

    #[test]
    fn every_key_of_every_scene_rejects_a_bad_value_the_same_way() {
        let mut checked = 0;
        for (i, e) in REGISTRY.iter().enumerate() {
            let (defaults, notes) = read_back(i, "");
            assert!(notes.is_empty(), "{}: notes for an empty hash: {notes:?}", e.info.name);
            // The defaults read back as themselves.
            assert_eq!(read_back(i, &defaults).0, defaults, "{}: its defaults do not round-trip", e.info.name);
            for key in (e.info.keys)() {
                let (state, notes) = read_back(i, &format!("{key}=%7Bnot%20a%20value%7D"));
                assert_eq!(state, defaults, "{}: a bad {key}= changed the state", e.info.name);
                assert!(
                    notes.len() == 1 && notes[0].starts_with(&format!("{key}=")),
                    "{}: a bad {key}= should give one note naming it, got {notes:?}",
                    e.info.name
                );
                assert!(notes[0].ends_with("(using the default)"), "{}: {notes:?}", e.info.name);
                checked += 1;
            }
        }
        assert!(checked >= 60, "only {checked} keys in all the tables");
    }

    #[test]
    fn key_names_are_unique_per_scene_and_never_the_apps_own() {
        for e in REGISTRY {
            let keys = (e.info.keys)();
            for (i, k) in keys.iter().enumerate() {
                assert!(!keys[i + 1..].contains(k), "{}: {k} twice", e.info.name);
                assert!(!["scene", "cam", "embed", "controls"].contains(k), "{}: {k} is the app's", e.info.name);
            }
        }
    }
}
