//! [`ScenarioError`]: why a scenario could not be loaded.

use std::fmt;
use std::sync::Arc;

/// Why a scenario could not be loaded: the file, the line, the field, what is wrong and how to
/// fix it, displayed as one line (`configs/x.toml:12: flock.n: must be at least 1 (set n = 1 or
/// more)`).
///
/// Opaque: read it with the accessors. [`Display`](fmt::Display) describes this layer only;
/// when the file could not be read, [`source`](std::error::Error::source) is the
/// [`std::io::Error`].
#[derive(Debug, Clone)]
pub struct ScenarioError(Box<Inner>);

/// Boxed: a `Result<_, ScenarioError>` stays one pointer wide on the error side.
#[derive(Debug, Clone)]
struct Inner {
    origin: String,
    line: Option<usize>,
    field: String,
    message: String,
    hint: String,
    kind: ErrorKind,
}

#[derive(Debug, Clone)]
enum ErrorKind {
    /// The file could not be read (the cause, if the OS gave one).
    Io(Option<Arc<std::io::Error>>),
    /// Not UTF-8, not TOML, or not the format (unknown key, wrong type, missing key).
    Syntax,
    /// A value failed [`Scenario::validate`](crate::Scenario::validate) or a range check.
    Invalid,
}

impl ScenarioError {
    /// A file that could not be read; `source` is the OS's error, if any.
    pub(crate) fn io(
        origin: &str,
        message: impl Into<String>,
        hint: impl Into<String>,
        source: Option<std::io::Error>,
    ) -> Self {
        Self(Box::new(Inner {
            origin: origin.into(),
            line: None,
            field: String::new(),
            message: message.into(),
            hint: hint.into(),
            kind: ErrorKind::Io(source.map(Arc::new)),
        }))
    }

    /// Text that is not TOML or not the format.
    pub(crate) fn syntax(
        origin: &str,
        line: Option<usize>,
        field: impl Into<String>,
        message: impl Into<String>,
        hint: impl Into<String>,
    ) -> Self {
        Self(Box::new(Inner {
            origin: origin.into(),
            line,
            field: field.into(),
            message: message.into(),
            hint: hint.into(),
            kind: ErrorKind::Syntax,
        }))
    }

    /// A value that is out of range or contradicts another.
    pub(crate) fn invalid(
        origin: &str,
        line: Option<usize>,
        field: impl Into<String>,
        message: impl Into<String>,
        hint: impl Into<String>,
    ) -> Self {
        let mut e = Self::syntax(origin, line, field, message, hint);
        e.0.kind = ErrorKind::Invalid;
        e
    }

    /// The same error with the echoed text cut to a readable, one-line length.
    pub(crate) fn clipped(mut self) -> Self {
        use crate::diagnostics::clip;
        let e = &mut self.0;
        e.message = clip(&e.message);
        e.hint = clip(&e.hint);
        e.field = clip(&e.field);
        self
    }

    /// The same error without its line (it was the line of a text the user never saw).
    pub(crate) fn without_line(mut self) -> Self {
        self.0.line = None;
        self
    }

    /// The file (or origin name) the scenario came from.
    pub fn origin(&self) -> &str {
        &self.0.origin
    }
    /// The 1-based line the problem is on, when known.
    pub fn line(&self) -> Option<usize> {
        self.0.line
    }
    /// The dotted field path (`flock.n`, `obstacles[2].radius`), empty for a file-level error.
    pub fn field(&self) -> &str {
        &self.0.field
    }
    /// What is wrong.
    pub fn message(&self) -> &str {
        &self.0.message
    }
    /// How to fix it.
    pub fn hint(&self) -> &str {
        &self.0.hint
    }
    /// Whether the file could not be read at all (as opposed to read but rejected).
    pub fn is_io(&self) -> bool {
        matches!(self.0.kind, ErrorKind::Io(_))
    }
    /// Whether the file is not valid TOML or does not match the format (unknown key, wrong
    /// type, missing key), as opposed to a value that failed validation.
    pub fn is_syntax(&self) -> bool {
        matches!(self.0.kind, ErrorKind::Syntax)
    }
    /// Whether the file matched the format but a value failed validation.
    pub fn is_invalid(&self) -> bool {
        matches!(self.0.kind, ErrorKind::Invalid)
    }
}

impl fmt::Display for ScenarioError {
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

impl std::error::Error for ScenarioError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.0.kind {
            ErrorKind::Io(Some(e)) => Some(e.as_ref()),
            _ => None,
        }
    }
}
