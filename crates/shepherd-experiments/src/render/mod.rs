//! Pictures: SVG figures of the field, charts of results and GIF animations of runs.
//!
//! Hand-written SVG rather than a plotting crate: the figures are a handful of circles, polylines
//! and text, and plain SVG keeps the output small, diffable and dependency-free. Every figure is
//! laid out for print at a journal column's width (3.5 in, [`COLUMN_PT`]; two columns for a
//! chart of many bars) with no font under [`MIN_FONT_PT`] there, axes with "nice" ticks
//! ([`nice_step`]), and its legend outside the data.

mod anim;
mod axis;
mod chart;
mod line;
#[cfg(test)]
mod png;
mod svg;

pub use axis::{
    nice_step, text_width, tick_label, ticks, value_axis, Rect, COLUMN_PT, MIN_FONT_PT,
};

pub use anim::{Animation, AnimationFrame};
pub use chart::{series_colour, BarChart, BarGroup, BarValue, ChartLayout};
pub use line::{stacked_svg, LineChart, LineLayout, LinePoint, LineSeries};
pub use svg::{extent, FieldLayout, LegendEntry, Palette, SvgCanvas, Swatch};
