//! The suite: which layouts, flock sizes, policies (or variants of one) and seeds, and running
//! every combination in parallel with results that do not depend on the number of threads.

use super::layouts::{random_layouts, RandomLayout};
use super::report::{RunRecord, SuiteReport};
use super::stall::StallMeter;
use crate::{run_seed, run_with_seed, PolicyKind, RunError, Scenario, ScenarioError};
use rayon::prelude::*;
use shepherd_flock::ModelKind;
use shepherd_planning::NavigationConfig;
use shepherd_scenario::builtin::{table2_for, PaperModel};
use shepherd_scenario::MAX_SHEEP;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The suite's default base seed (the issue's number).
pub const DEFAULT_BASE_SEED: u64 = 16;
/// A run stalls when its longest stall is longer than this many steps (the issue's
/// acceptance: "no progress for > 50 consecutive steps").
pub const STALL_LIMIT: u64 = 50;
/// The most runs one suite may have (layouts × N × entries × seeds): its records are held in
/// memory (≈ 100 bytes each).
pub(crate) const MAX_SUITE_RUNS: usize = 1_000_000;

/// A change to a suite entry's scenario, applied after the suite set its obstacles, `N`,
/// policy and model (e.g. another `planner` setting).
pub type ScenarioPatch = Arc<dyn Fn(&mut Scenario) + Send + Sync>;

/// One column of the comparison: a policy, optionally with its scenario patched.
#[derive(Clone)]
pub struct SuiteEntry {
    /// Its name in the report (unique within a suite).
    pub label: String,
    /// The policy.
    pub policy: PolicyKind,
    /// A change to the scenario (none for the plain policy).
    pub patch: Option<ScenarioPatch>,
}

impl SuiteEntry {
    /// The plain policy, labelled with its file name (`strombom`, `unswdst`, `unswdst1`).
    pub fn policy(policy: PolicyKind) -> Self {
        Self {
            label: policy.as_str().into(),
            policy,
            patch: None,
        }
    }

    /// A reactive policy with the navigation UNSWDST1 uses (a `[navigation]` section with
    /// [`NavigationConfig::robust`]: moves routed round the obstacles, the stop-rule escape),
    /// labelled `"<policy>+nav"`: the option issue 16 offers the reactive policies.
    pub fn navigated(policy: PolicyKind) -> Self {
        Self::variant(format!("{}+nav", policy.as_str()), policy, |s| {
            s.navigation = Some(NavigationConfig::robust());
        })
    }

    /// A variant: `policy` with `patch` applied to each of its scenarios.
    pub fn variant(
        label: impl Into<String>,
        policy: PolicyKind,
        patch: impl Fn(&mut Scenario) + Send + Sync + 'static,
    ) -> Self {
        Self {
            label: label.into(),
            policy,
            patch: Some(Arc::new(patch)),
        }
    }
}

impl std::fmt::Debug for SuiteEntry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SuiteEntry")
            .field("label", &self.label)
            .field("policy", &self.policy)
            .field("patch", &self.patch.as_ref().map(|_| ".."))
            .finish()
    }
}

/// What a suite runs: the first `layouts` layouts of [`random_layout`](super::random_layout)
/// with `base_seed`, each with every `N` of `ns`, every entry and `seeds` seeds.
#[derive(Debug, Clone)]
pub struct SuiteSpec {
    /// Number of layouts (indices `0..layouts`; classes cycle, so 5 cover every class).
    pub layouts: usize,
    /// Runs per (layout, N, entry).
    pub seeds: usize,
    /// Flock sizes.
    pub ns: Vec<usize>,
    /// The policies (or variants) compared.
    pub entries: Vec<SuiteEntry>,
    /// The herding model: its paper Table-2 scene is the base scenario ([`base_scenario`]).
    pub model: ModelKind,
    /// Seeds the layouts and the runs.
    pub base_seed: u64,
}

