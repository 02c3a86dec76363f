//! Hamilton's quaternions (essay §3.1–3.3): the rule i² = j² = k² = ijk = −1 and what
//! follows from it step by step, the multiplication table (computed, read row × column), and
//! a calculator that expands q₁q₂ into its 16 terms.

use crate::lesson::{Example, Lesson, LessonContext, LessonInfo};
use crate::practice::{Kind, Practice};
use crate::widgets::{self as w, fmt, fmt_quat};
use egui::text::{LayoutJob, TextFormat};
use egui::{Color32, FontId, RichText, Sense, Ui, WidgetText};
use rotmath::Quat;
use serde::{Deserialize, Serialize};

mod derivation;
pub mod exercises;
mod units;
use derivation::DERIVATION;
use units::{q, unit, unit_product, unit_table, unit_text, UNITS, UNIT_NAMES, UNIT_SIZE};

/// The lesson's state (serialized for links and the errata page).
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct Quaternions {
    /// How many derivation lines are shown, minus one.
    pub step: usize,
    /// The calculator's first factor `[w, x, y, z]`.
    pub q1: [f64; 4],
    /// The calculator's second factor.
    pub q2: [f64; 4],
    /// Show the essay's Table 1 beside the computed one.
    pub show_essay_table: bool,
    pub practice: crate::practice::Practice,
    #[serde(skip)]
    field_error: [Option<String>; 2],
    #[serde(skip)]
    last_good: [Option<LastGood>; 2],
    #[serde(skip)]
    hovered: Option<(usize, usize)>,
}

impl Default for Quaternions {
    fn default() -> Self {
        Self {
            step: 0,
            q1: [1.0, 2.0, 3.0, 4.0],
            q2: [5.0, 6.0, 7.0, 8.0],
            show_essay_table: false,
            practice: Practice::default(),
            field_error: [None, None],
            last_good: [None, None],
            hovered: None,
        }
    }
}

impl Quaternions {
    /// Every step of the derivation shown and the essay's table beside the computed one: the
    /// state the errata page opens to show that Table 1 is transposed.
    #[must_use]
    pub fn essay_table() -> Self {
        Self {
            step: DERIVATION.len() - 1,
            show_essay_table: true,
            ..Self::default()
        }
    }
}

/// Results kept from the last quaternion that could be normalized and inverted.
#[derive(Clone, Copy, Debug)]
struct LastGood {
    q: Quat<f64>,
    unit: Quat<f64>,
    inverse: Quat<f64>,
}

