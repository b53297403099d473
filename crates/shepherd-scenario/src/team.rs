//! Teams (issue 13): `[[dogs]]` (any number of dogs, each with its start and optionally its
//! speed, sensing radius and pinned role) or `[dog]` with `[team] size`, and the `[team]`
//! section (strategy and settings). The record types of a team's run are
//! `shepherd_flock::{DogRecord, DogRole}`; the strategies are crate shepherd-team's.

use crate::diagnostics::line_of;
use crate::schema::{PolicyKind, Scenario};
use crate::validate::Issue;
use crate::ScenarioError;
use serde::Deserialize;
use shepherd_flock::{unit, Vec2};
use shepherd_team::{BaseRule, DogProfile, PinnedRole, StrategyKind, TeamConfig, MAX_DOGS};
use std::ops::Range;
use toml::Spanned;

/// The default distance between the dogs of a `[dog]` + `[team] size` team.
pub const DEFAULT_TEAM_SPACING: f64 = 10.0;

/// Where a team's dogs start.
#[derive(Debug, Clone, PartialEq)]
pub enum TeamLayout {
    /// `[[dogs]]`: each dog's own start, in dog order.
    Listed(Vec<Vec2>),
    /// `[dog]` with `[team] size`: dog `k` starts `k·spacing` from the `[dog]` start (its
    /// `start`, or its `offset_from_flock` rule), across the line from that start to the goal
    /// (to the right looking at the goal), so dog 0 starts where the one dog would.
    Row {
        /// Distance between neighbouring dogs.
        spacing: f64,
    },
}

/// A scenario's team: the strategy's settings with one profile per dog, and the starts.
#[derive(Debug, Clone, PartialEq)]
pub struct TeamSpec {
    /// Strategy, stray rule (from the scenario's `policy`), settings and dog profiles.
    pub config: TeamConfig,
    /// Where the dogs start.
    pub layout: TeamLayout,
}

impl TeamSpec {
    /// The number of dogs.
    pub fn size(&self) -> usize {
        self.config.dogs.len()
    }
}

impl Scenario {
    /// The number of dogs: the team's, or 1.
    pub fn dog_count(&self) -> usize {
        self.team.as_ref().map_or(1, TeamSpec::size)
    }

    /// Where every dog starts when the flock spawned at `sheep` (dog 0 at
    /// [`dog_start_for`](Self::dog_start_for)).
    pub fn dog_starts_for(&self, sheep: &[Vec2]) -> Vec<Vec2> {
        let first = self.dog_start_for(sheep);
        match &self.team {
            None => vec![first],
            Some(TeamSpec {
                layout: TeamLayout::Listed(starts),
                ..
            }) => starts.clone(),
            Some(
                team @ TeamSpec {
                    layout: TeamLayout::Row { spacing },
                    ..
                },
            ) => {
                let across = row_direction(first, self.goal.center);
                (0..team.size())
                    .map(|k| first + across * (k as f64 * spacing))
                    .collect()
            }
        }
    }

    /// The same scenario with a team of `size` dogs under `strategy` (a `[dog]` scenario's
    /// row of dogs; a `[[dogs]]` team keeps its dogs and changes only the strategy).
    pub fn with_team(&self, strategy: StrategyKind, size: usize) -> Self {
        let mut s = self.clone();
        let base = base_rule(s.policy);
        let team = s.team.get_or_insert_with(|| TeamSpec {
            config: TeamConfig::new(strategy, size),
            layout: TeamLayout::Row {
                spacing: DEFAULT_TEAM_SPACING,
            },
        });
        team.config.strategy = strategy;
        team.config.base = base;
        if matches!(team.layout, TeamLayout::Row { .. }) {
            team.config.dogs.resize(size, DogProfile::default());
        }
        s
    }

