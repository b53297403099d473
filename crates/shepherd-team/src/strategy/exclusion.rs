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
/// Cost: for each herder, each sheep farther from the goal than the herder's best so far
/// (`farthest_from_goal` asks about no other) is tested against the herder's neighbours
/// within `ξ`, stopping at the first strictly closer one: `O(M² + N · Σᵢ nᵢ)` in the worst
/// case (`nᵢ` the neighbours of herder `i`), `O(M·N)` while the neighbourhoods stay bounded
/// and `O(M²·N)` when every herder sees every other. Measured in the crate README.
pub(crate) fn plan(w: &WorldView<'_>, config: &TeamConfig, out: &mut [DogRecord]) {
    let xi = config.exclusion_radius.unwrap_or(w.params.sheep_dog_range);
    let xi2 = xi * xi;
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
        let target = farthest_from_goal(w, |_, s| {
            let mine = s.distance_squared(me);
            senses(w, i, radius, s) && !near.iter().any(|d| d.distance_squared(s) < mine)
        });
        *rec = target.map_or_else(DogRecord::default, |j| chase(w, j));
    }
}
