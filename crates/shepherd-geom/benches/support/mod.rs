//! The path both benches measure, so that the instruction counts and the wall-clock times are of
//! the same work: the paper's sampler (D = 3, P = 100) on one fixed decision vector.

use shepherd_geom::{PathError, PathSampler, Real, Vec2};
use std::hint::black_box;

pub(crate) struct PaperPath {
    pub(crate) sampler: PathSampler,
    start: Vec2,
    flat: [Real; 6],
    target: Vec2,
    out: Vec<Vec2>,
}

impl PaperPath {
    pub(crate) fn new() -> Result<Self, PathError> {
        let sampler = PathSampler::new(3)?;
        let out = vec![Vec2::ZERO; sampler.samples()];
        Ok(Self {
            sampler,
            start: Vec2::new(0.0, 0.0),
            flat: [20.0, 35.0, 55.0, 30.0, 80.0, 60.0],
            target: Vec2::new(100.0, 80.0),
            out,
        })
    }

    /// The x and y coordinates of start, way-points and target: the values of the two splines.
    pub(crate) fn coordinates(&self) -> ([Real; 5], [Real; 5]) {
        let (s, f, t) = (self.start, &self.flat, self.target);
        ([s.x, f[0], f[2], f[4], t.x], [s.y, f[1], f[3], f[5], t.y])
    }

    /// Samples the path (inputs and samples hidden from the optimiser).
    pub(crate) fn sample(&mut self) -> Result<(), PathError> {
        self.sampler.sample_flat_into(
            black_box(self.start),
            black_box(&self.flat),
            black_box(self.target),
            &mut self.out,
        )?;
        black_box(&self.out);
        Ok(())
    }

    /// The path length (inputs hidden from the optimiser).
    pub(crate) fn length(&mut self) -> Result<Real, PathError> {
        self.sampler
            .flat_length(
                black_box(self.start),
                black_box(&self.flat),
                black_box(self.target),
                &mut self.out,
            )
            .map(black_box)
    }
}
