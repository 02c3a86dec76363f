//! Summary statistics of frame times.

use std::time::Duration;

/// The median and the 95th percentile of a series, in milliseconds.
#[derive(Clone, Copy, Debug)]
pub struct Stats {
    pub median_ms: f64,
    pub p95_ms: f64,
}

/// Median and 95th percentile of `samples` (the nearest sample, no interpolation).
#[must_use]
pub fn stats(samples: &[Duration]) -> Stats {
    let mut ms: Vec<f64> = samples.iter().map(|d| d.as_secs_f64() * 1e3).collect();
    ms.sort_by(f64::total_cmp);
    let pick = |q: f64| {
        if ms.is_empty() {
            0.0
        } else {
            ms[((ms.len() - 1) as f64 * q).round() as usize]
        }
    };
    Stats {
        median_ms: pick(0.5),
        p95_ms: pick(0.95),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_known_samples() {
        let s: Vec<Duration> = (1..=100).map(Duration::from_millis).collect();
        let st = stats(&s);
        assert!((st.median_ms - 50.0).abs() <= 1.0, "{st:?}");
        assert!((st.p95_ms - 95.0).abs() <= 1.0, "{st:?}");
    }
}
