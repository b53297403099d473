//! Reading a sweep file: the serde mirror of the format (every key checked, spans kept), the
//! base scenario, and the axes as dimensions of values.

use crate::expand::Dimension;
use crate::SweepError;
use serde::Deserialize;
use shepherd_scenario::builtin::BUILTIN_CONFIGS;
use shepherd_scenario::{dotted, line_of, Scenario, MAX_RUNS, MAX_SEED};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// The largest sweep file read (bytes).
pub const MAX_SWEEP_FILE_BYTES: u64 = 1 << 20;
/// The most values one axis may have.
pub const MAX_AXIS_VALUES: usize = 10_000;

type SpannedTable = BTreeMap<Spanned<String>, Spanned<toml::Value>>;

/// The file as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FileSweep {
    pub(crate) base: Option<Spanned<String>>,
    pub(crate) runs: Option<Spanned<i64>>,
    pub(crate) seed: Option<Spanned<i64>>,
    pub(crate) comparison: Option<Spanned<String>>,
    #[serde(default)]
    pub(crate) axes: Option<Spanned<SpannedTable>>,
    #[serde(default)]
    pub(crate) zip: Vec<Spanned<SpannedTable>>,
}

/// `{ from = 1, to = 8, step = 1 }`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct IntRange {
    from: i64,
    to: i64,
    step: Option<i64>,
}

/// Reads a text file of at most [`MAX_SWEEP_FILE_BYTES`] (a sweep or a base scenario).
pub(crate) fn read_text(path: &Path) -> Result<String, SweepError> {
    use std::io::Read as _;
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_SWEEP_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| SweepError::io(path, "cannot read the file", e))?;
    let origin = path.display().to_string();
    if bytes.len() as u64 > MAX_SWEEP_FILE_BYTES {
        return Err(SweepError::invalid(
            &origin,
            None,
            "",
            format!("is more than the {MAX_SWEEP_FILE_BYTES} bytes a sweep file may have"),
            "give the path of a .toml sweep file",
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = 1 + e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count();
        SweepError::invalid(
            &origin,
            Some(line),
            "",
            format!("invalid UTF-8 at byte {at}"),
            "save the file as UTF-8 text",
        )
    })
}

/// Parses the text of a sweep file into its mirror.
pub(crate) fn parse_file(text: &str, origin: &str) -> Result<FileSweep, SweepError> {
    // toml 1 parses the document first (a grammar error has no path), then deserialises.
    let de = toml::Deserializer::parse(text).map_err(|e| located(text, origin, "", &e))?;
    serde_path_to_error::deserialize(de)
        .map_err(|e| located(text, origin, &dotted(e.path()), e.inner()))
}

/// A parse or deserialisation error of the sweep file at `field`, as a one-line error.
fn located(text: &str, origin: &str, field: &str, inner: &toml::de::Error) -> SweepError {
    let line = inner.span().map(|s| line_of(text, s.start));
    let message = inner.message().trim();
    let message = message.lines().next().unwrap_or(message);
    let (message, hint) = if let Some(rest) = message.strip_prefix("unknown field ") {
        let name = rest.split(',').next().unwrap_or(rest);
        (
            format!("unknown key {name}"),
            "remove it, or use one of: base, runs, seed, comparison, [axes], [[zip]]",
        )
    } else if message.starts_with("missing field") {
        (
            message.replace("missing field", "missing key"),
            "add base = \"table1\" (a built-in) or base = \"scenario.toml\"",
        )
    } else {
        (
            message.to_string(),
            "fix the TOML (the shepherd-sweep README has the format)",
        )
    };
    SweepError::invalid(origin, line, field, message, hint)
}

/// Where the base scenario comes from: `base = "x.toml"` (relative to the sweep file) or a
/// built-in name (`table1`, `authors/table2-13-large`, ...).
pub(crate) fn base_text(base: &str, sweep_path: &Path) -> Option<(String, PathBuf)> {
    if base.ends_with(".toml") {
        let dir = sweep_path.parent().unwrap_or(Path::new(""));
        return Some((String::new(), dir.join(base)));
    }
    BUILTIN_CONFIGS
        .iter()
        .find(|(name, _)| name.strip_suffix(".toml") == Some(base))
        .map(|(name, text)| (text.to_string(), PathBuf::from(format!("configs/{name}"))))
}

