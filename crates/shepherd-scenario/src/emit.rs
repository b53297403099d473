//! [`Scenario::to_toml_string`]: a scenario as a file that reads back to an equal scenario.

use crate::schema::{FieldKind, FlockSpec, PolicyKind, Scenario};
use crate::spawn::SpawnPattern;
use crate::team::{TeamLayout, TeamSpec};
use serde::Serialize;
use shepherd_flock::{ModelKind, ModelParams, SuccessCriterion, Vec2};
use shepherd_planning::{NavigationConfig, Unswdst1Config};
use shepherd_team::{PinnedRole, StrategyKind};
use std::fmt::Write as _;

impl Scenario {
    /// The scenario as a TOML file that [`Scenario::from_toml_str`] reads back to an equal
    /// scenario. Only model parameters that differ from the defaults are written.
    pub fn to_toml_string(&self) -> String {
        let kind = self.model.kind;
        let defaults = toml::Value::try_from(ModelParams::for_kind(kind)).ok();
        let ours = toml::Value::try_from(self.model.clone()).ok();
        let mut model = toml::Table::new();
        if let (Some(toml::Value::Table(d)), Some(toml::Value::Table(o))) = (defaults, ours) {
            let keys = ModelParams::keys(kind);
            for (k, v) in o {
                // `kind` is written whenever it is not the default; so is every key the kind
                // reads that differs from the kind's default.
                let differs = d.get(&k) != Some(&v) || k == "kind" && kind != ModelKind::Strombom;
                if keys.contains(&k.as_str()) && differs {
                    model.insert(k, v);
                }
            }
        }
        let file = OutFile {
            name: &self.name,
            description: &self.description,
            runs: self.runs,
            seed: self.seed,
            policy: self.policy,
            field: OutField {
                kind: self.field.kind,
                min: arr(self.field.min),
                max: arr(self.field.max),
            },
            goal: OutGoal {
                center: arr(self.goal.center),
                radius: match self.goal.radius_rule {
                    Some(rule) => toml::Value::String(rule.as_str().into()),
                    None => toml::Value::Float(self.goal.radius),
                },
                criterion: self.goal.criterion,
                max_steps: self.goal.max_steps,
            },
            flock: out_flock(&self.flock),
            dog: match (&self.team, self.dog_offset_from_flock) {
                (
                    Some(TeamSpec {
                        layout: TeamLayout::Listed(_),
                        ..
                    }),
                    _,
                ) => None,
                (_, None) => Some(OutDog {
                    start: Some(arr(self.dog_start)),
                    offset_from_flock: None,
                }),
                (_, Some(off)) => Some(OutDog {
                    start: None,
                    offset_from_flock: Some(arr(off)),
                }),
            },
            team: self.team.as_ref().map(out_team),
            dogs: match &self.team {
                Some(TeamSpec {
                    layout: TeamLayout::Listed(starts),
                    config,
                }) => starts
                    .iter()
                    .zip(&config.dogs)
                    .map(|(&p, d)| OutTeamDog {
                        start: arr(p),
                        speed: d.speed,
                        sensing_radius: d.sensing_radius,
                        role: d.role,
                    })
                    .collect(),
                _ => Vec::new(),
            },
            planner: self.planner.clone(),
            navigation: self.navigation.clone(),
            obstacles: self
                .obstacles
                .iter()
                .map(|o| OutObstacle {
                    center: arr(o.center),
                    radius: o.radius,
                })
                .collect(),
        };
        let mut text =
            toml::to_string(&file).unwrap_or_else(|e| format!("# cannot serialise: {e}\n"));
        // `[model]` by hand, each value inline (`neighbours = { count = 5 }`), so that the
        // section stays one block of `key = value` lines (the reader takes a
        // `[model.neighbours]` sub-table too; tested).
        if !model.is_empty() {
            text.push_str("\n[model]\n");
            for (k, v) in &model {
                let _ = writeln!(text, "{k} = {v}");
            }
        }
        text
    }
}

