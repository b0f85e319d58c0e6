//! URL-hash state (deep links): `#scene=NAME&key=value&…`.
//!
//! The leading `#` is optional. Pairs are split on `&`, key from value on the first `=`;
//! keys and values are percent-decoded (`%26` → `&`; `+` stays a literal `+`, it is **not** a
//! space; malformed `%` escapes are kept literally and reported). Keys keep their order; a
//! repeated key keeps its first position and its last value. Writing percent-encodes
//! everything outside `A–Z a–z 0–9 - . _ ~ : ; , / ! $ ' ( ) * @` (so `&`, `=`, `%`, `#`, `+`,
//! space and non-ASCII are encoded, while specs such as `euler:zxy:90,45,45` and `keys` joined
//! by `;` stay readable). Nothing here panics on any input.

use std::fmt;
use std::ops::RangeInclusive;

use glam::DQuat;

use super::rotation::{
    ParseOptions, ParsedRotation, SpecError, excerpt, format_number, format_quat_spec, parse_rotation,
    parse_rotation_list,
};
use crate::math::{EulerSeq, InterpMethod};

/// The scene shown when `scene` is missing or names no scene (the spec's default). Which
/// names exist is not this layer's to say: the scene registry (`scenes::REGISTRY`, above this
/// layer) is the one list, and `scenes::from_state` checks [`HashState::scene_name`] against it.
pub const DEFAULT_SCENE: &str = "slerp";

/// One of the app's own URL keys (read for every scene, beside the scene's own table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AppKey {
    /// The key.
    pub name: &'static str,
    /// Its values, in the spec's words.
    pub values: &'static str,
    /// What it does.
    pub meaning: &'static str,
}

/// The app's URL keys, the one list: the app reads and writes them (`app::keys`), `rotlab
/// scenes --json` exports them (`app_keys`), the reference in `docs/` is written from them.
pub static APP_KEYS: &[AppKey] = &[
    AppKey { name: "scene", values: "a scene name", meaning: "the scene shown (default slerp)" },
    AppKey {
        name: "cam",
        values: "a rotation spec",
        meaning: "the camera's orientation (world_from_camera) shared by the scene's views",
    },
    AppKey {
        name: "zoom",
        values: "factors 0.25–8, comma-separated, in view order",
        meaning: "the user's zoom on each view's framing (1 = the scene's; omitted when all are 1)",
    },
    AppKey {
        name: "embed",
        values: "1",
        meaning: "chrome-less: the scene with its essential readout and controls, for iframes",
    },
    AppKey {
        name: "controls",
        values: "none | min | full",
        meaning: "in an embed: no controls, the scene's essential few (the default), or its whole panel",
    },
    AppKey {
        name: "backend",
        values: "webgpu | webgl2",
        meaning: "forces the page's GPU backend (otherwise the loader chooses)",
    },
    AppKey { name: "ex", values: "an exercise id", meaning: "opens that exercise (rotlab exercises lists them)" },
    AppKey {
        name: "seed",
        values: "a non-negative integer",
        meaning: "the exercise's parameters are drawn from this seed",
    },
    AppKey {
        name: "lock",
        values: "1",
        meaning: "the seed is a course page's graded one: another seed is practice and never replaces it",
    },
    AppKey {
        name: "deck",
        values: "1.DATA (a deck in the link) | @URL (a deck file)",
        meaning: "plays a deck from its step= (an id or a 1-based index); see docs/decks.md",
    },
    AppKey {
        name: "graded",
        values: "a non-negative integer",
        meaning: "beside lock=1 on a practice seed: the graded seed it came from",
    },
];

/// Keys the spec names for several scenes (each scene that reads one declares it in its own
/// table): not reported as unknown in a scene that does not read them.
pub const SHARED_SCENE_KEYS: [&str; 9] = ["rot", "from", "to", "keys", "t", "seq", "method", "proj", "play"];

/// Longest hash accepted, in bytes; beyond it the rest is ignored (and reported).
pub const MAX_HASH_LEN: usize = 65536;

/// A bad value for a known key: the caller shows it and falls back to the default.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HashValueError {
    /// The key.
    pub key: String,
    /// The value as decoded (possibly shortened for display by [`fmt::Display`]).
    pub value: String,
    /// Why it is rejected.
    pub message: String,
}

