//! Every scenario file in `configs/` loads and validates, and the copies embedded in the
//! library (used by `shepherd reproduce`) are the committed files, byte for byte.

use shepherd::scenario::builtin::{builtin, BUILTIN_CONFIGS};
use shepherd::scenario::Scenario;
use std::path::Path;

/// Every `.toml` under `configs/` (one level of sub-folders, e.g. `configs/authors/`), except
/// the sweep files of `configs/sweeps/` and `configs/studies/` (not scenarios: the
/// shepherd-sweep crate's tests, `.ci/slurm.sh` and `shepherd sweep --check` load them).
fn config_files() -> Vec<std::path::PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    let mut files = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let p = entry.unwrap().path();
        if p.ends_with("sweeps") || p.ends_with("studies") {
            continue;
        }
        if p.is_dir() {
            for sub in std::fs::read_dir(&p).unwrap() {
                files.push(sub.unwrap().path());
            }
        } else {
            files.push(p);
        }
    }
    files.retain(|p| p.extension().is_some_and(|e| e == "toml"));
    files.sort();
    files
}

/// The file's name relative to `configs/` (`table1.toml`, `authors/table1.toml`).
fn config_name(path: &Path) -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    path.strip_prefix(&dir)
        .unwrap()
        .to_str()
        .unwrap()
        .replace('\\', "/")
}

#[test]
fn every_config_loads_and_validates() {
    let files = config_files();
    assert!(!files.is_empty());
    for path in &files {
        let s = Scenario::load(path).unwrap_or_else(|e| panic!("{e}"));
        s.validate()
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(s.runs >= 1 && s.flock.n >= 1, "{}", path.display());
        // A file documents its choices.
        let text = std::fs::read_to_string(path).unwrap();
        assert!(
            text.trim_start().starts_with('#'),
            "{}: no header comment",
            path.display()
        );
    }
}

#[test]
fn embedded_configs_are_the_committed_files() {
    let files = config_files();
    for path in &files {
        let name = config_name(path);
        let name = name.as_str();
        let text = std::fs::read_to_string(path).unwrap();
        let embedded = BUILTIN_CONFIGS
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("{name} is not embedded in the library"));
        assert_eq!(embedded.1, text, "{name}: embedded copy differs");
        assert_eq!(builtin(name).unwrap(), Scenario::load(path).unwrap());
    }
    assert_eq!(BUILTIN_CONFIGS.len(), files.len());
    assert!(files
        .iter()
        .any(|p| config_name(p) == "authors/table1.toml"));
}
