//! The paper's path problem ("Evaluation") as a [`shepherd_de::Problem`].

use crate::bounds::FieldBounds;
use crate::error::{ProblemError, ProblemErrorKind};
use crate::grid::{CircleGrid, Item};
use crate::initial::{grid_route, side_guesses, InitialPaths, BEND_GUESSES};
use serde::{Deserialize, Serialize};
use shepherd_de::{Evaluation, Problem};
use shepherd_geom::math::Vec2;
#[cfg(doc)]
use shepherd_geom::polyline_length;
use shepherd_geom::{point_segment_distance, Circle, PathError, PathSampler};

/// The largest sample count `P` a [`PathProblem`] accepts: the samples of one evaluation live
/// in a stack array of this many points (8 KiB), so evaluation never allocates.
pub const MAX_SAMPLES: usize = 512;

/// The largest number of circles a [`PathProblem`] accepts (stage 1: sheep + obstacles).
/// Building the culling grid costs ≤ 128² cell tests per circle and its memory grows with the
/// cells each circle reaches (≲ 150 MB at this count in the worst arrangement); an evaluation
/// tests each sample against the circles of its cell. 10 000 random obstacles made one stage-2
/// plan take minutes; 2 000 is far above any scene of the paper (≤ 80 sheep + 13 obstacles).
pub const MAX_CIRCLES: usize = 2_000;

/// Paths with at most this many samples use a per-thread scratch buffer of this size (zeroing
/// even a small stack buffer, 3 KiB with the segment lengths, cost ≈ 200 instructions per
/// evaluation of ≈ 9 k); longer ones a zeroed stack buffer of [`MAX_SAMPLES`].
const SMALL_SAMPLES: usize = 128;

/// The coarse pass of an evaluation against a feasible incumbent tests every
/// `COARSE_STRIDE`-th sample (and the last): 12 of the paper's 100.
const COARSE_STRIDE: usize = 9;

/// Relative slack of the coarse length test. The chords through a subset of the samples are
/// never longer than the polyline through all of them in exact arithmetic; as computed, each
/// distance is within ≈ 3 ulp and each sum of `P` terms within `P` ulp of exact, so the coarse
/// sum exceeds the full one by at most ≈ (P + 6)·2⁻⁵³ relative (≈ 10⁻¹⁴ at P = 512):
/// `1e-9` is far above that, and rejects only trials longer than the incumbent anyway.
const COARSE_MARGIN: f64 = 1e-9;

thread_local! {
    /// The samples and segment lengths of one evaluation (every entry used is overwritten
    /// before it is read, so what a previous evaluation left there does not matter).
    static SCRATCH: std::cell::RefCell<([Vec2; SMALL_SAMPLES], [f64; SMALL_SAMPLES])> =
        const { std::cell::RefCell::new(([Vec2::ZERO; SMALL_SAMPLES], [0.0; SMALL_SAMPLES])) };
}

/// Shape of the decision vector and of the sampled path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PathConfig {
    /// Number of way-points `D` (the paper: 3).
    pub waypoints: usize,
    /// Number of samples `P` along the spline (the paper: 100).
    pub samples: usize,
    /// The paths the DE's initial population starts from (default: the straight line and
    /// four bends of it, then uniform; the paper: all uniform).
    pub initial: InitialPaths,
    /// Where the violation is measured: at the samples (default, the paper) or along the
    /// segments between them ([`ClearanceCheck`]).
    pub check: ClearanceCheck,
}

/// Where a path's clearance from the circles is checked.
///
/// The paper checks its `P` samples only, so a path can cut a circle's edge between two
/// samples and still be reported feasible: re-sampling feasible best paths of the Table-2
/// stage-2 problems at 500 points found intrusions up to ≈ 3e-4. `Segments` measures the
/// violation on the polyline between the samples instead, so a path reported feasible keeps
/// its clearance everywhere along the polyline the dog or flock follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ClearanceCheck {
    /// At the samples (the paper): `ψ` as in [`PathProblem`]'s documentation.
    #[default]
    Samples,
    /// Along each polyline segment: `ψ = Σ_segments L_j Σ_circles max((r + R − d_j)/r, 0)`
    /// with `d_j` the distance from the circle's centre to segment `j` and `L_j` its length
    /// (each term floored at the smallest positive float when `d_j < r + R`, as for the
    /// samples). Every sample in violation makes the segments beside it violate, so a path
    /// feasible here is feasible at its samples too. Each segment is tested against every
    /// circle (no grid): slower, see the README's "Clearance between samples".
    Segments,
}

