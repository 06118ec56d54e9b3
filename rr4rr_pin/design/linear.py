r"""The task-optimal linear coil spring: k_ls, l_und and the attachment within packaging bounds (Eq. 37).

For a fixed attachment the LS elastic moment is linear in ``c = (k_ls, k_ls l_und)``
(basis ``[u/2, -u/(2d)]``, ``u = C c_3 - B s_3``, ``d = S2S4``, from
:meth:`~rr4rr_pin.balancing.LinearSpring.moment_basis`), and every spring
constraint is linear in ``c`` (:mod:`~rr4rr_pin.design.packaging`). The design
exploits that in two stages:

1. **outer over the attachment, inner convex.** For each attachment
   ``a = (xS2, zS2, xS4, zS4)`` the integral of tau3^2 over the mix is a
   quadratic in ``c``, minimized exactly under the linear constraints (a 2-D
   QP solved by enumerating its active sets); SLSQP moves ``a`` from a
   multistart (the paper's attachment, the box centre and a Sobol sequence)
   under the attachment's own constraints, with the exact derivatives of the
   inner minimum (:func:`inner_gradient`, the envelope theorem) and of the
   constraints;
2. **joint refinement on the true objective.** From the best starts, SLSQP on
   all six variables (attachment, ``log k_ls``, ``l_und``) minimizes the true
   objective (ICE, tau3,max, ...) under every constraint.

The result names the constraints active at the design and, as ``grid_best``,
the best objective reached from the other starts. What the outer search reads
of the mix is computed once (:class:`~rr4rr_pin.design.kernels.LSTerms`); its
inner step and the true objective run on compiled kernels when numba is
installed (the same computation, tested to 1e-12 against the numpy paths).

The optimal attachment is weakly determined: many attachments give the same
objective to ~1e-12 (the moment depends on ``a`` through ``A, B, C`` and the
coefficients), so changes at the rounding level (summation order, BLAS threads)
move the reported coordinates while the objective stays put; where the mix has
two nearly equal local optima the search may end in either.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..balancing.linear import PAPER_ATTACHMENT, Attachment, LinearSpring
from ..checks import expects
from ..errors import ParameterError
from ..robot.model import Robot
from ..robot.params import RobotParams
from .kernels import LSTerms, compiled_qp
from .mix import TaskDynamics, TaskMix, TaskSpec, as_mix, tuned_spring
from .objectives import MixEvaluator, Objective, objective
from .packaging import (
    COORDINATES,
    LSBounds,
    all_constraints,
    attachment_constraints,
    attachment_constraints_jacobian,
    attachment_of,
    length_range,
    length_range_gradient,
    violations,
)
from .result import SpringDesign
from .search import one_blas_thread, square_integral

#: Sobol starts of the outer search (besides the paper's attachment and the box centre).
STARTS = 8
#: Starts refined on the true objective.
REFINED = 3
#: Relative slack under which a constraint is reported active [-].
ACTIVE_TOL = 1e-6
_L_REF = 0.3  # scale of l_und in the joint search [m]


def ls_bases(dynamics: Sequence[TaskDynamics], a: np.ndarray) -> list[np.ndarray]:
    """The LS moment basis on every task for attachment ``a`` (N_i, 2), from the device itself."""
    unit = LinearSpring(1.0, 0.0, attachment_of(a))
    return [unit.moment_basis(d.params, d.base.theta3) for d in dynamics]


def spring_rows(a: np.ndarray, bounds: LSBounds, params: RobotParams) -> tuple[np.ndarray, np.ndarray]:
    """The linear constraints ``M c >= r`` on ``c = (k_ls, k_ls l_und)`` at attachment ``a``."""
    d_min, d_max = length_range(a, params.theta3_range)
    stretch = 1.0 + bounds.max_stretch
    M = np.array(
        [[1.0, 0.0], [-1.0, 0.0], [-bounds.l_und_min, 1.0], [d_min, -1.0], [-d_max, 1.0], [-d_max, stretch]]
    )
    r = np.array([bounds.k_ls[0], -bounds.k_ls[1], 0.0, 0.0, -bounds.max_force, 0.0])
    return M, r


def spring_rows_gradient(a: np.ndarray, c: np.ndarray, params: RobotParams) -> np.ndarray:
    """The derivative of ``M(a) c`` (:func:`spring_rows`) w.r.t. the attachment at fixed ``c``, (6, 4).

    Only the rows of the extreme lengths move with ``a``; the derivative of an extreme length is that
    of ``d`` at its extreme angle (an end of the stroke, or a stationary point of ``d``),
    ``(A' + B' c3 + C' s3) / (2 d)``.
    """
    dd_min, dd_max = length_range_gradient(a, params.theta3_range)
    out = np.zeros((6, 4))
    out[3] = c[0] * dd_min
    out[4] = -c[0] * dd_max
    out[5] = -c[0] * dd_max
    return out


def inner_gradient(
    terms: LSTerms,
    a: np.ndarray,
    c: np.ndarray,
    G: np.ndarray,
    h: np.ndarray,
    bounds: LSBounds,
    params: RobotParams,
) -> np.ndarray:
    r"""The derivative of the inner minimum w.r.t. the attachment [N^2 m^2 s / m], (4,).

    :math:`Q^*(a) = \min_c Q(c; a)` subject to :math:`M(a) c \ge r`. At the minimum :math:`c^*` with the
    multipliers :math:`\lambda \ge 0` of the active rows, :math:`2 (G c^* + h) = M_{act}^T \lambda`,
    the envelope theorem gives

    .. math::

        \frac{dQ^*}{da} = \frac{\partial Q}{\partial a}\Big|_{c^*}
        - \sum_{k \in act} \lambda_k \frac{\partial (M_k c^*)}{\partial a}

    (:meth:`~rr4rr_pin.design.kernels.LSTerms.gradient`, :func:`spring_rows_gradient`); exact where the
    active set is locally constant (``tests/test_design_kernels.py`` checks it against finite differences).
    """
    grad = terms.gradient(a, c)
    M, r = spring_rows(a, bounds, params)
    active = np.nonzero(M @ c - r <= 1e-9 * (1.0 + np.abs(r)))[0]  # qp_2d's feasibility tolerance
    if active.size:
        multipliers = np.linalg.lstsq(M[active].T, 2.0 * (G @ c + h), rcond=None)[0]
        grad = grad - multipliers @ spring_rows_gradient(a, c, params)[active]
    return np.asarray(grad)


def qp_2d(G: np.ndarray, h: np.ndarray, M: np.ndarray, r: np.ndarray) -> np.ndarray | None:
    """Minimize ``c^T G c + 2 h^T c`` subject to ``M c >= r`` in 2-D, by enumerating active sets.

    ``G`` is positive semi-definite: the minimum is the unconstrained one, or on one constraint
    line, or at a vertex. Returns ``None`` when no candidate is feasible.
    """
    tol = 1e-9 * (1.0 + np.abs(r))
    candidates = [np.linalg.lstsq(G, -h, rcond=None)[0]]
    for i in range(len(r)):  # min on the line M_i c = r_i: c = p + s n
        n = np.array([-M[i, 1], M[i, 0]])
        p = M[i] * r[i] / (M[i] @ M[i])
        curvature = n @ G @ n
        if curvature > 0:
            candidates.append(p - n * (n @ (G @ p + h)) / curvature)
    for i, j in itertools.combinations(range(len(r)), 2):
        pair = M[[i, j]]
        if abs(np.linalg.det(pair)) > 1e-14:
            candidates.append(np.linalg.solve(pair, r[[i, j]]))
    best, value = None, math.inf
    for c in candidates:
        if np.all(M @ c - r >= -tol):
            v = float(c @ G @ c + 2 * h @ c)
            if v < value:
                best, value = c, v
    return best


def solve_qp(
    G: np.ndarray, h: np.ndarray, M: np.ndarray, r: np.ndarray, use_numba: bool | None = None
) -> np.ndarray | None:
    """:func:`qp_2d`, compiled when numba is there (the same enumeration, equal to 1e-12 in a test).

    A non-finite ``G`` or ``h`` goes to :func:`qp_2d` itself, which then behaves as it always does.
    """
    compiled = compiled_qp(use_numba)
    if compiled is None or not (np.isfinite(G).all() and np.isfinite(h).all()):
        return qp_2d(G, h, M, r)
    G, h = np.ascontiguousarray(G, dtype=float), np.ascontiguousarray(h, dtype=float)
    free = np.linalg.lstsq(G, -h, rcond=None)[0]  # the reference's own unconstrained candidate
    found, c = compiled(
        G, h, np.ascontiguousarray(M, dtype=float), np.ascontiguousarray(r, dtype=float), free
    )
    return np.asarray(c) if found else None


@one_blas_thread
@expects(robot=Robot, attachment=Attachment)
def optimize_ls(
    tasks: TaskMix | TaskSpec | Sequence[TaskSpec],
    goal: str | Objective = "ice",
    robot: Robot | None = None,
    bounds: LSBounds | None = None,
    starts: int = STARTS,
    refined: int = REFINED,
    progress: bool = False,
    attachment: Attachment = PAPER_ATTACHMENT,
) -> SpringDesign:
    """The coil spring and attachment minimizing ``goal`` over a task mix (module docstring).

    Args:
        tasks: a task mix, a task or a list of tasks.
        goal: an objective (``"ice"``, ``"tau3_max"``, ...).
        robot: the robot (default: the paper's).
        bounds: packaging bounds (default :class:`~rr4rr_pin.design.packaging.LSBounds`).
        starts: Sobol starts of the outer search.
        refined: starts refined jointly on the true objective.
        progress: show a progress bar (tqdm).
        attachment: where the "tuned" reference LS is attached (a design file's ``[spring]``
            points; the optimum has its own, within ``bounds``).

    Raises:
        ParameterError: no start satisfies the packaging constraints.
    """
    start_time = time.perf_counter()
    mix = as_mix(tasks)
    robot = robot if robot is not None else Robot()
    dynamics = mix.dynamics(robot)
    evaluator = MixEvaluator(dynamics, objective(goal))
    bounds = bounds or LSBounds()
    params = dynamics[0].params
    low, span = bounds.low, bounds.high - bounds.low
    q_ref = square_integral(dynamics)  # also q of every attachment's quadratic
    terms = LSTerms.of(dynamics)
    count = 0

    def inner(a: np.ndarray) -> tuple[np.ndarray | None, float]:
        G, h = terms.quadratic(a)
        c = solve_qp(G, h, *spring_rows(a, bounds, params))
        return c, (math.inf if c is None else float(c @ G @ c + 2 * h @ c + q_ref) / q_ref)

    def outer_constraints(z: np.ndarray) -> np.ndarray:
        a = low + span * z
        slack = attachment_constraints(a, bounds, params)
        d_min, d_max = length_range(a, params.theta3_range)
        stretch = (1.0 + bounds.max_stretch) * d_min - d_max  # some l_und <= d_min may stretch to d_max
        extra = [d_min - bounds.l_und_min, bounds.max_force - bounds.k_ls[0] * (d_max - d_min), stretch]
        return np.array([*slack.values(), *extra])

    def outer_jacobian(z: np.ndarray) -> np.ndarray:
        """The derivatives of :func:`outer_constraints` w.r.t. ``z``, (12, 4)."""
        a = low + span * z
        dd_min, dd_max = length_range_gradient(a, params.theta3_range)
        extra = [dd_min, -bounds.k_ls[0] * (dd_max - dd_min), (1.0 + bounds.max_stretch) * dd_min - dd_max]
        return np.vstack((attachment_constraints_jacobian(a, bounds, params), extra)) * span

    def phi(z: np.ndarray) -> float:
        try:
            value = inner(low + span * z)[1]
        except ParameterError:
            return 1e6
        return value if math.isfinite(value) else 1e6

    zero = np.zeros(4)

    def phi_and_gradient(z: np.ndarray) -> tuple[float, np.ndarray]:
        """``phi`` and its exact derivative (:func:`inner_gradient`); 0 where phi is the 1e6 penalty."""
        a = low + span * z
        try:
            G, h = terms.quadratic(a)
            c = solve_qp(G, h, *spring_rows(a, bounds, params))
        except ParameterError:
            return 1e6, zero
        value = math.inf if c is None else float(c @ G @ c + 2 * h @ c + q_ref) / q_ref
        if c is None or not math.isfinite(value):
            return 1e6, zero
        return value, span * inner_gradient(terms, a, c, G, h, bounds, params) / q_ref

    from scipy.optimize import minimize  # on first use: scipy.optimize ~0.7 s, scipy.stats ~1 s to import
    from scipy.stats import qmc

    sobol = qmc.Sobol(4, scramble=True, seed=0).random(max(starts, 1))[:starts]
    points = [np.clip((_paper() - low) / span, 0, 1), np.full(4, 0.5), *sobol]
    bar = _bar(len(points) + refined, progress)
    outer = []
    for z0 in points:
        res = minimize(
            phi_and_gradient,
            z0,
            jac=True,
            method="SLSQP",
            bounds=[(0.0, 1.0)] * 4,
            constraints=[{"type": "ineq", "fun": outer_constraints, "jac": outer_jacobian}],
            options={"ftol": 1e-10, "maxiter": 200},
        )
        count += int(res.nfev)
        z = np.clip(res.x, 0.0, 1.0)
        if np.all(outer_constraints(z) >= -1e-9) and math.isfinite(phi(z)):
            a = low + span * z
            c, _ = inner(a)
            if c is not None:
                outer.append((_true(evaluator, terms, a, c), a, c))
        bar.update()
    if not outer:
        bar.close()
        raise ParameterError(f"no attachment satisfies the packaging bounds {bounds}")
    outer.sort(key=lambda item: item[0])
    results = []
    for value0, a0, c0 in outer[:refined]:
        x, value, n = _refine(evaluator, terms, a0, c0, bounds, params)
        count += n
        if value > value0:
            x, value = np.array([*a0, c0[0], c0[1] / c0[0]]), value0
        results.append((value, x))
        bar.update()
    bar.close()
    results.sort(key=lambda item: item[0])
    value, x = results[0]
    others = [v for v, _ in results[1:]] + [v for v, _, _ in outer[refined:]]
    grid_best = min(others) if others else value
    found = (x, outer[0][0], grid_best)
    return _design(evaluator, dynamics, *found, bounds, params, count, start_time, robot.params, attachment)


def _paper() -> np.ndarray:
    a = PAPER_ATTACHMENT
    return np.array([a.xS2, a.zS2, a.xS4, a.zS4])


def _true(evaluator: MixEvaluator, terms: LSTerms, a: np.ndarray, c: np.ndarray) -> float:
    """The true objective of attachment ``a`` and coefficients ``c`` (:meth:`MixEvaluator.of_basis`)."""
    return float(evaluator.of_basis(terms.bases(a), c)[0])


def _refine(
    evaluator: MixEvaluator,
    terms: LSTerms,
    a0: np.ndarray,
    c0: np.ndarray,
    bounds: LSBounds,
    params: RobotParams,
) -> tuple[np.ndarray, float, int]:
    """SLSQP on (attachment, log k_ls, l_und) on the true objective under every constraint."""
    low, span = bounds.low, bounds.high - bounds.low
    k0 = float(c0[0])
    scale = _true(evaluator, terms, a0, c0)

    def unpack(z: np.ndarray) -> tuple[np.ndarray, float, float]:
        return low + span * z[:4], k0 * math.exp(z[4]), _L_REF * z[5]

    def f(z: np.ndarray) -> float:
        a, k, l_und = unpack(z)
        try:
            value = _true(evaluator, terms, a, np.array([k, k * l_und])) / scale
        except ParameterError:
            return 1e6
        return value if math.isfinite(value) else 1e6

    def g(z: np.ndarray) -> np.ndarray:
        a, k, l_und = unpack(z)
        slack = all_constraints(a, k, l_und, bounds, params)
        return np.array([v / _scale(n, bounds) for n, v in slack.items()])

    z0 = np.array([*((a0 - low) / span), 0.0, c0[1] / c0[0] / _L_REF])
    from scipy.optimize import minimize  # on first use

    res = minimize(
        f,
        z0,
        method="SLSQP",
        bounds=[(0.0, 1.0)] * 4
        + [
            (math.log(bounds.k_ls[0] / k0), math.log(bounds.k_ls[1] / k0)),
            (bounds.l_und_min / _L_REF, bounds.length[1] / _L_REF),
        ],
        constraints=[{"type": "ineq", "fun": g}],
        options={"ftol": 1e-12, "maxiter": 300},
    )
    a, k, l_und = unpack(res.x)
    if np.all(g(res.x) >= -1e-9):
        return np.array([*a, k, l_und]), float(res.fun) * scale, int(res.nfev)
    return np.array([*a0, k0, c0[1] / k0]), scale, int(res.nfev)


def _scale(name: str, bounds: LSBounds) -> float:
    """The scale of a constraint's slack (its unit): 1 m, the force limit [N], the stiffness box [N/m]."""
    if name.startswith("k_ls"):
        return bounds.k_ls[1]
    if name == "max force":
        return bounds.max_force
    return 1.0


def _design(
    evaluator: MixEvaluator,
    dynamics: Sequence[TaskDynamics],
    x: np.ndarray,
    start: float,
    grid_best: float,
    bounds: LSBounds,
    params: RobotParams,
    count: int,
    start_time: float,
    robot_params: RobotParams,
    reference: Attachment,
) -> SpringDesign:
    a, k_ls, l_und = x[:4], float(x[4]), float(x[5])
    device = LinearSpring(k_ls, l_und, attachment_of(a))
    device.check_fits(params)
    moments = [device.torque(d.params, d.base.theta3)[:, None] for d in dynamics]
    value = float(evaluator(moments)[0])
    tuned = tuned_spring("LS", robot_params, dynamics, attachment=reference)
    breaks = {}
    if tuned is not None:  # the reference on the design's constraint set
        t = tuned.attachment  # type: ignore[attr-defined]
        coords = np.array([t.xS2, t.zS2, t.xS4, t.zS4])
        tuned_slack = all_constraints(coords, tuned.k_ls, tuned.l_und, bounds, params)  # type: ignore[attr-defined]
        breaks = {"tuned": violations(tuned_slack)} if violations(tuned_slack) else {}
    slack = all_constraints(a, k_ls, l_und, bounds, params)
    active = tuple(n for n, v in slack.items() if v <= ACTIVE_TOL * _scale(n, bounds))
    d_min, d_max = length_range(a, params.theta3_range)
    return SpringDesign(
        device=device,
        objective=evaluator.objective.name,
        unit=evaluator.objective.unit,
        value=value,
        parameters={"k_ls": k_ls, "l_und": l_und, **dict(zip(COORDINATES, map(float, a), strict=True))},
        references={
            "WB": evaluator.reference("WB"),
            "EB": evaluator.reference("EB"),
            "tuned": math.nan
            if tuned is None
            else evaluator.of_device(lambda i, d: tuned.torque(d.params, d.base.theta3)),
        },
        metrics={k: float(v[0]) for k, v in evaluator.mix_metrics(moments).items()},
        start=start,
        grid_best=grid_best,
        grid_gap=(grid_best - value) / abs(value),
        active=active,
        evaluations=count,
        seconds=time.perf_counter() - start_time,
        extra={
            "length_range": [d_min, d_max],
            "force_range": [k_ls * (d_min - l_und), k_ls * (d_max - l_und)],
            "slack": slack,
        },
        reference_breaks=breaks,
    )


class _NoBar:
    def update(self) -> None:
        pass

    def close(self) -> None:
        pass


def _bar(total: int, progress: bool) -> Any:
    if not progress:
        return _NoBar()
    from tqdm.auto import tqdm

    return tqdm(total=total, desc="LS design", unit="start")
