//! Layout shared by every figure: "nice" axis ticks, text-width estimates, rectangles, and the
//! print scale (every figure is drawn for a given print width, and its fonts are sized in points
//! at that width).

/// Width of a journal column, in points (3.5 in).
pub const COLUMN_PT: f64 = 252.0;

/// The smallest font used in any figure, in points at the figure's print width.
pub const MIN_FONT_PT: f64 = 9.0;

/// An axis-aligned rectangle in picture units (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Width.
    pub w: f64,
    /// Height.
    pub h: f64,
}

impl Rect {
    /// Right edge.
    pub fn right(&self) -> f64 {
        self.x + self.w
    }

    /// Bottom edge.
    pub fn bottom(&self) -> f64 {
        self.y + self.h
    }

    /// Whether the two rectangles share interior points.
    pub fn intersects(&self, other: &Rect) -> bool {
        self.x < other.right()
            && other.x < self.right()
            && self.y < other.bottom()
            && other.y < self.bottom()
    }

    /// Whether `other` lies inside this rectangle (edges included).
    pub fn contains(&self, other: &Rect) -> bool {
        other.x >= self.x - 1e-9
            && other.y >= self.y - 1e-9
            && other.right() <= self.right() + 1e-9
            && other.bottom() <= self.bottom() + 1e-9
    }
}

/// Estimated width of `text` set in sans-serif at `size` (0.62 em a character: DejaVu Sans and
/// Helvetica average less, so a box sized with it holds the text).
pub fn text_width(text: &str, size: f64) -> f64 {
    0.62 * size * text.chars().count() as f64
}

/// A step of 1, 2, 2.5 or 5 × 10^k giving about `target` intervals over `range`.
pub fn nice_step(range: f64, target: usize) -> f64 {
    if !(range.is_finite() && range > 0.0) {
        return 1.0;
    }
    let raw = range / target.max(1) as f64;
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&s| s >= raw * 0.999_999)
        .unwrap_or(10.0 * p)
}

/// The multiples of `step` inside `[lo, hi]`.
pub fn ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && step > 0.0 && hi >= lo) {
        return Vec::new();
    }
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last.min(first + 200))
        .map(|k| k as f64 * step)
        .map(|v| if v == 0.0 { 0.0 } else { v })
        .collect()
}

/// A tick label: as many decimals as the step needs, thousands grouped with a thin space.
pub fn tick_label(v: f64, step: f64) -> String {
    let decimals = (0..6)
        .find(|&d| {
            let scaled = step.abs() * 10f64.powi(d);
            (scaled - scaled.round()).abs() < 1e-6 * scaled.max(1.0)
        })
        .unwrap_or(6) as usize;
    let s = format!("{v:.decimals$}");
    if decimals > 0 || v.abs() < 10_000.0 {
        return s;
    }
    let (sign, digits) = s.strip_prefix('-').map_or(("", s.as_str()), |d| ("−", d));
    let mut out = String::from(sign);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push('\u{2009}');
        }
        out.push(c);
    }
    out
}

/// The top of a value axis starting at 0 for data up to `data_max`, and its tick step: the
/// first multiple of a nice step at or above 1.1 × `data_max`, with the step chosen (coarsest
/// first, 3 to 8 intervals) so that the top stays within 1.25 × `data_max`. Without such a
/// step, the top is 1.15 × `data_max` and the ticks stop below it.
pub fn value_axis(data_max: f64) -> (f64, f64) {
    if !(data_max.is_finite() && data_max > 0.0) {
        return (1.0, 0.25);
    }
    let lo = 1.1 * data_max;
    let hi = 1.25 * data_max;
    for target in 3..=8 {
        let step = nice_step(lo, target);
        let top = (lo / step - 1e-9).ceil() * step;
        if top <= hi * (1.0 + 1e-12) {
            return (top, step);
        }
    }
    let top = 1.15 * data_max;
    (top, nice_step(top, 5))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_are_1_2_2_5_5_times_a_power_of_ten() {
        assert!((nice_step(100.0, 5) - 20.0).abs() < 1e-9);
        assert!((nice_step(1234.0, 5) - 250.0).abs() < 1e-9);
        assert!((nice_step(7.0, 5) - 2.0).abs() < 1e-9);
        assert!((nice_step(f64::NAN, 5) - 1.0).abs() < 1e-9);
        assert_eq!(ticks(-15.0, 130.0, 50.0), [0.0, 50.0, 100.0]);
    }

    #[test]
    fn value_axis_tops_out_10_to_25_percent_above_the_data() {
        for i in 1..2000 {
            let d = 0.37 * f64::from(i) * f64::from(i);
            let (top, step) = value_axis(d);
            assert!(
                top >= 1.1 * d - 1e-9 && top <= 1.25 * d + 1e-9,
                "{d} → {top}"
            );
            let n = ticks(0.0, top, step).len();
            assert!((3..=10).contains(&n), "{d}: {n} ticks of {step} to {top}");
        }
        let (top, _) = value_axis(1234.0);
        assert!((top - 1500.0).abs() < 1e-9, "{top}");
    }

    #[test]
    fn tick_labels_use_the_steps_decimals() {
        assert_eq!(tick_label(250.0, 250.0), "250");
        assert_eq!(tick_label(0.5, 0.5), "0.5");
        assert_eq!(tick_label(0.25, 0.25), "0.25");
        assert_eq!(tick_label(12_500.0, 2500.0), "12\u{2009}500");
    }

    #[test]
    fn rectangles_intersect_only_with_shared_interior() {
        let a = Rect {
            x: 0.0,
            y: 0.0,
            w: 10.0,
            h: 10.0,
        };
        let b = Rect {
            x: 10.0,
            y: 0.0,
            w: 5.0,
            h: 5.0,
        };
        assert!(!a.intersects(&b));
        assert!(a.intersects(&Rect { x: 9.0, ..b }));
        assert!(a.contains(&Rect {
            x: 1.0,
            y: 1.0,
            w: 2.0,
            h: 2.0
        }));
    }
}
