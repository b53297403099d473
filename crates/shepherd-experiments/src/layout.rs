//! Table 2's obstacle layouts: the rules they obey and the seeded generator that produced the
//! coordinates committed in `configs/table2-*.toml` (`examples/table2_layouts.rs` prints them;
//! `tests/table2_layouts.rs` checks that the files are this generator's output and obey the
//! rules).
//!
//! # Rules
//! With `R = f(20) + pad ≈ 19.74` (`flock_radius`), the stage-2 flock radius the UNSWDST1
//! policy uses for the smallest Table-2 flock (`f(N) = r_a N^(2/3)`, pad = the obstacles'
//! repulsion range):
//! - every obstacle lies inside the field `[0, 200]²` (13 large: its centre does);
//! - its boundary keeps `SPAWN_CLEARANCE` from the spawn box `[60, 100]²` (no sheep is
//!   repelled at spawn);
//! - the gap between its boundary and the goal region (radius 15) is at least `2 R`
//!   ([`LayoutSpec::goal_clearance`]): the flock passes between them and reaches the goal from
//!   any side;
//! - the gap between two obstacles' boundaries is at least `2 R + opening`
//!   ([`LayoutSpec::gap`]): the driven flock passes every gap. A gap of exactly `2 R` would
//!   leave the stage-2 planner (obstacles inflated by `R`) a passage of width ~0, which the
//!   exact optimum threads and the DE does not find (measured on layouts generated with gaps
//!   ≥ 2 R and 25 from the goal: DE/exact 1.78–1.90 on 6 small, 2.45–8.4 on 6 large, seeds
//!   1–3), so the 6-obstacle layouts leave [`OPENING`] = 10 (twice the repulsion range). That
//!   removes the slivers, not the DE's trouble: `shepherd reproduce`'s stage-2 quality table
//!   still shows the DE missing 10-wide passages the optimum takes;
//! - at least [`LayoutSpec::on_route`] obstacles lie across the straight route from the spawn
//!   box's centre to the goal (boundary within `ROUTE_CLEARANCE` of it): they matter.
//!
//! **13 large** is relaxed, because 13 obstacles of radius 10 do not fit otherwise (the
//! generator found none in 10 000–30 000 fresh draws per setting): obstacles may overlap the
//! field's edge (centres inside), the opening between obstacles is **1** (gap ≥ 40.47; 2 did
//! not fit), and **one** obstacle across the route is required, not two (two obstacles across
//! the route cannot both keep `2 R` from the goal region: the route's free stretch between the
//! goal and the spawn box is ~85 long; with two, the goal gap could be at most ~13).
//!
//! # Generator
//! For each layout a [`ChaCha8Rng`] seeded with the layout's seed draws the centres (the
//! route obstacles within the route band, the others 85 % of the time in the band between the
//! flock and the goal, otherwise anywhere in the field), then relaxes them: pairs closer than
//! the gap rule are pushed apart, and every centre is projected back into the region its
//! rules allow, until the layout (centres rounded to 0.5 so the files stay readable) obeys
//! every rule; after 400 sweeps it starts again from new draws.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use shepherd_flock::{Circle, ModelParams, Vec2};
use shepherd_geom::{closest_point_on_segment, point_segment_distance};

/// The field: `[0, FIELD]²`.
pub(crate) const FIELD: f64 = 200.0;
/// Lower corner of the spawn box `[60, 100]²`.
pub(crate) const SPAWN_MIN: Vec2 = Vec2::new(60.0, 60.0);
/// Upper corner of the spawn box.
pub(crate) const SPAWN_MAX: Vec2 = Vec2::new(100.0, 100.0);
/// Goal centre and dog start.
pub(crate) const ORIGIN: Vec2 = Vec2::ZERO;
/// An obstacle's boundary keeps this far from the spawn box (twice the obstacles' repulsion
/// range: no sheep is repelled at spawn).
pub(crate) const SPAWN_CLEARANCE: f64 = 10.0;
/// An obstacle's boundary keeps at least this far from the goal's centre and the dog's start
/// (a floor under [`LayoutSpec::goal_clearance`]).
pub(crate) const ORIGIN_CLEARANCE: f64 = 25.0;
/// An obstacle lies across the straight route from the spawn box's centre to the goal when its
/// boundary is within this distance of the segment.
pub(crate) const ROUTE_CLEARANCE: f64 = 10.0;
/// The goal region's radius.
pub(crate) const GOAL_RADIUS: f64 = 15.0;
/// The opening the gap rule leaves between two obstacles inflated by the flock radius `R`
/// (twice the obstacles' repulsion range), so that no passage is a sliver.
pub const OPENING: f64 = 10.0;
/// The smallest flock of Table 2.
pub(crate) const SMALLEST_FLOCK: usize = 20;

