//! Reading a learner's answers: numbers as people write them for hand calculation, and choices.

use super::{Answer, Input};

/// One number as a person writes it for hand calculation: a decimal (`-0.5`, `1e-3`), a
/// fraction (`1/2`), a root (`√2`, `sqrt(2)`), or a product/quotient of those (`√2/2`,
/// `-sqrt(3)/2`, `3√2/4`).
pub fn parse_exact(text: &str) -> Result<f64, String> {
    let t = text.trim().replace('−', "-");
    if t.is_empty() {
        return Err("an empty number".to_owned());
    }
    let (sign, body) = match t.strip_prefix('-') {
        Some(rest) => (-1.0, rest.trim_start()),
        None => (1.0, t.strip_prefix('+').unwrap_or(&t).trim_start()),
    };
    let mut parts = body.split('/');
    let first = parts.next().unwrap_or_default();
    let mut value = product(first).ok_or_else(|| format!("'{text}' is not a number"))?;
    for divisor in parts {
        let d = product(divisor).ok_or_else(|| format!("'{text}' is not a number"))?;
        if d == 0.0 {
            return Err(format!("'{text}' divides by zero"));
        }
        value /= d;
    }
    if value.is_finite() {
        Ok(sign * value)
    } else {
        Err(format!("'{text}' is not a finite number"))
    }
}

/// `3`, `√2`, `sqrt(2)`, `3√2`, `3*√2`: a number times an optional root.
fn product(s: &str) -> Option<f64> {
    let s = s.trim();
    let (coef, root) = if let Some(at) = s.find('√') {
        (&s[..at], Some(&s[at + '√'.len_utf8()..]))
    } else if let Some(at) = s.find("sqrt(") {
        let inner = s[at + 5..].strip_suffix(')')?;
        (&s[..at], Some(inner))
    } else {
        (s, None)
    };
    let coef = coef.trim().trim_end_matches('*').trim();
    let c = if coef.is_empty() {
        1.0
    } else {
        rotmath::parse_number(coef).ok()?
    };
    match root {
        None if coef.is_empty() => None,
        None => Some(c),
        Some(r) => {
            let r = rotmath::parse_number(r.trim()).ok()?;
            (r >= 0.0).then(|| c * r.sqrt())
        }
    }
}

/// `count` numbers from one field: separated by commas or semicolons when there are any,
/// else by spaces; brackets ignored.
pub fn parse_numbers(text: &str, count: usize) -> Result<Vec<f64>, String> {
    let cleaned: String = text
        .chars()
        .map(|c| if "[](){}".contains(c) { ' ' } else { c })
        .collect();
    let items: Vec<&str> = if cleaned.contains([',', ';']) {
        cleaned.split([',', ';']).collect()
    } else {
        cleaned.split_whitespace().collect()
    };
    let items: Vec<&str> = items.into_iter().map(str::trim).collect();
    if items.iter().all(|s| s.is_empty()) {
        return Err(format!(
            "type {count} number{}",
            if count == 1 { "" } else { "s" }
        ));
    }
    let values = items
        .iter()
        .map(|s| parse_exact(s))
        .collect::<Result<Vec<_>, _>>()?;
    if values.len() != count {
        return Err(format!(
            "{} number{} given, {count} wanted",
            values.len(),
            if values.len() == 1 { "" } else { "s" }
        ));
    }
    Ok(values)
}

/// Every answer read from its text, or why one cannot be.
pub fn read_answers(inputs: &[Input], texts: &[String]) -> Result<Vec<Answer>, String> {
    inputs
        .iter()
        .enumerate()
        .map(|(i, input)| {
            let text = texts.get(i).map_or("", String::as_str);
            match input {
                Input::Numbers { label, count } => parse_numbers(text, *count)
                    .map(Answer::Numbers)
                    .map_err(|e| format!("{label}: {e}")),
                Input::Tips { label } => {
                    let text = if text.is_empty() {
                        super::tips::START
                    } else {
                        text
                    };
                    parse_numbers(text, 4)
                        .map(Answer::Numbers)
                        .map_err(|e| format!("{label}: {e}"))
                }
                Input::Choice { label, options } => text
                    .parse::<usize>()
                    .ok()
                    .filter(|&c| c < options.len())
                    .map(Answer::Choice)
                    .ok_or_else(|| format!("{label}: pick one")),
            }
        })
        .collect()
}
