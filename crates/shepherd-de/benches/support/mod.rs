//! Shared by the benches: a problem whose evaluation costs almost nothing, so a run measures the
//! optimiser's own work.

use std::convert::Infallible;

use shepherd_de::{De, Evaluation, Problem};

/// Σ x on [−1, 1]^6.
pub(crate) struct SumOfX;

impl Problem for SumOfX {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        6
    }
    fn bounds(&self, _j: usize) -> (f64, f64) {
        (-1.0, 1.0)
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Infallible> {
        Ok(Evaluation::feasible(x.iter().sum()))
    }
}

/// The paper's configuration: population 30, 150 generations.
pub(crate) fn paper_de() -> De {
    De::builder()
        .population(30)
        .max_generations(150)
        .build()
        .expect("valid settings")
}