/// The stage-2 flock radius of the smallest Table-2 flock as the UNSWDST1 policy bounds it:
/// `f(20) + pad = r_a · 20^(2/3) + obstacle_range ≈ 19.74` (default model parameters).
pub(crate) fn flock_radius() -> f64 {
    let p = ModelParams::default();
    p.herd_radius(SMALLEST_FLOCK) + p.obstacle_range
}

/// The smallest gap between two obstacles' boundaries: `2 R` (`flock_radius`), ≈ 39.5.
pub fn min_gap() -> f64 {
    2.0 * flock_radius()
}

/// One generated layout: which file, how many obstacles of which radius, the generator's seed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayoutSpec {
    /// The paper's name (`"6 small"`, …), as in [`shepherd_scenario::builtin::TABLE2_LAYOUTS`].
    pub name: &'static str,
    /// Number of obstacles.
    pub count: usize,
    /// Their radius.
    pub radius: f64,
    /// The opening left between two obstacles inflated by the flock radius `R`: the gap rule
    /// is `gap ≥ 2 R + opening` ([`LayoutSpec::gap`]).
    pub opening: f64,
    /// The gap between an obstacle's boundary and the goal region (radius `GOAL_RADIUS`) is
    /// at least `2 R + goal_opening` ([`LayoutSpec::goal_clearance`]; negative: relaxed).
    pub goal_opening: f64,
    /// How many obstacles must lie across the route.
    pub on_route: usize,
    /// Whether an obstacle may overlap the field's edge (its centre stays inside the field).
    pub edge_overlap: bool,
    /// The generator's seed.
    pub seed: u64,
}

impl LayoutSpec {
    /// How far an obstacle's centre keeps inside the field's edge (`radius`, or 0 when it may
    /// overlap the edge).
    pub fn inset(&self) -> f64 {
        if self.edge_overlap {
            0.0
        } else {
            self.radius
        }
    }

    /// The smallest distance from an obstacle's boundary to the goal's centre:
    /// `GOAL_RADIUS + 2 R + goal_opening`, and at least `ORIGIN_CLEARANCE`.
    pub fn goal_clearance(&self) -> f64 {
        (GOAL_RADIUS + min_gap() + self.goal_opening).max(ORIGIN_CLEARANCE)
    }

    /// The smallest gap between two obstacles' boundaries.
    pub fn gap(&self) -> f64 {
        min_gap() + self.opening
    }
}

/// Table 2's three layouts with their generator seeds.
pub const TABLE2_LAYOUT_SPECS: [LayoutSpec; 3] = [
    LayoutSpec {
        name: "6 small",
        count: 6,
        radius: 5.0,
        opening: OPENING,
        goal_opening: 0.0,
        on_route: 1,
        edge_overlap: false,
        seed: 2021,
    },
    LayoutSpec {
        name: "6 large",
        count: 6,
        radius: 10.0,
        opening: OPENING,
        goal_opening: 0.0,
        on_route: 1,
        edge_overlap: false,
        seed: 2022,
    },
    LayoutSpec {
        name: "13 large",
        count: 13,
        radius: 10.0,
        opening: 1.0,
        goal_opening: 0.0,
        on_route: 1,
        edge_overlap: true,
        seed: 2023,
    },
];

