//! Mid-ranks of two samples pooled: the rank sum behind Mann–Whitney's U and A12.

/// What the pooled ranking of two finite, non-empty samples `x` and `y` gives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RankSum {
    /// 2·U₁, an integer: U₁ = R₁ − n₁(n₁+1)/2 with R₁ the sum of `x`'s mid-ranks, i.e. the
    /// number of pairs with x > y plus half the pairs with x = y.
    pub(crate) u1_twice: u128,
    /// Σ (t³ − t) over the groups of t equal values (0 without ties).
    pub(crate) tie_term: f64,
    /// Whether any value occurs more than once in the pooled sample.
    pub(crate) ties: bool,
}

/// Ranks `x` and `y` together, equal values sharing their mean rank (scipy's `rankdata(...,
/// 'average')`); both must be non-empty and finite (`==` groups the ties, so −0 equals +0).
#[expect(
    clippy::float_cmp,
    reason = "ties are exactly equal values, as in scipy's rankdata"
)]
pub(crate) fn rank_sum(x: &[f64], y: &[f64]) -> RankSum {
    let mut pooled: Vec<(f64, bool)> = x
        .iter()
        .map(|&v| (v, true))
        .chain(y.iter().map(|&v| (v, false)))
        .collect();
    pooled.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    // Twice the rank sum of x: a group at sorted positions i..j (0-based, j exclusive) has
    // mid-rank (i + 1 + j)/2, so every term is an integer.
    let mut r1_twice: u128 = 0;
    let mut tie_term = 0.0;
    let mut ties = false;
    let mut i = 0;
    while i < pooled.len() {
        let mut j = i + 1;
        while j < pooled.len() && pooled[j].0 == pooled[i].0 {
            j += 1;
        }
        let from_x = pooled[i..j].iter().filter(|p| p.1).count() as u128;
        r1_twice += from_x * (i + 1 + j) as u128;
        let t = (j - i) as f64;
        if j - i > 1 {
            ties = true;
            tie_term += t * t * t - t;
        }
        i = j;
    }
    let n1 = x.len() as u128;
    RankSum {
        u1_twice: r1_twice - n1 * (n1 + 1),
        tie_term,
        ties,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn counts_pairs_and_ties() {
        // x > y in 2 pairs (5 > 2, 5 > 3), x = y in 1 (the 2s): U1 = 2.5; the 2s are a tie of 2.
        let r = rank_sum(&[1.0, 2.0, 5.0], &[2.0, 3.0]);
        assert_eq!(r.u1_twice, 5);
        assert!(r.ties);
        assert_eq!(r.tie_term.to_bits(), 6.0f64.to_bits());
        let r = rank_sum(&[1.0, 4.0], &[2.0, 3.0]);
        assert_eq!((r.u1_twice, r.ties, r.tie_term), (4, false, 0.0));
        // Three equal values: t³ − t = 24; −0 and +0 are equal.
        let r = rank_sum(&[0.0, -0.0], &[0.0]);
        assert_eq!((r.u1_twice, r.tie_term), (2, 24.0));
    }

    proptest! {
        #[test]
        fn u1_twice_is_twice_the_pair_count(
            x in prop::collection::vec(0u8..6, 1..12), y in prop::collection::vec(0u8..6, 1..12),
        ) {
            let (x, y): (Vec<f64>, Vec<f64>) =
                (x.iter().map(|&v| f64::from(v)).collect(), y.iter().map(|&v| f64::from(v)).collect());
            let r = rank_sum(&x, &y);
            let gt = x.iter().flat_map(|a| y.iter().map(move |b| a > b)).filter(|&b| b).count();
            let eq = x.iter().flat_map(|a| y.iter().map(move |b| a.total_cmp(b).is_eq())).filter(|&b| b).count();
            prop_assert_eq!(r.u1_twice, (2 * gt + eq) as u128);
            let mut pooled: Vec<f64> = x.iter().chain(&y).copied().collect();
            pooled.sort_by(f64::total_cmp);
            pooled.dedup();
            prop_assert_eq!(r.ties, pooled.len() < x.len() + y.len());
        }
    }
}
