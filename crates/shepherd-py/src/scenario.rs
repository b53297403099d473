//! Scenarios: a TOML file, a TOML string or a built-in, with dotted-path overrides; the
//! scenario crate's one-line errors as `shepherd.ScenarioError` (attributes `file`, `line`,
//! `field`, `message`, `hint`).

use crate::convert::array2;
use numpy::PyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use shepherd_scenario::builtin::BUILTIN_CONFIGS;
use shepherd_scenario::set_dotted;
use std::path::Path;

pyo3::create_exception!(
    _shepherd,
    ScenarioError,
    PyValueError,
    "A scenario could not be loaded: `str(e)` is the one-line message \
     (`file:line: field: message (hint)`); `e.file`, `e.line` (int or None), `e.field` \
     (dotted path, '' for a file-level error), `e.message` and `e.hint` are its parts."
);

/// The Python exception of a scenario error, with its parts as attributes.
pub(crate) fn scenario_err(py: Python<'_>, e: &shepherd_scenario::ScenarioError) -> PyErr {
    exception(
        py,
        e.to_string(),
        [e.origin(), e.field(), e.message(), e.hint()],
        e.line(),
    )
}

/// `ScenarioError(text)` with `file`, `field`, `message`, `hint` (`parts`) and `line`.
fn exception(py: Python<'_>, text: String, parts: [&str; 4], line: Option<usize>) -> PyErr {
    let err = ScenarioError::new_err(text);
    let value = err.value(py);
    let set = || -> PyResult<()> {
        for (name, v) in ["file", "field", "message", "hint"].into_iter().zip(parts) {
            value.setattr(name, v)?;
        }
        value.setattr("line", line)?;
        Ok(())
    };
    match set() {
        Ok(()) => err,
        Err(other) => other,
    }
}

/// An override the scenario crate never saw (a key under a value, a value with no TOML
/// form): the same exception, in the scenario crate's one-line form.
fn override_err(py: Python<'_>, origin: &str, field: &str, message: String) -> PyErr {
    let hint = "override a key of the scenario format with a bool, int, float, str, list or dict";
    let text = if field.is_empty() {
        format!("{origin}: {message} ({hint})")
    } else {
        format!("{origin}: {field}: {message} ({hint})")
    };
    exception(py, text, [origin, field, &message, hint], None)
}

/// A scenario (`shepherd.Scenario`): build with `Scenario.from_file`, `Scenario.from_string`
/// or `Scenario.builtin`; every constructor takes `overrides`, a dict of dotted keys
/// (`{"flock.n": 20, "model.sheep_dog_range": 30.0}`) applied before validation.
#[pyclass(module = "shepherd._shepherd", frozen, from_py_object)]
#[derive(Clone)]
pub(crate) struct Scenario {
    pub(crate) inner: shepherd_scenario::Scenario,
    /// The TOML text it was read from (overrides apply to its table).
    text: String,
    origin: String,
}

impl Scenario {
    fn build(
        py: Python<'_>,
        text: String,
        origin: String,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let overrides = match overrides {
            Some(d) if !d.is_empty() => d,
            _ => {
                let inner = shepherd_scenario::Scenario::from_toml_str(&text, &origin)
                    .map_err(|e| scenario_err(py, &e))?;
                return Ok(Self {
                    inner,
                    text,
                    origin,
                });
            }
        };
        // Parse first (a syntax error keeps its line), then change the table.
        shepherd_scenario::Scenario::from_toml_str(&text, &origin)
            .map_err(|e| scenario_err(py, &e))?;
        let mut table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            override_err(py, &origin, "", format!("not TOML: {}", e.message()))
        })?;
        for (k, v) in overrides.iter() {
            let key: String = k
                .extract()
                .map_err(|_| PyValueError::new_err("overrides: every key must be a str"))?;
            if key.is_empty() || key.split('.').any(str::is_empty) {
                return Err(override_err(
                    py,
                    &origin,
                    &key,
                    "empty key or key part".into(),
                ));
            }
            let value = to_toml(&v).map_err(|m| override_err(py, &origin, &key, m))?;
            set_dotted(&mut table, &key, value).map_err(|prefix| {
                override_err(
                    py,
                    &origin,
                    &key,
                    format!("`{prefix}` is a value, not a table"),
                )
            })?;
        }
        let inner = shepherd_scenario::Scenario::from_toml_table(&table, &origin)
            .map_err(|e| scenario_err(py, &e))?;
        let text = toml::to_string(&table)
            .map_err(|e| override_err(py, &origin, "", format!("cannot write TOML: {e}")))?;
        Ok(Self {
            inner,
            text,
            origin,
        })
    }
}

