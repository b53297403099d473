//! The sheep's force terms and heading (Strömbom 2014), computed without allocation.

use crate::obstacles::obstacle_repulsion;
use crate::params::ModelParams;
use crate::tree::{AggregateTree, NeighbourSearch};
use crate::vecmath::{unit, unit_at};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// Half-width (in distance units) of the first band tried around a sheep's previous `k`-th
/// distance, and the smallest one used afterwards.
const BAND_MIN: f64 = 0.25;

/// Reusable buffers for the sheep update (one allocation per simulation, none per step in the
/// serial update): the per-sheep band hints, the step's random draws and one [`Lane`] per
/// worker of the parallel update (the first also serves the serial one).
#[derive(Debug, Clone, Default)]
pub(crate) struct SheepScratch {
    /// Per sheep, where its `k`-th distance was at its last LCM and how far it may have moved:
    /// `(distance, half-width)` of the band searched first at the next one (not squared; NaN:
    /// none yet). Only a hint: the result never depends on it, only the time taken.
    band: Vec<(f64, f64)>,
    /// The step's two draws per sheep (the grazing coin, the noise angle), in index order.
    draws: Vec<(f64, f64)>,
    lanes: Vec<Lane>,
    /// The authors' model's three draws per sheep ([`crate::authors`]).
    authors_draws: Vec<[f64; 3]>,
    /// [`NeighbourSearch::Tree`]'s tree, rebuilt every step.
    tree: AggregateTree,
}

/// One worker's buffers: the positions as structure of arrays and the per-sheep work space.
#[derive(Debug, Clone, Default)]
struct Lane {
    /// Sheep x coordinates (structure of arrays, so the distance pass vectorises).
    xs: Vec<f64>,
    /// Sheep y coordinates.
    ys: Vec<f64>,
    /// Squared distances from the current sheep to every sheep, in index order (itself: +∞).
    d2: Vec<f64>,
    /// Candidates of the selection as IEEE bit patterns, permuted by it. Squared distances are
    /// non-negative, so their bit patterns order like the values and compare as integers.
    sel: Vec<u64>,
    /// The indices of the sheep in the band (in index order).
    idx: Vec<usize>,
    /// The block path's squared distances: row `l` (`dt[l·N + j]`) from the block's sheep
    /// `l` to sheep `j` (itself: +∞).
    dt: Vec<f64>,
    /// The block path's bit sets (64 sheep a word, one row of words per block sheep): the
    /// sheep below its narrow band, those up to its top, ...
    lt0: Vec<u64>,
    le0: Vec<u64>,
    /// ... the same for its wide band ...
    lt1: Vec<u64>,
    le1: Vec<u64>,
    /// ... and the sheep closer than `r_a` (itself excluded).
    close: Vec<u64>,
}

/// Counts of the squared distances below a band `[lo, hi]` and up to its top.
#[derive(Clone, Copy)]
struct Band {
    lo: f64,
    hi: f64,
    below: usize,
    upto: usize,
}

impl Band {
    fn new(lo: f64, hi: f64) -> Self {
        Self {
            lo,
            hi,
            below: 0,
            upto: 0,
        }
    }

    /// Whether the `k`-th smallest distance lies in the band.
    fn holds(&self, k: usize) -> bool {
        self.below < k && k <= self.upto
    }
}

impl SheepScratch {
    pub(crate) fn with_capacity(n: usize) -> Self {
        Self {
            band: Vec::with_capacity(n),
            draws: Vec::with_capacity(n),
            lanes: vec![Lane::with_capacity(n)],
            authors_draws: Vec::with_capacity(n),
            tree: AggregateTree::default(),
        }
    }

    /// The buffer of the authors' model's draws.
    pub(crate) fn authors_draws(&mut self) -> &mut Vec<[f64; 3]> {
        &mut self.authors_draws
    }
}

impl Lane {
    fn with_capacity(n: usize) -> Self {
        Self {
            xs: Vec::with_capacity(n),
            ys: Vec::with_capacity(n),
            d2: Vec::with_capacity(n),
            sel: Vec::with_capacity(n),
            idx: Vec::with_capacity(n),
            dt: Vec::with_capacity(BLOCK * n),
            lt0: Vec::with_capacity(n.div_ceil(64)),
            le0: Vec::with_capacity(n.div_ceil(64)),
            lt1: Vec::with_capacity(n.div_ceil(64)),
            le1: Vec::with_capacity(n.div_ceil(64)),
            close: Vec::with_capacity(n.div_ceil(64)),
        }
    }

    /// Copies the positions into the structure-of-arrays buffers and sizes the others.
    fn load(&mut self, sheep: &[Vec2]) {
        let n = sheep.len();
        self.xs.clear();
        self.xs.extend(sheep.iter().map(|s| s.x));
        self.ys.clear();
        self.ys.extend(sheep.iter().map(|s| s.y));
        self.d2.resize(n, 0.0);
        self.sel.resize(n, 0);
        self.idx.resize(n, 0);
    }

    /// Fills `d2` with the squared distances from sheep `i` (`+∞` for itself), with the same
    /// arithmetic as `(s_i − s_j).length_squared()`, and counts them against the two bands.
    /// Branch-free, so it vectorises.
    #[inline]
    fn distances(&mut self, i: usize, bands: &mut [Band; 2]) {
        let (xi, yi) = (self.xs[i], self.ys[i]);
        let [b0, b1] = bands;
        let (mut below0, mut upto0, mut below1, mut upto1) = (0, 0, 0, 0);
        for ((d, &x), &y) in self.d2.iter_mut().zip(&self.xs).zip(&self.ys) {
            let dx = xi - x;
            let dy = yi - y;
            let dd = dx * dx + dy * dy;
            *d = dd;
            below0 += usize::from(dd < b0.lo);
            upto0 += usize::from(dd <= b0.hi);
            below1 += usize::from(dd < b1.lo);
            upto1 += usize::from(dd <= b1.hi);
        }
        // Itself (distance 0 ≤ any bound) was counted in every band's `upto`, and in `below`
        // wherever `0 < lo`; it is at +∞ instead.
        self.d2[i] = f64::INFINITY;
        b0.below = below0 - usize::from(0.0 < b0.lo);
        b0.upto = upto0 - usize::from(0.0 <= b0.hi);
        b1.below = below1 - usize::from(0.0 < b1.lo);
        b1.upto = upto1 - usize::from(0.0 <= b1.hi);
    }