impl fmt::Display for HashValueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}: {}", self.key, excerpt(&self.value), self.message)
    }
}

impl std::error::Error for HashValueError {}

/// Ordered key/value state of the URL hash.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct HashState {
    entries: Vec<(String, String)>,
    /// Problems met while parsing (malformed escapes, duplicate keys, truncation).
    pub issues: Vec<String>,
}

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Percent-decodes `s` (`+` stays `+`). Returns the text and whether anything was malformed
/// (a bad escape kept literally, or invalid UTF-8 replaced by U+FFFD).
pub fn percent_decode(s: &str) -> (String, bool) {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut bad = false;
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let h = b.get(i + 1).copied().and_then(hex);
            let l = b.get(i + 2).copied().and_then(hex);
            if let (Some(h), Some(l)) = (h, l) {
                out.push(h * 16 + l);
                i += 3;
                continue;
            }
            bad = true;
        }
        out.push(b[i]);
        i += 1;
    }
    match String::from_utf8(out) {
        Ok(s) => (s, bad),
        Err(e) => (String::from_utf8_lossy(e.as_bytes()).into_owned(), true),
    }
}

/// Percent-encodes everything outside `A–Z a–z 0–9 - . _ ~ : ; , / ! $ ' ( ) * @`
/// (UTF-8 bytes, uppercase hex).
pub fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for &c in s.as_bytes() {
        let keep = c.is_ascii_alphanumeric()
            || matches!(
                c,
                b'-' | b'.' | b'_' | b'~' | b':' | b';' | b',' | b'/' | b'!' | b'$' | b'\'' | b'(' | b')' | b'*' | b'@'
            );
        if keep {
            out.push(c as char);
        } else {
            out.push_str(&format!("%{c:02X}"));
        }
    }
    out
}

impl HashState {
    /// An empty state.
    pub fn new() -> HashState {
        HashState::default()
    }

    /// Parses `#scene=NAME&key=value&…` (leading `#` optional). Never fails: problems go to
    /// [`HashState::issues`].
    pub fn parse(s: &str) -> HashState {
        let mut st = HashState::default();
        let mut s = s;
        if s.len() > MAX_HASH_LEN {
            let mut cut = MAX_HASH_LEN;
            while !s.is_char_boundary(cut) {
                cut -= 1;
            }
            s = &s[..cut];
            st.issues.push(format!("hash longer than {MAX_HASH_LEN} bytes; the rest is ignored"));
        }
        let s = s.strip_prefix('#').unwrap_or(s);
        for piece in s.split('&') {
            if piece.is_empty() {
                continue;
            }
            let (k, v) = piece.split_once('=').unwrap_or((piece, ""));
            let (k, bad_k) = percent_decode(k);
            let (v, bad_v) = percent_decode(v);
            if bad_k || bad_v {
                st.issues.push(format!("malformed percent-encoding in {}", excerpt(piece)));
            }
            if k.is_empty() {
                st.issues.push(format!("empty key in {}", excerpt(piece)));
                continue;
            }
            if st.get(&k).is_some() {
                st.issues.push(format!("key {} given more than once; the last value wins", excerpt(&k)));
            }
            st.set(&k, &v);
        }
        st
    }

    /// Writes `key=value&…` (no `#`), percent-encoded, in key order.
    pub fn to_hash_string(&self) -> String {
        self.entries
            .iter()
            .map(|(k, v)| format!("{}={}", percent_encode(k), percent_encode(v)))
            .collect::<Vec<_>>()
            .join("&")
    }

    /// [`HashState::to_hash_string`] with a leading `#`.
    pub fn to_url_hash(&self) -> String {
        format!("#{}", self.to_hash_string())
    }