impl SuiteSpec {
    /// The full suite of the issue: 50 layouts × 5 seeds × N = 20 and 80, Strömbom, UNSWDST
    /// and UNSWDST1, and Strömbom's and UNSWDST with navigation ([`SuiteEntry::navigated`]),
    /// Strömbom's model (2 500 runs).
    pub fn full() -> Self {
        Self {
            layouts: 50,
            seeds: 5,
            ns: vec![20, 80],
            entries: Self::all_policies()
                .into_iter()
                .chain([PolicyKind::Strombom, PolicyKind::Unswdst].map(SuiteEntry::navigated))
                .collect(),
            model: ModelKind::Strombom,
            base_seed: DEFAULT_BASE_SEED,
        }
    }

    /// The size CI runs: 5 layouts (one of each class) × 2 seeds × N = 20, every policy
    /// (50 runs).
    pub fn ci() -> Self {
        Self {
            layouts: 5,
            seeds: 2,
            ns: vec![20],
            ..Self::full()
        }
    }

    /// The three plain policies.
    pub fn all_policies() -> Vec<SuiteEntry> {
        [
            PolicyKind::Strombom,
            PolicyKind::Unswdst,
            PolicyKind::Unswdst1,
        ]
        .into_iter()
        .map(SuiteEntry::policy)
        .collect()
    }

    /// Number of runs: layouts × N × entries × seeds (saturating).
    pub fn total_runs(&self) -> usize {
        self.layouts
            .saturating_mul(self.ns.len())
            .saturating_mul(self.entries.len())
            .saturating_mul(self.seeds)
    }

    /// Checks the counts.
    ///
    /// # Errors
    /// No layouts, seeds, flock sizes or entries; an `N` of 0, above [`MAX_SHEEP`] or given
    /// twice; an empty or repeated label; more than `MAX_SUITE_RUNS` runs.
    pub fn validate(&self) -> Result<(), SuiteError> {
        let bad = |m: String| Err(SuiteError::Spec(m));
        if self.layouts == 0 || self.seeds == 0 || self.ns.is_empty() || self.entries.is_empty() {
            return bad(format!(
                "needs at least one layout, seed, N and policy (got {} layouts, {} seeds, {} N, {} policies)",
                self.layouts,
                self.seeds,
                self.ns.len(),
                self.entries.len()
            ));
        }
        for (i, &n) in self.ns.iter().enumerate() {
            if n == 0 || n > MAX_SHEEP {
                return bad(format!("N must be within 1..={MAX_SHEEP}, got {n}"));
            }
            if self.ns[..i].contains(&n) {
                return bad(format!("N = {n} is given twice"));
            }
        }
        for (i, e) in self.entries.iter().enumerate() {
            if e.label.is_empty() {
                return bad("an entry has an empty label".into());
            }
            if self.entries[..i].iter().any(|o| o.label == e.label) {
                return bad(format!("the label {:?} is given twice", e.label));
            }
        }
        if self.total_runs() > MAX_SUITE_RUNS {
            return bad(format!(
                "{} runs is more than the {MAX_SUITE_RUNS} a suite may have",
                self.total_runs()
            ));
        }
        Ok(())
    }
}

