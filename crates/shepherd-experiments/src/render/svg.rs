use super::axis::{nice_step, text_width, tick_label, ticks, Rect, COLUMN_PT, MIN_FONT_PT};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;
use std::fmt::Write as _;

/// Colours shared by every figure, so a sheep looks the same in all of them.
#[derive(Debug, Clone, Copy)]
pub struct Palette;

impl Palette {
    /// Obstacles.
    pub const OBSTACLE: &'static str = "#8c8c8c";
    /// The goal region.
    pub const GOAL: &'static str = "#2ca02c";
    /// Sheep.
    pub const SHEEP: &'static str = "#1f77b4";
    /// Dogs.
    pub const DOG: &'static str = "#d62728";
    /// Planned paths.
    pub const PATH: &'static str = "#ff7f0e";
    /// Safety circles and other construction lines.
    pub const GUIDE: &'static str = "#9467bd";
}

/// How a legend entry's symbol is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Swatch {
    /// A filled square.
    Fill,
    /// A short line (a track, a path).
    Line,
    /// A dashed line (a construction circle, a spawn box).
    Dashed,
    /// A dot (an agent).
    Dot,
    /// A pale disc with a rim (a region).
    Region,
}

/// One legend entry: symbol, colour, label.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LegendEntry<'a> {
    /// How the symbol is drawn.
    pub swatch: Swatch,
    /// Its colour.
    pub colour: &'a str,
    /// The label.
    pub label: &'a str,
}

/// Where a field plot's parts go, in picture units (y down).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldLayout {
    /// Picture size.
    pub width: f64,
    /// Picture size.
    pub height: f64,
    /// The field (the world rectangle shown).
    pub plot: Rect,
    /// The legend and the scale bar, below the x axis.
    pub legend: Rect,
    /// Each legend entry's symbol box and text origin, in entry order; the scale bar last.
    pub items: Vec<(Rect, (f64, f64))>,
    /// Length of the scale bar in world units.
    pub scale_bar: f64,
    /// The axis tick step in world units (both axes).
    pub tick_step: f64,
    /// Font sizes: title, everything else.
    pub font: (f64, f64),
}

/// An SVG drawing in world coordinates (y up), mapped onto a picture (y down).
///
/// The picture is laid out for print at a journal column's width ([`COLUMN_PT`]): fonts of at
/// least [`MIN_FONT_PT`] there, the field with x and y axes (ticks every [`nice_step`] of the
/// world, labelled in the model's length units), and the legend with a scale bar below the
/// x axis, outside the field. Sizes given in points (dots, strokes) scale with the picture.
#[derive(Debug, Clone)]
pub struct SvgCanvas {
    min: Vec2,
    max: Vec2,
    /// Picture units per world unit.
    scale: f64,
    /// Picture units per point.
    pt: f64,
    width: f64,
    left: f64,
    top: f64,
    title: Vec<String>,
    legend: Vec<(Swatch, String, String)>,
    body: String,
}

impl SvgCanvas {
    /// A canvas showing the world rectangle `[min, max]` in a picture `width_px` wide.
    ///
    /// A degenerate rectangle is widened to one unit so that the scale stays finite.
    pub fn new(min: Vec2, max: Vec2, width_px: f64) -> Self {
        let span = (max - min).max(Vec2::splat(1.0));
        let max = min + span;
        let width = width_px.max(60.0);
        let pt = width / COLUMN_PT;
        let size = MIN_FONT_PT * pt;
        let step = nice_step(span.max_element(), 5);
        let tick_w = ticks(min.y, max.y, step)
            .iter()
            .map(|&v| text_width(&tick_label(v, step), size))
            .fold(0.0, f64::max);
        let left = 3.0 * pt + 1.25 * size + tick_w + 5.0 * pt;
        let right = 4.0 * pt + 0.5 * text_width("0000", size);
        Self {
            min,
            max,
            scale: (width - left - right) / span.x,
            pt,
            width,
            left,
            top: 4.0 * pt,
            title: Vec::new(),
            legend: Vec::new(),
            body: String::new(),
        }
    }

    fn font(&self) -> (f64, f64) {
        ((MIN_FONT_PT + 0.5) * self.pt, MIN_FONT_PT * self.pt)
    }

