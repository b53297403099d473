//! Line charts with a confidence band per series (a metric against a numeric parameter), and
//! several of them stacked as facets of one document.

use super::axis::{
    nice_step, text_width, tick_label, ticks, value_axis, Rect, COLUMN_PT, MIN_FONT_PT,
};
use super::svg::{escape, wrap};
use std::fmt::Write as _;

/// One point of a line: `y` at `x`, with its band (`None` = no value: the line has a gap).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinePoint {
    /// Position on the x axis.
    pub x: f64,
    /// The value, if defined.
    pub y: Option<f64>,
    /// The band's `(low, high)` at this point (a confidence interval), if defined.
    pub band: Option<(f64, f64)>,
}

/// One line of a [`LineChart`].
#[derive(Debug, Clone, PartialEq)]
pub struct LineSeries {
    /// Name in the legend.
    pub name: String,
    /// The points, in increasing `x`.
    pub points: Vec<LinePoint>,
}

/// A line chart: one line with markers and a shaded band per series, at a journal column's
/// width (3.5 in) with every font at least 9 pt, the legend between the title and the plot.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title above the chart (wrapped to the width).
    pub title: String,
    /// Label of the x axis.
    pub x_label: String,
    /// Label of the y axis.
    pub y_label: String,
    /// The y axis' range, or `None` for 0 to 10–25 % above the highest value or band.
    pub y_range: Option<(f64, f64)>,
    /// The lines, in legend order.
    pub series: Vec<LineSeries>,
}

/// Picture units per point at the print width.
const U: f64 = 2.0;

/// Line colours (the dark tab10 hues), cycled beyond eight series.
const LINE_COLOURS: [&str; 8] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
];

fn series_colour(i: usize) -> &'static str {
    LINE_COLOURS[i % LINE_COLOURS.len()]
}

/// Where a [`LineChart`]'s parts go, in picture units (y down).
#[derive(Debug, Clone, PartialEq)]
pub struct LineLayout {
    /// Picture size.
    pub width: f64,
    /// Picture size.
    pub height: f64,
    /// The plot area.
    pub plot: Rect,
    /// The legend's box (above the plot).
    pub legend: Rect,
    /// The x axis' range and tick step.
    pub x: (f64, f64, f64),
    /// The y axis' range and tick step.
    pub y: (f64, f64, f64),
    /// Font size in picture units (the title's is 0.5 pt larger).
    pub font: f64,
}

impl LineChart {
    fn finite(&self) -> impl Iterator<Item = &LinePoint> {
        self.series
            .iter()
            .flat_map(|s| &s.points)
            .filter(|p| p.x.is_finite())
    }

    /// Computes the layout.
    pub fn layout(&self) -> LineLayout {
        let width = COLUMN_PT * U;
        let size = MIN_FONT_PT * U;
        let title_size = size + 0.5 * U;
        let (line, pad) = (1.25 * size, 4.0 * U);
        let xs = self.finite().map(|p| p.x);
        let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
        let (x0, x1) = if x0.is_finite() && x1 > x0 {
            (x0, x1)
        } else if x0.is_finite() {
            (x0 - 1.0, x0 + 1.0)
        } else {
            (0.0, 1.0)
        };
        let x_step = nice_step(x1 - x0, 5);
        let y = match self.y_range {
            Some((lo, hi)) if lo.is_finite() && hi > lo => (lo, hi, nice_step(hi - lo, 4)),
            _ => {
                let max = self
                    .finite()
                    .flat_map(|p| [p.y, p.band.map(|b| b.1)])
                    .flatten()
                    .filter(|v| v.is_finite())
                    .fold(0.0, f64::max);
                let (top, step) = value_axis(max);
                (0.0, top, step)
            }
        };
        let chars = ((width - 2.0 * pad) / (0.62 * title_size)).floor().max(8.0) as usize;
        let title_h = wrap(&self.title, chars).len() as f64 * 1.2 * title_size;
        // Legend: equal columns across the picture, in rows, above the plot.
        let col_w = self.legend_col_w(size);
        let cols = (((width - 2.0 * pad) / col_w).floor() as usize).max(1);
        let rows = self.series.len().div_ceil(cols);
        let legend = Rect {
            x: pad,
            y: pad + title_h + 0.4 * line,
            w: width - 2.0 * pad,
            h: rows as f64 * line,
        };
        let tick_w = ticks(y.0, y.1, y.2)
            .iter()
            .map(|&v| text_width(&tick_label(v, y.2), size))
            .fold(0.0, f64::max);
        let left = pad + line + tick_w + 5.0 * U;
        let plot = Rect {
            x: left,
            y: legend.bottom() + line,
            // Room for half the last x tick label beyond the plot's right edge.
            w: width - left - 4.0 * U - 0.5 * text_width(&tick_label(x1, x_step), size),
            h: 0.55 * COLUMN_PT * U,
        };
        LineLayout {
            width,
            height: plot.bottom() + 4.0 * U + 2.0 * line + pad,
            plot,
            legend,
            x: (x0, x1, x_step),
            y,
            font: size,
        }
    }

