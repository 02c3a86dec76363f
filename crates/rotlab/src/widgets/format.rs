//! Numbers as the lessons print them: one formatter, one minus sign (U+2212 "−", which lines up
//! with "+" where a hyphen does not), never "−0", NaN and ∞ spelled out. Matrix cells keep a
//! fixed number of decimals so columns line up; prose trims trailing zeros.

use rotmath::Quat;

/// The one formatter: `decimals` decimals, trailing zeros trimmed when `trim`.
fn format_number(v: f64, decimals: usize, trim: bool) -> String {
    if v.is_nan() {
        return "NaN".to_owned();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞" } else { "−∞" }.to_owned();
    }
    let mut s = format!("{v:.decimals$}");
    if trim && s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    // "-0", "-0.000": a tiny negative number rounds to zero, and zero has no sign.
    if s.starts_with('-') && s[1..].bytes().all(|b| b == b'0' || b == b'.') {
        s.remove(0);
    }
    s.replace('-', "−")
}

/// Fixed decimals, for matrix cells and tables: `fmt_fixed(-0.5, 3)` is `−0.500`.
#[must_use]
pub fn fmt_fixed(v: f64, decimals: usize) -> String {
    format_number(v, decimals, false)
}

/// At most `decimals` decimals, trailing zeros trimmed: `fmt_dec(0.50, 3)` is `0.5`.
#[must_use]
pub fn fmt_dec(v: f64, decimals: usize) -> String {
    format_number(v, decimals, true)
}

/// At most 3 decimals, trimmed (see [`fmt_dec`]).
#[must_use]
pub fn fmt(v: f64) -> String {
    fmt_dec(v, 3)
}

/// A small number in scientific notation (`1.1e−16`), exactly `0` for zero.
#[must_use]
pub fn fmt_sci(v: f64) -> String {
    if v == 0.0 {
        return "0".to_owned();
    }
    if !v.is_finite() || (v.abs() >= 1e-3 && v.abs() < 1e4) {
        return fmt_dec(v, 4);
    }
    format!("{v:.1e}").replace('-', "−")
}

/// `w + xi + yj + zk` with signs folded in: `−60 + 12i − 3j + 24k`.
#[must_use]
pub fn fmt_quat(q: Quat<f64>) -> String {
    fmt_quat_with(q, fmt)
}

/// [`fmt_quat`] with a chosen number format.
#[must_use]
pub fn fmt_quat_with(q: Quat<f64>, f: impl Fn(f64) -> String) -> String {
    let mut s = f(q.w);
    for (v, unit) in [(q.x, "i"), (q.y, "j"), (q.z, "k")] {
        let t = f(v);
        match t.strip_prefix('−') {
            Some(rest) => s.push_str(&format!(" − {rest}{unit}")),
            None => s.push_str(&format!(" + {t}{unit}")),
        }
    }
    s
}

/// `(x, y, z)`.
#[must_use]
pub fn fmt_vec(v: [f64; 3]) -> String {
    format!("({}, {}, {})", fmt(v[0]), fmt(v[1]), fmt(v[2]))
}

/// Where a rotation sends the basis, in words, 2 decimals:
/// `x_r points to (0.71, 0.71, 0), y_r to (−0.71, 0.71, 0), z_r to (0, 0, 1)`.
#[must_use]
pub fn fmt_basis(m: rotmath::Mat3<f64>) -> String {
    let col = |i: usize| fmt_point(m.col(i).to_array());
    format!(
        "x_r points to {}, y_r to {}, z_r to {}",
        col(0),
        col(1),
        col(2)
    )
}

/// Where the tip of a 2D arrow from the origin is, in words, 2 decimals and its direction:
/// `at (0.71, 0.71): 45°`.
#[must_use]
pub fn fmt_tip([x, y]: [f64; 2]) -> String {
    let at = format!("({}, {})", fmt_dec(x, 2), fmt_dec(y, 2));
    if x.hypot(y) < 1e-9 {
        format!("at {at}, the origin: no direction")
    } else {
        format!("at {at}: {}°", fmt_dec(y.atan2(x).to_degrees(), 1))
    }
}

/// `(x, y, z)` to 2 decimals, as a description reads a direction: `(0.71, −0.71, 0)`.
#[must_use]
pub fn fmt_point(v: [f64; 3]) -> String {
    format!(
        "({}, {}, {})",
        fmt_dec(v[0], 2),
        fmt_dec(v[1], 2),
        fmt_dec(v[2], 2)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_numbers_for_reading() {
        assert_eq!(fmt(-60.0), "−60");
        assert_eq!(fmt(0.70712), "0.707");
        assert_eq!(fmt(-0.0001), "0");
        assert_eq!(fmt(f64::NAN), "NaN");
        assert_eq!(fmt(f64::NEG_INFINITY), "−∞");
        assert_eq!(fmt_fixed(-0.5, 3), "−0.500");
        assert_eq!(fmt_fixed(-0.0001, 3), "0.000");
        assert_eq!(fmt_fixed(2.0, 3), "2.000");
        assert_eq!(fmt_sci(1.1e-16), "1.1e−16");
        assert_eq!(fmt_sci(f64::NAN), "NaN");
        assert_eq!(
            fmt_quat(Quat::new(-60.0, 12.0, -3.0, 24.0)),
            "−60 + 12i − 3j + 24k"
        );
        // Rz(45°), written out by hand: its columns are the images of x₀, y₀, z₀.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let rz45 = rotmath::Mat3::from_cols(
            rotmath::Vec3::new(h, h, 0.0),
            rotmath::Vec3::new(-h, h, 0.0),
            rotmath::Vec3::new(0.0, 0.0, 1.0),
        );
        assert_eq!(
            fmt_basis(rz45),
            "x_r points to (0.71, 0.71, 0), y_r to (−0.71, 0.71, 0), z_r to (0, 0, 1)"
        );
    }
}
