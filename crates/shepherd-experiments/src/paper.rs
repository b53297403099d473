//! The values the paper reports, for printing beside ours.
//!
//! Source: Elsayed et al., "Path Planning for Shepherding a Swarm in a Cluttered Environment
//! using Differential Evolution", Table 1 and Table 2 (`docs/model.md`, sections *Table 1* and
//! *Table 2*, say what each table ran). The paper reports no success rates for Table 2 and
//! 100 % for both models in Table 1.

use serde::Serialize;

/// Best / mean / std of the steps, as one cell of a paper table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperCell {
    /// Fewest steps.
    pub best: f64,
    /// Mean steps.
    pub mean: f64,
    /// Standard deviation of the steps.
    pub std: f64,
}

const fn cell(best: f64, mean: f64, std: f64) -> PaperCell {
    PaperCell { best, mean, std }
}

/// One row of Table 1: `(N, UNSWDST, Strömbom)`.
pub(crate) const TABLE1: [(usize, PaperCell, PaperCell); 3] = [
    (10, cell(370.0, 410.4, 33.86), cell(512.0, 732.5, 112.81)),
    (50, cell(373.0, 376.3, 3.49), cell(391.0, 447.1, 30.61)),
    (100, cell(368.0, 371.6, 1.80), cell(372.0, 378.9, 6.20)),
];

/// One row of Table 2: `(layout, N as printed, UNSWDST, UNSWDST1)`.
///
/// The last block prints N = 60 where the text says 80; we keep the printed value.
pub(crate) const TABLE2: [(&str, usize, PaperCell, PaperCell); 9] = [
    (
        "6 small",
        20,
        cell(267.0, 286.95, 14.31),
        cell(185.0, 211.65, 17.29),
    ),
    (
        "6 small",
        40,
        cell(257.0, 284.10, 13.30),
        cell(191.0, 198.85, 8.40),
    ),
    (
        "6 small",
        80,
        cell(256.0, 339.30, 152.02),
        cell(192.0, 199.15, 5.78),
    ),
    (
        "6 large",
        20,
        cell(263.0, 286.40, 12.16),
        cell(200.0, 254.60, 105.40),
    ),
    (
        "6 large",
        40,
        cell(263.0, 284.80, 16.32),
        cell(196.0, 212.90, 23.06),
    ),
    (
        "6 large",
        80,
        cell(259.0, 308.30, 62.51),
        cell(194.0, 254.90, 104.93),
    ),
    (
        "13 large",
        20,
        cell(214.0, 259.55, 23.44),
        cell(190.0, 215.35, 19.44),
    ),
    (
        "13 large",
        40,
        cell(217.0, 243.90, 16.38),
        cell(191.0, 222.25, 37.49),
    ),
    (
        "13 large",
        60,
        cell(223.0, 247.45, 20.51),
        cell(190.0, 218.75, 18.82),
    ),
];
