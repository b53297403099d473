//! The summary's charts: for each numeric axis, mean steps (with the bootstrap CI band) and
//! the success rate (with the Wilson band) against it, one line per comparison value (against
//! a numeric comparison axis: one per value of the first other axis), one facet per
//! combination of the other axes, drawn with shepherd-experiments' render code; more facets
//! than a file holds are split into several files by the fewest axes that fit.

use super::compute::{CellStats, Stats};
use super::read::RunsTable;
use shepherd_experiments::render::{stacked_svg, LineChart, LinePoint, LineSeries};

/// The most facets one chart file holds; an axis with more combinations of the other axes is
/// charted in several files, `chart-<axis>-<metric>-<part>.svg`, split by the values of the
/// fewest facet axes that bring each file within this many.
pub const MAX_FACETS: usize = 24;

/// The most facet axes [`split_axes`] tries subsets of (more are split by their prefix).
const MAX_SPLIT_CANDIDATES: usize = 12;

/// A chart file: its name, what its part holds (the split axes' values, empty for a chart in
/// one file) and SVG text.
pub(crate) struct ChartFile {
    pub(crate) name: String,
    pub(crate) part: String,
    pub(crate) svg: String,
}

/// The file name's form of an axis key: anything but `[A-Za-z0-9._-]` becomes `_`.
fn file_key(axis: &str) -> String {
    axis.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Whether, over the listed cells, axis `a`'s value determines axis `b`'s (every cell with
/// the same `a` value has the same `b` value), as for two axes of one `[[zip]]` group.
fn determines(listed: &[(&CellStats, &Vec<String>)], a: usize, b: usize) -> bool {
    let mut seen: Vec<(&str, &str)> = Vec::new();
    for (_, v) in listed {
        match seen.iter().find(|(x, _)| *x == v[a].as_str()) {
            Some((_, y)) if *y != v[b].as_str() => return false,
            Some(_) => {}
            None => seen.push((v[a].as_str(), v[b].as_str())),
        }
    }
    true
}

/// The number of distinct values axis `a` takes over the listed cells.
fn distinct(listed: &[(&CellStats, &Vec<String>)], a: usize) -> usize {
    let mut v: Vec<&str> = listed.iter().map(|(_, v)| v[a].as_str()).collect();
    v.sort_unstable();
    v.dedup();
    v.len()
}

/// The distinct keys in order of first appearance, each with the positions (in `keys`'
/// order) that have it.
fn group_by<'a>(keys: impl Iterator<Item = Vec<&'a str>>) -> Vec<(Vec<&'a str>, Vec<usize>)> {
    let mut groups: Vec<(Vec<&str>, Vec<usize>)> = Vec::new();
    for (j, key) in keys.enumerate() {
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, members)) => members.push(j),
            None => groups.push((key, vec![j])),
        }
    }
    groups
}

/// The positions in `fixed` (the facet axes, `keys[f][p]` the value of facet `f`'s `p`-th) of
/// the axes to split the facets by: the subset giving the fewest files in which no file has
/// more than `MAX_FACETS` facets, then the smallest, then the first in axis order; empty when
/// the facets fit one file.
fn split_axes(keys: &[Vec<&str>], fixed: usize) -> Vec<usize> {
    let fits = |subset: &[usize]| -> Option<usize> {
        let groups = group_by(
            keys.iter()
                .map(|key| subset.iter().map(|&p| key[p]).collect()),
        );
        groups
            .iter()
            .all(|(_, members)| members.len() <= MAX_FACETS)
            .then_some(groups.len())
    };
    if keys.len() <= MAX_FACETS {
        return Vec::new();
    }
    let tried = fixed.min(MAX_SPLIT_CANDIDATES);
    let mut best: Option<(usize, Vec<usize>)> = None;
    // Subsets by size, each size in lexicographic order, so the first best is kept.
    for size in 1..=tried {
        let mut subset: Vec<usize> = (0..size).collect();
        loop {
            if let Some(files) = fits(&subset) {
                if best.as_ref().is_none_or(|(b, _)| files < *b) {
                    best = Some((files, subset.clone()));
                }
            }
            // The next subset of this size.
            let Some(i) = (0..size).rev().find(|&i| subset[i] < tried - size + i) else {
                break;
            };
            subset[i] += 1;
            for j in i + 1..size {
                subset[j] = subset[j - 1] + 1;
            }
        }
    }
    // Every facet axis together always fits (one facet per file) when few enough were tried.
    best.map_or_else(|| (0..fixed).collect(), |(_, s)| s)
}

