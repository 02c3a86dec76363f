//! Mutated deep links, in the JSON form and the short form.

use super::*;

/// Finite numbers that broke a lesson once, or could.
const EXTREME_NUMBERS: [f64; 8] = [1e308, -1e308, 3.5e38, -1e39, 1e-320, -0.0, 1e13, -2e15];

/// JSON values that do not belong where they are put.
fn weird_value(rng: &mut Rng) -> Value {
    // The numbers that broke things once: beyond f32, subnormal, negative zero, past the
    // ±1e12 a field holds, beyond u32.
    let mut numbers: Vec<Value> = EXTREME_NUMBERS.iter().map(|v| json!(v)).collect();
    numbers.extend([json!(u64::MAX), json!(-1)]);
    if rng.chance(0.5) {
        return rng.pick(&numbers).clone();
    }
    let mut values = numbers;
    values.extend([
        json!(0),
        json!(-1),
        json!(2),
        json!(0.5),
        json!(1e20),
        json!(4_294_967_296u64),
        json!(u64::MAX),
        json!(i64::MIN),
        json!(360),
        json!(-720.5),
        json!("NaN"),
        json!("inf"),
        json!("-Infinity"),
        json!("∞"),
        json!(""),
        json!("X"),
        json!("ZXZ"),
        json!("Extrinsic"),
        json!("Long"),
        json!("EulerLerp"),
        json!("Quaternion"),
        json!("Radians"),
        json!(true),
        json!(null),
        json!([]),
        json!({}),
        json!([1, 2, 3]),
        json!([1, 2, 3, 4, 5]),
        json!({"a": 1}),
        json!("x".repeat(5_000)),
    ]);
    rng.pick(&values).clone()
}

/// One random change somewhere in `v`: a key deleted or added, an item dropped or added, a value
/// of another type or another size.
fn mutate(rng: &mut Rng, v: &mut Value) {
    match v {
        Value::Object(map) if !map.is_empty() && rng.chance(0.8) => {
            let keys: Vec<String> = map.keys().cloned().collect();
            let k = rng.pick(&keys).clone();
            match rng.below(6) {
                0 => {
                    map.remove(&k);
                }
                1 => {
                    map.insert(format!("{k}_unknown"), weird_value(rng));
                }
                _ => mutate(rng, map.get_mut(&k).expect("a key just listed")),
            }
        }
        Value::Array(items) if !items.is_empty() && rng.chance(0.8) => match rng.below(6) {
            0 => {
                items.pop();
            }
            1 => items.push(weird_value(rng)),
            _ => {
                let i = rng.below(items.len());
                mutate(rng, &mut items[i]);
            }
        },
        Value::Number(n) if rng.chance(0.6) => {
            let x = n.as_f64().unwrap_or(0.0);
            *v = match rng.below(4) {
                0 => json!(x.to_string()),
                1 => json!(-x * 1e30),
                2 => json!(x + 0.5),
                _ => weird_value(rng),
            };
        }
        Value::String(s) if rng.chance(0.5) => {
            *v = match rng.below(3) {
                0 => json!(s.to_lowercase()),
                1 => json!(format!("{s}{s}")),
                _ => weird_value(rng),
            };
        }
        Value::Bool(b) if rng.chance(0.5) => *v = json!(!*b),
        _ => *v = weird_value(rng),
    }
}

