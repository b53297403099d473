//! Scenarios: a TOML file describing one experiment (field, goal, flock, dog, obstacles, model
//! parameters, policy, runs and seed), parsed with line-accurate, one-line error messages.
//!
//! The format (every key is checked; unknown keys are errors):
//!
//! ```toml
//! name = "example"            # optional, defaults to the file's stem
//! description = "..."         # optional
//! runs = 10                   # optional, default 1
//! seed = 1                    # optional, default 0 (0 ..= 2^63 - 1)
//! policy = "unswdst"          # "strombom" | "unswdst" | "unswdst1"
//!
//! [field]
//! kind = "open"               # "open" (unbounded; min/max are the nominal extent, drawn and
//! min = [0.0, 0.0]            #  used as the planner's search box) or "paddock" (agents are
//! max = [500.0, 500.0]        #  clamped into [min, max])
//!
//! [goal]
//! center = [50.0, 50.0]
//! radius = 15.0               # or "round_sqrt_n": round(√N), the authors' model's rule
//! criterion = "all_sheep"     # or "gcm"; optional, default "all_sheep"
//! max_steps = 2000            # optional, default shepherd_flock::default_step_cap(n)
//!
//! [flock]
//! n = 10
//! spawn_min = [250.0, 250.0]  # sheep are spawned uniformly in this rectangle
//! spawn_max = [350.0, 350.0]
//!
//! [dog]
//! start = [400.0, 400.0]      # or, instead, offset_from_flock = [dx, dy]: the dog starts at
//!                             #  (max sheep x + dx, max sheep y + dy) of the spawned flock
//!
//! [[obstacles]]               # any number, or `obstacles = [{ center = [..], radius = .. }]`
//! center = [200.0, 150.0]
//! radius = 10.0
//!
//! [model]                     # optional: any field of shepherd_flock::ModelParams that
//! kind = "strombom"           #  its kind reads ("strombom", default, or "authors", whose
//! sheep_dog_range = 65.0      #  defaults are ModelParams::authors())
//!
//! [planner]                   # optional: the UNSWDST1 policy's settings, any field of
//! population = 30             #  shepherd_planning::Unswdst1Config
//!
//! [navigation]                # optional, any policy: how the dog's moves go round the
//! route = true                #  obstacles and escape the stop rule, any field of
//! escape = true               #  shepherd_planning::NavigationConfig; given, its defaults
//!                             #  are NavigationConfig::robust(); absent, UNSWDST1 is robust
//!                             #  and the reactive policies are as published
//! ```

use serde::{Deserialize, Serialize};
use shepherd_flock::{default_step_cap, Circle, ModelKind, ModelParams, SuccessCriterion, Vec2};
use shepherd_planning::{FieldBounds, NavigationConfig, Unswdst1Config};
use std::collections::BTreeMap;
use std::fmt;
use std::fmt::Write as _;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// Why a scenario could not be loaded: the file, the line, the field, what is wrong and how to
/// fix it, displayed as one line (`configs/x.toml:12: flock.n: must be at least 1 (set n = 1 or
/// more)`).
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    origin: String,
    line: Option<usize>,
    field: String,
    message: String,
    hint: String,
    kind: ErrorKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ErrorKind {
    Io,
    Syntax,
    Invalid,
}

impl ScenarioError {
    /// The file (or origin name) the scenario came from.
    pub fn origin(&self) -> &str {
        &self.origin
    }
    /// The 1-based line the problem is on, when known.
    pub fn line(&self) -> Option<usize> {
        self.line
    }
    /// The dotted field path (`flock.n`, `obstacles[2].radius`), empty for a file-level error.
    pub fn field(&self) -> &str {
        &self.field
    }
    /// What is wrong.
    pub fn message(&self) -> &str {
        &self.message
    }
    /// How to fix it.
    pub fn hint(&self) -> &str {
        &self.hint
    }
    /// Whether the file could not be read at all (as opposed to read but rejected).
    pub fn is_io(&self) -> bool {
        self.kind == ErrorKind::Io
    }
    /// Whether the file is not valid TOML or does not match the format (unknown key, wrong
    /// type, missing key), as opposed to a value that failed validation.
    pub fn is_syntax(&self) -> bool {
        self.kind == ErrorKind::Syntax
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.origin)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        write!(f, ": ")?;
        if !self.field.is_empty() {
            write!(f, "{}: ", self.field)?;
        }
        write!(f, "{}", self.message)?;
        if !self.hint.is_empty() {
            write!(f, " ({})", self.hint)?;
        }
        Ok(())
    }
}

impl std::error::Error for ScenarioError {}

/// The largest flock a scenario may ask for: a step costs O(N²), so N = 10 000 already takes
/// about a quarter of a second per step, and larger flocks would run for hours or exhaust
/// memory rather than fail clearly.
pub const MAX_SHEEP: usize = 10_000;

/// The most runs a scenario may ask for.
pub const MAX_RUNS: usize = 100_000;

/// The most obstacles a scenario may have (every step tests each agent against each obstacle).
pub const MAX_OBSTACLES: usize = 1_000;

/// The largest coordinate or radius (in absolute value) a scenario may use: the model's lengths
/// stay below `shepherd_flock::MAX_LENGTH`, so positions stay far from overflow.
pub const MAX_COORD: f64 = 1e6;

/// The largest step cap a scenario may set.
pub const MAX_STEPS: u64 = 10_000_000;

/// The largest scenario file [`Scenario::load`] reads (1 MiB): the paper's files are a few KB,
/// and a larger one is almost certainly the wrong file.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// At most this many characters of a value are echoed back in an error message.
const ECHO_CHARS: usize = 80;

/// Reads a scenario file: a regular file of at most [`MAX_FILE_BYTES`], valid UTF-8 (an error
/// names the line and byte of the first invalid byte), checked before it is read.
fn read_config(path: &Path, origin: &str) -> Result<String, ScenarioError> {
    let io = |message: String, hint: &str| ScenarioError {
        origin: origin.into(),
        line: None,
        field: String::new(),
        message,
        hint: hint.into(),
        kind: ErrorKind::Io,
    };
    let meta = std::fs::metadata(path)
        .map_err(|e| io(format!("cannot read the file: {e}"), "check the path"))?;
    if !meta.is_file() {
        return Err(io(
            "is not a regular file".into(),
            "give the path of a .toml scenario file",
        ));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(io(
            format!(
                "is {} bytes, more than the {MAX_FILE_BYTES} a scenario may have",
                meta.len()
            ),
            "give the path of a .toml scenario file",
        ));
    }
    use std::io::Read as _;
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| io(format!("cannot read the file: {e}"), "check the path"))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(io(
            format!("is more than the {MAX_FILE_BYTES} bytes a scenario may have"),
            "give the path of a .toml scenario file",
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
        ScenarioError {
            origin: origin.into(),
            line: Some(line),
            field: String::new(),
            message: format!("invalid UTF-8 at byte {at} (0x{:02x})", bytes[at]),
            hint: "save the file as UTF-8 text".into(),
            kind: ErrorKind::Syntax,
        }
    })
}

/// `msg` with every run of more than [`ECHO_CHARS`] characters between quotes (an echoed
/// value) cut to that many, and the whole cut to a few lines' worth.
fn clip(msg: &str) -> String {
    let mut out = String::new();
    let mut in_quote = false;
    let mut run = 0;
    for c in msg.chars() {
        if c.is_control() {
            // One line whatever the value held: `\n` as the two characters `\` `n`.
            out.extend(c.escape_default());
            continue;
        }
        if c == '"' || c == '`' {
            in_quote = !in_quote;
            run = 0;
            out.push(c);
            continue;
        }
        if in_quote {
            run += 1;
            if run == ECHO_CHARS + 1 {
                out.push('…');
            }
            if run > ECHO_CHARS {
                continue;
            }
        }
        out.push(c);
    }
    if out.chars().count() > 4 * ECHO_CHARS {
        out = out.chars().take(4 * ECHO_CHARS).collect::<String>() + "…";
    }
    out
}

/// A problem found by [`Scenario::validate`]: the dotted field path, the message and the fix.
#[derive(Debug, Clone, PartialEq)]
pub struct Issue {
    /// Dotted field path (`goal.radius`, `obstacles[3].center`).
    pub field: String,
    /// What is wrong.
    pub message: String,
    /// How to fix it.
    pub hint: String,
}

