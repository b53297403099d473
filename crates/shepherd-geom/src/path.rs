//! The paper's way-point path: splines through start, way-points and target, sampled.

use crate::error::{PathError, PathErrorKind};
use crate::math::{Real, Vec2};
use crate::spline::CubicSpline;

/// The number of samples the paper uses (`p_max = 100`).
pub const DEFAULT_SAMPLES: usize = 100;

/// The largest weight matrix (`samples × (waypoints + 2)` entries) a [`PathSampler`] accepts:
/// 2²⁴ entries, 128 MiB. Far above any sensible path (the paper's is 100 × 5); it exists so that
/// absurd sizes are a typed error rather than an allocation failure.
pub const MAX_WEIGHTS: usize = 1 << 24;

/// Turns `D` way-points plus a start and a target into the paper's sampled path ("Evaluation",
/// steps 1–5): knots `t = linspace(0, 1, D+2)`, `x(t)` and `y(t)` MATLAB not-a-knot splines
/// through `[start, w_1, …, w_D, target]`, sampled at `linspace(0, 1, P)`.
///
/// # Why a weight matrix
/// The knots depend only on `D` and the sample positions only on `P`, and a spline is linear in
/// its values. So the whole chain "solve the spline, evaluate at P points" is one fixed
/// `P × (D+2)` matrix `W`, computed once here (row `p` holds the values at `t_p` of the splines
/// through the unit vectors). Sampling is then `samples[p] = Σ_j W[p][j] · points[j]`, a small
/// matrix–vector product with no allocation, no branching and no tridiagonal solve: what the
/// optimiser, which samples millions of paths, needs. It agrees with [`CubicSpline`] evaluation to
/// rounding error (tested), not bit for bit: the sums are associated differently.
///
/// The first and last rows are set to the unit vectors, so the path starts *exactly* at `start`
/// and ends *exactly* at `target` (a spline evaluated at `t = 1` through its last piece is only
/// within rounding of the target; the goal test and the path length should not depend on that).
/// Samples that fall on an interior knot are already exact, because `ppval` evaluates a knot at
/// `s = 0` of the piece to its right.
///
/// A sampler is immutable after construction, so one can be shared by all threads (`Sync`).
#[derive(Debug, Clone, PartialEq)]
pub struct PathSampler {
    waypoints: usize,
    samples: usize,
    knots: Vec<Real>,
    params: Vec<Real>,
    /// Row-major `samples × (waypoints + 2)`.
    weights: Vec<Real>,
    /// The same weights in blocks of [`LANES`] samples: block `b`, column `j` is
    /// `blocks[b * (waypoints + 2) + j]`, holding `W[b·LANES + l][j]` in lane `l` (zero past the
    /// last sample). [`combine_fixed`] then computes `LANES` samples per pass, both coordinates,
    /// in a layout the compiler vectorises.
    blocks: Vec<[Real; LANES]>,
}

/// Samples per block of [`PathSampler`]'s blocked weight layout.
const LANES: usize = 4;

/// `linspace(0, 1, n)` as `k / (n − 1)`: each value correctly rounded, so a sample and a knot
/// that are equal as fractions (`i/(D+1) = p/(P−1)`) are equal as floats too; both ends exact.
/// (MATLAB's `linspace` may differ from this by an ulp; at 1e-12 that is irrelevant.)
fn linspace01(n: usize) -> Vec<Real> {
    debug_assert!(n >= 2, "both ends of [0, 1] need n >= 2");
    let last = (n - 1) as Real;
    (0..n).map(|k| k as Real / last).collect()
}

impl PathSampler {
    /// A sampler for `waypoints` way-points and the paper's [`DEFAULT_SAMPLES`] = 100 samples.
    ///
    /// # Errors
    /// See [`with_samples`](Self::with_samples).
    pub fn new(waypoints: usize) -> Result<Self, PathError> {
        Self::with_samples(waypoints, DEFAULT_SAMPLES)
    }