/// A suite could not be run.
#[derive(Debug, thiserror::Error)]
pub enum SuiteError {
    /// The spec is not runnable.
    #[error("robustness suite: {0}")]
    Spec(String),
    /// The base scenario did not load (a bug: it is embedded and tested).
    #[error(transparent)]
    Base(#[from] ScenarioError),
    /// A layout's scenario (after the entry's patch) did not validate.
    #[error("robustness layout {layout}, {entry}: the scenario is invalid")]
    Invalid {
        /// The layout's name.
        layout: String,
        /// The entry's label.
        entry: String,
        /// What [`Scenario::validate`] said (the source).
        #[source]
        issue: shepherd_scenario::Issue,
    },
    /// A run could not be started or diverged.
    #[error(transparent)]
    Run(#[from] RunError),
}

/// The paper's Table-2 scene of `model` with the 13-large layout (`configs/table2-13-large.toml`
/// or `configs/authors/table2-13-large.toml`), whose obstacles the suite replaces: the
/// field, goal, spawn box, dog start, step cap and the model's UNSWDST1 settings are the
/// paper tables'.
///
/// # Errors
/// As [`shepherd_scenario::builtin::builtin`].
pub fn base_scenario(model: ModelKind) -> Result<Scenario, ScenarioError> {
    let paper = match model {
        ModelKind::Strombom => PaperModel::Strombom,
        ModelKind::Authors => PaperModel::Authors,
    };
    table2_for(paper, "13 large")
}

/// The seed of run `seed_index` at (`layout`, `n`): the same for every entry, so that the
/// policies meet the same flocks (the spawn and the sheep's noise come from it).
pub fn suite_run_seed(base_seed: u64, layout: usize, n: usize, seed_index: usize) -> u64 {
    run_seed(run_seed(run_seed(base_seed, layout), n), seed_index)
}

/// The scenario of `entry` on `layout` with `n` sheep: `base` with the layout's obstacles,
/// `n`, the entry's policy, `seeds` runs, then the entry's patch, validated.
///
/// # Errors
/// [`SuiteError::Invalid`] if the result does not validate.
pub fn layout_scenario(
    base: &Scenario,
    layout: &RandomLayout,
    n: usize,
    entry: &SuiteEntry,
    seeds: usize,
) -> Result<Scenario, SuiteError> {
    let mut s = base.with_n(n).with_policy(entry.policy).with_runs(seeds);
    s.obstacles = layout.obstacles.clone();
    s.name = format!("robustness-{}", layout.name);
    s.description = format!(
        "robustness suite layout {} ({}, {} obstacles), N = {n}, {}",
        layout.name,
        layout.class,
        layout.obstacles.len(),
        entry.label
    );
    if let Some(patch) = &entry.patch {
        patch(&mut s);
    }
    s.validate().map_err(|issue| SuiteError::Invalid {
        layout: layout.name.clone(),
        entry: entry.label.clone(),
        issue,
    })?;
    Ok(s)
}

/// Runs every (layout, N, entry, seed) of `spec`, one rayon task per run over the current
/// pool, each with a [`StallMeter`] (`D = 2·dog_step` of its scenario's model), and gathers
/// the report. `progress(done, total)` is called once per finished run (from worker threads).
///
/// The report depends only on `spec`: layouts and seeds are derived from `base_seed`
/// ([`suite_run_seed`]) and results are collected in input order, so it is identical, bit
/// for bit, for any number of threads.
///
/// # Errors
/// An invalid spec, a scenario that does not validate, or the first run (in order) that could
/// not be started or diverged.
pub fn run_suite(
    spec: &SuiteSpec,
    progress: impl Fn(usize, usize) + Sync,
) -> Result<SuiteReport, SuiteError> {
    spec.validate()?;
    let base = base_scenario(spec.model)?;
    let layouts = random_layouts(spec.base_seed, spec.layouts);
    // One scenario per (layout, N, entry), in report order.
    let mut scenarios = Vec::with_capacity(spec.layouts * spec.ns.len() * spec.entries.len());
    for l in &layouts {
        for &n in &spec.ns {
            for e in &spec.entries {
                scenarios.push(layout_scenario(&base, l, n, e, spec.seeds)?);
            }
        }
    }
    let per_layout = spec.ns.len() * spec.entries.len();
    let total = scenarios.len() * spec.seeds;
    let done = AtomicUsize::new(0);
    let records: Vec<Result<RunRecord, RunError>> = (0..total)
        .into_par_iter()
        .map(|job| {
            let (cell, seed_index) = (job / spec.seeds, job % spec.seeds);
            let (layout, rest) = (cell / per_layout, cell % per_layout);
            let (ni, ei) = (rest / spec.entries.len(), rest % spec.entries.len());
            let scenario = &scenarios[cell];
            let n = spec.ns[ni];
            let seed = suite_run_seed(spec.base_seed, layout, n, seed_index);
            let mut meter = StallMeter::for_model(&scenario.model);
            let r = run_with_seed(scenario, seed_index, seed, &mut meter).map(|r| {
                RunRecord::new(
                    layout,
                    n,
                    &spec.entries[ei].label,
                    seed_index,
                    &r,
                    meter.report(),
                )
            });
            progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
            r
        })
        .collect();
    let records = records.into_iter().collect::<Result<Vec<_>, _>>()?;
    Ok(SuiteReport::new(spec, layouts, records))
}
