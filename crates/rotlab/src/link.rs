//! Links: a lesson and its state in a URL fragment, short and readable.
//!
//! ```text
//! #gimbal-lock?v=1&angles_deg=30,90,20&order=XYZ
//! ```
//!
//! Version 1 of the form, as [`encode`] writes it and [`decode`] reads it:
//! - `#<lesson id>`, then, when the state differs from the lesson's start, `?v=1` first and
//!   one `key=value` pair for each part of the state that differs (a link names only what changed,
//!   so it stays short and keeps working when a lesson gains a setting);
//! - a key is a field of the lesson's state as its serde form names it; fields of fields are
//!   joined with a dot (`camera.yaw=-0.5`);
//! - a value is a number in its shortest exact form (`30`, `-0.48869222`), `true`/`false`, a
//!   name (`XYZ`, `Slerp`), or a list of those joined by commas (`angles_deg=30,90,20`);
//!   anything else (nothing, a list of lists) is compact JSON;
//! - characters that would end a pair or the fragment (`&`, `=`, `#`, `%`, space, a comma
//!   inside a list item) and every non-ASCII character are percent-encoded (UTF-8).
//!
//! Reading is forgiving the way a person expects of a link: each pair is applied on its own,
//! and a pair that names no setting, or holds a value the lesson refuses, is dropped and
//! reported (one line), so the rest of the link still shows. The first form, `#lesson?{JSON}`,
//! is still read.

use serde_json::{Map, Value};

use crate::lesson::AnyLesson;

/// The version this build writes (`v=1`) and the only one it reads.
pub const VERSION: &str = "1";

/// A fragment split into its parts: `#id?state`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fragment<'a> {
    pub id: &'a str,
    /// What follows the `?`, still percent-encoded; `None` when there is no `?`.
    pub state: Option<&'a str>,
}

/// The fragment of a whole link: what follows the first `#` of `https://…/#slerp?v=1`; a
/// text that is not a URL (no `://`) is taken to be a fragment already.
#[must_use]
pub fn fragment_of(link: &str) -> &str {
    let link = link.trim();
    if link.contains("://") {
        link.split_once('#').map_or("", |(_, f)| f)
    } else {
        link
    }
}

/// Splits a fragment (`#slerp?v=1&t=0.3`, `slerp?v=1`, `#slerp`) into the lesson id and the
/// state part. Ids are taken as written: no trimming, no percent-decoding.
#[must_use]
pub fn split(fragment: &str) -> Fragment<'_> {
    let fragment = fragment.trim_start_matches('#');
    match fragment.split_once('?') {
        Some((id, state)) => Fragment {
            id,
            state: Some(state),
        },
        None => Fragment {
            id: fragment,
            state: None,
        },
    }
}

/// The fragment for lesson `id` in `state`, naming only what differs from `start` (the
/// lesson's default state).
///
/// ```
/// use serde_json::json;
/// let start = json!({"order": "ZYX", "angles_deg": [30.0, 60.0, 20.0], "frame": "Intrinsic"});
/// let now = json!({"order": "XYZ", "angles_deg": [30.0, 90.0, 20.0], "frame": "Intrinsic"});
/// assert_eq!(
///     rotlab::link::encode("gimbal-lock", &now, &start),
///     "#gimbal-lock?v=1&angles_deg=30,90,20&order=XYZ"
/// );
/// assert_eq!(rotlab::link::encode("gimbal-lock", &start, &start), "#gimbal-lock");
/// ```
#[must_use]
pub fn encode(id: &str, state: &Value, start: &Value) -> String {
    let mut pairs = Vec::new();
    differences("", state, start, &mut pairs);
    if pairs.is_empty() {
        return format!("#{id}");
    }
    let mut out = format!("#{id}?v={VERSION}");
    for (key, value) in pairs {
        out.push('&');
        out.push_str(&key);
        out.push('=');
        out.push_str(&value);
    }
    out
}

/// `key=value` pairs for the leaves of `state` that differ from `start`.
fn differences(prefix: &str, state: &Value, start: &Value, out: &mut Vec<(String, String)>) {
    match (state, start) {
        (Value::Object(now), Value::Object(was)) => {
            for (key, value) in now {
                let path = if prefix.is_empty() {
                    key.clone()
                } else {
                    format!("{prefix}.{key}")
                };
                match was.get(key) {
                    Some(old) => differences(&path, value, old, out),
                    None => out.push((path, encode_value(value))),
                }
            }
        }
        _ if state == start => {}
        _ => out.push((prefix.to_owned(), encode_value(state))),
    }
}

fn encode_value(v: &Value) -> String {
    match v {
        Value::Array(items) if items.iter().all(is_scalar) => items
            .iter()
            .map(|item| encode_scalar(item, true))
            .collect::<Vec<_>>()
            .join(","),
        v if is_scalar(v) => encode_scalar(v, false),
        v => percent_encode(&v.to_string(), true),
    }
}