    /// The raw (decoded) value of `key`.
    pub fn get(&self, key: &str) -> Option<&str> {
        self.entries.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    /// Sets `key` (keeps its position if present, else appends).
    pub fn set(&mut self, key: &str, value: &str) {
        match self.entries.iter_mut().find(|(k, _)| k == key) {
            Some(e) => e.1 = value.to_owned(),
            None => self.entries.push((key.to_owned(), value.to_owned())),
        }
    }

    /// Removes `key`; returns its value.
    pub fn remove(&mut self, key: &str) -> Option<String> {
        let i = self.entries.iter().position(|(k, _)| k == key)?;
        Some(self.entries.remove(i).1)
    }

    /// Keys in order.
    pub fn keys(&self) -> impl Iterator<Item = &str> {
        self.entries.iter().map(|(k, _)| k.as_str())
    }

    /// `(key, value)` pairs in order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &str)> {
        self.entries.iter().map(|(k, v)| (k.as_str(), v.as_str()))
    }

    /// Number of keys.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// True when there are no keys.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Keys that are neither the app's ([`APP_KEYS`]), nor [`SHARED_SCENE_KEYS`], nor in
    /// `extra_known` (for a console warning).
    pub fn unknown_keys(&self, extra_known: &[&str]) -> Vec<String> {
        let known = |k: &str| {
            APP_KEYS.iter().any(|a| a.name == k) || SHARED_SCENE_KEYS.contains(&k) || extra_known.contains(&k)
        };
        self.keys().filter(|k| !known(k)).map(str::to_owned).collect()
    }

    fn bad(&self, key: &str, value: &str, message: impl Into<String>) -> HashValueError {
        HashValueError { key: key.to_owned(), value: value.to_owned(), message: message.into() }
    }

    /// `scene` as a scene name (lowercase ASCII letters, digits and `-`); `None` when absent.
    /// Whether a scene of that name exists is checked above this layer, against the registry
    /// (`scenes::from_state`, which falls back to [`DEFAULT_SCENE`]).
    pub fn scene_name(&self) -> Option<Result<&str, HashValueError>> {
        let v = self.get("scene")?;
        Some(value::scene_name(v).map_err(|m| self.bad("scene", v, m)))
    }

    /// `key` parsed as a rotation spec; `None` when absent.
    pub fn get_rotation(&self, key: &str) -> Option<Result<ParsedRotation, SpecError>> {
        self.get(key).map(parse_rotation)
    }

    /// `key` parsed as specs joined by `;`; `None` when absent.
    pub fn get_rotations(&self, key: &str) -> Option<Result<Vec<ParsedRotation>, SpecError>> {
        self.get(key).map(|v| parse_rotation_list(v, &ParseOptions::default()))
    }

    /// `key` as a finite number inside `range`; `None` when absent.
    pub fn get_f64_in(&self, key: &str, range: RangeInclusive<f64>) -> Option<Result<f64, HashValueError>> {
        let v = self.get(key)?;
        Some(value::f64_in(v, &range).map_err(|m| self.bad(key, v, m)))
    }

    /// `key` as comma-separated finite numbers, each inside `range` (`zoom=1.6,1`); `None` when absent.
    pub fn get_f64_list_in(&self, key: &str, range: RangeInclusive<f64>) -> Option<Result<Vec<f64>, HashValueError>> {
        let v = self.get(key)?;
        Some(value::f64_list_in(v, &range).map_err(|m| self.bad(key, v, m)))
    }

    /// `key` as a whole number inside `range`; `None` when absent.
    pub fn get_usize_in(&self, key: &str, range: RangeInclusive<usize>) -> Option<Result<usize, HashValueError>> {
        let v = self.get(key)?;
        Some(value::usize_in(v, &range).map_err(|m| self.bad(key, v, m)))
    }

    /// `key` as a flag: `1` → true, `0` → false; `None` when absent.
    pub fn get_bool(&self, key: &str) -> Option<Result<bool, HashValueError>> {
        let v = self.get(key)?;
        Some(value::flag(v).map_err(|m| self.bad(key, v, m)))
    }