/// A Python value as a TOML value: bool, int, float, str, list/tuple, dict (numpy scalars
/// through `int()` / `float()`).
fn to_toml(v: &Bound<'_, PyAny>) -> Result<toml::Value, String> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(
            v.extract().map_err(|e| format!("{e}"))?,
        ));
    }
    if v.is_instance_of::<PyInt>() {
        return v
            .extract::<i64>()
            .map(toml::Value::Integer)
            .map_err(|_| "integer out of TOML's signed 64-bit range".into());
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract().map_err(|e| format!("{e}"))?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(
            v.extract().map_err(|e| format!("{e}"))?,
        ));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = v.extract().map_err(|e| format!("{e}"))?;
        return items
            .iter()
            .map(to_toml)
            .collect::<Result<Vec<_>, _>>()
            .map(toml::Value::Array);
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, item) in d.iter() {
            let k: String = k
                .extract()
                .map_err(|_| "table keys must be str".to_string())?;
            t.insert(k, to_toml(&item)?);
        }
        return Ok(toml::Value::Table(t));
    }
    // numpy scalars and other numbers.
    if let Ok(i) = v.call_method0("__index__").and_then(|i| i.extract::<i64>()) {
        return Ok(toml::Value::Integer(i));
    }
    if let Ok(f) = v.call_method0("__float__").and_then(|f| f.extract::<f64>()) {
        return Ok(toml::Value::Float(f));
    }
    let ty = v
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into());
    Err(format!(
        "a value of type {ty} has no TOML form (give a bool, int, float, str, list or dict)"
    ))
}

