//! Local exclusion without communication (Lama & di Bernardo 2024, "Shepherding and
//! herdability in complex multiagent systems", Phys. Rev. Research 6, L032012).

use crate::config::TeamConfig;
use crate::geometry::{farthest_from_goal, senses};
use crate::strategy::chase;
use shepherd_flock::{DogRecord, WorldView};

/// **Local exclusion**: herder `i` ignores every target (sheep outside the goal region) that
/// another herder within `ξ` of it (`exclusion_radius`, default `r_s`) is strictly closer to,
/// and chases the farthest remaining target from the goal among those it senses. It needs no
/// messages: only the positions of the herders it sees. Idle when none is left.
///
/// Cost `O(M·N + M²)`, computed so: each sheep's nearest herder `j` (lowest index on a tie) in
/// one pass over the pairs; the herders' `ξ`-neighbourhoods as bit sets. Then for herder `i`
/// and sheep `s` the rule's answer is read in `O(1)`: `j = i`, or `j` exactly as far as `i`,
/// means nobody is strictly closer (kept); `j` a neighbour of `i` means a neighbour is
/// strictly closer (ignored). Only when `j` is farther than `ξ` from `i` are `i`'s neighbours
/// scanned (stopping at the first strictly closer one), and only for the sheep that would be
/// `i`'s farthest target so far (`farthest_from_goal` asks about a sheep only when it is
/// farther from the goal than its current best), so the scans are `O(nᵢ)` on a few sheep per
/// herder. The answer is the rule's, unchanged (`tests/rules.rs`; a proptest against the
/// pairwise definition).
pub(crate) fn plan(w: &WorldView<'_>, config: &TeamConfig, out: &mut [DogRecord]) {
    let xi = config.exclusion_radius.unwrap_or(w.params.sheep_dog_range);
    let xi2 = xi * xi;
    let m = w.dogs.len();
    let words = m.div_ceil(64);
    // Neighbourhoods within ξ (not the dog itself), as bit sets and as lists.
    let mut bits = vec![0u64; m * words];
    let mut lists: Vec<Vec<usize>> = vec![Vec::new(); m];
    for i in 0..m {
        for k in (i + 1)..m {
            if w.dogs[k].distance_squared(w.dogs[i]) < xi2 {
                bits[i * words + k / 64] |= 1 << (k % 64);
                bits[k * words + i / 64] |= 1 << (i % 64);
                lists[i].push(k);
                lists[k].push(i);
            }
        }
    }
    // Each sheep's nearest dog and its squared distance.
    let nearest: Vec<(usize, f64)> = w
        .sheep
        .iter()
        .map(|&s| {
            let mut best = (0, f64::INFINITY);
            for (k, &d) in w.dogs.iter().enumerate() {
                let d2 = d.distance_squared(s);
                if d2 < best.1 {
                    best = (k, d2);
                }
            }
            best
        })
        .collect();
    for (i, rec) in out.iter_mut().enumerate() {
        let me = w.dogs[i];
        let radius = config.dogs.get(i).and_then(|p| p.sensing_radius);
        let row = &bits[i * words..(i + 1) * words];
        let target = farthest_from_goal(w, |j, s| {
            if !senses(w, i, radius, s) {
                return false;
            }
            let mine = s.distance_squared(me);
            let (k, theirs) = nearest[j];
            if k == i || theirs >= mine || mine.is_nan() {
                // Nobody is strictly closer than `i`.
                return true;
            }
            if row[k / 64] >> (k % 64) & 1 == 1 {
                return false;
            }
            !lists[i]
                .iter()
                .any(|&n| w.dogs[n].distance_squared(s) < mine)
        });
        *rec = target.map_or_else(DogRecord::default, |j| chase(w, j));
    }
}
