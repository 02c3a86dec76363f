//! The essay's own slerp formula beside the correct one (erratum: the long arc, and NaN for equal ends).

use super::*;

impl Slerp {
    pub(super) fn essay_formula(&mut self, ui: &mut Ui, narrow: bool) {
        let s = self.clone();
        let (a, b) = (quat(s.from), quat(s.to));
        w::section(ui, "The essay's formula, as written");
        w::math(
            ui,
            "q = sin((1 − t)θ)/sin θ · q_a + sin(tθ)/sin θ · q_b,   cos θ = q_a·q_b",
        );
        let dot = a.dot(b);
        let theta = dot.clamp(-1.0, 1.0).acos();
        let essay = rotmath::essay::slerp(a, b, s.t);
        let shortest = a.angle_to(b).to_degrees();
        let rows = vec![
            (
                "q_a·q_b".to_owned(),
                format!(
                    "{} ({})",
                    w::fmt_dec(dot, 6),
                    if dot < 0.0 {
                        "negative"
                    } else {
                        "not negative"
                    }
                ),
            ),
            (
                "θ = acos(q_a·q_b)".to_owned(),
                format!("{}°", fmt(theta.to_degrees())),
            ),
            ("sin θ".to_owned(), w::fmt_sci(theta.sin())),
            ("essay's q at this t".to_owned(), fmt_quat(essay)),
        ];
        w::kv_rows(ui, narrow, &rows);
        if !essay.is_finite() {
            w::inline_error(
                ui,
                "NaN: the two quaternions are equal (to rounding), so θ = 0 and sin θ = 0, and the formula divides 0 by 0. \
                 (Rounding can make q_a·q_b a hair above 1, where acos has no value at all; the table clamps it to 1, \
                 θ = 0.) rotmath's slerp notices this and falls back to a normalized lerp.",
            );
            crate::widgets::erratum(
                ui,
                "q = sin((1−t)θ)/sin θ · q_a + sin(tθ)/sin θ · q_b, with no condition on θ",
                "When q_a and q_b are equal or nearly equal, sin θ → 0: the formula gives 0/0 = NaN (or loses all \
                 precision). Implementations switch to (normalized) lerp when θ is tiny.",
            );
        } else if dot < 0.0 {
            ui.label(format!(
                "q_a·q_b < 0: the quaternions are more than 90° apart in 4D, so the essay's formula turns the aircraft \
                 by 2θ = {}°, the long way, although the same two orientations are only {}° apart.",
                fmt(2.0 * theta.to_degrees()),
                fmt(shortest)
            ));
            crate::widgets::erratum(
                ui,
                "slerp is \"a smooth interpolation of rotation following the shortest arc\", computed by the formula above",
                "The formula follows the shortest arc only when q_a·q_b ≥ 0. Since q and −q are the same rotation, \
                 one must first replace q_b by −q_b when q_a·q_b < 0; otherwise it turns by more than 180°. \
                 (Choose 'the long arc' above to see that path with rotmath's slerp.)",
            );
        } else {
            ui.label(format!(
                "Here q_a·q_b ≥ 0, so the essay's formula agrees with slerp on the shortest arc (2θ = {}° in all: \
                 a rotation angle is twice the quaternion angle). \
                 Try the preset 'Across ±180° yaw' or 'Equal ends'.",
                fmt(shortest)
            ));
        }
    }
}
