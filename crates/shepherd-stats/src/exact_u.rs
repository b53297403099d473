//! The exact null distribution of Mann–Whitney's U, without ties.
//!
//! Under the null hypothesis every choice of which `m` of the `m + n` pooled ranks belong to the
//! smaller sample is equally likely, and the number of choices with U = u is the coefficient of
//! qᵘ in the Gaussian binomial `[m+n choose m]_q = ∏_{i=1..m} (1 − q^{n+i}) / (1 − q^i)`. It is
//! built factor by factor, in exact integer arithmetic (each partial product is itself a
//! Gaussian binomial, `[n+i choose i]_q`, so no intermediate exceeds the final counts).

/// P(U ≥ k) for samples of sizes `n1` and `n2` (either order; U's distribution is the same),
/// or `None` if the counts overflow 128 bits (C(n1+n2, n1) ≥ 2¹²⁷: with 8 values in the
/// smaller sample, a larger one of about 2·10⁵).
pub(crate) fn upper_tail(n1: usize, n2: usize, k: u128) -> Option<f64> {
    let (m, n) = (n1.min(n2), n1.max(n2));
    let top = m.checked_mul(n)?; // the largest U
                                 // Room for the degree i·n + i of a product before its division.
    let mut c = vec![0i128; top.checked_add(m)?.checked_add(1)?];
    c[0] = 1;
    for i in 1..=m {
        let degree = (i - 1) * n; // of the product so far
        let s = n + i;
        for d in (s..=degree + s).rev() {
            c[d] = c[d].checked_sub(c[d - s])?;
        }
        for d in i..=degree + s {
            c[d] = c[d].checked_add(c[d - i])?;
        }
    }
    let total = c[..=top].iter().try_fold(0i128, |a, &v| a.checked_add(v))?;
    let k = usize::try_from(k).ok()?;
    let tail = c[k.min(top + 1)..=top]
        .iter()
        .try_fold(0i128, |a, &v| a.checked_add(v))?;
    Some(tail as f64 / total as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// C(a, b) by the multiplicative formula.
    fn binomial(a: u128, b: u128) -> u128 {
        (0..b).fold(1, |acc, i| acc * (a - i) / (i + 1))
    }

    #[test]
    fn small_tables_by_hand() {
        // m = n = 2: U = 0, 1, 2, 2, 3, 4 over the 6 arrangements.
        let want = [6.0, 5.0, 4.0, 2.0, 1.0, 0.0];
        for (k, w) in want.iter().enumerate() {
            assert_eq!(upper_tail(2, 2, k as u128), Some(w / 6.0), "k = {k}");
        }
        // One value against n: U is uniform on 0..=n.
        assert_eq!(upper_tail(1, 4, 3), Some(2.0 / 5.0));
        assert_eq!(upper_tail(4, 1, 0), Some(1.0));
        assert_eq!(upper_tail(3, 3, 100), Some(0.0));
    }

    #[test]
    fn extreme_tail_is_one_arrangement() {
        for (m, n) in [(8, 30), (5, 5), (3, 200), (8, 1000)] {
            let total = binomial((m + n) as u128, m as u128) as f64;
            assert_eq!(
                upper_tail(m, n, (m * n) as u128),
                Some(1.0 / total),
                "{m}×{n}"
            );
        }
    }

    #[test]
    fn counts_that_do_not_fit_are_refused() {
        assert!(upper_tail(8, 100_000, 0).is_some());
        assert!(upper_tail(8, 1_000_000, 0).is_none());
        assert!(upper_tail(70, 80, 0).is_none()); // C(150, 70) ≈ 10⁴⁴
    }
}