    fn title_height(&self) -> f64 {
        if self.title.is_empty() {
            0.0
        } else {
            1.2 * self.font().0 * self.title.len() as f64 + 3.0 * self.pt
        }
    }

    fn x(&self, x: f64) -> f64 {
        self.left + (x - self.min.x) * self.scale
    }

    fn y(&self, y: f64) -> f64 {
        self.top + self.title_height() + (self.max.y - y) * self.scale
    }

    /// Where the field, the legend and the scale bar go.
    pub fn layout(&self) -> FieldLayout {
        let (title_size, size) = self.font();
        let pt = self.pt;
        let span = self.max - self.min;
        let plot = Rect {
            x: self.left,
            y: self.top + self.title_height(),
            w: span.x * self.scale,
            h: span.y * self.scale,
        };
        let tick_step = nice_step(span.max_element(), 5);
        let line = 1.3 * size;
        // Below the field: ticks, tick labels, the axis label, then the legend.
        let legend_top = plot.bottom() + 3.0 * pt + 2.0 * line + 2.0 * pt;
        let scale_bar = nice_step(span.x, 4);
        // The entries in a grid of equal columns, then the scale bar on a row of its own.
        let symbol_w = 1.6 * size;
        let (x0, x1) = (3.0 * pt, self.width - 3.0 * pt);
        let gap = 1.2 * size;
        let widths: Vec<f64> = self
            .legend
            .iter()
            .map(|(_, _, label)| symbol_w + 0.4 * size + text_width(label, size) + gap)
            .collect();
        // As many columns as fit, each as wide as its widest entry (entries row by row).
        let column_widths = |cols: usize| -> Vec<f64> {
            (0..cols)
                .map(|c| {
                    widths
                        .iter()
                        .skip(c)
                        .step_by(cols)
                        .fold(0.0, |a: f64, &b| a.max(b))
                })
                .collect()
        };
        let cols = (1..=widths.len().max(1))
            .rev()
            .find(|&k| column_widths(k).iter().sum::<f64>() <= x1 - x0 + gap)
            .unwrap_or(1);
        let col_x: Vec<f64> = column_widths(cols)
            .iter()
            .scan(x0, |x, w| {
                let here = *x;
                *x += w;
                Some(here)
            })
            .collect();
        let mut items = Vec::new();
        let row_box = |x: f64, y: f64, w: f64| {
            let symbol = Rect {
                x,
                y: y + (line - 0.8 * size) / 2.0,
                w,
                h: 0.8 * size,
            };
            (symbol, (x + w + 0.4 * size, y + 0.5 * line + 0.35 * size))
        };
        for i in 0..self.legend.len() {
            let (col, row) = (i % cols, i / cols);
            items.push(row_box(
                col_x[col],
                legend_top + row as f64 * line,
                symbol_w,
            ));
        }
        let y = legend_top + self.legend.len().div_ceil(cols) as f64 * line;
        items.push(row_box(x0, y, scale_bar * self.scale));
        let legend = Rect {
            x: x0,
            y: legend_top,
            w: x1 - x0,
            h: y + line - legend_top,
        };
        FieldLayout {
            width: self.width,
            height: legend.bottom() + 4.0 * pt,
            plot,
            legend,
            items,
            scale_bar,
            tick_step,
            font: (title_size, size),
        }
    }

    /// Picture size in pixels `(width, height)`.
    pub fn size_px(&self) -> (f64, f64) {
        let l = self.layout();
        (l.width, l.height)
    }

    /// Sets the title above the field, wrapped at word boundaries so that it fits the picture's
    /// width (estimated at 0.62 × the font size per character). Call it before drawing.
    pub fn title(&mut self, text: &str) {
        let size = self.font().0;
        let max_chars = ((self.width - 6.0 * self.pt) / (0.6 * size)).floor() as usize;
        self.title = wrap(text, max_chars.max(8));
    }

    /// The field's background and outline.
    pub fn frame(&mut self) {
        let (x0, y0) = (self.x(self.min.x), self.y(self.max.y));
        let span = (self.max - self.min) * self.scale;
        let _ = write!(
            self.body,
            r##"<rect x="{x0:.2}" y="{y0:.2}" width="{:.2}" height="{:.2}" fill="#fbfbf5"/>"##,
            span.x, span.y
        );
    }

