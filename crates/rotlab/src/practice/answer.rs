//! Reading a learner's answers: numbers as people write them for hand calculation, and choices.

use super::{Answer, Input};

/// One number as a person writes it for hand calculation: a decimal (`-0.5`, `1e-3`), a
/// fraction (`1/2`), a root (`√2`, `√(3)`, `sqrt(2)`), brackets (`(√2)/2`, `sqrt(3/4)`), and
/// products, quotients, sums and differences of those (`√2/2`, `-sqrt(3)/2`, `3√2/4`,
/// `1 - √3/2`). A number written against a root or a bracket multiplies it, and binds
/// before `*` and `/`, as on paper: `1/2√3` is 1/(2√3).
pub fn parse_exact(text: &str) -> Result<f64, String> {
    let not_a_number = || format!("'{}' is not a number", text.trim());
    let tokens = tokens(text).ok_or_else(not_a_number)?;
    if tokens.is_empty() {
        return Err("an empty number".to_owned());
    }
    let mut reader = Reader {
        tokens: &tokens,
        at: 0,
    };
    let value = reader.sum().map_err(|e| match e {
        Fault::Syntax => not_a_number(),
        Fault::DivideByZero => format!("'{}' divides by zero", text.trim()),
        Fault::NegativeRoot => format!("'{}' takes the root of a negative number", text.trim()),
    })?;
    if reader.at != tokens.len() {
        return Err(not_a_number());
    }
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("'{}' is not a finite number", text.trim()))
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Token {
    Number(f64),
    Plus,
    Minus,
    Times,
    Divide,
    Root,
    Open,
    Close,
}

/// The tokens of `text`, or `None` for a character no number has.
fn tokens(text: &str) -> Option<Vec<Token>> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let token = match c {
            c if c.is_whitespace() => {
                i += 1;
                continue;
            }
            '+' => Token::Plus,
            '-' | '−' => Token::Minus,
            '*' | '×' | '·' => Token::Times,
            '/' | '÷' => Token::Divide,
            '√' => Token::Root,
            '(' => Token::Open,
            ')' => Token::Close,
            's' | 'S' => {
                let word: String = chars[i..].iter().take(4).collect();
                if !word.eq_ignore_ascii_case("sqrt") {
                    return None;
                }
                i += 4;
                out.push(Token::Root);
                continue;
            }
            c if c.is_ascii_digit() || c == '.' => {
                let start = i;
                while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                    i += 1;
                }
                // An exponent only when digits follow: `2e3`, `1e-3`.
                if i < chars.len() && matches!(chars[i], 'e' | 'E') {
                    let mut j = i + 1;
                    if j < chars.len() && matches!(chars[j], '+' | '-') {
                        j += 1;
                    }
                    if j < chars.len() && chars[j].is_ascii_digit() {
                        while j < chars.len() && chars[j].is_ascii_digit() {
                            j += 1;
                        }
                        i = j;
                    }
                }
                let number: String = chars[start..i].iter().collect();
                out.push(Token::Number(rotmath::parse_number(&number).ok()?));
                continue;
            }
            _ => return None,
        };
        out.push(token);
        i += 1;
    }
    Some(out)
}

enum Fault {
    Syntax,
    DivideByZero,
    NegativeRoot,
}

/// Recursive descent over the tokens: sum → product → juxtaposed → signed → atom.
struct Reader<'a> {
    tokens: &'a [Token],
    at: usize,
}