/// The names `base` accepts for the built-in scenarios.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN_CONFIGS
        .iter()
        .filter_map(|(n, _)| n.strip_suffix(".toml"))
        .collect()
}

/// `runs` and `seed`: the sweep's, or else the base scenario's.
pub(crate) fn runs_and_seed(
    file: &FileSweep,
    base: &Scenario,
    text: &str,
    origin: &str,
) -> Result<(usize, u64), SweepError> {
    let runs = match &file.runs {
        None => base.runs,
        Some(r) => {
            let v = *r.get_ref();
            if !(1..=MAX_RUNS as i64).contains(&v) {
                return Err(SweepError::invalid(
                    origin,
                    Some(line_of(text, r.span().start)),
                    "runs",
                    format!("must be in 1..={MAX_RUNS}, got {v}"),
                    "set runs = 1 or more (runs per cell)",
                ));
            }
            v as usize
        }
    };
    let seed = match &file.seed {
        None => base.seed,
        Some(s) => {
            let v = *s.get_ref();
            if !(0..=MAX_SEED as i64).contains(&v) {
                return Err(SweepError::invalid(
                    origin,
                    Some(line_of(text, s.span().start)),
                    "seed",
                    format!("must be in 0..={MAX_SEED}, got {v}"),
                    "use a seed of 0 or more",
                ));
            }
            v as u64
        }
    };
    Ok((runs, seed))
}

/// Whether `key` is a dotted path of bare TOML keys (`model.sheep_dog_range`).
fn is_dotted_key(key: &str) -> bool {
    !key.is_empty()
        && key.split('.').all(|part| {
            !part.is_empty()
                && part
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        })
}

/// The values of one axis: a non-empty list, or an integer range `{ from, to, step }`.
fn axis_values(
    value: &Spanned<toml::Value>,
    field: &str,
    line: usize,
    origin: &str,
) -> Result<Vec<toml::Value>, SweepError> {
    let bad = |message: String, hint: &str| {
        Err(SweepError::invalid(
            origin,
            Some(line),
            field,
            message,
            hint,
        ))
    };
    let values = match value.get_ref() {
        toml::Value::Array(list) => list.clone(),
        toml::Value::Table(t) => {
            let range: IntRange = match toml::Value::Table(t.clone()).try_into() {
                Ok(r) => r,
                Err(e) => {
                    let m = e.message().trim().lines().next().unwrap_or("").to_string();
                    return bad(
                        format!("not a range: {m}"),
                        "write { from = 1, to = 8 } (optional step), or a dotted key in quotes: \"model.x\" = [..]",
                    );
                }
            };
            let step = range.step.unwrap_or(1);
            if step < 1 || range.from > range.to {
                return bad(
                    format!(
                        "the range {}..={} step {step} is empty or goes backwards",
                        range.from, range.to
                    ),
                    "use from <= to and step >= 1",
                );
            }
            let count = ((range.to as i128 - range.from as i128) / step as i128) + 1;
            if count > MAX_AXIS_VALUES as i128 {
                return bad(
                    format!("the range has {count} values, more than {MAX_AXIS_VALUES}"),
                    "use a larger step or a shorter range",
                );
            }
            (0..count as i64)
                .map(|i| toml::Value::Integer(range.from + i * step))
                .collect()
        }
        other => {
            return bad(
                format!(
                    "must be a list of values or a range, got {}",
                    other.type_str()
                ),
                "write [a, b, c] or { from = 1, to = 8 } (a single value: [a])",
            )
        }
    };
    if values.is_empty() {
        return bad("has no values".into(), "give at least one value");
    }
    if values.len() > MAX_AXIS_VALUES {
        return bad(
            format!("has {} values, more than {MAX_AXIS_VALUES}", values.len()),
            "split the sweep",
        );
    }
    Ok(values)
}