    /// A filled circle in world units.
    pub fn circle(&mut self, circle: Circle, fill: &str, opacity: f64) {
        let _ = write!(
            self.body,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{:.2}" fill="{fill}" fill-opacity="{opacity:.2}"/>"#,
            self.x(circle.center.x),
            self.y(circle.center.y),
            circle.radius * self.scale
        );
    }

    /// A circle outline in world units.
    pub fn ring(&mut self, circle: Circle, stroke: &str, dashed: bool) {
        let dash = if dashed {
            format!(
                r#" stroke-dasharray="{:.1} {:.1}""#,
                3.0 * self.pt,
                2.0 * self.pt
            )
        } else {
            String::new()
        };
        let _ = write!(
            self.body,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{:.2}" fill="none" stroke="{stroke}" stroke-width="{:.2}"{dash}/>"#,
            self.x(circle.center.x),
            self.y(circle.center.y),
            circle.radius * self.scale,
            0.7 * self.pt
        );
    }

    /// A dot whose radius is in points (an agent), with a thin white rim so that it stands out
    /// on tracks.
    pub fn dot(&mut self, p: Vec2, radius_pt: f64, fill: &str) {
        let _ = write!(
            self.body,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{:.2}" fill="{fill}" stroke="white" stroke-width="{:.2}"/>"#,
            self.x(p.x),
            self.y(p.y),
            radius_pt * self.pt,
            0.25 * self.pt
        );
    }

