"""shepherd: sheepdog herding (Strömbom 2014 + the UNSWDST collecting rule) and the paper's
differential-evolution path planner (UNSWDST1), in Rust, from Python.

>>> import shepherd
>>> s = shepherd.Scenario.builtin("table1", overrides={"flock.n": 10, "policy": "unswdst"})
>>> sim = shepherd.Simulation(s, seed=1)
>>> out = sim.run()
>>> out["success"], out["steps"] > 0
(True, True)

Contents:

- :class:`Scenario` -- load a TOML file / string / built-in, with dotted-path overrides;
  errors are :class:`ScenarioError` (attributes ``file``, ``line``, ``field``).
- :class:`Simulation` -- one run (``step()``, ``run()``, positions as float64 ``(N, 2)``
  arrays); the same scenario and seed give the ``shepherd run`` CLI's trajectory bit for bit.
- :class:`VecSimulation` -- B runs stepped together in Rust across cores.
- :func:`plan` / :meth:`Simulation.plan` -- the planner's stage-1/2 path and the exact optimum.
- :func:`minimize` -- the self-adaptive DE on a Python function, shaped like
  ``scipy.optimize.differential_evolution``.
- :mod:`shepherd.env` -- Gymnasium environments (needs ``gymnasium``).
- :mod:`shepherd.pettingzoo` -- a PettingZoo ``ParallelEnv``, one agent per dog (needs
  ``pettingzoo``).
"""

from __future__ import annotations

from typing import Any, Callable, Optional, Sequence, Tuple, Union

import numpy as np

from ._shepherd import (
    N_FEATURES,
    OBS_BOUND,
    Plan,
    Scenario,
    ScenarioError,
    Simulation,
    VecSimulation,
    __version__,
    builtin_names,
    plan,
    run_seed,
)
from ._shepherd import de_minimize as _de_minimize

__all__ = [
    "N_FEATURES",
    "OBS_BOUND",
    "OptimizeResult",
    "Plan",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "VecSimulation",
    "__version__",
    "builtin_names",
    "minimize",
    "plan",
    "run_seed",
]


class OptimizeResult(dict):
    """The result of :func:`minimize`, a dict with attribute access (as scipy's).

    Keys: ``x`` (float64 array), ``fun`` (objective at ``x``), ``nfev`` (objective
    evaluations, counted per vector), ``nit`` (generations), ``success`` (``x`` satisfies every
    constraint), ``message`` (why the run stopped), ``constr_violation`` (the summed constraint
    violation at ``x``, 0 when feasible), ``ncalls`` (calls of the Python function: ``nfev``, or
    one per generation when vectorised).
    """

    def __getattr__(self, name: str) -> Any:
        try:
            return self[name]
        except KeyError as e:
            raise AttributeError(name) from e

    def __repr__(self) -> str:
        keys = ["message", "success", "fun", "x", "nit", "nfev", "constr_violation"]
        return "\n".join(f"{k:>17}: {self[k]!r}" for k in keys if k in self)


def _violation_of(c: Any, vectorized: bool) -> Callable[[np.ndarray], np.ndarray]:
    """One constraint as a function giving its (non-negative) violation.

    A callable ``g`` means ``g(x) <= 0`` (each component of its result). An object with
    ``fun``, ``lb`` and ``ub`` (``scipy.optimize.NonlinearConstraint``) means
    ``lb <= fun(x) <= ub``.
    """
    if callable(c):
        fun, lb, ub = c, -np.inf, 0.0
    elif all(hasattr(c, a) for a in ("fun", "lb", "ub")):
        fun, lb, ub = c.fun, c.lb, c.ub
    else:
        raise TypeError(
            "constraints: each must be a callable g (meaning g(x) <= 0) or have fun, lb, ub "
            "(scipy.optimize.NonlinearConstraint)"
        )
    lb = np.asarray(lb, dtype=np.float64)
    ub = np.asarray(ub, dtype=np.float64)

    def violation(x: np.ndarray) -> np.ndarray:
        v = np.asarray(fun(x), dtype=np.float64)
        if vectorized:
            # fun(X) of X (k, dim): shape (k,) for one constraint or (m, k) as scipy's
            # vectorised constraints.
            v = v.reshape(-1, x.shape[0]) if v.ndim == 1 else v
            lo = lb.reshape(-1, 1) if lb.ndim else lb
            hi = ub.reshape(-1, 1) if ub.ndim else ub
            return (np.maximum(lo - v, 0.0) + np.maximum(v - hi, 0.0)).sum(axis=0)
        return (np.maximum(lb - v, 0.0) + np.maximum(v - ub, 0.0)).sum()

    return violation


