//! The robustness suite's layouts: a seeded generator of random obstacle fields on Table 2's
//! scene (field `[0, 200]²`, goal centre and dog start `(0, 0)`, goal radius 15, flock
//! spawned in `[60, 100]²`).
//!
//! Unlike the three Table-2 layouts (module [`crate::layout`]), which keep every gap wide
//! enough for the driven flock, these layouts are meant to find where the policies break:
//! gaps down to the dog's body, clusters, obstacles close to the goal. What they always keep
//! is a way through: the flock must be able to reach the goal, or a failure would measure the
//! layout, not the policy.
//!
//! # Rules (every class)
//! - an obstacle's boundary keeps [`SPAWN_GAP`] from the spawn box (no sheep starts inside or
//!   against an obstacle);
//! - it keeps [`GOAL_GAP`] from the goal circle (radius 15): the goal can be entered from
//!   anywhere a flock can come from, and its centre (the dog's start) is clear;
//! - its centre lies in `[−10, 210]²` ([`CENTRE_MIN`], [`CENTRE_MAX`]): it may overlap the
//!   field's edge, as in the 13-large layout;
//! - the dog's start `(0, 0)` is outside every obstacle grown by [`DOG_GAP`];
//! - **solvable**: [`shepherd_planning::exact_shortest_path`] finds a path from the spawn
//!   box's centre `(80, 80)` to the goal's centre that keeps [`CORRIDOR_CLEARANCE`] = 10 from
//!   every obstacle, i.e. a corridor at least 20 wide for the flock (about the width of a
//!   driven flock of 20: `f(20) ≈ 14.7`);
//! - two obstacles' boundaries keep the class's smallest gap ([`LayoutClass::min_gap`]).
//!
//! # Classes
//! The class cycles with the layout's index ([`LayoutClass::of_index`]), so any five
//! consecutive layouts cover all five:
//!
//! | class | obstacles | radius | gap between boundaries |
//! |---|---|---|---|
//! | [`Sparse`](LayoutClass::Sparse) | 8–20 | 5 or 10 | ≥ 5 (the original test) |
//! | [`Dense`](LayoutClass::Dense) | 20–35 | 2–12 | ≥ 1 (the dog's body); half of them placed 1–3 from another |
//! | [`Clustered`](LayoutClass::Clustered) | 2–4 clusters of 3–6 | 3–10 | 1–5 inside a cluster, ≥ 1 elsewhere |
//! | [`NearGoal`](LayoutClass::NearGoal) | 2–4 near the goal + 8–20 | 5 or 10 | ≥ 5; the near ones 2–10 from the goal circle, on the field's side of it |
//! | [`Mixed`](LayoutClass::Mixed) | 10–25 | 3–15 | ≥ 2 |
//!
//! # Generator
//! [`random_layout`]`(base_seed, index)` seeds a [`ChaCha8Rng`] with
//! [`run_seed`]`(base_seed, index)` (unrelated streams for neighbouring
//! indices and base seeds), draws the class's obstacle count, then places the obstacles one
//! by one: a candidate is drawn (a free centre half of the time within `[−10, 110]²`, the
//! quarter between the goal and the far side of the flock where obstacles are in the way, and
//! otherwise anywhere in `[−10, 210]²`; or next to an earlier obstacle at the class's tight
//! gap) and kept if it obeys every rule above **including solvability** with the obstacles
//! already placed. After [`PLACEMENT_ATTEMPTS`] rejected candidates the obstacle is dropped
//! (the layout has fewer than it drew: [`RandomLayout::wanted`] says how many it drew). So the
//! generator always ends, and every layout it returns obeys every rule.

use crate::layout::{box_distance, FIELD, GOAL_RADIUS, ORIGIN, SPAWN_MAX, SPAWN_MIN};
use crate::run_seed;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use shepherd_flock::{Circle, Vec2};
use shepherd_planning::exact_shortest_path;

