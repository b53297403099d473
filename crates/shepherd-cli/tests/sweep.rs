//! `shepherd sweep` end to end: a sweep killed with SIGKILL and resumed gives the bytes of an
//! uninterrupted one; shards merged; the Slurm script; one-line errors.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn shepherd(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_shepherd"))
        .args(args)
        .output()
        .expect("run shepherd")
}

fn ok(args: &[&str]) -> String {
    let out = shepherd(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("shepherd-cli-sweep-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// 48 quick runs (≈ 1 s on 2 threads of a debug build): enough to be killed mid-way.
const SWEEP: &str = r#"
base = "table2-6-small"
runs = 12
seed = 5
comparison = "policy"

[axes]
policy = ["unswdst", "unswdst1"]
"flock.n" = [5, 10]
"#;

fn sweep_file(dir: &Path) -> String {
    let path = dir.join("sweep.toml");
    std::fs::write(&path, SWEEP).unwrap();
    path.to_str().unwrap().to_string()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn a_killed_sweep_resumed_gives_the_bytes_of_an_uninterrupted_one() {
    let dir = scratch("kill");
    let file = sweep_file(&dir);
    let whole = dir.join("whole");
    ok(&["--threads", "2", "sweep", &file, "--out", s(&whole)]);
    let expected = std::fs::read(whole.join("runs.csv")).unwrap();

    let killed = dir.join("killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_shepherd"))
        .args(["--threads", "2", "sweep", &file, "--out", s(&killed)])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let log = killed.join("shard-1-of-1.csv");
    let start = Instant::now();
    // The first rows (beyond the two header lines) appear, then SIGKILL.
    while std::fs::read_to_string(&log).map_or(0, |t| t.lines().count()) < 5 {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no rows appeared"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let text = std::fs::read_to_string(&log).unwrap();
    assert!(
        !text.contains("# complete"),
        "the sweep ended before it was killed"
    );
    assert!(!killed.join("runs.csv").exists());
    // Also a torn last line, as a kill in the middle of a write leaves.
    let mut torn = text.clone();
    if torn.ends_with('\n') {
        torn.push_str("7,3,1234");
    }
    std::fs::write(&log, torn).unwrap();

    let refused = shepherd(&["sweep", &file, "--out", s(&killed)]);
    assert_eq!(refused.status.code(), Some(1));
    let out = ok(&[
        "--threads",
        "1",
        "sweep",
        &file,
        "--out",
        s(&killed),
        "--resume",
    ]);
    assert!(out.contains("already done"), "{out}");
    assert_eq!(std::fs::read(killed.join("runs.csv")).unwrap(), expected);
    assert!(killed.join("manifest.json").exists());
}

#[test]
fn shards_merged_give_the_bytes_of_one_process_and_merge_reports_missing_runs() {
    let dir = scratch("shards");
    let file = sweep_file(&dir);
    let whole = dir.join("whole");
    ok(&["--quiet", "sweep", &file, "--out", s(&whole)]);
    let sharded = dir.join("sharded");
    for i in 1..=3 {
        let shard = format!("{i}/3");
        let out = ok(&["sweep", &file, "--out", s(&sharded), "--shard", &shard]);
        assert!(out.contains("shepherd sweep merge"), "{out}");
        if i == 2 {
            let missing = shepherd(&["sweep", "merge", s(&sharded)]);
            assert_eq!(missing.status.code(), Some(1));
            let err = String::from_utf8_lossy(&missing.stderr);
            assert!(
                err.contains("16 of 48 runs have no row") && err.lines().count() == 1,
                "{err}"
            );
            ok(&["sweep", "merge", s(&sharded), "--partial"]);
            let partial = std::fs::read_to_string(sharded.join("runs.csv")).unwrap();
            assert!(partial.ends_with("# partial: 16 of 48 runs missing\n"));
        }
    }
    let merged = ok(&["sweep", "merge", s(&sharded)]);
    assert!(
        merged.contains("summaries of 4 cells and 2 comparisons"),
        "{merged}"
    );
    // runs.csv and every summary: the same bytes as one process's.
    for name in [
        "runs.csv",
        "summary.md",
        "summary.json",
        "summary.csv",
        "comparisons.csv",
        "chart-flock.n-steps.svg",
        "chart-flock.n-success.svg",
    ] {
        assert_eq!(
            std::fs::read(sharded.join(name)).unwrap(),
            std::fs::read(whole.join(name)).unwrap(),
            "{name}"
        );
    }
    // `sweep report` writes them again, byte for byte, and lists them in the manifest.
    let before = std::fs::read(whole.join("summary.json")).unwrap();
    std::fs::remove_file(whole.join("summary.md")).unwrap();
    let out = ok(&["sweep", "report", s(&whole)]);
    assert!(out.contains("summary.md, summary.json"), "{out}");
    assert_eq!(std::fs::read(whole.join("summary.json")).unwrap(), before);
    assert!(whole.join("summary.md").exists());
    let manifest = std::fs::read_to_string(whole.join("manifest.json")).unwrap();
    assert!(manifest.contains("comparisons.csv") && manifest.contains("shard-1-of-1.csv"));
    // A malformed runs.csv: one line naming the file, the line and the field; exit 1.
    let runs = std::fs::read_to_string(whole.join("runs.csv")).unwrap();
    let bad = dir.join("bad");
    std::fs::create_dir_all(&bad).unwrap();
    let mut lines: Vec<String> = runs.lines().map(String::from).collect();
    let mut fields: Vec<String> = lines[4].split(',').map(String::from).collect();
    fields[5] = "many".into();
    lines[4] = fields.join(",");
    std::fs::write(bad.join("runs.csv"), lines.join("\n") + "\n").unwrap();
    let failed = shepherd(&["sweep", "report", s(&bad)]);
    assert_eq!(failed.status.code(), Some(1));
    let err = String::from_utf8_lossy(&failed.stderr);
    assert!(
        err.contains("runs.csv:5: steps: `many` is not a whole number of steps")
            && err.lines().count() == 1,
        "{err}"
    );
    // A Slurm array task takes its shard from the environment (ids 1..=3 here).
    let slurm = dir.join("slurm");
    let out = Command::new(env!("CARGO_BIN_EXE_shepherd"))
        .args(["sweep", &file, "--out", s(&slurm)])
        .env("SLURM_ARRAY_TASK_ID", "3")
        .env("SLURM_ARRAY_TASK_COUNT", "3")
        .env("SLURM_ARRAY_TASK_MIN", "1")
        .output()
        .unwrap();
    assert!(out.status.success());
    // The same rows as `--shard 3/3` (a log is in completion order: compared sorted).
    let sorted = |p: PathBuf| {
        let mut lines: Vec<String> = std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .map(String::from)
            .collect();
        lines.sort();
        lines
    };
    assert_eq!(
        sorted(slurm.join("shard-3-of-3.csv")),
        sorted(sharded.join("shard-3-of-3.csv"))
    );
}

#[test]
fn slurm_prints_an_array_script_and_bad_files_fail_in_one_line() {
    let dir = scratch("slurm");
    let file = sweep_file(&dir);
    let script = ok(&[
        "sweep",
        &file,
        "--slurm",
        "--out",
        "/scratch/x",
        "--partition",
        "short",
        "--time",
        "00:30:00",
        "--mem",
        "1G",
        "--array-tasks",
        "4",
        "--cpus-per-task",
        "2",
    ]);
    for line in [
        "#!/bin/bash",
        "#SBATCH --array=0-3",
        "#SBATCH --cpus-per-task=2",
        "#SBATCH --partition=short",
        "#SBATCH --time=00:30:00",
        "#SBATCH --mem=1G",
        "#SBATCH --output=/scratch/x/slurm-%A_%a.out",
    ] {
        assert!(script.lines().any(|l| l == line), "{line}\n{script}");
    }
    assert!(script.contains("sweep merge '/scratch/x'"), "{script}");
    assert!(script.contains("--out '/scratch/x' --resume"), "{script}");
    assert!(!dir.join("out").exists());
    let bad = shepherd(&["sweep", &file, "--slurm", "--time", "1 h"]);
    assert_eq!(bad.status.code(), Some(1));

    let bad_file = dir.join("bad.toml");
    std::fs::write(
        &bad_file,
        "base = \"table1\"\n[axes]\n\"flock.n\" = [5, 0]\n",
    )
    .unwrap();
    let out = shepherd(&["sweep", s(&bad_file), "--out", s(&dir.join("o"))]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with(&format!(
            "error: {}:3: flock.n: cell 1 (flock.n = 0) is not a valid scenario: ",
            bad_file.display()
        )) && err
            .trim_end()
            .ends_with("flock.n: must be at least 1, got 0 (set n = 1 or more)"),
        "{err}"
    );
    assert!(
        !dir.join("o").exists(),
        "nothing is written before the sweep is checked"
    );
    let checked = ok(&["sweep", &file, "--check"]);
    assert!(
        checked.starts_with("ok: ") && checked.contains("4 cells × 12 runs = 48 runs"),
        "{checked}"
    );
}
