//! The planner alone on a scenario's initial state (`shepherd plan`): the DE path of stage 1
//! or 2 as the UNSWDST1 policy would plan it, with shepherd-planning's exact optimum beside it.

use crate::figures::{entry, FIELD_WIDTH_PX};
use crate::render::{extent, Palette, SvgCanvas, Swatch};
use crate::runner::initial_setup;
use crate::tables::{aligned, column_widths, ExperimentError};
use rand::SeedableRng;
use shepherd_flock::{ChaCha8Rng, Circle, Simulation, Vec2};
use shepherd_planning::{
    exact_shortest_path, other_side, ExactError, ExactPath, PlanReport, PlanStage, Unswdst1Policy,
};
use shepherd_scenario::Scenario;

/// A stage-1 or stage-2 plan on a scenario's initial state, and the exact optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct InitialPlan {
    /// Which stage.
    pub stage: PlanStage,
    /// The step of the run at which it was planned (0 unless stage 1 waited for the dog to
    /// leave the flock).
    pub step: u64,
    /// Start of the path (stage 1: the dog; stage 2: the GCM).
    pub start: Vec2,
    /// End of the path (stage 1: the driving point; stage 2: the goal).
    pub target: Vec2,
    /// The circles the path must avoid, as the DE saw them (stage 1: the sheep's safety
    /// circles, then the obstacles inflated by the policy's clearance; stage 2: the obstacles).
    pub circles: Vec<Circle>,
    /// The clearance kept from every circle (stage 1: 0; stage 2: the flock radius).
    pub offset: f64,
    /// The sheep when it was planned.
    pub sheep: Vec<Vec2>,
    /// The DE's result.
    pub report: PlanReport,
    /// The exact shortest path among the same circles with the same clearance.
    pub exact: Result<ExactPath, ExactError>,
}

impl InitialPlan {
    /// DE length / exact length, when the exact optimum exists.
    pub fn ratio(&self) -> Option<f64> {
        self.exact
            .as_ref()
            .ok()
            .map(|e| self.report.length / e.length)
    }

    /// The circles (indices into [`circles`](Self::circles)) the DE's path goes round on
    /// another side than the exact optimum (`shepherd_planning::other_side`), when the
    /// optimum exists: empty when both are in the same homotopy class, so a ratio well above
    /// 1 with a non-empty list is a detour round the wrong side, not a slack path.
    pub fn other_side(&self) -> Option<Vec<usize>> {
        let exact = self.exact.as_ref().ok()?;
        let step = (0.5 * exact.length / self.report.samples.len().max(1) as f64).max(1e-6);
        Some(other_side(
            &self.report.samples,
            &exact.polyline(step),
            &self.circles,
        ))
    }

    /// The stage as a number (1 or 2).
    pub fn stage_number(&self) -> u8 {
        match self.stage {
            PlanStage::Stage1 => 1,
            PlanStage::Stage2 => 2,
        }
    }

    /// An SVG of the plan: the scenario's obstacles, the circles the path avoids, the sheep,
    /// the DE path (orange, with its way-points) and the exact optimum (dashed green).
    pub fn to_svg(&self, scenario: &Scenario, title: &str) -> String {
        self.canvas(scenario, title).finish()
    }

    pub(crate) fn canvas(&self, scenario: &Scenario, title: &str) -> SvgCanvas {
        let exact_line = self.exact.as_ref().map(|e| e.polyline(1.0)).ok();
        let points = [
            scenario.field.min,
            scenario.field.max,
            self.start,
            self.target,
        ]
        .into_iter()
        .chain(self.sheep.iter().copied())
        .chain(self.report.samples.iter().copied())
        .chain(self.report.waypoints.iter().copied())
        .chain(exact_line.iter().flatten().copied());
        let circles = self
            .circles
            .iter()
            .map(|k| Circle::new(k.center, k.radius + self.offset))
            .chain(scenario.obstacles.iter().copied())
            .chain([scenario.goal.region()]);
        let (min, max) = extent(points, circles, 0.02);
        let mut c = SvgCanvas::new(min, max, FIELD_WIDTH_PX);
        c.title(title);
        c.frame();
        let f = &scenario.field;
        c.rectangle(f.min, f.max, "#444", 0.6, 0.6);
        for o in &scenario.obstacles {
            c.circle(*o, Palette::OBSTACLE, 1.0);
        }
        for k in &self.circles {
            c.ring(
                Circle::new(k.center, k.radius + self.offset),
                Palette::GUIDE,
                true,
            );
        }
        let goal = scenario.goal.region();
        c.ring(goal, Palette::GOAL, false);
        for &s in &self.sheep {
            c.dot(s, 1.3, Palette::SHEEP);
        }
        if let Some(line) = &exact_line {
            c.polyline(line, Palette::GOAL, 1.2, 0.9);
        }
        c.polyline(&self.report.samples, Palette::PATH, 1.2, 1.0);
        for &w in &self.report.waypoints {
            c.dot(w, 2.0, Palette::PATH);
        }
        c.dot(self.start, 2.8, Palette::DOG);
        c.dot(self.target, 2.8, Palette::GOAL);
        c.legend_entries(&[
            entry(Swatch::Line, Palette::PATH, "DE path"),
            entry(Swatch::Dot, Palette::PATH, "way-points"),
            entry(Swatch::Line, Palette::GOAL, "exact optimum"),
            entry(Swatch::Dot, Palette::DOG, "start"),
            entry(Swatch::Dot, Palette::GOAL, "target"),
            entry(Swatch::Region, Palette::GOAL, "goal"),
            entry(Swatch::Dashed, Palette::GUIDE, "avoided circles"),
            entry(Swatch::Fill, Palette::OBSTACLE, "obstacle"),
            entry(Swatch::Dot, Palette::SHEEP, "sheep"),
        ]);
        c
    }
}