    /// Checks the team: its settings ([`TeamConfig::validate`]), a reactive `policy`, and
    /// every start inside the field and outside the obstacles.
    pub(crate) fn check_team(&self) -> Result<(), Issue> {
        let Some(team) = &self.team else {
            return Ok(());
        };
        // The paper's planner for a team is the strategy `unswdst1`, and it alone plans with
        // `policy = "unswdst1"` (whose `[planner]` section it reads).
        let planner_team = team.config.strategy == StrategyKind::Unswdst1;
        if planner_team && self.policy != PolicyKind::Unswdst1 {
            return Err(Issue::new(
                "policy",
                format!(
                    "strategy \"unswdst1\" is the paper's planner for a team and needs \
                     policy = \"unswdst1\", got \"{}\"",
                    self.policy
                ),
                "set policy = \"unswdst1\" (its [planner] section sets the DE)",
            ));
        }
        if !planner_team && self.policy == PolicyKind::Unswdst1 {
            return Err(Issue::new(
                "team.strategy",
                format!(
                    "a team under policy = \"unswdst1\" is planned by strategy \"unswdst1\", \
                     got \"{}\"",
                    team.config.strategy
                ),
                "remove the strategy (it defaults to \"unswdst1\" under this policy), or use \
                 policy = \"unswdst\" or \"strombom\" for a reactive strategy",
            ));
        }
        if let Err(e) = team.config.validate() {
            let field = match (e.dog(), &team.layout) {
                (Some(d), TeamLayout::Listed(_)) => format!("dogs[{d}].{}", e.field()),
                (_, _) if e.field() == "dogs" => "team.size".to_string(),
                (_, _) => format!("team.{}", e.field()),
            };
            return Err(Issue::new(field, e.to_string(), fix_for(e.field())));
        }
        if let TeamLayout::Row { spacing } = team.layout {
            if !(0.0..=crate::MAX_COORD).contains(&spacing) {
                return Err(Issue::new(
                    "team.spacing",
                    format!(
                        "must be finite and in [0, {}], got {spacing}",
                        crate::MAX_COORD
                    ),
                    format!("e.g. spacing = {DEFAULT_TEAM_SPACING}"),
                ));
            }
        }
        let nominal = self.dog_starts_for(&[]);
        for (d, &p) in nominal.iter().enumerate() {
            let field = match team.layout {
                TeamLayout::Listed(_) => format!("dogs[{d}].start"),
                TeamLayout::Row { .. } => "team.spacing".to_string(),
            };
            if !p.is_finite() || !self.field.contains(p) {
                return Err(Issue::new(
                    field,
                    format!("dog {d} starts at ({}, {}), outside the field", p.x, p.y),
                    "move the dog into the field (or shorten the team's spacing)",
                ));
            }
            if let Some(i) = self.obstacles.iter().position(|o| o.contains(p)) {
                return Err(Issue::new(
                    field,
                    format!("dog {d} starts at ({}, {}), inside obstacle {i}", p.x, p.y),
                    "move the dog or the obstacle",
                ));
            }
        }
        Ok(())
    }
}

fn fix_for(field: &str) -> &'static str {
    match field {
        "speed" => "give a step length such as speed = 1.5, or remove it for the model's",
        "sensing_radius" => "give a radius such as sensing_radius = 65.0, or remove it",
        "role" => "remove the role, or use strategy = \"roster\" or \"matching_arc\"",
        "dogs" => "give 1 to 256 dogs",
        _ => "see the [team] keys in crates/shepherd-scenario/README.md",
    }
}

/// Right of the line from `start` to `goal` (x if they coincide).
fn row_direction(start: Vec2, goal: Vec2) -> Vec2 {
    let d = unit(goal - start);
    if d == Vec2::ZERO {
        Vec2::X
    } else {
        Vec2::new(d.y, -d.x)
    }
}

/// The stray rule of a team under `policy` (UNSWDST1's team, strategy `unswdst1`, collects
/// UNSWDST's strays, as the single-dog UNSWDST1 does in stage 2).
pub(crate) fn base_rule(policy: PolicyKind) -> BaseRule {
    match policy {
        PolicyKind::Strombom => BaseRule::Strombom,
        PolicyKind::Unswdst | PolicyKind::Unswdst1 => BaseRule::Unswdst,
    }
}

/// `[team]` as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FileTeam {
    strategy: Option<Spanned<StrategyKind>>,
    size: Option<Spanned<i64>>,
    spacing: Option<Spanned<f64>>,
    hysteresis_steps: Option<Spanned<i64>>,
    exclusion_radius: Option<Spanned<f64>>,
    arc_degrees: Option<Spanned<f64>>,
    herd_speed_fraction: Option<Spanned<f64>>,
    stage1: Option<Spanned<bool>>,
}

/// One `[[dogs]]` entry as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FileTeamDog {
    start: Spanned<[f64; 2]>,
    speed: Option<Spanned<f64>>,
    sensing_radius: Option<Spanned<f64>>,
    role: Option<Spanned<PinnedRole>>,
}

/// The spans a team's fields are reported at, and the team.
pub(crate) struct ReadTeam {
    pub(crate) team: TeamSpec,
    pub(crate) first_start: Option<Vec2>,
    pub(crate) spans: Vec<(String, Range<usize>)>,
}

