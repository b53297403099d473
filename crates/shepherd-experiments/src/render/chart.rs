use super::axis::{text_width, tick_label, value_axis, Rect, COLUMN_PT, MIN_FONT_PT};
use super::svg::{escape, wrap};
use std::fmt::Write as _;

/// One bar: a mean with a ± std whisker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BarValue {
    /// Height of the bar.
    pub mean: f64,
    /// Half-length of the whisker.
    pub std: f64,
}

/// The bars of one table row, one per series (`None` = no value, e.g. no successful run).
#[derive(Debug, Clone, PartialEq)]
pub struct BarGroup {
    /// Label under the group; ` · ` separates lines.
    pub label: String,
    /// One entry per series, in the chart's series order.
    pub values: Vec<Option<BarValue>>,
}

/// A grouped bar chart with error bars, rendered to SVG.
///
/// Drawn for print at one column (3.5 in), or two for more than 24 bars, with every font at
/// least 9 pt at that width; the legend sits between the title and the plot, never on it; the
/// value axis starts at 0 and ends 10–25 % above the highest whisker.
#[derive(Debug, Clone, PartialEq)]
pub struct BarChart {
    /// Title above the chart.
    pub title: String,
    /// Label of the x axis (what the groups are).
    pub x_label: String,
    /// Label of the y axis.
    pub y_label: String,
    /// Series names, in legend order.
    pub series: Vec<String>,
    /// The groups along the x axis.
    pub groups: Vec<BarGroup>,
}

/// Series colours: pairs of a dark and a light shade, so that "ours" and "paper" of one policy
/// read as one family.
const SERIES_COLOURS: [&str; 6] = [
    "#1f77b4", "#aec7e8", "#ff7f0e", "#ffbb78", "#2ca02c", "#98df8a",
];

/// The colour of series `i`.
pub fn series_colour(i: usize) -> &'static str {
    SERIES_COLOURS[i % SERIES_COLOURS.len()]
}

/// Picture units per point at the print width.
const U: f64 = 2.0;

/// Where everything of a [`BarChart`] goes, in picture units (y down).
#[derive(Debug, Clone, PartialEq)]
pub struct ChartLayout {
    /// Picture size.
    pub width: f64,
    /// Picture size.
    pub height: f64,
    /// Print width in points the fonts are sized for.
    pub print_pt: f64,
    /// The plot area (bars, grid).
    pub plot: Rect,
    /// The legend's box.
    pub legend: Rect,
    /// Legend entries: swatch box and text origin.
    pub legend_items: Vec<(Rect, (f64, f64))>,
    /// The value axis' top and tick step.
    pub y_top: f64,
    /// The value axis' tick step.
    pub y_step: f64,
    /// Highest whisker (or bar) of the data.
    pub data_max: f64,
    /// Every bar drawn: (group, series, rectangle).
    pub bars: Vec<(usize, usize, Rect)>,
    /// Title lines and their baselines.
    pub title_lines: Vec<(String, f64)>,
    /// Font sizes, in picture units: title, everything else.
    pub font: (f64, f64),
}