/// Plans stage `stage` as the UNSWDST1 policy does in the run of `scenario` with seed `seed`,
/// with the scenario's `[planner]` settings: [`Unswdst1Policy::plan`] with the run's policy
/// stream ([`shepherd_flock::streams::POLICY`]), so the plan is the one `shepherd run` makes.
///
/// Stage 1 is the policy's first stage-1 plan of the run: on the initial state, or — when
/// the dog starts inside a sheep's safety circle and the policy collects first — at the step
/// it first plans (the run is simulated up to it; [`InitialPlan::step`]). Stage 2 plans on
/// the initial state (the GCM to the goal with the flock radius the policy would use,
/// [`Unswdst1Policy::stage2_flock_radii`]).
///
/// # Errors
/// No stage-1 plan in the whole run (the policy went to stage 2 first, or no driving point
/// fits), invalid planner settings, or a planner error.
pub fn plan_initial(
    scenario: &Scenario,
    stage: PlanStage,
    seed: u64,
) -> Result<InitialPlan, ExperimentError> {
    let setup = initial_setup(scenario, seed)?;
    let mut sim = Simulation::new(setup, seed).map_err(ExperimentError::Setup)?;
    let mut policy = Unswdst1Policy::new(scenario.planner.clone(), scenario.planning_bounds())
        .map_err(ExperimentError::Policy)?;
    let plan = match stage {
        PlanStage::Stage1 => {
            // The run itself, up to the step of its first stage-1 plan: the policy draws its
            // DE seeds from the simulation's own policy stream.
            let cap = sim.goal().max_steps;
            while policy.last_stage1_plan().is_none()
                && policy.stage() == PlanStage::Stage1
                && sim.steps() < cap
                && !sim.is_success()
            {
                sim.step(&mut policy);
            }
            let Some(plan) = policy.last_stage1_plan() else {
                let st = policy.stats();
                let why = if st.no_driving_point > 0 {
                    "no driving point fits in the field (enlarge the field, or lower planner.driving_margin or planner.safety_radius)"
                } else if st.dog_in_safety_circle > 0 {
                    "UNSWDST1 never plans stage 1 in this run: the dog starts inside a sheep's safety circle and is in contact with the flock until stage 2 starts (plan stage 2 with --stage 2, or move dog.start farther than planner.safety_radius from flock.spawn_min..spawn_max)"
                } else {
                    "UNSWDST1 never plans stage 1 in this run (plan stage 2 with --stage 2)"
                };
                return Err(ExperimentError::NoPlan(why));
            };
            plan.clone()
        }
        PlanStage::Stage2 => {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rng.set_stream(shepherd_flock::streams::POLICY);
            let view = sim.view();
            match policy.plan(&view, PlanStage::Stage2, &mut rng) {
                Some(plan) => plan.clone(),
                None => return Err(ExperimentError::NoPlan("the stage-2 planner failed at the initial state (see the policy's plan_errors)")),
            }
        }
    };
    let (circles, offset) = plan.exact_circles();
    let exact = exact_shortest_path(plan.start, plan.target, &circles, offset);
    Ok(InitialPlan {
        stage,
        step: plan.step,
        start: plan.start,
        target: plan.target,
        circles,
        offset,
        sheep: plan.sheep,
        report: plan.report,
        exact,
    })
}