    /// [`distances`](Self::distances) with the bands around sheep `i`'s last `k`-th distance,
    /// or [`distances_only`](Self::distances_only) if it has none yet (bands holding nothing).
    #[inline]
    fn distances_and_bands(&mut self, i: usize, band: (f64, f64)) -> [Band; 2] {
        let mut bands = bands_around(band);
        if band.0.is_nan() {
            self.distances_only(i);
        } else {
            self.distances(i, &mut bands);
        }
        bands
    }

    /// Fills `d2` with the squared distances from sheep `i` (`+∞` for itself) only.
    #[inline]
    fn distances_only(&mut self, i: usize) {
        let (xi, yi) = (self.xs[i], self.ys[i]);
        for ((d, &x), &y) in self.d2.iter_mut().zip(&self.xs).zip(&self.ys) {
            let dx = xi - x;
            let dy = yi - y;
            *d = dx * dx + dy * dy;
        }
        self.d2[i] = f64::INFINITY;
    }

    /// The normalised sum of unit vectors away from the other sheep closer than `r_a`, in index
    /// order, from `d2` (filled for sheep `i`).
    #[inline]
    fn repulsion(&self, i: usize, r_a2: f64) -> Vec2 {
        let si = Vec2::new(self.xs[i], self.ys[i]);
        let mut rep = Vec2::ZERO;
        for ((&d, &x), &y) in self.d2.iter().zip(&self.xs).zip(&self.ys) {
            if d < r_a2 && d > 0.0 {
                rep += (si - Vec2::new(x, y)) / d.sqrt();
            }
        }
        unit(rep)
    }

    /// [`repulsion`](Self::repulsion), and in the same pass the indices of the sheep in
    /// `[lo, hi]` (squared distances) into `idx`; returns their number too.
    #[inline]
    fn repulsion_and_band(&mut self, i: usize, r_a2: f64, lo: f64, hi: f64) -> (Vec2, usize) {
        let si = Vec2::new(self.xs[i], self.ys[i]);
        let mut rep = Vec2::ZERO;
        let mut m = 0;
        let idx = &mut self.idx[..];
        for (j, ((&d, &x), &y)) in self.d2.iter().zip(&self.xs).zip(&self.ys).enumerate() {
            if d < r_a2 && d > 0.0 {
                rep += (si - Vec2::new(x, y)) / d.sqrt();
            }
            // Branch-free compaction: always write, advance only when in the band (`m` never
            // exceeds the index of the current element, so it stays in bounds).
            idx[m] = j;
            m += usize::from((d >= lo) & (d <= hi));
        }
        (unit(rep), m)
    }

    /// The centre of mass of the `k` sheep nearest to sheep `i` (`1 ≤ k ≤ N − 1`) and the
    /// repulsion on it, from `d2` (filled by [`distances`](Self::distances) with `bands`).
    ///
    /// Exact: the `k`-th smallest distance `τ` is found by selection; every sheep closer than
    /// `τ` is summed in index order, and ties at `τ` are taken in index order. The selection
    /// works on the distances in a band around where `τ` is expected from sheep `i`'s previous
    /// one, or a band four times as wide, counting those below; only if neither holds `τ` does
    /// it work on all of them.
    #[inline]
    fn repulsion_and_lcm(
        &mut self,
        sheep: &[Vec2],
        i: usize,
        k: usize,
        r_a2: f64,
        bands: &[Band; 2],
        band: &mut (f64, f64),
    ) -> (Vec2, Vec2) {
        let chosen = bands.iter().find(|b| b.holds(k));
        // `tau_bits`: the k-th squared distance; `count`: how many are below it; `tie`: the
        // first index at τ if it is the only one there.
        let (rep, tau_bits, count, tie) = if let Some(b) = chosen {
            let (rep, m) = self.repulsion_and_band(i, r_a2, b.lo, b.hi);
            let (idx, sel) = (&self.idx[..m], &mut self.sel[..m]);
            for (s, &j) in sel.iter_mut().zip(idx) {
                *s = self.d2[j].to_bits();
            }
            let tau_bits = *sel.select_nth_unstable(k - b.below - 1).1;
            let d2 = &self.d2;
            let (count, tie) = below_and_tie(idx.iter().map(|&j| (j, d2[j])), b.below, tau_bits);
            (rep, tau_bits, count, tie)
        } else {
            let rep = self.repulsion(i, r_a2);
            let (tau_bits, count) = select_over_all(&self.d2, &mut self.sel, k);
            (rep, tau_bits, count, None)
        };
        let tau = f64::from_bits(tau_bits);
        next_band(band, tau);

        // Branch-free masked sum, in index order: adding ±0.0 leaves the sum unchanged (it
        // starts at +0.0 and so can never become −0.0), so this is bit for bit the sum of the
        // sheep closer than τ in index order. Positions are finite, so `s · 0 = ±0`.
        let mut sum = Vec2::ZERO;
        for (&s, &d) in sheep.iter().zip(&self.d2) {
            let near = if d < tau { 1.0 } else { 0.0 };
            sum += s * near;
        }
        let sum = add_ties(sum, sheep, &self.d2, (tau_bits, count, tie), k);
        (rep, sum / k as f64)
    }
}

/// Over a band's members `(index, squared distance)` in index order: `below` plus how many
/// are below `τ` (bits `tau_bits`), and the index at `τ` if only one is there.
#[inline]
fn below_and_tie(
    members: impl Iterator<Item = (usize, f64)>,
    below: usize,
    tau_bits: u64,
) -> (usize, Option<usize>) {
    let mut count = below;
    let mut ties = 0;
    let mut tie = 0;
    for (j, d) in members {
        let d = d.to_bits();
        count += usize::from(d < tau_bits);
        if d == tau_bits {
            ties += 1;
            tie = if ties == 1 { j } else { tie };
        }
    }
    (count, (ties == 1).then_some(tie))
}

