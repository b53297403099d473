//! Merging shard logs into one `runs.csv` sorted by (cell, run): the shards of one sweep only,
//! every run once, missing runs reported.

use crate::rows::{read_rows, record_bytes, Meta, COMPLETE};
use crate::SweepError;
use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The merged file's name.
pub const RUNS_CSV: &str = "runs.csv";

/// What [`merge`] wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MergeReport {
    /// `DIR/runs.csv`.
    pub path: PathBuf,
    /// The shard files read.
    pub shards: Vec<PathBuf>,
    /// Rows written.
    pub rows: usize,
    /// Runs of the sweep with no row (0 unless `allow_partial`).
    pub missing: usize,
    /// The summaries written beside `runs.csv` ([`report`](crate::report)).
    pub summary: crate::SummaryReport,
}

/// Writes `bytes` to `path` through a temporary file in the same directory, renamed into
/// place, so `path` is either the old file or the whole new one.
pub(crate) fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SweepError> {
    let name = path
        .file_name()
        .map_or("out".into(), |n| n.to_string_lossy());
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let written = std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()))
        .and_then(|()| std::fs::rename(&tmp, path));
    written.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        SweepError::io(path, "cannot write the file", e)
    })
}

/// The shard logs in `dir` (`shard-I-of-N.csv`), by name.
fn shard_files(dir: &Path) -> Result<Vec<PathBuf>, SweepError> {
    let entries =
        std::fs::read_dir(dir).map_err(|e| SweepError::io(dir, "cannot read the directory", e))?;
    let mut files: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            let name = p.file_name().map(|n| n.to_string_lossy().into_owned());
            name.is_some_and(|n| {
                n.starts_with("shard-") && n.ends_with(".csv") && n.contains("-of-")
            })
        })
        .collect();
    files.sort();
    Ok(files)
}

/// Merges every shard log in `dir` into `dir/runs.csv` (written atomically): the first line
/// of metadata without the shard, the header, every run's row sorted by (cell, run), and
/// `# complete` (or, with `allow_partial` and runs missing, `# partial: K of T runs missing`);
/// then the summaries beside it ([`report`](crate::report)). The same sweep gives the same bytes whatever the sharding, threads or order of completion.
///
/// # Errors
/// No shard log; a log of a different sweep ([`SweepError::is_mismatch`]) or with another
/// header; one run with two different rows; runs missing without `allow_partial`
/// ([`SweepError::missing_runs`]); a file that cannot be read or written.
pub fn merge(dir: &Path, allow_partial: bool) -> Result<MergeReport, SweepError> {
    let shards = shard_files(dir)?;
    let out = dir.join(RUNS_CSV);
    let Some(first_path) = shards.first() else {
        return Err(SweepError::output(
            dir,
            None,
            "holds no shard file (shard-I-of-N.csv)",
            "run `shepherd sweep FILE --out DIR` first, or give the directory it wrote",
        ));
    };
    let mut first: Option<(Meta, csv::StringRecord)> = None;
    let mut rows: BTreeMap<(usize, usize), (csv::StringRecord, usize)> = BTreeMap::new();
    for (s, path) in shards.iter().enumerate() {
        let bytes =
            std::fs::read(path).map_err(|e| SweepError::io(path, "cannot read the file", e))?;
        let Some(file) = read_rows(path, &bytes)? else {
            continue;
        };
        match &first {
            None => first = Some((file.meta.clone(), file.header.clone())),
            Some((meta, header)) => {
                if file.meta.hash != meta.hash {
                    return Err(SweepError::mismatch(
                        path,
                        format!(
                            "is a shard of a different sweep than {} (hash {}… vs {}…)",
                            first_path.display(),
                            &file.meta.hash[..file.meta.hash.len().min(12)],
                            &meta.hash[..meta.hash.len().min(12)]
                        ),
                    ));
                }
                if &file.header != header {
                    return Err(SweepError::output(
                        path,
                        Some(2),
                        "has another header than the other shards",
                        "remove the odd file",
                    ));
                }
            }
        }
        for (cell, run, record) in file.rows {
            if let Some((other, from)) = rows.get(&(cell, run)) {
                if other != &record {
                    return Err(SweepError::output(
                        path,
                        None,
                        format!(
                            "cell {cell} run {run} differs from its row in {}",
                            shards[*from].display()
                        ),
                        "the shards were run by different builds: rerun one of them",
                    ));
                }
                continue;
            }
            rows.insert((cell, run), (record, s));
        }
    }
    let Some((meta, header)) = first else {
        return Err(SweepError::output(
            first_path,
            None,
            "holds not even a header",
            "run its shard again",
        ));
    };
    let total = meta.cells * meta.runs;
    let missing = total - rows.len();
    if missing > 0 && !allow_partial {
        let firsts: Vec<String> = (0..total)
            .map(|j| (j / meta.runs, j % meta.runs))
            .filter(|k| !rows.contains_key(k))
            .take(5)
            .map(|(c, r)| format!("cell {c} run {r}"))
            .collect();
        return Err(SweepError::missing(
            &out,
            missing,
            format!(
                "{missing} of {total} runs have no row in {} (first: {})",
                dir.display(),
                firsts.join(", ")
            ),
        ));
    }
    let mut text = Meta {
        shard: None,
        ..meta
    }
    .line()
    .into_bytes();
    text.push(b'\n');
    text.extend(record_bytes(&header));
    for (record, _) in rows.values() {
        text.extend(record_bytes(record));
    }
    if missing == 0 {
        text.extend(format!("{COMPLETE}\n").as_bytes());
    } else {
        text.extend(format!("# partial: {missing} of {total} runs missing\n").as_bytes());
    }
    write_atomic(&out, &text)?;
    // The summaries read runs.csv back, so `report DIR` later writes the same bytes.
    let summary = crate::report(dir)?;
    Ok(MergeReport {
        path: out,
        shards,
        rows: rows.len(),
        missing,
        summary,
    })
}