    /// The chart's elements at vertical offset `dy`, for [`LineChart::to_svg`] and
    /// [`stacked_svg`].
    fn body(&self, l: &LineLayout, dy: f64, s: &mut String) {
        let size = l.font;
        let title_size = size + 0.5 * U;
        let p = Rect {
            y: l.plot.y + dy,
            ..l.plot
        };
        let line = 1.25 * size;
        let (x0, x1, xs) = l.x;
        let (y0, y1, ys) = l.y;
        let px = |x: f64| p.x + (x - x0) / (x1 - x0) * p.w;
        let py = |y: f64| p.bottom() - ((y - y0) / (y1 - y0)).clamp(0.0, 1.0) * p.h;
        let chars = ((l.width - 8.0 * U) / (0.62 * title_size)).floor().max(8.0) as usize;
        for (i, t) in wrap(&self.title, chars).iter().enumerate() {
            let _ = write!(
                s,
                r#"<text x="{:.1}" y="{:.1}" font-size="{title_size:.1}" font-weight="bold">{}</text>"#,
                4.0 * U,
                dy + 4.0 * U + 1.2 * title_size * (i as f64 + 0.8),
                escape(t)
            );
        }
        for v in ticks(y0, y1, ys) {
            let y = py(v);
            let _ = write!(
                s,
                r##"<line x1="{:.1}" x2="{:.1}" y1="{y:.1}" y2="{y:.1}" stroke="#e0e0e0" stroke-width="1"/><text x="{:.1}" y="{:.1}" font-size="{size:.1}" text-anchor="end">{}</text>"##,
                p.x,
                p.right(),
                p.x - 4.5 * U,
                y + 0.35 * size,
                escape(&tick_label(v, ys))
            );
        }
        for v in ticks(x0, x1, xs) {
            let x = px(v);
            let _ = write!(
                s,
                r##"<line x1="{x:.1}" x2="{x:.1}" y1="{:.1}" y2="{:.1}" stroke="#222" stroke-width="1"/><text x="{x:.1}" y="{:.1}" font-size="{size:.1}" text-anchor="middle">{}</text>"##,
                p.bottom(),
                p.bottom() + 3.0 * U,
                p.bottom() + 3.0 * U + line * 0.8,
                escape(&tick_label(v, xs))
            );
        }
        let _ = write!(
            s,
            r##"<path d="M{:.1} {:.1}V{:.1}H{:.1}" stroke="#222" stroke-width="1.2" fill="none"/><text x="{:.1}" y="{:.1}" font-size="{size:.1}" text-anchor="middle">{}</text>"##,
            p.x,
            p.y,
            p.bottom(),
            p.right(),
            p.x + p.w / 2.0,
            p.bottom() + 3.0 * U + line * 1.9,
            escape(&self.x_label)
        );
        let (lx, cy) = (4.0 * U + 0.8 * size, p.y + p.h / 2.0);
        let _ = write!(
            s,
            r#"<text x="{lx:.1}" y="{cy:.1}" font-size="{size:.1}" transform="rotate(-90 {lx:.1} {cy:.1})" text-anchor="middle">{}</text>"#,
            escape(&self.y_label)
        );
        for (i, series) in self.series.iter().enumerate() {
            let colour = series_colour(i);
            // The band: one closed polygon per run of consecutive points with a band.
            let mut band = String::new();
            for run in series
                .points
                .split(|q| q.band.is_none() || !q.x.is_finite())
            {
                if run.is_empty() {
                    continue;
                }
                let mut d = String::new();
                for (k, q) in run.iter().enumerate() {
                    let (lo, _) = q.band.unwrap_or_default();
                    let _ = write!(
                        d,
                        "{}{:.1} {:.1}",
                        if k == 0 { "M" } else { "L" },
                        px(q.x),
                        py(lo)
                    );
                }
                for q in run.iter().rev() {
                    let (_, hi) = q.band.unwrap_or_default();
                    let _ = write!(d, "L{:.1} {:.1}", px(q.x), py(hi));
                }
                band.push_str(&d);
                band.push('Z');
            }
            let _ = write!(
                s,
                r#"<path class="band" d="{band}" fill="{colour}" fill-opacity="0.18" stroke="none"/>"#
            );
            let mut d = String::new();
            let mut pen_down = false;
            for q in &series.points {
                match q.y.filter(|y| y.is_finite() && q.x.is_finite()) {
                    Some(y) => {
                        let _ = write!(
                            d,
                            "{}{:.1} {:.1}",
                            if pen_down { "L" } else { "M" },
                            px(q.x),
                            py(y)
                        );
                        pen_down = true;
                    }
                    None => pen_down = false,
                }
            }
            let _ = write!(
                s,
                r#"<path class="line" d="{d}" stroke="{colour}" stroke-width="2.4" fill="none"/>"#
            );
            for q in &series.points {
                if let Some(y) = q.y.filter(|y| y.is_finite() && q.x.is_finite()) {
                    let _ = write!(
                        s,
                        r#"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" fill="{colour}"/>"#,
                        px(q.x),
                        py(y),
                        1.6 * U
                    );
                }
            }
        }
        let swatch = 2.0 * size;
        let col_w = self.legend_col_w(size);
        let cols = ((l.legend.w / col_w).floor() as usize).max(1);
        for (i, series) in self.series.iter().enumerate() {
            let x = l.legend.x + (i % cols) as f64 * col_w;
            let y = dy + l.legend.y + (i / cols) as f64 * line + 0.5 * line;
            let _ = write!(
                s,
                r#"<path d="M{x:.1} {y:.1}H{:.1}" stroke="{}" stroke-width="2.4"/><text x="{:.1}" y="{:.1}" font-size="{size:.1}">{}</text>"#,
                x + swatch,
                series_colour(i),
                x + swatch + 0.4 * size,
                y + 0.35 * size,
                escape(&series.name)
            );
        }
    }