impl Default for PathConfig {
    fn default() -> Self {
        Self {
            waypoints: 3,
            samples: shepherd_geom::DEFAULT_SAMPLES,
            initial: InitialPaths::default(),
            check: ClearanceCheck::default(),
        }
    }
}

/// The paper's path problem: `D` way-points in the field between a fixed start and target.
///
/// * **Decision vector**: `[x₁, y₁, …, x_D, y_D]`, as [`PathSampler::sample_flat_into`]
///   expects; every `x` is bounded by the field's `x` range, every `y` by its `y` range.
/// * **Objective**: the polyline length of the `P` samples of the not-a-knot spline through
///   start, way-points and target (geom's [`PathSampler`]).
/// * **Violation**: `ψ = Σ_samples w_i Σ_circles max(1 − (d − R)/r, 0)` with `w_i` the arc-length
///   weight of sample `i` (half the two polyline segments beside it; **a deviation from the
///   paper**, which has `w_i = 1`: the unweighted sum counts samples, and a longer path spaces
///   its `P` samples further apart, so the same intrusion costs less on a longer path and the
///   infeasible phase drifts toward detours; `Σ w_i·term ≈ ∫ term ds` does not depend on the
///   path's length or parametrisation), `d` the distance from
///   the sample to the circle's centre, `r` its radius and `R` the *offset*: `R = 0` in stage 1
///   (paper eq. `vio`, `max(1 − d/r, 0)`), `R = R_flock` in stage 2 (eq. `vio2`, implemented
///   as written). The term is `(r + R − d)/r`: positive exactly while the flock circle of
///   radius `R` around the sample overlaps the obstacle (`d < r + R`), also when the sample
///   itself is outside the obstacle — which is the point of `vio2`. So `ψ = 0` exactly when
///   every sample's flock circle clears every obstacle (`d ≥ r + R`); the literal formula has
///   that property and no deviation is needed. (It grows past 1 for `d < R`, harmlessly: it
///   stays decreasing in `d`.) Two implementation details: the sum (not the mean of the
///   public Yarpiz code; the scale changes no comparison), and a term whose `d² < (r + R)²`
///   is floored at the smallest positive float, so that `ψ > 0` ⇔ some sample has
///   `|p − c|² < (r + R)²` holds bit-exactly even where `sqrt` rounds `d` up to `r + R` (the
///   weighted term of a violating sample is floored the same way, so a zero-length segment
///   cannot hide it).
///
/// Evaluation allocates nothing (a per-thread scratch buffer, or a stack buffer of at most
/// [`MAX_SAMPLES`] points) and tests a
/// sample only against the circles of its cell of a uniform grid (circles bucketed by the cells
/// their `r + R` disc meets). The problem is immutable, hence `Sync`.
///
/// # Examples
///
/// Stage 2 with one obstacle on the straight line: the line is infeasible, the paper's DE
/// (population 30, 150 generations, `D = 3`) finds a detour close to the exact optimum.
///
/// ```
/// use shepherd_de::{De, Problem};
/// use shepherd_geom::{Circle, Vec2};
/// use shepherd_planning::{exact_shortest_path, FieldBounds, PathConfig, PathProblem};
///
/// let (gcm, goal) = (Vec2::new(80.0, 80.0), Vec2::ZERO);
/// let obstacles = [Circle::new(Vec2::new(40.0, 40.0), 10.0)];
/// let field = FieldBounds::square(200.0);
/// let problem = PathProblem::stage2(gcm, goal, &obstacles, 5.0, field, PathConfig::default())?;
/// assert_eq!(problem.dimension(), 6); // [x1, y1, x2, y2, x3, y3]
///
/// // Way-points on the straight line: length 80·√2, through the obstacle.
/// let straight = problem.evaluate(&[60.0, 60.0, 40.0, 40.0, 20.0, 20.0])?;
/// assert!((straight.objective - 80.0 * 2f64.sqrt()).abs() < 1e-9);
/// assert!(!straight.is_feasible());
///
/// let best = De::builder().build()?.solve(&problem, 42)?;
/// assert!(best.is_feasible());
/// let exact = exact_shortest_path(gcm, goal, &obstacles, 5.0)?;
/// assert!(best.objective > straight.objective && best.objective < 1.05 * exact.length);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PathProblem {
    start: Vec2,
    target: Vec2,
    bounds: FieldBounds,
    sampler: PathSampler,
    /// Every [`COARSE_STRIDE`]-th sample of `sampler` and the last (the coarse pass of
    /// [`evaluate_against_feasible`](Self::evaluate_against_feasible)).
    coarse: PathSampler,
    circles: Vec<Circle>,
    offset: f64,
    grid: CircleGrid,
    initial: InitialPaths,
    /// [`InitialPaths::Routed`]' paths round the blocking circles (empty otherwise).
    side_guesses: Vec<Vec<f64>>,
    check: ClearanceCheck,
    /// Every circle as the violation needs it (for [`ClearanceCheck::Segments`]).
    items: Vec<Item>,
}