impl Issue {
    fn new(field: impl Into<String>, message: impl Into<String>, hint: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            message: message.into(),
            hint: hint.into(),
        }
    }
}

impl fmt::Display for Issue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {} ({})", self.field, self.message, self.hint)
    }
}

/// Whether the field is bounded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FieldKind {
    /// Unbounded: `min`/`max` are only the nominal extent (drawing, checks of the initial
    /// state, the planner's search box).
    Open,
    /// A paddock: agents are clamped into `[min, max]`.
    Paddock,
}

/// The field: its kind and its extent `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldSpec {
    /// Open or paddock.
    pub kind: FieldKind,
    /// Lower-left corner.
    pub min: Vec2,
    /// Upper-right corner.
    pub max: Vec2,
}

impl FieldSpec {
    /// The flock crate's field.
    pub fn to_field(&self) -> shepherd_flock::Field {
        match self.kind {
            FieldKind::Open => shepherd_flock::Field::Open,
            FieldKind::Paddock => shepherd_flock::Field::Paddock {
                min: self.min,
                max: self.max,
            },
        }
    }

    /// Whether `p` lies in the extent (boundary included).
    pub fn contains(&self, p: Vec2) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }
}

/// How the goal radius follows the flock size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GoalRadiusRule {
    /// `round(√N)`, halves away from zero (MATLAB's `round`): the authors' model's
    /// `GoalRadius = round(sqrt(NumberOfSheep), 0)` (MatlabShepherding, `Testing.m`).
    RoundSqrtN,
}

impl GoalRadiusRule {
    /// The radius for a flock of `n` sheep.
    pub fn radius(&self, n: usize) -> f64 {
        match self {
            GoalRadiusRule::RoundSqrtN => (n as f64).sqrt().round(),
        }
    }

    /// The name used in files.
    pub fn as_str(&self) -> &'static str {
        match self {
            GoalRadiusRule::RoundSqrtN => "round_sqrt_n",
        }
    }
}

/// The goal: region, success criterion and step cap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalSpec {
    /// Centre of the goal region (the dog drives towards it).
    pub center: Vec2,
    /// Radius of the goal region (with a `radius_rule`, the rule's value for the flock's N;
    /// [`Scenario::with_n`] keeps it so).
    pub radius: f64,
    /// If set, the radius follows N by this rule.
    pub radius_rule: Option<GoalRadiusRule>,
    /// What "the flock is at the goal" means.
    pub criterion: SuccessCriterion,
    /// Step cap; `None` = [`default_step_cap`] of the flock size.
    pub max_steps: Option<u64>,
}

impl GoalSpec {
    /// The goal region as a circle.
    pub(crate) fn region(&self) -> Circle {
        Circle::new(self.center, self.radius)
    }
}

/// The flock: size and spawn rectangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlockSpec {
    /// Number of sheep `N`.
    pub n: usize,
    /// Lower-left corner of the spawn rectangle.
    pub spawn_min: Vec2,
    /// Upper-right corner of the spawn rectangle.
    pub spawn_max: Vec2,
}

/// The herding policy of a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PolicyKind {
    /// Strömbom et al. 2014.
    Strombom,
    /// The paper's UNSWDST collecting rule.
    Unswdst,
    /// UNSWDST with the two-stage DE path planner (the paper's UNSWDST1).
    Unswdst1,
}

impl PolicyKind {
    /// The name used in files and tables (`strombom`, `unswdst`, `unswdst1`).
    pub fn as_str(&self) -> &'static str {
        match self {
            PolicyKind::Strombom => "strombom",
            PolicyKind::Unswdst => "unswdst",
            PolicyKind::Unswdst1 => "unswdst1",
        }
    }

    /// The name the paper prints (`Strömbom`, `UNSWDST`, `UNSWDST1`).
    pub fn display_name(&self) -> &'static str {
        match self {
            PolicyKind::Strombom => "Strömbom",
            PolicyKind::Unswdst => "UNSWDST",
            PolicyKind::Unswdst1 => "UNSWDST1",
        }
    }
}

impl fmt::Display for PolicyKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A validated experiment description. Build one with [`Scenario::from_toml_str`] or
/// [`Scenario::load`]; [`Scenario::to_toml_string`] writes it back.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Short name (for tables and file names).
    pub name: String,
    /// Free text.
    pub description: String,
    /// Number of runs.
    pub runs: usize,
    /// Base seed; run `i` uses [`crate::run_seed`]`(seed, i)`.
    pub seed: u64,
    /// The field.
    pub field: FieldSpec,
    /// The goal.
    pub goal: GoalSpec,
    /// The flock.
    pub flock: FlockSpec,
    /// The dog's start; with `dog_offset_from_flock`, the nominal start (the offset from the
    /// spawn rectangle's upper corner, the farthest the dog can start).
    pub dog_start: Vec2,
    /// If set, the dog starts at `(max sheep x, max sheep y) + offset` of the spawned flock
    /// (the authors' rule, `MultiSheepSingleSheepdog.m`); see [`Scenario::dog_start_for`].
    pub dog_offset_from_flock: Option<Vec2>,
    /// Circular obstacles.
    pub obstacles: Vec<Circle>,
    /// Model parameters (defaults overridden by the `[model]` section).
    pub model: ModelParams,
    /// The herding policy.
    pub policy: PolicyKind,
    /// The UNSWDST1 policy's settings (the `[planner]` section; defaults: the paper's DE
    /// budget and shepherd-planning's documented decisions). Its `navigation` is replaced by
    /// [`navigation_config`](Self::navigation_config) when the policy is built.
    pub planner: Unswdst1Config,
    /// The `[navigation]` section (`None`: absent, each policy's default).
    pub navigation: Option<NavigationConfig>,
}

/// Largest seed a TOML file can hold (TOML integers are signed 64-bit).
pub const MAX_SEED: u64 = i64::MAX as u64;

impl Scenario {
    /// The step cap: the goal's `max_steps`, or [`default_step_cap`] of `N`.
    pub fn step_cap(&self) -> u64 {
        self.goal
            .max_steps
            .unwrap_or_else(|| default_step_cap(self.flock.n))
    }

    /// The planner's search box: the field's extent.
    pub fn planning_bounds(&self) -> FieldBounds {
        FieldBounds::new(self.field.min, self.field.max)
    }

    /// The same scenario with `n` sheep (and the goal radius its rule gives, if any).
    pub fn with_n(&self, n: usize) -> Self {
        let mut s = self.clone();
        s.flock.n = n;
        if let Some(rule) = s.goal.radius_rule {
            s.goal.radius = rule.radius(n);
        }
        s
    }

    /// Where the dog starts when the flock spawned at `sheep`: `dog_start`, or with
    /// `dog_offset_from_flock` the offset from the sheep's largest coordinates.
    pub fn dog_start_for(&self, sheep: &[Vec2]) -> Vec2 {
        match self.dog_offset_from_flock {
            None => self.dog_start,
            Some(offset) => {
                let max = sheep
                    .iter()
                    .copied()
                    .reduce(Vec2::max)
                    .unwrap_or(self.flock.spawn_max);
                max + offset
            }
        }
    }

    /// How the dog's moves are steered ([`shepherd_planning::Navigator`]): the `[navigation]`
    /// section if given; otherwise [`NavigationConfig::robust`] for UNSWDST1 and
    /// [`NavigationConfig::published`] (routing and escape off, the published behaviour) for
    /// the reactive policies.
    pub fn navigation_config(&self) -> NavigationConfig {
        self.navigation
            .clone()
            .unwrap_or_else(|| match self.policy {
                PolicyKind::Unswdst1 => NavigationConfig::robust(),
                PolicyKind::Strombom | PolicyKind::Unswdst => NavigationConfig::published(),
            })
    }

    /// The same scenario with another policy.
    pub fn with_policy(&self, policy: PolicyKind) -> Self {
        let mut s = self.clone();
        s.policy = policy;
        s
    }

    /// The same scenario with `runs` runs.
    pub fn with_runs(&self, runs: usize) -> Self {
        let mut s = self.clone();
        s.runs = runs;
        s
    }

