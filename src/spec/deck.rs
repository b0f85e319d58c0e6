//! Decks: a lecturer's own sequence of views (spec "Decks"). A deck file is UTF-8 JSON, at
//! most [`MAX_DECK_BYTES`]:
//! `{"rotlab_deck": 1, "title": …, "steps": [{"id", "state", "caption", "notes",
//! "transition": {"ms"}}]}`. A link carries it as `deck=1.DATA`: DATA is base64url without
//! padding (RFC 4648 §5) of the raw DEFLATE (RFC 1951) of that JSON.
//!
//! Reading never panics: a file that is not a deck is a [`DeckError`]; a bad step is a
//! [`StepProblem`] naming it, and the good steps still play. Unknown fields are ignored.
//! The checks read a [`Json`] tree, whoever parsed the text: serde_json in the CLI and the
//! desktop app, the browser's own `JSON.parse` (and `DecompressionStream`) on the page, so the
//! page's wasm carries no JSON reader or inflate for decks.
//! Whether a step's scene exists is the scene registry's to say (a layer above): the CLI and
//! the app check it.

use std::fmt;

use super::hash::HashState;
use super::json::Json;
use super::rotation::{format_number, format_quat_spec, parse_rotation};

/// Largest deck file (bytes), and largest inflated link.
pub const MAX_DECK_BYTES: usize = 1 << 20;

/// Longest caption, in characters.
pub const MAX_CAPTION_CHARS: usize = 600;

/// The transition when a step gives none (ms).
pub const DEFAULT_TRANSITION_MS: u32 = 800;

/// Longest transition (ms).
pub const MAX_TRANSITION_MS: u32 = 10_000;

/// One step: a view (a URL-hash state), what it says, and how it is reached.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Step {
    /// Unique in the deck: `[a-z0-9-]{1,40}`.
    pub id: String,
    /// The view, exactly as a deep link's hash (no `#`).
    pub state: String,
    /// Shown as the caption at this step, in place of the scene's own.
    pub caption: Option<String>,
    /// For the presenter only.
    pub notes: Option<String>,
    /// Time to animate here from the step before (same scene); 0 is a cut.
    pub transition_ms: u32,
}

/// A deck: its title and the steps that read.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Deck {
    pub title: String,
    pub steps: Vec<Step>,
}

/// A step that was skipped, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StepProblem {
    /// 1-based index in the file's `steps`.
    pub index: usize,
    /// Its id, where it had a readable one.
    pub id: Option<String>,
    pub message: String,
}

impl fmt::Display for StepProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.id {
            Some(id) => write!(f, "step {} ({id}): {}", self.index, self.message),
            None => write!(f, "step {}: {}", self.index, self.message),
        }
    }
}

/// Why a text or link is no deck at all.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DeckError {
    /// Over [`MAX_DECK_BYTES`].
    TooLarge(usize),
    /// Not JSON, or not an object with `"rotlab_deck": 1` and a `steps` list.
    NotADeck(String),
    /// A `deck=` link value that does not decode.
    BadLink(String),
    /// What the page's reader said (a link that does not inflate, a file that did not fetch),
    /// a sentence as it is.
    Page(String),
}

impl fmt::Display for DeckError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DeckError::TooLarge(n) => write!(f, "the deck is {n} bytes; at most {MAX_DECK_BYTES} are read"),
            DeckError::NotADeck(why) => write!(f, "not a rotlab deck: {why}"),
            DeckError::BadLink(why) => write!(f, "the deck link does not read: {why}"),
            DeckError::Page(said) => f.write_str(said),
        }
    }
}

impl std::error::Error for DeckError {}

/// A deck read, with the steps it skipped.
pub type Read = (Deck, Vec<StepProblem>);