/// The `k`-th smallest of all the squared distances `d2` (its bits) and how many are below
/// it, by a selection over all of them (`sel`: scratch of at least `d2.len()`).
#[inline]
fn select_over_all(d2: &[f64], sel: &mut [u64], k: usize) -> (u64, usize) {
    let sel = &mut sel[..d2.len()];
    for (s, &d) in sel.iter_mut().zip(d2) {
        *s = d.to_bits();
    }
    let tau_bits = *sel.select_nth_unstable(k - 1).1;
    // The selection leaves the smaller ones (and some equal) before the k-th.
    let count = sel[..k - 1].iter().filter(|&&d| d < tau_bits).count();
    (tau_bits, count)
}

/// `sum` (of the sheep below `τ`, in index order) plus the sheep at `τ` in index order until
/// `k` are summed (at least one: the `k`-th itself); `picked`: `τ`'s bits, the count below
/// it and the index at `τ` if only one is there.
#[inline]
fn add_ties(
    mut sum: Vec2,
    sheep: &[Vec2],
    d2: &[f64],
    (tau_bits, count, tie): (u64, usize, Option<usize>),
    k: usize,
) -> Vec2 {
    match tie {
        Some(j) if count + 1 == k => sum += sheep[j],
        _ => {
            let mut count = count;
            for (&s, &d) in sheep.iter().zip(d2) {
                if count == k {
                    break;
                }
                if d.to_bits() == tau_bits {
                    sum += s;
                    count += 1;
                }
            }
        }
    }
    sum
}

/// The band hint after a selection found the `k`-th squared distance `tau`: centred on `√τ`,
/// twice as wide as this step's change (at least [`BAND_MIN`], shrinking at most by half per
/// step).
#[inline]
fn next_band(band: &mut (f64, f64), tau: f64) {
    let (t, w) = *band;
    let t_new = tau.sqrt();
    let change = (t_new - t).abs();
    *band = if change.is_finite() {
        (t_new, (2.0 * change).max(0.5 * w).max(BAND_MIN))
    } else {
        (t_new, BAND_MIN)
    };
}

/// The two bands (squared) tried for the `k`-th distance of a sheep whose last one was `t`
/// with half-width `w`: `t ± w` and `t ± 4w` (bounds NaN, holding nothing, if `t` is NaN).
fn bands_around((t, w): (f64, f64)) -> [Band; 2] {
    if t.is_nan() {
        return [Band::new(f64::NAN, f64::NAN); 2];
    }
    let sq = |x: f64| {
        let x = x.max(0.0);
        x * x
    };
    [
        Band::new(sq(t - w), sq(t + w)),
        Band::new(sq(t - 4.0 * w), sq(t + 4.0 * w)),
    ]
}

/// Flocks of at least this many sheep update their sheep in parallel (rayon's current pool,
/// with the `parallel` feature, when the pool has more than one thread). Below it the serial
/// loop is faster: a step at N = 100 takes ≈ 35–40 µs, of the order of rayon's fork-join cost
/// over a few chunks. The result is the same bits either way (each sheep's heading depends
/// only on the start-of-step state and its own two draws, drawn in index order first).
pub const PARALLEL_MIN_SHEEP: usize = 512;

/// What every sheep's update reads: the start-of-step state and the step's constants.
struct StepContext<'a> {
    params: &'a ModelParams,
    sheep: &'a [Vec2],
    headings: &'a [Vec2],
    dogs: &'a [Vec2],
    obstacles: &'a [Circle],
    /// Neighbours in the LCM (`params.neighbours.count(N)`).
    k: usize,
    /// `k = N − 1`: the LCM is the mean of all others, from `total`.
    all_others: bool,
    total: Vec2,
    r_a2: f64,
    r_s2: f64,
    /// `params.dog_push_rule() == DogPush::Sum`.
    sum_dog_push: bool,
}

impl StepContext<'_> {
    /// The dogs' summed unit pushes `sum` as the sheep feels them: normalised (Strömbom's
    /// `unit(R_s)`, the default) or as they are ([`crate::DogPush::Sum`]).
    #[inline(always)]
    fn dog_push(&self, sum: Vec2) -> Vec2 {
        if self.sum_dog_push {
            sum
        } else {
            unit(sum)
        }
    }

    /// Sheep `i`'s next heading from its draws `(coin, noise_u)`, with `lane` loaded with
    /// the positions and `band` its band hint (updated). Always inlined: as a call it cost
    /// 5 % more instructions per step at N = 100 (585 k against 558 k, `flock/step_n100`).
    #[inline(always)]
    fn heading(
        &self,
        i: usize,
        (coin, noise_u): (f64, f64),
        lane: &mut Lane,
        band: &mut (f64, f64),
    ) -> Vec2 {
        let (n, k, r_a2) = (self.sheep.len(), self.k, self.r_a2);
        let si = self.sheep[i];
        let (disturbed, dog_rep, obst) = self.dogs_and_obstacles(si);
        let force = if disturbed {
            let (rep, lcm) = if k == 0 {
                lane.distances_only(i);
                (lane.repulsion(i, r_a2), si)
            } else if self.all_others {
                lane.distances_only(i);
                (lane.repulsion(i, r_a2), (self.total - si) / (n - 1) as f64)
            } else {
                let bands = lane.distances_and_bands(i, *band);
                lane.repulsion_and_lcm(self.sheep, i, k, r_a2, &bands, band)
            };
            self.disturbed_force(i, lcm, rep, dog_rep, noise_u, obst)
        } else {
            lane.distances_only(i);
            self.grazing_force(coin, noise_u, lane.repulsion(i, r_a2), obst)
        };
        unit(force)
    }

    /// Whether a dog is within `r_s` of a sheep at `si`, the dogs' summed unit pushes on it,
    /// and the obstacles' repulsion on it.
    #[inline(always)]
    fn dogs_and_obstacles(&self, si: Vec2) -> (bool, Vec2, Vec2) {
        let params = self.params;
        let mut dog_rep = Vec2::ZERO;
        let mut disturbed = false;
        for &d in self.dogs {
            let v = si - d;
            if v.length_squared() < self.r_s2 {
                disturbed = true;
                dog_rep += unit(v);
            }
        }
        let obst = if params.obstacle_sheep_weight > 0.0 {
            obstacle_repulsion(si, self.obstacles, params.obstacle_range)
        } else {
            Vec2::ZERO
        };
        (disturbed, dog_rep, obst)
    }

    /// A disturbed sheep `i`'s force (before normalising): inertia, attraction to its LCM
    /// `lcm`, repulsion `rep` from close sheep, the dogs' push, noise and the obstacles.
    #[inline(always)]
    fn disturbed_force(
        &self,
        i: usize,
        lcm: Vec2,
        rep: Vec2,
        dog_rep: Vec2,
        noise_u: f64,
        obst: Vec2,
    ) -> Vec2 {
        let params = self.params;
        params.inertia_weight * self.headings[i]
            + params.attraction_weight * unit(lcm - self.sheep[i])
            + params.sheep_repulsion_weight * rep
            + params.dog_repulsion_weight * self.dog_push(dog_rep)
            + params.sheep_noise_weight * unit_at(noise_u)
            + params.obstacle_sheep_weight * obst
    }

    /// An undisturbed sheep's force: it stands still, except a grazing step in a random
    /// direction with probability p; the repulsion `rep` from close sheep and the obstacles'
    /// still apply.
    #[inline(always)]
    fn grazing_force(&self, coin: f64, noise_u: f64, rep: Vec2, obst: Vec2) -> Vec2 {
        let params = self.params;
        let graze = if coin < params.graze_probability {
            unit_at(noise_u)
        } else {
            Vec2::ZERO
        };
        graze + params.sheep_repulsion_weight * rep + params.obstacle_sheep_weight * obst
    }
}

