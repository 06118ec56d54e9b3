r"""Pick-and-place trajectories: square S, radial R, any waypoint sequence (Sections 6, 9, 10).

A task is a sequence of elementary :class:`Move` s. In a move of duration
:math:`T` from :math:`P_a` to :math:`P_b` the end effector follows

.. math::

    x(\tau) = P_a + (P_b - P_a)\,u(\tau) + h_t\, w(\tau)\, e_z,\qquad
    u = \tfrac12\left(1 - \cos\frac{\pi\tau}{T}\right),\quad
    w = \tfrac12\left(1 - \cos\frac{2\pi\tau}{T}\right)

so the horizontal motion is a half cosine (a sinusoid of period :math:`2T`)
and the vertical one a full cosine of period :math:`T` rising by
:math:`h_t` in the middle. Since :math:`w = 4u(1 - u)`, each move is a
parabola in a vertical plane (Fig. 7); velocities vanish at both ends, so a
payload can be grasped or released there, and a stop phase may follow.

The joint trajectory is computed analytically from the Cartesian law: Eq. (2)
for positions, :math:`\dot\theta = J^{-1}\dot x` and
:math:`\ddot\theta = J^{-1}(\ddot x - \dot J\dot\theta)` (Eq. 3), with no
numerical differentiation.

Conventions: the payload of a move is carried from its start until the start
of the next move (through the stop after it); the trajectory S of the paper
starts at A1, and the R directions start along +x.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike

from ..checks import expects, integer, real, shown, vector
from ..errors import JointLimitError, ParameterError, UnreachableError
from ..jit import choice
from ..robot.kinematics import check_elbow, ik, jacobian_derivative, solve_jacobian
from ..robot.params import RobotParams
from .sampling import Motion, cartesian, joint_motion, profile, sample_rows

#: Defaults of the paper's tasks (Section 6).
SQUARE_HALF_SIDE = 0.2  # d [m]
CENTRE = (0.707, 0.0, 0.300)  # C [m]
RISE = 0.2  # h_t [m]
RADIAL_DIRECTIONS = 12
#: Velocity [m/s] below which a payload may change.
REST_TOL = 1e-9
#: Fewest time steps a move may be sampled with: the step must resolve every move.
MIN_STEPS_PER_MOVE = 20
#: Most samples a task may have unless the caller raises the limit (``max_samples``).
MAX_SAMPLES = 1_000_000
#: Largest coordinate of a task point, size or rise [m]: far beyond any robot's reach.
MAX_LENGTH = 100.0
#: The largest |theta| of a task point [rad]: two turns either way (90, an angle in degrees, is refused).
MAX_ANGLE = 4 * math.pi


def task_frame(
    params: RobotParams | None = None,
    centre: Sequence[float] | None = None,
    size: float | None = None,
    rise: float = RISE,
) -> tuple[tuple[float, float, float], float]:
    """The centre C and half side d of tasks S and R for a robot: ``(C, d)`` [m].

    The one place that decides the geometry of S and R: every task of the
    package (Python, every command, mix and design files) is placed here.
    By default, the paper's C lies at :data:`CENTRE` for a reach ``l1 + l3``
    of 1 m, its vertices a half rise below the mid-stroke height ``l0 - l5``
    (so the path swings about it). For another robot, ``x_C`` and ``d`` scale
    with ``l1 + l3`` and ``z_C`` follows the mid-stroke height and the rise,
    ``z_C = (l0 - l5) - h_t / 2``; the paper's robot with the paper's rise gets
    exactly :data:`CENTRE` and :data:`SQUARE_HALF_SIDE`.

    Args:
        params: the robot (default: the paper's).
        centre: ``(x_C, y_C, z_C)`` [m] to use instead of the scaled one.
        size: the half side ``d`` of S, the radius of R [m], instead of the scaled one.
        rise: the vertical rise ``h_t`` of the moves [m]: the vertices lie half of it below the
            mid-stroke height.
    """
    p = params if params is not None else RobotParams()
    paper = RobotParams()
    scale = (p.l1 + p.l3) / (paper.l1 + paper.l3)
    shift = (p.l0 - p.l5) - (paper.l0 - paper.l5)
    lift = 0.0 if rise == RISE else 0.5 * (RISE - real(rise, "rise", 0.0, MAX_LENGTH, unit="m"))
    x, y, z = CENTRE
    c = (x * scale, y * scale, z + shift + lift)
    if centre is not None:
        c = vector(tuple(centre), "centre", 3, -MAX_LENGTH, MAX_LENGTH, unit="m")  # type: ignore[assignment]
    d = (
        SQUARE_HALF_SIDE * scale
        if size is None
        else real(size, "size", 0.0, MAX_LENGTH, low_open=True, unit="m")
    )
    return c, d


@dataclass(frozen=True)
class Move:
    """An elementary movement and the stop after it.

    Attributes:
        start: ``[x, y, z, theta]`` at the start [m, m, m, rad].
        end: ``[x, y, z, theta]`` at the end.
        T: duration [s] (the ``T_vert`` of the move).
        rise: height of the vertical rise ``h_t`` [m].
        stop: stop time after the move [s].
        payload: payload mass during the move and its stop [kg], ``None``
            for the robot's own ``m_p``.
    """

    start: tuple[float, float, float, float]
    end: tuple[float, float, float, float]
    T: float
    rise: float = RISE
    stop: float = 0.0
    payload: float | None = None

    def __post_init__(self) -> None:
        for end in ("start", "end"):
            point = getattr(self, end)
            if not isinstance(point, tuple) or len(point) != 4:
                raise ParameterError(
                    f"{end} must be a tuple (x, y, z, theta) [m, m, m, rad], got {shown(point)}"
                )
            for axis, value in zip("xyz", point[:3], strict=False):
                real(value, f"{end} {axis}", -MAX_LENGTH, MAX_LENGTH, unit="m")
            real(point[3], f"{end} theta (radians, not degrees)", -MAX_ANGLE, MAX_ANGLE, unit="rad")
        real(self.T, "T", 0.0, low_open=True, unit="s")
        real(self.rise, "rise", 0.0, unit="m")
        real(self.stop, "stop", 0.0, unit="s")
        if self.payload is not None:
            real(self.payload, "payload", 0.0, unit="kg")


@dataclass(frozen=True)
class Trajectory:
    """A sampled task: time, Cartesian and joint motion, payload per sample.

    Attributes:
        t: time [s], (N,), non-decreasing: segment boundaries appear twice
            (left and right limits, see :func:`sample`).
        x, xd, xdd: Cartesian ``[x, y, z, theta]`` and its derivatives, (N, 4).
        theta, theta_d, theta_dd: joint angles [rad], velocities [rad/s], accelerations [rad/s^2], (N, 4).
        payload: payload mass [kg], (N,).
        phase: index of the move each sample belongs to (its stop included), (N,).
        moving: whether the sample is inside a move (not a stop), (N,).
        label: a name for plots.
    """

    t: np.ndarray
    x: np.ndarray
    xd: np.ndarray
    xdd: np.ndarray
    theta: np.ndarray
    theta_d: np.ndarray
    theta_dd: np.ndarray
    payload: np.ndarray
    phase: np.ndarray
    moving: np.ndarray
    label: str = ""

    @property
    def duration(self) -> float:
        """Cycle time [s]."""
        return float(self.t[-1] - self.t[0])

    @property
    def dt(self) -> float:
        """Largest sampling step [s] (segments are sampled at about the requested step)."""
        return float(np.diff(self.t).max())

    def with_payload_schedule(self, times: Sequence[float], masses: Sequence[float]) -> Trajectory:
        """A copy whose payload becomes ``masses[k]`` [kg] from ``times[k]`` [s] on.

        Raises:
            ParameterError: a change is not at an instant of rest (end-effector
                speed above :data:`REST_TOL` at the nearest sample).
        """
        if len(times) != len(masses):
            raise ParameterError(f"times and masses differ in length: {len(times)} != {len(masses)}")
        payload = self.payload.copy()
        for when, mass in sorted(zip(times, masses, strict=True)):
            i = int(np.argmin(np.abs(self.t - when)))
            while i + 1 < len(self.t) and self.t[i + 1] == self.t[i]:
                i += 1  # at a segment boundary, change from the right limit on
            speed = float(np.linalg.norm(self.xd[i, :3]))
            if speed > REST_TOL:
                raise ParameterError(
                    f"payload change at t = {when:.6g} s: the end effector moves at {speed:.6g} m/s there; "
                    "payloads change only at rest (the ends of moves or stop phases)"
                )
            real(mass, "payload", 0.0, unit="kg")
            payload[i:] = mass
        return replace(self, payload=payload)


def _as_list(value: float | Sequence[float], n: int, name: str) -> list[float]:
    if isinstance(value, numbers.Real) or np.ndim(value) == 0:
        return [real(value, name)] * n
    values = [real(v, name) for v in np.ravel(np.asarray(value, dtype=object))]
    if len(values) != n:
        raise ParameterError(f"{name} needs 1 or {n} values, got {len(values)}")
    return values


def _payloads(value: float | Sequence[float] | None, n: int) -> list[float | None]:
    if value is None:
        return [None] * n
    return list(_as_list(value, n, "payload"))


def square_task(
    T_vert: float | Sequence[float] = 1.0,
    T_stop: float | Sequence[float] = 0.0,
    payload: float | Sequence[float] | None = None,
    d: float | None = None,
    centre: tuple[float, float, float] | None = None,
    rise: float = RISE,
    params: RobotParams | None = None,
) -> list[Move]:
    """The square trajectory S of Fig. 7: A1 -> A2 -> A3 -> A4 -> A1.

    Args:
        T_vert: duration of each move [s], one value or four (Fig. 20b).
        T_stop: stop after each move [s], one value or four.
        payload: payload during each move [kg], one value or four (Section 10); ``None`` keeps ``m_p``.
        d: half side of the square [m]; ``None``: :func:`task_frame` of ``params``.
        centre: the centre C ``(xC, yC, zC)`` [m], ``zC`` the height of the vertices; ``None``:
            :func:`task_frame` of ``params``.
        rise: the vertical rise ``h_t`` [m].
        params: the robot the square is placed for (default: the paper's, whose C and d are
            :data:`CENTRE` and :data:`SQUARE_HALF_SIDE`); :class:`~rr4rr_pin.tasks.spec.TaskSpec`
            passes it, so ``"S"`` is one square per robot everywhere.
    """
    (xc, yc, zc), d = task_frame(params, centre, d, rise)
    corners = [(xc + d, yc + d), (xc - d, yc + d), (xc - d, yc - d), (xc + d, yc - d)]
    points = [(x, y, zc, 0.0) for x, y in corners]
    return waypoint_task([*points, points[0]], T_vert, T_stop, payload, rise)


def radial_task(
    T_vert: float = 1.0,
    T_stop: float = 0.0,
    payload: float | Sequence[float] | None = None,
    d: float | None = None,
    centre: tuple[float, float, float] | None = None,
    rise: float = RISE,
    directions: int = RADIAL_DIRECTIONS,
    params: RobotParams | None = None,
) -> list[Move]:
    """The radial trajectory R of Fig. 13: C -> B_i -> C in ``directions`` equally spaced directions.

    Each movement C B_i C lasts ``2 T_vert`` with two vertical rises; the stop
    ``T_stop`` follows the return to C.

    Args:
        T_vert: duration of each move [s].
        T_stop: stop after each return to C [s].
        payload: payload [kg], one value or one per move (``2 directions``); ``None`` keeps ``m_p``.
        d: radius of the star [m]; ``None``: :func:`task_frame` of ``params``.
        centre: the centre C [m]; ``None``: :func:`task_frame` of ``params``.
        rise: the vertical rise ``h_t`` [m].
        directions: number of directions B_i, >= 1.
        params: the robot the star is placed for (default: the paper's).
    """
    integer(directions, "directions", 1)
    T_vert, T_stop = real(T_vert, "T_vert"), real(T_stop, "T_stop")
    masses = _payloads(payload, 2 * directions)
    (xc, yc, zc), d = task_frame(params, centre, d, rise)
    c = (xc, yc, zc, 0.0)
    moves = []
    for i in range(directions):
        phi = 2 * math.pi * i / directions
        b = (xc + d * math.cos(phi), yc + d * math.sin(phi), zc, 0.0)
        moves.append(Move(c, b, T_vert, rise, 0.0, masses[2 * i]))
        moves.append(Move(b, c, T_vert, rise, T_stop, masses[2 * i + 1]))
    return moves


def waypoint_task(
    points: Sequence[Sequence[float]],
    T_vert: float | Sequence[float] = 1.0,
    T_stop: float | Sequence[float] = 0.0,
    payload: float | Sequence[float] | None = None,
    rise: float = RISE,
) -> list[Move]:
    """Moves through user waypoints ``[x, y, z, theta]`` (or ``[x, y, z]``) with the law of the module.

    Args:
        points: K >= 2 waypoints [m, m, m, rad].
        T_vert: duration of each move [s], one value or K - 1.
        T_stop: stop after each move [s], one value or K - 1.
        payload: payload during each move [kg], one value or K - 1; ``None`` keeps ``m_p``.
        rise: vertical rise of each move [m].
    """
    try:
        arr = np.asarray(points, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(f"points must be K rows [x, y, z] or [x, y, z, theta], got {points!r}") from None
    if arr.ndim != 2 or arr.shape[1] not in (3, 4):
        raise ParameterError(
            f"points must have shape (K, 3) or (K, 4) [m, m, m, rad], got {np.shape(points)}"
        )
    if not np.all(np.isfinite(arr)):
        raise ParameterError(f"points must be finite, got {arr.tolist()}")
    pts = [tuple(float(v) for v in (list(p) + [0.0])[:4]) for p in arr]
    if len(pts) < 2:
        raise ParameterError(f"a task needs at least 2 waypoints, got {len(pts)}")
    n = len(pts) - 1
    durations, stops, masses = (
        _as_list(T_vert, n, "T_vert"),
        _as_list(T_stop, n, "T_stop"),
        _payloads(payload, n),
    )
    return [
        Move(pts[i], pts[i + 1], durations[i], rise, stops[i], masses[i])  # type: ignore[arg-type]
        for i in range(n)
    ]


def check_reachable(params: RobotParams, moves: Sequence[Move], elbow: int = 1) -> None:
    """Reject unreachable waypoints (and rises) before anything is computed.

    Raises:
        UnreachableError: naming the waypoint (or the move's highest point) and why.
    """
    points = [moves[0].start] + [m.end for m in moves]
    tops = [np.add(np.add(m.start, m.end) / 2, (0, 0, m.rise, 0)) for m in moves]
    try:  # one batched solve; only on failure look for the culprit
        ik(params, np.array(points + tops, dtype=float), elbow=elbow)
        return
    except (UnreachableError, JointLimitError):
        pass
    for i, point in enumerate(points):
        _reach(params, point, elbow, f"waypoint {i} {list(point[:3])}")
    for i, top in enumerate(tops):
        _reach(params, tuple(top), elbow, f"the top of move {i} {top[:3].round(6).tolist()}")


def _reach(params: RobotParams, point: tuple[float, ...] | ArrayLike, elbow: int, what: str) -> None:
    try:
        ik(params, np.asarray(point, dtype=float), elbow=elbow)
    except (UnreachableError, JointLimitError) as err:
        raise UnreachableError(f"{what} is unreachable: {err}") from None


def _steps(duration: float, dt: float) -> float:
    """Steps of one segment (a float: a huge duration gives ``inf``, not an OverflowError)."""
    with np.errstate(over="ignore"):
        return max(float(np.rint(np.float64(duration) / dt)), 1.0)


def sample_count(moves: Sequence[Move], dt: float) -> float:
    """Number of samples :func:`sample` gives a task at step ``dt`` [s], before sampling it."""
    return sum(_steps(m.T, dt) + 1 + (_steps(m.stop, dt) + 1 if m.stop else 0.0) for m in moves)


def check_step(
    moves: Sequence[Move], dt: float, max_samples: int = MAX_SAMPLES, names: Mapping[str, str] | None = None
) -> None:
    """Refuse a step that does not resolve every move, or a task above ``max_samples`` samples.

    Args:
        moves: the task.
        dt: the time step [s].
        max_samples: the most samples allowed.
        names: what to call ``dt`` and ``max_samples`` in a message (the command line passes
            ``{"dt": "--dt", "max_samples": "--max-samples", "T_vert": "--t-vert"}``).

    Raises:
        ParameterError: ``dt`` not finite and > 0, fewer than :data:`MIN_STEPS_PER_MOVE`
            steps in a move, or more than ``max_samples`` samples (the estimate in the message).
    """
    step, limit, period = (dict(names or {}).get(k, k) for k in ("dt", "max_samples", "T_vert"))
    real(dt, step, 0.0, low_open=True, unit="s")
    shortest = min(m.T for m in moves)
    if shortest / dt < MIN_STEPS_PER_MOVE:
        raise ParameterError(
            f"{step} = {dt!r} s resolves the shortest move ({period} = {shortest:g} s) in "
            f"{shortest / dt:.3g} steps; at least {MIN_STEPS_PER_MOVE} are needed "
            f"({step} <= {shortest / MIN_STEPS_PER_MOVE:.3g} s)"
        )
    count = sample_count(moves, dt)
    if count > max_samples:
        raise ParameterError(
            f"the task ({sum(m.T + m.stop for m in moves):.6g} s) at {step} = {dt!r} s has {count:.3g} "
            f"samples, above {limit} = {max_samples}; raise {limit} or {step}"
        )


@expects(params=RobotParams)
def check_task(
    params: RobotParams, moves: Sequence[Move], dt: float, elbow: int = 1, max_samples: int = MAX_SAMPLES
) -> None:
    """The checks of :func:`sample` before anything is computed (its arguments and errors)."""
    if isinstance(moves, (str, bytes)) or not isinstance(moves, Sequence) or not moves:
        raise ParameterError(f"a task needs at least one move: a list of Move, got {shown(moves)}")
    if not all(isinstance(m, Move) for m in moves):
        raise ParameterError(f"moves must be Move objects, got {[type(m).__name__ for m in moves]}")
    check_elbow(elbow)
    check_step(moves, dt, max_samples)
    check_reachable(params, moves, elbow)


def sample(
    params: RobotParams,
    moves: Sequence[Move],
    dt: float = 1e-3,
    elbow: int = 1,
    label: str = "",
    max_samples: int = MAX_SAMPLES,
    fused: bool = True,
    use_numba: bool | None = None,
) -> Trajectory:
    """Sample a task over one cycle at a step close to ``dt`` [s].

    Every segment (a move, or the stop after it) is sampled on its own closed
    interval, so the instants where the acceleration jumps (the ends of
    moves) appear twice, with the left and the right limit: integrals over the
    cycle (ICE) then see no spurious trapezoid across a jump.

    Args:
        params: robot parameters (kinematics; ``m_p`` for moves without payload).
        moves: the task.
        dt: time step [s]; each segment gets ``round(length / dt)`` steps.
        elbow: IK branch, +1 or -1 (Eq. 2).
        label: a name for the trajectory.
        max_samples: the most samples allowed (:data:`MAX_SAMPLES`), checked before sampling.
        fused: the fused kernel of :mod:`rr4rr_pin.tasks.sampling` (the same computation, several
            times faster); ``False`` runs the reference: :func:`~rr4rr_pin.robot.kinematics.ik`,
            :func:`~rr4rr_pin.robot.kinematics.solve_jacobian` and
            :func:`~rr4rr_pin.robot.kinematics.jacobian_derivative` on all samples.
        use_numba: the fused kernel compiled (``True``), in numpy (``False``), or either (``None``:
            :func:`rr4rr_pin.jit.choice`, compiled from :data:`rr4rr_pin.jit.STARTUP_SAMPLES` samples
            on, where it repays numba's start-up; the same bits either way, ``tests/test_sampling.py``).

    Raises:
        UnreachableError: a waypoint or a point of the path is out of reach.
        ParameterError: a bad step (see :func:`check_step`), elbow or move.
        ImportError: ``use_numba=True`` without numba.
    """
    check_task(params, moves, dt, elbow, max_samples)
    return sample_windows(params, moves, list(segments(moves, dt)), elbow, label, fused, use_numba)


@dataclass(frozen=True)
class Window:
    """Samples ``lo`` to ``hi - 1`` of one segment of a task: a move, or the stop after it.

    A segment of duration ``D`` is sampled on its own closed grid of ``steps + 1``
    samples, ``np.linspace(0, D, steps + 1)``; a window holds consecutive
    samples of that grid, the same floats at the same indices (:meth:`times`),
    so a long move cut into windows that share their boundary samples
    (:meth:`split`) is sampled exactly as whole. :func:`segments` gives the
    whole segments of a task.

    Attributes:
        move: the move's index in the task.
        moving: the move itself (``True``) or the stop after it (``False``).
        duration: the segment's duration ``D`` [s].
        steps: the steps of its grid.
        lo: the window's first sample.
        hi: one past its last sample.
    """

    move: int
    moving: bool
    duration: float
    steps: int
    lo: int
    hi: int

    @property
    def closes(self) -> bool:
        """Whether the window holds the segment's last sample (its end instant)."""
        return self.hi == self.steps + 1

    def times(self) -> np.ndarray:
        """The window's local times [s], ``np.linspace(0, D, steps + 1)[lo:hi]`` computed on the window alone.

        numpy's formula: sample ``i`` is ``i (D / steps)`` (``i / steps D`` where the
        step underflows), the last exactly ``D``; ``tests/test_sampling.py``
        holds it to ``np.linspace`` bit for bit.
        """
        index = np.arange(self.lo, self.hi, dtype=float)
        step = self.duration / self.steps
        grid = index * step if step != 0.0 else index / self.steps * self.duration
        if self.closes:
            grid[-1] = self.duration
        return grid

    def split(self, size: int) -> list[Window]:
        """Windows of at most ``max(size, 2)`` samples that cover this one, sharing their boundary samples.

        Each window's first sample is the last of the one before: the trapezoids
        of an integral over the windows add up to those over the whole.
        """
        step = max(size - 1, 1)
        return [
            replace(self, lo=lo, hi=min(lo + step + 1, self.hi)) for lo in range(self.lo, self.hi - 1, step)
        ]


def segments(moves: Sequence[Move], dt: float) -> Iterator[Window]:
    """The whole segments of a task in order, each move and the stop after it (if any), as windows."""
    for k, m in enumerate(moves):
        for duration, moving in ((m.T, True), (m.stop, False)):
            if duration != 0.0:
                steps = int(_steps(duration, dt))
                yield Window(k, moving, duration, steps, 0, steps + 1)


def sample_windows(
    params: RobotParams,
    moves: Sequence[Move],
    windows: Sequence[Window],
    elbow: int = 1,
    label: str = "",
    fused: bool = True,
    use_numba: bool | None = None,
) -> Trajectory:
    """Sample consecutive windows of a task's segments: the samples of :func:`sample` at their indices.

    The sampler of :func:`sample` (all the segments, whole) and of
    :func:`~rr4rr_pin.tasks.stream.simulate_stream` (a chunk of a long task).
    Time starts at the start of the first window's segment (its grid's 0, not
    its first sample); ``phase`` numbers the moves of ``moves``, so a chunk
    keeps the task's numbering. The task is checked by the caller
    (:func:`check_task`); the arguments are those of :func:`sample`.

    Args:
        params: robot parameters.
        moves: the whole task.
        windows: consecutive windows of :func:`segments` of ``moves`` (or of their :meth:`Window.split`).
        elbow: IK branch, +1 or -1 (Eq. 2).
        label: a name for the trajectory.
        fused: as in :func:`sample`.
        use_numba: as in :func:`sample`.
    """
    first = windows[0].move
    task = moves[first : windows[-1].move + 1]
    placed = _placed(windows)
    lengths = [len(grid) for _, _, _, grid in placed]
    t = np.repeat([start for _, _, start, _ in placed], lengths) + np.concatenate([g for *_, g in placed])
    phase = np.repeat([k for k, _, _, _ in placed], lengths)
    moving = np.repeat([is_move for _, is_move, _, _ in placed], lengths)
    if use_numba is None:
        use_numba = choice(len(t))
    motion = _fused_motion(params, task, placed, phase, elbow, use_numba) if fused else None
    if motion is None:  # the reference, or a point the fused kernel leaves to the reference's errors
        motion = _reference_motion(params, task, placed, phase, moving, elbow)
    payloads = np.array([params.m_p if m.payload is None else m.payload for m in task])[phase]
    return Trajectory(t, *motion, payloads, phase + first if first else phase, moving, label)


Segment = tuple[int, bool, float, np.ndarray]


def _placed(windows: Sequence[Window]) -> list[Segment]:
    """``(move from the first window's, is_move, start [s], local time grid [s])`` of each window."""
    placed: list[Segment] = []
    grids: dict[tuple[float, int, int], np.ndarray] = {}  # equal windows share their (read-only) grid
    start, first = 0.0, windows[0].move
    for w in windows:
        key = (w.duration, w.lo, w.hi)
        if key not in grids:
            grids[key] = w.times()
            grids[key].flags.writeable = False
        placed.append((w.move - first, w.moving, start, grids[key]))
        start += w.duration
    return placed


def _tables(moves: Sequence[Move]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Each move's ``T`` [s], start and end minus start [m, m, m, rad] (K, 4), rise [m]."""
    a = np.array([m.start for m in moves], dtype=float)
    delta = np.array([m.end for m in moves], dtype=float) - a
    return np.array([m.T for m in moves]), a, delta, np.array([m.rise for m in moves], dtype=float)


def _reference_motion(
    params: RobotParams,
    moves: Sequence[Move],
    segments: list[Segment],
    phase: np.ndarray,
    moving: np.ndarray,
    elbow: int,
) -> Motion:
    """``x, xd, xdd, theta, theta_d, theta_dd`` by the law on every sample, IK and Eq. (3)."""
    periods, a, delta, rise = _tables(moves)
    tau = np.concatenate([g if is_move else np.full(len(g), moves[k].T) for k, is_move, _, g in segments])
    period = periods[phase]
    x, xd, xdd = cartesian(a[phase], delta[phase], rise[phase], profile(tau / period, period, moving))
    try:
        theta = ik(params, x, elbow=elbow)
    except (UnreachableError, JointLimitError) as err:
        raise UnreachableError(f"the path leaves the workspace: {err}") from None
    theta_d = solve_jacobian(params, theta, xd)
    jd = jacobian_derivative(params, theta, theta_d)
    theta_dd = solve_jacobian(params, theta, xdd - np.einsum("nij,nj->ni", jd, theta_d))
    return x, xd, xdd, theta, theta_d, theta_dd


def _fused_motion(
    params: RobotParams,
    moves: Sequence[Move],
    segments: list[Segment],
    phase: np.ndarray,
    elbow: int,
    use_numba: bool | None,
) -> Motion | None:
    """The motion by :func:`~rr4rr_pin.tasks.sampling.joint_motion`: the law once per distinct move grid.

    Row 0 of the law is a stop (``s = T / T = 1``, at rest); the heights (and
    ``theta3``) once per distinct grid, start height, height change and rise.
    """
    periods, a, delta, rise = _tables(moves)
    grids: dict[tuple[float, float, int], int] = {}
    heights: dict[tuple[int, float, float, float], int] = {}
    s, period, moving = [np.ones(1)], [np.ones(1)], [np.zeros(1, dtype=bool)]
    vertical_law, vertical_move, table = [], [], []
    count, vertical_count = 1, 0
    for k, is_move, _, grid in segments:
        n = len(grid)
        base, width = 0, 1
        if is_move:
            key = (moves[k].T, float(grid[0]), n)  # a window of a grid: its first time and length
            if key not in grids:
                grids[key] = count
                s.append(grid / periods[k])
                period.append(np.full(n, periods[k]))
                moving.append(np.ones(n, dtype=bool))
                count += n
            base, width = grids[key], n
        height = (base, float(a[k, 2]), float(delta[k, 2]), float(rise[k]))
        if height not in heights:
            heights[height] = vertical_count
            vertical_law.append(np.arange(base, base + width))
            vertical_move.append(np.full(width, k))
            vertical_count += width
        table.append((n, base, heights[height], int(is_move)))
    law = profile(np.concatenate(s), np.concatenate(period), np.concatenate(moving))
    rows, at = sample_rows(np.array(table, dtype=np.int64), use_numba)
    vertical = (np.concatenate(vertical_law), np.concatenate(vertical_move), at)
    return joint_motion(params, a, delta, rise, law, rows, phase, vertical, elbow, use_numba)
