//! Charts drawn with egui's painter: a line chart with labelled axes and ticks (linear or log y),
//! and horizontal bars. Each has an accessible name, and a description that says its data in
//! words (a screen reader cannot see the lines).

use egui::{Align2, Color32, FontId, Pos2, Rect, Response, Sense, Stroke, Ui, Vec2};

use super::color::visible_on;
use super::format::{fmt, fmt_dec, fmt_sci};

/// One line of a [`line_chart`].
pub struct Series<'a> {
    pub name: &'a str,
    pub color: Color32,
    pub points: &'a [[f64; 2]],
    pub width: f32,
}

/// Axes and labels of a [`line_chart`].
pub struct ChartAxes<'a> {
    pub x_label: &'a str,
    pub y_label: &'a str,
    /// Logarithmic y axis (values ≤ 0 are drawn at the bottom).
    pub log_y: bool,
    pub x_range: [f64; 2],
    /// `None`: from the data (and 0 on linear axes).
    pub y_range: Option<[f64; 2]>,
    /// A vertical marker (e.g. the current t).
    pub marker_x: Option<f64>,
}

fn nice_step(span: f64, target_ticks: f64) -> f64 {
    let raw = (span / target_ticks).max(1e-300);
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let nice = if norm < 1.5 {
        1.0
    } else if norm < 3.0 {
        2.0
    } else if norm < 7.0 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

fn tick_label(v: f64, step: f64) -> String {
    if v.abs() >= 1e5 || (v != 0.0 && v.abs() < 1e-3) {
        return format!("{v:.0e}").replace('-', "−");
    }
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10()).ceil() as usize
    };
    fmt_dec(v, decimals)
}

