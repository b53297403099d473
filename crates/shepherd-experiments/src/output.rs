//! Writing results: every file is written atomically (a temporary file in the same directory,
//! then a rename), so an interrupted run never leaves a half-written table behind, and an
//! output directory is checked for writability before any work starts.
//!
//! A set of files is complete when its `manifest.json` exists: [`begin_set`] removes the old
//! manifest (and stale temporary files of this naming) before anything is written, and
//! [`write_manifest`] writes it last, with every file's size and SHA-256, the command, the
//! version, the seed and the timings (timings live only there, so two identical runs write
//! identical result files).

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// A file or directory could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {path} (choose a writable output directory, e.g. --out ./out)")]
pub struct OutputError {
    path: PathBuf,
    #[source]
    source: std::io::Error,
}

impl OutputError {
    fn new(path: &Path, source: std::io::Error) -> Self {
        Self {
            path: path.to_path_buf(),
            source,
        }
    }

    /// The path that could not be written.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// The name of a set's manifest.
pub const MANIFEST: &str = "manifest.json";

/// Prepares `dir` for a new set of files: `prepare_output_dir`, then removes its old
/// [`MANIFEST`] (the set is incomplete until [`write_manifest`] writes a new one) and the
/// temporary files `.NAME.PID.tmp` that [`write_atomic`] left behind in `dir` and its direct
/// sub-directories when a process was killed between writing and renaming (those of a process
/// still running are kept).
///
/// # Errors
/// The directory cannot be created or written, or the old manifest cannot be removed.
pub fn begin_set(dir: &Path) -> Result<(), OutputError> {
    prepare_output_dir(dir)?;
    match fs::remove_file(dir.join(MANIFEST)) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(OutputError::new(&dir.join(MANIFEST), e)),
    }
    remove_stale_temps(dir);
    if let Ok(entries) = fs::read_dir(dir) {
        for e in entries.flatten() {
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                remove_stale_temps(&e.path());
            }
        }
    }
    Ok(())
}

/// The PID in a temporary file name of [`write_atomic`]'s form `.NAME.PID.tmp`.
fn temp_pid(name: &str) -> Option<u32> {
    let rest = name.strip_prefix('.')?.strip_suffix(".tmp")?;
    let (_, pid) = rest.rsplit_once('.')?;
    pid.parse().ok()
}

fn remove_stale_temps(dir: &Path) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if let Some(pid) = temp_pid(&name) {
            let alive = pid == std::process::id() || Path::new(&format!("/proc/{pid}")).exists();
            if !alive {
                let _ = fs::remove_file(e.path());
            }
        }
    }
}

/// One file of a set, as the manifest lists it.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct ManifestFile {
    /// Its path relative to the set's directory.
    pub path: String,
    /// Its size in bytes.
    pub bytes: u64,
    /// Its SHA-256, lower-case hex.
    pub sha256: String,
}

/// Writes `dir/manifest.json` (atomically, last): `complete: true`, the command line, the
/// crate version, the seed (if one), the timings in seconds, and every file of `files`
/// (relative to `dir`) with its size and SHA-256, read back from disk.
///
/// # Errors
/// A listed file cannot be read, or the manifest cannot be written.
pub fn write_manifest(
    dir: &Path,
    command: &[String],
    seed: Option<u64>,
    timings: &[(&str, f64)],
    files: &[String],
) -> Result<Vec<ManifestFile>, OutputError> {
    use sha2::{Digest, Sha256};
    let mut listed = Vec::with_capacity(files.len());
    for f in files {
        let path = dir.join(f);
        // In 64 KiB pieces: a trajectory can be larger than the memory a run otherwise needs.
        let mut hasher = Sha256::new();
        let mut total = 0u64;
        let read = (|| {
            use std::io::Read as _;
            let mut file = fs::File::open(&path)?;
            let mut buf = vec![0u8; 1 << 16];
            loop {
                let n = file.read(&mut buf)?;
                if n == 0 {
                    return Ok::<(), std::io::Error>(());
                }
                hasher.update(&buf[..n]);
                total += n as u64;
            }
        })();
        read.map_err(|e| OutputError::new(&path, e))?;
        listed.push(ManifestFile {
            path: f.clone(),
            bytes: total,
            sha256: hasher
                .finalize()
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect(),
        });
    }
    let timings: serde_json::Map<String, serde_json::Value> = timings
        .iter()
        .map(|&(k, v)| (k.to_string(), serde_json::json!(v)))
        .collect();
    let manifest = serde_json::json!({
        "complete": true,
        "command": command,
        "version": env!("CARGO_PKG_VERSION"),
        "seed": seed,
        "timings_s": timings,
        "files": listed,
    });
    let text = serde_json::to_string_pretty(&manifest).unwrap_or_default() + "\n";
    write_atomic(&dir.join(MANIFEST), text.as_bytes())?;
    Ok(listed)
}

/// Creates `dir` (and its parents) and proves that files can be created in it.
pub(crate) fn prepare_output_dir(dir: &Path) -> Result<(), OutputError> {
    fs::create_dir_all(dir).map_err(|e| OutputError::new(dir, e))?;
    let probe = dir.join(format!(".shepherd-probe-{}", std::process::id()));
    fs::write(&probe, b"").map_err(|e| OutputError::new(dir, e))?;
    fs::remove_file(&probe).map_err(|e| OutputError::new(dir, e))
}