/// One seed of a planner-quality table.
#[derive(Debug, Clone, PartialEq)]
pub struct QualityEntry {
    /// The run seed (`run_seed(layout seed, i)`: run `i`'s initial state).
    pub seed: u64,
    /// Stage 2: the flock radius the DE kept from the obstacles; stage 1: the radius of the
    /// sheep's safety circles.
    pub radius: f64,
    /// The DE path's length.
    pub length: f64,
    /// Whether the DE's path is feasible.
    pub feasible: bool,
    /// The exact optimum's length, when there is one.
    pub exact: Option<f64>,
}

impl QualityEntry {
    /// DE length / exact length, when the exact optimum exists.
    pub fn ratio(&self) -> Option<f64> {
        self.exact.map(|e| self.length / e)
    }
}

/// The stage-2 planner quality on one layout: one entry per seed.
#[derive(Debug, Clone, PartialEq)]
pub struct QualityRow {
    /// The paper's layout name (`"6 small"`, …).
    pub layout: String,
    /// The flock size (the layout file's `n`).
    pub n: usize,
    /// One entry per seed, in seed order.
    pub entries: Vec<QualityEntry>,
}

impl QualityRow {
    /// Number of feasible DE results.
    pub fn feasible(&self) -> usize {
        self.entries.iter().filter(|e| e.feasible).count()
    }

    /// The ratios DE / exact of the feasible DE results with an exact optimum, ascending.
    pub fn feasible_ratios(&self) -> Vec<f64> {
        let mut r: Vec<f64> = self
            .entries
            .iter()
            .filter(|e| e.feasible)
            .filter_map(QualityEntry::ratio)
            .collect();
        r.sort_by(f64::total_cmp);
        r
    }

    /// `(median, min, max)` of [`QualityRow::feasible_ratios`] (`None` if there are none).
    pub fn summary(&self) -> Option<(f64, f64, f64)> {
        let r = self.feasible_ratios();
        let (first, last) = (*r.first()?, *r.last()?);
        let m = r.len() / 2;
        let median = if r.len() % 2 == 1 {
            r[m]
        } else {
            (r[m - 1] + r[m]) / 2.0
        };
        Some((median, first, last))
    }
}

/// A planner-quality table of Table 2's layouts ([`planner_quality`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerQuality {
    /// Which stage's problems.
    pub stage: PlanStage,
    /// Seeds per layout.
    pub seeds: usize,
    /// One row per layout, in [`shepherd_scenario::builtin::TABLE2_LAYOUTS`] order.
    pub rows: Vec<QualityRow>,
}

impl PlannerQuality {
    fn lines(&self) -> Vec<[String; 6]> {
        self.rows
            .iter()
            .map(|r| {
                let (med, min, max) = r.summary().map_or_else(
                    || ("–".into(), "–".into(), "–".into()),
                    |(a, b, c)| (format!("{a:.4}"), format!("{b:.4}"), format!("{c:.4}")),
                );
                let radius = r.entries.first().map_or(0.0, |e| e.radius);
                let symbol = match self.stage {
                    PlanStage::Stage1 => "r",
                    PlanStage::Stage2 => "R",
                };
                [
                    r.layout.clone(),
                    format!("{} ({symbol} = {radius:.2})", r.n),
                    med,
                    min,
                    max,
                    format!("{}/{}", r.feasible(), r.entries.len()),
                ]
            })
            .collect()
    }

    const HEADERS: [&'static str; 6] = [
        "layout",
        "N",
        "median DE/exact",
        "min",
        "max",
        "feasible DE",
    ];

    fn caption(&self) -> String {
        let problem = match self.stage {
            PlanStage::Stage1 => "Stage-1 planner quality on the initial state (the dog's start → the driving point UNSWDST1 places, every sheep a safety circle of radius r, obstacles inflated by the policy's clearance)",
            PlanStage::Stage2 => "Stage-2 planner quality on the initial state (GCM of the spawned flock → goal, flock radius R as UNSWDST1 plans it)",
        };
        format!(
            "{problem}, {} seeds per layout (run i's initial state), DE at its default budget (population 30, 150 generations, D = 3); ratios over the feasible DE results",
            self.seeds
        )
    }

