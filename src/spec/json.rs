//! A JSON tree as the deck reader and writer need it ([`super::deck`]). Whoever parses the
//! text builds it: serde_json natively, the browser's `JSON.parse` on the page (the web host
//! walks the result), so the page's wasm carries no JSON reader of its own for decks. Writing
//! is here (compact or two-space pretty, as serde_json writes them).

use std::fmt::Write as _;

/// Deepest nesting read; below it a value reads as `Null` (a hostile file cannot overflow the
/// stack: a deck itself is three levels deep).
pub const MAX_DEPTH: usize = 32;

/// A JSON value. Objects keep their order (a written deck lists fields in the spec's order).
#[derive(Clone, Debug, PartialEq)]
pub enum Json {
    Null,
    Bool(bool),
    Number(f64),
    /// A whole number written exactly (an f64 holds integers exactly only up to 2^53: a seed
    /// may be any u64).
    Whole(u64),
    Text(String),
    List(Vec<Json>),
    Object(Vec<(String, Json)>),
}

impl Json {
    /// A text value.
    pub fn text(s: &str) -> Json {
        Json::Text(s.to_owned())
    }

    /// Field `key` of an object (the first, where a key repeats); `None` for other values.
    pub fn get(&self, key: &str) -> Option<&Json> {
        match self {
            Json::Object(fields) => fields.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Json::Text(s) => Some(s),
            _ => None,
        }
    }

    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Json::Number(n) => Some(*n),
            Json::Whole(n) => Some(*n as f64),
            _ => None,
        }
    }

    pub fn as_bool(&self) -> Option<bool> {
        match self {
            Json::Bool(b) => Some(*b),
            _ => None,
        }
    }

    /// An object from `(key, value)` pairs, in their order.
    pub fn object<const N: usize>(fields: [(&str, Json); N]) -> Json {
        Json::Object(fields.into_iter().map(|(k, v)| (k.to_owned(), v)).collect())
    }

    /// Parses `text` (serde_json); `None` where it is no JSON.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn from_text(text: &str) -> Option<Json> {
        serde_json::from_str::<serde_json::Value>(text).ok().map(|v| Json::from_serde(&v, 0))
    }

    /// From serde_json's tree, `depth` levels down (see [`MAX_DEPTH`]).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn from_serde(v: &serde_json::Value, depth: usize) -> Json {
        use serde_json::Value;
        if depth > MAX_DEPTH {
            return Json::Null;
        }
        match v {
            Value::Null => Json::Null,
            Value::Bool(b) => Json::Bool(*b),
            Value::Number(n) => match n.as_u64() {
                Some(w) => Json::Whole(w),
                None => n.as_f64().map_or(Json::Null, Json::Number),
            },
            Value::String(s) => Json::Text(s.clone()),
            Value::Array(a) => Json::List(a.iter().map(|x| Json::from_serde(x, depth + 1)).collect()),
            Value::Object(o) => {
                Json::Object(o.iter().map(|(k, x)| (k.clone(), Json::from_serde(x, depth + 1))).collect())
            }
        }
    }

    /// The value as JSON text: compact, or `pretty` with two-space indents.
    pub fn to_text(&self, pretty: bool) -> String {
        let mut out = String::new();
        self.write(&mut out, pretty.then_some(0));
        out
    }

    /// Writes the value; `indent` is the current depth when pretty.
    fn write(&self, out: &mut String, indent: Option<usize>) {
        let newline = |out: &mut String, depth: usize| {
            out.push('\n');
            out.extend(std::iter::repeat_n("  ", depth));
        };
        match self {
            Json::Null => out.push_str("null"),
            Json::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
            // Whole numbers as integers (`1`, not `1.0`); a non-finite one has no JSON form.
            Json::Number(n) if !n.is_finite() => out.push_str("null"),
            Json::Number(n) if n.fract() == 0.0 && n.abs() < 1e15 => {
                let _ = write!(out, "{}", *n as i64);
            }
            Json::Number(n) => {
                let _ = write!(out, "{n}");
            }
            Json::Whole(n) => {
                let _ = write!(out, "{n}");
            }
            Json::Text(s) => write_string(out, s),
            Json::List(items) if items.is_empty() => out.push_str("[]"),
            Json::Object(fields) if fields.is_empty() => out.push_str("{}"),
            Json::List(items) => {
                out.push('[');
                for (i, item) in items.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    if let Some(d) = indent {
                        newline(out, d + 1);
                    }
                    item.write(out, indent.map(|d| d + 1));
                }
                if let Some(d) = indent {
                    newline(out, d);
                }
                out.push(']');
            }
            Json::Object(fields) => {
                out.push('{');
                for (i, (k, v)) in fields.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    if let Some(d) = indent {
                        newline(out, d + 1);
                    }
                    write_string(out, k);
                    out.push_str(if indent.is_some() { ": " } else { ":" });
                    v.write(out, indent.map(|d| d + 1));
                }
                if let Some(d) = indent {
                    newline(out, d);
                }
                out.push('}');
            }
        }
    }
}

/// `s` as a JSON string: quotes, backslashes and control characters escaped, the rest as is.
pub fn write_string(out: &mut String, s: &str) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if u32::from(c) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_round_trips_through_serde_json_compact_and_pretty() {
        let text =
            r#"{"a": [1, 2.5, -3e-7, true, false, null, {}, []], "b": "q\"\\\n\t\u0001 θ", "c": {"d": {"e": 1e300}}}"#;
        let value: serde_json::Value = serde_json::from_str(text).expect("JSON");
        let tree = Json::from_serde(&value, 0);
        for pretty in [false, true] {
            let written = tree.to_text(pretty);
            let again: serde_json::Value = serde_json::from_str(&written).expect("it reads back");
            assert_eq!(again, value, "{written}");
        }
        let plain: serde_json::Value = serde_json::from_str(r#"{"a": [1, "b", {"c": null}], "d": {}}"#).expect("JSON");
        assert_eq!(Json::from_serde(&plain, 0).to_text(true), serde_json::to_string_pretty(&plain).expect("JSON"));
        assert_eq!(tree.get("b").and_then(Json::as_str), Some("q\"\\\n\t\u{1} θ"));
        assert_eq!(Json::Number(f64::NAN).to_text(false), "null");
        assert_eq!(Json::Whole(u64::MAX).to_text(false), "18446744073709551615");
        assert_eq!(Json::from_serde(&serde_json::json!(u64::MAX), 0), Json::Whole(u64::MAX));
    }

    #[test]
    fn nesting_below_the_limit_reads_as_null() {
        let deep = format!("{}{}", "[".repeat(100), "]".repeat(100));
        let value: serde_json::Value = serde_json::from_str(&deep).expect("JSON");
        let mut tree = &Json::from_serde(&value, 0);
        let mut depth = 0;
        while let Json::List(items) = tree {
            tree = &items[0];
            depth += 1;
        }
        assert_eq!((depth, tree), (MAX_DEPTH + 1, &Json::Null));
    }
}
