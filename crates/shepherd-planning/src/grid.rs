//! A uniform grid over the field that buckets the violation circles by the cells they reach,
//! so that a sample is tested only against the circles that can contain it.

use shepherd_geom::math::Vec2;

/// A violation circle as the hot loop needs it: a sample `p` is in violation iff
/// `|p − center|² < reach2` (`reach2 = reach²`, precomputed), and then contributes
/// `(reach − |p − center|) · inv_r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Item {
    pub(crate) center: Vec2,
    pub(crate) reach: f64,
    pub(crate) reach2: f64,
    pub(crate) inv_r: f64,
}

impl Item {
    /// The circle `center`, violation reach `reach`, radius `r`.
    pub(crate) fn new(center: Vec2, reach: f64, r: f64) -> Self {
        Self {
            center,
            reach,
            reach2: reach * reach,
            inv_r: 1.0 / r,
        }
    }
}

/// Cells × circles in compressed-row form: the circles of cell `k` are
/// `items[cells[k].0..cells[k].1]`, stored by value for locality (one load and one bounds check
/// per look-up for the range).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CircleGrid {
    /// The corner of the bordered grid: one cell outside the covered extent on each side.
    origin: Vec2,
    inv_h: f64,
    /// Cells per row of the bordered grid (`nx + 2`).
    stride: usize,
    /// The last column / row of the bordered grid (`nx + 1`, `ny + 1`), a border cell.
    last_x: u32,
    last_y: u32,
    cells: Vec<(u32, u32)>,
    items: Vec<Item>,
}

/// At most this many cells per axis.
const MAX_CELLS: usize = 128;

/// Cell side as a fraction of the mean reach.
const CELL_PER_REACH: f64 = 0.1;

impl CircleGrid {
    /// Buckets `items` over a grid that covers `lo..hi` (the field) and every circle's reach, so
    /// that a point outside the grid is outside every circle. Cells are about half the mean reach
    /// wide (`CELL_PER_REACH`; at least 1/`MAX_CELLS` of the covered extent). Small cells pay off:
    /// a cell outside the union of the discs lists no circle, so only samples near or inside a
    /// disc test any (stage 1 with 80 sheep: 187 M instructions per plan at 0.5, 68 M at 0.1).
    pub(crate) fn new(lo: Vec2, hi: Vec2, items: &[Item]) -> Self {
        let (lo, h, nx, ny) = layout(lo, hi, items);
        // One empty border cell on each side, so that a look-up needs no range test: the
        // saturating casts and a `min` send every point outside the covered extent (and NaN) to
        // a border cell. A point within rounding of a cell edge may land in the neighbour cell:
        // harmless, the cells are padded by `1e-9·h` (far above that rounding), so every circle
        // that contains the point is listed there too, in the same (input) order.
        let stride = nx + 2;
        let pad = 1e-9 * h;
        // Each circle is tested only against the cells of its bounding box widened by one cell
        // on each side: a cell farther out is more than `h − pad` beyond the disc, so the test
        // would fail there too. The result is the same grid as testing every cell
        // against every circle (`new_reference`, compared in the tests), built in
        // O(Σ cells per circle) instead of O(cells × circles) (stage 2 with 13 obstacles:
        // 2.6 M instructions per problem before, see the crate README's "Evaluation cost").
        let span = |c: f64, l: f64, reach: f64, n: usize| {
            let a = ((c - reach - l) / h).floor() - 1.0;
            let b = ((c + reach - l) / h).floor() + 1.0;
            // Saturating casts: a circle left of the grid gives 0, right of it `n − 1` or more.
            (a.max(0.0) as usize, (b.max(0.0) as usize).min(n - 1))
        };
        // The hits circle by circle (so each cell's circles come in input order), then placed
        // by cell with a counting sort (stable). The cell test is the reference's
        // (`it.center.clamp(cmin, cmax)`, then `distance_squared ≤ reach²`) per coordinate,
        // with the cells' edges computed once: the same operations, the same bits.
        let clamp = |c: f64, a: f64, b: f64| {
            let m = if c > a { c } else { a };
            if m < b {
                m
            } else {
                b
            }
        };
        let edges = |l: f64, n: usize| -> Vec<(f64, f64)> {
            (0..n)
                .map(|i| (l + i as f64 * h - pad, l + (i as f64 + 1.0) * h + pad))
                .collect()
        };
        let (xs, ys) = (edges(lo.x, nx), edges(lo.y, ny));
        let mut hits: Vec<(u32, u32)> = Vec::new();
        let mut cells = vec![(0u32, 0u32); stride * (ny + 2)];
        for (i, it) in items.iter().enumerate() {
            let (x0, x1) = span(it.center.x, lo.x, it.reach, nx);
            let (y0, y1) = span(it.center.y, lo.y, it.reach, ny);
            for (iy, &(ya, yb)) in ys.iter().enumerate().take(y1 + 1).skip(y0) {
                let dy = clamp(it.center.y, ya, yb) - it.center.y;
                let dy2 = dy * dy;
                if dy2 > it.reach2 {
                    continue;
                }
                let row = (iy + 1) * stride + 1;
                for (ix, &(xa, xb)) in xs.iter().enumerate().take(x1 + 1).skip(x0) {
                    let dx = clamp(it.center.x, xa, xb) - it.center.x;
                    if dx * dx + dy2 <= it.reach2 {
                        hits.push(((row + ix) as u32, i as u32));
                        cells[row + ix].1 += 1;
                    }
                }
            }
        }
        let mut offset = 0;
        for iy in 0..ny {
            for ix in 0..nx {
                let c = &mut cells[(iy + 1) * stride + ix + 1];
                *c = (offset, offset + c.1);
                offset = c.1;
            }
        }
        let mut fill: Vec<u32> = cells.iter().map(|c| c.0).collect();
        let mut cell_items = vec![Item::new(Vec2::ZERO, 0.0, 1.0); hits.len()];
        for &(k, i) in &hits {
            let slot = &mut fill[k as usize];
            cell_items[*slot as usize] = items[i as usize];
            *slot += 1;
        }
        Self {
            origin: lo - h,
            inv_h: 1.0 / h,
            stride,
            last_x: nx as u32 + 1,
            last_y: ny as u32 + 1,
            cells,
            items: cell_items,
        }
    }