/// Sheep updated side by side by the block path ([`StepContext::headings_block`]).
const BLOCK: usize = 4;

/// Band members above which the selection in a band uses `select_nth_unstable` instead of an
/// insertion sort.
const SMALL_SELECT: usize = 24;

/// The `r`-th smallest (from 0) of `v` (IEEE bit patterns of non-negative values): an
/// insertion sort for the few members of a band, the standard selection above
/// [`SMALL_SELECT`]. Either gives the same value (a value, not a position, is returned).
#[inline]
fn nth_smallest(v: &mut [u64], r: usize) -> u64 {
    if v.len() <= SMALL_SELECT {
        for a in 1..v.len() {
            let x = v[a];
            let mut b = a;
            while b > 0 && v[b - 1] > x {
                v[b] = v[b - 1];
                b -= 1;
            }
            v[b] = x;
        }
        v[r]
    } else {
        *v.select_nth_unstable(r).1
    }
}

impl StepContext<'_> {
    /// The fast path of [`heading`](Self::heading) (the reference) for the general LCM
    /// (`1 ≤ k < N − 1`): the next headings of sheep `i0 .. i0 + out.len()` (at most
    /// [`BLOCK`]), bit for bit those of [`heading`](Self::heading) (proptest
    /// `block_path_matches_the_reference`).
    ///
    /// Why (measured 2026-12-22 on the shared 2-core machine, A/B in the same minutes):
    /// the reference's masked LCM sum is one chain of `N` dependent additions per sheep
    /// (kept in index order for bit identity), and its second pass tests the repulsion range
    /// with a branch and compacts the band per pair of sheep. Here [`BLOCK`] sheep go
    /// through each pass together: distances (one row per sheep, vectorised over the
    /// others) with the neighbours within `r_a` as a bit set (64 sheep a word); the bands
    /// as bit sets (two comparisons per pair, vectorised; the counts are popcounts), so a
    /// band's few members are read off the set instead of compacted from a pass over all;
    /// and one masked-sum pass for the block, whose [`BLOCK`] × 2 independent chains of
    /// additions overlap. Each sheep's sum is still its own sum in index order. CPU time
    /// (`perf stat -e task-clock`, 3000 steps of `examples/throughput.rs` at N = 100,
    /// alternating with the reference): 139–143 ms against 163–183 ms (−15 %); blocks of
    /// 2 sheep: 145–147 ms, of 8: 139 ms. Instructions (`flock/step_n100`): 0.51 M per step
    /// (the reference 0.56 M), 0.48 M against 0.59 M per step at steps 20–22. Tried and not
    /// kept: one sheep at a time with the same bit sets and the LCM summed over the set
    /// below `τ` (`k` additions instead of `N`): 0.49 M instructions but no faster than the
    /// reference (the chain again, and the bit loops' exits mispredict); blocks with the
    /// distances stored pair-major (`[f64; 4]` per sheep) and counted or compacted in the
    /// same passes: 0.54–0.74 M (the counters and bit sets of four sheep spill registers).
    #[inline(always)]
    fn headings_block(
        &self,
        i0: usize,
        draws: &[(f64, f64)],
        lane: &mut Lane,
        band: &mut [(f64, f64)],
        out: &mut [Vec2],
    ) {
        let len = out.len();
        debug_assert!((1..=BLOCK).contains(&len));
        let (k, r_a2) = (self.k, self.r_a2);
        let n = self.sheep.len();
        let words = n.div_ceil(64);
        let mut lo0 = [f64::NAN; BLOCK];
        let mut hi0 = [f64::NAN; BLOCK];
        let mut lo1 = [f64::NAN; BLOCK];
        let mut hi1 = [f64::NAN; BLOCK];
        let mut forces = [(false, Vec2::ZERO, Vec2::ZERO); BLOCK];
        lane.dt.resize(BLOCK * n, 0.0);
        lane.close.resize(BLOCK * words, 0);
        lane.lt0.resize(BLOCK * words, 0);
        lane.le0.resize(BLOCK * words, 0);
        lane.lt1.resize(BLOCK * words, 0);
        lane.le1.resize(BLOCK * words, 0);
        for l in 0..len {
            let i = i0 + l;
            let si = self.sheep[i];
            forces[l] = self.dogs_and_obstacles(si);
            if forces[l].0 {
                let [b0, b1] = bands_around(band[l]);
                (lo0[l], hi0[l], lo1[l], hi1[l]) = (b0.lo, b0.hi, b1.lo, b1.hi);
            }
            // The distance row, with the neighbours within r_a as a bit set; itself at +∞
            // and not in its set.
            let row = &mut lane.dt[l * n..(l + 1) * n];
            let close = &mut lane.close[l * words..(l + 1) * words];
            distance_row(si, &lane.xs, &lane.ys, row, close, r_a2);
            row[i] = f64::INFINITY;
            close[i / 64] &= !(1u64 << (i % 64));
        }

        // The bands: the narrow one for every sheep with an LCM, the wide one for those
        // whose narrow band misses the k-th. `chosen`: (wide, count below the band).
        let mut chosen = [None::<(bool, usize)>; BLOCK];
        let mut any_lcm = false;
        for l in 0..len {
            if !forces[l].0 {
                continue;
            }
            any_lcm = true;
            let row = &lane.dt[l * n..(l + 1) * n];
            let w = l * words..(l + 1) * words;
            band_sets(
                row,
                lo0[l],
                hi0[l],
                &mut lane.lt0[w.clone()],
                &mut lane.le0[w.clone()],
            );
            chosen[l] =
                band_holds(&lane.lt0[w.clone()], &lane.le0[w.clone()], k).map(|b| (false, b));
            if chosen[l].is_none() {
                band_sets(
                    row,
                    lo1[l],
                    hi1[l],
                    &mut lane.lt1[w.clone()],
                    &mut lane.le1[w.clone()],
                );
                chosen[l] = band_holds(&lane.lt1[w.clone()], &lane.le1[w], k).map(|b| (true, b));
            }
        }

        let mut tau = [0.0; BLOCK];
        let mut picked = [(0u64, 0usize, None::<usize>); BLOCK];
        let mut reps = [Vec2::ZERO; BLOCK];
        for l in 0..len {
            let i = i0 + l;
            let si = self.sheep[i];
            let row = &lane.dt[l * n..(l + 1) * n];
            let w = l * words..(l + 1) * words;
            // The repulsion: the set's members in index order (a coincident sheep, at
            // distance 0, is skipped, as by the reference).
            let mut rep = Vec2::ZERO;
            for_each_bit(&lane.close[w.clone()], |j| {
                let d = row[j];
                if d > 0.0 {
                    rep += (si - self.sheep[j]) / d.sqrt();
                }
            });
            reps[l] = unit(rep);
            if !forces[l].0 {
                continue;
            }
            let (tau_bits, count, tie) = if let Some((wide, below)) = chosen[l] {
                let (lt, le) = if wide {
                    (&lane.lt1[w.clone()], &lane.le1[w])
                } else {
                    (&lane.lt0[w.clone()], &lane.le0[w])
                };
                // The members, in index order, from the bit sets.
                let mut m = 0;
                for (wi, (a, b)) in lt.iter().zip(le).enumerate() {
                    let mut bits = b & !a;
                    while bits != 0 {
                        let j = wi * 64 + bits.trailing_zeros() as usize;
                        bits &= bits - 1;
                        lane.idx[m] = j;
                        lane.sel[m] = row[j].to_bits();
                        m += 1;
                    }
                }
                let idx = &lane.idx[..m];
                let tau_bits = nth_smallest(&mut lane.sel[..m], k - below - 1);
                let (count, tie) = below_and_tie(idx.iter().map(|&j| (j, row[j])), below, tau_bits);
                (tau_bits, count, tie)
            } else {
                let (tau_bits, count) = select_over_all(row, &mut lane.sel, k);
                (tau_bits, count, None)
            };
            tau[l] = f64::from_bits(tau_bits);
            picked[l] = (tau_bits, count, tie);
            next_band(&mut band[l], tau[l]);
        }
        if !any_lcm {
            for l in 0..len {
                let (_, _, obst) = forces[l];
                let (coin, noise_u) = draws[l];
                out[l] = unit(self.grazing_force(coin, noise_u, reps[l], obst));
            }
            return;
        }

        // The masked sums, in index order for each sheep (τ = 0, rows past `len` and sheep
        // without an LCM select nothing: distances are ≥ 0). Adding +0.0 leaves a sum
        // unchanged (it starts at +0.0 and so is never −0.0): bit for bit the reference's.
        let (sx, sy) = masked_sums(self.sheep, &lane.dt, n, len, &tau);
        for l in 0..len {
            let i = i0 + l;
            let (disturbed, dog_rep, obst) = forces[l];
            let (coin, noise_u) = draws[l];
            let force = if disturbed {
                let row = &lane.dt[l * n..(l + 1) * n];
                let sum = add_ties(Vec2::new(sx[l], sy[l]), self.sheep, row, picked[l], k);
                let lcm = sum / k as f64;
                self.disturbed_force(i, lcm, reps[l], dog_rep, noise_u, obst)
            } else {
                self.grazing_force(coin, noise_u, reps[l], obst)
            };
            out[l] = unit(force);
        }
    }
}