/// Text a link may hold that is not the text a state serializes to.
fn mutate_text(rng: &mut Rng, text: &mut String) {
    let boundaries: Vec<usize> = text
        .char_indices()
        .map(|(i, _)| i)
        .chain([text.len()])
        .collect();
    let at = *rng.pick(&boundaries);
    match rng.below(12) {
        0 => text.truncate(at),
        1 => {
            let junk = [
                "\"", "{", "}", "[", "]", ",", ":", "NaN", "Infinity", "-", "\u{0}", "\n", "é",
                "€", "🙂", "\\", "\\u", "\\ud800", "?", "#", "&", "=", " ", "\u{202e}",
            ];
            let j = *rng.pick(&junk);
            text.insert_str(at, j);
        }
        2 => {
            // The first number written as JSON cannot write it.
            if let Some(start) = text.find(|c: char| c.is_ascii_digit()) {
                let end = text[start..]
                    .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
                    .map_or(text.len(), |e| start + e);
                let word =
                    *rng.pick(&["NaN", "Infinity", "-Infinity", "1e999", "0x10", "01", ".5"]);
                text.replace_range(start..end, word);
            }
        }
        // Percent-escaped, all of it (decodes to the same) or the JSON punctuation only.
        3 => *text = text.bytes().map(|b| format!("%{b:02X}")).collect(),
        4 => {
            *text = text
                .chars()
                .map(|c| match c {
                    '"' | '{' | '}' | ' ' | ':' | ',' => format!("%{:02x}", c as u32),
                    c => c.to_string(),
                })
                .collect()
        }
        // Escapes that are not escapes, or that decode to bytes that are not UTF-8.
        5 => {
            let bad = [
                "%", "%G1", "%zz", "%€1", "%é", "%+1", "%FF", "%C3", "%00", "%2", "%%", "%E2%82",
            ];
            let b = *rng.pick(&bad);
            text.insert_str(at, b);
        }
        6 => {
            let depth = *rng.pick(&[200usize, 5_000]);
            *text = format!("{}{text}{}", "[".repeat(depth), "]".repeat(depth));
        }
        7 => {
            // A key twice.
            if let Some(first) = text.find('{') {
                text.insert_str(first + 1, "\"camera\":{},\"t\":0.25,\"t\":0.75,");
            }
        }
        8 => {
            // Random printable bytes.
            let n = 1 + rng.below(8);
            let s: String = (0..n)
                .map(|_| char::from(33 + rng.below(94) as u8))
                .collect();
            text.insert_str(at, &s);
        }
        9 => text.push_str(&" ".repeat(100_000)),
        _ => {}
    }
}

fn weird_id(rng: &mut Rng, ids: &[&str]) -> String {
    let real = *rng.pick(ids);
    match rng.below(6) {
        0 => real.to_uppercase(),
        1 => format!("{real} "),
        2 => format!("%{:02X}{}", real.as_bytes()[0], &real[1..]),
        3 => "x".repeat(10_000),
        _ => (*rng.pick(&[
            "",
            "no-such-lesson",
            " slerp",
            "slerp/",
            "../errata",
            "slerp#basis-3d",
            "💥",
            "null",
            "0",
            "rotation-2d\u{0}",
            "basis-3d\n",
        ]))
        .to_owned(),
    }
}

