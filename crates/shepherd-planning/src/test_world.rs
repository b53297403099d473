//! Test helper: a [`WorldView`] of given agents in an open field (the lookahead's and the
//! navigator's tests build their scenes with it).

use shepherd_flock::{gcm, Field, Goal, ModelParams, WorldView};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// The world of `sheep`, `dogs` and `obstacles` at `step`, in an open field, the GCM computed.
pub(crate) fn view<'a>(
    sheep: &'a [Vec2],
    dogs: &'a [Vec2],
    obstacles: &'a [Circle],
    params: &'a ModelParams,
    goal: &'a Goal,
    step: u64,
) -> WorldView<'a> {
    WorldView {
        sheep,
        sheep_headings: &[],
        dogs,
        goal,
        obstacles,
        field: &Field::Open,
        params,
        step,
        gcm: gcm(sheep),
    }
}
