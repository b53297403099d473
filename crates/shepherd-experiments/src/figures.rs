//! Figures and per-run files: the field with every agent's track (SVG), a trajectory as CSV.

use crate::render::{extent, LegendEntry, Palette, SvgCanvas, Swatch};
use shepherd_flock::{AgentKind, Trajectory, Vec2};
use shepherd_scenario::Scenario;
use std::fmt::Write as _;

/// A trajectory as CSV: `step,agent,kind,x,y`, one line per agent per frame (sheep first,
/// then dogs; `agent` is the index among agents of its kind).
pub fn trajectory_csv(trajectory: &Trajectory) -> String {
    let mut out = String::from("step,agent,kind,x,y\n");
    for f in &trajectory.frames {
        for a in f.agents() {
            let kind = match a.kind {
                AgentKind::Sheep => "sheep",
                AgentKind::Dog => "dog",
            };
            let _ = writeln!(
                out,
                "{},{},{kind},{:.6},{:.6}",
                f.step, a.index, a.position.x, a.position.y
            );
        }
    }
    out
}

/// Picture width of the field plots: 2 units a point at a column's width.
pub(crate) const FIELD_WIDTH_PX: f64 = 2.0 * crate::render::COLUMN_PT;

/// The world rectangle shown for a scenario: its field extent, grown to include its obstacles
/// and goal and `extra` points (agents that left an open field), with a small margin.
pub(crate) fn view_box(scenario: &Scenario, extra: impl IntoIterator<Item = Vec2>) -> (Vec2, Vec2) {
    let points = [scenario.field.min, scenario.field.max]
        .into_iter()
        .chain(extra);
    let circles = scenario
        .obstacles
        .iter()
        .copied()
        .chain([scenario.goal.region()]);
    extent(points, circles, 0.02)
}

/// Every agent's position in every frame, so that a view of the run holds all of them.
pub(crate) fn trajectory_points(trajectory: &Trajectory) -> impl Iterator<Item = Vec2> + '_ {
    trajectory
        .frames
        .iter()
        .flat_map(|f| f.sheep.iter().chain(&f.dogs).copied())
}

/// Draws the static scene: field outline, spawn rectangle corners, obstacles, goal.
fn draw_scene(c: &mut SvgCanvas, scenario: &Scenario) {
    c.frame();
    let f = &scenario.field;
    c.rectangle(f.min, f.max, "#444", 0.6, 0.6);
    let s = &scenario.flock;
    c.rectangle(s.spawn_min, s.spawn_max, Palette::SHEEP, 0.6, 0.5);
    for o in &scenario.obstacles {
        c.circle(*o, Palette::OBSTACLE, 1.0);
    }
    let goal = scenario.goal.region();
    c.circle(goal, Palette::GOAL, 0.15);
    c.ring(goal, Palette::GOAL, false);
}

pub(crate) fn entry<'a>(swatch: Swatch, colour: &'a str, label: &'a str) -> LegendEntry<'a> {
    LegendEntry {
        swatch,
        colour,
        label,
    }
}

/// The scenario alone (obstacles, goal, spawn rectangle, dog start): the paper's scenario
/// figure.
pub fn scenario_svg(scenario: &Scenario, title: &str, width_px: f64) -> String {
    scenario_canvas(scenario, title, width_px).finish()
}

pub(crate) fn scenario_canvas(scenario: &Scenario, title: &str, width_px: f64) -> SvgCanvas {
    let (min, max) = view_box(scenario, [scenario.dog_start]);
    let mut c = SvgCanvas::new(min, max, width_px);
    c.title(title);
    draw_scene(&mut c, scenario);
    c.dot(scenario.dog_start, 3.0, Palette::DOG);
    let mut legend = vec![
        entry(Swatch::Region, Palette::GOAL, "goal"),
        entry(Swatch::Line, Palette::SHEEP, "spawn region"),
        entry(Swatch::Dot, Palette::DOG, "dog start"),
    ];
    if !scenario.obstacles.is_empty() {
        legend.insert(0, entry(Swatch::Fill, Palette::OBSTACLE, "obstacle"));
    }
    c.legend_entries(&legend);
    c
}

/// The field with every agent's track: obstacles, goal, the sheep's tracks (thin, blue), the
/// dog's (red), and the agents' final positions.
pub fn trajectory_svg(scenario: &Scenario, trajectory: &Trajectory, title: &str) -> String {
    trajectory_canvas(scenario, trajectory, title).finish()
}

pub(crate) fn trajectory_canvas(
    scenario: &Scenario,
    trajectory: &Trajectory,
    title: &str,
) -> SvgCanvas {
    let (min, max) = view_box(scenario, trajectory_points(trajectory));
    let mut c = SvgCanvas::new(min, max, FIELD_WIDTH_PX);
    c.title(title);
    draw_scene(&mut c, scenario);
    let mut legend = vec![
        entry(Swatch::Line, Palette::SHEEP, "sheep tracks"),
        entry(Swatch::Line, Palette::DOG, "dog track"),
        entry(Swatch::Dot, Palette::SHEEP, "sheep at the end"),
        entry(Swatch::Region, Palette::GOAL, "goal"),
    ];
    if !scenario.obstacles.is_empty() {
        legend.push(entry(Swatch::Fill, Palette::OBSTACLE, "obstacle"));
    }
    c.legend_entries(&legend);
    let Some(first) = trajectory.frames.first() else {
        return c;
    };
    for i in 0..first.sheep.len() {
        let track: Vec<Vec2> = trajectory.frames.iter().map(|f| f.sheep[i]).collect();
        c.polyline(&track, Palette::SHEEP, 0.3, 0.45);
    }
    for d in 0..first.dogs.len() {
        let track: Vec<Vec2> = trajectory.frames.iter().map(|f| f.dogs[d]).collect();
        c.polyline(&track, Palette::DOG, 0.7, 0.8);
    }
    if let Some(last) = trajectory.frames.last() {
        for &s in &last.sheep {
            c.dot(s, 1.3, Palette::SHEEP);
        }
        for &d in &last.dogs {
            c.dot(d, 2.5, Palette::DOG);
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runner::run_recorded;

    #[test]
    fn csv_has_one_line_per_agent_per_frame_and_svg_one_track_per_agent() {
        let s = shepherd_scenario::builtin::table1().unwrap().with_n(3);
        let (r, t) = run_recorded(&s, 0).unwrap();
        let csv = trajectory_csv(&t);
        assert_eq!(csv.lines().count(), 1 + t.frames.len() * 4);
        assert_eq!(t.frames.len() as u64, r.outcome.steps + 1);
        let second = csv.lines().nth(1).unwrap();
        assert!(second.starts_with("0,0,sheep,"), "{second}");
        assert!(csv.lines().nth(4).unwrap().starts_with("0,0,dog,"));
        let svg = trajectory_svg(&s, &t, "run");
        // 3 sheep + 1 dog tracks, plus the field outline and the spawn rectangle.
        assert_eq!(svg.matches("<polyline").count(), 4 + 2);
        let scene = scenario_svg(&s, "scene", 300.0);
        assert!(scene.contains("<svg") && scene.contains("dog start"));
    }
}