impl Deck {
    /// Reads a deck file's text.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn parse(text: &str) -> Result<Read, DeckError> {
        Deck::from_json(&json_from_text(text)?)
    }

    /// Reads a deck from its parsed JSON: `{"rotlab_deck": 1, "title", "steps": […]}`.
    pub fn from_json(value: &Json) -> Result<Read, DeckError> {
        let Json::Object(_) = value else { return Err(DeckError::NotADeck("not a JSON object".into())) };
        match value.get("rotlab_deck") {
            Some(v) if v.as_f64() == Some(1.0) => {}
            Some(_) => return Err(DeckError::NotADeck("this reader knows \"rotlab_deck\": 1 only".into())),
            None => return Err(DeckError::NotADeck("no \"rotlab_deck\": 1".into())),
        }
        let title = value.get("title").and_then(Json::as_str).unwrap_or_default().to_owned();
        let Some(Json::List(list)) = value.get("steps") else {
            return Err(DeckError::NotADeck("no \"steps\" list".into()));
        };
        let mut deck = Deck { title, steps: Vec::with_capacity(list.len()) };
        let mut problems = Vec::new();
        for (i, v) in list.iter().enumerate() {
            match read_step(v, &deck.steps) {
                Ok(step) => deck.steps.push(step),
                Err((id, message)) => problems.push(StepProblem { index: i + 1, id, message }),
            }
        }
        Ok((deck, problems))
    }

    /// The deck as JSON, fields in the spec's order, defaults left out.
    pub fn to_json_value(&self) -> Json {
        let step = |s: &Step| {
            let mut o = vec![("id".to_owned(), Json::text(&s.id)), ("state".to_owned(), Json::text(&s.state))];
            if let Some(c) = &s.caption {
                o.push(("caption".to_owned(), Json::text(c)));
            }
            if let Some(n) = &s.notes {
                o.push(("notes".to_owned(), Json::text(n)));
            }
            if s.transition_ms != DEFAULT_TRANSITION_MS {
                let ms = Json::Object(vec![("ms".to_owned(), Json::Number(f64::from(s.transition_ms)))]);
                o.push(("transition".to_owned(), ms));
            }
            Json::Object(o)
        };
        Json::Object(vec![
            ("rotlab_deck".to_owned(), Json::Number(1.0)),
            ("title".to_owned(), Json::text(&self.title)),
            ("steps".to_owned(), Json::List(self.steps.iter().map(step).collect())),
        ])
    }

    /// The deck as a file (pretty JSON, two-space indent).
    pub fn to_json(&self) -> String {
        let mut out = self.to_json_value().to_text(true);
        out.push('\n');
        out
    }

    /// The JSON a link carries: compact.
    pub fn to_link_json(&self) -> String {
        self.to_json_value().to_text(false)
    }

    /// The `deck=` value of a link: `1.` and the compact JSON, deflated and base64url-coded.
    /// (The page has the browser deflate it: `app::Host::deck_link`.)
    #[cfg(not(target_arch = "wasm32"))]
    pub fn to_link_value(&self) -> String {
        link_value_of(&self.to_link_json())
    }

    /// Reads a `deck=1.DATA` value (the `@URL` form is fetched by the host, then read).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn from_link_value(value: &str) -> Result<Read, DeckError> {
        Deck::from_json(&json_from_link_value(value)?)
    }

    /// Step `s` of a link's `step=`: an id, or a 1-based index.
    pub fn step_index(&self, s: &str) -> Option<usize> {
        if let Some(i) = self.steps.iter().position(|st| st.id == s) {
            return Some(i);
        }
        s.parse::<usize>().ok().filter(|&k| k >= 1 && k <= self.steps.len()).map(|k| k - 1)
    }
}

/// A deck file's text parsed (serde_json), at most [`MAX_DECK_BYTES`].
#[cfg(not(target_arch = "wasm32"))]
pub fn json_from_text(text: &str) -> Result<Json, DeckError> {
    if text.len() > MAX_DECK_BYTES {
        return Err(DeckError::TooLarge(text.len()));
    }
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| DeckError::NotADeck(e.to_string()))?;
    Ok(Json::from_serde(&value, 0))
}

