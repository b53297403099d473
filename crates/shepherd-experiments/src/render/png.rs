//! Every kind of figure rendered to PNG through resvg, as a reader sees it: the legend's
//! colours are in the legend's box, nothing of the data leaks into it, tick labels are drawn.
//! With `SHEPHERD_FIGURE_PNG_DIR` set, the PNGs are written there to look at.

use super::axis::Rect;
use super::{
    series_colour, Animation, AnimationFrame, BarChart, BarGroup, BarValue, Palette, SvgCanvas,
};
use resvg::{tiny_skia, usvg};
use shepherd_geom::math::Vec2;
use std::sync::{Arc, OnceLock};

fn fonts() -> Arc<usvg::fontdb::Database> {
    static FONTS: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = usvg::fontdb::Database::new();
            db.load_system_fonts();
            db.set_sans_serif_family("DejaVu Sans");
            Arc::new(db)
        })
        .clone()
}

fn render(svg: &str) -> tiny_skia::Pixmap {
    let options = usvg::Options {
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).expect("the SVG parses");
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap
}

fn save(name: &str, pixmap: &tiny_skia::Pixmap) {
    if let Some(dir) = std::env::var_os("SHEPHERD_FIGURE_PNG_DIR") {
        let dir = std::path::PathBuf::from(dir);
        std::fs::create_dir_all(&dir).unwrap();
        pixmap.save_png(dir.join(format!("{name}.png"))).unwrap();
    }
}

fn rgb(hex: &str) -> [u8; 3] {
    let v = u32::from_str_radix(hex.trim_start_matches('#'), 16).unwrap();
    [(v >> 16) as u8, (v >> 8) as u8, v as u8]
}

/// The pixels (x, y) inside `r` whose colour is within 8 of `c` on every channel (opaque).
fn pixels_of(p: &tiny_skia::Pixmap, r: Rect, c: [u8; 3]) -> Vec<(u32, u32)> {
    let x0 = r.x.max(0.0) as u32;
    let y0 = r.y.max(0.0) as u32;
    let x1 = (r.right().ceil() as u32).min(p.width());
    let y1 = (r.bottom().ceil() as u32).min(p.height());
    let mut out = Vec::new();
    for y in y0..y1 {
        for x in x0..x1 {
            let px = p.pixel(x, y).unwrap().demultiply();
            let d = [px.red(), px.green(), px.blue()]
                .iter()
                .zip(c)
                .map(|(a, b)| a.abs_diff(b))
                .max()
                .unwrap();
            if px.alpha() > 250 && d <= 8 {
                out.push((x, y));
            }
        }
    }
    out
}

fn dark_pixels(p: &tiny_skia::Pixmap, r: Rect) -> usize {
    pixels_of(p, r, [0x22, 0x22, 0x22]).len() + pixels_of(p, r, [0, 0, 0]).len()
}

fn text_is_drawn() -> bool {
    !fonts().is_empty()
}

/// Checks a field plot: picture size, the legend's colours in the legend's box and nowhere
/// else in it (no track or agent under the legend), data in the field, tick labels drawn.
fn check_field(name: &str, c: SvgCanvas, legend: &[&str], data: &[&str]) {
    let l = c.layout();
    let png = render(&c.finish());
    save(name, &png);
    assert_eq!(
        (png.width(), png.height()),
        (l.width.round() as u32, l.height.round() as u32)
    );
    let grown = |r: &Rect| Rect {
        x: r.x - 1.5,
        y: r.y - 1.5,
        w: r.w + 3.0,
        h: r.h + 3.0,
    };
    for &colour in legend {
        let in_legend = pixels_of(&png, l.legend, rgb(colour));
        assert!(!in_legend.is_empty(), "{name}: legend colour {colour}");
        // Greys are also the edges of anti-aliased text: only colours are traced.
        let [r, g, b] = rgb(colour);
        if r.max(g).max(b) - r.min(g).min(b) < 40 {
            continue;
        }
        for (x, y) in in_legend {
            let inside = l.items.iter().any(|(sym, _)| {
                let g = grown(sym);
                g.contains(&Rect {
                    x: f64::from(x),
                    y: f64::from(y),
                    w: 1.0,
                    h: 1.0,
                })
            });
            assert!(
                inside,
                "{name}: {colour} at ({x}, {y}) in the legend outside its symbols"
            );
        }
    }
    for &colour in data {
        assert!(
            pixels_of(&png, l.plot, rgb(colour)).len() > 10,
            "{name}: data colour {colour} in the field"
        );
    }
    check_labels(&png, l.plot, l.legend, name);
}

/// Where the machine has fonts: text left of `plot` (the y tick labels) and in `legend`.
fn check_labels(png: &tiny_skia::Pixmap, plot: Rect, legend: Rect, name: &str) {
    if text_is_drawn() {
        let left = Rect {
            x: 0.0,
            y: plot.y,
            w: plot.x,
            h: plot.h,
        };
        assert!(dark_pixels(png, left) > 50, "{name}: y tick labels");
        assert!(dark_pixels(png, legend) > 50, "{name}: legend text");
    }
}