/// An obstacle's boundary keeps at least this far from the spawn box `[60, 100]²`.
pub(crate) const SPAWN_GAP: f64 = 5.0;
/// An obstacle's boundary keeps at least this far from the goal circle (radius 15).
pub(crate) const GOAL_GAP: f64 = 2.0;
/// The dog's start is outside every obstacle grown by this much.
pub(crate) const DOG_GAP: f64 = 2.0;
/// Obstacle centres lie in `[CENTRE_MIN, CENTRE_MAX]²`.
pub(crate) const CENTRE_MIN: f64 = -10.0;
/// See [`CENTRE_MIN`].
pub(crate) const CENTRE_MAX: f64 = FIELD + 10.0;
/// The solvability check's clearance: the flock's corridor is at least twice this wide.
pub(crate) const CORRIDOR_CLEARANCE: f64 = 10.0;
/// The smallest gap between two obstacles of the dense and clustered classes: the dog's body
/// (the model's agents are points; 1 is the length unit of the model's ranges, the dog's
/// nominal size).
pub(crate) const DOG_BODY: f64 = 1.0;
/// Rejected candidates before an obstacle is dropped.
pub(crate) const PLACEMENT_ATTEMPTS: usize = 400;

/// Where the solvability check starts: the spawn box's centre.
pub(crate) fn spawn_centre() -> Vec2 {
    (SPAWN_MIN + SPAWN_MAX) / 2.0
}

/// The kind of a random layout; see the module docs for each class's numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LayoutClass {
    /// 8–20 obstacles of radius 5 or 10, at least 5 apart.
    Sparse,
    /// 20–35 obstacles of radius 2–12, gaps down to the dog's body.
    Dense,
    /// 2–4 tight clusters of 3–6 obstacles.
    Clustered,
    /// A sparse layout with 2–4 obstacles just outside the goal.
    NearGoal,
    /// 10–25 obstacles of radius 3–15, at least 2 apart.
    Mixed,
}

impl LayoutClass {
    /// Every class, in the order the indices cycle through.
    pub const ALL: [LayoutClass; 5] = [
        LayoutClass::Sparse,
        LayoutClass::Dense,
        LayoutClass::Clustered,
        LayoutClass::NearGoal,
        LayoutClass::Mixed,
    ];

    /// The class of layout `index`: `ALL[index % 5]`.
    pub fn of_index(index: usize) -> Self {
        Self::ALL[index % Self::ALL.len()]
    }

    /// The name used in tables and files (`sparse`, `dense`, `clustered`, `near_goal`,
    /// `mixed`).
    pub fn as_str(&self) -> &'static str {
        match self {
            LayoutClass::Sparse => "sparse",
            LayoutClass::Dense => "dense",
            LayoutClass::Clustered => "clustered",
            LayoutClass::NearGoal => "near_goal",
            LayoutClass::Mixed => "mixed",
        }
    }

    /// The smallest gap between two obstacles' boundaries.
    pub fn min_gap(&self) -> f64 {
        match self {
            LayoutClass::Sparse | LayoutClass::NearGoal => 5.0,
            LayoutClass::Dense | LayoutClass::Clustered => DOG_BODY,
            LayoutClass::Mixed => 2.0,
        }
    }

    /// The range of obstacle radii (inclusive).
    pub fn radius_range(&self) -> (f64, f64) {
        match self {
            LayoutClass::Sparse | LayoutClass::NearGoal => (5.0, 10.0),
            LayoutClass::Dense => (2.0, 12.0),
            LayoutClass::Clustered => (3.0, 10.0),
            LayoutClass::Mixed => (3.0, 15.0),
        }
    }

    /// The most obstacles a layout of this class draws.
    pub fn max_count(&self) -> usize {
        match self {
            LayoutClass::Sparse => 20,
            LayoutClass::Dense => 35,
            LayoutClass::Clustered => 4 * 6,
            LayoutClass::NearGoal => 4 + 20,
            LayoutClass::Mixed => 25,
        }
    }
}

impl std::fmt::Display for LayoutClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One generated layout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RandomLayout {
    /// Its index in the suite.
    pub index: usize,
    /// The seed its generator ran from (`run_seed(base_seed, index)`).
    pub seed: u64,
    /// `NN-class`, e.g. `07-clustered`.
    pub name: String,
    /// Its class.
    pub class: LayoutClass,
    /// How many obstacles the generator drew (more than `obstacles.len()` when some could not
    /// be placed within `PLACEMENT_ATTEMPTS`).
    pub wanted: usize,
    /// The obstacles.
    pub obstacles: Vec<Circle>,
}

impl RandomLayout {
    /// The obstacles whose boundary is within 10 of the goal circle (the near-goal class's
    /// extra obstacles, and any other that landed there).
    pub fn near_goal(&self) -> usize {
        self.obstacles
            .iter()
            .filter(|o| o.center.length() - o.radius - GOAL_RADIUS <= 10.0)
            .count()
    }
}