/// The `deck=` value of a deck's JSON text: `1.` and its raw DEFLATE, base64url-coded.
#[cfg(not(target_arch = "wasm32"))]
pub fn link_value_of(json: &str) -> String {
    let packed = miniz_oxide::deflate::compress_to_vec(json.as_bytes(), 10);
    format!("1.{}", base64url_encode(&packed))
}

/// A `deck=1.DATA` value's JSON: base64url, raw DEFLATE, UTF-8, JSON.
#[cfg(not(target_arch = "wasm32"))]
pub fn json_from_link_value(value: &str) -> Result<Json, DeckError> {
    let Some(data) = value.strip_prefix("1.") else {
        return Err(DeckError::BadLink("it does not start with 1. (nor @ for a file)".into()));
    };
    let packed = base64url_decode(data).ok_or_else(|| DeckError::BadLink("not base64url".into()))?;
    let json = miniz_oxide::inflate::decompress_to_vec_with_limit(&packed, MAX_DECK_BYTES)
        .map_err(|_| DeckError::BadLink(format!("not raw DEFLATE, or over {MAX_DECK_BYTES} bytes inflated")))?;
    let text = String::from_utf8(json).map_err(|_| DeckError::BadLink("not UTF-8".into()))?;
    json_from_text(&text)
}

/// One step from its JSON, checked against the steps read before it; a problem names its id.
fn read_step(v: &Json, before: &[Step]) -> Result<Step, (Option<String>, String)> {
    let Json::Object(_) = v else { return Err((None, "not a JSON object".into())) };
    let id = v.get("id").and_then(Json::as_str).map(str::to_owned);
    let fail = |m: String| (id.clone(), m);
    let Some(id_text) = id.as_deref() else { return Err(fail("no \"id\"".into())) };
    if !is_step_id(id_text) {
        return Err(fail("the id must be 1 to 40 of a-z, 0-9 and -".into()));
    }
    if before.iter().any(|s| s.id == id_text) {
        return Err(fail("the id is used by an earlier step".into()));
    }
    let state = v.get("state").and_then(Json::as_str).ok_or_else(|| fail("no \"state\" string".into()))?;
    let parsed = HashState::parse(state);
    if let Some(issue) = parsed.issues.first() {
        return Err(fail(format!("state: {issue}")));
    }
    let text = |k: &str| -> Result<Option<String>, (Option<String>, String)> {
        match v.get(k) {
            None | Some(Json::Null) => Ok(None),
            Some(Json::Text(s)) => Ok(Some(s.clone())),
            Some(_) => Err(fail(format!("\"{k}\" must be text"))),
        }
    };
    let caption = text("caption")?;
    if caption.as_ref().is_some_and(|c| c.chars().count() > MAX_CAPTION_CHARS) {
        return Err(fail(format!("the caption is over {MAX_CAPTION_CHARS} characters")));
    }
    let notes = text("notes")?;
    let transition_ms = match v.get("transition").map(|t| t.get("ms")) {
        None | Some(None) => DEFAULT_TRANSITION_MS,
        Some(Some(ms)) => ms
            .as_f64()
            .filter(|m| m.fract() == 0.0 && (0.0..=f64::from(MAX_TRANSITION_MS)).contains(m))
            .map(|m| m as u32)
            .ok_or_else(|| fail(format!("transition.ms must be a whole number 0–{MAX_TRANSITION_MS}")))?,
    };
    Ok(Step { id: id_text.to_owned(), state: state.trim_start_matches('#').to_owned(), caption, notes, transition_ms })
}

/// `[a-z0-9-]{1,40}`.
pub fn is_step_id(s: &str) -> bool {
    (1..=40).contains(&s.len()) && s.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-')
}

/// Keys whose values are choices, not quantities, even where they are numbers: during a
/// transition they take the step's value at once.
const DISCRETE_KEYS: [&str; 6] = ["scene", "step", "ex", "seed", "lock", "embed"];

/// Keys whose numbers are counts (fibres drawn, steps of a drift): they move by whole numbers.
const WHOLE_KEYS: [&str; 3] = ["fibres", "spf", "steps"];