/// The states links are made from: every lesson's start, and the states the errata page opens.
fn link_bases() -> Vec<(&'static str, Value)> {
    let mut bases: Vec<(&'static str, Value)> = rotlab::lessons::all()
        .iter()
        .map(|l| (l.id(), l.state()))
        .collect();
    for e in rotlab::lessons::errata::errata() {
        for (_, id, state) in e.links {
            if let Some(state) = state {
                bases.push((id, state));
            }
        }
    }
    bases
}

fn mutated_fragment(rng: &mut Rng, ids: &[&str], bases: &[(&'static str, Value)]) -> String {
    let (id, base) = rng.pick(bases);
    let id = if rng.chance(0.1) {
        weird_id(rng, ids)
    } else {
        (*id).to_owned()
    };
    let mut v = base.clone();
    if rng.chance(0.9) {
        for _ in 0..1 + rng.below(3) {
            mutate(rng, &mut v);
        }
    }
    let mut text = v.to_string();
    if rng.chance(0.5) {
        mutate_text(rng, &mut text);
    }
    let hash = *rng.pick(&["#", "#", "#", "#", "##", ""]);
    match rng.below(20) {
        0 => format!("{hash}{id}"),
        1 => format!("{hash}{id}?"),
        2 => format!("{hash}{id}??{text}"),
        _ => format!("{hash}{id}?{text}"),
    }
}

/// %XX with two hex digits is a byte; anything else is kept as it is; bytes that are not UTF-8
/// become U+FFFD (written here from the fragment's documented meaning, not from app.rs).
fn percent_decoded(s: &str) -> String {
    let mut out: Vec<u8> = Vec::new();
    let mut rest = s.as_bytes();
    while let Some(at) = rest.iter().position(|&b| b == b'%') {
        out.extend_from_slice(&rest[..at]);
        let after = &rest[at + 1..];
        let hex = after
            .get(..2)
            .filter(|h| h.iter().all(u8::is_ascii_hexdigit))
            .and_then(|h| std::str::from_utf8(h).ok());
        match hex {
            Some(h) => {
                out.push(u8::from_str_radix(h, 16).expect("two hex digits"));
                rest = &after[2..];
            }
            None => {
                out.push(b'%');
                rest = after;
            }
        }
    }
    out.extend_from_slice(rest);
    String::from_utf8_lossy(&out).into_owned()
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Verdict {
    /// The fragment named a lesson (and a state it accepts): shown, no notice.
    Applied,
    /// Refused with a notice; the lesson is at its start.
    Refused,
    /// An empty fragment: nothing changes.
    Ignored,
}

/// What a fresh app did with `fragment`, checked against what the fragment says.
fn link_verdict(
    app: &RotlabApp,
    fragment: &str,
    scratch: &mut Scratch,
    starts: &HashMap<&str, Value>,
) -> Result<Verdict, String> {
    let ids = RotlabApp::lesson_ids();
    let current = app.current_lesson();
    let at_start = |id: &str| -> Result<(), String> {
        if current.id() != id {
            return Err(format!("shows {} instead of {id}", current.id()));
        }
        if current.state() != starts[id] {
            return Err(format!(
                "{id} is not at its start: {}",
                short(&current.state().to_string(), 300)
            ));
        }
        Ok(())
    };
    let f = fragment.trim_start_matches('#');
    let verdict = if f.is_empty() {
        if let Some(n) = app.notice() {
            return Err(format!("a notice for an empty fragment: {n}"));
        }
        at_start(ids[0])?;
        Verdict::Ignored
    } else {
        let (id, state) = match f.split_once('?') {
            Some((id, state)) => (id, Some(state)),
            None => (f, None),
        };
        if !ids.contains(&id) {
            if app.notice().is_none() {
                return Err("an unknown lesson without a notice".to_owned());
            }
            at_start(ids[0])?;
            Verdict::Refused
        } else if let Some(state) = state.filter(|s| !s.trim().is_empty()) {
            let want = serde_json::from_str::<Value>(&percent_decoded(state))
                .map_err(|e| e.to_string())
                .and_then(|v| {
                    let fresh = scratch.get(id);
                    fresh.set_state(v)?;
                    Ok(fresh.state())
                });
            match (want, app.notice()) {
                (Ok(want), None) => {
                    if current.id() != id || current.state() != want {
                        return Err(format!(
                            "applied, but not as the lesson reads it: shows {} in {}",
                            current.id(),
                            short(&current.state().to_string(), 300)
                        ));
                    }
                    Verdict::Applied
                }
                (Err(_), Some(_)) => {
                    at_start(id)?;
                    Verdict::Refused
                }
                (Ok(_), Some(n)) => return Err(format!("refused a state the lesson accepts: {n}")),
                (Err(e), None) => {
                    return Err(format!("no notice, but the state cannot be read ({e})"))
                }
            }
        } else {
            if let Some(n) = app.notice() {
                return Err(format!("a notice for a plain lesson id: {n}"));
            }
            at_start(id)?;
            Verdict::Applied
        }
    };
    // Whatever happened, the lesson shown survives its own round trip.
    round_trip(current, scratch)?;
    Ok(verdict)
}

/// The app started at `fragment`, one frame drawn on the GPU and checked like a random step.
fn render_link(fragment: &str, scratch: &mut Scratch) -> Result<(), String> {
    let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
        let mut h = app_at(fragment, BASE);
        h.render().map_err(|e| format!("rendering failed: {e}"))?;
        // The notice quotes the link and serde's words about it.
        let typed = typed_shown(&h);
        let notice = |t: &str| h.state().notice() == Some(t) || typed(t);
        let bad = non_finite_on_screen(&h, &notice);
        if !bad.is_empty() {
            return Err(format!("NaN or ∞ on screen:\n    {}", bad.join("\n    ")));
        }
        round_trip(h.state().current_lesson(), scratch)
    }));
    outcome.unwrap_or_else(|p| Err(format!("panicked: {}", panic_text(&*p))))
}

#[test]
fn mutated_links_are_applied_or_refused() {
    let start = Instant::now();
    let ids = RotlabApp::lesson_ids();
    let bases = link_bases();
    let starts: HashMap<&str, Value> = rotlab::lessons::all()
        .iter()
        .map(|l| (l.id(), l.state()))
        .collect();
    let mut scratch = Scratch::new();
    let mut failures = Vec::new();
    let mut counts: HashMap<Verdict, usize> = HashMap::new();
    let mut rendered = 0;
    for seed in seeds() {
        let mut rng = Rng::new(seed ^ fnv1a("links"));
        for n in 0..LINKS_PER_SEED {
            let fragment = mutated_fragment(&mut rng, &ids, &bases);
            let report = |why: String| {
                format!(
                    "link {n} of seed {seed:#x} (ROTLAB_FUZZ_SEED={seed:#x}): {why}\n  fragment {}",
                    short(&fragment, 300)
                )
            };
            let opened = catch_unwind(|| {
                let mut app = RotlabApp::new(None, StartOptions::default());
                app.open_fragment(&fragment);
                app
            });
            let app = match opened {
                Ok(app) => app,
                Err(p) => {
                    failures.push(report(format!("panicked: {}", panic_text(&*p))));
                    continue;
                }
            };
            match link_verdict(&app, &fragment, &mut scratch, &starts) {
                Ok(v) => {
                    *counts.entry(v).or_default() += 1;
                    // Draw a sample: one applied link in eight, one refused in forty.
                    let every = if v == Verdict::Applied { 8 } else { 40 };
                    if counts[&v] % every == 1 {
                        rendered += 1;
                        if let Err(why) = render_link(&fragment, &mut scratch) {
                            failures.push(report(why));
                        }
                    }
                }
                Err(why) => failures.push(report(why)),
            }
        }
    }
    println!(
        "{} links ({counts:?}), {rendered} drawn, in {:.1} s",
        counts.values().sum::<usize>(),
        start.elapsed().as_secs_f64()
    );
    assert!(failures.is_empty(), "\n\n{}\n", failures.join("\n\n"));
    for v in [Verdict::Applied, Verdict::Refused] {
        assert!(
            counts.get(&v).copied().unwrap_or(0) >= 20,
            "too few {v:?} links: {counts:?}"
        );
    }
}

/// Links in the short form (`#id?v=1&key=value…`), made by the app from a mutated state and
/// then mutated as text: never a panic; the lesson named (or the first, with a notice); and
/// what is shown is a state the app writes a link for that reopens to the same view with no
/// notice (the nearest valid state, and stable).
#[test]
fn mutated_short_links_open_the_nearest_valid_view() {
    let ids = RotlabApp::lesson_ids();
    let bases = link_bases();
    let mut scratch = Scratch::new();
    let mut failures = Vec::new();
    let (mut with_notice, mut clean, mut rendered) = (0, 0, 0);
    for seed in seeds() {
        let mut rng = Rng::new(seed ^ fnv1a("short links"));
        for n in 0..LINKS_PER_SEED {
            let (id, base) = rng.pick(&bases);
            let mut v = base.clone();
            for _ in 0..rng.below(3) {
                mutate(&mut rng, &mut v);
            }
            // The app's own link for that state, if the lesson takes it; else its start's.
            let mut maker = RotlabApp::new(None, StartOptions::default());
            maker.select(id).expect("a lesson id from the app");
            let _ = maker.current_lesson_mut().set_state(v);
            let mut fragment = maker.fragment();
            if rng.chance(0.8) {
                mutate_text(&mut rng, &mut fragment);
            }
            let report = |why: String| {
                format!(
                    "short link {n} of seed {seed:#x} (ROTLAB_FUZZ_SEED={seed:#x}): {why}\n  fragment {}",
                    short(&fragment, 300)
                )
            };
            let opened = catch_unwind(|| {
                let mut app = RotlabApp::new(None, StartOptions::default());
                app.open_fragment(&fragment);
                app
            });
            let app = match opened {
                Ok(app) => app,
                Err(p) => {
                    failures.push(report(format!("panicked: {}", panic_text(&*p))));
                    continue;
                }
            };
            let named = fragment.trim_start_matches('#');
            let named = named.split_once('?').map_or(named, |(id, _)| id);
            if !named.is_empty()
                && !ids.contains(&named)
                && (app.notice().is_none() || app.current_lesson().id() != ids[0])
            {
                failures.push(report(
                    "a link to no lesson: not the first lesson with a notice".into(),
                ));
                continue;
            }
            if app.notice().is_some() {
                with_notice += 1;
            } else {
                clean += 1;
            }
            let again_link = app.fragment();
            let mut again = RotlabApp::new(None, StartOptions::default());
            again.open_fragment(&again_link);
            if again.notice().is_some()
                || again.current_lesson().id() != app.current_lesson().id()
                || again.current_lesson().state() != app.current_lesson().state()
                || again.fragment() != again_link
            {
                failures.push(report(format!(
                    "the view shown does not reopen from its own link {}: {:?}",
                    short(&again_link, 300),
                    again.notice()
                )));
                continue;
            }
            if (with_notice + clean) % 25 == 1 {
                rendered += 1;
                if let Err(why) = render_link(&fragment, &mut scratch) {
                    failures.push(report(why));
                }
            }
        }
    }
    println!("{clean} short links followed in full, {with_notice} in part, {rendered} drawn");
    assert!(failures.is_empty(), "\n\n{}\n", failures.join("\n\n"));
    assert!(
        clean >= 20 && with_notice >= 20,
        "{clean} clean, {with_notice} with a notice"
    );
}