    /// Reads and parses the file at `path` (its display form names it in errors).
    ///
    /// # Errors
    /// The file cannot be read, or [`Scenario::from_toml_str`] rejects it.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let origin = path.display().to_string();
        let text = read_config(path, &origin)?;
        Self::from_toml_str(&text, &origin)
    }

    /// Parses and validates a scenario; `origin` names it in errors (usually the file's path).
    ///
    /// # Errors
    /// Invalid TOML, an unknown key, a wrong type, a missing key, or a value that fails
    /// [`Scenario::validate`]; the error names `origin`, the line and the field.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, ScenarioError> {
        Self::parse(text, origin).map_err(|e| ScenarioError {
            message: clip(&e.message),
            hint: clip(&e.hint),
            field: clip(&e.field),
            ..e
        })
    }

    fn parse(text: &str, origin: &str) -> Result<Self, ScenarioError> {
        let file: FileScenario =
            toml::from_str(text).map_err(|e| syntax_error(text, origin, &e))?;
        let (scenario, spans) = file.into_scenario(text, origin)?;
        if let Err(issue) = scenario.validate() {
            let span = lookup_span(&spans, &issue.field);
            return Err(ScenarioError {
                origin: origin.into(),
                line: span.map(|s| line_of(text, s.start)),
                field: issue.field,
                message: issue.message,
                hint: issue.hint,
                kind: ErrorKind::Invalid,
            });
        }
        Ok(scenario)
    }

    /// Checks every value; the first problem found is returned.
    ///
    /// # Errors
    /// The [`Issue`]: which field, what is wrong, how to fix it.
    pub fn validate(&self) -> Result<(), Issue> {
        if self.runs == 0 {
            return Err(Issue::new(
                "runs",
                "must be at least 1",
                "set runs = 1 or more",
            ));
        }
        if self.runs > MAX_RUNS {
            return Err(Issue::new(
                "runs",
                format!("must be at most {MAX_RUNS}, got {}", self.runs),
                "split the study into several scenarios or seeds",
            ));
        }
        if let Some(m) = self.goal.max_steps {
            if m > MAX_STEPS {
                return Err(Issue::new(
                    "goal.max_steps",
                    format!("must be at most {MAX_STEPS}, got {m}"),
                    "use a smaller step cap",
                ));
            }
        }
        if self.obstacles.len() > MAX_OBSTACLES {
            return Err(Issue::new(
                "obstacles",
                format!(
                    "at most {MAX_OBSTACLES} obstacles, got {}",
                    self.obstacles.len()
                ),
                "merge or drop obstacles",
            ));
        }
        let mut points = vec![
            ("field.min", self.field.min),
            ("field.max", self.field.max),
            ("goal.center", self.goal.center),
            ("flock.spawn_min", self.flock.spawn_min),
            ("flock.spawn_max", self.flock.spawn_max),
            ("dog.start", self.dog_start),
        ];
        if let Some(o) = self.dog_offset_from_flock {
            points.push(("dog.offset_from_flock", o));
        }
        let obstacle_centers: Vec<(String, Vec2)> = self
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| (format!("obstacles[{i}].center"), o.center))
            .collect();
        let lengths = [("goal.radius".to_string(), self.goal.radius)]
            .into_iter()
            .chain(
                self.obstacles
                    .iter()
                    .enumerate()
                    .map(|(i, o)| (format!("obstacles[{i}].radius"), o.radius)),
            );
        let coords = points
            .iter()
            .map(|&(f, p)| (f.to_string(), p))
            .chain(obstacle_centers)
            .flat_map(|(f, p)| [(f.clone(), p.x), (f, p.y)])
            .chain(lengths);
        for (field, v) in coords {
            if v.is_finite() && v.abs() > MAX_COORD {
                return Err(Issue::new(
                    field,
                    format!("{v} is beyond the ±{MAX_COORD} a coordinate or radius may have"),
                    "rescale the scene to within ±1e6",
                ));
            }
        }
        if self.seed > MAX_SEED {
            return Err(Issue::new(
                "seed",
                format!("must be at most {MAX_SEED}"),
                "use a smaller seed",
            ));
        }
        let f = &self.field;
        finite_point("field.min", f.min)?;
        finite_point("field.max", f.max)?;
        if !(f.min.x < f.max.x && f.min.y < f.max.y) {
            return Err(Issue::new(
                "field.max",
                format!(
                    "must be above and to the right of field.min = {}",
                    pt(f.min)
                ),
                "make max larger than min on both axes",
            ));
        }
        let g = &self.goal;
        finite_point("goal.center", g.center)?;
        if !f.contains(g.center) {
            return Err(Issue::new(
                "goal.center",
                format!(
                    "{} lies outside the field {}",
                    pt(g.center),
                    rect(f.min, f.max)
                ),
                "move the goal into the field or enlarge the field",
            ));
        }
        positive("goal.radius", g.radius)?;
        if let Some(rule) = g.radius_rule {
            let want = rule.radius(self.flock.n);
            if g.radius.to_bits() != want.to_bits() {
                return Err(Issue::new(
                    "goal.radius",
                    format!(
                        "is {} but the rule {} gives {want} for n = {}",
                        g.radius,
                        rule.as_str(),
                        self.flock.n
                    ),
                    "set the radius with Scenario::with_n, or drop the rule",
                ));
            }
        }
        if g.max_steps == Some(0) {
            return Err(Issue::new(
                "goal.max_steps",
                "must be at least 1",
                "set max_steps = 1 or more, or remove it for the default 630 + 20 N",
            ));
        }
        let fl = &self.flock;
        if fl.n == 0 {
            return Err(Issue::new(
                "flock.n",
                "must be at least 1",
                "set n = 1 or more",
            ));
        }
        if fl.n > MAX_SHEEP {
            return Err(Issue::new(
                "flock.n",
                format!("must be at most {MAX_SHEEP}, got {}", fl.n),
                format!(
                    "a step costs O(N²) (each sheep finds its nearest neighbours): use n ≤ {MAX_SHEEP}"
                ),
            ));
        }
        finite_point("flock.spawn_min", fl.spawn_min)?;
        finite_point("flock.spawn_max", fl.spawn_max)?;
        if fl.spawn_min.cmpgt(fl.spawn_max).any() {
            return Err(Issue::new(
                "flock.spawn_max",
                format!(
                    "must not be below or left of spawn_min = {}",
                    pt(fl.spawn_min)
                ),
                "make spawn_max at least spawn_min on both axes",
            ));
        }
        for (name, p) in [
            ("flock.spawn_min", fl.spawn_min),
            ("flock.spawn_max", fl.spawn_max),
        ] {
            if !f.contains(p) {
                return Err(Issue::new(
                    name,
                    format!(
                        "the spawn region reaches {} outside the field {}",
                        pt(p),
                        rect(f.min, f.max)
                    ),
                    "keep the spawn rectangle inside the field",
                ));
            }
        }
        if let Some(off) = self.dog_offset_from_flock {
            finite_point("dog.offset_from_flock", off)?;
            // The start is (max sheep x, max sheep y) + offset, anywhere in this rectangle.
            let (lo, hi) = (fl.spawn_min + off, fl.spawn_max + off);
            if !(f.contains(lo) && f.contains(hi)) {
                return Err(Issue::new(
                    "dog.offset_from_flock",
                    format!(
                        "the dog can start anywhere in {}, which leaves the field {}",
                        rect(lo, hi),
                        rect(f.min, f.max)
                    ),
                    "use a smaller offset or a larger field",
                ));
            }
            if let Some(i) = self.obstacles.iter().position(|o| {
                o.center.clamp(lo, hi).distance_squared(o.center) < o.radius * o.radius
            }) {
                return Err(Issue::new(
                    "dog.offset_from_flock",
                    format!(
                        "the dog can start anywhere in {}, which obstacle {i} (centre {}, radius {}) reaches",
                        rect(lo, hi),
                        pt(self.obstacles[i].center),
                        self.obstacles[i].radius
                    ),
                    "move the obstacle or change the offset",
                ));
            }
            if self.dog_start != fl.spawn_max + off {
                return Err(Issue::new(
                    "dog.start",
                    format!(
                        "is {} but with offset_from_flock the nominal start is spawn_max + offset = {}",
                        pt(self.dog_start),
                        pt(fl.spawn_max + off)
                    ),
                    "set dog_start to flock.spawn_max + offset",
                ));
            }
        }
        finite_point("dog.start", self.dog_start)?;
        if !f.contains(self.dog_start) {
            return Err(Issue::new(
                "dog.start",
                format!(
                    "{} lies outside the field {}",
                    pt(self.dog_start),
                    rect(f.min, f.max)
                ),
                "move the dog into the field",
            ));
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            finite_point(&format!("obstacles[{i}].center"), o.center)?;
            positive(&format!("obstacles[{i}].radius"), o.radius)?;
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            let field = |k: &str| format!("obstacles[{i}].{k}");
            if o.contains(g.center) {
                return Err(Issue::new(
                    field("center"),
                    format!(
                        "the goal's centre {} is inside this obstacle (centre {}, radius {})",
                        pt(g.center),
                        pt(o.center),
                        o.radius
                    ),
                    "move the goal or the obstacle",
                ));
            }
            if o.contains(self.dog_start) {
                return Err(Issue::new(
                    field("center"),
                    format!(
                        "the dog's start {} is inside this obstacle (centre {}, radius {})",
                        pt(self.dog_start),
                        pt(o.center),
                        o.radius
                    ),
                    "move the dog or the obstacle",
                ));
            }
            let corners = [
                fl.spawn_min,
                fl.spawn_max,
                Vec2::new(fl.spawn_min.x, fl.spawn_max.y),
                Vec2::new(fl.spawn_max.x, fl.spawn_min.y),
            ];
            if corners.iter().all(|&c| o.contains(c)) {
                return Err(Issue::new(
                    field("center"),
                    format!(
                        "the whole spawn region {} is inside this obstacle",
                        rect(fl.spawn_min, fl.spawn_max)
                    ),
                    "move the spawn region or the obstacle",
                ));
            }
        }
        self.check_spawn_room()?;
        if let Err(e) = self.model.validate() {
            return Err(Issue::new(
                format!("model.{}", e.field()),
                format!("{} (got {})", e.reason(), e.value()),
                format!(
                    "remove it for the default, {}",
                    default_entry(
                        ModelParams::for_kind(self.model.kind),
                        e.field(),
                        "see ModelParams",
                        "see ModelParams"
                    )
                ),
            ));
        }
        if let Some(nav) = &self.navigation {
            if let Err((field, reason)) = nav.validate() {
                return Err(Issue::new(
                    format!("navigation.{field}"),
                    reason,
                    format!(
                        "remove it for the default, {}",
                        default_entry(
                            NavigationConfig::robust(),
                            field,
                            "derived from the model parameters",
                            "see NavigationConfig"
                        )
                    ),
                ));
            }
        }
        if let Err(e) = self.planner.validate() {
            return Err(match (e.field(), e.reason()) {
                (Some(field), Some(reason)) => Issue::new(
                    format!("planner.{field}"),
                    reason,
                    format!(
                        "remove it for the default, {}",
                        default_entry(
                            Unswdst1Config::default(),
                            field,
                            "derived from the model parameters",
                            "see Unswdst1Config"
                        )
                    ),
                ),
                _ => Issue::new(
                    "field",
                    "is not a valid planning box",
                    "make field.max larger than field.min on both axes",
                ),
            });
        }
        Ok(())
    }

    /// The spawn region must be at least 1 % free of obstacles (on a 64 × 64 grid of points),
    /// the same test for every run: the spawner draws uniformly and rejects points inside
    /// obstacles, with a budget of 1000 tries per sheep, so a region almost covered would make
    /// some runs fail to start, and `validate` would accept a file that `run` rejects.
    fn check_spawn_room(&self) -> Result<(), Issue> {
        const G: usize = 64;
        let fl = &self.flock;
        if self.obstacles.is_empty() {
            return Ok(());
        }
        let mut covered_by = vec![0usize; self.obstacles.len()];
        let mut free = 0;
        for j in 0..G {
            for i in 0..G {
                let u = Vec2::new((i as f64 + 0.5) / G as f64, (j as f64 + 0.5) / G as f64);
                let p = fl.spawn_min + (fl.spawn_max - fl.spawn_min) * u;
                match self.obstacles.iter().position(|o| o.contains(p)) {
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
                "obstacles cover {:.1} % of the spawn region {} (this one {:.1} %); at least 1 % must be free",
                100.0 * (G * G - free) as f64 / (G * G) as f64,
                rect(fl.spawn_min, fl.spawn_max),
                100.0 * covered_by[worst] as f64 / (G * G) as f64
            ),
            "move or shrink the obstacle, or move the spawn region",
        ))
    }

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
            flock: OutFlock {
                n: self.flock.n,
                spawn_min: arr(self.flock.spawn_min),
                spawn_max: arr(self.flock.spawn_max),
            },
            dog: match self.dog_offset_from_flock {
                None => OutDog {
                    start: Some(arr(self.dog_start)),
                    offset_from_flock: None,
                },
                Some(off) => OutDog {
                    start: None,
                    offset_from_flock: Some(arr(off)),
                },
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
        // `[model]` by hand, each value inline (`neighbours = { count = 5 }`): the serialiser
        // would write a nested value as a `[model.neighbours]` sub-table, which the key-by-key
        // reader of `[model]` does not take.
        if !model.is_empty() {
            text.push_str("\n[model]\n");
            for (k, v) in &model {
                let _ = writeln!(text, "{k} = {v}");
            }
        }
        text
    }
}

