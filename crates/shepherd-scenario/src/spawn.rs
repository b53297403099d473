//! The flock's spawn pattern (`[flock] spawn = ...`): [`SpawnPattern`], its keys in a file,
//! its checks, and the region its sheep can start in.

use crate::diagnostics::line_of;
use crate::schema::{FieldSpec, FlockSpec, Scenario, MAX_COORD, MAX_SHEEP};
use crate::validate::Issue;
use crate::ScenarioError;
use serde::Deserialize;
use shepherd_flock::{Circle, Vec2};
use toml::Spanned;

/// Clusters when `spawn = "clusters"` gives no `clusters`.
pub const DEFAULT_CLUSTERS: usize = 4;
/// A cluster's radius when `spawn = "clusters"` gives no `cluster_radius`.
pub const DEFAULT_CLUSTER_RADIUS: f64 = 10.0;

/// Where the sheep start (`[flock] spawn`). Every pattern keeps the sheep inside the field's
/// extent and outside the obstacles, and draws from the run's spawn stream.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum SpawnPattern {
    /// `"uniform"` (the default): uniform in `[spawn_min, spawn_max]`
    /// (`shepherd_flock::spawn_uniform`).
    #[default]
    Uniform,
    /// `"clusters"`: `count` clusters (`clusters`, default [`DEFAULT_CLUSTERS`]) whose centres
    /// are uniform in `[spawn_min, spawn_max]`, each sheep uniform in the disc of `radius`
    /// (`cluster_radius`, default [`DEFAULT_CLUSTER_RADIUS`]) round its cluster's centre,
    /// sheep `i` in cluster `i mod count` (`shepherd_flock::spawn_clusters`).
    Clusters {
        /// Number of clusters.
        count: usize,
        /// Radius of each cluster.
        radius: f64,
    },
    /// `"field"`: uniform over the field's whole extent `[field.min, field.max]`.
    Field,
    /// `"line"`: evenly along the segment `from → to` (`line_from`, `line_to`; default the
    /// spawn rectangle's diagonal from `[spawn_min.x, spawn_max.y]` to `[spawn_max.x,
    /// spawn_min.y]`), each moved by a point uniform in the disc of `jitter` (`line_jitter`,
    /// default 0) (`shepherd_flock::spawn_line`).
    Line {
        /// One end.
        from: Vec2,
        /// The other end.
        to: Vec2,
        /// Radius of each sheep's random offset from its place on the line.
        jitter: f64,
    },
}

impl SpawnPattern {
    /// The name used in files.
    pub fn as_str(&self) -> &'static str {
        match self {
            SpawnPattern::Uniform => "uniform",
            SpawnPattern::Clusters { .. } => "clusters",
            SpawnPattern::Field => "field",
            SpawnPattern::Line { .. } => "line",
        }
    }
}

/// The pattern's name as written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum PatternName {
    Uniform,
    Clusters,
    Field,
    Line,
}

/// The `[flock]` keys of the pattern as written, each with its span.
pub(crate) struct PatternKeys<'a> {
    pub(crate) spawn: Option<&'a Spanned<PatternName>>,
    pub(crate) clusters: Option<&'a Spanned<i64>>,
    pub(crate) cluster_radius: Option<&'a Spanned<f64>>,
    pub(crate) line_from: Option<(Vec2, std::ops::Range<usize>)>,
    pub(crate) line_to: Option<(Vec2, std::ops::Range<usize>)>,
    pub(crate) line_jitter: Option<&'a Spanned<f64>>,
}