/// A line chart drawn with the painter: labelled axes with ticks, a legend, optional log y.
/// `description` is its accessible name.
pub fn line_chart(
    ui: &mut Ui,
    description: &str,
    size: Vec2,
    series: &[Series<'_>],
    axes: &ChartAxes<'_>,
) -> Response {
    let (rect, response) = ui.allocate_exact_size(size, Sense::hover());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Figure, true, description));
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_description(describe_lines(series, axes));
    });
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    let text_color = visuals.text_color();
    let weak = visuals.weak_text_color();
    let grid = visuals.widgets.noninteractive.bg_stroke.color;
    let font = FontId::proportional(12.0);
    painter.rect_filled(rect, 4.0, visuals.extreme_bg_color);
    // Each line keeps 3:1 on the chart's fill (WCAG 1.4.11): orange on white is 2.7:1 as given.
    let line_color = |s: &Series<'_>| visible_on(s.color, visuals.extreme_bg_color);

    // Legend layout first: it wraps onto more rows when the chart is narrow.
    let mut legend: Vec<(Pos2, usize)> = Vec::new();
    let (mut lx, mut ly) = (rect.left() + 8.0, rect.top() + 13.0);
    for (i, s) in series.iter().enumerate() {
        let w = painter
            .layout_no_wrap(s.name.to_owned(), font.clone(), text_color)
            .size()
            .x
            + 34.0;
        if lx + w > rect.right() - 4.0 && lx > rect.left() + 8.0 {
            lx = rect.left() + 8.0;
            ly += 18.0;
        }
        legend.push((Pos2::new(lx, ly), i));
        lx += w;
    }
    let legend_h = ly - rect.top() + 5.0;
    let plot = Rect::from_min_max(
        Pos2::new(rect.left() + 58.0, rect.top() + 26.0 + legend_h),
        Pos2::new(rect.right() - 24.0, rect.bottom() - 38.0),
    );
    if plot.width() < 20.0 || plot.height() < 20.0 {
        return response;
    }
    let ty = |v: f64| if axes.log_y { v.max(1e-300).log10() } else { v };
    let (mut y0, mut y1) = match axes.y_range {
        Some([a, b]) => (ty(a), ty(b)),
        None => {
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            for s in series {
                for p in s.points {
                    if p[1].is_finite() && (!axes.log_y || p[1] > 0.0) {
                        lo = lo.min(ty(p[1]));
                        hi = hi.max(ty(p[1]));
                    }
                }
            }
            if !lo.is_finite() {
                (0.0, 1.0)
            } else if axes.log_y {
                (lo.floor(), hi.ceil().max(lo.floor() + 1.0))
            } else {
                (
                    lo.min(0.0),
                    if hi > lo.min(0.0) {
                        hi * 1.08
                    } else {
                        lo.min(0.0) + 1.0
                    },
                )
            }
        }
    };
    if y1.is_nan() || y1 <= y0 {
        y1 = y0 + 1.0;
    }
    if !y0.is_finite() {
        y0 = 0.0;
    }
    let [x0, x1] = axes.x_range;
    let x1 = if x1 > x0 { x1 } else { x0 + 1.0 };
    let to_screen = |x: f64, y: f64| {
        let fx = ((x - x0) / (x1 - x0)) as f32;
        let fy = ((ty(y).clamp(y0 - 1.0, y1 + 1.0) - y0) / (y1 - y0)) as f32;
        Pos2::new(
            plot.left() + fx * plot.width(),
            plot.bottom() - fy * plot.height(),
        )
    };

    // Grid and ticks.
    let x_step = nice_step(x1 - x0, 5.0);
    let mut x = (x0 / x_step).ceil() * x_step;
    while x <= x1 + x_step * 1e-9 {
        let p = to_screen(x, 0.0);
        painter.line_segment(
            [Pos2::new(p.x, plot.top()), Pos2::new(p.x, plot.bottom())],
            Stroke::new(1.0, grid),
        );
        painter.text(
            Pos2::new(p.x, plot.bottom() + 3.0),
            Align2::CENTER_TOP,
            tick_label(x, x_step),
            font.clone(),
            weak,
        );
        x += x_step;
    }
    if axes.log_y {
        let step = ((y1 - y0) / 6.0).ceil().max(1.0);
        let mut e = y0.ceil();
        while e <= y1 + 1e-9 {
            let fy = ((e - y0) / (y1 - y0)) as f32;
            let py = plot.bottom() - fy * plot.height();
            painter.line_segment(
                [Pos2::new(plot.left(), py), Pos2::new(plot.right(), py)],
                Stroke::new(1.0, grid),
            );
            let label = format!("1e{}", e as i32).replace('-', "−");
            painter.text(
                Pos2::new(plot.left() - 4.0, py),
                Align2::RIGHT_CENTER,
                label,
                font.clone(),
                weak,
            );
            e += step;
        }
    } else {
        let y_step = nice_step(y1 - y0, 4.0);
        let mut y = (y0 / y_step).ceil() * y_step;
        while y <= y1 + y_step * 1e-9 {
            let fy = ((y - y0) / (y1 - y0)) as f32;
            let py = plot.bottom() - fy * plot.height();
            painter.line_segment(
                [Pos2::new(plot.left(), py), Pos2::new(plot.right(), py)],
                Stroke::new(1.0, grid),
            );
            painter.text(
                Pos2::new(plot.left() - 4.0, py),
                Align2::RIGHT_CENTER,
                tick_label(y, y_step),
                font.clone(),
                weak,
            );
            y += y_step;
        }
    }
    let axis_stroke = Stroke::new(1.2, text_color);
    painter.line_segment([plot.left_bottom(), plot.right_bottom()], axis_stroke);
    painter.line_segment([plot.left_bottom(), plot.left_top()], axis_stroke);
    painter.text(
        Pos2::new(plot.center().x, rect.bottom() - 3.0),
        Align2::CENTER_BOTTOM,
        axes.x_label,
        font.clone(),
        text_color,
    );
    painter.text(
        Pos2::new(rect.left() + 6.0, rect.top() + legend_h),
        Align2::LEFT_TOP,
        axes.y_label,
        font.clone(),
        text_color,
    );

    // Legend.
    for (pos, i) in legend {
        let s = &series[i];
        painter.line_segment(
            [pos, Pos2::new(pos.x + 16.0, pos.y)],
            Stroke::new(3.0, line_color(s)),
        );
        painter.text(
            Pos2::new(pos.x + 20.0, pos.y),
            Align2::LEFT_CENTER,
            s.name,
            font.clone(),
            text_color,
        );
    }

    // Lines.
    let clip = painter.with_clip_rect(plot.expand(2.0));
    for s in series {
        let mut run: Vec<Pos2> = Vec::new();
        for p in s.points {
            let ok = p[0].is_finite() && p[1].is_finite() && (!axes.log_y || p[1] > 0.0);
            if ok {
                run.push(to_screen(p[0], p[1]));
            } else if !run.is_empty() {
                clip.add(egui::Shape::line(
                    std::mem::take(&mut run),
                    Stroke::new(s.width, line_color(s)),
                ));
            }
        }
        if run.len() == 1 {
            clip.circle_filled(run[0], s.width, line_color(s));
        } else if !run.is_empty() {
            clip.add(egui::Shape::line(run, Stroke::new(s.width, line_color(s))));
        }
    }
    if let Some(mx) = axes.marker_x {
        let p = to_screen(mx, 0.0);
        clip.line_segment(
            [Pos2::new(p.x, plot.top()), Pos2::new(p.x, plot.bottom())],
            Stroke::new(1.0, weak),
        );
    }
    response
}

/// One bar of a [`bar_chart`].
pub struct Bar {
    pub name: String,
    pub value: f64,
    pub color: Color32,
    /// The text drawn after the bar (e.g. "1.23 ns").
    pub value_text: String,
}