    /// The grid [`new`](Self::new) builds, by testing every cell against every circle: the
    /// slow reference it is compared with.
    #[cfg(test)]
    fn new_reference(lo: Vec2, hi: Vec2, items: &[Item]) -> Self {
        let fast = Self::new(lo, hi, items);
        let (lo, h, nx, ny) = layout(lo, hi, items);
        let mut cells = vec![(0, 0); fast.stride * (ny + 2)];
        let mut cell_items = Vec::new();
        let pad = 1e-9 * h;
        for iy in 0..ny {
            for ix in 0..nx {
                let first = cell_items.len() as u32;
                let cmin = lo + Vec2::new(ix as f64, iy as f64) * h - pad;
                let cmax = lo + Vec2::new(ix as f64 + 1.0, iy as f64 + 1.0) * h + pad;
                for it in items {
                    // Closed disc of radius `reach` meets the (padded) cell?
                    let q = it.center.clamp(cmin, cmax);
                    if q.distance_squared(it.center) <= it.reach2 {
                        cell_items.push(*it);
                    }
                }
                cells[(iy + 1) * fast.stride + ix + 1] = (first, cell_items.len() as u32);
            }
        }
        Self {
            cells,
            items: cell_items,
            ..fast
        }
    }

    /// The circles that can contain `p` (none if `p` is outside the grid).
    #[inline]
    pub(crate) fn candidates(&self, p: Vec2) -> &[Item] {
        let g = (p - self.origin) * self.inv_h;
        // Saturating casts: negative and NaN → 0, too large → `u32::MAX`, then clamped to the
        // last (border) cell.
        let ix = (g.x as u32).min(self.last_x) as usize;
        let iy = (g.y as u32).min(self.last_y) as usize;
        let k = iy * self.stride + ix;
        let (a, b) = self.cells[k];
        &self.items[a as usize..b as usize]
    }
}

