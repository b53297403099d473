//! The repository's docs stand alone: no `.rs` or `.md` file cites notes that live outside the
//! repository. The model and the paper's gaps are documented in `docs/model.md`; cite its
//! sections instead (e.g. "see `docs/model.md`, section *UNSWDST*").

use std::fs;
use std::path::{Path, PathBuf};

/// Strings that name files outside the repository (split so that this file does not match).
const FORBIDDEN: [&str; 3] = [
    concat!("paper", "-notes"),
    concat!("shared", "/spec"),
    concat!("shared", "/paper"),
];

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if path.is_dir() {
            // Build output, VCS data and generated results are not the repository's docs.
            if !(name.starts_with('.') || name == "target" || name == "out") {
                collect(&path, out);
            }
        } else if name.ends_with(".rs") || name.ends_with(".md") {
            out.push(path);
        }
    }
}

#[test]
fn no_citation_of_files_outside_the_repository() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    collect(root, &mut files);
    assert!(
        files.iter().any(|f| f.ends_with("docs/model.md")),
        "docs/model.md is missing"
    );
    let mut hits = Vec::new();
    for file in &files {
        let Ok(text) = fs::read_to_string(file) else {
            continue;
        };
        for (n, line) in text.lines().enumerate() {
            if FORBIDDEN.iter().any(|s| line.contains(s)) {
                let rel = file.strip_prefix(root).unwrap_or(file);
                hits.push(format!("{}:{}: {}", rel.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "cite docs/model.md instead of notes outside the repository:\n{}",
        hits.join("\n")
    );
}