/// A file written in pieces (e.g. a trajectory streamed as a run goes) and made visible whole:
/// the pieces go to `.NAME.PID.tmp` beside `path`, [`commit`](Self::commit) syncs and renames
/// it; dropped without a commit, the temporary is removed.
#[derive(Debug)]
pub struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    file: Option<std::io::BufWriter<fs::File>>,
}

impl AtomicFile {
    /// Starts writing `path`.
    ///
    /// # Errors
    /// The temporary cannot be created.
    pub fn create(path: &Path) -> Result<Self, OutputError> {
        let tmp = temp_path(path);
        let file = fs::File::create(&tmp).map_err(|e| OutputError::new(path, e))?;
        Ok(Self {
            path: path.to_path_buf(),
            tmp,
            file: Some(std::io::BufWriter::new(file)),
        })
    }

    /// The writer of the pieces.
    pub fn writer(&mut self) -> &mut std::io::BufWriter<fs::File> {
        self.file
            .as_mut()
            .unwrap_or_else(|| unreachable!("only commit takes the file"))
    }

    /// Flushes, syncs and renames the temporary to the path.
    ///
    /// # Errors
    /// Any of those fails (the temporary is then removed).
    pub fn commit(mut self) -> Result<(), OutputError> {
        let result = (|| {
            let file = self
                .file
                .take()
                .ok_or_else(|| std::io::Error::other("committed twice"))?;
            let file = file.into_inner().map_err(|e| e.into_error())?;
            file.sync_all()?;
            fs::rename(&self.tmp, &self.path)
        })();
        result.map_err(|e| OutputError::new(&self.path, e))
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.tmp.exists() {
            let _ = fs::remove_file(&self.tmp);
        }
    }
}

/// `.NAME.PID.tmp` in `path`'s directory.
fn temp_path(path: &Path) -> PathBuf {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".into());
    dir.join(format!(".{name}.{}.tmp", std::process::id()))
}

/// Writes `contents` to `path` atomically: readers see the old file or the whole new one.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), OutputError> {
    let tmp = temp_path(path);
    let result = (|| {
        let mut file = fs::File::create(&tmp)?;
        file.write_all(contents)?;
        file.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        return Err(OutputError::new(path, e));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!(
            "shepherd-output-test-{name}-{}",
            std::process::id()
        ));
        let _ = fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn writes_whole_file_and_leaves_no_temporary() {
        let dir = scratch("atomic");
        prepare_output_dir(&dir).unwrap();
        let path = dir.join("table.md");
        write_atomic(&path, b"old").unwrap();
        write_atomic(&path, b"new contents").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"new contents");
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_set_is_complete_when_its_manifest_lists_every_file() {
        let dir = scratch("manifest");
        begin_set(&dir).unwrap();
        write_atomic(&dir.join("a.txt"), b"abc").unwrap();
        // A temporary left by a dead process (PID 0 is never a user process) and a manifest of
        // an earlier set.
        fs::write(dir.join(".b.txt.0.tmp"), b"half").unwrap();
        fs::write(dir.join(".keep.txt"), b"not ours").unwrap();
        let listed = write_manifest(
            &dir,
            &["shepherd".into(), "run".into()],
            Some(7),
            &[("runs", 1.5)],
            &["a.txt".into()],
        )
        .unwrap();
        // SHA-256("abc"), FIPS 180-2 appendix B.1.
        assert_eq!(
            listed[0].sha256,
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert_eq!(listed[0].bytes, 3);
        let m: serde_json::Value =
            serde_json::from_slice(&fs::read(dir.join(MANIFEST)).unwrap()).unwrap();
        assert_eq!(m["complete"], true);
        assert_eq!(m["seed"], 7);
        assert_eq!(m["files"][0]["path"], "a.txt");
        assert_eq!(m["timings_s"]["runs"], 1.5);
        // The next set starts incomplete and without the stale temporary.
        begin_set(&dir).unwrap();
        assert!(!dir.join(MANIFEST).exists());
        assert!(!dir.join(".b.txt.0.tmp").exists());
        assert!(dir.join(".keep.txt").exists());
        assert!(dir.join("a.txt").exists());
        assert_eq!(temp_pid(".table1.md.123.tmp"), Some(123));
        assert_eq!(temp_pid(".keep.txt"), None);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn an_atomic_file_appears_whole_at_commit_and_not_at_all_when_dropped() {
        use std::io::Write as _;
        let dir = scratch("piecewise");
        prepare_output_dir(&dir).unwrap();
        let path = dir.join("t.csv");
        let mut f = AtomicFile::create(&path).unwrap();
        f.writer().write_all(b"a,b\n").unwrap();
        assert!(!path.exists(), "invisible until committed");
        f.writer().write_all(b"1,2\n").unwrap();
        f.commit().unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"a,b\n1,2\n");
        let mut g = AtomicFile::create(&dir.join("u.csv")).unwrap();
        g.writer().write_all(b"x").unwrap();
        drop(g);
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn unwritable_directory_is_an_error_naming_the_path() {
        let dir = scratch("blocked");
        fs::create_dir_all(dir.parent().unwrap()).unwrap();
        // A regular file where a directory is expected cannot be created into, even by root.
        fs::write(&dir, b"not a directory").unwrap();
        let err = prepare_output_dir(&dir.join("sub")).unwrap_err();
        assert!(err.to_string().contains(&*dir.to_string_lossy()), "{err}");
        let err = write_atomic(&dir.join("x.md"), b"data").unwrap_err();
        assert!(err.path().ends_with("x.md"));
        fs::remove_file(&dir).unwrap();
    }
}