impl PatternKeys<'_> {
    /// The pattern, its defaults filled in from the spawn rectangle; a key the pattern does
    /// not read is an error at its line.
    pub(crate) fn pattern(
        &self,
        text: &str,
        origin: &str,
        spawn_min: Vec2,
        spawn_max: Vec2,
    ) -> Result<SpawnPattern, ScenarioError> {
        let name = self.spawn.map_or(PatternName::Uniform, |s| *s.get_ref());
        let foreign = [
            (
                "clusters",
                self.clusters.map(Spanned::span),
                PatternName::Clusters,
            ),
            (
                "cluster_radius",
                self.cluster_radius.map(Spanned::span),
                PatternName::Clusters,
            ),
            (
                "line_from",
                self.line_from.clone().map(|p| p.1),
                PatternName::Line,
            ),
            (
                "line_to",
                self.line_to.clone().map(|p| p.1),
                PatternName::Line,
            ),
            (
                "line_jitter",
                self.line_jitter.map(Spanned::span),
                PatternName::Line,
            ),
        ];
        for (key, span, reader) in foreign {
            if let Some(span) = span.filter(|_| reader != name) {
                let wants = if reader == PatternName::Clusters {
                    "clusters"
                } else {
                    "line"
                };
                return Err(ScenarioError::syntax(
                    origin,
                    Some(line_of(text, span.start)),
                    format!("flock.{key}"),
                    format!("`{key}` is read only by spawn = \"{wants}\""),
                    format!("remove it, or set spawn = \"{wants}\""),
                ));
            }
        }
        Ok(match name {
            PatternName::Uniform => SpawnPattern::Uniform,
            PatternName::Field => SpawnPattern::Field,
            PatternName::Clusters => SpawnPattern::Clusters {
                // A negative count is caught by `validate` as 0 is.
                count: self
                    .clusters
                    .map_or(DEFAULT_CLUSTERS, |c| (*c.get_ref()).max(0) as usize),
                radius: self
                    .cluster_radius
                    .map_or(DEFAULT_CLUSTER_RADIUS, |r| *r.get_ref()),
            },
            PatternName::Line => SpawnPattern::Line {
                from: self
                    .line_from
                    .as_ref()
                    .map_or(Vec2::new(spawn_min.x, spawn_max.y), |p| p.0),
                to: self
                    .line_to
                    .as_ref()
                    .map_or(Vec2::new(spawn_max.x, spawn_min.y), |p| p.0),
                jitter: self.line_jitter.map_or(0.0, |j| *j.get_ref()),
            },
        })
    }
}

impl FlockSpec {
    /// The rectangle every sheep of this flock starts in: the spawn rectangle (uniform), that
    /// grown by the cluster radius (clusters), the field (field), the line's bounding box grown
    /// by its jitter (line); each clipped to the field's extent.
    pub fn spawn_extent(&self, field: &FieldSpec) -> (Vec2, Vec2) {
        let (lo, hi) = match self.spawn {
            SpawnPattern::Uniform => (self.spawn_min, self.spawn_max),
            SpawnPattern::Clusters { radius, .. } => {
                (self.spawn_min - radius, self.spawn_max + radius)
            }
            SpawnPattern::Field => (field.min, field.max),
            SpawnPattern::Line { from, to, jitter } => {
                (from.min(to) - jitter, from.max(to) + jitter)
            }
        };
        (lo.max(field.min), hi.min(field.max))
    }

    /// Sheep `i`'s place on the line of a `Line` pattern (before its jitter).
    pub(crate) fn line_place(from: Vec2, to: Vec2, i: usize, n: usize) -> Vec2 {
        from + (to - from) * ((i as f64 + 0.5) / n as f64)
    }
}

