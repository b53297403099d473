//! Local exclusion without communication (Lama & di Bernardo 2024, "Shepherding and
//! herdability in complex multiagent systems", Phys. Rev. Research 6, L032012).

use crate::config::TeamConfig;
use crate::geometry::{farthest_first, senses};
use crate::strategy::chase;
use shepherd_flock::{DogRecord, WorldView};

/// **Local exclusion**: herder `i` ignores every target (sheep outside the goal region) that
/// another herder within `ξ` of it (`exclusion_radius`, default `r_s`) is strictly closer to,
/// and chases the farthest remaining target from the goal among those it senses. It needs no
/// messages: only the positions of the herders it sees. Idle when none is left.
///
/// Cost: the sheep outside the goal are sorted once by their distance from it (farthest
/// first, ties by index: `O(N log N)`, shared by every herder); each herder then walks that
/// order and stops at the first sheep it senses that none of its neighbours within `ξ` is
/// strictly closer to, each test stopping at the first closer neighbour. That is the
/// farthest kept sheep with the lowest index among ties, the answer of the rule read in
/// index order (a proptest in `tests/bounds.rs`). A herder whose region holds a far sheep
/// stops after a few of them; the worst case, a herder excluded from almost every sheep,
/// is `O(N·nᵢ)` (`nᵢ` its neighbours), so `O(M² + N log N + N·Σᵢ nᵢ)` in all. Measured in
/// the crate README.
pub(crate) fn plan(w: &WorldView<'_>, config: &TeamConfig, out: &mut [DogRecord]) {
    let xi = config.exclusion_radius.unwrap_or(w.params.sheep_dog_range);
    let xi2 = xi * xi;
    let order = farthest_first(w, w.sheep.len());
    let mut near = Vec::new();
    for (i, rec) in out.iter_mut().enumerate() {
        let me = w.dogs[i];
        near.clear();
        near.extend(
            w.dogs
                .iter()
                .enumerate()
                .filter(|&(k, &d)| k != i && d.distance_squared(me) < xi2)
                .map(|(_, &d)| d),
        );
        let radius = config.dogs.get(i).and_then(|p| p.sensing_radius);
        let target = order.iter().map(|&(j, _)| j).find(|&j| {
            let s = w.sheep[j];
            let mine = s.distance_squared(me);
            senses(w, i, radius, s) && !near.iter().any(|d| d.distance_squared(s) < mine)
        });
        *rec = target.map_or_else(DogRecord::default, |j| chase(w, j));
    }
}