impl PathProblem {
    /// A problem among `circles` with violation offset `offset` (`R` above; 0 for stage 1).
    ///
    /// # Errors
    /// See [`ProblemError`]; more than [`MAX_CIRCLES`] circles is
    /// an error too ([`ProblemError::circle_count`]). The start or target inside a circle is *not* an
    /// error: the DE then minimises the violation.
    pub fn new(
        start: Vec2,
        target: Vec2,
        circles: &[Circle],
        offset: f64,
        bounds: FieldBounds,
        config: PathConfig,
    ) -> Result<Self, ProblemError> {
        if !bounds.is_valid() {
            return Err(ProblemError::new(ProblemErrorKind::InvalidBounds));
        }
        for (name, p) in [("start", start), ("target", target)] {
            if !(p.is_finite() && bounds.contains(p)) {
                return Err(ProblemError::new(ProblemErrorKind::EndpointOutside(name)));
            }
        }
        if config.waypoints == 0 {
            return Err(ProblemError::new(ProblemErrorKind::NoWaypoints));
        }
        if !(2..=MAX_SAMPLES).contains(&config.samples) {
            return Err(ProblemError::new(ProblemErrorKind::Samples {
                got: config.samples,
                max: MAX_SAMPLES,
            }));
        }
        if !(offset.is_finite() && offset >= 0.0) {
            return Err(ProblemError::new(ProblemErrorKind::InvalidFlockRadius));
        }
        if circles.len() > MAX_CIRCLES {
            return Err(ProblemError::new(ProblemErrorKind::TooManyCircles {
                got: circles.len(),
                max: MAX_CIRCLES,
            }));
        }
        for (index, c) in circles.iter().enumerate() {
            if !(c.center.is_finite() && c.radius.is_finite() && c.radius > 0.0) {
                return Err(ProblemError::new(ProblemErrorKind::InvalidCircle { index }));
            }
        }
        let sampler = PathSampler::with_samples(config.waypoints, config.samples)?;
        let items: Vec<Item> = circles
            .iter()
            .map(|c| Item::new(c.center, c.radius + offset, c.radius))
            .collect();
        let grid = CircleGrid::new(bounds.min, bounds.max, &items);
        let check = config.check;
        Ok(Self {
            start,
            target,
            bounds,
            coarse: sampler.strided(COARSE_STRIDE),
            sampler,
            circles: circles.to_vec(),
            offset,
            grid,
            initial: config.initial,
            side_guesses: match config.initial {
                InitialPaths::Routed => {
                    let route =
                        grid_route(start, target, circles, offset, bounds, config.waypoints);
                    let sides = side_guesses(start, target, circles, offset, config.waypoints);
                    route.into_iter().chain(sides).collect()
                }
                InitialPaths::Uniform | InitialPaths::StraightAndBends => Vec::new(),
            },
            check,
            items: match check {
                ClearanceCheck::Segments => items,
                ClearanceCheck::Samples => Vec::new(),
            },
        })
    }