/// A TOML value as a Python value.
fn to_py<'py>(py: Python<'py>, v: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    use pyo3::IntoPyObjectExt;
    match v {
        toml::Value::String(s) => s.into_bound_py_any(py),
        toml::Value::Integer(i) => i.into_bound_py_any(py),
        toml::Value::Float(f) => f.into_bound_py_any(py),
        toml::Value::Boolean(b) => b.into_bound_py_any(py),
        toml::Value::Datetime(d) => d.to_string().into_bound_py_any(py),
        toml::Value::Array(a) => {
            let items = a
                .iter()
                .map(|x| to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_bound_py_any(py)
        }
        toml::Value::Table(t) => {
            let d = PyDict::new(py);
            for (k, x) in t {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_bound_py_any(py)
        }
    }
}

#[pymethods]
impl Scenario {
    /// Loads the scenario file at `path`, applying `overrides` (dotted keys) first.
    #[staticmethod]
    #[pyo3(signature = (path, overrides=None))]
    fn from_file(
        py: Python<'_>,
        path: std::path::PathBuf,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let origin = path.display().to_string();
        let text = match std::fs::read_to_string(Path::new(&path)) {
            Ok(t) => t,
            Err(_) => {
                // The scenario crate's own error for an unreadable file (its message and hint).
                let e = shepherd_scenario::Scenario::load(&path)
                    .err()
                    .map(|e| scenario_err(py, &e));
                return Err(e.unwrap_or_else(|| {
                    PyValueError::new_err(format!("{origin}: cannot be read"))
                }));
            }
        };
        Self::build(py, text, origin, overrides)
    }

    /// Parses a scenario from TOML text; `origin` names it in errors.
    #[staticmethod]
    #[pyo3(signature = (text, overrides=None, origin="<string>"))]
    fn from_string(
        py: Python<'_>,
        text: String,
        overrides: Option<&Bound<'_, PyDict>>,
        origin: &str,
    ) -> PyResult<Self> {
        Self::build(py, text, origin.to_string(), overrides)
    }

    /// A scenario built into the library (the paper's: `table1.toml`,
    /// `table2-6-small.toml`, ..., `authors/table1.toml`; see `builtin_names()`).
    #[staticmethod]
    #[pyo3(signature = (name="table1.toml", overrides=None))]
    fn builtin(
        py: Python<'_>,
        name: &str,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let wanted = if name.ends_with(".toml") {
            name.to_string()
        } else {
            format!("{name}.toml")
        };
        let Some((file, text)) = BUILTIN_CONFIGS.iter().find(|(f, _)| *f == wanted) else {
            let names: Vec<&str> = BUILTIN_CONFIGS.iter().map(|(f, _)| *f).collect();
            return Err(override_err(
                py,
                name,
                "",
                format!(
                    "no built-in scenario `{name}` (built in: {})",
                    names.join(", ")
                ),
            ));
        };
        Self::build(py, text.to_string(), format!("builtin:{file}"), overrides)
    }

    /// The same scenario with `overrides` (dotted keys) applied and validated again.
    fn with_overrides(&self, py: Python<'_>, overrides: &Bound<'_, PyDict>) -> PyResult<Self> {
        Self::build(py, self.text.clone(), self.origin.clone(), Some(overrides))
    }

    /// The scenario as TOML (every key explicit), readable by `Scenario.from_string` and the
    /// `shepherd` CLI.
    fn to_toml(&self) -> String {
        self.inner.to_toml_string()
    }

    /// Name (the file's stem unless set).
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }
    /// Where it came from (file path, `<string>` or `builtin:NAME`).
    #[getter]
    fn origin(&self) -> String {
        self.origin.clone()
    }
    /// Number of sheep.
    #[getter]
    fn n(&self) -> usize {
        self.inner.flock.n
    }
    /// The policy: "strombom", "unswdst" or "unswdst1".
    #[getter]
    fn policy(&self) -> &'static str {
        self.inner.policy.as_str()
    }
    /// Base seed (run i's seed is `run_seed(seed, i)`).
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed
    }
    /// Number of runs.
    #[getter]
    fn runs(&self) -> usize {
        self.inner.runs
    }
    /// The step cap (goal.max_steps or the default for N).
    #[getter]
    fn step_cap(&self) -> u64 {
        self.inner.step_cap()
    }
    /// Goal centre (x, y).
    #[getter]
    fn goal_center(&self) -> (f64, f64) {
        (self.inner.goal.center.x, self.inner.goal.center.y)
    }
    /// Goal radius.
    #[getter]
    fn goal_radius(&self) -> f64 {
        self.inner.goal.radius
    }
    /// Field's lower corner (x, y).
    #[getter]
    fn field_min(&self) -> (f64, f64) {
        (self.inner.field.min.x, self.inner.field.min.y)
    }
    /// Field's upper corner (x, y).
    #[getter]
    fn field_max(&self) -> (f64, f64) {
        (self.inner.field.max.x, self.inner.field.max.y)
    }
    /// Obstacles as a `(K, 3)` float64 array of rows `(x, y, radius)`.
    #[getter]
    fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let o = &self.inner.obstacles;
        let flat = o
            .iter()
            .flat_map(|c| [c.center.x, c.center.y, c.radius])
            .collect();
        array2(py, flat, o.len(), 3)
    }
    /// The model's parameters (the `[model]` section with every default filled in), as a dict:
    /// `kind`, `sheep_sheep_range` (r_a), `sheep_dog_range` (r_s), `dog_step` (δ_s), ...
    #[getter]
    fn model<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v = toml::Value::try_from(&self.inner.model)
            .map_err(|e| PyValueError::new_err(format!("model: {e}")))?;
        to_py(py, &v)
    }
    /// The model's dog step length δ_s.
    #[getter]
    fn dog_step(&self) -> f64 {
        self.inner.model.dog_step
    }
    /// The number of dogs: the team's (`[[dogs]]` or `[team] size`), or 1.
    #[getter]
    fn dog_count(&self) -> usize {
        self.inner.dog_count()
    }
    /// Each dog's own settings, a list of `dog_count` dicts with the keys `speed`,
    /// `sensing_radius` and `role` (`"collect"`, `"drive"`) where the scenario sets them
    /// (`[[dogs]]`); one empty dict for a one-dog scenario.
    #[getter]
    fn dog_profiles<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        let empty = || to_py(py, &toml::Value::Table(toml::map::Map::new()));
        match &self.inner.team {
            None => Ok(vec![empty()?]),
            Some(t) => t
                .config
                .dogs
                .iter()
                .map(|p| {
                    let v = toml::Value::try_from(p)
                        .map_err(|e| PyValueError::new_err(format!("dogs: {e}")))?;
                    to_py(py, &v)
                })
                .collect(),
        }
    }
    /// The team's strategy (`"matching_arc"`, ...), or `None` without a `[team]`.
    #[getter]
    fn team_strategy(&self) -> Option<&'static str> {
        self.inner.team.as_ref().map(|t| t.config.strategy.as_str())
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(name={:?}, origin={:?}, policy={:?}, n={}, obstacles={}, step_cap={})",
            self.inner.name,
            self.origin,
            self.inner.policy.as_str(),
            self.inner.flock.n,
            self.inner.obstacles.len(),
            self.inner.step_cap()
        )
    }
}

/// The names of the built-in scenarios.
#[pyfunction]
pub(crate) fn builtin_names() -> Vec<&'static str> {
    BUILTIN_CONFIGS.iter().map(|(f, _)| *f).collect()
}

/// The seed of run `index` of a scenario with base seed `base` (what `shepherd run` uses:
/// `run_seed(scenario.seed, 0)`).
#[pyfunction]
#[pyo3(signature = (base, index=0))]
pub(crate) fn run_seed(base: u64, index: usize) -> u64 {
    shepherd_experiments::run_seed(base, index)
}