/// `1 << b` for `b < 64`, loaded (so that loops building bit sets vectorise).
const BIT: [u64; 64] = {
    let mut t = [0u64; 64];
    let mut b = 0;
    while b < 64 {
        t[b] = 1 << b;
        b += 1;
    }
    t
};

/// Squared distances from `si` to every sheep (`xs`, `ys`) into `row`, with the same
/// arithmetic as `(s_i − s_j).length_squared()`, and the bit set (64 sheep a word) of those
/// below `r_a2` into `close`. Branch-free, so it vectorises.
#[inline]
fn distance_row(si: Vec2, xs: &[f64], ys: &[f64], row: &mut [f64], close: &mut [u64], r_a2: f64) {
    for (((r64, x64), y64), c) in row
        .chunks_mut(64)
        .zip(xs.chunks(64))
        .zip(ys.chunks(64))
        .zip(close.iter_mut())
    {
        let mut word = 0;
        for (((d, &x), &y), &bit) in r64.iter_mut().zip(x64).zip(y64).zip(&BIT) {
            let dx = si.x - x;
            let dy = si.y - y;
            let dd = dx * dx + dy * dy;
            *d = dd;
            word |= bit & 0u64.wrapping_sub(u64::from(dd < r_a2));
        }
        *c = word;
    }
}