/// `field = value` as `defaults` writes it in TOML; `absent` if it writes no such key, `opaque`
/// if it is not a TOML table.
fn default_entry(defaults: impl Serialize, field: &str, absent: &str, opaque: &str) -> String {
    match toml::Value::try_from(defaults) {
        Ok(toml::Value::Table(t)) => t
            .get(field)
            .map_or_else(|| absent.into(), |v| format!("{field} = {v}")),
        _ => opaque.into(),
    }
}

fn pt(p: Vec2) -> String {
    format!("[{}, {}]", p.x, p.y)
}

fn rect(min: Vec2, max: Vec2) -> String {
    format!("{}..{}", pt(min), pt(max))
}

fn arr(p: Vec2) -> [f64; 2] {
    [p.x, p.y]
}

fn finite_point(field: &str, p: Vec2) -> Result<(), Issue> {
    if p.is_finite() {
        Ok(())
    } else {
        Err(Issue::new(
            field,
            format!("must be finite, got {}", pt(p)),
            "write two ordinary numbers, e.g. [10.0, 20.0]",
        ))
    }
}

fn positive(field: &str, v: f64) -> Result<(), Issue> {
    if !v.is_finite() {
        Err(Issue::new(
            field,
            format!("must be finite, got {v}"),
            "write an ordinary positive number, e.g. 10.0",
        ))
    } else if v <= 0.0 {
        Err(Issue::new(
            field,
            format!("must be positive, got {v}"),
            "write a positive number, e.g. 10.0",
        ))
    } else {
        Ok(())
    }
}

// ---- The file format -------------------------------------------------------------------------

type Point = Spanned<Pair>;

/// `[x, y]`: exactly two numbers. (serde's `[f64; 2]` reads the first two elements of a longer
/// TOML array and ignores the rest, so `[1, 2, 3]` would pass.)
#[derive(Debug, Clone, Copy)]
struct Pair([f64; 2]);