/// Keys the sweep sets itself, or that would clash with a row's own columns.
const RESERVED: &[&str] = &["runs", "seed", "cell", "run"];

/// One axis key, checked.
fn axis_key(
    key: &Spanned<String>,
    field: &str,
    text: &str,
    origin: &str,
) -> Result<String, SweepError> {
    let k = key.get_ref();
    let line = Some(line_of(text, key.span().start));
    if !is_dotted_key(k) {
        return Err(SweepError::invalid(
            origin,
            line,
            field,
            format!("`{k}` is not a dotted scenario key"),
            "name a key of the scenario format by its dotted path, e.g. \"flock.n\"",
        ));
    }
    if RESERVED.contains(&k.as_str()) {
        return Err(SweepError::invalid(
            origin,
            line,
            field,
            format!("`{k}` cannot be an axis"),
            "set runs and seed at the top of the sweep file",
        ));
    }
    Ok(k.clone())
}

/// The dimensions of the sweep: each `[axes]` entry, then each `[[zip]]` group, in file order.
pub(crate) fn dimensions(
    file: &FileSweep,
    text: &str,
    origin: &str,
) -> Result<Vec<Dimension>, SweepError> {
    let mut dims = Vec::new();
    if let Some(axes) = &file.axes {
        let mut entries: Vec<_> = axes.get_ref().iter().collect();
        entries.sort_by_key(|(k, _)| k.span().start);
        for (k, v) in entries {
            let field = format!("axes.{}", k.get_ref());
            let key = axis_key(k, &field, text, origin)?;
            let line = line_of(text, k.span().start);
            let values = axis_values(v, &field, line, origin)?;
            dims.push(Dimension::single(key, line, values));
        }
    }
    for (g, group) in file.zip.iter().enumerate() {
        let mut entries: Vec<_> = group.get_ref().iter().collect();
        entries.sort_by_key(|(k, _)| k.span().start);
        if entries.is_empty() {
            return Err(SweepError::invalid(
                origin,
                Some(line_of(text, group.span().start)),
                &format!("zip[{g}]"),
                "is empty",
                "give two or more keys whose lists have the same length, or remove it",
            ));
        }
        let mut keys = Vec::new();
        for (k, v) in entries {
            let field = format!("zip[{g}].{}", k.get_ref());
            let key = axis_key(k, &field, text, origin)?;
            let line = line_of(text, k.span().start);
            let values = axis_values(v, &field, line, origin)?;
            if let Some((first, _, first_values)) = keys.first() {
                let first_values: &Vec<toml::Value> = first_values;
                if first_values.len() != values.len() {
                    return Err(SweepError::invalid(
                        origin,
                        Some(line),
                        &field,
                        format!(
                            "has {} values, but `{first}` in the same [[zip]] has {}",
                            values.len(),
                            first_values.len()
                        ),
                        "give every list of a [[zip]] group the same length",
                    ));
                }
            }
            keys.push((key, line, values));
        }
        dims.push(Dimension::zipped(keys));
    }
    let mut seen: BTreeMap<&str, usize> = BTreeMap::new();
    for d in &dims {
        for (key, line) in d.keys() {
            if let Some(first) = seen.insert(key, line) {
                return Err(SweepError::invalid(
                    origin,
                    Some(line),
                    key,
                    format!("is an axis twice (first on line {first})"),
                    "give each key one axis, or zip them",
                ));
            }
        }
    }
    if let Some(c) = &file.comparison {
        if !seen.contains_key(c.get_ref().as_str()) {
            let names: Vec<&str> = seen.keys().copied().collect();
            return Err(SweepError::invalid(
                origin,
                Some(line_of(text, c.span().start)),
                "comparison",
                format!("`{}` is not an axis", c.get_ref()),
                if names.is_empty() {
                    "add the axis, or remove comparison".to_string()
                } else {
                    format!("use one of: {}", names.join(", "))
                },
            ));
        }
    }
    Ok(dims)
}