/// Builds the team from `[team]` and `[[dogs]]` (either may be missing, not both).
pub(crate) fn read_team(
    text: &str,
    origin: &str,
    policy: PolicyKind,
    team: Option<&Spanned<FileTeam>>,
    dogs: Option<&Vec<Spanned<FileTeamDog>>>,
) -> Result<ReadTeam, ScenarioError> {
    let mut spans = Vec::new();
    // The default strategy: `unswdst1` under the paper's planner, else `independent`.
    let default = match policy {
        PolicyKind::Unswdst1 => StrategyKind::Unswdst1,
        PolicyKind::Strombom | PolicyKind::Unswdst => StrategyKind::Independent,
    };
    let mut config = TeamConfig::new(default, 1);
    config.base = base_rule(policy);
    let mut size = None;
    let mut spacing = DEFAULT_TEAM_SPACING;
    if let Some(t) = team {
        spans.push(("team".to_string(), t.span()));
        let t = t.get_ref();
        if let Some(s) = &t.strategy {
            spans.push(("team.strategy".into(), s.span()));
            config.strategy = *s.get_ref();
        }
        if let Some(s) = &t.size {
            spans.push(("team.size".into(), s.span()));
            let n = *s.get_ref();
            if !(1..=MAX_DOGS as i64).contains(&n) {
                return Err(ScenarioError::invalid(
                    origin,
                    Some(line_of(text, s.span().start)),
                    "team.size",
                    format!("must be in 1..={MAX_DOGS}, got {n}"),
                    format!("set size to 1..={MAX_DOGS}"),
                ));
            }
            size = Some((n as usize, s.span()));
        }
        if let Some(s) = &t.spacing {
            spans.push(("team.spacing".into(), s.span()));
            spacing = *s.get_ref();
        }
        if let Some(s) = &t.hysteresis_steps {
            spans.push(("team.hysteresis_steps".into(), s.span()));
            let h = *s.get_ref();
            config.hysteresis_steps = u32::try_from(h).map_err(|_| {
                ScenarioError::invalid(
                    origin,
                    Some(line_of(text, s.span().start)),
                    "team.hysteresis_steps",
                    format!(
                        "must be in 0..={}, got {h}",
                        shepherd_team::MAX_HYSTERESIS_STEPS
                    ),
                    "e.g. hysteresis_steps = 10",
                )
            })?;
        }
        for (key, value, slot) in [
            (
                "exclusion_radius",
                &t.exclusion_radius,
                &mut config.exclusion_radius,
            ),
            ("arc_degrees", &t.arc_degrees, &mut config.arc_degrees),
        ] {
            if let Some(v) = value {
                spans.push((format!("team.{key}"), v.span()));
                *slot = Some(*v.get_ref());
            }
        }
        if let Some(v) = &t.herd_speed_fraction {
            spans.push(("team.herd_speed_fraction".into(), v.span()));
            config.herd_speed_fraction = *v.get_ref();
        }
        if let Some(v) = &t.stage1 {
            spans.push(("team.stage1".into(), v.span()));
            config.stage1 = *v.get_ref();
        }
    }
    let (layout, first_start) = match dogs {
        Some(list) => {
            if let Some((_, span)) = size {
                return Err(ScenarioError::syntax(
                    origin,
                    Some(line_of(text, span.start)),
                    "team.size",
                    "a team listed as [[dogs]] has as many dogs as entries",
                    "remove size, or list the dogs in [dog] + size instead",
                ));
            }
            if list.is_empty() {
                return Err(ScenarioError::syntax(
                    origin,
                    None,
                    "dogs",
                    "an empty list of dogs",
                    "add a [[dogs]] entry with start = [x, y]",
                ));
            }
            let mut starts = Vec::with_capacity(list.len());
            config.dogs.clear();
            for (i, d) in list.iter().enumerate() {
                spans.push((format!("dogs[{i}]"), d.span()));
                let d = d.get_ref();
                spans.push((format!("dogs[{i}].start"), d.start.span()));
                let [x, y] = *d.start.get_ref();
                starts.push(Vec2::new(x, y));
                if let Some(s) = &d.speed {
                    spans.push((format!("dogs[{i}].speed"), s.span()));
                }
                if let Some(s) = &d.sensing_radius {
                    spans.push((format!("dogs[{i}].sensing_radius"), s.span()));
                }
                if let Some(s) = &d.role {
                    spans.push((format!("dogs[{i}].role"), s.span()));
                }
                config.dogs.push(DogProfile {
                    speed: d.speed.as_ref().map(|s| *s.get_ref()),
                    sensing_radius: d.sensing_radius.as_ref().map(|s| *s.get_ref()),
                    role: d.role.as_ref().map(|s| *s.get_ref()),
                });
            }
            let first = starts[0];
            (TeamLayout::Listed(starts), Some(first))
        }
        None => {
            let n = size.map_or(1, |s| s.0);
            config.dogs = vec![DogProfile::default(); n];
            (TeamLayout::Row { spacing }, None)
        }
    };
    Ok(ReadTeam {
        team: TeamSpec { config, layout },
        first_start,
        spans,
    })
}