fn is_scalar(v: &Value) -> bool {
    matches!(v, Value::Number(_) | Value::Bool(_) | Value::String(_))
}

fn encode_scalar(v: &Value, in_list: bool) -> String {
    match v {
        Value::Number(n) => short_number(n),
        Value::Bool(b) => b.to_string(),
        Value::String(s) => percent_encode(s, in_list),
        other => percent_encode(&other.to_string(), in_list),
    }
}

/// `30` rather than `30.0`: serde_json writes floats with a decimal point, which a link does
/// not need (the lesson's own type decides how the number is read back).
fn short_number(n: &serde_json::Number) -> String {
    let s = n.to_string();
    s.strip_suffix(".0").map_or(s.clone(), str::to_owned)
}

/// Percent-encodes what would end a pair, a list item or the fragment, and every non-ASCII
/// byte; letters, digits and `-._~!*'()/:;@+$` stay as they are.
fn percent_encode(s: &str, in_list: bool) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        let plain =
            b.is_ascii_alphanumeric() || b"-._~!*'()/:;@+$".contains(&b) || (b == b',' && !in_list);
        if plain {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Decodes %XX escapes; an escape that is not two hex digits is kept as it is.
#[must_use]
pub fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        // Two hex digits, read as bytes: slicing the str could split a character ("%€"), and
        // from_str_radix would also take a sign ("%+1").
        let hex = |b: u8| char::from(b).to_digit(16);
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let (Some(hi), Some(lo)) = (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                out.push((hi * 16 + lo) as u8);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// What a link's state part said, ready to apply to a lesson.
#[derive(Clone, Debug, PartialEq)]
pub enum LinkState {
    /// The first form, JSON (`{…}`, as serde reads a state; `[…]` too): the whole state.
    Json(Value),
    /// The short form: one state part per pair, as JSON values at their paths, in the link's
    /// order.
    Pairs(Vec<(String, Value)>),
}

/// The most characters a notice quotes of a link: enough to recognise the part, too few for a
/// link to write a message of its own into the page.
pub const QUOTE_CHARS: usize = 32;

/// The longest value a link may give one setting, in bytes as written in the link: a full
/// Converter field (1,000 characters), percent-encoded, fits.
pub const MAX_VALUE_BYTES: usize = 4 * 1024;

/// A piece of a link as a notice quotes it: in quotation marks, on one line (control characters
/// become spaces), at most [`QUOTE_CHARS`] characters, then how long it was.
///
/// ```
/// assert_eq!(rotlab::link::quote("1e999"), "“1e999”");
/// assert_eq!(rotlab::link::quote("a\nb"), "“a b”");
/// let long = "x".repeat(100);
/// assert_eq!(rotlab::link::quote(&long), format!("“{}…” (100 characters)", "x".repeat(32)));
/// ```
#[must_use]
pub fn quote(text: &str) -> String {
    let line = one_line(text);
    let n = line.chars().count();
    if n > QUOTE_CHARS {
        let head: String = line.chars().take(QUOTE_CHARS).collect();
        format!("“{head}…” ({n} characters)")
    } else {
        format!("“{line}”")
    }
}

/// `text` with every control character (a newline, a tab) as a space.
fn one_line(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// A lesson's reason for refusing a state, on one line and at most 120 characters, with what
/// serde quotes of the value (between backticks: the link chose it) quoted as [`quote`] does.
fn clip(reason: &str) -> String {
    let mut line = String::new();
    for (i, part) in reason.split('`').enumerate() {
        if i % 2 == 1 {
            line.push_str(&quote(part));
        } else {
            line.push_str(&one_line(part));
        }
    }
    if line.chars().count() > 120 {
        format!("{}…", line.chars().take(120).collect::<String>())
    } else {
        line
    }
}

/// Reads a link's state part (what follows `?`) against `start`, the lesson's default state,
/// which gives each key its type. Returns what could be read and, for each pair that could
/// not, one short reason.
pub fn decode(state: &str, start: &Value) -> Result<(LinkState, Vec<String>), String> {
    let decoded = percent_decode(state);
    if decoded.trim_start().starts_with(['{', '[']) {
        let json: Value = serde_json::from_str(&decoded)
            .map_err(|e| format!("the state is not valid JSON ({e})"))?;
        return Ok((LinkState::Json(json), Vec::new()));
    }
    let mut version = None;
    let mut pairs = Vec::new();
    let mut problems = Vec::new();
    for (n, pair) in state.split('&').filter(|p| !p.is_empty()).enumerate() {
        let (key, raw) = pair.split_once('=').unwrap_or((pair, ""));
        let key = percent_decode(key);
        // The version is the first pair: a later `v` is a setting (the q p q* lesson's vector).
        if n == 0 && key == "v" {
            version = Some(percent_decode(raw));
            continue;
        }
        let Some(template) = lookup(start, &key) else {
            problems.push(format!("{} is not a setting of this lesson", quote(&key)));
            continue;
        };
        if raw.len() > MAX_VALUE_BYTES {
            problems.push(format!(
                "{}: the value is {} bytes long, and a link may give a setting at most {MAX_VALUE_BYTES}",
                quote(&key),
                raw.len()
            ));
            continue;
        }
        match read_value(raw, template) {
            Ok(value) => pairs.push((key, value)),
            Err(why) => problems.push(format!("{}: {why}", quote(&key))),
        }
    }
    match version.as_deref() {
        Some(VERSION) => Ok((LinkState::Pairs(pairs), problems)),
        Some(other) => {
            // A version number as it is; anything else quoted, as every part of a link is.
            let short = other.len() <= 8 && other.chars().all(|c| c.is_ascii_alphanumeric());
            let shown = if short {
                other.to_owned()
            } else {
                quote(other)
            };
            Err(format!(
                "the link is in format v={shown}, and this rotlab reads v={VERSION}"
            ))
        }
        None if pairs.is_empty() && problems.is_empty() => Ok((LinkState::Pairs(pairs), problems)),
        None => Err(format!(
            "the link's state has no version (v={VERSION} is what this rotlab reads)"
        )),
    }
}

/// Opens a link's state part (what follows `?`) in `lesson`: first back at `start`, its start,
/// then the link's state, pair by pair, each kept only if the lesson accepts the state with it:
/// the nearest valid state to what the link asks for. Returns what was not followed, one short
/// reason each.
pub fn apply(lesson: &mut dyn AnyLesson, state: &str, start: &Value) -> Vec<String> {
    lesson.reset();
    match decode(state, start) {
        Err(e) => vec![e],
        Ok((LinkState::Json(json), _)) => lesson.set_state(json).err().into_iter().collect(),
        Ok((LinkState::Pairs(pairs), mut problems)) => {
            let mut state = start.clone();
            for (key, value) in pairs {
                let mut next = state.clone();
                set_path(&mut next, &key, value);
                match lesson.set_state(next.clone()) {
                    Ok(()) => state = next,
                    Err(e) => problems.push(format!("{}: {}", quote(&key), clip(&e))),
                }
            }
            problems
        }
    }
}

/// The value at a dotted path (`camera.yaw`) of a JSON object.
fn lookup<'a>(v: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.')
        .try_fold(v, |v, key| v.as_object().and_then(|m| m.get(key)))
}

/// Sets the value at a dotted path, which must exist.
pub fn set_path(v: &mut Value, path: &str, value: Value) {
    let mut keys = path.split('.').peekable();
    let mut at = v;
    while let Some(key) = keys.next() {
        let Some(map) = at.as_object_mut() else {
            return;
        };
        if keys.peek().is_none() {
            map.insert(key.to_owned(), value);
            return;
        }
        at = map
            .entry(key.to_owned())
            .or_insert_with(|| Value::Object(Map::new()));
    }
}

/// Reads one value in the type of `template` (the lesson's start value at that key).
fn read_value(raw: &str, template: &Value) -> Result<Value, String> {
    match template {
        Value::Array(items) if items.iter().all(is_scalar) => {
            if raw.is_empty() {
                return Ok(Value::Array(Vec::new()));
            }
            raw.split(',')
                .enumerate()
                .map(|(i, item)| {
                    let like = items.get(i).or(items.first()).unwrap_or(&Value::Null);
                    read_scalar(&percent_decode(item), like)
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Value::Array)
        }
        Value::Number(_) | Value::Bool(_) | Value::String(_) => {
            read_scalar(&percent_decode(raw), template)
        }
        // Nothing (an unset option) or a structure: JSON, or else a bare name.
        _ => {
            let text = percent_decode(raw);
            Ok(serde_json::from_str(&text).unwrap_or(Value::String(text)))
        }
    }
}

fn read_scalar(text: &str, like: &Value) -> Result<Value, String> {
    match like {
        Value::Number(n) if !n.is_f64() => text
            .parse::<i64>()
            .map(Value::from)
            .map_err(|_| format!("{} is not a whole number", quote(text))),
        Value::Number(_) => {
            let x: f64 = text
                .parse()
                .map_err(|_| format!("{} is not a number", quote(text)))?;
            serde_json::Number::from_f64(x)
                .map(Value::Number)
                .ok_or_else(|| format!("{} is not a finite number", quote(text)))
        }
        Value::Bool(_) => match text {
            "true" => Ok(Value::Bool(true)),
            "false" => Ok(Value::Bool(false)),
            _ => Err(format!("{} is neither true nor false", quote(text))),
        },
        Value::String(_) => Ok(Value::String(text.to_owned())),
        _ => Ok(serde_json::from_str(text).unwrap_or(Value::String(text.to_owned()))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn start() -> Value {
        json!({
            "angles_deg": [30.0, 60.0, 20.0],
            "order": "ZYX",
            "step": 0,
            "show": [true, true],
            "camera": {"yaw": -1.0, "distance": 5.2},
            "escape": null,
            "text": "1, 1, 1"
        })
    }

    /// A setting called `v` is not the version: only the first pair is.
    #[test]
    fn a_setting_named_v_is_not_the_version() {
        let start = json!({"v": [1.0, 0.0, 0.0], "angle_deg": 30.0});
        let now = json!({"v": [1.0, 0.0, 0.3], "angle_deg": 30.0});
        let link = encode("rotating-vectors", &now, &start);
        assert_eq!(link, "#rotating-vectors?v=1&v=1,0,0.3");
        let (state, problems) = decode(split(&link).state.unwrap(), &start).unwrap();
        assert_eq!(problems, Vec::<String>::new());
        assert_eq!(
            state,
            LinkState::Pairs(vec![("v".to_owned(), json!([1.0, 0.0, 0.3]))])
        );
    }

    #[test]
    fn writes_only_what_changed_in_the_short_form() {
        let mut now = start();
        now["camera"]["yaw"] = json!(0.25);
        now["order"] = json!("XYZ");
        now["text"] = json!("0 -1 0\n1 & 2");
        now["escape"] = json!({"to": [1.0, 2.0]});
        assert_eq!(
            encode("gimbal-lock", &now, &start()),
            "#gimbal-lock?v=1&camera.yaw=0.25&escape=%7B%22to%22:%5B1.0%2C2.0%5D%7D\
             &order=XYZ&text=0%20-1%200%0A1%20%26%202"
        );
    }

    #[test]
    fn reads_back_what_it_writes() {
        let mut now = start();
        now["angles_deg"] = json!([-45.5, 90.0, 1e-7]);
        now["step"] = json!(3);
        now["show"] = json!([false, true]);
        now["text"] = json!("a,b & c = d # ü");
        now["escape"] = json!({"to": [1.0, 2.0]});
        let link = encode("x", &now, &start());
        let state = split(&link).state.unwrap();
        let (LinkState::Pairs(pairs), problems) = decode(state, &start()).unwrap() else {
            panic!("the short form")
        };
        assert!(problems.is_empty(), "{problems:?}");
        let mut back = start();
        for (k, v) in pairs {
            set_path(&mut back, &k, v);
        }
        assert_eq!(back, now);
    }

    #[test]
    fn bad_pairs_are_reported_one_by_one() {
        let (LinkState::Pairs(pairs), problems) =
            decode("v=1&order=XYZ&nope=1&angles_deg=1,x,3&step=2.5", &start()).unwrap()
        else {
            panic!("the short form")
        };
        assert_eq!(pairs, vec![("order".to_owned(), json!("XYZ"))]);
        assert_eq!(
            problems,
            vec![
                "“nope” is not a setting of this lesson",
                "“angles_deg”: “x” is not a number",
                "“step”: “2.5” is not a whole number",
            ]
        );
        assert!(decode("v=2&order=XYZ", &start())
            .unwrap_err()
            .contains("v=2"));
        assert!(decode("order=XYZ", &start())
            .unwrap_err()
            .contains("no version"));
        let (_, problems) = decode("v=1&angles_deg=1e999,0,0", &start()).unwrap();
        assert!(problems[0].contains("not a finite"), "{problems:?}");
    }

    #[test]
    fn splits_urls_fragments_and_bare_ids() {
        let url = "https://example.org/rotlab/?backend=webgl#slerp?v=1&t=0.3";
        let f = split(fragment_of(url));
        assert_eq!((f.id, f.state), ("slerp", Some("v=1&t=0.3")));
        assert_eq!(fragment_of("https://example.org/"), "");
        assert_eq!(fragment_of("#slerp?v=1"), "#slerp?v=1");
        assert_eq!(split("#slerp").id, "slerp");
        assert_eq!(split("slerp?v=1").state, Some("v=1"));
        assert_eq!(split("slerp#basis-3d").id, "slerp#basis-3d");
    }

    #[test]
    fn percent_decoding() {
        assert_eq!(percent_decode("%7B%22a%22%3A1%7D"), "{\"a\":1}");
        assert_eq!(percent_decode("100%"), "100%");
        assert_eq!(percent_decode("%zz"), "%zz");
        assert_eq!(percent_decode("%4"), "%4");
        // Found by tests/app/random_input: a character after '%' that is not one byte panicked,
        // and a sign was read as part of the number.
        assert_eq!(percent_decode("%€1"), "%€1");
        assert_eq!(percent_decode("%+1"), "%+1");
    }
}