/// Distance from `p` to the segment `a`–`b`.
pub(crate) fn segment_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    point_segment_distance(p, a, b)
}

/// Distance from `p` to the spawn box (0 inside).
pub(crate) fn box_distance(p: Vec2) -> f64 {
    p.distance(p.clamp(SPAWN_MIN, SPAWN_MAX))
}

fn route_start() -> Vec2 {
    (SPAWN_MIN + SPAWN_MAX) / 2.0
}

/// Whether `c` may join `placed`: inside the field, clear of the spawn box, of the origin and
/// of every placed obstacle by [`min_gap`]. `Err` says which rule failed.
///
/// # Errors
/// The first rule `c` breaks, in words.
pub(crate) fn check_one(c: Circle, placed: &[Circle], spec: &LayoutSpec) -> Result<(), String> {
    let (x, y, r) = (c.center.x, c.center.y, c.radius);
    let min_gap = spec.gap();
    let e = spec.inset();
    if !(x >= e && x <= FIELD - e && y >= e && y <= FIELD - e) {
        return Err(format!("{c:?} is not inside the field"));
    }
    if box_distance(c.center) < r + SPAWN_CLEARANCE {
        return Err(format!(
            "{c:?} is within {SPAWN_CLEARANCE} of the spawn box"
        ));
    }
    let oc = spec.goal_clearance();
    if c.center.distance(ORIGIN) < r + oc {
        return Err(format!("{c:?} is within {oc:.2} of the goal/dog start"));
    }
    for o in placed {
        let gap = c.center.distance(o.center) - r - o.radius;
        if gap < min_gap {
            return Err(format!(
                "{c:?} and {o:?} leave a gap of {gap:.1} < {min_gap:.2}"
            ));
        }
    }
    Ok(())
}

/// Whether obstacle `o` lies across the straight route from the spawn box's centre to the goal.
pub(crate) fn is_on_route(o: Circle) -> bool {
    segment_distance(o.center, route_start(), ORIGIN) <= o.radius + ROUTE_CLEARANCE
}

/// Number of obstacles across the straight route from the spawn box's centre to the goal.
pub fn on_route(obstacles: &[Circle]) -> usize {
    obstacles.iter().filter(|o| is_on_route(**o)).count()
}

/// Every rule of `spec`, for a whole layout.
///
/// # Errors
/// The first rule the layout breaks, in words.
pub fn check_layout(obstacles: &[Circle], spec: &LayoutSpec) -> Result<(), String> {
    let (count, radius) = (spec.count, spec.radius);
    if obstacles.len() != count {
        return Err(format!("{} obstacles, want {count}", obstacles.len()));
    }
    for (i, o) in obstacles.iter().enumerate() {
        if (o.radius - radius).abs() > 1e-12 {
            return Err(format!(
                "obstacle {i} has radius {}, want {radius}",
                o.radius
            ));
        }
        check_one(*o, &obstacles[..i], spec)?;
    }
    let k = on_route(obstacles);
    if k < spec.on_route {
        return Err(format!(
            "only {k} obstacle(s) on the route from the flock to the goal"
        ));
    }
    Ok(())
}

/// Moves `p` into the region a centre of radius `r` may occupy (with `slack` to spare), and
/// onto the route band when `route`.
fn project(mut p: Vec2, spec: &LayoutSpec, route: bool, slack: f64) -> Vec2 {
    let (r, inset) = (spec.radius, spec.inset());
    if route {
        let q = closest_point_on_segment(p, ORIGIN, route_start());
        let reach = r + ROUTE_CLEARANCE - slack;
        if p.distance(q) > reach {
            p = q + (p - q).normalize() * reach;
        }
    }
    let keep = r + SPAWN_CLEARANCE + slack;
    let q = p.clamp(SPAWN_MIN, SPAWN_MAX);
    if q == p {
        // Inside the box: out through the nearest side.
        let sides = [
            (p.x - SPAWN_MIN.x, Vec2::new(SPAWN_MIN.x - keep, p.y)),
            (p.y - SPAWN_MIN.y, Vec2::new(p.x, SPAWN_MIN.y - keep)),
            (SPAWN_MAX.x - p.x, Vec2::new(SPAWN_MAX.x + keep, p.y)),
            (SPAWN_MAX.y - p.y, Vec2::new(p.x, SPAWN_MAX.y + keep)),
        ];
        let mut best = sides[0];
        for side in &sides[1..] {
            if side.0 < best.0 {
                best = *side;
            }
        }
        p = best.1;
    } else if p.distance(q) < keep {
        p = q + (p - q).normalize() * keep;
    }
    let keep = r + spec.goal_clearance() + slack;
    if p.length() < keep {
        p = if p == ORIGIN {
            Vec2::new(1.0, 1.0).normalize() * keep
        } else {
            p.normalize() * keep
        };
    }
    p.clamp(
        Vec2::splat(inset + slack),
        Vec2::splat(FIELD - inset - slack),
    )
}