impl Quaternions {
    fn derivation(&mut self, ui: &mut Ui) {
        w::section(
            ui,
            "From i² = j² = k² = ijk = −1 to the products of i, j and k",
        );
        ui.label("Hamilton gave no values for i, j and k, only this rule. Everything else follows from it, one step at a time:");
        ui.horizontal_wrapped(|ui| {
            let last = DERIVATION.len() - 1;
            if ui
                .add_enabled(self.step > 0, egui::Button::new("Previous step"))
                .clicked()
            {
                self.step -= 1;
            }
            if ui
                .add_enabled(self.step < last, egui::Button::new("Next step"))
                .clicked()
            {
                self.step += 1;
            }
            if ui
                .add_enabled(self.step < last, egui::Button::new("Show all steps"))
                .clicked()
            {
                self.step = last;
            }
            ui.label(
                RichText::new(format!("step {} of {}", self.step + 1, DERIVATION.len())).weak(),
            );
        });
        let hidden = DERIVATION.len() - 1 - self.step;
        if hidden > 0 {
            w::note(
                ui,
                &format!("{hidden} more lines: press Next step to derive ij = k, jk = i, ki = j and their reverses."),
            );
        }
        for (n, line) in DERIVATION.iter().enumerate().take(self.step + 1) {
            let current = n == self.step;
            let frame = egui::Frame::new()
                .inner_margin(egui::Margin::symmetric(6, 3))
                .corner_radius(4.0)
                .fill(if current {
                    ui.visuals().faint_bg_color
                } else {
                    egui::Color32::TRANSPARENT
                });
            frame.show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    let mut eq = RichText::new(line.eq).monospace().size(16.0);
                    if current {
                        eq = eq.strong();
                    }
                    ui.label(eq);
                    ui.label(RichText::new(format!("({})", line.rule)).weak());
                });
                if let Some((a, b)) = line.check {
                    let p = unit(a).mul_quat(unit(b));
                    ui.label(
                        RichText::new(format!(
                            "checked with rotmath's Hamilton product: {}·{} = {}",
                            UNITS[a],
                            UNITS[b],
                            unit_text(p)
                        ))
                        .size(12.5)
                        .color(w::readable(ui, w::palette::TEAL)),
                    );
                }
            });
        }
    }

    fn table(&mut self, ui: &mut Ui) {
        w::section(ui, "The multiplication table");
        ui.label("Read row × column: the row's unit is on the left. Row i, column j is i·j = k. Hover a cell to see the product both ways round.");
        let table = rotmath::basis_product_table();
        let cell_text = |(s, c): (i8, char)| {
            let name = if c == '1' {
                "1".to_owned()
            } else {
                c.to_string()
            };
            if s < 0 {
                format!("−{name}")
            } else {
                name
            }
        };
        let mut hovered = None;
        let show_essay = self.show_essay_table;
        ui.horizontal_wrapped(|ui| {
            ui.vertical(|ui| {
                ui.label(RichText::new("Computed with rotmath").weak());
                unit_table(ui, "row × col", |ui, r, c| {
                    let text = cell_text(table[r][c]);
                    let reverse = cell_text(table[c][r]);
                    let tip = format!(
                        "{}·{} = {text}, {}·{} = {reverse}",
                        UNIT_NAMES[r], UNIT_NAMES[c], UNIT_NAMES[c], UNIT_NAMES[r]
                    );
                    let label = egui::Label::new(RichText::new(&text).monospace().size(UNIT_SIZE))
                        .sense(Sense::hover());
                    if ui.add(label).on_hover_text(&tip).hovered() {
                        hovered = Some((r, c));
                    }
                });
            });
            if show_essay {
                ui.add_space(24.0);
                ui.vertical(|ui| {
                    ui.label(RichText::new("The essay's Table 1, as printed").weak());
                    let essay = [["−1", "−k", "j"], ["k", "−1", "−i"], ["−j", "i", "−1"]];
                    unit_table(ui, "×", |ui, r, c| {
                        let mut t = RichText::new(essay[r][c]).monospace().size(UNIT_SIZE);
                        if essay[r][c] != cell_text(table[r][c]) {
                            t = t.color(ui.visuals().warn_fg_color);
                        }
                        ui.label(t);
                    });
                });
            }
        });
        if hovered.is_some() {
            self.hovered = hovered;
        }
        let (r, c) = self.hovered.unwrap_or((0, 1));
        let names = UNIT_NAMES;
        ui.label(format!(
            "{}·{} = {}, {}·{} = {}",
            names[r],
            names[c],
            cell_text(table[r][c]),
            names[c],
            names[r],
            cell_text(table[c][r])
        ));
        ui.checkbox(
            &mut self.show_essay_table,
            "Show the essay's Table 1 beside it",
        );
        crate::widgets::erratum(
            ui,
            "Table 1 lists i × j = −k, j × k = −i and k × i = −j (row i, column j holds −k).",
            "Read row × column, as tables are read, i·j = k (the essay's own derivation says so). \
             The essay's table is the transpose: it lists column × row. Only the diagonal (−1) agrees.",
        );
    }

    fn quat_input(&mut self, ui: &mut Ui, idx: usize) {
        let name = ["q₁", "q₂"][idx];
        let values = if idx == 0 { &mut self.q1 } else { &mut self.q2 };
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(format!("{name} =")).strong());
            w::quat_fields(ui, name, values).update_message(&mut self.field_error[idx]);
        });
        w::field_message(ui, &self.field_error[idx]);
    }

    fn calculator(&mut self, ui: &mut Ui, narrow: bool) {
        w::section(ui, "A calculator: q₁q₂ term by term (§3.3.1)");
        ui.label("Type or drag the components (w, x, y, z are the essay's a, b, c, d).");
        self.quat_input(ui, 0);
        self.quat_input(ui, 1);
        if ui
            .button("Swap factors")
            .on_hover_text("Exchange q₁ and q₂")
            .clicked()
        {
            std::mem::swap(&mut self.q1, &mut self.q2);
            self.field_error.swap(0, 1);
            self.last_good.swap(0, 1);
        }
        let (q1, q2) = (q(self.q1), q(self.q2));
        let coef1 = ["a₁", "b₁", "c₁", "d₁"];
        let coef2 = ["a₂", "b₂", "c₂", "d₂"];
        let a1 = q1.to_array();
        let a2 = q2.to_array();

        ui.add_space(4.0);
        ui.label("The distributive law gives 16 terms; each product of units is replaced using the table above:");
        // cells[r][c] = (sign, unit index, value)
        let mut parts: [Vec<(f64, usize, usize)>; 4] = Default::default();
        for r in 0..4 {
            for c in 0..4 {
                let (s, u) = unit_product(r, c);
                parts[u].push((s, r, c));
            }
        }
        let unit_suffix = |u: usize| if u == 0 { "" } else { UNITS[u] };
        let term = |r: usize, c: usize| {
            let (s, u) = unit_product(r, c);
            let units = match (r, c) {
                (0, 0) => String::new(),
                (0, c) => UNITS[c].to_owned(),
                (r, 0) => UNITS[r].to_owned(),
                (r, c) if r == c => format!("{}²", UNITS[r]),
                (r, c) => format!("{}{}", UNITS[r], UNITS[c]),
            };
            let rule = if r == 0 || c == 0 {
                String::new()
            } else {
                format!("{units} = {}", unit_text(unit(u).scale(s)))
            };
            let v = s * a1[r] * a2[c];
            let value = format!("{}{}", fmt(v), unit_suffix(u));
            (format!("{}{} {units}", coef1[r], coef2[c]), rule, value)
        };
        // One product of the table, in one text of two or three lines: its symbols, the rule
        // that simplifies it, and its value.
        let mono_size = egui::TextStyle::Monospace.resolve(ui.style()).size;
        let rule_color = w::readable(ui, w::palette::TEAL);
        let term_cell = |r: usize, c: usize, size: f32, value_size: Option<f32>| -> WidgetText {
            let (sym, rule, value) = term(r, c);
            let mono = |size: f32, color| TextFormat::simple(FontId::monospace(size), color);
            let mut job = LayoutJob::default();
            job.append(&sym, 0.0, mono(size, Color32::PLACEHOLDER));
            if !rule.is_empty() {
                job.append(&format!("\n{rule}"), 0.0, mono(size, rule_color));
            }
            let value_size = value_size.unwrap_or(mono_size);
            job.append(
                &format!("\n{value}"),
                0.0,
                mono(value_size, Color32::PLACEHOLDER),
            );
            job.into()
        };
        let factor = |coef: &[&str; 4], a: &[f64; 4], i: usize| {
            format!(
                "{}{} = {}{}",
                coef[i],
                unit_suffix(i),
                fmt(a[i]),
                unit_suffix(i)
            )
        };
        let rows: Vec<Vec<WidgetText>> = if narrow {
            // On a phone the row labels (q₁'s terms) get rows of their own above the products,
            // so the table is four columns wide instead of five.
            let strong = |t: String| RichText::new(t).strong().monospace().size(12.5).into();
            let mut rows = vec![(0..4).map(|c| strong(factor(&coef2, &a2, c))).collect()];
            for r in 0..4 {
                rows.push(vec![strong(format!("× {}", factor(&coef1, &a1, r)))]);
                rows.push((0..4).map(|c| term_cell(r, c, 12.0, Some(13.0))).collect());
            }
            rows
        } else {
            let strong = |t: String| RichText::new(t).strong().monospace().into();
            let mut header = vec![WidgetText::from("")];
            header.extend((0..4).map(|c| strong(factor(&coef2, &a2, c))));
            let mut rows = vec![header];
            for r in 0..4 {
                let mut row = vec![strong(factor(&coef1, &a1, r))];
                row.extend((0..4).map(|c| term_cell(r, c, 12.5, None)));
                rows.push(row);
            }
            rows
        };
        let spacing = if narrow { [12.0, 4.0] } else { [14.0, 6.0] };
        ui.add(w::TextTable::new(rows).striped(true).spacing(spacing));

        ui.add_space(4.0);
        ui.label("Collecting the real part and the parts along i, j and k:");
        let collected = parts.iter().enumerate().map(|(u, terms)| {
            let name = ["real", "i", "j", "k"][u];
            let mut sym = String::new();
            let mut num = String::new();
            let mut total = 0.0;
            for (n, &(s, r, c)) in terms.iter().enumerate() {
                let sign = if s < 0.0 {
                    " − "
                } else if n == 0 {
                    ""
                } else {
                    " + "
                };
                let sign = if n == 0 && s < 0.0 { "−" } else { sign };
                sym.push_str(&format!("{sign}{}{}", coef1[r], coef2[c]));
                let v = a1[r] * a2[c];
                let vs = fmt(v);
                let vs = if v < 0.0 && n > 0 {
                    format!("({vs})")
                } else {
                    vs
                };
                num.push_str(&format!("{sign}{vs}"));
                total += s * v;
            }
            let mut row = vec![RichText::new(name).strong().into()];
            if !narrow {
                row.push(RichText::new(sym).monospace().into());
                row.push("=".into());
            }
            row.push(
                RichText::new(format!("{num} = {}", fmt(total)))
                    .monospace()
                    .into(),
            );
            row
        });
        ui.add(w::TextTable::new(collected.collect()).spacing([10.0, 4.0]));

        let p12 = q1.mul_quat(q2);
        let p21 = q2.mul_quat(q1);
        let differ = p12 != p21;
        ui.add_space(6.0);
        let show_products = |ui: &mut Ui| {
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.label(
                    RichText::new(format!("q₁q₂ = {}", fmt_quat(p12)))
                        .monospace()
                        .strong(),
                );
            });
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.label(
                    RichText::new(format!("q₂q₁ = {}", fmt_quat(p21)))
                        .monospace()
                        .strong(),
                );
            });
            if differ {
                crate::widgets::badge(ui, "they differ", ui.visuals().warn_fg_color);
            } else {
                crate::widgets::badge(ui, "equal", w::palette::TEAL);
            }
        };
        if narrow {
            show_products(ui);
        } else {
            ui.horizontal(show_products);
        }
        let d = p12 - p21;
        let cross = q1.vector().cross(q2.vector()).scale(2.0);
        ui.label(format!(
            "q₁q₂ − q₂q₁ = {} = 2(v₁ × v₂), twice the cross product of the vector parts: the products agree only when those are parallel.",
            fmt_quat(d)
        ));
        // Equal up to rounding, which grows with the products, not with their difference:
        // q₁ = 1e8 + 0.1i + 0.2j + 0.3k, q₂ = 1e8 + 0.3i + 0.2j + 0.1k broke a bound of
        // 1e-9·(1 + |2 v₁ × v₂|) (found by tests/app/random_input).
        debug_assert!((d.vector() - cross).length() <= 1e-9 * (1.0 + q1.norm() * q2.norm()));
    }

    fn properties(&mut self, ui: &mut Ui, narrow: bool) {
        w::section(ui, "Conjugate, norm, normalization, inverse (§3.3.2–3.3.5)");
        let mut show = |ui: &mut Ui, idx: usize| {
            let name = ["q₁", "q₂"][idx];
            let qq = q(if idx == 0 { self.q1 } else { self.q2 });
            let row = |ui: &mut Ui, key: String, value: String, weak: bool| {
                ui.horizontal_wrapped(|ui| {
                    w::math_sized(ui, &key, 14.0, Some(ui.visuals().weak_text_color()));
                    let color = if weak {
                        ui.visuals().weak_text_color()
                    } else {
                        ui.visuals().text_color()
                    };
                    w::math_sized(ui, &value, 14.0, Some(color));
                });
            };
            ui.label(RichText::new(format!("{name} = {}", fmt_quat(qq))).strong());
            row(ui, format!("{name}* ="), fmt_quat(qq.conjugate()), false);
            row(
                ui,
                format!("{name}{name}* ="),
                fmt_quat(qq.mul_quat(qq.conjugate())),
                false,
            );
            row(
                ui,
                format!("|{name}| = √({name}{name}*) ="),
                format!("√{} = {}", fmt(qq.norm_squared()), fmt_dec4(qq.norm())),
                false,
            );
            match (qq.normalize(), qq.inverse()) {
                (Ok(unit), Ok(inverse)) => {
                    self.last_good[idx] = Some(LastGood {
                        q: qq,
                        unit,
                        inverse,
                    });
                }
                (Err(_), _) | (_, Err(_)) => {
                    w::inline_error(
                        ui,
                        &format!(
                            "{name} is the zero quaternion: it cannot be normalized (|{name}| = 0), \
                             and the zero quaternion has no inverse."
                        ),
                    );
                }
            }
            if let Some(g) = self.last_good[idx] {
                let stale = g.q != qq;
                if stale {
                    ui.label(
                        RichText::new(format!(
                            "Kept from the last nonzero {name} = {}:",
                            fmt_quat(g.q)
                        ))
                        .weak(),
                    );
                }
                row(ui, format!("{name}/|{name}| ="), fmt_quat(g.unit), stale);
                row(
                    ui,
                    format!("{name}⁻¹ = {name}*/|{name}|² ="),
                    fmt_quat(g.inverse),
                    stale,
                );
                row(
                    ui,
                    format!("{name}{name}⁻¹ ="),
                    fmt_quat(g.q.mul_quat(g.inverse)),
                    stale,
                );
            }
        };
        if narrow {
            show(ui, 0);
            ui.add_space(6.0);
            show(ui, 1);
        } else {
            ui.columns(2, |c| {
                show(&mut c[0], 0);
                show(&mut c[1], 1);
            });
        }
    }
}