/// The bit sets (64 sheep a word) of the squared distances in `row` below `lo` and up to
/// `hi`. Branch-free and vectorised.
#[inline]
fn band_sets(row: &[f64], lo: f64, hi: f64, lt: &mut [u64], le: &mut [u64]) {
    for ((r64, a), b) in row.chunks(64).zip(lt.iter_mut()).zip(le.iter_mut()) {
        let (mut wa, mut wb) = (0, 0);
        for (&d, &bit) in r64.iter().zip(&BIT) {
            wa |= bit & 0u64.wrapping_sub(u64::from(d < lo));
            wb |= bit & 0u64.wrapping_sub(u64::from(d <= hi));
        }
        (*a, *b) = (wa, wb);
    }
}

/// How many distances are below a band (bit sets `lt`, `le` from [`band_sets`]), if the
/// band holds the `k`-th.
#[inline]
fn band_holds(lt: &[u64], le: &[u64], k: usize) -> Option<usize> {
    let below: usize = lt.iter().map(|w| w.count_ones() as usize).sum();
    let upto: usize = le.iter().map(|w| w.count_ones() as usize).sum();
    (below < k && k <= upto).then_some(below)
}

/// Calls `f` with the index of every set bit of `set` (64 a word), in increasing order.
#[inline]
fn for_each_bit(set: &[u64], mut f: impl FnMut(usize)) {
    for (w, &word) in set.iter().enumerate() {
        let mut bits = word;
        while bits != 0 {
            f(w * 64 + bits.trailing_zeros() as usize);
            bits &= bits - 1;
        }
    }
}

/// Per row `l < len` of `dt` (rows of `n`), the sums of the x and of the y coordinates of the
/// sheep whose distance is below `tau[l]`, each in index order; the rows side by side, so
/// their chains of additions overlap.
#[inline]
fn masked_sums(
    sheep: &[Vec2],
    dt: &[f64],
    n: usize,
    len: usize,
    tau: &[f64; BLOCK],
) -> ([f64; BLOCK], [f64; BLOCK]) {
    let mut sx = [0.0; BLOCK];
    let mut sy = [0.0; BLOCK];
    // Rows past `len` (a block at the end) repeat row 0 with τ = 0: they select nothing.
    let rows: [&[f64]; BLOCK] =
        std::array::from_fn(|l| &dt[if l < len { l } else { 0 } * n..][..n]);
    for (j, &s) in sheep[..n].iter().enumerate() {
        for l in 0..BLOCK {
            let near = rows[l][j] < tau[l];
            sx[l] += if near { s.x } else { 0.0 };
            sy[l] += if near { s.y } else { 0.0 };
        }
    }
    (sx, sy)
}

impl StepContext<'_> {
    /// [`heading`](Self::heading) with [`NeighbourSearch::Tree`]: the repulsion from the
    /// sheep the tree finds within `r_a`, the LCM from [`AggregateTree::lcm`] (`hint`: the
    /// sheep's last LCM radius).
    fn heading_tree(
        &self,
        i: usize,
        (coin, noise_u): (f64, f64),
        tree: &AggregateTree,
        hint: &mut f64,
    ) -> Vec2 {
        let (n, k) = (self.sheep.len(), self.k);
        let si = self.sheep[i];
        let (disturbed, dog_rep, obst) = self.dogs_and_obstacles(si);
        let mut rep = Vec2::ZERO;
        tree.for_each_within(si, self.r_a2, &mut |_, q| {
            let d = si.distance_squared(q);
            if d > 0.0 {
                rep += (si - q) / d.sqrt();
            }
        });
        let rep = unit(rep);
        let force = if disturbed {
            let lcm = if k == 0 {
                si
            } else if self.all_others {
                (self.total - si) / (n - 1) as f64
            } else {
                tree.lcm(si, k, hint)
            };
            self.disturbed_force(i, lcm, rep, dog_rep, noise_u, obst)
        } else {
            self.grazing_force(coin, noise_u, rep, obst)
        };
        unit(force)
    }
}

/// Computes every sheep's next heading (unit vector or zero) into `out`, from the state at the
/// start of the step (synchronous update); in parallel for flocks of at least
/// [`PARALLEL_MIN_SHEEP`] (the same bits).
///
/// Randomness: exactly two draws per sheep per step, in index order (the grazing coin, then the
/// noise angle), whether used or not, so that the stream stays aligned whatever happens. They
/// are drawn for the whole flock before any sheep is updated.
#[allow(clippy::too_many_arguments)]
pub(crate) fn sheep_headings(
    params: &ModelParams,
    sheep: &[Vec2],
    headings: &[Vec2],
    dogs: &[Vec2],
    obstacles: &[Circle],
    rng: &mut ChaCha8Rng,
    scratch: &mut SheepScratch,
    out: &mut [Vec2],
) {
    sheep_headings_on(
        params,
        sheep,
        headings,
        dogs,
        obstacles,
        rng,
        scratch,
        out,
        ExactPath::Block,
    );
}

/// [`sheep_headings`] on the given [`ExactPath`].
#[allow(clippy::too_many_arguments)]
fn sheep_headings_on(
    params: &ModelParams,
    sheep: &[Vec2],
    headings: &[Vec2],
    dogs: &[Vec2],
    obstacles: &[Circle],
    rng: &mut ChaCha8Rng,
    scratch: &mut SheepScratch,
    out: &mut [Vec2],
    path: ExactPath,
) {
    let n = sheep.len();
    let k = params.neighbours.count(n);
    let all_others = k + 1 == n;
    let ctx = StepContext {
        params,
        sheep,
        headings,
        dogs,
        obstacles,
        k,
        all_others,
        total: if all_others {
            sheep.iter().copied().sum()
        } else {
            Vec2::ZERO
        },
        r_a2: params.sheep_sheep_range * params.sheep_sheep_range,
        r_s2: params.sheep_dog_range * params.sheep_dog_range,
        sum_dog_push: params.dog_push_rule() == crate::params::DogPush::Sum,
    };
    let SheepScratch {
        band,
        draws,
        lanes,
        tree,
        ..
    } = scratch;
    draws.clear();
    draws.extend((0..n).map(|_| {
        let coin = rng.random::<f64>();
        // The noise angle's draw; the trigonometry only when the noise is used.
        let noise_u = rng.random::<f64>();
        (coin, noise_u)
    }));
    if band.len() != n {
        band.clear();
        band.resize(n, (f64::NAN, BAND_MIN));
    }
    if params.neighbour_search == NeighbourSearch::Tree {
        tree.rebuild(sheep);
        return tree_headings(&ctx, draws, band, tree, out);
    }
    #[cfg(feature = "parallel")]
    if n >= PARALLEL_MIN_SHEEP && rayon::current_num_threads() > 1 {
        return parallel_headings(&ctx, draws, band, lanes, out, path);
    }
    let lane = &mut lanes[0];
    lane.load(sheep);
    headings_range(&ctx, 0, draws, band, lane, out, path);
}