#[derive(Serialize)]
struct OutFile<'a> {
    name: &'a str,
    description: &'a str,
    runs: usize,
    seed: u64,
    policy: PolicyKind,
    field: OutField,
    goal: OutGoal,
    flock: OutFlock,
    #[serde(skip_serializing_if = "Option::is_none")]
    dog: Option<OutDog>,
    #[serde(skip_serializing_if = "Option::is_none")]
    team: Option<OutTeam>,
    planner: Unswdst1Config,
    #[serde(skip_serializing_if = "Option::is_none")]
    navigation: Option<NavigationConfig>,
    obstacles: Vec<OutObstacle>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    dogs: Vec<OutTeamDog>,
}

#[derive(Serialize)]
struct OutTeam {
    strategy: StrategyKind,
    #[serde(skip_serializing_if = "Option::is_none")]
    size: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    spacing: Option<f64>,
    hysteresis_steps: u32,
    #[serde(skip_serializing_if = "Option::is_none")]
    exclusion_radius: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    arc_degrees: Option<f64>,
    herd_speed_fraction: f64,
    stage1: bool,
}

fn out_team(t: &TeamSpec) -> OutTeam {
    let c = &t.config;
    let (size, spacing) = match t.layout {
        TeamLayout::Listed(_) => (None, None),
        TeamLayout::Row { spacing } => (Some(c.dogs.len()), Some(spacing)),
    };
    OutTeam {
        strategy: c.strategy,
        size,
        spacing,
        hysteresis_steps: c.hysteresis_steps,
        exclusion_radius: c.exclusion_radius,
        arc_degrees: c.arc_degrees,
        herd_speed_fraction: c.herd_speed_fraction,
        stage1: c.stage1,
    }
}

#[derive(Serialize)]
struct OutTeamDog {
    start: [f64; 2],
    #[serde(skip_serializing_if = "Option::is_none")]
    speed: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    sensing_radius: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    role: Option<PinnedRole>,
}

#[derive(Serialize)]
struct OutField {
    kind: FieldKind,
    min: [f64; 2],
    max: [f64; 2],
}

#[derive(Serialize)]
struct OutGoal {
    center: [f64; 2],
    radius: toml::Value,
    criterion: SuccessCriterion,
    #[serde(skip_serializing_if = "Option::is_none")]
    max_steps: Option<u64>,
}

/// The uniform pattern writes no `spawn` key, so a file of before the patterns is written
/// as it was.
#[derive(Serialize)]
struct OutFlock {
    n: usize,
    spawn_min: [f64; 2],
    spawn_max: [f64; 2],
    #[serde(skip_serializing_if = "Option::is_none")]
    spawn: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    clusters: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    cluster_radius: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    line_from: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    line_to: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    line_jitter: Option<f64>,
}

fn out_flock(f: &FlockSpec) -> OutFlock {
    let mut out = OutFlock {
        n: f.n,
        spawn_min: arr(f.spawn_min),
        spawn_max: arr(f.spawn_max),
        spawn: (f.spawn != SpawnPattern::Uniform).then(|| f.spawn.as_str()),
        clusters: None,
        cluster_radius: None,
        line_from: None,
        line_to: None,
        line_jitter: None,
    };
    match f.spawn {
        SpawnPattern::Uniform | SpawnPattern::Field => {}
        SpawnPattern::Clusters { count, radius } => {
            out.clusters = Some(count);
            out.cluster_radius = Some(radius);
        }
        SpawnPattern::Line { from, to, jitter } => {
            out.line_from = Some(arr(from));
            out.line_to = Some(arr(to));
            out.line_jitter = Some(jitter);
        }
    }
    out
}

#[derive(Serialize)]
struct OutDog {
    #[serde(skip_serializing_if = "Option::is_none")]
    start: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    offset_from_flock: Option<[f64; 2]>,
}

#[derive(Serialize)]
struct OutObstacle {
    center: [f64; 2],
    radius: f64,
}

fn arr(p: Vec2) -> [f64; 2] {
    [p.x, p.y]
}