/// Horizontal bars, longest = widest, names on the left, values on the right.
pub fn bar_chart(ui: &mut Ui, description: &str, width: f32, bars: &[Bar]) -> Response {
    let row_h = 22.0;
    let size = Vec2::new(width, row_h * bars.len().max(1) as f32 + 6.0);
    let (rect, response) = ui.allocate_exact_size(size, Sense::hover());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Figure, true, description));
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_description(describe_bars(bars));
    });
    let painter = ui.painter_at(rect);
    let text_color = ui.visuals().text_color();
    let font = FontId::proportional(13.0);
    let name_w = bars
        .iter()
        .map(|b| {
            painter
                .layout_no_wrap(b.name.clone(), font.clone(), text_color)
                .size()
                .x
        })
        .fold(0.0f32, f32::max)
        + 8.0;
    let value_w = 78.0;
    let max = bars
        .iter()
        .map(|b| b.value)
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let bar_space = (rect.width() - name_w - value_w).max(10.0);
    for (i, b) in bars.iter().enumerate() {
        let y = rect.top() + 3.0 + i as f32 * row_h;
        painter.text(
            Pos2::new(rect.left(), y + row_h * 0.5),
            Align2::LEFT_CENTER,
            &b.name,
            font.clone(),
            text_color,
        );
        let frac = if max > 0.0 && b.value.is_finite() {
            (b.value / max) as f32
        } else {
            0.0
        };
        let bar = Rect::from_min_size(
            Pos2::new(rect.left() + name_w, y + 3.0),
            Vec2::new((bar_space * frac).max(1.0), row_h - 6.0),
        );
        painter.rect_filled(bar, 2.0, b.color);
        painter.text(
            Pos2::new(bar.right() + 6.0, y + row_h * 0.5),
            Align2::LEFT_CENTER,
            &b.value_text,
            font.clone(),
            text_color,
        );
    }
    response
}

/// A line chart's data in words: for each series, where it starts and ends and its lowest and
/// highest points, in the axes' names. `"step against |q| − 1: f32 from 0 at 0 to 1.2e−7 at
/// 1000, lowest 0 at 0, highest 1.2e−7 at 1000"`.
fn describe_lines(series: &[Series<'_>], axes: &ChartAxes<'_>) -> String {
    let point = |p: &[f64; 2]| format!("{} at {}", fmt_sci(p[1]), fmt(p[0]));
    let lines: Vec<String> = series
        .iter()
        .filter_map(|s| {
            let finite = || {
                s.points
                    .iter()
                    .filter(|p| p[0].is_finite() && p[1].is_finite())
            };
            let first = finite().next()?;
            let last = finite().next_back()?;
            let lowest = finite().min_by(|a, b| a[1].total_cmp(&b[1]))?;
            let highest = finite().max_by(|a, b| a[1].total_cmp(&b[1]))?;
            Some(format!(
                "{}: from {} to {}, lowest {}, highest {}",
                s.name,
                point(first),
                point(last),
                point(lowest),
                point(highest)
            ))
        })
        .collect();
    if lines.is_empty() {
        return "no data yet".to_owned();
    }
    format!(
        "{} against {}. {}",
        axes.y_label,
        axes.x_label,
        lines.join("; ")
    )
}

/// A bar chart's data in words, bar by bar as drawn: `"matrix: 1.23 ns; quaternion: 2.5 ns"`.
fn describe_bars(bars: &[Bar]) -> String {
    let bars: Vec<String> = bars
        .iter()
        .map(|b| format!("{}: {}", b.name, b.value_text))
        .collect();
    if bars.is_empty() {
        return "no data yet".to_owned();
    }
    bars.join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_chart_says_each_series_ends_and_extremes() {
        let points = [[0.0, 0.0], [10.0, 3.0], [20.0, -1.0], [30.0, 2.0]];
        let nan = [[0.0, f64::NAN], [5.0, 1.5]];
        let series = [
            Series {
                name: "a",
                color: Color32::RED,
                points: &points,
                width: 2.0,
            },
            Series {
                name: "b",
                color: Color32::BLUE,
                points: &nan,
                width: 2.0,
            },
            Series {
                name: "empty",
                color: Color32::BLUE,
                points: &[],
                width: 2.0,
            },
        ];
        let axes = ChartAxes {
            x_label: "step",
            y_label: "error",
            log_y: false,
            x_range: [0.0, 30.0],
            y_range: None,
            marker_x: None,
        };
        assert_eq!(
            describe_lines(&series, &axes),
            "error against step. a: from 0 at 0 to 2 at 30, lowest −1 at 20, highest 3 at 10; \
             b: from 1.5 at 5 to 1.5 at 5, lowest 1.5 at 5, highest 1.5 at 5"
        );
        assert_eq!(describe_lines(&series[2..], &axes), "no data yet");
    }

    #[test]
    fn a_bar_chart_says_each_bar() {
        let bar = |name: &str, text: &str| Bar {
            name: name.to_owned(),
            value: 1.0,
            color: Color32::RED,
            value_text: text.to_owned(),
        };
        assert_eq!(
            describe_bars(&[bar("matrix", "1.2 ns"), bar("quaternion", "2.5 ns")]),
            "matrix: 1.2 ns; quaternion: 2.5 ns"
        );
        assert_eq!(describe_bars(&[]), "no data yet");
    }
}