impl Reader<'_> {
    fn peek(&self) -> Option<Token> {
        self.tokens.get(self.at).copied()
    }

    fn take(&mut self, token: Token) -> bool {
        let found = self.peek() == Some(token);
        self.at += usize::from(found);
        found
    }

    fn sum(&mut self) -> Result<f64, Fault> {
        let mut value = self.product()?;
        loop {
            if self.take(Token::Plus) {
                value += self.product()?;
            } else if self.take(Token::Minus) {
                value -= self.product()?;
            } else {
                return Ok(value);
            }
        }
    }

    fn product(&mut self) -> Result<f64, Fault> {
        let mut value = self.juxtaposed()?;
        loop {
            if self.take(Token::Times) {
                value *= self.juxtaposed()?;
            } else if self.take(Token::Divide) {
                let d = self.juxtaposed()?;
                if d == 0.0 {
                    return Err(Fault::DivideByZero);
                }
                value /= d;
            } else {
                return Ok(value);
            }
        }
    }

    /// `3√2`, `2(1/2)`, `√2√3`: factors written against a root or a bracket.
    fn juxtaposed(&mut self) -> Result<f64, Fault> {
        let mut value = self.signed()?;
        while matches!(self.peek(), Some(Token::Root | Token::Open)) {
            value *= self.atom()?;
        }
        Ok(value)
    }

    fn signed(&mut self) -> Result<f64, Fault> {
        if self.take(Token::Minus) {
            Ok(-self.signed()?)
        } else if self.take(Token::Plus) {
            self.signed()
        } else {
            self.atom()
        }
    }

    fn atom(&mut self) -> Result<f64, Fault> {
        match self.peek() {
            Some(Token::Number(v)) => {
                self.at += 1;
                Ok(v)
            }
            Some(Token::Root) => {
                self.at += 1;
                let r = self.atom()?;
                if r < 0.0 {
                    Err(Fault::NegativeRoot)
                } else {
                    Ok(r.sqrt())
                }
            }
            Some(Token::Open) => {
                self.at += 1;
                let v = self.sum()?;
                if self.take(Token::Close) {
                    Ok(v)
                } else {
                    Err(Fault::Syntax)
                }
            }
            _ => Err(Fault::Syntax),
        }
    }
}

/// `text` with the brackets that only group a list (`[1, 2, 3]`, `(0, 1)`, `{1 2}`) made
/// spaces. Round brackets that belong to a number stay: after a root (`sqrt(2)`, `√(3)`),
/// or around one number of the list (`(√2)/2, 0`).
fn without_list_brackets(text: &str) -> String {
    let mut chars: Vec<char> = text
        .chars()
        .map(|c| if "[]{}".contains(c) { ' ' } else { c })
        .collect();
    let listed_by_commas = chars.iter().any(|&c| c == ',' || c == ';');
    let mut open = Vec::new();
    for i in 0..chars.len() {
        match chars[i] {
            '(' => open.push(i),
            ')' => {
                let Some(start) = open.pop() else { continue };
                let before: String = chars[..start].iter().collect();
                let before = before.trim_end();
                let after_root =
                    before.ends_with('√') || before.to_ascii_lowercase().ends_with("sqrt");
                let inside = &chars[start + 1..i];
                let a_list = inside.iter().any(|&c| c == ',' || c == ';')
                    || (!listed_by_commas && inside.iter().any(|c| c.is_whitespace()));
                if !after_root && a_list {
                    chars[start] = ' ';
                    chars[i] = ' ';
                }
            }
            _ => {}
        }
    }
    chars.into_iter().collect()
}

/// The numbers of a list separated by spaces. A space beside an operator does not separate:
/// `√2 / 2 0` is √2/2 and 0, `1 - 1/2` is one number; a sign against its number (`1 -1`)
/// starts the next one.
fn spaced_items(text: &str) -> Vec<String> {
    let mut items: Vec<String> = Vec::new();
    let mut glue_next = false;
    for piece in text.split_whitespace() {
        let binary_only = matches!(piece, "+" | "-" | "−");
        let starts_joined = piece.starts_with(['*', '×', '·', '/', '÷']);
        match items.last_mut() {
            Some(last) if glue_next || binary_only || starts_joined => last.push_str(piece),
            _ => items.push(piece.to_owned()),
        }
        glue_next = piece.ends_with(['*', '×', '·', '/', '÷', '+', '-', '−']);
    }
    items
}

/// `count` numbers from one field: separated by commas or semicolons when there are any,
/// else by spaces; brackets around the list or its rows ignored.
pub fn parse_numbers(text: &str, count: usize) -> Result<Vec<f64>, String> {
    let cleaned = without_list_brackets(text);
    let items: Vec<String> = if cleaned.contains([',', ';']) {
        cleaned
            .split([',', ';'])
            .map(|s| s.trim().to_owned())
            .collect()
    } else {
        spaced_items(&cleaned)
    };
    let items: Vec<&str> = items.iter().map(String::as_str).collect();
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