/// The view `s` of the way (0..1, eased by the caller) from state `from` to state `to`, for a
/// transition within one scene (spec "Decks"): a key both give as rotation specs is slerped the
/// short way (a `;`-list item by item), numbers (a `,`-list number by number) move linearly
/// (counts by whole numbers; a `zoom` left out is 1 for each view), and anything else takes
/// `to`'s value. Keys only `from` has are left out; `s` ≥ 1 (or NaN) is exactly `to`.
pub fn between(from: &HashState, to: &HashState, s: f64) -> HashState {
    if s.is_nan() || s >= 1.0 {
        return to.clone();
    }
    let s = s.max(0.0);
    let mut out = HashState::new();
    for (key, b) in to.iter() {
        let a = from.get(key).map(str::to_owned).or_else(|| (key == "zoom").then(|| ones_like(b)));
        let mixed = match a.as_deref() {
            Some(a) if a != b && !DISCRETE_KEYS.contains(&key) => {
                mix_rotations(a, b, s).or_else(|| mix_numbers(a, b, s, WHOLE_KEYS.contains(&key)))
            }
            _ => None,
        };
        out.set(key, mixed.as_deref().unwrap_or(b));
    }
    // A zoom the step leaves out (1 for each view) is reached the same way.
    if let Some(a) = from.get("zoom").filter(|_| to.get("zoom").is_none()) {
        let ones = ones_like(a);
        if let Some(z) = mix_numbers(a, &ones, s, false) {
            out.set("zoom", &z);
        }
    }
    out
}

/// `1,1,…` with as many items as `list`.
fn ones_like(list: &str) -> String {
    vec!["1"; list.split(',').count()].join(",")
}

/// `a` to `b` by slerp, where both are rotation specs (or `;`-lists of as many).
fn mix_rotations(a: &str, b: &str, s: f64) -> Option<String> {
    let (a, b): (Vec<&str>, Vec<&str>) = (a.split(';').collect(), b.split(';').collect());
    if a.len() != b.len() {
        return None;
    }
    let mut out = Vec::with_capacity(a.len());
    for (x, y) in a.iter().zip(&b) {
        let (p, q) = (parse_rotation(x).ok()?.quat, parse_rotation(y).ok()?.quat);
        out.push(format_quat_spec(crate::math::slerp(p, q, s)));
    }
    Some(out.join(";"))
}

/// `a` to `b` linearly, where both are numbers (or `,`-lists of as many); `whole`: rounded.
fn mix_numbers(a: &str, b: &str, s: f64, whole: bool) -> Option<String> {
    let (a, b): (Vec<&str>, Vec<&str>) = (a.split(',').collect(), b.split(',').collect());
    if a.len() != b.len() {
        return None;
    }
    let mut out = Vec::with_capacity(a.len());
    for (x, y) in a.iter().zip(&b) {
        let (p, q) = (x.trim().parse::<f64>().ok()?, y.trim().parse::<f64>().ok()?);
        if !(p.is_finite() && q.is_finite()) {
            return None;
        }
        let v = p + (q - p) * s;
        out.push(format_number(if whole { v.round() } else { v }));
    }
    Some(out.join(","))
}

const B64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

/// base64url without padding (RFC 4648 §5).
pub fn base64url_encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], chunk.get(1).copied().unwrap_or(0), chunk.get(2).copied().unwrap_or(0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..=chunk.len() {
            out.push(char::from(B64[((n >> (18 - 6 * k)) & 63) as usize]));
        }
    }
    out
}

