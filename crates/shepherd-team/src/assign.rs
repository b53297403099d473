//! Minimum-total-cost assignment (the Hungarian method, `pathfinding`'s Kuhn–Munkres).

use pathfinding::kuhn_munkres::kuhn_munkres;
use pathfinding::matrix::Matrix;

/// Costs are rounded to this many units per length unit (10⁻⁶) for the integer Kuhn–Munkres;
/// a non-finite cost counts as [`MAX_COST`].
const SCALE: f64 = 1e6;

/// The largest cost the assignment distinguishes (larger ones are clamped to it).
pub const MAX_COST: f64 = 1e9;

/// For `costs` with `rows ≤ columns` (row `r` is `costs[r]`, every row the same length), the
/// column of each row in an assignment of distinct columns with the least total cost; empty
/// when there are no rows, `None` when a row is longer or shorter than the first or there are
/// more rows than columns. Deterministic (ties are broken by the algorithm's fixed order).
pub fn min_cost_assignment(costs: &[Vec<f64>]) -> Option<Vec<usize>> {
    let Some(first) = costs.first() else {
        return Some(Vec::new());
    };
    let cols = first.len();
    if costs.len() > cols || costs.iter().any(|r| r.len() != cols) {
        return None;
    }
    // Kuhn–Munkres maximises: weights are the negated, scaled, rounded costs.
    let weights: Vec<Vec<i64>> = costs
        .iter()
        .map(|row| {
            row.iter()
                .map(|&c| {
                    let c = if c.is_finite() {
                        c.clamp(-MAX_COST, MAX_COST)
                    } else {
                        MAX_COST
                    };
                    -(c * SCALE).round() as i64
                })
                .collect()
        })
        .collect();
    let matrix = Matrix::from_rows(weights).ok()?;
    Some(kuhn_munkres(&matrix).1)
}

/// The most rows [`bounded_assignment`] matches by the Hungarian method; the rows after them
/// are matched greedily.
pub const EXACT_ROWS: usize = 16;

/// [`min_cost_assignment`] on at most the first [`EXACT_ROWS`] rows, then each further row in
/// order takes its cheapest column not yet taken (ties: the lower column). With at most
/// `EXACT_ROWS` rows it is [`min_cost_assignment`] itself. Its cost is `O(EXACT_ROWS² · C +
/// R · C)` for `R` rows and `C` columns, so linear in the size of the cost matrix, where the
/// Hungarian method alone is `O(R² · C)`. Rows are meant in order of priority (the team's
/// strays, farthest first): the first `EXACT_ROWS` get the optimal assignment among all
/// columns. `None` as [`min_cost_assignment`].
pub fn bounded_assignment(costs: &[Vec<f64>]) -> Option<Vec<usize>> {
    let exact = costs.len().min(EXACT_ROWS);
    let mut columns = min_cost_assignment(&costs[..exact])?;
    let Some(first) = costs.first() else {
        return Some(columns);
    };
    let cols = first.len();
    if costs.len() > cols || costs.iter().any(|r| r.len() != cols) {
        return None;
    }
    let mut taken = vec![false; cols];
    for &c in &columns {
        taken[c] = true;
    }
    let key = |c: f64| {
        if c.is_finite() {
            c.clamp(-MAX_COST, MAX_COST)
        } else {
            MAX_COST
        }
    };
    for row in &costs[exact..] {
        let col = (0..cols)
            .filter(|&c| !taken[c])
            .min_by(|&a, &b| key(row[a]).total_cmp(&key(row[b])))?;
        taken[col] = true;
        columns.push(col);
    }
    Some(columns)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn beyond_the_exact_rows_each_row_takes_its_cheapest_free_column() {
        // EXACT_ROWS rows with a diagonal of zeros take the diagonal; the two rows after them
        // both prefer column 0 (taken) and then the cheapest free column, in row order.
        let cols = EXACT_ROWS + 3;
        let mut costs: Vec<Vec<f64>> = (0..EXACT_ROWS)
            .map(|r| (0..cols).map(|c| if c == r { 0.0 } else { 50.0 }).collect())
            .collect();
        let mut late = vec![10.0; cols];
        late[0] = 0.0;
        late[EXACT_ROWS + 1] = 1.0;
        late[EXACT_ROWS + 2] = 2.0;
        costs.push(late.clone());
        costs.push(late);
        let got = bounded_assignment(&costs).expect("rows <= columns");
        assert_eq!(got[..EXACT_ROWS], (0..EXACT_ROWS).collect::<Vec<_>>()[..]);
        assert_eq!(got[EXACT_ROWS..], [EXACT_ROWS + 1, EXACT_ROWS + 2]);
        // Few rows: the Hungarian result itself; malformed input: None.
        let small = vec![vec![1.0, 2.0], vec![3.0, 10.0]];
        assert_eq!(bounded_assignment(&small), min_cost_assignment(&small));
        assert_eq!(bounded_assignment(&[]), Some(vec![]));
        assert_eq!(bounded_assignment(&[vec![1.0], vec![2.0]]), None);
        // A ragged row after the exact ones (the Hungarian part never sees it): None, not a
        // read past its end.
        let mut ragged: Vec<Vec<f64>> = (0..=EXACT_ROWS).map(|_| vec![1.0; cols]).collect();
        ragged[EXACT_ROWS].pop();
        assert_eq!(bounded_assignment(&ragged), None);
    }

    #[test]
    fn the_assignment_minimises_the_total_not_each_row_greedily() {
        // Greedy row by row: row 0 takes column 0 (1), row 1 then column 1 (10): total 11.
        // Optimal: row 0 → column 1 (2), row 1 → column 0 (3): total 5.
        let costs = vec![vec![1.0, 2.0], vec![3.0, 10.0]];
        assert_eq!(min_cost_assignment(&costs), Some(vec![1, 0]));
        // More columns than rows: row 0 takes the cheap third column.
        let costs = vec![vec![5.0, 4.0, 0.5]];
        assert_eq!(min_cost_assignment(&costs), Some(vec![2]));
        assert_eq!(min_cost_assignment(&[]), Some(vec![]));
        assert_eq!(min_cost_assignment(&[vec![1.0], vec![2.0]]), None);
        assert_eq!(min_cost_assignment(&[vec![f64::NAN, 1.0]]), Some(vec![1]));
    }
}