/// The covered extent's corner, the cell side and the cells per axis of [`CircleGrid::new`].
fn layout(lo: Vec2, hi: Vec2, items: &[Item]) -> (Vec2, f64, usize, usize) {
    let (mut lo, mut hi) = (lo, hi);
    for it in items {
        lo = lo.min(it.center - it.reach);
        hi = hi.max(it.center + it.reach);
    }
    let extent = hi - lo;
    let margin = 1e-9 * extent.max_element().max(1.0);
    lo -= margin;
    hi += margin;
    let extent = hi - lo;
    let mean_reach = if items.is_empty() {
        extent.max_element()
    } else {
        items.iter().map(|i| i.reach).sum::<f64>() / items.len() as f64
    };
    let h = (CELL_PER_REACH * mean_reach).max(extent.max_element() / MAX_CELLS as f64);
    let nx = ((extent.x / h).ceil() as usize).clamp(1, MAX_CELLS);
    let ny = ((extent.y / h).ceil() as usize).clamp(1, MAX_CELLS);
    let h = (extent.x / nx as f64).max(extent.y / ny as f64);
    (lo, h, nx, ny)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Up to 40 circles of radius 0.01–80 and reach up to 20 more, centred in and around a
    /// field of up to 300 × 300.
    fn arb_items() -> impl Strategy<Value = Vec<Item>> {
        prop::collection::vec(
            (
                -50.0..250.0f64,
                -50.0..250.0f64,
                0.01..80.0f64,
                0.0..20.0f64,
            ),
            0..40,
        )
        .prop_map(|circles| {
            circles
                .iter()
                .map(|&(x, y, r, off)| Item::new(Vec2::new(x, y), r + off, r))
                .collect()
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// The grid built from each circle's cells is the grid of every cell against every
        /// circle: the same cells, the same circles in the same order.
        #[test]
        fn bounding_box_construction_equals_the_reference(
            items in arb_items(),
            hi in (1.0..300.0f64, 1.0..300.0f64),
        ) {
            let (lo, hi) = (Vec2::ZERO, Vec2::new(hi.0, hi.1));
            prop_assert_eq!(CircleGrid::new(lo, hi, &items), CircleGrid::new_reference(lo, hi, &items));
        }

        /// The layout covers the field and every circle's reach with a sliver to spare (each
        /// bound strictly inside, by no more than a relative 1e-6), its cells are no larger than
        /// the chosen side (`CELL_PER_REACH` of the mean reach, or the extent over `MAX_CELLS`)
        /// and no more numerous than that side needs.
        #[test]
        fn the_layout_covers_everything_with_cells_of_the_chosen_side(
            items in arb_items(),
            hi in (1.0..300.0f64, 1.0..300.0f64),
        ) {
            let field_hi = Vec2::new(hi.0, hi.1);
            let (lo, h, nx, ny) = layout(Vec2::ZERO, field_hi, &items);
            let (mut min, mut max) = (Vec2::ZERO, field_hi);
            for it in &items {
                min = min.min(it.center - it.reach);
                max = max.max(it.center + it.reach);
            }
            let ext = max - min;
            let slack = 1e-6 * ext.max_element().max(1.0);
            let top = lo + Vec2::new(nx as f64, ny as f64) * h;
            prop_assert!(lo.x < min.x && lo.y < min.y && lo.x > min.x - slack && lo.y > min.y - slack, "{lo} vs {min}");
            prop_assert!(top.x > max.x && top.y > max.y, "{top} vs {max}");
            prop_assert!((1..=MAX_CELLS).contains(&nx) && (1..=MAX_CELLS).contains(&ny));
            let mean = if items.is_empty() {
                ext.max_element()
            } else {
                items.iter().map(|i| i.reach).sum::<f64>() / items.len() as f64
            };
            let side = (CELL_PER_REACH * mean).max(ext.max_element() / MAX_CELLS as f64);
            prop_assert!(h <= side * (1.0 + 1e-6), "cell {h} above the side {side}");
            let needed = |e: f64| ((e * (1.0 + 1e-6) / side).ceil() as usize).clamp(1, MAX_CELLS);
            prop_assert!(nx <= needed(ext.x) + 1 && ny <= needed(ext.y) + 1, "{nx} x {ny} cells for side {side}");
        }
    }

    #[test]
    fn candidates_include_every_circle_containing_the_point() {
        let items: Vec<Item> = (0..20)
            .map(|k| {
                let a = k as f64 * 0.7;
                Item::new(
                    Vec2::new(50.0 + 40.0 * a.cos(), 50.0 + 30.0 * a.sin()),
                    3.0 + k as f64,
                    1.0,
                )
            })
            .collect();
        let grid = CircleGrid::new(Vec2::ZERO, Vec2::splat(100.0), &items);
        let mut total = 0;
        for i in -30..=130 {
            for j in -30..=130 {
                let p = Vec2::new(i as f64 * 1.013, j as f64 * 0.987);
                let cand = grid.candidates(p);
                total += cand.len();
                for it in &items {
                    if p.distance_squared(it.center) < it.reach2 {
                        assert!(cand.contains(it), "{p} misses a circle");
                    }
                }
            }
        }
        // Culling does something: far fewer candidates than points × circles.
        assert!(total < 161 * 161 * items.len() / 3);
    }
}
