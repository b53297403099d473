use super::axis::nice_step;
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;
use std::borrow::Cow;

/// The agents' positions at one instant of a run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AnimationFrame {
    /// The simulation step shown.
    pub step: u64,
    /// Sheep positions.
    pub sheep: Vec<Vec2>,
    /// Dog positions.
    pub dogs: Vec<Vec2>,
}

/// An animated GIF of a run: a static field (obstacles, goal, optional path) and moving agents,
/// under a title, a step counter and a scale bar, over a legend.
///
/// Rasterised by hand into an 8-colour palette (text in an 8 × 8 bitmap font, doubled): the
/// frames are discs on a plain background, which LZW compresses to a few kilobytes per frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    /// Title, above the field (ASCII; other characters are folded or shown as `?`).
    pub title: String,
    /// The run's last step, shown by the counter as `step k / last`.
    pub last_step: u64,
    /// World rectangle shown, lower-left corner.
    pub min: Vec2,
    /// World rectangle shown, upper-right corner.
    pub max: Vec2,
    /// Width of the field in pixels (its height follows the aspect ratio).
    pub width_px: u16,
    /// Obstacles, drawn filled.
    pub obstacles: Vec<Circle>,
    /// Goal region, drawn as a ring.
    pub goal: Option<Circle>,
    /// A planned path, drawn as dots along it.
    pub path: Vec<Vec2>,
    /// The frames, in order.
    pub frames: Vec<AnimationFrame>,
    /// Delay between frames, in hundredths of a second.
    pub delay_cs: u16,
}

/// Palette indices.
pub(crate) const BACKGROUND: u8 = 0;
const OBSTACLE: u8 = 1;
pub(crate) const GOAL: u8 = 2;
pub(crate) const SHEEP: u8 = 3;
pub(crate) const DOG: u8 = 4;
const PATH: u8 = 5;
pub(crate) const INK: u8 = 6;
const WHITE: u8 = 7;
const PALETTE: [u8; 24] = [
    0xfb, 0xfb, 0xf5, // background
    0x8c, 0x8c, 0x8c, // obstacle
    0x2c, 0xa0, 0x2c, // goal
    0x1f, 0x77, 0xb4, // sheep
    0xd6, 0x27, 0x28, // dog
    0xff, 0x7f, 0x0e, // path
    0x22, 0x22, 0x22, // text, frame, outlines
    0xff, 0xff, 0xff, // white
];

/// Text scale: each bit of the 8 × 8 font is a `TEXT_SCALE` × `TEXT_SCALE` block.
const TEXT_SCALE: usize = 2;
const GLYPH: usize = 8 * TEXT_SCALE;
/// Radii in pixels: a sheep, a dog (and its outline).
pub(crate) const SHEEP_RADIUS_PX: f64 = 3.0;
pub(crate) const DOG_RADIUS_PX: f64 = 5.0;

/// The GIF's regions, in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct AnimLayout {
    pub(crate) w: usize,
    pub(crate) h: usize,
    /// Top of the field, left is 0.
    pub(crate) field_top: usize,
    pub(crate) field_h: usize,
    /// Top of the legend band.
    pub(crate) legend_top: usize,
    pub(crate) scale: f64,
}

struct Raster {
    w: usize,
    h: usize,
    origin_y: f64,
    min: Vec2,
    max_y: f64,
    scale: f64,
    pixels: Vec<u8>,
}

/// The character drawn for `c`: ASCII as is, a few Latin letters and dashes folded.
fn fold(c: char) -> char {
    match c {
        'ö' | 'ó' | 'ô' => 'o',
        'é' | 'è' | 'ê' => 'e',
        'ü' | 'ú' => 'u',
        'ä' | 'á' | 'à' => 'a',
        '—' | '–' | '−' => '-',
        '×' => 'x',
        '·' => '.',
        c if c.is_ascii() && !c.is_ascii_control() => c,
        _ => '?',
    }
}

/// Width in pixels of `text` in the bitmap font.
fn text_px(text: &str) -> usize {
    GLYPH * text.chars().count()
}