impl BarChart {
    fn values(&self) -> impl Iterator<Item = (usize, usize, BarValue)> + '_ {
        self.groups.iter().enumerate().flat_map(|(gi, g)| {
            g.values
                .iter()
                .enumerate()
                .filter_map(move |(si, v)| v.filter(|v| v.mean.is_finite()).map(|v| (gi, si, v)))
        })
    }

    /// Computes the layout.
    pub fn layout(&self) -> ChartLayout {
        let series = self.series.len().max(1);
        let groups = self.groups.len().max(1);
        let print_pt = if series * groups > 24 {
            2.0 * COLUMN_PT
        } else {
            COLUMN_PT
        };
        let width = print_pt * U;
        let (title_size, size) = ((MIN_FONT_PT + 0.5) * U, MIN_FONT_PT * U);
        let line = 1.25 * size;
        let pad = 4.0 * U;
        let data_max = self
            .values()
            .map(|(_, _, v)| {
                v.mean
                    + if v.std.is_finite() {
                        v.std.max(0.0)
                    } else {
                        0.0
                    }
            })
            .fold(0.0, f64::max);
        let (y_top, y_step) = value_axis(data_max);
        // Title, wrapped to the width.
        let max_chars = ((width - 2.0 * pad) / (0.62 * title_size)).floor().max(8.0) as usize;
        let mut y = pad;
        let title_lines: Vec<(String, f64)> = wrap(&self.title, max_chars)
            .into_iter()
            .map(|l| {
                y += 1.2 * title_size;
                (l, y - 0.25 * title_size)
            })
            .collect();
        y += 0.4 * line;
        // Left margin: y label, tick labels, ticks.
        let tick_w = super::axis::ticks(0.0, y_top, y_step)
            .iter()
            .map(|&v| text_width(&tick_label(v, y_step), size))
            .fold(0.0, f64::max);
        let left = pad + line + tick_w + 5.0 * U;
        let right = 6.0 * U;
        // Legend: entries flowing in rows across the plot's width, above it.
        let (swatch, gap) = (size * 0.8, 8.0 * U);
        // The series in a grid of equal columns across the picture.
        let (x0, x1) = (pad, width - right);
        let col_w = self
            .series
            .iter()
            .map(|name| swatch + 0.4 * size + text_width(name, size) + gap)
            .fold(0.0, f64::max);
        let cols = (((x1 - x0 + gap) / col_w.max(1.0)).floor() as usize).max(1);
        let legend_items: Vec<(Rect, (f64, f64))> = (0..self.series.len())
            .map(|i| {
                let x = x0 + (i % cols) as f64 * col_w;
                let row_y = y + (i / cols) as f64 * line;
                let sw = Rect {
                    x,
                    y: row_y + (line - swatch) / 2.0,
                    w: swatch,
                    h: swatch,
                };
                (
                    sw,
                    (x + swatch + 0.4 * size, row_y + 0.5 * line + 0.35 * size),
                )
            })
            .collect();
        let row_y = y + (self.series.len().max(1) - 1).div_euclid(cols) as f64 * line;
        let legend_h = if self.series.is_empty() {
            0.0
        } else {
            row_y + line - y
        };
        let legend = Rect {
            x: x0,
            y,
            w: x1 - x0,
            h: legend_h,
        };
        let plot_top = y + legend_h + line;
        let plot_h = 0.55 * COLUMN_PT * U;
        let plot = Rect {
            x: left,
            y: plot_top,
            w: width - left - right,
            h: plot_h,
        };
        let label_lines = self
            .groups
            .iter()
            .map(|g| g.label.split(" · ").count())
            .max()
            .unwrap_or(1);
        let x_label_lines = usize::from(!self.x_label.is_empty());
        let height = plot.bottom() + 4.0 * U + line * (label_lines + x_label_lines) as f64 + pad;
        let group_w = plot.w / groups as f64;
        let bar_w = 0.8 * group_w / series as f64;
        let to_y = |v: f64| plot.bottom() - (v / y_top).clamp(0.0, 1.0) * plot.h;
        let bars = self
            .values()
            .map(|(gi, si, v)| {
                let bx = plot.x + gi as f64 * group_w + 0.1 * group_w + si as f64 * bar_w;
                let top = to_y(v.mean.max(0.0));
                (
                    gi,
                    si,
                    Rect {
                        x: bx,
                        y: top,
                        w: bar_w,
                        h: plot.bottom() - top,
                    },
                )
            })
            .collect();
        ChartLayout {
            width,
            height,
            print_pt,
            plot,
            legend,
            legend_items,
            y_top,
            y_step,
            data_max,
            bars,
            title_lines,
            font: (title_size, size),
        }
    }

    /// The chart as an SVG document.
    pub fn to_svg(&self) -> String {
        let l = self.layout();
        let (title_size, size) = l.font;
        let p = l.plot;
        let line = 1.25 * size;
        let to_y = |v: f64| p.bottom() - (v / l.y_top).clamp(0.0, 1.0) * p.h;
        let mut s = String::new();
        let (w, h) = (l.width, l.height);
        let _ = write!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.1} {h:.1}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif"><rect width="{w:.1}" height="{h:.1}" fill="white"/>"#
        );
        for (text, baseline) in &l.title_lines {
            let _ = write!(
                s,
                r#"<text x="{:.1}" y="{baseline:.1}" font-size="{title_size:.1}" font-weight="bold">{}</text>"#,
                l.legend.x,
                escape(text)
            );
        }
        // Grid, ticks and tick labels of the value axis.
        for v in super::axis::ticks(0.0, l.y_top, l.y_step) {
            let y = to_y(v);
            let _ = write!(
                s,
                r##"<line x1="{:.1}" x2="{:.1}" y1="{y:.1}" y2="{y:.1}" stroke="#e0e0e0" stroke-width="{:.1}"/><line x1="{:.1}" x2="{:.1}" y1="{y:.1}" y2="{y:.1}" stroke="#222" stroke-width="{:.1}"/><text x="{:.1}" y="{:.1}" font-size="{size:.1}" text-anchor="end">{}</text>"##,
                p.x,
                p.right(),
                0.5 * U,
                p.x - 3.0 * U,
                p.x,
                0.5 * U,
                p.x - 4.5 * U,
                y + 0.35 * size,
                escape(&tick_label(v, l.y_step))
            );
        }
        let cy = p.y + p.h / 2.0;
        let lx = 4.0 * U + 0.8 * size;
        let _ = write!(
            s,
            r#"<text x="{lx:.1}" y="{cy:.1}" font-size="{size:.1}" transform="rotate(-90 {lx:.1} {cy:.1})" text-anchor="middle">{}</text>"#,
            escape(&self.y_label)
        );
        for &(_, si, r) in &l.bars {
            let _ = write!(
                s,
                r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}" stroke="#333" stroke-width="{:.1}"/>"##,
                r.x,
                r.y,
                r.w,
                r.h,
                series_colour(si),
                0.4 * U
            );
        }
        for (gi, si, v) in self.values() {
            if !(v.std.is_finite() && v.std > 0.0) {
                continue;
            }
            let Some(&(_, _, r)) = l.bars.iter().find(|b| b.0 == gi && b.1 == si) else {
                continue;
            };
            let cx = r.x + r.w / 2.0;
            let cap = (r.w * 0.3).min(4.0 * U);
            let (lo, hi) = (to_y(v.mean - v.std), to_y(v.mean + v.std));
            let _ = write!(
                s,
                r##"<path d="M{cx:.1} {lo:.1}V{hi:.1}M{:.1} {hi:.1}H{:.1}M{:.1} {lo:.1}H{:.1}" stroke="#111" stroke-width="{:.1}" fill="none"/>"##,
                cx - cap,
                cx + cap,
                cx - cap,
                cx + cap,
                0.6 * U
            );
        }
        // Axes.
        let _ = write!(
            s,
            r##"<path d="M{:.1} {:.1}V{:.1}H{:.1}" stroke="#222" stroke-width="{:.1}" fill="none"/>"##,
            p.x,
            p.y,
            p.bottom(),
            p.right(),
            0.6 * U
        );
        let group_w = p.w / self.groups.len().max(1) as f64;
        for (gi, group) in self.groups.iter().enumerate() {
            let cx = p.x + (gi as f64 + 0.5) * group_w;
            for (k, part) in group.label.split(" · ").enumerate() {
                let _ = write!(
                    s,
                    r#"<text x="{cx:.1}" y="{:.1}" font-size="{size:.1}" text-anchor="middle">{}</text>"#,
                    p.bottom() + 4.0 * U + line * (k as f64 + 0.8),
                    escape(part)
                );
            }
        }
        if !self.x_label.is_empty() {
            let lines = self
                .groups
                .iter()
                .map(|g| g.label.split(" · ").count())
                .max()
                .unwrap_or(1);
            let _ = write!(
                s,
                r#"<text x="{:.1}" y="{:.1}" font-size="{size:.1}" text-anchor="middle">{}</text>"#,
                p.x + p.w / 2.0,
                p.bottom() + 4.0 * U + line * (lines as f64 + 0.8),
                escape(&self.x_label)
            );
        }
        for (si, (name, (sw, (tx, ty)))) in self.series.iter().zip(&l.legend_items).enumerate() {
            let _ = write!(
                s,
                r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}" stroke="#333" stroke-width="{:.1}"/><text x="{tx:.1}" y="{ty:.1}" font-size="{size:.1}">{}</text>"##,
                sw.x,
                sw.y,
                sw.w,
                sw.h,
                series_colour(si),
                0.4 * U,
                escape(name)
            );
        }
        s.push_str("</svg>\n");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart(groups: usize, max: f64) -> BarChart {
        BarChart {
            title: "Table 2: mean steps ± std".into(),
            x_label: "layout · N".into(),
            y_label: "steps to success".into(),
            series: [
                "Strömbom (ours)",
                "Strömbom (paper)",
                "UNSWDST1 (ours)",
                "UNSWDST1 (paper)",
            ]
            .map(String::from)
            .to_vec(),
            groups: (0..groups)
                .map(|g| BarGroup {
                    label: format!("13 large · {}", 10 * g),
                    values: (0..4)
                        .map(|s| {
                            Some(BarValue {
                                mean: max * (0.3 + 0.05 * (g + s) as f64).min(0.9),
                                std: 0.1 * max,
                            })
                        })
                        .collect(),
                })
                .collect(),
        }
    }

    #[test]
    fn one_bar_per_value_and_missing_values_skipped() {
        let chart = BarChart {
            title: "t".into(),
            x_label: String::new(),
            y_label: "steps".into(),
            series: vec!["a".into(), "b".into()],
            groups: vec![
                BarGroup {
                    label: "g1".into(),
                    values: vec![
                        Some(BarValue {
                            mean: 10.0,
                            std: 1.0,
                        }),
                        None,
                    ],
                },
                BarGroup {
                    label: "g2".into(),
                    values: vec![
                        Some(BarValue {
                            mean: 5.0,
                            std: 0.0,
                        }),
                        Some(BarValue {
                            mean: f64::NAN,
                            std: 0.0,
                        }),
                    ],
                },
            ],
        };
        let s = chart.to_svg();
        // Background + 2 bars + 2 legend swatches.
        assert_eq!(s.matches("<rect").count(), 5);
        assert_eq!(chart.layout().bars.len(), 2);
        assert!(s.contains(">g1<") && s.contains(">g2<"));
    }

    #[test]
    fn y_axis_ends_10_to_25_percent_above_the_highest_whisker() {
        for max in [1.0, 37.0, 370.0, 1234.0, 1600.0, 9999.0] {
            let c = chart(5, max);
            let l = c.layout();
            let top = c
                .groups
                .iter()
                .flat_map(|g| g.values.iter().flatten())
                .map(|v| v.mean + v.std)
                .fold(0.0, f64::max);
            assert!((l.data_max - top).abs() < 1e-9 * max);
            let max = top;
            assert!(
                l.y_top >= 1.1 * max - 1e-9 && l.y_top <= 1.25 * max + 1e-9,
                "{max}: {}",
                l.y_top
            );
        }
    }

    #[test]
    fn legend_is_inside_the_picture_and_off_the_plot_and_every_bar() {
        for groups in [1, 3, 6, 9, 15] {
            let c = chart(groups, 1234.0);
            let l = c.layout();
            let picture = Rect {
                x: 0.0,
                y: 0.0,
                w: l.width,
                h: l.height,
            };
            assert!(picture.contains(&l.legend) && picture.contains(&l.plot));
            assert!(!l.legend.intersects(&l.plot));
            for (sw, (tx, _)) in &l.legend_items {
                assert!(l.legend.contains(sw));
                assert!(*tx < l.width);
            }
            // The legend's text ends inside the picture.
            for (name, (_, (tx, _))) in c.series.iter().zip(&l.legend_items) {
                assert!(
                    tx + text_width(name, l.font.1) <= l.width,
                    "{groups}: {name}"
                );
            }
            for (_, _, b) in &l.bars {
                assert!(l.plot.contains(b) && !l.legend.intersects(b));
            }
        }
    }

    #[test]
    fn fonts_are_at_least_9_pt_at_the_print_width() {
        for groups in [2, 9] {
            let l = chart(groups, 100.0).layout();
            let pt = l.width / l.print_pt;
            assert!(l.font.1 / pt >= MIN_FONT_PT && l.font.0 / pt >= MIN_FONT_PT);
            let svg = chart(groups, 100.0).to_svg();
            for size in svg.split("font-size=\"").skip(1) {
                let v: f64 = size.split('"').next().unwrap().parse().unwrap();
                assert!(v / pt >= MIN_FONT_PT - 1e-9, "{v}");
            }
        }
    }
}