    /// A polyline through `points`; `width_pt` is the stroke width in points.
    pub fn polyline(&mut self, points: &[Vec2], stroke: &str, width_pt: f64, opacity: f64) {
        if points.len() < 2 {
            return;
        }
        self.body.push_str(r#"<polyline fill="none" points=""#);
        for p in points {
            let _ = write!(self.body, "{:.2},{:.2} ", self.x(p.x), self.y(p.y));
        }
        let _ = write!(
            self.body,
            r#"" stroke="{stroke}" stroke-width="{:.2}" stroke-opacity="{opacity:.2}" stroke-linejoin="round"/>"#,
            width_pt * self.pt
        );
    }

    /// The outline of the world rectangle `[min, max]` (a field, a spawn region).
    pub fn rectangle(&mut self, min: Vec2, max: Vec2, stroke: &str, width_pt: f64, opacity: f64) {
        let corners = [
            min,
            Vec2::new(max.x, min.y),
            max,
            Vec2::new(min.x, max.y),
            min,
        ];
        self.polyline(&corners, stroke, width_pt, opacity);
    }

    /// Text at a world position, `size_pt` points high.
    pub fn text(&mut self, p: Vec2, text: &str, size_pt: f64) {
        let _ = write!(
            self.body,
            r#"<text x="{:.2}" y="{:.2}" font-size="{:.2}">{}</text>"#,
            self.x(p.x),
            self.y(p.y),
            size_pt.max(MIN_FONT_PT) * self.pt,
            escape(text)
        );
    }

    /// The legend, drawn below the field: one filled swatch and label per `(colour, label)`.
    pub fn legend(&mut self, entries: &[(&str, &str)]) {
        let entries: Vec<LegendEntry<'_>> = entries
            .iter()
            .map(|&(colour, label)| LegendEntry {
                swatch: Swatch::Fill,
                colour,
                label,
            })
            .collect();
        self.legend_entries(&entries);
    }

    /// The legend, drawn below the field: one symbol and label per entry.
    pub fn legend_entries(&mut self, entries: &[LegendEntry<'_>]) {
        self.legend = entries
            .iter()
            .map(|e| (e.swatch, e.colour.to_owned(), e.label.to_owned()))
            .collect();
    }

    fn axes(&self, s: &mut String, l: &FieldLayout) {
        let p = l.plot;
        let (_, size) = l.font;
        let pt = self.pt;
        let tick = 3.0 * pt;
        let _ = write!(
            s,
            r##"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="none" stroke="#333" stroke-width="{:.2}"/>"##,
            p.x,
            p.y,
            p.w,
            p.h,
            0.6 * pt
        );
        let mut d = String::new();
        for v in ticks(self.min.x, self.max.x, l.tick_step) {
            let x = self.x(v);
            let _ = write!(d, "M{x:.2} {:.2}v{tick:.2}", p.bottom());
            let _ = write!(
                s,
                r#"<text x="{x:.2}" y="{:.2}" font-size="{size:.2}" text-anchor="middle">{}</text>"#,
                p.bottom() + tick + 1.0 * size,
                escape(&tick_label(v, l.tick_step))
            );
        }
        for v in ticks(self.min.y, self.max.y, l.tick_step) {
            let y = self.y(v);
            let _ = write!(d, "M{:.2} {y:.2}h{:.2}", p.x, -tick);
            let _ = write!(
                s,
                r#"<text x="{:.2}" y="{:.2}" font-size="{size:.2}" text-anchor="end">{}</text>"#,
                p.x - tick - 1.5 * pt,
                y + 0.35 * size,
                escape(&tick_label(v, l.tick_step))
            );
        }
        let _ = write!(
            s,
            r##"<path d="{d}" stroke="#333" stroke-width="{:.2}"/>"##,
            0.6 * pt
        );
        let _ = write!(
            s,
            r#"<text x="{:.2}" y="{:.2}" font-size="{size:.2}" text-anchor="middle">x (units)</text>"#,
            p.x + p.w / 2.0,
            p.bottom() + tick + 2.3 * size
        );
        let (lx, cy) = (3.0 * pt + 0.85 * size, p.y + p.h / 2.0);
        let _ = write!(
            s,
            r#"<text x="{lx:.2}" y="{cy:.2}" font-size="{size:.2}" text-anchor="middle" transform="rotate(-90 {lx:.2} {cy:.2})">y (units)</text>"#
        );
    }

    fn draw_legend(&self, s: &mut String, l: &FieldLayout) {
        let (_, size) = l.font;
        let pt = self.pt;
        let labels = self
            .legend
            .iter()
            .map(|(swatch, colour, label)| (Some((*swatch, colour.as_str())), label.clone()))
            .chain([(
                None,
                format!("{} units", tick_label(l.scale_bar, l.scale_bar)),
            )]);
        for ((r, (tx, ty)), (symbol, label)) in l.items.iter().zip(labels) {
            let (cx, cy) = (r.x + r.w / 2.0, r.y + r.h / 2.0);
            match symbol {
                Some((Swatch::Fill, c)) => {
                    let _ = write!(
                        s,
                        r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{c}"/>"#,
                        cx - r.h / 2.0,
                        r.y,
                        r.h,
                        r.h
                    );
                }
                Some((Swatch::Region, c)) => {
                    let _ = write!(
                        s,
                        r#"<circle cx="{cx:.2}" cy="{cy:.2}" r="{:.2}" fill="{c}" fill-opacity="0.15" stroke="{c}" stroke-width="{:.2}"/>"#,
                        r.h / 2.0,
                        0.7 * pt
                    );
                }
                Some((Swatch::Dot, c)) => {
                    let _ = write!(
                        s,
                        r#"<circle cx="{cx:.2}" cy="{cy:.2}" r="{:.2}" fill="{c}"/>"#,
                        r.h / 2.5
                    );
                }
                Some((kind @ (Swatch::Line | Swatch::Dashed), c)) => {
                    let dash = if kind == Swatch::Dashed {
                        format!(r#" stroke-dasharray="{:.1} {:.1}""#, 3.0 * pt, 2.0 * pt)
                    } else {
                        String::new()
                    };
                    let _ = write!(
                        s,
                        r#"<path d="M{:.2} {cy:.2}H{:.2}" stroke="{c}" stroke-width="{:.2}"{dash}/>"#,
                        r.x,
                        r.right(),
                        1.2 * pt
                    );
                }
                None => {
                    // The scale bar: a bar with end ticks, `scale_bar` world units long.
                    let _ = write!(
                        s,
                        r##"<path d="M{:.2} {:.2}V{:.2}H{:.2}V{:.2}" stroke="#222" stroke-width="{:.2}" fill="none"/>"##,
                        r.x,
                        r.y,
                        r.bottom(),
                        r.right(),
                        r.y,
                        0.8 * pt
                    );
                }
            }
            let _ = write!(
                s,
                r#"<text x="{tx:.2}" y="{ty:.2}" font-size="{size:.2}">{}</text>"#,
                escape(&label)
            );
        }
    }

    /// The finished SVG document.
    pub fn finish(self) -> String {
        let l = self.layout();
        let (w, h) = (l.width, l.height);
        let p = l.plot;
        let mut s = format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.2} {h:.2}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif"><rect width="{w:.2}" height="{h:.2}" fill="white"/>"#
        );
        let (title_size, _) = l.font;
        for (i, line) in self.title.iter().enumerate() {
            let _ = write!(
                s,
                r#"<text x="{:.2}" y="{:.2}" font-size="{title_size:.2}" font-weight="bold">{}</text>"#,
                3.0 * self.pt,
                self.top + 1.2 * title_size * (i as f64 + 0.8),
                escape(line)
            );
        }
        let _ = write!(
            s,
            r#"<clipPath id="field"><rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}"/></clipPath><g clip-path="url(#field)">{}</g>"#,
            p.x, p.y, p.w, p.h, self.body
        );
        self.axes(&mut s, &l);
        self.draw_legend(&mut s, &l);
        s.push_str("</svg>\n");
        s
    }
}

/// Splits `text` into lines of at most `max_chars` characters at spaces (a longer word gets a
/// line of its own).
pub(crate) fn wrap(text: &str, max_chars: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let len = line.chars().count();
        if len > 0 && len + 1 + word.chars().count() > max_chars {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// The smallest rectangle holding every point and circle given, grown by `margin` × its larger
/// side on each side: `(min, max)`.
pub fn extent(
    points: impl IntoIterator<Item = Vec2>,
    circles: impl IntoIterator<Item = Circle>,
    margin: f64,
) -> (Vec2, Vec2) {
    let mut min = Vec2::splat(f64::INFINITY);
    let mut max = Vec2::splat(f64::NEG_INFINITY);
    for p in points.into_iter().filter(|p| p.is_finite()) {
        min = min.min(p);
        max = max.max(p);
    }
    for c in circles
        .into_iter()
        .filter(|c| c.center.is_finite() && c.radius.is_finite())
    {
        min = min.min(c.center - Vec2::splat(c.radius));
        max = max.max(c.center + Vec2::splat(c.radius));
    }
    if !min.is_finite() || !max.is_finite() {
        return (Vec2::ZERO, Vec2::ONE);
    }
    let m = margin * (max - min).max_element();
    (min - Vec2::splat(m), max + Vec2::splat(m))
}

/// Escapes the characters that XML gives a meaning to.
pub(crate) fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn world_y_up_maps_to_picture_y_down() {
        let c = SvgCanvas::new(Vec2::ZERO, Vec2::new(100.0, 50.0), 504.0);
        assert!(c.y(50.0) < c.y(0.0));
        let l = c.layout();
        assert!((c.x(100.0) - c.x(0.0) - l.plot.w).abs() < 1e-9);
        // Equal scales on both axes.
        assert!((l.plot.w / l.plot.h - 2.0).abs() < 1e-9);
        let (w, h) = c.size_px();
        assert!((w - 504.0).abs() < 1e-9 && h > l.plot.h);
    }

    #[test]
    fn document_is_well_formed_and_escaped() {
        let mut c = SvgCanvas::new(Vec2::ZERO, Vec2::splat(10.0), 100.0);
        c.title("a < b & c");
        c.frame();
        c.circle(Circle::new(Vec2::splat(5.0), 1.0), Palette::OBSTACLE, 1.0);
        c.polyline(&[Vec2::ZERO, Vec2::ONE], Palette::PATH, 1.0, 1.0);
        c.polyline(&[Vec2::ZERO], Palette::PATH, 1.0, 1.0);
        let s = c.finish();
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        assert!(s.contains("a &lt; b &amp; c"));
        assert_eq!(s.matches("<polyline").count(), 1);
    }

    #[test]
    fn long_titles_wrap_to_the_picture_width() {
        assert_eq!(wrap("a bb ccc", 4), ["a bb", "ccc"]);
        assert_eq!(wrap("", 4), [""]);
        let mut c = SvgCanvas::new(Vec2::ZERO, Vec2::splat(10.0), 200.0);
        let before = c.size_px().1;
        c.title(&"word ".repeat(40));
        assert!(c.size_px().1 > before + 40.0);
        let l = c.layout();
        assert!(l.plot.y > 3.0 * 1.2 * l.font.0);
        let s = c.finish();
        assert!(s.matches("<text").count() >= 4);
    }

    #[test]
    fn extent_covers_points_and_circles() {
        let (min, max) = extent(
            [Vec2::new(0.0, 0.0), Vec2::new(10.0, 5.0)],
            [Circle::new(Vec2::new(10.0, 10.0), 3.0)],
            0.0,
        );
        assert_eq!((min, max), (Vec2::ZERO, Vec2::new(13.0, 13.0)));
    }

    #[test]
    fn rectangle_is_one_closed_polyline_through_its_corners() {
        let mut c = SvgCanvas::new(Vec2::ZERO, Vec2::splat(10.0), 100.0);
        c.rectangle(Vec2::ZERO, Vec2::new(10.0, 5.0), "#000", 1.0, 1.0);
        let s = c.finish();
        assert_eq!(s.matches("<polyline").count(), 1);
        let points = s
            .split("points=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        let corners: Vec<&str> = points.split_whitespace().collect();
        assert_eq!(corners.len(), 5);
        assert_eq!(corners[0], corners[4]);
        let c = SvgCanvas::new(Vec2::ZERO, Vec2::splat(10.0), 100.0);
        assert_eq!(corners[2], format!("{:.2},{:.2}", c.x(10.0), c.y(5.0)));
    }

    #[test]
    fn degenerate_extent_stays_finite() {
        let c = SvgCanvas::new(Vec2::ONE, Vec2::ONE, 100.0);
        let (w, h) = c.size_px();
        assert!(w.is_finite() && h.is_finite());
    }

    #[test]
    fn axes_tick_the_field_and_the_legend_stays_below_it_inside_the_picture() {
        for (span, width, entries) in [(150.0, 504.0, 4), (80.0, 360.0, 6), (1000.0, 300.0, 9)] {
            let mut c = SvgCanvas::new(Vec2::splat(-10.0), Vec2::new(span, 0.6 * span), width);
            c.title("Table 2 layout: 13 large — a title long enough to wrap onto a second line");
            let names: Vec<String> = (0..entries).map(|i| format!("entry number {i}")).collect();
            let legend: Vec<LegendEntry<'_>> = names
                .iter()
                .map(|n| LegendEntry {
                    swatch: Swatch::Line,
                    colour: Palette::SHEEP,
                    label: n,
                })
                .collect();
            c.legend_entries(&legend);
            let l = c.layout();
            let picture = Rect {
                x: 0.0,
                y: 0.0,
                w: l.width,
                h: l.height,
            };
            assert!(picture.contains(&l.plot) && picture.contains(&l.legend));
            assert!(!l.legend.intersects(&l.plot) && l.legend.y > l.plot.bottom());
            assert_eq!(l.items.len(), entries + 1);
            let labels = names
                .iter()
                .cloned()
                .chain([format!("{} units", l.scale_bar)]);
            for ((symbol, (tx, _)), label) in l.items.iter().zip(labels) {
                assert!(l.legend.contains(symbol));
                assert!(
                    tx + text_width(&label, l.font.1) <= l.legend.right() + 1e-9,
                    "{label}"
                );
            }
            // The scale bar is drawn to scale.
            let bar = l.items.last().unwrap().0;
            assert!((bar.w - l.scale_bar * l.plot.w / (span + 10.0)).abs() < 1e-6);
            let pt = l.width / COLUMN_PT;
            assert!(l.font.1 / pt >= MIN_FONT_PT - 1e-9);
            let svg = c.finish();
            assert!(svg.contains(">x (units)<") && svg.contains(">y (units)<"));
            let tick_labels = ticks(-10.0, span, l.tick_step).len();
            assert!((3..=8).contains(&tick_labels), "{tick_labels}");
            for size in svg.split("font-size=\"").skip(1) {
                let v: f64 = size.split('"').next().unwrap().parse().unwrap();
                assert!(v / pt >= MIN_FONT_PT - 0.01, "{v}");
            }
        }
    }
}