    /// Stage 1: the dog's path from `dog` to the driving point `target`, every sheep a circle
    /// of radius `safety_radius`, plus the obstacles (paper eq. `vio`). Circle indices in errors
    /// count the sheep first, then the obstacles.
    ///
    /// # Errors
    /// As [`PathProblem::new`]; an error ([`ProblemError::circle_count`]) if sheep + obstacles
    /// exceed [`MAX_CIRCLES`].
    pub fn stage1(
        dog: Vec2,
        target: Vec2,
        sheep: &[Vec2],
        safety_radius: f64,
        obstacles: &[Circle],
        bounds: FieldBounds,
        config: PathConfig,
    ) -> Result<Self, ProblemError> {
        let got = sheep.len() + obstacles.len();
        if got > MAX_CIRCLES {
            return Err(ProblemError::new(ProblemErrorKind::TooManyCircles {
                got,
                max: MAX_CIRCLES,
            }));
        }
        let circles: Vec<Circle> = sheep
            .iter()
            .map(|&s| Circle::new(s, safety_radius))
            .chain(obstacles.iter().copied())
            .collect();
        Self::new(dog, target, &circles, 0.0, bounds, config)
    }

    /// Stage 2: the flock's path from its centre of mass `gcm` to `goal`, keeping a circle of
    /// radius `flock_radius` clear of the obstacles (paper eq. `vio2`).
    ///
    /// # Errors
    /// As [`PathProblem::new`] (at most [`MAX_CIRCLES`] obstacles).
    pub fn stage2(
        gcm: Vec2,
        goal: Vec2,
        obstacles: &[Circle],
        flock_radius: f64,
        bounds: FieldBounds,
        config: PathConfig,
    ) -> Result<Self, ProblemError> {
        Self::new(gcm, goal, obstacles, flock_radius, bounds, config)
    }

    /// Start of every path.
    pub fn start(&self) -> Vec2 {
        self.start
    }

    /// End of every path.
    pub fn target(&self) -> Vec2 {
        self.target
    }

    /// The field (the search bounds).
    pub fn field(&self) -> FieldBounds {
        self.bounds
    }

    /// The violation circles, un-inflated.
    pub fn circles(&self) -> &[Circle] {
        &self.circles
    }

    /// The violation offset `R` (0 in stage 1, `R_flock` in stage 2): a sample clears a circle
    /// iff its distance to the centre is ≥ radius + offset.
    pub fn offset(&self) -> f64 {
        self.offset
    }

    /// The way-point sampler.
    pub fn sampler(&self) -> &PathSampler {
        &self.sampler
    }

    /// The sampled path of decision vector `x` (allocates; for reports and tests).
    ///
    /// # Errors
    /// A wrong length or a non-finite coordinate.
    pub fn sample(&self, x: &[f64]) -> Result<Vec<Vec2>, PathError> {
        let mut out = vec![Vec2::ZERO; self.sampler.samples()];
        self.sampler
            .sample_flat_into(self.start, x, self.target, &mut out)?;
        Ok(out)
    }

    /// The violation `ψ` of already sampled points (see the type's documentation).
    pub fn violation_of(&self, samples: &[Vec2]) -> f64 {
        let beside = |i: usize| {
            let before = if i > 0 {
                samples[i].distance(samples[i - 1])
            } else {
                0.0
            };
            before + samples.get(i + 1).map_or(0.0, |&q| samples[i].distance(q))
        };
        self.violation_weighted(samples, beside, f64::INFINITY)
    }

    /// `ψ` of `samples`, with `beside(i)` the length of the (one or two) polyline segments
    /// that meet at sample `i`, twice its arc-length weight.
    ///
    /// Stops as soon as the partial sum exceeds `limit` (every term is ≥ 0, so the total would
    /// too) and returns that partial sum; `limit = ∞` computes the whole sum.
    #[inline]
    fn violation_weighted(
        &self,
        samples: &[Vec2],
        beside: impl Fn(usize) -> f64,
        limit: f64,
    ) -> f64 {
        if self.check == ClearanceCheck::Segments {
            return self.violation_of_segments(samples, limit);
        }
        let mut psi = 0.0;
        for (i, &p) in samples.iter().enumerate() {
            let cand = self.grid.candidates(p);
            if cand.is_empty() {
                continue;
            }
            let mut t = 0.0;
            for it in cand {
                let d2 = p.distance_squared(it.center);
                if d2 < it.reach2 {
                    t += ((it.reach - d2.sqrt()) * it.inv_r).max(f64::MIN_POSITIVE);
                }
            }
            if t > 0.0 {
                // Arc-length weight: half the polyline segments on either side of the sample
                // (deviation from eq. vio/vio2, see the crate README). Floored so that an
                // infeasible sample always counts.
                psi += (t * 0.5 * beside(i)).max(f64::MIN_POSITIVE);
                if psi > limit {
                    return psi;
                }
            }
        }
        psi
    }