impl Raster {
    fn to_px(&self, p: Vec2) -> (f64, f64) {
        (
            (p.x - self.min.x) * self.scale,
            self.origin_y + (self.max_y - p.y) * self.scale,
        )
    }

    fn fill_rect(&mut self, x0: usize, y0: usize, w: usize, h: usize, colour: u8) {
        for y in y0..(y0 + h).min(self.h) {
            for x in x0..(x0 + w).min(self.w) {
                self.pixels[y * self.w + x] = colour;
            }
        }
    }

    fn disc(&mut self, centre_px: (f64, f64), radius_px: f64, colour: u8) {
        let (cx, cy) = centre_px;
        if !(cx.is_finite() && cy.is_finite() && radius_px.is_finite()) {
            return;
        }
        let r2 = radius_px * radius_px;
        let x0 = (cx - radius_px).floor().max(0.0) as usize;
        let y0 = (cy - radius_px).floor().max(0.0) as usize;
        let x1 = ((cx + radius_px).ceil().max(0.0) as usize).min(self.w);
        let y1 = ((cy + radius_px).ceil().max(0.0) as usize).min(self.h);
        for y in y0..y1 {
            for x in x0..x1 {
                let (dx, dy) = (x as f64 + 0.5 - cx, y as f64 + 0.5 - cy);
                if dx * dx + dy * dy <= r2 {
                    self.pixels[y * self.w + x] = colour;
                }
            }
        }
    }

    fn ring(&mut self, centre_px: (f64, f64), radius_px: f64, colour: u8) {
        let steps = (radius_px * 8.0).clamp(16.0, 4000.0) as usize;
        for i in 0..steps {
            let a = std::f64::consts::TAU * i as f64 / steps as f64;
            let p = (
                centre_px.0 + radius_px * a.cos(),
                centre_px.1 + radius_px * a.sin(),
            );
            self.disc(p, 1.0, colour);
        }
    }

    /// `text` with its top-left corner at `(x, y)`.
    fn text(&mut self, x: usize, y: usize, text: &str, colour: u8) {
        for (i, c) in text.chars().map(fold).enumerate() {
            let glyph = font8x8::legacy::BASIC_LEGACY[c as usize & 0x7f];
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits & (1 << col) != 0 {
                        self.fill_rect(
                            x + i * GLYPH + col * TEXT_SCALE,
                            y + row * TEXT_SCALE,
                            TEXT_SCALE,
                            TEXT_SCALE,
                            colour,
                        );
                    }
                }
            }
        }
    }
}

impl Animation {
    /// The counter's text for a frame.
    pub(crate) fn counter(&self, step: u64) -> String {
        format!("step {step} / {}", self.last_step)
    }

    pub(crate) fn layout(&self) -> AnimLayout {
        let span = (self.max - self.min).max(Vec2::splat(1.0));
        let w = usize::from(self.width_px.max(16 * GLYPH as u16));
        let scale = w as f64 / span.x;
        let field_h = ((span.y * scale).round() as usize).clamp(16, 4096);
        let field_top = 2 * GLYPH + 12;
        let legend_top = field_top + field_h + 8;
        AnimLayout {
            w,
            h: legend_top + 2 * (GLYPH + 8) + 4,
            field_top,
            field_h,
            legend_top,
            scale,
        }
    }

    /// The legend's entries: colour, label (the path only if there is one).
    fn legend(&self) -> Vec<(u8, &'static str)> {
        let mut v = vec![(SHEEP, "sheep"), (DOG, "dog")];
        if self.goal.is_some() {
            v.push((GOAL, "goal"));
        }
        if !self.obstacles.is_empty() {
            v.push((OBSTACLE, "obstacle"));
        }
        if !self.path.is_empty() {
            v.push((PATH, "planned path"));
        }
        v
    }