    /// The table's title (`"Stage-1 planner quality"` or `"Stage-2 planner quality"`).
    pub fn title(&self) -> &'static str {
        match self.stage {
            PlanStage::Stage1 => "Stage-1 planner quality",
            PlanStage::Stage2 => "Stage-2 planner quality",
        }
    }

    /// Plain text: a caption line and aligned columns.
    pub fn to_text(&self) -> String {
        let mut lines = vec![Self::HEADERS.map(String::from).to_vec()];
        lines.extend(self.lines().into_iter().map(Vec::from));
        let widths = column_widths(&lines);
        let mut s = self.caption() + ":\n";
        for l in &lines {
            s.push_str(&aligned(l, &widths));
            s.push('\n');
        }
        s
    }

    /// A Markdown table with its caption.
    pub fn to_markdown(&self) -> String {
        let mut s = format!(
            "{}.\n\n| {} |\n|",
            self.caption(),
            Self::HEADERS.join(" | ")
        );
        s.push_str(&"---|".repeat(Self::HEADERS.len()));
        s.push('\n');
        for l in self.lines() {
            s.push_str(&format!("| {} |\n", l.join(" | ")));
        }
        s
    }
}

/// The planner quality of `stage` on each Table 2 layout: for run seeds `0..seeds` of the
/// layout file (its `n`, its `[planner]` settings), the problem UNSWDST1 would solve at the
/// initial state ([`plan_initial`]) and its exact optimum. Parallel over rayon's pool,
/// collected in order.
///
/// # Errors
/// A layout does not load, or a plan fails.
pub fn planner_quality(stage: PlanStage, seeds: usize) -> Result<PlannerQuality, ExperimentError> {
    use rayon::prelude::*;
    let mut rows = Vec::new();
    for (layout, _) in shepherd_scenario::builtin::TABLE2_LAYOUTS {
        let s = shepherd_scenario::builtin::table2(layout)?;
        let entries = (0..seeds)
            .into_par_iter()
            .map(|i| {
                let seed = crate::runner::run_seed(s.seed, i);
                let p = plan_initial(&s, stage, seed)?;
                let radius = match stage {
                    PlanStage::Stage1 => p.circles.first().map_or(0.0, |c| c.radius),
                    PlanStage::Stage2 => p.offset,
                };
                Ok(QualityEntry {
                    seed,
                    radius,
                    length: p.report.length,
                    feasible: p.report.is_feasible(),
                    exact: p.exact.as_ref().ok().map(|e| e.length),
                })
            })
            .collect::<Result<Vec<_>, ExperimentError>>()?;
        rows.push(QualityRow {
            layout: layout.into(),
            n: s.flock.n,
            entries,
        });
    }
    Ok(PlannerQuality { stage, seeds, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_stages_on_the_13_obstacle_layout_compare_with_the_exact_optimum() {
        let s = shepherd_scenario::builtin::table2("13 large").unwrap();
        let one = plan_initial(&s, PlanStage::Stage1, 5).unwrap();
        assert_eq!(one.stage_number(), 1);
        assert_eq!(one.start, s.dog_start);
        assert_eq!(one.circles.len(), s.flock.n + s.obstacles.len());
        assert!(one.report.is_feasible(), "{:?}", one.report.violation);
        // The DE cannot beat the optimum by more than its sampling error.
        let ratio = one.ratio().unwrap();
        assert!(ratio > 0.98, "{ratio}");
        let two = plan_initial(&s, PlanStage::Stage2, 5).unwrap();
        assert_eq!(two.target, s.goal.center);
        assert!(two.offset > 0.0);
        if two.report.is_feasible() {
            assert!(two.ratio().unwrap() > 0.98);
        }
        let svg = two.to_svg(&s, "stage 2");
        assert_eq!(svg.matches("<polyline").count(), 3);
        // Same seed, same plan.
        let again = plan_initial(&s, PlanStage::Stage1, 5).unwrap();
        assert_eq!(again.report.waypoints, one.report.waypoints);
        // A plan within 1 % of the optimum takes its way round the circles; one well above it
        // went round some circle on the other side (what `shepherd plan` reports).
        for p in [&one, &two] {
            let sides = p.other_side().unwrap();
            if p.ratio().unwrap() < 1.01 {
                assert!(sides.is_empty(), "{sides:?}");
            }
            assert!(sides.iter().all(|&i| i < p.circles.len()));
        }
    }

    #[test]
    fn a_detour_round_the_other_side_is_named() {
        // Run 3 of 13 large: stage 1 ends 1.46 × the optimum, round the other side of the
        // flock (measured with `shepherd plan --stage 1`; run 0, the CLI's default seed, ends
        // 1.16 × it, round the other side of one obstacle).
        let s = shepherd_scenario::builtin::table2("13 large").unwrap();
        let p = plan_initial(&s, PlanStage::Stage1, crate::run_seed(s.seed, 3)).unwrap();
        let ratio = p.ratio().unwrap();
        assert!(ratio > 1.4, "{ratio}");
        let sides = p.other_side().unwrap();
        // The sheep's safety circles come first: the flock is passed on the other side.
        assert!(sides.iter().any(|&i| i < s.flock.n), "{sides:?}");
    }

    #[test]
    fn stage2_quality_has_every_seed_and_no_feasible_path_beats_the_optimum() {
        let q = planner_quality(PlanStage::Stage2, 20).unwrap();
        assert_eq!(q.rows.len(), 3);
        for row in &q.rows {
            assert_eq!(row.entries.len(), 20, "{}", row.layout);
            assert_eq!(row.n, 20);
            for e in &row.entries {
                assert!((e.radius - crate::layout::flock_radius()).abs() < 1e-9);
                assert!(e.exact.is_some(), "{}: seed {}", row.layout, e.seed);
            }
            // A feasible DE path cannot be shorter than the optimum beyond sampling error.
            for r in row.feasible_ratios() {
                assert!(r > 0.99, "{}: {r}", row.layout);
            }
            let (med, min, max) = row.summary().expect("feasible runs");
            assert!(min <= med && med <= max);
            // Issue 4's acceptance: median DE/exact within 3 % at the paper's budget.
            assert!(med <= 1.03, "{}: median DE/exact {med}", row.layout);
        }
        let text = q.to_text();
        assert_eq!(text.lines().count(), 2 + 3);
        assert!(q.to_markdown().contains("| 13 large |"));
        // Deterministic.
        assert_eq!(planner_quality(PlanStage::Stage2, 20).unwrap(), q);
    }

    #[test]
    fn stage1_quality_has_every_seed_and_no_feasible_path_beats_the_optimum() {
        let q = planner_quality(PlanStage::Stage1, 6).unwrap();
        assert_eq!((q.stage, q.rows.len()), (PlanStage::Stage1, 3));
        for row in &q.rows {
            assert_eq!(row.entries.len(), 6, "{}", row.layout);
            for e in &row.entries {
                assert_eq!(e.radius.to_bits(), 65f64.to_bits(), "r_s");
                assert!(e.exact.is_some(), "{}: seed {}", row.layout, e.seed);
            }
            for r in row.feasible_ratios() {
                assert!(r > 0.99, "{}: {r}", row.layout);
            }
        }
        assert!(q.to_text().starts_with("Stage-1 planner quality"));
        assert!(q.to_markdown().contains("| 6 small | 20 (r = 65.00) |"));
        assert_eq!(q.title(), "Stage-1 planner quality");
        assert_eq!(planner_quality(PlanStage::Stage1, 6).unwrap(), q);
    }

    #[test]
    fn stage1_from_inside_a_safety_circle_is_an_error() {
        // A dog in the middle of the spawn square is within r_s = 65 of every sheep: the run
        // never plans stage 1 (the dog drives from inside the flock: stage 2 at once).
        let mut s = shepherd_scenario::builtin::table1().unwrap();
        s.dog_start = (s.flock.spawn_min + s.flock.spawn_max) / 2.0;
        let e = plan_initial(&s, PlanStage::Stage1, 1).unwrap_err();
        assert!(e.to_string().contains("never plans stage 1"), "{e}");
        assert!(e.to_string().contains("safety circle"), "{e}");
    }

    #[test]
    fn a_plan_is_the_one_the_run_makes() {
        // The run's first stage-1 plan, from the run itself, and plan_initial's agree.
        let s = shepherd_scenario::builtin::table2("13 large").unwrap();
        let seed = crate::runner::run_seed(s.seed, 0);
        let setup = initial_setup(&s, seed).unwrap();
        let mut sim = Simulation::new(setup, seed).unwrap();
        let mut policy = Unswdst1Policy::new(s.planner.clone(), s.planning_bounds()).unwrap();
        sim.step(&mut policy);
        let ran = policy
            .last_stage1_plan()
            .expect("planned at step 0")
            .clone();
        let p = plan_initial(&s, PlanStage::Stage1, seed).unwrap();
        assert_eq!(p.step, 0);
        assert_eq!(p.report, ran.report);
        assert_eq!((p.start, p.target), (ran.start, ran.target));
        // Stage 2 on the initial state: the policy's plan with the same stream.
        let p2 = plan_initial(&s, PlanStage::Stage2, seed).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(shepherd_flock::streams::POLICY);
        let sim = Simulation::new(initial_setup(&s, seed).unwrap(), seed).unwrap();
        let mut fresh = Unswdst1Policy::new(s.planner.clone(), s.planning_bounds()).unwrap();
        let direct = fresh
            .plan(&sim.view(), PlanStage::Stage2, &mut rng)
            .unwrap();
        assert_eq!(p2.report, direct.report);
        assert_eq!(p2.offset.to_bits(), direct.radius.to_bits());
        assert_eq!(p2.target, s.goal.center);
    }
}