    /// A sampler for `waypoints` way-points (`D ≥ 0`; with `D = 0` the path is the straight
    /// segment) and `samples` samples (`P ≥ 2`, so that the path has both its ends).
    ///
    /// # Errors
    /// `samples < 2`, or `samples × (waypoints + 2)` above [`MAX_WEIGHTS`].
    pub fn with_samples(waypoints: usize, samples: usize) -> Result<Self, PathError> {
        if samples < 2 {
            return Err(PathError::new(PathErrorKind::TooFewSamples(samples)));
        }
        let too_large = || PathError::new(PathErrorKind::TooLarge { waypoints, samples });
        let n = waypoints.checked_add(2).ok_or_else(too_large)?;
        match n.checked_mul(samples) {
            Some(size) if size <= MAX_WEIGHTS => {}
            _ => return Err(too_large()),
        }
        let knots = linspace01(n);
        let params = linspace01(samples);
        let mut weights = vec![0.0; samples * n];
        let mut unit = vec![0.0; n];
        for j in 0..n {
            unit.fill(0.0);
            unit[j] = 1.0;
            let spline = CubicSpline::new(&knots, &unit)?;
            for (p, &t) in params.iter().enumerate() {
                weights[p * n + j] = spline.value(t);
            }
        }
        for j in 0..n {
            weights[j] = if j == 0 { 1.0 } else { 0.0 };
            weights[(samples - 1) * n + j] = if j == n - 1 { 1.0 } else { 0.0 };
        }
        Ok(Self {
            waypoints,
            samples,
            knots,
            params,
            blocks: blocked(&weights, n, samples),
            weights,
        })
    }

    /// The number of way-points `D`.
    pub fn waypoints(&self) -> usize {
        self.waypoints
    }

    /// The number of samples `P`.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The knots `linspace(0, 1, D+2)`.
    pub fn knots(&self) -> &[Real] {
        &self.knots
    }

    /// The sample parameters `linspace(0, 1, P)`.
    pub fn params(&self) -> &[Real] {
        &self.params
    }

    /// The precomputed row-major `P × (D+2)` weight matrix (see the type's docs).
    pub fn weights(&self) -> &[Real] {
        &self.weights
    }

    /// Samples the path through `start`, `waypoints` and `target` into `out` (length `P`), without
    /// allocating.
    ///
    /// # Errors
    /// `waypoints.len() != D`, `out.len() != P`, or a non-finite coordinate (checked because it
    /// costs `D + 2` comparisons against `P·(D+2)` multiply-adds, and a NaN path length would
    /// otherwise silently poison a comparison in the optimiser).
    pub fn sample_into(
        &self,
        start: Vec2,
        waypoints: &[Vec2],
        target: Vec2,
        out: &mut [Vec2],
    ) -> Result<(), PathError> {
        self.check_waypoints(waypoints)?;
        self.checked_combine(
            start,
            target,
            || waypoints.iter().all(|w| w.is_finite()),
            out,
            |i| waypoints[i],
        )
    }

    /// Like [`sample_into`](Self::sample_into), with the way-points as the optimiser's flat
    /// decision vector `[x_1, y_1, x_2, y_2, …, x_D, y_D]` (length `2D`, interleaved).
    ///
    /// Interleaved pairs rather than `[x_1..x_D, y_1..y_D]` because a way-point is then one
    /// contiguous `(x, y)` and the mutation/crossover operators of the DE, which act on each
    /// coordinate separately, do not care about the order.
    ///
    /// # Errors
    /// `flat.len() != 2D`, `out.len() != P`, or a non-finite coordinate.
    pub fn sample_flat_into(
        &self,
        start: Vec2,
        flat: &[Real],
        target: Vec2,
        out: &mut [Vec2],
    ) -> Result<(), PathError> {
        if flat.len() != 2 * self.waypoints {
            return Err(PathError::new(PathErrorKind::FlatLength {
                expected: 2 * self.waypoints,
                got: flat.len(),
            }));
        }
        self.checked_combine(
            start,
            target,
            || flat.iter().all(|v| v.is_finite()),
            out,
            |i| Vec2::new(flat[2 * i], flat[2 * i + 1]),
        )
    }