/// Which code computes the exact neighbour search's headings: the block path
/// ([`StepContext::headings_block`], the default) or the per-sheep reference
/// ([`StepContext::heading`]; the same bits).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum ExactPath {
    Block,
    #[cfg_attr(not(test), allow(dead_code))]
    Reference,
}

/// The headings of sheep `first .. first + out.len()` into `out` (`band`: their hints), with
/// `lane` loaded with the positions: by blocks of [`BLOCK`] sheep for the general LCM on the
/// block path, sheep by sheep otherwise.
fn headings_range(
    ctx: &StepContext<'_>,
    first: usize,
    draws: &[(f64, f64)],
    band: &mut [(f64, f64)],
    lane: &mut Lane,
    out: &mut [Vec2],
    path: ExactPath,
) {
    if path == ExactPath::Block && ctx.k > 0 && !ctx.all_others {
        for (c, (out, band)) in out
            .chunks_mut(BLOCK)
            .zip(band.chunks_mut(BLOCK))
            .enumerate()
        {
            let i0 = first + c * BLOCK;
            ctx.headings_block(i0, &draws[i0..i0 + out.len()], lane, band, out);
        }
        return;
    }
    for (t, (next, b)) in out.iter_mut().zip(band.iter_mut()).enumerate() {
        let i = first + t;
        *next = ctx.heading(i, draws[i], lane, b);
    }
}

/// The update with [`NeighbourSearch::Tree`], over the tree built for this step: in parallel
/// chunks for flocks of at least [`PARALLEL_MIN_SHEEP`] (each sheep reads only the tree and
/// its own hint, so the bits are the same for any thread count).
fn tree_headings(
    ctx: &StepContext<'_>,
    draws: &[(f64, f64)],
    band: &mut [(f64, f64)],
    tree: &AggregateTree,
    out: &mut [Vec2],
) {
    let one = |i: usize, next: &mut Vec2, b: &mut (f64, f64)| {
        *next = ctx.heading_tree(i, draws[i], tree, &mut b.0);
    };
    #[cfg(feature = "parallel")]
    if ctx.sheep.len() >= PARALLEL_MIN_SHEEP && rayon::current_num_threads() > 1 {
        use rayon::prelude::*;
        out.par_iter_mut()
            .zip(band.par_iter_mut())
            .enumerate()
            .with_min_len(64)
            .for_each(|(i, (next, b))| one(i, next, b));
        return;
    }
    for (i, (next, b)) in out.iter_mut().zip(band.iter_mut()).enumerate() {
        one(i, next, b);
    }
}