#[test]
fn the_scenario_figures_render_with_axes_and_a_legend_outside_the_field() {
    for (layout, _) in shepherd_scenario::builtin::TABLE2_LAYOUTS {
        let s = shepherd_scenario::builtin::table2(layout).unwrap();
        let c = crate::figures::scenario_canvas(&s, &format!("Table 2 layout: {layout}"), 360.0);
        check_field(
            &format!("layout-{}", layout.replace(' ', "-")),
            c,
            &[Palette::OBSTACLE, Palette::DOG, Palette::SHEEP],
            &[Palette::OBSTACLE],
        );
    }
}

#[test]
fn a_trajectory_figure_renders_with_its_tracks_off_the_legend() {
    let s = shepherd_scenario::builtin::table1().unwrap().with_n(10);
    let (r, t) = crate::runner::run_recorded(&s, 0).unwrap();
    let title = format!(
        "Strömbom: Table 1, N = 10, run 0 — {} steps",
        r.outcome.steps
    );
    let c = crate::figures::trajectory_canvas(&s, &t, &title);
    check_field(
        "trajectory-table1",
        c,
        &[Palette::SHEEP, Palette::DOG, Palette::GOAL],
        &[Palette::SHEEP, Palette::DOG],
    );
}

#[test]
fn a_plan_figure_renders_with_its_path_off_the_legend() {
    let s = shepherd_scenario::builtin::table2("13 large").unwrap();
    let seed = crate::runner::run_seed(s.seed, 0);
    let plan =
        crate::planning::plan_initial(&s, shepherd_planning::PlanStage::Stage1, seed).unwrap();
    check_field(
        "plan-stage1",
        plan.canvas(&s, "Stage 1 on the initial state, 13 large obstacles"),
        &[
            Palette::PATH,
            Palette::GUIDE,
            Palette::OBSTACLE,
            Palette::DOG,
        ],
        &[Palette::PATH, Palette::OBSTACLE],
    );
}

#[test]
fn a_chart_renders_with_its_legend_above_the_bars() {
    let chart = BarChart {
        title: "Table 2: mean steps ± std".into(),
        x_label: "layout · N".into(),
        y_label: "steps to success".into(),
        series: [
            "UNSWDST (ours)",
            "UNSWDST (paper)",
            "UNSWDST1 (ours)",
            "UNSWDST1 (paper)",
        ]
        .map(String::from)
        .to_vec(),
        groups: (0..9)
            .map(|g| BarGroup {
                label: format!(
                    "{} · {}",
                    ["6 small", "6 large", "13 large"][g / 3],
                    20 * (g % 3 + 1)
                ),
                values: (0..4)
                    .map(|s| {
                        Some(BarValue {
                            mean: 200.0 + 80.0 * ((g * 7 + s * 3) % 9) as f64,
                            std: 30.0 + 10.0 * s as f64,
                        })
                    })
                    .collect(),
            })
            .collect(),
    };
    let l = chart.layout();
    let png = render(&chart.to_svg());
    save("chart-table2", &png);
    assert_eq!(
        (png.width(), png.height()),
        (l.width.round() as u32, l.height.round() as u32)
    );
    for si in 0..4 {
        let c = rgb(series_colour(si));
        assert!(
            !pixels_of(&png, l.legend, c).is_empty(),
            "legend swatch {si}"
        );
        assert!(
            pixels_of(&png, l.plot, c).len() > 100,
            "bars of series {si}"
        );
    }
    check_labels(&png, l.plot, l.legend, "chart");
}

#[test]
fn the_animation_renders_with_a_counter_and_a_legend_below_the_field() {
    let s = shepherd_scenario::builtin::table1().unwrap().with_n(10);
    let (_, t) = crate::runner::run_recorded(&s, 0).unwrap();
    let a: Animation = crate::report::animation(
        &s,
        &t,
        vec![Vec2::ZERO, Vec2::splat(50.0)],
        40,
        "Strömbom run",
    );
    assert!(a
        .frames
        .iter()
        .zip(&a.frames[1..])
        .all(|(x, y)| x.step < y.step));
    let _: &AnimationFrame = &a.frames[0];
    let bytes = a.encode().unwrap();
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut d = opts.read_info(bytes.as_slice()).unwrap();
    let (w, h) = (u32::from(d.width()), u32::from(d.height()));
    let l = a.layout();
    let frame = d.read_next_frame().unwrap().unwrap();
    let mut png = tiny_skia::Pixmap::new(w, h).unwrap();
    png.data_mut().copy_from_slice(&frame.buffer);
    save("animation-frame0", &png);
    let legend = Rect {
        x: 0.0,
        y: l.legend_top as f64,
        w: f64::from(w),
        h: f64::from(h) - l.legend_top as f64,
    };
    for colour in [Palette::SHEEP, Palette::DOG, Palette::GOAL, Palette::PATH] {
        assert!(
            !pixels_of(&png, legend, rgb(colour)).is_empty(),
            "legend {colour}"
        );
    }
    let header = Rect {
        x: 0.0,
        y: 0.0,
        w: f64::from(w),
        h: l.field_top as f64 - 1.0,
    };
    assert!(dark_pixels(&png, header) > 100, "title and step counter");
}