def minimize(
    fun: Callable[..., Any],
    bounds: Sequence[Tuple[float, float]],
    constraints: Union[None, Any, Sequence[Any]] = None,
    *,
    seed: int = 0,
    popsize: int = 30,
    maxiter: Optional[int] = None,
    maxfev: Optional[int] = None,
    target: Optional[float] = None,
    stagnation: Optional[int] = None,
    strategy: str = "current-to-pbest",
    vectorized: bool = False,
    args: Tuple[Any, ...] = (),
) -> OptimizeResult:
    """Minimise ``fun`` over the box ``bounds`` with the paper's self-adaptive DE (crate
    shepherd-de), subject to ``constraints``; shaped like
    ``scipy.optimize.differential_evolution``.

    Parameters
    ----------
    fun : callable
        ``fun(x, *args) -> float`` for ``x`` a float64 array of shape ``(dim,)``; with
        ``vectorized=True``, ``fun(X, *args)`` for ``X`` of shape ``(k, dim)`` returning ``k``
        objectives (one Python call per generation). Note: this is the transpose of scipy's
        vectorised layout ``(dim, k)``.
    bounds : sequence of (low, high)
        One pair per variable (finite, ``low <= high``); also accepts ``scipy.optimize.Bounds``.
    constraints : callable, NonlinearConstraint, or a list of them
        A callable ``g`` means ``g(x) <= 0`` (every component); an object with ``fun``, ``lb``,
        ``ub`` means ``lb <= fun(x) <= ub``. The DE selects by the feasibility rules on the sum
        of the violations.
    seed : int
        Seed of the ChaCha8 RNG: the same seed gives the same result, bit for bit.
    popsize : int
        The population size NP itself (scipy's ``popsize`` is a multiplier of ``dim``);
        default 30, the paper's.
    maxiter : int, optional
        Generation limit (default 150 when neither ``maxiter`` nor ``maxfev`` is set).
    maxfev : int, optional
        Evaluation budget (the initial population counts).
    target : float, optional
        Stop once a feasible objective ``<= target`` is found.
    stagnation : int, optional
        Stop after this many generations without improvement.
    strategy : str
        ``"current-to-pbest"`` (the paper's, JADE's without archive),
        ``"current-to-pbest-archive"`` (SHADE's) or ``"rand1"``.
    vectorized : bool
        See ``fun``.
    args : tuple
        Extra arguments of ``fun``.

    Returns
    -------
    OptimizeResult
        ``x``, ``fun``, ``nfev``, ``nit``, ``success``, ``message``, ``constr_violation``,
        ``ncalls``.

    Raises
    ------
    ValueError
        Bad bounds or settings (the message names the setting), or an objective that returns
        the wrong shape. An exception raised by ``fun`` propagates unchanged.
    """
    if hasattr(bounds, "lb") and hasattr(bounds, "ub"):
        lb = np.broadcast_to(np.asarray(bounds.lb, dtype=np.float64), np.shape(bounds.ub))
        bounds = list(zip(lb.tolist(), np.asarray(bounds.ub, dtype=np.float64).tolist()))
    try:
        pairs = [(float(lo), float(hi)) for lo, hi in bounds]
    except (TypeError, ValueError) as e:
        raise ValueError(f"bounds: expected a sequence of (low, high) pairs ({e})") from None
    if constraints is None:
        cons: list = []
    elif callable(constraints) or hasattr(constraints, "fun"):
        cons = [constraints]
    else:
        cons = list(constraints)
    violations = [_violation_of(c, vectorized) for c in cons]

    if vectorized:

        def wrapped(X: np.ndarray):
            f = np.asarray(fun(X, *args), dtype=np.float64).reshape(-1)
            v = np.zeros(X.shape[0])
            for g in violations:
                v = v + g(X)
            return f, v

    else:

        def wrapped(x: np.ndarray):
            f = float(np.asarray(fun(x, *args), dtype=np.float64).reshape(()))
            v = 0.0
            for g in violations:
                v += float(g(x))
            return f, v

    raw = _de_minimize(
        wrapped,
        pairs,
        vectorized=bool(vectorized),
        seed=int(seed),
        popsize=int(popsize),
        maxiter=maxiter,
        maxfev=maxfev,
        target=target,
        stagnation=stagnation,
        strategy_name=strategy,
    )
    feasible = raw["violation"] <= 0.0
    return OptimizeResult(
        x=raw["x"],
        fun=raw["fun"],
        nfev=raw["nfev"],
        nit=raw["nit"],
        ncalls=raw["ncalls"],
        success=bool(feasible),
        constr_violation=raw["violation"],
        message=raw["stop_reason"]
        + ("" if feasible else "; no feasible point found (constraints violated)"),
    )