    /// [`ClearanceCheck::Segments`]' `ψ` of the polyline `samples`, stopping once the partial
    /// sum exceeds `limit` (as [`violation_weighted`](Self::violation_weighted)).
    fn violation_of_segments(&self, samples: &[Vec2], limit: f64) -> f64 {
        let mut psi = 0.0;
        for w in samples.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = a.distance(b);
            let mut t = 0.0;
            for it in &self.items {
                // Every point of the segment is within `len` of `a`: a centre farther than
                // `reach + len` from `a` cannot reach it.
                let far = it.reach + len;
                if a.distance_squared(it.center) >= far * far {
                    continue;
                }
                let d = point_segment_distance(it.center, a, b);
                if d < it.reach {
                    t += ((it.reach - d) * it.inv_r).max(f64::MIN_POSITIVE);
                }
            }
            if t > 0.0 {
                psi += (t * len).max(f64::MIN_POSITIVE);
                if psi > limit {
                    return psi;
                }
            }
        }
        psi
    }

    /// Samples `x` into `buf`, computes the segment lengths once into `seg` (summed in order
    /// for the length, as [`polyline_length`]; reused as the violation's arc-length weights),
    /// then the violation.
    ///
    /// Against an `incumbent` ([`Problem::evaluate_against`]'s contract: a trial that certainly
    /// loses may get any evaluation that loses too), the work stops once the trial is known to
    /// lose: a feasible incumbent beats any longer path (the violation is then not computed and
    /// reported as infinite) and any path with a violating sample (the violation stops at the
    /// first one); an infeasible incumbent beats any path whose partial violation already
    /// exceeds its own.
    fn evaluate_in(
        &self,
        x: &[f64],
        buf: &mut [Vec2],
        seg: &mut [f64],
        incumbent: Option<&Evaluation>,
    ) -> Result<Evaluation, PathError> {
        // An invalid incumbent (NaN, negative violation) loses to every valid trial, whose
        // evaluation must then be exact: no cut.
        let incumbent = incumbent.filter(|i| !i.objective.is_nan() && i.violation >= 0.0);
        if let Some(inc) = incumbent.filter(|i| i.is_feasible()) {
            if self.check == ClearanceCheck::Samples {
                return self.evaluate_against_feasible(x, buf, inc.objective);
            }
        }
        let n = self.sampler.samples();
        let out = &mut buf[..n];
        self.sampler
            .sample_flat_into(self.start, x, self.target, out)?;
        let seg = &mut seg[..n - 1];
        for (s, w) in seg.iter_mut().zip(out.windows(2)) {
            *s = w[0].distance(w[1]);
        }
        let length: f64 = seg.iter().sum();
        let limit = match incumbent {
            Some(inc) if inc.is_feasible() => {
                if length > inc.objective {
                    return Ok(Evaluation {
                        objective: length,
                        violation: f64::INFINITY,
                    });
                }
                0.0
            }
            Some(inc) => inc.violation,
            None => f64::INFINITY,
        };
        // The same bits as `violation_of`'s distances: `a − b` is exactly `−(b − a)`.
        let beside = |i: usize| {
            let before = if i > 0 { seg[i - 1] } else { 0.0 };
            before + seg.get(i).copied().unwrap_or(0.0)
        };
        let violation = self.violation_weighted(out, beside, limit);
        Ok(Evaluation {
            objective: length,
            violation,
        })
    }

    /// Whether sample `p` violates some circle (`|p − c|² < (r + R)²`): exactly when its
    /// term in [`violation_weighted`](Self::violation_weighted) is positive.
    #[inline]
    fn violates(&self, p: Vec2) -> bool {
        self.grid
            .candidates(p)
            .iter()
            .any(|it| p.distance_squared(it.center) < it.reach2)
    }

    /// [`evaluate_in`](Self::evaluate_in) against a feasible incumbent of length `best`, at the
    /// samples ([`ClearanceCheck::Samples`]). The trial wins only if it is feasible and its
    /// length is ≤ `best`, so its violation is needed only as "zero or not", and it loses as
    /// soon as one sample violates or its length is certainly above `best`:
    ///
    /// 1. **Coarse**: every [`COARSE_STRIDE`]-th sample and the last
    ///    ([`PathSampler::strided`], bit for bit the full path's samples):
    ///    one violating → lost; the polyline through them (never longer than the full one, up
    ///    to rounding: [`COARSE_MARGIN`]) longer than `best` → lost.
    /// 2. **Full**: all `P` samples, the length summed in order as always (a partial sum above
    ///    `best` → lost: the sum of non-negative terms never decreases), each sample tested.
    ///
    /// A winner gets the true evaluation (its length, violation 0), a loser its partial length
    /// with an infinite violation: [`Problem::evaluate_against`]'s contract, so the run is the
    /// same bit for bit as with full evaluations (`tests/problem.rs` compares both on every
    /// trial). Measured (callgrind, `benches/icount.rs`, seed 1): of 4 500 trials of the
    /// stage-2 benchmark 3 270 lose to a feasible incumbent, 2 451 of them already on the
    /// 12 coarse samples; see the crate README's "Evaluation cost".
    fn evaluate_against_feasible(
        &self,
        x: &[f64],
        buf: &mut [Vec2],
        best: f64,
    ) -> Result<Evaluation, PathError> {
        let lost = |objective: f64| {
            Ok(Evaluation {
                objective,
                violation: f64::INFINITY,
            })
        };
        let coarse = &mut buf[..self.coarse.samples()];
        self.coarse
            .sample_flat_into(self.start, x, self.target, coarse)?;
        let coarse = &*coarse;
        // The length first: 11 distances cost less than 12 grid look-ups.
        let mut chords = 0.0;
        for w in coarse.windows(2) {
            chords += w[0].distance(w[1]);
        }
        if chords > best * (1.0 + COARSE_MARGIN) {
            return lost(chords);
        }
        if coarse.iter().any(|&p| self.violates(p)) {
            return lost(0.0);
        }
        let n = self.sampler.samples();
        let out = &mut buf[..n];
        self.sampler
            .sample_flat_into(self.start, x, self.target, out)?;
        let mut length = 0.0;
        // Two segments at a time, in a form the compiler packs into one `sqrtpd` (each lane is
        // `w[0].distance(w[1])`'s `sqrt(dx·dx + dy·dy)`, correctly rounded, so the same bits),
        // summed in order: the square roots were ≈ 1/4 of a full pass (perf, `reproduce`).
        let pairs = out.windows(3).step_by(2);
        for w in pairs {
            let (a, b, c) = (w[0], w[1], w[2]);
            let dx = [a.x - b.x, b.x - c.x];
            let dy = [a.y - b.y, b.y - c.y];
            let q = [dx[0] * dx[0] + dy[0] * dy[0], dx[1] * dx[1] + dy[1] * dy[1]];
            let d = [q[0].sqrt(), q[1].sqrt()];
            length += d[0];
            if length > best {
                return lost(length);
            }
            length += d[1];
            if length > best {
                return lost(length);
            }
        }
        if n.is_multiple_of(2) {
            length += out[n - 2].distance(out[n - 1]);
            if length > best {
                return lost(length);
            }
        }
        // The samples the coarse pass has not tested: every `COARSE_STRIDE`-th one and the
        // last are clear already.
        let mut i = 1;
        while i < n - 1 {
            let end = (i + COARSE_STRIDE - 1).min(n - 1);
            if out[i..end].iter().any(|&p| self.violates(p)) {
                return lost(length);
            }
            i = end + 1;
        }
        Ok(Evaluation {
            objective: length,
            violation: 0.0,
        })
    }

    /// [`evaluate_in`](Self::evaluate_in) on the per-thread scratch buffer (or a stack buffer).
    fn evaluate_cut(
        &self,
        x: &[f64],
        incumbent: Option<&Evaluation>,
    ) -> Result<Evaluation, PathError> {
        if self.sampler.samples() <= SMALL_SAMPLES {
            SCRATCH.with_borrow_mut(|(buf, seg)| self.evaluate_in(x, buf, seg, incumbent))
        } else {
            let (buf, seg) = (&mut [Vec2::ZERO; MAX_SAMPLES], &mut [0.0; MAX_SAMPLES]);
            self.evaluate_in(x, buf, seg, incumbent)
        }
    }
}