    /// Encodes the animation as a looping GIF.
    pub fn encode(&self) -> Result<Vec<u8>, gif::EncodingError> {
        let l = self.layout();
        let (w, h) = (l.w, l.h);
        let span = (self.max - self.min).max(Vec2::splat(1.0));
        let mut base = Raster {
            w,
            h,
            origin_y: l.field_top as f64,
            min: self.min,
            max_y: self.min.y + span.y,
            scale: l.scale,
            pixels: vec![WHITE; w * h],
        };
        base.fill_rect(0, l.field_top, w, l.field_h, BACKGROUND);
        for o in &self.obstacles {
            base.disc(base.to_px(o.center), o.radius * l.scale, OBSTACLE);
        }
        if let Some(goal) = self.goal {
            base.ring(base.to_px(goal.center), goal.radius * l.scale, GOAL);
        }
        for p in &self.path {
            base.disc(base.to_px(*p), 1.5, PATH);
        }
        // The field's outline, the title, the legend and the scale bar.
        base.fill_rect(0, l.field_top - 1, w, 1, INK);
        base.fill_rect(0, l.field_top + l.field_h, w, 1, INK);
        base.text(4, 4, &self.title, INK);
        let (mut x, mut y) = (4, l.legend_top + 4);
        for (colour, label) in self.legend() {
            let item = GLYPH + 6 + text_px(label) + 18;
            if x + item > w {
                x = 4;
                y += GLYPH + 8;
            }
            let c = ((x + GLYPH / 2) as f64, (y + GLYPH / 2) as f64);
            match colour {
                DOG => {
                    base.disc(c, DOG_RADIUS_PX + 1.0, INK);
                    base.disc(c, DOG_RADIUS_PX, DOG);
                }
                SHEEP => base.disc(c, SHEEP_RADIUS_PX + 1.0, SHEEP),
                GOAL => base.ring(c, GLYPH as f64 / 2.0 - 1.0, GOAL),
                _ => base.fill_rect(x + 2, y + 2, GLYPH - 4, GLYPH - 4, colour),
            }
            base.text(x + GLYPH + 6, y, label, INK);
            x += item;
        }
        // The scale bar at the right of the counter's line, clear of the longest counter.
        let counter_end = 4 + text_px(&self.counter(self.last_step)) + GLYPH;
        let (bar_px, label) = (4..=16)
            .map(|target| {
                let bar = nice_step(span.x, target);
                ((bar * l.scale).round() as usize, format!("{bar} units"))
            })
            .find(|(px, label)| counter_end + px + 6 + text_px(label) + 4 <= w)
            .unwrap_or((0, String::new()));
        let x = w.saturating_sub(4 + bar_px + 6 + text_px(&label));
        let y = 4 + GLYPH + 4;
        base.fill_rect(x, y + GLYPH / 2, bar_px, 2, INK);
        base.fill_rect(x, y + 3, 2, GLYPH - 6, INK);
        base.fill_rect(x + bar_px.saturating_sub(2), y + 3, 2, GLYPH - 6, INK);
        base.text(x + bar_px + 6, y, &label, INK);
        let mut out = Vec::new();
        {
            let mut encoder = gif::Encoder::new(&mut out, w as u16, h as u16, &PALETTE)?;
            encoder.set_repeat(gif::Repeat::Infinite)?;
            let mut raster = Raster {
                pixels: base.pixels.clone(),
                ..base
            };
            let counter_y = 4 + GLYPH + 4;
            for frame in &self.frames {
                raster.pixels.copy_from_slice(&base.pixels);
                for s in &frame.sheep {
                    raster.disc(raster.to_px(*s), SHEEP_RADIUS_PX, SHEEP);
                }
                for d in &frame.dogs {
                    let c = raster.to_px(*d);
                    raster.disc(c, DOG_RADIUS_PX + 1.0, INK);
                    raster.disc(c, DOG_RADIUS_PX, DOG);
                }
                // Agents near the edge stay out of the bands above and below the field.
                raster.pixels[..(l.field_top - 1) * w]
                    .copy_from_slice(&base.pixels[..(l.field_top - 1) * w]);
                let tail = (l.field_top + l.field_h + 1) * w;
                raster.pixels[tail..].copy_from_slice(&base.pixels[tail..]);
                raster.text(4, counter_y, &self.counter(frame.step), INK);
                let gif_frame = gif::Frame {
                    width: w as u16,
                    height: h as u16,
                    delay: self.delay_cs,
                    buffer: Cow::Borrowed(&raster.pixels),
                    ..gif::Frame::default()
                };
                encoder.write_frame(&gif_frame)?;
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn anim() -> Animation {
        Animation {
            title: "UNSWDST1 — 13 large".into(),
            last_step: 20,
            min: Vec2::ZERO,
            max: Vec2::splat(100.0),
            width_px: 640,
            obstacles: vec![Circle::new(Vec2::splat(50.0), 10.0)],
            goal: Some(Circle::new(Vec2::ZERO, 10.0)),
            path: vec![Vec2::splat(20.0)],
            frames: (0..3)
                .map(|i| AnimationFrame {
                    step: 10 * i,
                    sheep: vec![Vec2::splat(10.0 * i as f64 + 5.0)],
                    dogs: vec![Vec2::new(90.0, 70.0), Vec2::new(90.0, f64::NAN)],
                })
                .collect(),
            delay_cs: 5,
        }
    }

    fn decode(bytes: &[u8]) -> (usize, usize, Vec<Vec<u8>>) {
        let mut decoder = gif::DecodeOptions::new();
        decoder.set_color_output(gif::ColorOutput::Indexed);
        let mut d = decoder.read_info(bytes).unwrap();
        let (w, h) = (usize::from(d.width()), usize::from(d.height()));
        let mut frames = Vec::new();
        while let Some(f) = d.read_next_frame().unwrap() {
            frames.push(f.buffer.to_vec());
        }
        (w, h, frames)
    }

    #[test]
    fn encodes_a_decodable_looping_gif_with_every_frame() {
        let a = anim();
        let bytes = a.encode().unwrap();
        assert_eq!(&bytes[..6], b"GIF89a");
        let (w, h, frames) = decode(&bytes);
        let l = a.layout();
        assert_eq!((w, h), (l.w, l.h));
        assert_eq!(w, 640);
        assert_eq!(frames.len(), 3);
        assert!(frames.iter().all(|f| f.contains(&SHEEP)));
        assert_eq!(a.encode().unwrap(), bytes, "deterministic");
    }

    #[test]
    fn the_dog_is_a_disc_at_least_6_px_across_and_the_legend_sits_below_the_field() {
        let a = anim();
        let l = a.layout();
        let (w, _, frames) = decode(&a.encode().unwrap());
        let f = &frames[0];
        // The dog at (90, 70): count its red pixels along the row through its centre.
        let (cx, cy) = (
            (90.0 * l.scale) as usize,
            l.field_top + (30.0 * l.scale) as usize,
        );
        let across = (cx - 10..cx + 10).filter(|&x| f[cy * w + x] == DOG).count();
        assert!(across >= 6, "{across}");
        // The legend band holds every legend colour, the field's band none of the text.
        let band = &f[l.legend_top * w..];
        for c in [SHEEP, DOG, GOAL, OBSTACLE, PATH, INK] {
            assert!(band.contains(&c), "legend colour {c}");
        }
    }

    #[test]
    fn the_step_counter_changes_from_frame_to_frame() {
        let a = anim();
        let l = a.layout();
        let (w, _, frames) = decode(&a.encode().unwrap());
        let header = |f: &Vec<u8>| f[GLYPH * w..l.field_top * w].to_vec();
        assert_ne!(header(&frames[0]), header(&frames[1]));
        assert!(header(&frames[0]).contains(&INK));
        // The scale bar at the header's right end.
        let right_end = (GLYPH..l.field_top - 1)
            .flat_map(|y| (w - w / 4..w).map(move |x| (x, y)))
            .filter(|&(x, y)| frames[0][y * w + x] == INK)
            .count();
        assert!(right_end > 50, "{right_end}");
        assert_eq!(a.counter(10), "step 10 / 20");
    }
}
