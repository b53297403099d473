//! The `O(M·N)` forms of two rules (issue 13's acceptance): local exclusion read through each
//! sheep's nearest dog is the pairwise rule; the bounded assignment is the Hungarian one on
//! its first `EXACT_ROWS` rows and a set of distinct columns always.

use proptest::prelude::*;
use shepherd_flock::*;
use shepherd_team::{
    bounded_assignment, min_cost_assignment, StrategyKind, TeamConfig, TeamPolicy, EXACT_ROWS,
};

/// The rule as written: dog `i` ignores a sheep another dog within `ξ` of it is strictly
/// closer to, and chases the farthest remaining sheep outside the goal (ties: lower index).
fn pairwise_target(sheep: &[Vec2], dogs: &[Vec2], goal: &Goal, xi: f64, i: usize) -> Option<usize> {
    let me = dogs[i];
    let mut best: Option<(usize, f64)> = None;
    for (j, &s) in sheep.iter().enumerate() {
        if goal.within(s) {
            continue;
        }
        let mine = s.distance_squared(me);
        let excluded = dogs.iter().enumerate().any(|(k, &d)| {
            k != i && d.distance_squared(me) < xi * xi && d.distance_squared(s) < mine
        });
        let d2 = s.distance_squared(goal.region.center);
        if !excluded && best.is_none_or(|(_, b)| d2 > b) {
            best = Some((j, d2));
        }
    }
    best.map(|(j, _)| j)
}

fn point() -> impl Strategy<Value = Vec2> {
    // A coarse grid so that ties (equal distances) happen.
    (0i32..40, 0i32..40).prop_map(|(x, y)| Vec2::new(5.0 * f64::from(x), 5.0 * f64::from(y)))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn local_exclusion_is_the_pairwise_rule(
        sheep in proptest::collection::vec(point(), 1..40),
        dogs in proptest::collection::vec(point(), 1..70),
        xi in prop_oneof![Just(0.5), 1.0f64..200.0, Just(65.0)],
    ) {
        let goal = Goal {
            region: Circle::new(Vec2::ZERO, 15.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 10,
        };
        let params = ModelParams::default();
        let w = WorldView {
            sheep: &sheep, sheep_headings: &[], dogs: &dogs, goal: &goal, obstacles: &[],
            field: &Field::Open, params: &params, step: 0, gcm: gcm(&sheep),
        };
        let mut config = TeamConfig::new(StrategyKind::LocalExclusion, dogs.len());
        config.exclusion_radius = Some(xi);
        let mut team = TeamPolicy::new(config).expect("valid");
        let plan = team.plan(&w);
        for (i, rec) in plan.iter().enumerate() {
            prop_assert_eq!(rec.sheep, pairwise_target(&sheep, &dogs, &goal, xi, i), "dog {}", i);
        }
    }

    #[test]
    fn the_bounded_assignment_is_hungarian_on_its_first_rows_and_distinct(
        costs in (1usize..40).prop_flat_map(|r| (Just(r), 0usize..4)).prop_flat_map(|(r, extra)| {
            proptest::collection::vec(proptest::collection::vec(0.0f64..100.0, r + extra), r)
        })
    ) {
        let cols = bounded_assignment(&costs).expect("rows <= columns");
        prop_assert_eq!(cols.len(), costs.len());
        let mut seen = cols.clone();
        seen.sort_unstable();
        seen.dedup();
        prop_assert_eq!(seen.len(), cols.len());
        let exact = costs.len().min(EXACT_ROWS);
        let head = min_cost_assignment(&costs[..exact]).expect("rows <= columns");
        prop_assert_eq!(&cols[..exact], &head[..]);
        // Each later row took its cheapest column among those still free.
        for r in exact..costs.len() {
            let free_min = (0..costs[r].len())
                .filter(|c| !cols[..r].contains(c))
                .map(|c| costs[r][c])
                .fold(f64::INFINITY, f64::min);
            prop_assert!(costs[r][cols[r]] <= free_min, "row {}", r);
        }
    }
}