impl<'de> Deserialize<'de> for Pair {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct PairVisitor;
        impl<'de> serde::de::Visitor<'de> for PairVisitor {
            type Value = Pair;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a point [x, y] of two numbers")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Pair, A::Error> {
                use serde::de::Error as _;
                let x = seq
                    .next_element::<f64>()?
                    .ok_or_else(|| A::Error::invalid_length(0, &self))?;
                let y = seq
                    .next_element::<f64>()?
                    .ok_or_else(|| A::Error::invalid_length(1, &self))?;
                let mut n = 2;
                while seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                    n += 1;
                }
                if n != 2 {
                    return Err(A::Error::invalid_length(n, &self));
                }
                Ok(Pair([x, y]))
            }
        }
        d.deserialize_seq(PairVisitor)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileScenario {
    name: Option<String>,
    #[serde(default)]
    description: String,
    runs: Option<Spanned<i64>>,
    seed: Option<Spanned<i64>>,
    policy: Spanned<PolicyKind>,
    field: Spanned<FileField>,
    goal: Spanned<FileGoal>,
    flock: Spanned<FileFlock>,
    dog: Spanned<FileDog>,
    #[serde(default)]
    obstacles: Vec<Spanned<FileObstacle>>,
    model: Option<Spanned<BTreeMap<Spanned<String>, Spanned<toml::Value>>>>,
    planner: Option<Spanned<BTreeMap<Spanned<String>, Spanned<toml::Value>>>>,
    navigation: Option<Spanned<BTreeMap<Spanned<String>, Spanned<toml::Value>>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileField {
    kind: FieldKind,
    min: Point,
    max: Point,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileGoal {
    center: Point,
    radius: Spanned<FileRadius>,
    #[serde(default)]
    criterion: SuccessCriterion,
    max_steps: Option<Spanned<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileFlock {
    n: Spanned<i64>,
    spawn_min: Point,
    spawn_max: Point,
}

/// `radius = 15.0` or `radius = "round_sqrt_n"`.
#[derive(Deserialize)]
#[serde(untagged)]
enum FileRadius {
    Value(f64),
    Rule(GoalRadiusRule),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileDog {
    start: Option<Point>,
    offset_from_flock: Option<Point>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileObstacle {
    center: Point,
    radius: Spanned<f64>,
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
    dog: OutDog,
    planner: Unswdst1Config,
    #[serde(skip_serializing_if = "Option::is_none")]
    navigation: Option<NavigationConfig>,
    obstacles: Vec<OutObstacle>,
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

#[derive(Serialize)]
struct OutFlock {
    n: usize,
    spawn_min: [f64; 2],
    spawn_max: [f64; 2],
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

type Spans = BTreeMap<String, Range<usize>>;

fn v2(p: &Point) -> Vec2 {
    let [x, y] = p.get_ref().0;
    Vec2::new(x, y)
}

/// A non-negative integer field, or an issue at its span.
fn count(
    text: &str,
    origin: &str,
    field: &str,
    v: &Spanned<i64>,
    min: i64,
    hint: &str,
) -> Result<u64, ScenarioError> {
    let x = *v.get_ref();
    if x < min {
        return Err(ScenarioError {
            origin: origin.into(),
            line: Some(line_of(text, v.span().start)),
            field: field.into(),
            message: format!("must be at least {min}, got {x}"),
            hint: hint.into(),
            kind: ErrorKind::Invalid,
        });
    }
    Ok(x as u64)
}

impl FileScenario {
    fn into_scenario(self, text: &str, origin: &str) -> Result<(Scenario, Spans), ScenarioError> {
        let mut spans = Spans::new();
        let mut put = |k: &str, s: Range<usize>| {
            spans.insert(k.to_string(), s);
        };
        put("policy", self.policy.span());
        put("field", self.field.span());
        put("goal", self.goal.span());
        put("flock", self.flock.span());
        put("dog", self.dog.span());
        let runs = match &self.runs {
            Some(r) => {
                put("runs", r.span());
                count(text, origin, "runs", r, 1, "set runs = 1 or more")? as usize
            }
            None => 1,
        };
        let seed = match &self.seed {
            Some(s) => {
                put("seed", s.span());
                count(text, origin, "seed", s, 0, "use a seed of 0 or more")?
            }
            None => 0,
        };
        let field = self.field.get_ref();
        put("field.min", field.min.span());
        put("field.max", field.max.span());
        let goal = self.goal.get_ref();
        put("goal.center", goal.center.span());
        put("goal.radius", goal.radius.span());
        let max_steps = match &goal.max_steps {
            Some(m) => {
                put("goal.max_steps", m.span());
                Some(count(
                    text,
                    origin,
                    "goal.max_steps",
                    m,
                    1,
                    "set max_steps = 1 or more, or remove it for the default 630 + 20 N",
                )?)
            }
            None => None,
        };
        let flock = self.flock.get_ref();
        put("flock.n", flock.n.span());
        put("flock.spawn_min", flock.spawn_min.span());
        put("flock.spawn_max", flock.spawn_max.span());
        let n = count(text, origin, "flock.n", &flock.n, 1, "set n = 1 or more")? as usize;
        let dog = self.dog.get_ref();
        let spawn_max = v2(&flock.spawn_max);
        let (dog_start, dog_offset_from_flock) = match (&dog.start, &dog.offset_from_flock) {
            (Some(start), None) => {
                put("dog.start", start.span());
                (v2(start), None)
            }
            (None, Some(off)) => {
                put("dog.offset_from_flock", off.span());
                put("dog.start", off.span());
                (spawn_max + v2(off), Some(v2(off)))
            }
            (start, _) => {
                let span = start.as_ref().map_or(self.dog.span(), |s| s.span());
                return Err(ScenarioError {
                    origin: origin.into(),
                    line: Some(line_of(text, span.start)),
                    field: "dog".into(),
                    message: "give exactly one of `start` and `offset_from_flock`".into(),
                    hint: "e.g. start = [150.0, 150.0]".into(),
                    kind: ErrorKind::Syntax,
                });
            }
        };
        let mut obstacles = Vec::with_capacity(self.obstacles.len());
        if let Some(o) = self.obstacles.get(MAX_OBSTACLES).or(self.obstacles.first()) {
            // "obstacles" (the count) is reported at the first obstacle beyond the limit.
            put("obstacles", o.span());
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            put(&format!("obstacles[{i}]"), o.span());
            put(&format!("obstacles[{i}].center"), o.get_ref().center.span());
            put(&format!("obstacles[{i}].radius"), o.get_ref().radius.span());
            obstacles.push(Circle::new(
                v2(&o.get_ref().center),
                *o.get_ref().radius.get_ref(),
            ));
        }
        let model = match &self.model {
            None => ModelParams::default(),
            Some(m) => {
                put("model", m.span());
                for (k, v) in m.get_ref() {
                    put(&format!("model.{}", k.get_ref()), v.span());
                }
                model_params(text, origin, m.get_ref())?
            }
        };
        let planner = match &self.planner {
            None => Unswdst1Config::default(),
            Some(p) => {
                put("planner", p.span());
                for (k, v) in p.get_ref() {
                    put(&format!("planner.{}", k.get_ref()), v.span());
                }
                section_settings(text, origin, "planner", p.get_ref())?
            }
        };
        let navigation = match &self.navigation {
            None => None,
            Some(p) => {
                put("navigation", p.span());
                for (k, v) in p.get_ref() {
                    put(&format!("navigation.{}", k.get_ref()), v.span());
                }
                Some(section_settings(text, origin, "navigation", p.get_ref())?)
            }
        };
        let name = self.name.unwrap_or_else(|| {
            Path::new(origin)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "scenario".into())
        });
        let scenario = Scenario {
            name,
            description: self.description,
            runs,
            seed,
            field: FieldSpec {
                kind: field.kind,
                min: v2(&field.min),
                max: v2(&field.max),
            },
            goal: GoalSpec {
                center: v2(&goal.center),
                radius: match goal.radius.get_ref() {
                    FileRadius::Value(r) => *r,
                    FileRadius::Rule(rule) => rule.radius(n),
                },
                radius_rule: match goal.radius.get_ref() {
                    FileRadius::Value(_) => None,
                    FileRadius::Rule(rule) => Some(*rule),
                },
                criterion: goal.criterion,
                max_steps,
            },
            flock: FlockSpec {
                n,
                spawn_min: v2(&flock.spawn_min),
                spawn_max: v2(&flock.spawn_max),
            },
            dog_start,
            dog_offset_from_flock,
            obstacles,
            model,
            policy: *self.policy.get_ref(),
            planner,
            navigation,
        };
        Ok((scenario, spans))
    }
}

/// Defaults overridden key by key, so that an unknown key or a wrong type is reported at its
/// own line. `kind` (if given) is read first: it picks the defaults
/// ([`ModelParams::for_kind`]) and the keys that may follow ([`ModelParams::keys`]).
fn model_params(
    text: &str,
    origin: &str,
    overrides: &BTreeMap<Spanned<String>, Spanned<toml::Value>>,
) -> Result<ModelParams, ScenarioError> {
    let err = |span: Range<usize>, key: &str, message: String, hint: String| ScenarioError {
        origin: origin.into(),
        line: Some(line_of(text, span.start)),
        field: format!("model.{key}"),
        message,
        hint,
        kind: ErrorKind::Syntax,
    };
    let kind = match overrides.iter().find(|(k, _)| k.get_ref() == "kind") {
        None => ModelKind::default(),
        Some((_, v)) => v.get_ref().clone().try_into::<ModelKind>().map_err(|_| {
            err(
                v.span(),
                "kind",
                format!("unknown model kind {}", v.get_ref()),
                "use kind = \"strombom\" or kind = \"authors\"".into(),
            )
        })?,
    };
    let base = ModelParams::for_kind(kind);
    let Ok(toml::Value::Table(defaults)) = toml::Value::try_from(base.clone()) else {
        return Ok(base);
    };
    let known = ModelParams::keys(kind);
    let mut merged = defaults.clone();
    for (k, v) in overrides {
        let key = k.get_ref();
        let default = defaults.get(key).filter(|_| known.contains(&key.as_str()));
        let Some(default) = default else {
            let what = if defaults.contains_key(key) {
                format!(
                    "model parameter `{key}` is not read by kind = \"{}\"",
                    kind.as_str()
                )
            } else {
                format!("unknown model parameter `{key}`")
            };
            return Err(err(
                k.span(),
                key,
                what,
                format!("remove it, or use one of: {}", known.join(", ")),
            ));
        };
        let mut single = defaults.clone();
        single.insert(key.clone(), v.get_ref().clone());
        if let Err(e) = toml::Value::Table(single).try_into::<ModelParams>() {
            return Err(err(
                v.span(),
                key,
                format!("wrong value: {}", e.message().trim()),
                format!("write it like the default, {key} = {default}"),
            ));
        }
        merged.insert(key.clone(), v.get_ref().clone());
    }
    toml::Value::Table(merged)
        .try_into::<ModelParams>()
        .map_err(|e| ScenarioError {
            origin: origin.into(),
            line: None,
            field: "model".into(),
            message: e.message().trim().to_string(),
            hint: "check the [model] section".into(),
            kind: ErrorKind::Syntax,
        })
}

/// A settings section (`[planner]`, `[navigation]`), key by key, so that an unknown key or a
/// wrong type is reported at its own line (not the section header's).
fn section_settings<T: serde::de::DeserializeOwned>(
    text: &str,
    origin: &str,
    section: &str,
    keys: &BTreeMap<Spanned<String>, Spanned<toml::Value>>,
) -> Result<T, ScenarioError> {
    let at = |span: Range<usize>, key: &str, e: toml::de::Error| {
        let first = e.message().trim().lines().next().unwrap_or("").to_string();
        let (message, hint) = explain(&first);
        ScenarioError {
            origin: origin.into(),
            line: Some(line_of(text, span.start)),
            field: format!("{section}.{key}"),
            message,
            hint,
            kind: ErrorKind::Syntax,
        }
    };
    let mut all = toml::Table::new();
    for (k, v) in keys {
        let key = k.get_ref();
        let single = toml::Table::from_iter([(key.clone(), v.get_ref().clone())]);
        if let Err(e) = toml::Value::Table(single).try_into::<T>() {
            let unknown = e.message().starts_with("unknown field");
            let span = if unknown { k.span() } else { v.span() };
            return Err(at(span, key, e));
        }
        all.insert(key.clone(), v.get_ref().clone());
    }
    toml::Value::Table(all)
        .try_into::<T>()
        .map_err(|e| ScenarioError {
            origin: origin.into(),
            line: None,
            field: section.into(),
            message: e.message().trim().to_string(),
            hint: format!("check the [{section}] section"),
            kind: ErrorKind::Syntax,
        })
}

/// The span of `field`, or of its closest recorded parent (`obstacles[2].radius` →
/// `obstacles[2]` → `obstacles`).
fn lookup_span(spans: &Spans, field: &str) -> Option<Range<usize>> {
    let mut f = field;
    loop {
        if let Some(s) = spans.get(f) {
            return Some(s.clone());
        }
        let cut = f.rfind(['.', '['])?;
        f = &f[..cut];
    }
}

/// 1-based line of byte `offset` in `text`.
pub(crate) fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// The dotted key path at byte `offset`, read from the source: the last `[table]` header before
/// it, and the key being defined on its line.
fn path_at(text: &str, span: &Range<usize>) -> String {
    let offset = span.start.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let mut header = String::new();
    for line in text[..line_start].lines() {
        if let Some(h) = header_of(line) {
            header = h;
        }
    }
    let here = text[line_start..].lines().next().unwrap_or("");
    if here.trim_start().starts_with('[') {
        return header_of(here).unwrap_or(header);
    }
    let spanned = text.get(span.clone()).unwrap_or("");
    let is_key = |s: &str| {
        !s.is_empty()
            && s.chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
    };
    let after = text.get(span.end..).unwrap_or("");
    let key = if is_key(spanned) && after.trim_start().starts_with('=') {
        Some(spanned.to_string())
    } else {
        let prefix = &text[line_start..offset];
        prefix.rfind('=').and_then(|eq| {
            let lhs = prefix[..eq].trim_end();
            let start = lhs
                .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '-'))
                .map_or(0, |i| i + 1);
            let k = &lhs[start..];
            is_key(k).then(|| k.to_string())
        })
    };
    match (header.is_empty(), key) {
        (_, None) => header,
        (true, Some(k)) => k,
        (false, Some(k)) => format!("{header}.{k}"),
    }
}

/// The key a syntax error at `span` most likely concerns when [`path_at`] finds none (a dotted
/// or quoted key, a stray character in a key, an array left open): the left-hand side of the
/// `=` on the error's line, quotes and control characters removed, or else that of the nearest
/// line above it that has one; prefixed with the enclosing table's header.
fn key_near(text: &str, span: &Range<usize>) -> Option<String> {
    let offset = span.start.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let clean = |lhs: &str| {
        let k: String = lhs
            .chars()
            .filter(|c| !c.is_control() && !c.is_whitespace() && *c != '"' && *c != '\'')
            .collect();
        (!k.is_empty()).then_some(k)
    };
    let mut header = String::new();
    let mut key = None;
    for line in text[..line_start]
        .lines()
        .chain(text[line_start..].lines().take(1))
    {
        if let Some(h) = header_of(line) {
            header = h;
            key = None;
        } else if let Some((lhs, _)) = line.split_once('=') {
            key = clean(lhs).or(key);
        }
    }
    let key = key?;
    Some(if header.is_empty() {
        key
    } else {
        format!("{header}.{key}")
    })
}

fn header_of(line: &str) -> Option<String> {
    let t = line.trim();
    t.starts_with('[').then(|| {
        t.trim_start_matches('[')
            .split(']')
            .next()
            .unwrap_or("")
            .trim()
            .to_string()
    })
}

fn syntax_error(text: &str, origin: &str, e: &toml::de::Error) -> ScenarioError {
    let span = e.span();
    let raw = e.message().trim();
    let first = raw.lines().next().unwrap_or(raw).trim();
    let (message, hint) = if first.is_empty() {
        match text.find(|c: char| c.is_control() && !matches!(c, '\n' | '\r' | '\t')) {
            Some(at) => (
                format!(
                    "control character U+{:04X} at byte {at}",
                    text[at..].chars().next().map_or(0, u32::from)
                ),
                "remove it: TOML allows no control characters outside escapes".into(),
            ),
            None => ("not valid TOML".into(), "fix the TOML syntax".into()),
        }
    } else {
        explain(first)
    };
    // A key the message names (in backticks) when the position names none: a missing or
    // duplicate top-level key.
    let named_key = || {
        let key = first.split('`').nth(1)?;
        (first.starts_with("missing field") || first.starts_with("duplicate key"))
            .then(|| key.to_string())
    };
    ScenarioError {
        origin: origin.into(),
        line: span.as_ref().map(|s| line_of(text, s.start)),
        field: span
            .as_ref()
            .map(|s| path_at(text, s))
            .filter(|f| !f.is_empty())
            .or_else(named_key)
            .or_else(|| span.as_ref().and_then(|s| key_near(text, s)))
            .unwrap_or_default(),
        message,
        hint,
        kind: ErrorKind::Syntax,
    }
}

/// Rephrases serde/toml messages as "what is wrong" and "how to fix it".
fn explain(msg: &str) -> (String, String) {
    if let Some(rest) = msg.strip_prefix("unknown field ") {
        let (name, expected) = rest.split_once(", expected").unwrap_or((rest, ""));
        let expected = expected
            .trim()
            .trim_start_matches("one of")
            .trim()
            .replace('`', "");
        let hint = if expected.is_empty() {
            "remove it".to_string()
        } else {
            format!("remove it, or use one of: {expected}")
        };
        return (format!("unknown key {name}"), hint);
    }
    if let Some(rest) = msg.strip_prefix("unknown variant ") {
        let (name, expected) = rest.split_once(", expected").unwrap_or((rest, ""));
        let expected = expected
            .trim()
            .trim_start_matches("one of")
            .trim()
            .replace('`', "\"");
        return (
            format!("unknown value {}", name.replace('`', "\"")),
            format!("use one of: {expected}"),
        );
    }
    if let Some(rest) = msg.strip_prefix("missing field ") {
        return (
            format!("missing key {rest}"),
            format!("add {} = ...", rest.trim_matches('`')),
        );
    }
    if msg.starts_with("invalid type") || msg.starts_with("invalid value") {
        return (
            msg.replace("f64", "a number")
                .replace("i64", "an integer")
                .replace("usize", "a non-negative integer"),
            "write a value of the expected type".into(),
        );
    }
    if let Some(rest) = msg.strip_prefix("invalid length ") {
        let n = rest.split(',').next().unwrap_or(rest);
        return (
            format!("must be a point [x, y] of exactly two numbers, got {n} elements"),
            "write a point as two numbers, e.g. [10.0, 20.0]".into(),
        );
    }
    (msg.to_string(), "fix the TOML syntax".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) const GOOD: &str = r#"
name = "t"
runs = 3
seed = 5
policy = "unswdst"

[field]
kind = "open"
min = [0.0, 0.0]
max = [200.0, 200.0]

[goal]
center = [10.0, 10.0]
radius = 15.0
criterion = "gcm"

[flock]
n = 10
spawn_min = [60.0, 60.0]
spawn_max = [100.0, 100.0]

[dog]
start = [150.0, 150.0]

[[obstacles]]
center = [40.0, 40.0]
radius = 5.0

[model]
inertia_weight = 0.4
neighbours = "all_others"
"#;

    fn err(text: &str) -> ScenarioError {
        Scenario::from_toml_str(text, "configs/x.toml").unwrap_err()
    }

    #[test]
    fn the_authors_model_takes_its_own_defaults_and_keys() {
        let text = GOOD.replace(
            "[model]\ninertia_weight = 0.4\nneighbours = \"all_others\"",
            "[model]\nkind = \"authors\"\ncohesion_range = 25.0",
        );
        let s = Scenario::from_toml_str(&text, "a.toml").unwrap();
        assert_eq!(s.model.kind, ModelKind::Authors);
        assert_eq!(s.model.cohesion_range.to_bits(), 25.0f64.to_bits());
        // Unset keys take the authors' defaults, not Strömbom's.
        assert_eq!(s.model.sheep_sheep_range.to_bits(), 0.4f64.to_bits());
        assert_eq!(s.model.dog_step.to_bits(), 2.0f64.to_bits());
        // Round trip keeps the kind and the override.
        let back = Scenario::from_toml_str(&s.to_toml_string(), "a.toml").unwrap();
        assert_eq!(back, s);
        // A Strömbom-only key under the authors' kind is an error at its line.
        let bad = text.replace("cohesion_range = 25.0", "neighbours = \"all_others\"");
        let e = err(&bad);
        assert_eq!(e.field(), "model.neighbours");
        assert!(
            e.message().contains("not read by kind = \"authors\""),
            "{e}"
        );
        assert_eq!(
            e.line(),
            Some(line_of(&bad, bad.find("neighbours").unwrap()))
        );
        // And an authors-only key under Strömbom's.
        let e = err(&GOOD.replace("inertia_weight = 0.4", "cohesion_range = 3.0"));
        assert_eq!(e.field(), "model.cohesion_range");
        // An unknown kind.
        let e = err(&text.replace("kind = \"authors\"", "kind = \"vicsek\""));
        assert_eq!(e.field(), "model.kind");
        assert!(e.hint().contains("authors"), "{e}");
    }

    #[test]
    fn goal_radius_rule_and_dog_offset() {
        let text = GOOD
            .replace(
                "radius = 15.0\ncriterion",
                "radius = \"round_sqrt_n\"\ncriterion",
            )
            .replace("start = [150.0, 150.0]", "offset_from_flock = [20.0, 20.0]");
        let s = Scenario::from_toml_str(&text, "r.toml").unwrap();
        // round(√10) = 3; MATLAB's round(sqrt(N), 0) for N = 20, 50, 100: 4, 7, 10.
        assert_eq!(s.goal.radius.to_bits(), 3.0f64.to_bits());
        for (n, r) in [(20, 4.0), (50, 7.0), (100, 10.0), (12, 3.0), (2, 1.0)] {
            assert_eq!(s.with_n(n).goal.radius.to_bits(), f64::to_bits(r), "{n}");
        }
        // The nominal start is spawn_max + offset; the real one follows the spawned flock.
        assert_eq!(s.dog_start, Vec2::new(120.0, 120.0));
        let sheep = [Vec2::new(61.0, 90.0), Vec2::new(85.0, 70.0)];
        assert_eq!(s.dog_start_for(&sheep), Vec2::new(105.0, 110.0));
        let back = Scenario::from_toml_str(&s.to_toml_string(), "r.toml").unwrap();
        assert_eq!(back, s);
        // A radius that disagrees with its rule (only possible from code) is rejected.
        let mut t = s.clone();
        t.flock.n = 50;
        assert_eq!(t.validate().unwrap_err().field, "goal.radius");
        // Both or neither of start / offset_from_flock: an error at the [dog] table.
        let both = text.replace("offset_from_flock", "start = [1.0, 1.0]\noffset_from_flock");
        assert_eq!(err(&both).field(), "dog");
        let e = err(&GOOD.replace("radius = 15.0\ncriterion", "radius = \"huge\"\ncriterion"));
        assert!(e.is_syntax(), "{e}");
    }

    #[test]
    fn parses_a_good_file() {
        let s = Scenario::from_toml_str(GOOD, "g.toml").unwrap();
        assert_eq!(s.name, "t");
        assert_eq!((s.runs, s.seed, s.flock.n), (3, 5, 10));
        assert_eq!(s.goal.criterion, SuccessCriterion::Gcm);
        assert_eq!(s.step_cap(), default_step_cap(10));
        assert_eq!(s.obstacles, vec![Circle::new(Vec2::new(40.0, 40.0), 5.0)]);
        assert!((s.model.inertia_weight - 0.4).abs() < 1e-12);
        assert_eq!(s.model.neighbours, shepherd_flock::NeighbourRule::AllOthers);
        assert!((s.model.attraction_weight - 1.05).abs() < 1e-12);
        assert_eq!(s.policy, PolicyKind::Unswdst);
    }

    #[test]
    fn round_trips_through_toml() {
        let s = Scenario::from_toml_str(GOOD, "g.toml").unwrap();
        let text = s.to_toml_string();
        let back = Scenario::from_toml_str(&text, "back.toml").unwrap();
        assert_eq!(back, s, "{text}");
    }

    #[test]
    fn an_impossibly_large_flock_is_an_error() {
        let e = err(&GOOD.replace("n = 10", "n = 1000000000"));
        assert_eq!(e.field(), "flock.n");
        assert!(e.to_string().contains("must be at most 10000"), "{e}");
        assert!(Scenario::from_toml_str(&GOOD.replace("n = 10", "n = 10000"), "x").is_ok());
    }

    #[test]
    fn n_zero_names_file_line_and_field() {
        let e = err(&GOOD.replace("n = 10", "n = 0"));
        assert_eq!(e.line(), Some(line_of(GOOD, GOOD.find("n = 10").unwrap())));
        assert_eq!(e.field(), "flock.n");
        let s = e.to_string();
        assert!(s.starts_with("configs/x.toml:"), "{s}");
        assert!(s.contains("flock.n: must be at least 1"), "{s}");
        assert!(s.contains("(set n = 1 or more)"), "{s}");
        assert!(!s.contains('\n'));
    }

    #[test]
    fn unknown_key_is_reported_with_its_path_and_the_alternatives() {
        let text = GOOD.replace("radius = 15.0", "radius = 15.0\nradiuss = 3");
        let e = err(&text);
        assert!(e.is_syntax());
        assert_eq!(
            e.line(),
            Some(line_of(&text, text.find("radiuss").unwrap()))
        );
        assert_eq!(e.field(), "goal.radiuss");
        assert!(e.message().contains("unknown key"), "{e}");
        assert!(e.hint().contains("criterion"), "{e}");
        let e = err(&format!("{GOOD}\nbogus = 1\n"));
        assert!(e.field().contains("bogus"), "{e}");
        let text = GOOD.replace("inertia_weight = 0.4", "inertia = 0.4");
        let e = err(&text);
        assert_eq!(e.field(), "model.inertia");
        assert_eq!(
            e.line(),
            Some(line_of(&text, text.find("inertia =").unwrap()))
        );
        assert!(e.hint().contains("inertia_weight"), "{e}");
    }

    #[test]
    fn nan_and_inf_are_rejected_at_their_line() {
        let text = GOOD.replace("radius = 15.0", "radius = nan");
        let e = err(&text);
        assert_eq!(e.field(), "goal.radius");
        assert_eq!(e.line(), Some(line_of(&text, text.find("nan").unwrap())));
        assert!(e.message().contains("finite"), "{e}");
        let text = GOOD.replace("start = [150.0, 150.0]", "start = [inf, 150.0]");
        let e = err(&text);
        assert_eq!(e.field(), "dog.start");
        let text = GOOD.replace("inertia_weight = 0.4", "inertia_weight = -inf");
        let e = err(&text);
        assert_eq!(e.field(), "model.inertia_weight");
        assert_eq!(e.line(), Some(line_of(&text, text.find("-inf").unwrap())));
        assert!(e.hint().contains("inertia_weight = 0.5"), "{e}");
    }

    #[test]
    fn wrong_types_are_rejected_at_their_line() {
        let text = GOOD.replace("n = 10", "n = \"ten\"");
        let e = err(&text);
        assert!(e.is_syntax());
        assert_eq!(
            e.line(),
            Some(line_of(&text, text.find("\"ten\"").unwrap()))
        );
        assert_eq!(e.field(), "flock.n");
        let text = GOOD.replace("inertia_weight = 0.4", "inertia_weight = \"x\"");
        let e = err(&text);
        assert_eq!(e.field(), "model.inertia_weight");
        assert_eq!(e.line(), Some(line_of(&text, text.find("\"x\"").unwrap())));
        let text = GOOD.replace("policy = \"unswdst\"", "policy = \"sheepy\"");
        let e = err(&text);
        assert_eq!(e.field(), "policy");
        assert!(e.hint().contains("strombom"), "{e}");
        let text = GOOD.replace("center = [10.0, 10.0]", "center = [10.0]");
        let e = err(&text);
        assert_eq!(e.field(), "goal.center");
    }

    #[test]
    fn geometric_contradictions() {
        // Goal inside an obstacle.
        let text = GOOD.replace("center = [40.0, 40.0]", "center = [12.0, 12.0]");
        let e = err(&text);
        assert_eq!(e.field(), "obstacles[0].center");
        assert!(e.message().contains("goal"), "{e}");
        assert_eq!(
            e.line(),
            Some(line_of(&text, text.find("[12.0, 12.0]").unwrap()))
        );
        // Spawn region wholly inside an obstacle.
        let text = GOOD.replace(
            "center = [40.0, 40.0]\nradius = 5.0",
            "center = [80.0, 80.0]\nradius = 40.0",
        );
        assert!(err(&text).message().contains("spawn region"));
        // Spawn region outside the field.
        let text = GOOD.replace("spawn_max = [100.0, 100.0]", "spawn_max = [100.0, 300.0]");
        let e = err(&text);
        assert_eq!(e.field(), "flock.spawn_max");
        assert!(e.message().contains("outside the field"), "{e}");
        // Dog inside an obstacle.
        let text = GOOD.replace("start = [150.0, 150.0]", "start = [41.0, 41.0]");
        assert!(err(&text).message().contains("dog"));
        // Reversed field.
        let text = GOOD.replace("max = [200.0, 200.0]", "max = [-5.0, 200.0]");
        assert_eq!(err(&text).field(), "field.max");
        // Negative radius, runs = 0, negative seed.
        let text = GOOD.replace("radius = 5.0", "radius = -5.0");
        assert_eq!(err(&text).field(), "obstacles[0].radius");
        assert_eq!(err(&GOOD.replace("runs = 3", "runs = 0")).field(), "runs");
        assert_eq!(err(&GOOD.replace("seed = 5", "seed = -1")).field(), "seed");
    }

    #[test]
    fn missing_sections_and_bad_syntax() {
        let text = GOOD.replace("[dog]\nstart = [150.0, 150.0]\n", "");
        let e = err(&text);
        assert!(e.message().contains("missing key `dog`"), "{e}");
        let e = err("name = \n");
        assert!(e.line().is_some(), "{e}");
        assert!(e.is_syntax());
    }

    #[test]
    fn io_error_names_the_path() {
        let e = Scenario::load(Path::new("/nonexistent/dir/x.toml")).unwrap_err();
        assert!(e.is_io());
        assert!(
            e.to_string().starts_with("/nonexistent/dir/x.toml: "),
            "{e}"
        );
    }

    #[test]
    fn path_from_source() {
        let t = "a = 1\n[goal]\nradius = x\n";
        let off = t.find('x').unwrap();
        assert_eq!(path_at(t, &(off..off + 1)), "goal.radius");
        let off = t.find("radius").unwrap();
        assert_eq!(path_at(t, &(off..off + 6)), "goal.radius");
        assert_eq!(path_at(t, &(0..1)), "a");
        assert_eq!(line_of(t, off), 3);
    }

    mod props {
        use super::*;
        use proptest::prelude::*;

        fn point(lo: f64, hi: f64) -> impl Strategy<Value = Vec2> {
            (lo..hi, lo..hi).prop_map(|(x, y)| Vec2::new(x, y))
        }

        prop_compose! {
            fn scenario()(
                n in 1usize..300,
                runs in 1usize..50,
                seed in 0..=MAX_SEED,
                radius in 0.5f64..40.0,
                goal in point(0.0, 50.0),
                spawn in point(100.0, 150.0),
                size in (0.0f64..40.0, 0.0f64..40.0),
                dog in point(190.0, 199.0),
                obstacles in proptest::collection::vec((point(60.0, 90.0), 0.1f64..9.0), 0..5),
                gcm in any::<bool>(),
                cap in proptest::option::of(1u64..100_000),
                policy in prop_oneof![Just(PolicyKind::Strombom), Just(PolicyKind::Unswdst), Just(PolicyKind::Unswdst1)],
                inertia in proptest::option::of(0.0f64..2.0),
                population in proptest::option::of(4usize..100),
                kind in prop_oneof![Just(FieldKind::Open), Just(FieldKind::Paddock)],
                nav in proptest::option::of((any::<bool>(), any::<bool>(), 1u64..50, proptest::option::of(0.0f64..20.0))),
            ) -> Scenario {
                let mut model = ModelParams::default();
                if let Some(h) = inertia {
                    model.inertia_weight = h;
                }
                let mut planner = Unswdst1Config::default();
                if let Some(p) = population {
                    planner.population = p;
                }
                Scenario {
                    name: format!("p{n}"),
                    description: "a \"quoted\" description".into(),
                    runs,
                    seed,
                    field: FieldSpec { kind, min: Vec2::ZERO, max: Vec2::splat(200.0) },
                    goal: GoalSpec {
                        center: goal,
                        radius,
                        radius_rule: None,
                        criterion: if gcm { SuccessCriterion::Gcm } else { SuccessCriterion::AllSheep },
                        max_steps: cap,
                    },
                    flock: FlockSpec { n, spawn_min: spawn, spawn_max: spawn + Vec2::new(size.0, size.1) },
                    dog_start: dog,
                    dog_offset_from_flock: None,
                    obstacles: obstacles.into_iter().map(|(c, r)| Circle::new(c, r)).collect(),
                    model,
                    policy,
                    planner,
                    navigation: nav.map(|(route, escape, after, clearance)| NavigationConfig {
                        route,
                        escape,
                        escape_after: after,
                        clearance,
                        ..NavigationConfig::robust()
                    }),
                }
            }
        }

        proptest! {
            #[test]
            fn valid_scenarios_round_trip_through_toml(s in scenario()) {
                prop_assert!(s.validate().is_ok(), "{:?}", s.validate());
                let text = s.to_toml_string();
                let back = Scenario::from_toml_str(&text, "rt.toml");
                prop_assert_eq!(back.as_ref(), Ok(&s), "{}", text);
            }

            #[test]
            fn any_n_below_one_or_nonfinite_radius_is_rejected(s in scenario(), bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), -100.0f64..=0.0]) {
                let mut z = s.clone();
                z.flock.n = 0;
                prop_assert_eq!(z.validate().unwrap_err().field, "flock.n");
                let mut r = s;
                r.goal.radius = bad;
                prop_assert_eq!(r.validate().unwrap_err().field, "goal.radius");
            }
        }
    }
}
