"""Type stubs of the native module (crates/shepherd-py/src)."""

from os import PathLike
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

__version__: str
N_FEATURES: int
OBS_BOUND: float

_ArrayLike = npt.ArrayLike
_F64 = npt.NDArray[np.float64]

__all__ = [
    "N_FEATURES",
    "OBS_BOUND",
    "Plan",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "VecSimulation",
    "__version__",
    "builtin_names",
    "de_minimize",
    "plan",
    "run_seed",
]

class ScenarioError(ValueError):
    """A scenario could not be loaded; ``str(e)`` is the one-line message
    ``file:line: field: message (hint)``."""

    file: str
    line: Optional[int]
    field: str
    message: str
    hint: str

@final
class Scenario:
    """A scenario: a TOML file, a TOML string or a built-in, with dotted-path overrides."""

    @staticmethod
    def from_file(path: Union[str, PathLike[str]], overrides: Optional[Dict[str, Any]] = None) -> Scenario: ...
    @staticmethod
    def from_string(text: str, overrides: Optional[Dict[str, Any]] = None, origin: str = "<string>") -> Scenario: ...
    @staticmethod
    def builtin(name: str = "table1.toml", overrides: Optional[Dict[str, Any]] = None) -> Scenario: ...
    def with_overrides(self, overrides: Dict[str, Any]) -> Scenario: ...
    def to_toml(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def origin(self) -> str: ...
    @property
    def n(self) -> int: ...
    @property
    def policy(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def runs(self) -> int: ...
    @property
    def step_cap(self) -> int: ...
    @property
    def goal_center(self) -> Tuple[float, float]: ...
    @property
    def goal_radius(self) -> float: ...
    @property
    def field_min(self) -> Tuple[float, float]: ...
    @property
    def field_max(self) -> Tuple[float, float]: ...
    @property
    def obstacles(self) -> _F64:
        """``(K, 3)`` rows ``(x, y, radius)``."""
    @property
    def model(self) -> Dict[str, Any]:
        """The model's parameters with defaults filled in (``sheep_sheep_range`` is r_a, ...)."""
    @property
    def dog_step(self) -> float: ...
    @property
    def dog_count(self) -> int: ...
    @property
    def dog_profiles(self) -> List[Dict[str, Any]]:
        """One dict per dog: ``speed``, ``sensing_radius``, ``role`` where set."""
    @property
    def team_strategy(self) -> Optional[str]: ...

@final
class Plan:
    """A stage-1/2 plan: the DE's way-points and sampled path, and the exact optimum."""

    stage: int
    step: int
    start: Tuple[float, float]
    target: Tuple[float, float]
    radius: float
    length: float
    violation: float
    evaluations: int
    seed: int
    exact_length: Optional[float]
    exact_error: Optional[str]
    @property
    def waypoints(self) -> _F64: ...
    @property
    def samples(self) -> _F64: ...
    @property
    def exact_path(self) -> Optional[_F64]: ...
    @property
    def feasible(self) -> bool: ...
    @property
    def ratio(self) -> Optional[float]: ...

@final
class Simulation:
    """One run of a scenario; ``seed=None`` is run 0's seed (as ``shepherd run``)."""

    def __new__(cls, scenario: Scenario, seed: Optional[int] = None) -> Simulation: ...
    def step(self, targets: Optional[_ArrayLike] = None) -> bool:
        """One step by the policy, or towards ``targets`` ``(M, 2)`` / ``(2,)`` (NaN: stay).
        Returns whether the run is over."""
    def step_action(self, action: _ArrayLike, action_type: str = "heading") -> bool:
        """One step with dog 0 moved by an environment action (see ``shepherd.env``)."""
    def step_actions(self, actions: _ArrayLike, action_type: str = "heading") -> bool:
        """One step with dog k moved by row k of ``actions`` (``(M, 2)``, or ``(M,)``
        discrete)."""
    def run(self, record: bool = False) -> Dict[str, Any]: ...
    def plan(self, stage: int, seed: int = 0) -> Plan: ...
    def features(self, raw: bool = False) -> npt.NDArray[np.float32]: ...
    def agent_features(self, raw: bool = False) -> npt.NDArray[np.float32]:
        """``(M, 16 + 2(M - 1))`` (``+ 2N`` with ``raw``): each dog's observation."""
    @property
    def dog_speeds(self) -> List[float]: ...
    @property
    def sheep(self) -> _F64: ...
    @property
    def sheep_headings(self) -> _F64: ...
    @property
    def dogs(self) -> _F64: ...
    @property
    def dog_modes(self) -> List[str]: ...
    @property
    def dogs_stopped(self) -> List[bool]: ...
    @property
    def gcm(self) -> _F64: ...
    @property
    def spread(self) -> float: ...
    @property
    def goal_distance(self) -> float: ...
    @property
    def sheep_in_goal(self) -> int: ...
    @property
    def steps(self) -> int: ...
    @property
    def step_cap(self) -> int: ...
    @property
    def success(self) -> bool: ...
    @property
    def done(self) -> bool: ...
    @property
    def seed(self) -> int: ...
    @property
    def n(self) -> int: ...
    @property
    def diverged(self) -> Optional[str]: ...

@final
class VecSimulation:
    """B runs of one scenario stepped in parallel in Rust."""

    def __new__(cls, scenario: Scenario, seeds: Sequence[int], raw: bool = False) -> VecSimulation: ...
    def __len__(self) -> int: ...
    def reset(self, index: int, seed: int) -> None: ...
    def step(self, targets: Optional[_ArrayLike] = None, mask: Optional[Sequence[bool]] = None) -> npt.NDArray[np.bool_]: ...
    def step_actions(self, actions: _ArrayLike, action_type: str = "heading", mask: Optional[Sequence[bool]] = None) -> npt.NDArray[np.bool_]: ...
    def features(self) -> npt.NDArray[np.float32]: ...
    @property
    def sheep(self) -> _F64: ...
    @property
    def dogs(self) -> _F64: ...
    @property
    def gcm(self) -> _F64: ...
    @property
    def goal_distance(self) -> _F64: ...
    @property
    def sheep_in_goal(self) -> npt.NDArray[np.int64]: ...
    @property
    def success(self) -> npt.NDArray[np.bool_]: ...
    @property
    def done(self) -> npt.NDArray[np.bool_]: ...
    @property
    def steps(self) -> npt.NDArray[np.int64]: ...
    @property
    def step_cap(self) -> int: ...

def builtin_names() -> List[str]: ...
def run_seed(base: int, index: int = 0) -> int: ...
def plan(scenario: Scenario, stage: int, seed: Optional[int] = None) -> Plan: ...
def de_minimize(
    fun: Callable[..., Any],
    bounds: Sequence[Tuple[float, float]],
    *,
    vectorized: bool,
    seed: int,
    popsize: int,
    maxiter: Optional[int],
    maxfev: Optional[int],
    target: Optional[float],
    stagnation: Optional[int],
    strategy_name: str,
) -> Dict[str, Any]: ...