    fn legend_col_w(&self, size: f64) -> f64 {
        self.series
            .iter()
            .map(|s| 2.0 * size + 0.4 * size + text_width(&s.name, size) + 6.0 * U)
            .fold(1.0, f64::max)
    }

    /// The chart as an SVG document.
    pub fn to_svg(&self) -> String {
        stacked_svg(std::slice::from_ref(self))
    }
}

/// Several charts stacked top to bottom in one SVG document (facets), each with its own title,
/// legend and axes.
pub fn stacked_svg(charts: &[LineChart]) -> String {
    let layouts: Vec<LineLayout> = charts.iter().map(LineChart::layout).collect();
    let width = COLUMN_PT * U;
    let height: f64 = layouts.iter().map(|l| l.height).sum::<f64>().max(1.0);
    let mut s = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.1} {height:.1}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif"><rect width="{width:.1}" height="{height:.1}" fill="white"/>"#
    );
    let mut dy = 0.0;
    for (c, l) in charts.iter().zip(&layouts) {
        c.body(l, dy, &mut s);
        dy += l.height;
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart(series: usize) -> LineChart {
        LineChart {
            title: "Mean steps vs flock.n (policy; goal.max_steps = 1000)".into(),
            x_label: "flock.n".into(),
            y_label: "mean steps (successful runs)".into(),
            y_range: None,
            series: (0..series)
                .map(|i| LineSeries {
                    name: format!("policy {i}"),
                    points: [10.0, 20.0, 40.0]
                        .iter()
                        .enumerate()
                        .map(|(k, &x)| LinePoint {
                            x,
                            y: (k != 1 || i != 0).then_some(100.0 + x * i as f64),
                            band: Some((90.0 + x, 120.0 + x * i as f64)),
                        })
                        .collect(),
                })
                .collect(),
        }
    }

    #[test]
    fn one_line_and_band_per_series_legend_above_the_plot_fonts_at_least_9_pt() {
        for n in [1, 3, 7] {
            let c = chart(n);
            let l = c.layout();
            assert!(!l.legend.intersects(&l.plot) && l.legend.bottom() <= l.plot.y);
            let svg = c.to_svg();
            assert_eq!(svg.matches(r#"class="line""#).count(), n);
            assert_eq!(svg.matches(r#"class="band""#).count(), n);
            let pt = l.width / COLUMN_PT;
            for size in svg.split("font-size=\"").skip(1) {
                let v: f64 = size.split('"').next().unwrap().parse().unwrap();
                assert!(v / pt >= MIN_FONT_PT - 0.01, "{v}");
            }
            assert!(!svg.contains("NaN") && !svg.contains("inf"));
        }
        // A missing value breaks the first line into two pieces.
        let svg = chart(1).to_svg();
        let d = svg.split(r#"class="line" d=""#).nth(1).unwrap();
        assert_eq!(d.split('"').next().unwrap().matches('M').count(), 2);
    }

    #[test]
    fn y_range_is_kept_and_facets_stack() {
        let mut c = chart(2);
        c.y_range = Some((0.0, 100.0));
        let l = c.layout();
        assert_eq!((l.y.0, l.y.1, l.y.2), (0.0, 100.0, 25.0));
        let one = c.to_svg();
        let two = stacked_svg(&[c.clone(), c]);
        assert_eq!(two.matches(r#"class="line""#).count(), 4);
        let h = |s: &str| -> f64 {
            s.split("height=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
                .parse()
                .unwrap()
        };
        assert!((h(&two) - 2.0 * h(&one)).abs() <= 1.0);
        // Degenerate input stays finite.
        let empty = LineChart {
            series: vec![],
            ..chart(0)
        };
        assert!(!empty.to_svg().contains("NaN"));
    }
}