fn draw(rng: &mut ChaCha8Rng, r: f64, route: bool) -> Vec2 {
    let diagonal = Vec2::new(1.0, 1.0).normalize();
    let across = diagonal.perp();
    if route {
        let reach = r + ROUTE_CLEARANCE;
        diagonal * rng.random_range(25.0..115.0) + across * rng.random_range(-reach..reach)
    } else if rng.random::<f64>() < 0.85 {
        diagonal * rng.random_range(25.0..115.0) + across * rng.random_range(-50.0..50.0)
    } else {
        Vec2::new(
            rng.random_range(r..FIELD - r),
            rng.random_range(r..FIELD - r),
        )
    }
}

/// Generates one layout from its seed (deterministic: same spec, same coordinates). Centres
/// are multiples of 0.5.
pub fn generate(spec: &LayoutSpec) -> Vec<Circle> {
    loop {
        if let Some(l) = try_generate(spec, usize::MAX) {
            return l;
        }
    }
}

/// As [`generate`], giving up after `restarts` fresh draws.
pub(crate) fn try_generate(spec: &LayoutSpec, restarts: usize) -> Option<Vec<Circle>> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    let r = spec.radius;
    let k = spec.on_route;
    let need = 2.0 * r + spec.gap() + 0.75;
    for _ in 0..restarts {
        let mut c: Vec<Vec2> = (0..spec.count).map(|i| draw(&mut rng, r, i < k)).collect();
        for _ in 0..400 {
            for i in 0..c.len() {
                for j in i + 1..c.len() {
                    let d = c[i] - c[j];
                    let len = d.length();
                    if len < need {
                        let dir = if len > 1e-9 {
                            d / len
                        } else {
                            Vec2::new(1.0, 0.0)
                        };
                        let push = dir * (need - len) / 2.0;
                        c[i] += push;
                        c[j] -= push;
                    }
                }
            }
            for (i, p) in c.iter_mut().enumerate() {
                *p = project(*p, spec, i < k, 0.4);
            }
            let layout: Vec<Circle> = c
                .iter()
                .map(|p| Circle::new((*p * 2.0).round() / 2.0, r))
                .collect();
            if check_layout(&layout, spec).is_ok() {
                return Some(layout);
            }
        }
    }
    None
}

/// The `obstacles = [...]` TOML array of a layout, as committed in the config files.
pub fn obstacles_toml(obstacles: &[Circle]) -> String {
    let mut s = String::from("obstacles = [\n");
    for o in obstacles {
        s.push_str(&format!(
            "  {{ center = [{:.1}, {:.1}], radius = {:.1} }},\n",
            o.center.x, o.center.y, o.radius
        ));
    }
    s.push(']');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gap_is_twice_the_smallest_flocks_radius() {
        assert!((flock_radius() - 19.736).abs() < 1e-3, "{}", flock_radius());
        assert!(ORIGIN_CLEARANCE >= flock_radius());
    }

    #[test]
    fn generated_layouts_obey_the_rules() {
        for spec in &TABLE2_LAYOUT_SPECS {
            let l = generate(spec);
            check_layout(&l, spec).unwrap();
            assert_eq!(generate(spec), l);
        }
    }
}
