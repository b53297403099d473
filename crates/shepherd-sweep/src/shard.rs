//! [`Shard`]: one of N disjoint, balanced parts of a sweep's runs, from `--shard I/N` or a
//! Slurm job array's environment.

use std::fmt;
use std::str::FromStr;

/// Part `index` (0-based) of `count` disjoint parts of a sweep's runs: the runs whose global
/// index `cell × runs + run` is `index` modulo `count` (round-robin, so every part has the
/// same number of runs, ±1, and a mix of every cell). Written `I/N` with `I` 1-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Shard {
    index: usize,
    count: usize,
}

/// The most shards a sweep may be split into.
pub const MAX_SHARDS: usize = 100_000;

/// A shard that cannot be: `0/N`, `I/N` with `I > N`, or not of the form `I/N`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShardError(String);

impl fmt::Display for ShardError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ShardError {}

impl Shard {
    /// The whole sweep (`1/1`).
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Shard `index` (0-based) of `count`.
    ///
    /// # Errors
    /// `count` is 0 or above [`MAX_SHARDS`], or `index >= count`.
    pub fn new(index: usize, count: usize) -> Result<Self, ShardError> {
        if count == 0 || count > MAX_SHARDS {
            return Err(ShardError(format!(
                "the shard count must be in 1..={MAX_SHARDS}, got {count}"
            )));
        }
        if index >= count {
            return Err(ShardError(format!(
                "shard {} of {count} does not exist (shards are numbered 1 to {count})",
                index + 1
            )));
        }
        Ok(Self { index, count })
    }

    /// The shard a Slurm job-array task runs, from `SLURM_ARRAY_TASK_ID`,
    /// `SLURM_ARRAY_TASK_COUNT` and `SLURM_ARRAY_TASK_MIN` (the first task's id, default 0):
    /// task `id` runs shard `id - min` (0-based) of `count`. `var` looks a variable up (the
    /// process's environment: `|k| std::env::var(k).ok()`). `Ok(None)` outside an array.
    ///
    /// # Errors
    /// A variable that is not a number, a task id outside `min..min + count` (an array with
    /// a step, `--array=0-9:2`, is not supported), or a task id without a count.
    pub fn from_slurm(var: impl Fn(&str) -> Option<String>) -> Result<Option<Self>, ShardError> {
        let Some(id) = var("SLURM_ARRAY_TASK_ID") else {
            return Ok(None);
        };
        let number = |name: &str, v: &str| {
            v.trim().parse::<usize>().map_err(|_| {
                ShardError(format!("{name} must be a non-negative integer, got {v:?}"))
            })
        };
        let id = number("SLURM_ARRAY_TASK_ID", &id)?;
        let Some(count) = var("SLURM_ARRAY_TASK_COUNT") else {
            return Err(ShardError(
                "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not (pass --shard I/N)"
                    .into(),
            ));
        };
        let count = number("SLURM_ARRAY_TASK_COUNT", &count)?;
        let min = match var("SLURM_ARRAY_TASK_MIN") {
            Some(m) => number("SLURM_ARRAY_TASK_MIN", &m)?,
            None => 0,
        };
        match id.checked_sub(min).filter(|&i| i < count) {
            Some(i) => Self::new(i, count).map(Some),
            None => Err(ShardError(format!(
                "SLURM_ARRAY_TASK_ID {id} is outside {min}..{} (use a contiguous array without a step, e.g. --array=0-{})",
                min + count,
                count.saturating_sub(1)
            ))),
        }
    }

    /// The 0-based index.
    pub fn index(&self) -> usize {
        self.index
    }
    /// The number of shards.
    pub fn count(&self) -> usize {
        self.count
    }
    /// Whether global job `job` (`cell × runs + run`) is this shard's.
    pub fn owns(&self, job: usize) -> bool {
        job % self.count == self.index
    }
    /// This shard's jobs among `total`, in order.
    pub fn jobs(&self, total: usize) -> impl Iterator<Item = usize> {
        (self.index..total).step_by(self.count)
    }
    /// The name of its output file: `shard-I-of-N.csv` (`I` 1-based).
    pub fn file_name(&self) -> String {
        format!("shard-{}-of-{}.csv", self.index + 1, self.count)
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index + 1, self.count)
    }
}

impl FromStr for Shard {
    type Err = ShardError;

    /// `I/N`, `I` in `1..=N`.
    fn from_str(s: &str) -> Result<Self, ShardError> {
        let bad = || {
            ShardError(format!(
                "expected I/N with 1 <= I <= N (e.g. 2/8), got {s:?}"
            ))
        };
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let i: usize = i.trim().parse().map_err(|_| bad())?;
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        if i == 0 {
            return Err(bad());
        }
        Self::new(i - 1, n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn parses_and_prints_one_based() {
        let s: Shard = "2/5".parse().unwrap();
        assert_eq!((s.index(), s.count(), s.to_string()), (1, 5, "2/5".into()));
        assert_eq!(s.file_name(), "shard-2-of-5.csv");
        for bad in ["0/3", "4/3", "1/0", "x/2", "3", "1/2/3", ""] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }

    #[test]
    fn slurm_array_variables() {
        let env = |vars: &'static [(&'static str, &'static str)]| {
            move |k: &str| {
                vars.iter()
                    .find(|(n, _)| *n == k)
                    .map(|(_, v)| v.to_string())
            }
        };
        assert_eq!(Shard::from_slurm(env(&[])), Ok(None));
        let s = Shard::from_slurm(env(&[
            ("SLURM_ARRAY_TASK_ID", "3"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ]));
        assert_eq!(s, Ok(Some(Shard::new(3, 4).unwrap())));
        // `--array=1-4`: ids 1..=4, min 1.
        let s = Shard::from_slurm(env(&[
            ("SLURM_ARRAY_TASK_ID", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
        ]));
        assert_eq!(s, Ok(Some(Shard::new(0, 4).unwrap())));
        for vars in [
            &[("SLURM_ARRAY_TASK_ID", "1")][..],
            &[
                ("SLURM_ARRAY_TASK_ID", "x"),
                ("SLURM_ARRAY_TASK_COUNT", "2"),
            ],
            &[
                ("SLURM_ARRAY_TASK_ID", "8"),
                ("SLURM_ARRAY_TASK_COUNT", "3"),
            ],
            &[
                ("SLURM_ARRAY_TASK_ID", "0"),
                ("SLURM_ARRAY_TASK_COUNT", "3"),
                ("SLURM_ARRAY_TASK_MIN", "1"),
            ],
        ] {
            let leaked: &'static [(&'static str, &'static str)] =
                Box::leak(vars.to_vec().into_boxed_slice());
            assert!(Shard::from_slurm(env(leaked)).is_err(), "{vars:?}");
        }
    }

    proptest! {
        #[test]
        fn shards_partition_the_jobs_and_are_balanced(total in 0usize..2000, count in 1usize..64) {
            let mut seen = vec![0u32; total];
            let mut sizes = Vec::new();
            for i in 0..count {
                let s = Shard::new(i, count).unwrap();
                let jobs: Vec<usize> = s.jobs(total).collect();
                prop_assert!(jobs.iter().all(|&j| s.owns(j)));
                for &j in &jobs {
                    seen[j] += 1;
                }
                sizes.push(jobs.len());
            }
            prop_assert!(seen.iter().all(|&n| n == 1));
            let (lo, hi) = (sizes.iter().min().unwrap(), sizes.iter().max().unwrap());
            prop_assert!(hi - lo <= 1);
        }
    }
}