fn fmt_dec4(v: f64) -> String {
    w::fmt_dec(v, 4)
}

/// What the image and link tests show besides the start (see [`Example`]).
const EXAMPLES: &[Example] = &[Example::new(
    "quaternions-all-steps",
    r#"{"step": 16, "show_essay_table": true}"#,
)];

impl Lesson for Quaternions {
    fn validate(&self) -> Result<(), String> {
        if self.q1.iter().chain(&self.q2).any(|v| !v.is_finite()) {
            return Err("the quaternions must have finite components".into());
        }
        if self.step >= DERIVATION.len() {
            return Err(format!("step must be below {}", DERIVATION.len()));
        }
        Ok(())
    }
    fn info(&self) -> LessonInfo {
        LessonInfo::new("quaternions", "Hamilton's quaternions", "§3.1–3.3").examples(EXAMPLES)
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut LessonContext) {
        ui.label(
            "A quaternion q = a + bi + cj + dk has a real part a and three imaginary parts. \
             In code it is written w + xi + yj + zk and typed as W, X, Y, Z.",
        );
        if cx.narrow {
            self.derivation(ui);
            self.table(ui);
        } else {
            ui.columns(2, |c| {
                self.derivation(&mut c[0]);
                self.table(&mut c[1]);
            });
        }
        let (narrow, first_frame) = (cx.narrow, cx.first_frame);
        w::below_the_fold(ui, first_frame, "calculator", |ui| {
            self.calculator(ui, narrow);
        });
        w::below_the_fold(ui, first_frame, "properties", |ui| {
            self.properties(ui, narrow);
        });
    }

    fn practice(&mut self) -> Option<(&mut Practice, &'static [Kind])> {
        Some((&mut self.practice, exercises::KINDS))
    }
}