    /// A sampler that makes only samples `0, stride, 2·stride, …` of this one, plus the last
    /// (`P − 1`) if the stride does not land on it (a stride of 0 counts as 1). Its
    /// [`params`](Self::params) are those samples' parameters (not a `linspace` any more unless
    /// `stride` divides `P − 1`), its weight rows this sampler's rows at those indices.
    ///
    /// Each of its samples is **bit for bit** this sampler's sample at the same index (the same
    /// row, the same products summed in the same order from `0.0`, the end samples the end
    /// points themselves; the blocked layout computes every lane alike), so a test made on the
    /// subset holds for the full path too: a path optimiser can reject a trial from a few
    /// samples (one violating, or a coarse polyline already longer than its rival's: the chords
    /// through a subset are never longer than the polyline through all the samples) before it
    /// samples all `P`. Construction allocates; sampling does not.
    pub fn strided(&self, stride: usize) -> Self {
        let stride = stride.max(1);
        let last = self.samples - 1;
        let tail = (!last.is_multiple_of(stride)).then_some(last);
        let rows: Vec<usize> = (0..self.samples).step_by(stride).chain(tail).collect();
        let n = self.waypoints + 2;
        let weights: Vec<Real> = rows
            .iter()
            .flat_map(|&p| self.weights[p * n..(p + 1) * n].iter().copied())
            .collect();
        Self {
            waypoints: self.waypoints,
            samples: rows.len(),
            knots: self.knots.clone(),
            params: rows.iter().map(|&p| self.params[p]).collect(),
            blocks: blocked(&weights, n, rows.len()),
            weights,
        }
    }

    /// The sampled path as a new vector (allocates: for tests, plots and one-off use).
    ///
    /// # Errors
    /// As [`sample_into`](Self::sample_into).
    pub fn sample(
        &self,
        start: Vec2,
        waypoints: &[Vec2],
        target: Vec2,
    ) -> Result<Vec<Vec2>, PathError> {
        let mut out = vec![Vec2::ZERO; self.samples];
        self.sample_into(start, waypoints, target, &mut out)?;
        Ok(out)
    }

    /// The same path computed the slow, general way: two [`CubicSpline`]s through the knots,
    /// evaluated at every sample (no endpoint snapping). The reference that the weight matrix is
    /// tested against; allocates.
    ///
    /// # Errors
    /// As [`sample_into`](Self::sample_into).
    pub fn sample_reference(
        &self,
        start: Vec2,
        waypoints: &[Vec2],
        target: Vec2,
    ) -> Result<Vec<Vec2>, PathError> {
        self.check_waypoints(waypoints)?;
        let pts: Vec<Vec2> = std::iter::once(start)
            .chain(waypoints.iter().copied())
            .chain(std::iter::once(target))
            .collect();
        let xs: Vec<Real> = pts.iter().map(|p| p.x).collect();
        let ys: Vec<Real> = pts.iter().map(|p| p.y).collect();
        let sx = CubicSpline::new(&self.knots, &xs)?;
        let sy = CubicSpline::new(&self.knots, &ys)?;
        Ok(self
            .params
            .iter()
            .map(|&t| Vec2::new(sx.value(t), sy.value(t)))
            .collect())
    }

    /// The paper's path length `L` (equation in "Evaluation", step 6): the polyline length of
    /// the samples, sampled into the caller's scratch buffer `out` (left holding the samples, so
    /// the constraint check can reuse them without sampling again).
    ///
    /// # Errors
    /// As [`sample_flat_into`](Self::sample_flat_into).
    pub fn flat_length(
        &self,
        start: Vec2,
        flat: &[Real],
        target: Vec2,
        out: &mut [Vec2],
    ) -> Result<Real, PathError> {
        self.sample_flat_into(start, flat, target, out)?;
        Ok(crate::segment::polyline_length(out))
    }

    fn check_waypoints(&self, waypoints: &[Vec2]) -> Result<(), PathError> {
        if waypoints.len() == self.waypoints {
            Ok(())
        } else {
            Err(PathError::new(PathErrorKind::WaypointCount {
                expected: self.waypoints,
                got: waypoints.len(),
            }))
        }
    }

    /// What [`sample_into`](Self::sample_into) and [`sample_flat_into`](Self::sample_flat_into)
    /// share once the way-point count is checked: they differ only in how way-point `i` is read.
    #[inline]
    fn checked_combine(
        &self,
        start: Vec2,
        target: Vec2,
        waypoints_finite: impl FnOnce() -> bool,
        out: &mut [Vec2],
        waypoint: impl Fn(usize) -> Vec2,
    ) -> Result<(), PathError> {
        if out.len() != self.samples {
            return Err(PathError::new(PathErrorKind::OutputLength {
                expected: self.samples,
                got: out.len(),
            }));
        }
        if !(start.is_finite() && target.is_finite() && waypoints_finite()) {
            return Err(PathError::new(PathErrorKind::NonFinite));
        }
        // By value, so that `combine` reads the ends and `D` from the closure itself rather than
        // through references to this frame (about 7 instructions per path, callgrind).
        let d = self.waypoints;
        self.combine(out, move |j| {
            if j == 0 {
                start
            } else if j <= d {
                waypoint(j - 1)
            } else {
                target
            }
        });
        Ok(())
    }