impl Scenario {
    /// The spawn pattern's own checks; the spawn rectangle's are `validate`'s.
    pub(crate) fn check_spawn_pattern(&self) -> Result<(), Issue> {
        let f = &self.field;
        match self.flock.spawn {
            SpawnPattern::Uniform | SpawnPattern::Field => Ok(()),
            SpawnPattern::Clusters { count, radius } => {
                if count == 0 || count > MAX_SHEEP {
                    return Err(Issue::new(
                        "flock.clusters",
                        format!("must be in 1..={MAX_SHEEP}, got {count}"),
                        format!("set clusters = {DEFAULT_CLUSTERS}, or another count ≥ 1"),
                    ));
                }
                if !(radius.is_finite() && radius > 0.0 && radius <= MAX_COORD) {
                    return Err(Issue::new(
                        "flock.cluster_radius",
                        format!("must be positive and at most {MAX_COORD}, got {radius}"),
                        format!("set cluster_radius = {DEFAULT_CLUSTER_RADIUS:?}"),
                    ));
                }
                Ok(())
            }
            SpawnPattern::Line { from, to, jitter } => {
                for (key, p) in [("flock.line_from", from), ("flock.line_to", to)] {
                    if !(p.is_finite() && f.contains(p)) {
                        return Err(Issue::new(
                            key,
                            format!(
                                "[{}, {}] is not a point of the field [{}, {}]..[{}, {}]",
                                p.x, p.y, f.min.x, f.min.y, f.max.x, f.max.y
                            ),
                            "put both ends of the line in the field",
                        ));
                    }
                }
                if !(jitter.is_finite() && (0.0..=MAX_COORD).contains(&jitter)) {
                    return Err(Issue::new(
                        "flock.line_jitter",
                        format!("must be in 0..={MAX_COORD}, got {jitter}"),
                        "set line_jitter = 0.0 (evenly on the line) or more",
                    ));
                }
                let n = self.flock.n;
                for i in 0..n {
                    let p = FlockSpec::line_place(from, to, i, n);
                    if let Some(k) = self.obstacles.iter().position(|o| o.contains(p)) {
                        return Err(Issue::new(
                            "flock.line_from",
                            format!(
                                "sheep {i}'s place on the line, [{}, {}], is inside obstacles[{k}]",
                                p.x, p.y
                            ),
                            "move the line off the obstacles",
                        ));
                    }
                }
                Ok(())
            }
        }
    }

    /// The rectangle the spawner draws in must be at least 1 % free of obstacles (on a 64 × 64
    /// grid of points), the same test for every run: the spawner draws uniformly and rejects
    /// points inside obstacles, with a budget of 1000 tries per sheep, so a region almost
    /// covered would make some runs fail to start, and `validate` would accept a file that
    /// `run` rejects. The rectangle: the spawn rectangle (uniform; the clusters' centres), the
    /// field (field); a line's places are checked one by one instead.
    pub(crate) fn check_spawn_room(&self) -> Result<(), Issue> {
        const G: usize = 64;
        let fl = &self.flock;
        let (lo, hi) = match fl.spawn {
            SpawnPattern::Uniform | SpawnPattern::Clusters { .. } => (fl.spawn_min, fl.spawn_max),
            SpawnPattern::Field => (self.field.min, self.field.max),
            SpawnPattern::Line { .. } => return Ok(()),
        };
        if self.obstacles.is_empty() {
            return Ok(());
        }
        let mut covered_by = vec![0usize; self.obstacles.len()];
        let mut free = 0;
        for j in 0..G {
            for i in 0..G {
                let u = Vec2::new((i as f64 + 0.5) / G as f64, (j as f64 + 0.5) / G as f64);
                let p = lo + (hi - lo) * u;
                match self.obstacles.iter().position(|o: &Circle| o.contains(p)) {
                    Some(k) => covered_by[k] += 1,
                    None => free += 1,
                }
            }
        }
        if free * 100 >= G * G {
            return Ok(());
        }
        let worst = (0..covered_by.len())
            .max_by_key(|&k| covered_by[k])
            .unwrap_or(0);
        Err(Issue::new(
            format!("obstacles[{worst}].center"),
            format!(
                "obstacles cover {:.1} % of the spawn region [{}, {}]..[{}, {}] (this one {:.1} %); at least 1 % must be free",
                100.0 * (G * G - free) as f64 / (G * G) as f64,
                lo.x, lo.y, hi.x, hi.y,
                100.0 * covered_by[worst] as f64 / (G * G) as f64
            ),
            "move or shrink the obstacle, or move the spawn region",
        ))
    }
}