    /// `key` as one of `choices` (e.g. `proj`: `stereo` | `ortho`); `None` when absent.
    pub fn get_choice<'a>(&self, key: &str, choices: &[&'a str]) -> Option<Result<&'a str, HashValueError>> {
        let v = self.get(key)?;
        Some(value::choice(v, choices).map_err(|m| self.bad(key, v, m)))
    }

    /// `key` as an Euler sequence (scipy string); `None` when absent.
    pub fn get_euler_seq(&self, key: &str) -> Option<Result<EulerSeq, HashValueError>> {
        let v = self.get(key)?;
        Some(value::euler_seq(v).map_err(|m| self.bad(key, v, m)))
    }

    /// `key` as an interpolation method (`slerp|nlerp|lerp|euler|squad|spline|min-accel`); `None` when absent.
    pub fn get_method(&self, key: &str) -> Option<Result<InterpMethod, HashValueError>> {
        let v = self.get(key)?;
        Some(value::method(v).map_err(|m| self.bad(key, v, m)))
    }

    /// Sets `key` to the `wxyz:` spec of `q` (canonical sign, ~6 significant digits).
    pub fn set_quat(&mut self, key: &str, q: DQuat) {
        self.set(key, &format_quat_spec(q));
    }

    /// Sets `key` to a number printed with [`format_number`].
    pub fn set_f64(&mut self, key: &str, x: f64) {
        self.set(key, &format_number(x));
    }

    /// Sets `key` to `1` or `0`.
    pub fn set_bool(&mut self, key: &str, b: bool) {
        self.set(key, if b { "1" } else { "0" });
    }
}

/// The value kinds of the URL keys, parsed from a decoded value; `Err` says why it is rejected
/// (the caller names the key).
pub mod value {
    use std::ops::RangeInclusive;

    use crate::math::{EulerSeq, InterpMethod};
    use crate::spec::rotation::{format_number, parse_number};

    /// A scene name: lowercase ASCII letters, digits and `-`, starting with a letter.
    pub fn scene_name(v: &str) -> Result<&str, String> {
        let mut chars = v.chars();
        let first_ok = chars.next().is_some_and(|c| c.is_ascii_lowercase());
        if first_ok && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-') {
            Ok(v)
        } else {
            Err("not a scene name (lowercase letters, digits and -)".to_owned())
        }
    }

    /// A finite number inside `range`.
    pub fn f64_in(v: &str, range: &RangeInclusive<f64>) -> Result<f64, String> {
        match parse_number(v, "") {
            Ok(x) if range.contains(&x) => Ok(x),
            Ok(_) => Err(format!("outside {}..={}", format_number(*range.start()), format_number(*range.end()))),
            Err(e) => Err(e.message),
        }
    }

    /// Comma-separated finite numbers, each inside `range` (at most 64 of them).
    pub fn f64_list_in(v: &str, range: &RangeInclusive<f64>) -> Result<Vec<f64>, String> {
        let parts: Vec<&str> = v.split(',').collect();
        if parts.len() > 64 {
            return Err(format!("{} numbers (at most 64)", parts.len()));
        }
        parts.iter().enumerate().map(|(i, p)| f64_in(p, range).map_err(|m| format!("number {}: {m}", i + 1))).collect()
    }

    /// A whole number inside `range`.
    pub fn usize_in(v: &str, range: &RangeInclusive<usize>) -> Result<usize, String> {
        match v.trim().parse::<usize>() {
            Ok(x) if range.contains(&x) => Ok(x),
            Ok(_) => Err(format!("outside {}..={}", range.start(), range.end())),
            Err(_) => Err("not a whole number".to_owned()),
        }
    }

    /// A flag: `1` → true, `0` → false.
    pub fn flag(v: &str) -> Result<bool, String> {
        match v {
            "1" => Ok(true),
            "0" => Ok(false),
            _ => Err("expected 1 or 0".to_owned()),
        }
    }

    /// One of `choices`.
    pub fn choice<'a>(v: &str, choices: &[&'a str]) -> Result<&'a str, String> {
        choices.iter().find(|c| **c == v).copied().ok_or_else(|| format!("expected one of {}", choices.join(", ")))
    }

    /// An Euler sequence (scipy's names).
    pub fn euler_seq(v: &str) -> Result<EulerSeq, String> {
        EulerSeq::from_name(v).map_err(|e| e.to_string())
    }

    /// An interpolation method.
    pub fn method(v: &str) -> Result<InterpMethod, String> {
        InterpMethod::from_name(v)
            .ok_or_else(|| "expected slerp, nlerp, lerp, euler, squad, spline or min-accel".to_owned())
    }
}

impl fmt::Display for HashState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_hash_string())
    }
}
