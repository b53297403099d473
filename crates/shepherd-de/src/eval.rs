//! Evaluating a batch of vectors, serially or (feature `rayon`) in parallel.

use crate::{Evaluation, Problem};

/// `Sync` when the `rayon` feature is on, nothing otherwise.
///
/// [`De::solve`](crate::De::solve) requires `P: MaybeSync`, so the parallel build can share the
/// problem between threads while the serial build accepts problems that are not `Sync` (e.g. with
/// a `RefCell` cache). It is implemented for every type that qualifies.
#[cfg(feature = "rayon")]
pub trait MaybeSync: Sync {}
#[cfg(feature = "rayon")]
impl<T: Sync + ?Sized> MaybeSync for T {}

/// `Sync` when the `rayon` feature is on, nothing otherwise.
///
/// [`De::solve`](crate::De::solve) requires `P: MaybeSync`, so the parallel build can share the
/// problem between threads while the serial build accepts problems that are not `Sync` (e.g. with
/// a `RefCell` cache). It is implemented for every type that qualifies.
#[cfg(not(feature = "rayon"))]
pub trait MaybeSync {}
#[cfg(not(feature = "rayon"))]
impl<T: ?Sized> MaybeSync for T {}

/// Evaluates the rows of `xs` into `out`.
///
/// Serial: one call of [`Problem::evaluate_population`]. Parallel: [`Problem::evaluate`] per row
/// on the rayon pool; on failure the error of the lowest failing row is returned, as the default
/// serial `evaluate_population` does, so both are deterministic.
pub(crate) fn evaluate_batch<P: Problem + MaybeSync + ?Sized>(
    problem: &P,
    xs: &[f64],
    out: &mut [Evaluation],
    parallel: bool,
) -> Result<(), P::Error> {
    #[cfg(feature = "rayon")]
    if parallel {
        return parallel_rows(problem.dimension(), xs, out, |_, x| problem.evaluate(x));
    }
    let _ = parallel;
    problem.evaluate_population(xs, out)
}

/// Evaluates the rows of `xs` (trials) into `out` against their `incumbents`
/// ([`Problem::evaluate_against`]); serial: one call of
/// [`Problem::evaluate_population_against`]; parallel and error order as [`evaluate_batch`].
pub(crate) fn evaluate_trials<P: Problem + MaybeSync + ?Sized>(
    problem: &P,
    xs: &[f64],
    incumbents: &[Evaluation],
    out: &mut [Evaluation],
    parallel: bool,
) -> Result<(), P::Error> {
    #[cfg(feature = "rayon")]
    if parallel {
        return parallel_rows(problem.dimension(), xs, out, |i, x| {
            problem.evaluate_against(x, &incumbents[i])
        });
    }
    let _ = parallel;
    problem.evaluate_population_against(xs, incumbents, out)
}

/// `out[i] = eval(i, row i of xs)` on the rayon pool; the error of the lowest failing row.
#[cfg(feature = "rayon")]
fn parallel_rows<E: Send>(
    d: usize,
    xs: &[f64],
    out: &mut [Evaluation],
    eval: impl Fn(usize, &[f64]) -> Result<Evaluation, E> + Sync,
) -> Result<(), E> {
    use rayon::prelude::*;
    let failure = out
        .par_iter_mut()
        .zip(xs.par_chunks_exact(d))
        .enumerate()
        .filter_map(|(i, (e, x))| match eval(i, x) {
            Ok(v) => {
                *e = v;
                None
            }
            Err(err) => Some((i, err)),
        })
        .min_by_key(|(i, _)| *i);
    match failure {
        Some((_, err)) => Err(err),
        None => Ok(()),
    }
}