    /// `out[p] = Σ_j W[p][j] · point(j)`, then the end samples are overwritten with the end
    /// points themselves: the unit rows would give them up to the sign of a zero coordinate
    /// (`-0.0 + 0.0 = +0.0`), and "exactly the start" should mean bit for bit.
    ///
    /// The `D + 2` points are gathered once into a stack array. For `D + 2 ≤ 12` (every path the
    /// paper uses) the row length is a compile-time constant, so the inner loop is fully
    /// unrolled and free of bounds checks: measured with callgrind (`benches/icount.rs`), a D = 3,
    /// P = 100 path went from 5752 to 2516 instructions. Larger paths use the generic loop, still
    /// without allocating.
    #[inline]
    fn combine(&self, out: &mut [Vec2], point: impl Fn(usize) -> Vec2) {
        let n = self.waypoints + 2;
        macro_rules! fixed {
            ($($n:literal)*) => {
                match n {
                    $($n => combine_fixed::<$n>(&self.blocks, out, &point),)*
                    _ => combine_dyn(n, &self.weights, out, &point),
                }
            };
        }
        fixed!(2 3 4 5 6 7 8 9 10 11 12);
        out[0] = point(0);
        out[self.samples - 1] = point(n - 1);
    }
}

/// The row-major `samples × n` weights in blocks of [`LANES`] samples (the layout of
/// `PathSampler`'s `blocks`).
fn blocked(weights: &[Real], n: usize, samples: usize) -> Vec<[Real; LANES]> {
    let mut blocks = vec![[0.0; LANES]; samples.div_ceil(LANES) * n];
    for (p, row) in weights.chunks_exact(n).enumerate() {
        for (j, &w) in row.iter().enumerate() {
            blocks[(p / LANES) * n + j][p % LANES] = w;
        }
    }
    blocks
}

/// `LANES` samples per block: `acc_l = ((0 + w_0·p_0) + w_1·p_1) + …` for each lane and each
/// coordinate, the same operations in the same order as a sample-by-sample loop (bit for bit
/// the same samples), laid out so that the lanes vectorise.
#[inline]
fn combine_fixed<const N: usize>(
    blocks: &[[Real; LANES]],
    out: &mut [Vec2],
    point: &impl Fn(usize) -> Vec2,
) {
    let pts: [Vec2; N] = std::array::from_fn(point);
    let lanes = |block: &[[Real; LANES]]| {
        let mut ax = [0.0; LANES];
        let mut ay = [0.0; LANES];
        // Always `Ok` (the chunks are N long); the array type lets the loop unroll.
        if let Ok(block) = <&[[Real; LANES]; N]>::try_from(block) {
            for j in 0..N {
                for l in 0..LANES {
                    ax[l] += block[j][l] * pts[j].x;
                    ay[l] += block[j][l] * pts[j].y;
                }
            }
        }
        (ax, ay)
    };
    let mut chunks = out.chunks_exact_mut(LANES);
    let mut blocks = blocks.chunks_exact(N);
    for (o, block) in (&mut chunks).zip(&mut blocks) {
        let (ax, ay) = lanes(block);
        let Ok(o) = <&mut [Vec2; LANES]>::try_from(o) else {
            continue;
        };
        for l in 0..LANES {
            o[l] = Vec2::new(ax[l], ay[l]);
        }
    }
    let rest = chunks.into_remainder();
    if let Some(block) = blocks.next() {
        let (ax, ay) = lanes(block);
        for (l, o) in rest.iter_mut().enumerate() {
            *o = Vec2::new(ax[l], ay[l]);
        }
    }
}

fn combine_dyn(n: usize, weights: &[Real], out: &mut [Vec2], point: &impl Fn(usize) -> Vec2) {
    for (o, row) in out.iter_mut().zip(weights.chunks_exact(n)) {
        let mut acc = Vec2::ZERO;
        for (j, &w) in row.iter().enumerate() {
            acc += w * point(j);
        }
        *o = acc;
    }
}