impl Problem for PathProblem {
    type Error = PathError;

    fn dimension(&self) -> usize {
        2 * self.sampler.waypoints()
    }

    fn bounds(&self, j: usize) -> (f64, f64) {
        if j.is_multiple_of(2) {
            (self.bounds.min.x, self.bounds.max.x)
        } else {
            (self.bounds.min.y, self.bounds.max.y)
        }
    }

    fn initial_guess(&self, k: usize, x: &mut [f64]) -> bool {
        if self.initial.guess(k, self.start, self.target, x) {
            return true;
        }
        match k
            .checked_sub(BEND_GUESSES)
            .and_then(|j| self.side_guesses.get(j))
        {
            Some(g) if self.initial == InitialPaths::Routed && g.len() == x.len() => {
                x.copy_from_slice(g);
                true
            }
            _ => false,
        }
    }

    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
        self.evaluate_cut(x, None)
    }

    /// Stops as soon as the trial is known to lose (see `evaluate_in`): the violation is ≈ 2/3
    /// of an evaluation's work.
    fn evaluate_against(
        &self,
        x: &[f64],
        incumbent: &Evaluation,
    ) -> Result<Evaluation, Self::Error> {
        self.evaluate_cut(x, Some(incumbent))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIELD: FieldBounds = FieldBounds::square(100.0);

    /// The losing answers of the cuts against a feasible incumbent, each the one its pass
    /// gives (the documentation of `evaluate_against_feasible`): a loser's value is free by
    /// the contract, so only these pin that each cut takes effect (the plans are the same
    /// without them; disabling the coarse length cut alone costs +9.7 % instructions on the
    /// stage-2 benchmark, inside `.ci/icount.py`'s 10 % tolerance).
    #[test]
    fn each_cut_answers_a_loser_from_its_own_pass() {
        let (s, t) = (Vec2::new(5.0, 5.0), Vec2::new(95.0, 90.0));
        let circle = Circle::new(Vec2::new(50.0, 50.0), 4.0);
        let p = PathProblem::new(s, t, &[circle], 0.0, FIELD, PathConfig::default()).unwrap();
        let coarse_of = |x: &[f64]| {
            let mut buf = vec![Vec2::ZERO; p.coarse.samples()];
            p.coarse.sample_flat_into(s, x, t, &mut buf).unwrap();
            buf
        };
        // Summed as the coarse pass does, in order from 0.
        let chords_of = |q: &[Vec2]| q.windows(2).fold(0.0, |a, w| a + w[0].distance(w[1]));
        let feasible = |objective| Evaluation {
            objective,
            violation: 0.0,
        };
        // A zig-zag far longer than the incumbent: lost on the coarse chords.
        let zigzag = [90.0, 10.0, 10.0, 90.0, 90.0, 10.0];
        let chords = chords_of(&coarse_of(&zigzag));
        let e = p.evaluate_against(&zigzag, &feasible(130.0)).unwrap();
        assert!(chords > 130.0);
        assert_eq!(
            (e.objective.to_bits(), e.violation),
            (chords.to_bits(), f64::INFINITY)
        );
        // Through the circle's centre and short: lost on a coarse sample, length not summed.
        let through = [35.0, 35.0, 50.0, 50.0, 65.0, 65.0];
        assert!(coarse_of(&through).iter().any(|&q| p.violates(q)));
        let e = p.evaluate_against(&through, &feasible(1e6)).unwrap();
        assert_eq!((e.objective, e.violation), (0.0, f64::INFINITY));
        // Clear and a little longer than the incumbent: the coarse chords pass, the full sum
        // stops at the first partial length above it (here the last segment's), a loser.
        let around = [20.0, 60.0, 40.0, 75.0, 70.0, 85.0];
        let exact = p.evaluate(&around).unwrap();
        assert_eq!(exact.violation.to_bits(), 0.0f64.to_bits());
        let best = exact.objective - 1e-3;
        assert!(chords_of(&coarse_of(&around)) <= best);
        let e = p.evaluate_against(&around, &feasible(best)).unwrap();
        assert!(
            e.objective > best && e.objective <= exact.objective,
            "{e:?} vs {exact:?}"
        );
        assert_eq!(e.violation.to_bits(), f64::INFINITY.to_bits());
        // Equal to the incumbent: the exact evaluation (a tie wins).
        let e = p
            .evaluate_against(&around, &feasible(exact.objective))
            .unwrap();
        assert_eq!(
            (e.objective.to_bits(), e.violation),
            (exact.objective.to_bits(), 0.0)
        );
    }
}