/// Reads base64url with or without padding; `None` for any other character or a lone last one.
pub fn base64url_decode(text: &str) -> Option<Vec<u8>> {
    let text = text.trim_end_matches('=');
    let mut out = Vec::with_capacity(text.len() * 3 / 4);
    let (mut acc, mut bits) = (0u32, 0u32);
    for c in text.bytes() {
        let v = B64.iter().position(|&b| b == c)? as u32;
        acc = (acc << 6) | v;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    (bits < 6).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const GIMBAL: &str = r#"{"rotlab_deck": 1, "title": "Gimbal lock in four steps",
     "steps": [
       {"id": "rings", "state": "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,40,20",
        "caption": "Three rings, three angles.", "notes": "Ask: how many DOF?"},
       {"id": "lock", "state": "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,20",
        "caption": "θ2 = 90°: two rings in one plane.", "transition": {"ms": 1500}, "colour": "ignored"}]}"#;

    #[test]
    fn the_spec_example_reads_and_round_trips_through_a_file_and_a_link() {
        let (deck, problems) = Deck::parse(GIMBAL).expect("a deck");
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(deck.title, "Gimbal lock in four steps");
        assert_eq!(deck.steps.len(), 2);
        assert_eq!(deck.steps[0].transition_ms, DEFAULT_TRANSITION_MS);
        assert_eq!(deck.steps[1].transition_ms, 1500);
        assert_eq!(deck.steps[0].notes.as_deref(), Some("Ask: how many DOF?"));
        assert_eq!(Deck::parse(&deck.to_json()).expect("again").0, deck);
        let link = deck.to_link_value();
        assert!(link.starts_with("1.") && link.bytes().all(|b| b.is_ascii_alphanumeric() || b"._-".contains(&b)));
        assert_eq!(Deck::from_link_value(&link).expect("the link").0, deck);
        assert_eq!(deck.step_index("lock"), Some(1));
        assert_eq!(deck.step_index("1"), Some(0));
        assert_eq!(deck.step_index("3"), None);
    }

    #[test]
    fn a_bad_step_is_named_and_skipped_and_the_rest_still_play() {
        let text = r##"{"rotlab_deck": 1, "steps": [
            {"id": "ok", "state": "scene=euler"},
            {"id": "Bad Id", "state": "scene=euler"},
            {"id": "ok", "state": "scene=slerp"},
            {"id": "no-state"},
            {"id": "long", "state": "scene=slerp", "transition": {"ms": 20000}},
            {"id": "cap", "state": "scene=slerp", "caption": 7},
            "not an object",
            {"id": "fine", "state": "#scene=squad"}]}"##;
        let (deck, problems) = Deck::parse(text).expect("a deck");
        assert_eq!(deck.steps.iter().map(|s| s.id.as_str()).collect::<Vec<_>>(), ["ok", "fine"]);
        assert_eq!(deck.steps[1].state, "scene=squad");
        let said: Vec<String> = problems.iter().map(ToString::to_string).collect();
        assert_eq!(said.len(), 6, "{said:?}");
        assert!(said[0].starts_with("step 2 (Bad Id): the id must be"), "{said:?}");
        assert!(said[1].starts_with("step 3 (ok): the id is used"), "{said:?}");
        assert!(said[2].contains("no \"state\""), "{said:?}");
        assert!(said[3].contains("transition.ms"), "{said:?}");
        assert!(said[4].contains("\"caption\" must be text"), "{said:?}");
        assert_eq!(said[5], "step 7: not a JSON object");
    }

    #[test]
    fn what_is_no_deck_says_so() {
        for text in
            ["", "[]", "{}", r#"{"rotlab_deck": 2, "steps": []}"#, r#"{"rotlab_deck": 1}"#, "{\"rotlab_deck\": 1,"]
        {
            assert!(matches!(Deck::parse(text), Err(DeckError::NotADeck(_))), "{text:?}");
        }
        assert!(matches!(Deck::parse(&" ".repeat(MAX_DECK_BYTES + 1)), Err(DeckError::TooLarge(_))));
        for link in ["", "2.abc", "1.***", "1.A", "1.AAAA", "@"] {
            assert!(Deck::from_link_value(link).is_err(), "{link:?}");
        }
    }

    #[test]
    fn base64url_round_trips_every_length() {
        for n in 0..40u8 {
            let bytes: Vec<u8> = (0..n).map(|i| i.wrapping_mul(37).wrapping_add(200)).collect();
            let text = base64url_encode(&bytes);
            assert!(!text.contains('='));
            assert_eq!(base64url_decode(&text).as_deref(), Some(&bytes[..]), "{n}");
        }
        // RFC 4648's own examples, in the URL alphabet.
        assert_eq!(base64url_encode(b"foobar"), "Zm9vYmFy");
        assert_eq!(base64url_encode(b"fo"), "Zm8");
        assert_eq!(base64url_encode(&[0xfb, 0xff]), "-_8");
    }

    #[test]
    fn a_transition_slerps_rotations_lerps_numbers_and_ends_exactly_at_the_step() {
        let from = HashState::parse("scene=gimbal&seq=XYZ&rot=euler:XYZ:30,40,20&zoom=1,2&fibres=4&proj=stereo&t=0");
        let to =
            HashState::parse("scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,20&zoom=2,2&fibres=12&proj=ortho&t=1&new=x");
        let mid = between(&from, &to, 0.5);
        assert_eq!(mid.get("zoom"), Some("1.5,2"));
        assert_eq!(mid.get("fibres"), Some("8"), "a count stays whole");
        assert_eq!(mid.get("t"), Some("0.5"));
        assert_eq!(mid.get("proj"), Some("ortho"), "a choice takes the step's value at once");
        assert_eq!(mid.get("new"), Some("x"));
        // One Euler angle moving alone: the short-way slerp is that angle's own lerp (65°).
        let q = parse_rotation(mid.get("rot").expect("rot")).expect("a spec").quat;
        let want = parse_rotation("euler:XYZ:30,65,20").expect("a spec").quat;
        assert!(q.dot(want).abs() > 1.0 - 1e-9, "{q:?} vs {want:?}");
        assert_eq!(between(&from, &to, 1.0), to);
        assert_eq!(between(&from, &to, f64::NAN), to);
        // The start is the step before, as the scene reads it.
        let start = between(&from, &to, 0.0);
        let q0 = parse_rotation(start.get("rot").expect("rot")).expect("a spec").quat;
        let a = parse_rotation("euler:XYZ:30,40,20").expect("a spec").quat;
        assert!(q0.dot(a).abs() > 1.0 - 1e-9);
        assert_eq!(start.get("step"), None);
        // A zoom left out at one end is 1 for each view.
        let zoomed = HashState::parse("zoom=3,1");
        assert_eq!(between(&zoomed, &HashState::new(), 0.5).get("zoom"), Some("2,1"));
        assert_eq!(between(&HashState::new(), &zoomed, 0.5).get("zoom"), Some("2,1"));
        assert_eq!(between(&zoomed, &HashState::new(), 1.0).get("zoom"), None);
    }

    #[test]
    fn a_transition_takes_the_short_way_and_never_mixes_what_does_not_match() {
        let from = HashState::parse("rot=wxyz:1,0,0,0&keys=wxyz:1,0,0,0;wxyz:0,1,0,0&step=2");
        let to = HashState::parse("rot=wxyz:-0.7071068,0,0,0.7071068&keys=wxyz:1,0,0,0&step=4");
        let mid = between(&from, &to, 0.5);
        // −q is q: the way is 45° about z, not 315°.
        let q = parse_rotation(mid.get("rot").expect("rot")).expect("a spec").quat;
        assert!((q.w.abs() - (22.5f64).to_radians().cos()).abs() < 1e-6, "{q:?}");
        assert_eq!(mid.get("keys"), Some("wxyz:1,0,0,0"), "lists of other lengths are not mixed");
        assert_eq!(mid.get("step"), Some("4"), "a step is a choice");
        let bad = between(&HashState::parse("t=nan&rot=euler:XYZ:1,2"), &HashState::parse("t=1&rot=wxyz:1,0,0,0"), 0.5);
        assert_eq!(bad.get("t"), Some("1"));
        assert_eq!(bad.get("rot"), Some("wxyz:1,0,0,0"));
    }
}