/// The charts, and a line for each numeric axis that is not charted (its values follow
/// another axis's, as in a `[[zip]]` group: its chart would repeat that axis's).
pub(crate) fn charts(t: &RunsTable, st: &Stats) -> (Vec<ChartFile>, Vec<String>) {
    let listed: Vec<(&CellStats, &Vec<String>)> = st
        .cells
        .iter()
        .filter_map(|c| c.values.as_ref().map(|v| (c, v)))
        .collect();
    let multi: Vec<bool> = (0..t.axes.len())
        .map(|a| distinct(&listed, a) > 1)
        .collect();
    let mut files = Vec::new();
    let mut skipped = Vec::new();
    for (k, axis) in t.axes.iter().enumerate() {
        // The lines: one per comparison value; against a numeric comparison axis itself, one
        // per value of the first other axis (e.g. D on the x axis, a line per layout).
        let series_axis = if Some(k) == st.comparison {
            (0..t.axes.len()).find(|&i| i != k)
        } else {
            st.comparison
        };
        let xs: Option<Vec<f64>> = listed
            .iter()
            .map(|(_, v)| v[k].parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        let Some(xs) = xs else { continue };
        let mut distinct_x = xs.clone();
        distinct_x.sort_by(f64::total_cmp);
        distinct_x.dedup();
        if distinct_x.len() < 2 {
            continue;
        }
        // An axis that follows another one (which it does not determine) has each facet or
        // line at a single x: no chart.
        if let Some(y) = (0..t.axes.len()).find(|&y| {
            y != k && multi[y] && determines(&listed, y, k) && !determines(&listed, k, y)
        }) {
            skipped.push(format!(
                "`{axis}`: its values follow `{}`'s (one `{axis}` for each `{}`): no chart of its own",
                t.axes[y], t.axes[y]
            ));
            continue;
        }
        // Facets: the values of the axes other than this one and the lines', leaving out the
        // varying axes that follow this one (they change along x, as a zipped partner with
        // fewer values does). A partner that determines x as well (a one-to-one zip) stays a
        // facet: its values are x's under another name.
        let fixed_axes: Vec<usize> = (0..t.axes.len())
            .filter(|&i| i != k && Some(i) != series_axis)
            .filter(|&i| !(multi[i] && determines(&listed, k, i) && !determines(&listed, i, k)))
            .collect();
        let facets = group_by(
            listed
                .iter()
                .map(|(_, v)| fixed_axes.iter().map(|&i| v[i].as_str()).collect()),
        );
        // Split into parts when there are more facets than a file holds.
        let varying: Vec<usize> = (0..fixed_axes.len())
            .filter(|&p| multi[fixed_axes[p]])
            .collect();
        let keys: Vec<Vec<&str>> = facets
            .iter()
            .map(|(key, _)| varying.iter().map(|&p| key[p]).collect())
            .collect();
        let split: Vec<usize> = split_axes(&keys, varying.len())
            .into_iter()
            .map(|q| varying[q])
            .collect();
        let parts = group_by(
            facets
                .iter()
                .map(|(key, _)| split.iter().map(|&p| key[p]).collect()),
        );
        for metric in ["steps", "success"] {
            for (p, (values, members)) in parts.iter().enumerate() {
                let charts: Vec<LineChart> = members
                    .iter()
                    .map(|&f| {
                        facet_chart(
                            t,
                            &listed,
                            &xs,
                            k,
                            series_axis,
                            &fixed_axes,
                            &facets[f],
                            metric,
                        )
                    })
                    .collect();
                let (name, part) = if parts.len() == 1 {
                    (
                        format!("chart-{}-{metric}.svg", file_key(axis)),
                        String::new(),
                    )
                } else {
                    let part: Vec<String> = split
                        .iter()
                        .zip(values)
                        .map(|(&i, v)| format!("{} = {v}", t.axes[fixed_axes[i]]))
                        .collect();
                    (
                        format!("chart-{}-{metric}-{}.svg", file_key(axis), p + 1),
                        part.join(", "),
                    )
                };
                files.push(ChartFile {
                    name,
                    part,
                    svg: stacked_svg(&charts),
                });
            }
        }
    }
    (files, skipped)
}

/// One facet's chart: its lines (one per value of the series axis) against axis `k`.
#[allow(clippy::too_many_arguments)]
fn facet_chart(
    t: &RunsTable,
    listed: &[(&CellStats, &Vec<String>)],
    xs: &[f64],
    k: usize,
    series_axis: Option<usize>,
    fixed_axes: &[usize],
    (key, members): &(Vec<&str>, Vec<usize>),
    metric: &str,
) -> LineChart {
    let axis = &t.axes[k];
    let fixed: Vec<String> = fixed_axes
        .iter()
        .zip(key)
        .map(|(&i, v)| format!("{} = {v}", t.axes[i]))
        .collect();
    let what = if metric == "steps" {
        "Mean steps (successful runs, 95 % bootstrap CI)"
    } else {
        "Success rate (95 % Wilson CI)"
    };
    let title = if fixed.is_empty() {
        format!("{what} vs {axis}")
    } else {
        format!("{what} vs {axis}; {}", fixed.join(", "))
    };
    // One series per value of the lines' axis, in order of first appearance.
    let mut series: Vec<(String, Vec<usize>)> = Vec::new();
    for &j in members {
        let name = series_axis.map_or_else(|| "all cells".to_string(), |c| listed[j].1[c].clone());
        match series.iter_mut().find(|(n, _)| *n == name) {
            Some((_, m)) => m.push(j),
            None => series.push((name, vec![j])),
        }
    }
    let series = series
        .into_iter()
        .map(|(name, mut js)| {
            js.sort_by(|&a, &b| xs[a].total_cmp(&xs[b]));
            let points = js
                .iter()
                .map(|&j| point(listed[j].0, xs[j], metric))
                .collect();
            let name = match series_axis {
                Some(c) => format!("{} = {name}", t.axes[c]),
                None => name,
            };
            LineSeries { name, points }
        })
        .collect();
    LineChart {
        title,
        x_label: axis.clone(),
        y_label: if metric == "steps" {
            "mean steps".into()
        } else {
            "success rate (%)".into()
        },
        y_range: (metric == "success").then_some((0.0, 100.0)),
        series,
    }
}

fn point(c: &CellStats, x: f64, metric: &str) -> LinePoint {
    if metric == "steps" {
        LinePoint {
            x,
            y: c.steps.as_ref().map(|d| d.mean),
            band: c.steps_ci.map(|i| (i.lower, i.upper)),
        }
    } else {
        LinePoint {
            x,
            y: c.success.map(|s| 100.0 * s.0),
            band: c.success.map(|s| (100.0 * s.1.lower, 100.0 * s.1.upper)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every combination of `sizes[a]` values per axis, axis 0 varying slowest.
    fn grid(sizes: &[usize]) -> Vec<Vec<String>> {
        let mut keys = vec![Vec::new()];
        for &n in sizes {
            keys = keys
                .into_iter()
                .flat_map(|k: Vec<String>| {
                    (0..n).map(move |v| {
                        let mut k = k.clone();
                        k.push(v.to_string());
                        k
                    })
                })
                .collect();
        }
        keys
    }

    fn split(keys: &[Vec<String>]) -> Vec<usize> {
        let keys: Vec<Vec<&str>> = keys
            .iter()
            .map(|k| k.iter().map(String::as_str).collect())
            .collect();
        split_axes(&keys, keys.first().map_or(0, Vec::len))
    }

    #[test]
    fn facets_that_fit_one_file_are_not_split() {
        assert!(split(&grid(&[4, 6])).is_empty(), "24 facets fit");
        assert!(split(&[]).is_empty());
    }

    #[test]
    fn the_fewest_files_win_then_the_first_axis() {
        // 2 × 2 × 12 = 48 facets: axis 0 or axis 1 alone gives 2 files of 24; the tie goes to
        // the first; axis 2 alone gives 12 files of 4.
        assert_eq!(split(&grid(&[2, 2, 12])), [0]);
        // 4 × 2 × 6 = 48: axis 0 alone 4 files, axis 1 alone 2 files: the later axis wins.
        assert_eq!(split(&grid(&[4, 2, 6])), [1]);
        // 2 × 2 × 13 = 52: axis 2 alone fits (13 files of 4), but the pair (0, 1) makes 4
        // files of 13: fewer files beat a smaller subset.
        assert_eq!(split(&grid(&[2, 2, 13])), [0, 1]);
    }

    #[test]
    fn every_subset_of_many_axes_is_tried() {
        // Five binary axes (32 facets): each axis alone halves them, so the first wins; the
        // subsets of every size are still walked (a wrong step of the walk reads past the
        // axes).
        assert_eq!(split(&grid(&[2, 2, 2, 2, 2])), [0]);
        // 3 × 3 × 3 × 3 = 81 facets, 24 a file: one axis gives 27 a file (too many); a pair
        // gives 9 files of 9, and the first pair is (0, 1).
        assert_eq!(split(&grid(&[3, 3, 3, 3])), [0, 1]);
        // 1 × 2 × 13 × 2 = 52: axis 2 alone 13 files; the pairs in order (0, 1) 26 a file,
        // (0, 2) 13 files, (0, 3) 26 a file, (1, 2) 26 files, (1, 3) 4 files of 13, (2, 3) 26
        // files; a triple with (1, 3) ties at 4 and the smaller subset stays.
        assert_eq!(split(&grid(&[1, 2, 13, 2])), [1, 3]);
    }
}