/// Layout `index` of the suite with base seed `base_seed`; see the module docs for the rules.
/// Deterministic: the same arguments give the same layout, bit for bit.
pub fn random_layout(base_seed: u64, index: usize) -> RandomLayout {
    let class = LayoutClass::of_index(index);
    let seed = run_seed(base_seed, index);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut placer = Placer {
        rng: &mut rng,
        class,
        placed: Vec::new(),
        wanted: 0,
    };
    match class {
        LayoutClass::Sparse => {
            let k = placer.rng.random_range(8..=20);
            placer.free(k, Radius::FiveOrTen);
        }
        LayoutClass::Dense => {
            let k = placer.rng.random_range(20..=35);
            for _ in 0..k {
                // Half of them against an earlier one: gaps of 1–3, down to the dog's body.
                let tight = !placer.placed.is_empty() && placer.rng.random_bool(0.5);
                let how = if tight {
                    Place::Beside(None, DOG_BODY, 3.0)
                } else {
                    Place::Free
                };
                placer.one(Radius::Range(2.0, 12.0), how);
            }
        }
        LayoutClass::Clustered => {
            let clusters = placer.rng.random_range(2..=4);
            for _ in 0..clusters {
                let size = placer.rng.random_range(3..=6);
                let first = placer.placed.len();
                // The cluster's first member is a free obstacle; the others each sit 1–5 from
                // an earlier member of the same cluster.
                placer.one(Radius::Range(3.0, 10.0), Place::Free);
                if placer.placed.len() == first {
                    placer.wanted += size - 1;
                    continue;
                }
                for _ in 1..size {
                    let members = first..placer.placed.len();
                    placer.one(
                        Radius::Range(3.0, 10.0),
                        Place::Beside(Some(members), DOG_BODY, 5.0),
                    );
                }
            }
        }
        LayoutClass::NearGoal => {
            // The near ones first, while there is room for them.
            let near = placer.rng.random_range(2..=4);
            for _ in 0..near {
                placer.one(Radius::FiveOrTen, Place::NearGoal);
            }
            let k = placer.rng.random_range(8..=20);
            placer.free(k, Radius::FiveOrTen);
        }
        LayoutClass::Mixed => {
            let k = placer.rng.random_range(10..=25);
            placer.free(k, Radius::Range(3.0, 15.0));
        }
    }
    let (wanted, obstacles) = (placer.wanted, placer.placed);
    RandomLayout {
        index,
        seed,
        name: format!("{index:02}-{class}"),
        class,
        wanted,
        obstacles,
    }
}

/// The first `count` layouts of the suite with base seed `base_seed`.
pub fn random_layouts(base_seed: u64, count: usize) -> Vec<RandomLayout> {
    (0..count).map(|i| random_layout(base_seed, i)).collect()
}

#[derive(Clone, Copy)]
enum Radius {
    FiveOrTen,
    Range(f64, f64),
}

enum Place {
    /// Anywhere (half of the draws in the quarter between goal and flock).
    Free,
    /// Beside a random obstacle among these (all placed ones if `None`), its boundary a gap
    /// drawn from `lo..hi` away.
    Beside(Option<std::ops::Range<usize>>, f64, f64),
    /// Boundary 2–10 from the goal circle, on the field's side of the goal.
    NearGoal,
}

struct Placer<'a> {
    rng: &'a mut ChaCha8Rng,
    class: LayoutClass,
    placed: Vec<Circle>,
    wanted: usize,
}

impl Placer<'_> {
    fn free(&mut self, count: usize, radius: Radius) {
        for _ in 0..count {
            self.one(radius, Place::Free);
        }
    }

    /// Draws candidates until one obeys every rule (kept) or [`PLACEMENT_ATTEMPTS`] failed
    /// (dropped).
    fn one(&mut self, radius: Radius, how: Place) {
        self.wanted += 1;
        for _ in 0..PLACEMENT_ATTEMPTS {
            let r = match radius {
                Radius::FiveOrTen => {
                    if self.rng.random_bool(0.5) {
                        5.0
                    } else {
                        10.0
                    }
                }
                Radius::Range(lo, hi) => self.rng.random_range(lo..=hi),
            };
            let center = match &how {
                Place::Free => {
                    let hi = if self.rng.random_bool(0.5) {
                        110.0
                    } else {
                        CENTRE_MAX
                    };
                    Vec2::new(
                        self.rng.random_range(CENTRE_MIN..hi),
                        self.rng.random_range(CENTRE_MIN..hi),
                    )
                }
                Place::Beside(among, lo, hi) => {
                    let among = among.clone().unwrap_or(0..self.placed.len());
                    let o = self.placed[self.rng.random_range(among)];
                    let gap = self.rng.random_range(*lo..*hi);
                    let angle = self.rng.random_range(0.0..std::f64::consts::TAU);
                    o.center + Vec2::from_angle(angle) * (o.radius + gap + r)
                }
                Place::NearGoal => {
                    let gap = self.rng.random_range(2.0..=10.0);
                    let angle = self.rng.random_range(-15f64..=105.0).to_radians();
                    ORIGIN + Vec2::from_angle(angle) * (GOAL_RADIUS + gap + r)
                }
            };
            let c = Circle::new(center, r);
            if check_obstacle(c, &self.placed, self.class.min_gap()).is_ok() {
                self.placed.push(c);
                if solvable(&self.placed) {
                    return;
                }
                self.placed.pop();
            }
        }
    }
}