/// The parallel update: contiguous chunks of sheep (four per thread, for balance: a disturbed
/// sheep costs far more than one grazing), each with a lane of its own.
#[cfg(feature = "parallel")]
fn parallel_headings(
    ctx: &StepContext<'_>,
    draws: &[(f64, f64)],
    band: &mut [(f64, f64)],
    lanes: &mut Vec<Lane>,
    out: &mut [Vec2],
    path: ExactPath,
) {
    use rayon::prelude::*;
    let n = ctx.sheep.len();
    let chunk = n.div_ceil(4 * rayon::current_num_threads()).max(64);
    let chunks = n.div_ceil(chunk);
    if lanes.len() < chunks {
        lanes.resize_with(chunks, || Lane::with_capacity(n));
    }
    out.par_chunks_mut(chunk)
        .zip(band.par_chunks_mut(chunk))
        .zip(lanes.par_iter_mut())
        .enumerate()
        .for_each(|(c, ((out, band), lane))| {
            lane.load(ctx.sheep);
            headings_range(ctx, c * chunk, draws, band, lane, out, path);
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Loads `sheep` and computes sheep `i`'s distances, repulsion and LCM of the `k` nearest.
    fn lcm(
        sheep: &[Vec2],
        i: usize,
        k: usize,
        r_a2: f64,
        scratch: &mut Lane,
        band: &mut (f64, f64),
    ) -> Vec2 {
        scratch.load(sheep);
        let bands = scratch.distances_and_bands(i, *band);
        let (rep, l) = scratch.repulsion_and_lcm(sheep, i, k, r_a2, &bands, band);
        assert_eq!(rep, scratch.repulsion(i, r_a2));
        l
    }

    #[test]
    fn lcm_of_the_k_nearest_with_ties() {
        // Sheep 0 at o = (10, 10); others at distance 1 (x3: indices 1, 2, 3), 2 and 5.
        let o = Vec2::new(10.0, 10.0);
        let sheep = [
            o,
            o + Vec2::new(1.0, 0.0),
            o + Vec2::new(0.0, 1.0),
            o + Vec2::new(-1.0, 0.0),
            o + Vec2::new(0.0, 2.0),
            o + Vec2::new(5.0, 0.0),
        ];
        let mut scratch = Lane::with_capacity(6);
        let mut band = (f64::NAN, BAND_MIN);
        scratch.load(&sheep);
        scratch.distances_only(0);
        let rep = scratch.repulsion(0, 4.0);
        // Within r_a = 2 (strictly): the three at distance 1; their unit vectors sum to (0, 1),
        // so the repulsion is (0, −1).
        assert!((rep - Vec2::new(0.0, -1.0)).length() < 1e-12);
        // Each k twice: without a pivot (full selection), then with the previous τ as pivot.
        for _ in 0..2 {
            // k = 2: the tie at distance 1 is broken by index: sheep 1 and 2.
            let l = lcm(&sheep, 0, 2, 4.0, &mut scratch, &mut band);
            assert!((l - o - Vec2::new(0.5, 0.5)).length() < 1e-12, "{l:?}");
        }
        for _ in 0..2 {
            // k = 4: the three at distance 1, then sheep 4.
            let l = lcm(&sheep, 0, 4, 4.0, &mut scratch, &mut band);
            assert!((l - o - Vec2::new(0.0, 0.75)).length() < 1e-12, "{l:?}");
        }
        for _ in 0..2 {
            // k = 5: everyone but itself.
            let l = lcm(&sheep, 0, 5, 4.0, &mut scratch, &mut band);
            assert!((l - o - Vec2::new(1.0, 0.6)).length() < 1e-12, "{l:?}");
        }
    }

    /// One step's headings and the band hints after it.
    type StepResult = (Vec<Vec2>, Vec<(f64, f64)>);

    /// One step's headings of `sheep` on both exact paths, from the same draws and hints.
    fn both_paths(
        params: &ModelParams,
        sheep: &[Vec2],
        headings: &[Vec2],
        dogs: &[Vec2],
        obstacles: &[Circle],
        hints: &[(f64, f64)],
        seed: u64,
    ) -> [StepResult; 2] {
        use rand::SeedableRng;
        [ExactPath::Block, ExactPath::Reference].map(|path| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut scratch = SheepScratch::with_capacity(sheep.len());
            scratch.band = hints.to_vec();
            let mut out = vec![Vec2::ZERO; sheep.len()];
            sheep_headings_on(
                params,
                sheep,
                headings,
                dogs,
                obstacles,
                &mut rng,
                &mut scratch,
                &mut out,
                path,
            );
            (out, scratch.band)
        })
    }

    fn bits(v: &[Vec2]) -> Vec<(u64, u64)> {
        v.iter().map(|p| (p.x.to_bits(), p.y.to_bits())).collect()
    }

    proptest! {
        /// The block path gives the reference's headings bit for bit (and the same band
        /// hints), whatever the flock, the number of neighbours, which sheep see a dog, and
        /// the hints (none, hit or miss); integer coordinates make ties frequent.
        #[test]
        fn block_path_matches_the_reference(
            pts in prop::collection::vec((-40i32..40, -40i32..40), 2..70),
            k_frac in 0.0..1.0f64,
            dog in (-60.0..60.0f64, -60.0..60.0f64),
            hint in prop::collection::vec(
                prop_oneof![Just(f64::NAN), 0.0..60.0f64], 1..8),
            width in 0.0..6.0f64,
            obstacle in any::<bool>(),
            seed in any::<u64>(),
        ) {
            let sheep: Vec<Vec2> =
                pts.iter().map(|&(x, y)| Vec2::new(x as f64, y as f64) * 0.5).collect();
            let n = sheep.len();
            let headings: Vec<Vec2> =
                (0..n).map(|i| unit_at(i as f64 / n as f64)).collect();
            let k = 1 + ((k_frac * (n - 1) as f64) as usize).min(n - 1);
            let params = ModelParams {
                neighbours: crate::NeighbourRule::Count(k),
                sheep_dog_range: 25.0,
                ..ModelParams::default()
            };
            let obstacles: Vec<Circle> = if obstacle {
                vec![Circle::new(Vec2::new(3.0, -2.0), 4.0)]
            } else {
                Vec::new()
            };
            let hints: Vec<(f64, f64)> =
                (0..n).map(|i| (hint[i % hint.len()], width)).collect();
            let dogs = [Vec2::new(dog.0, dog.1)];
            let [(fast, fast_hints), (slow, slow_hints)] =
                both_paths(&params, &sheep, &headings, &dogs, &obstacles, &hints, seed);
            prop_assert_eq!(bits(&fast), bits(&slow));
            let hb = |h: &[(f64, f64)]| -> Vec<(u64, u64)> {
                h.iter().map(|p| (p.0.to_bits(), p.1.to_bits())).collect()
            };
            prop_assert_eq!(hb(&fast_hints), hb(&slow_hints));
        }

        /// The selection agrees with a full sort by (distance, index), bit for bit with the
        /// chosen sheep summed in index order, whatever the pivot band (none, hit or miss).
        #[test]
        fn lcm_matches_a_full_sort(
            pts in prop::collection::vec((-50i32..50, -50i32..50), 2..60),
            i_frac in 0.0..1.0f64,
            k_frac in 0.0..1.0f64,
            pivot in prop_oneof![Just(f64::NAN), 0.0..80.0f64],
            band in 0.0..10.0f64,
        ) {
            // Integer coordinates make ties frequent.
            let sheep: Vec<Vec2> = pts.iter().map(|&(x, y)| Vec2::new(x as f64, y as f64) * 0.5).collect();
            let n = sheep.len();
            let i = ((i_frac * n as f64) as usize).min(n - 1);
            let k = 1 + ((k_frac * (n - 1) as f64) as usize).min(n - 2);
            let mut scratch = Lane::with_capacity(n);
            let mut hint = (pivot, band);
            let got = lcm(&sheep, i, k, 4.0, &mut scratch, &mut hint);
            let mut order: Vec<(u64, usize)> = (0..n)
                .filter(|&j| j != i)
                .map(|j| (sheep[i].distance_squared(sheep[j]).to_bits(), j))
                .collect();
            order.sort_unstable();
            let want = order[..k].iter().map(|&(_, j)| sheep[j]).sum::<Vec2>() / k as f64;
            prop_assert!((got - want).length() < 1e-9, "{:?} vs {:?}", got, want);
            // The same set summed as the model does: those strictly closer than τ in index
            // order, then the ties at τ in index order.
            let tau = order[k - 1].0;
            let mut chosen: Vec<usize> = order[..k].iter().filter(|&&(d, _)| d < tau).map(|&(_, j)| j).collect();
            chosen.sort_unstable();
            let mut ties: Vec<usize> = order[..k].iter().filter(|&&(d, _)| d == tau).map(|&(_, j)| j).collect();
            ties.sort_unstable();
            chosen.extend(ties);
            let mut sum = Vec2::ZERO;
            for j in chosen {
                sum += sheep[j];
            }
            let want = sum / k as f64;
            prop_assert_eq!((got.x.to_bits(), got.y.to_bits()), (want.x.to_bits(), want.y.to_bits()));
        }
    }
}
