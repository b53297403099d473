//! [`SweepError`]: why a sweep could not be read, run or merged.

use std::fmt;

/// Why a sweep could not be read, run or merged, displayed as one line: the file, the line,
/// the field, what is wrong and how to fix it (`sweep.toml:7: axes.flock.n: ... (fix)`).
///
/// Opaque: read it with the accessors. [`Display`](fmt::Display) describes this layer only;
/// [`source`](std::error::Error::source) is the lower layer's error, typed: the
/// [`shepherd_scenario::ScenarioError`] of a base or cell scenario that was rejected, the
/// [`shepherd_experiments::RunError`] of a run that could not be run, or the
/// [`std::io::Error`] of a file that could not be read or written.
#[derive(Debug)]
pub struct SweepError(Box<Inner>);

#[derive(Debug)]
struct Inner {
    origin: String,
    line: Option<usize>,
    field: String,
    message: String,
    hint: String,
    kind: ErrorKind,
}

#[derive(Debug)]
enum ErrorKind {
    /// A file could not be read or written.
    Io(std::io::Error),
    /// The sweep file is not TOML, not the format, or a value in it is invalid.
    Invalid,
    /// The base scenario, or the scenario of a cell, was rejected.
    Scenario(shepherd_scenario::ScenarioError),
    /// An output file is not what this sweep writes (another sweep's, a malformed row).
    Output,
    /// An output file was written by a different sweep (its hash differs).
    Mismatch,
    /// `merge` found runs missing.
    Missing(usize),
    /// A run could not be run.
    Run(Box<shepherd_experiments::RunError>),
}

impl SweepError {
    fn new(origin: &str, line: Option<usize>, field: &str, kind: ErrorKind) -> Self {
        Self(Box::new(Inner {
            origin: origin.into(),
            line,
            field: field.into(),
            message: String::new(),
            hint: String::new(),
            kind,
        }))
    }

    fn said(mut self, message: impl Into<String>, hint: impl Into<String>) -> Self {
        self.0.message = message.into();
        self.0.hint = hint.into();
        self
    }

    pub(crate) fn io(path: &std::path::Path, message: &str, source: std::io::Error) -> Self {
        Self::new(&path.display().to_string(), None, "", ErrorKind::Io(source)).said(
            message,
            "check the path and its permissions (choose a writable --out directory)",
        )
    }

    pub(crate) fn invalid(
        origin: &str,
        line: Option<usize>,
        field: &str,
        message: impl Into<String>,
        hint: impl Into<String>,
    ) -> Self {
        Self::new(origin, line, field, ErrorKind::Invalid).said(message, hint)
    }

    pub(crate) fn scenario(
        origin: &str,
        line: Option<usize>,
        field: &str,
        message: impl Into<String>,
        source: shepherd_scenario::ScenarioError,
    ) -> Self {
        Self::new(origin, line, field, ErrorKind::Scenario(source)).said(message, "")
    }

    pub(crate) fn output(
        path: &std::path::Path,
        line: Option<usize>,
        message: impl Into<String>,
        hint: impl Into<String>,
    ) -> Self {
        let origin = path.display().to_string();
        Self::new(&origin, line, "", ErrorKind::Output).said(message, hint)
    }

    /// A field of an output file's row (or header) that is not what this crate writes.
    pub(crate) fn row_field(
        path: &std::path::Path,
        line: usize,
        field: &str,
        message: impl Into<String>,
        hint: impl Into<String>,
    ) -> Self {
        let origin = path.display().to_string();
        Self::new(&origin, Some(line), field, ErrorKind::Output).said(message, hint)
    }

    pub(crate) fn mismatch(path: &std::path::Path, message: impl Into<String>) -> Self {
        let origin = path.display().to_string();
        Self::new(&origin, Some(1), "", ErrorKind::Mismatch).said(
            message,
            "use another --out directory, or remove the file to start again",
        )
    }

    pub(crate) fn missing(path: &std::path::Path, count: usize, message: String) -> Self {
        let origin = path.display().to_string();
        Self::new(&origin, None, "", ErrorKind::Missing(count)).said(
            message,
            "run the missing shards (with --resume), or pass --partial to merge what is there",
        )
    }

    pub(crate) fn run(
        origin: &str,
        message: impl Into<String>,
        source: shepherd_experiments::RunError,
    ) -> Self {
        Self::new(origin, None, "", ErrorKind::Run(Box::new(source))).said(message, "")
    }

    /// The file (sweep file, base scenario or output file) the problem is in.
    pub fn origin(&self) -> &str {
        &self.0.origin
    }
    /// The 1-based line the problem is on, when known.
    pub fn line(&self) -> Option<usize> {
        self.0.line
    }
    /// The dotted field of the sweep file (`axes.flock.n`, `zip[1]`), empty when none.
    pub fn field(&self) -> &str {
        &self.0.field
    }
    /// What is wrong.
    pub fn message(&self) -> &str {
        &self.0.message
    }
    /// How to fix it (empty when the source says).
    pub fn hint(&self) -> &str {
        &self.0.hint
    }
    /// Whether a file could not be read or written.
    pub fn is_io(&self) -> bool {
        matches!(self.0.kind, ErrorKind::Io(_))
    }
    /// Whether the sweep file, its base scenario or a cell's scenario was rejected.
    pub fn is_invalid(&self) -> bool {
        matches!(self.0.kind, ErrorKind::Invalid | ErrorKind::Scenario(_))
    }
    /// Whether an output file belongs to a different sweep (its hash differs).
    pub fn is_mismatch(&self) -> bool {
        matches!(self.0.kind, ErrorKind::Mismatch)
    }
    /// How many runs `merge` found missing, if that is the problem.
    pub fn missing_runs(&self) -> Option<usize> {
        match self.0.kind {
            ErrorKind::Missing(n) => Some(n),
            _ => None,
        }
    }
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let e = &self.0;
        write!(f, "{}", e.origin)?;
        if let Some(line) = e.line {
            write!(f, ":{line}")?;
        }
        write!(f, ": ")?;
        if !e.field.is_empty() {
            write!(f, "{}: ", e.field)?;
        }
        write!(f, "{}", e.message)?;
        if !e.hint.is_empty() {
            write!(f, " ({})", e.hint)?;
        }
        Ok(())
    }
}

impl std::error::Error for SweepError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.0.kind {
            ErrorKind::Io(e) => Some(e),
            ErrorKind::Scenario(e) => Some(e),
            ErrorKind::Run(e) => Some(e.as_ref()),
            _ => None,
        }
    }
}