/// Whether obstacle `c` obeys the rules of every class (spawn box, goal, centre box, dog
/// start) and keeps `min_gap` from each of `others`.
///
/// # Errors
/// The first rule `c` breaks, in words.
pub(crate) fn check_obstacle(c: Circle, others: &[Circle], min_gap: f64) -> Result<(), String> {
    let (p, r) = (c.center, c.radius);
    if !(p.x >= CENTRE_MIN && p.x <= CENTRE_MAX && p.y >= CENTRE_MIN && p.y <= CENTRE_MAX) {
        return Err(format!(
            "{c:?}: centre outside [{CENTRE_MIN}, {CENTRE_MAX}]²"
        ));
    }
    if box_distance(p) - r < SPAWN_GAP {
        return Err(format!("{c:?}: within {SPAWN_GAP} of the spawn box"));
    }
    if p.distance(ORIGIN) - r < GOAL_RADIUS + GOAL_GAP {
        return Err(format!("{c:?}: within {GOAL_GAP} of the goal circle"));
    }
    if p.distance(ORIGIN) < r + DOG_GAP {
        return Err(format!("{c:?}: the dog's start is within {DOG_GAP}"));
    }
    for o in others {
        let gap = p.distance(o.center) - r - o.radius;
        if gap < min_gap {
            return Err(format!("{c:?} and {o:?}: gap {gap:.3} < {min_gap}"));
        }
    }
    Ok(())
}

/// Whether a flock can get from the spawn box's centre to the goal's centre keeping
/// [`CORRIDOR_CLEARANCE`] from every obstacle.
pub(crate) fn solvable(obstacles: &[Circle]) -> bool {
    exact_shortest_path(spawn_centre(), ORIGIN, obstacles, CORRIDOR_CLEARANCE).is_ok()
}

/// Every rule of the layout's class, for a whole layout: the per-obstacle rules
/// ([`check_obstacle`]), the radii and count of its class, and solvability.
///
/// # Errors
/// The first rule the layout breaks, in words.
#[cfg(test)]
pub(crate) fn check_random_layout(l: &RandomLayout) -> Result<(), String> {
    let class = l.class;
    if class != LayoutClass::of_index(l.index) {
        return Err(format!("{}: class {class} for index {}", l.name, l.index));
    }
    if l.obstacles.len() > l.wanted || l.wanted > class.max_count() {
        return Err(format!(
            "{}: {} obstacles of {} drawn (at most {})",
            l.name,
            l.obstacles.len(),
            l.wanted,
            class.max_count()
        ));
    }
    let (lo, hi) = class.radius_range();
    for (i, o) in l.obstacles.iter().enumerate() {
        let five_or_ten = matches!(class, LayoutClass::Sparse | LayoutClass::NearGoal);
        let ok = if five_or_ten {
            o.radius.to_bits() == 5f64.to_bits() || o.radius.to_bits() == 10f64.to_bits()
        } else {
            o.radius >= lo && o.radius <= hi
        };
        if !ok {
            return Err(format!("{}: obstacle {i} has radius {}", l.name, o.radius));
        }
        check_obstacle(*o, &l.obstacles[..i], class.min_gap())
            .map_err(|e| format!("{}: obstacle {i}: {e}", l.name))?;
    }
    if !solvable(&l.obstacles) {
        return Err(format!(
            "{}: no corridor {} wide from the flock to the goal",
            l.name,
            2.0 * CORRIDOR_CLEARANCE
        ));
    }
    Ok(())
}
