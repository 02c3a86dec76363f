//! Numbers as a person writes them by hand (`√2/2`, `1/2`, `1 + 2i − k`), for questions and
//! solutions: the answer reader ([`super::parse_exact`]) reads every one of them back.

use super::Rng;
use crate::widgets;

/// `v` as a person writes it when it is `k√n/m` for small whole k, n ∈ {1, 2, 3, 6} and
/// m ∈ {1, 2, 3, 4, 6, 12} (`−1`, `1/2`, `√2/2`, `√6/6`, `3√2/4`), else three decimals trimmed.
/// The practice parser reads every one of these back.
#[must_use]
pub fn exact(v: f64) -> String {
    if v.abs() < 1e-12 {
        return "0".to_owned();
    }
    for n in [1u32, 2, 3, 6] {
        let root = f64::from(n).sqrt();
        for m in [1u32, 2, 3, 4, 6, 12] {
            let k = v * f64::from(m) / root;
            let whole = k.round();
            if whole != 0.0 && whole.abs() <= 48.0 && (k - whole).abs() < 1e-9 {
                let sign = if whole < 0.0 { "−" } else { "" };
                let k = whole.abs();
                let coef = match (n, k == 1.0) {
                    (1, _) => format!("{k}"),
                    (_, true) => format!("√{n}"),
                    (_, false) => format!("{k}√{n}"),
                };
                let den = if m == 1 {
                    String::new()
                } else {
                    format!("/{m}")
                };
                return format!("{sign}{coef}{den}");
            }
        }
    }
    widgets::fmt(v)
}

/// Several numbers with [`exact`], joined with ", ".
#[must_use]
pub fn exact_list(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| exact(*v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A number as a factor in a written product: a negative one in brackets, `(−1)·0.5` and
/// `(−2)²`, not `−1·0.5` or `−2²`. `text` is the number already written (`exact`, `fmt`, `list`).
#[must_use]
pub fn factor(text: String) -> String {
    if text.starts_with('−') {
        format!("({text})")
    } else {
        text
    }
}

/// `w + xi + yj + zk` with [`exact`] numbers, zero parts left out: `1 + 2i − k`,
/// `√2/2 + (√2/2)k`.
#[must_use]
pub fn quat_text(q: [f64; 4]) -> String {
    let mut s = String::new();
    for (v, unit) in q.iter().zip(["", "i", "j", "k"]) {
        if v.abs() < 1e-12 {
            continue;
        }
        let t = exact(v.abs());
        let term = if unit.is_empty() {
            t
        } else if t == "1" {
            unit.to_owned()
        } else if t.contains(['/', '√', '.']) {
            format!("({t}){unit}")
        } else {
            format!("{t}{unit}")
        };
        if s.is_empty() {
            if *v < 0.0 {
                s.push('−');
            }
        } else {
            s.push_str(if *v < 0.0 { " − " } else { " + " });
        }
        s.push_str(&term);
    }
    if s.is_empty() {
        "0".to_owned()
    } else {
        s
    }
}

/// A quaternion with whole components from −3 to 3 and at least `nonzero` of them not 0.
pub fn small_quat(rng: &mut Rng, nonzero: usize) -> [f64; 4] {
    loop {
        let q = [(); 4].map(|()| rng.int(-3, 3) as f64);
        if q.iter().filter(|v| **v != 0.0).count() >= nonzero {
            return q;
        }
    }
}

/// Whole numbers as typed: `1,2,0,-1` (for summaries).
pub fn plain(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{v}"))
        .collect::<Vec<_>>()
        .join(",")
}
