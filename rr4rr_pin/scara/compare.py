"""The conventional SCARA against the RR-4R-R on the same task: energy per cycle versus T_vert.

Both robots run the same Cartesian task with the same J1, J2, J4 drives (the
example drivetrain, ILLUSTRATIVE values); J3 is the RR-4R-R's direct-drive
torque motor or the SCARA's ball screw (:data:`EXAMPLE_SCREW`, ILLUSTRATIVE).
Each J3 gets the smallest motor of the catalogue that passes the sizing check
on that task (a rotor changes the dynamics, so each candidate re-runs it), or
the passing motor of least energy (``criterion="energy"``); a ``NaN`` means
no motor of the catalogue passes.

Labels: ``SCARA`` (no spring), ``SCARA CB`` (ideal constant-force
counterbalance), ``SCARA NB`` (counterbalance spring tuned to ``T_n = T_vert``),
``EB``, ``TS``, ``LS`` (the RR-4R-R's devices; TS, LS tuned to ``T_n = T_vert``).

A motor changes a robot only by its rotor's armature, so each robot's task is
solved once per ``T_vert`` (:class:`~rr4rr_pin.drives.task.LinkDynamics`,
:class:`~rr4rr_pin.scara.task.ScaraTask`: the same operations as
:func:`~rr4rr_pin.drives.drive_task` and :func:`~rr4rr_pin.scara.scara_run`) and
every candidate motor and spring is run on it, once for all the criteria
(:func:`comparisons`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..balancing.base import Balancing
from ..balancing.exact import ExactBalancing
from ..balancing.linear import LinearSpring
from ..balancing.torsional import TorsionalSpring
from ..drives.catalogue import Catalogue, example_catalogue
from ..drives.drivetrain import Drivetrain, example_drivetrain
from ..drives.drivetrain import with_drives as rr_with
from ..drives.friction import Friction
from ..drives.motor import Motor
from ..drives.sizing import AxisSizing, size_axes
from ..drives.task import LinkDynamics
from ..errors import ParameterError
from ..maps.cell import task_trajectory
from ..robot.params import RobotParams
from ..tasks.trajectories import Trajectory
from .ballscrew import BallScrew
from .params import ScaraParams, with_drives
from .spring import VerticalSpring
from .task import ScaraTask

#: An example ball screw of the vertical axis: ILLUSTRATIVE values (20 mm lead, 90 % efficiency,
#: screw inertia of a 16 mm x 0.4 m steel screw, guide and spline friction 5 N + 10 N s/m).
EXAMPLE_SCREW = BallScrew(lead=0.02, efficiency=0.9, screw_inertia=1.5e-5, friction=Friction(5.0, 10.0))
#: The J3 motor of the SCARA when no selection is made (from the example catalogue).
EXAMPLE_SCARA_MOTOR = "SV-0.6"

LABELS = ("SCARA", "SCARA CB", "SCARA NB", "EB", "TS", "LS", "TS opt")
SCARA_SPRINGS: dict[str, Callable[[ScaraParams, float], VerticalSpring | None]] = {
    "SCARA": lambda sp, tv: None,
    "SCARA CB": lambda sp, tv: VerticalSpring.counterbalance(sp),
    "SCARA NB": lambda sp, tv: VerticalSpring.tuned(sp, tv),
}
RR_DEVICES: dict[str, Callable[[RobotParams, float], Balancing]] = {
    "EB": lambda p, tv: ExactBalancing(),
    "TS": lambda p, tv: TorsionalSpring.tuned(p, tv),
    "LS": lambda p, tv: LinearSpring.tuned(p, tv),
}


def _optimal_ts(
    params: RobotParams, trajectory: str, stop_ratio: float, dt: float
) -> Callable[[RobotParams, float], Balancing]:
    """The task-optimal torsional spring for ICE (:func:`rr4rr_pin.design.design_spring`), once per T_vert.

    The spring is designed on the robot without rotors (the designer's robot) and then driven
    like the tuned ones; its objective is ICE (Eq. 48), not the drive energy.
    """
    from ..design import TaskMix, TaskSpec, design_spring
    from ..robot.model import Robot

    robot = Robot(params)
    cache: dict[float, Balancing] = {}

    def make(_with_rotors: RobotParams, t_vert: float) -> Balancing:
        if t_vert not in cache:
            mix = TaskMix((TaskSpec(trajectory, T_vert=t_vert, T_stop=stop_ratio * t_vert),), dt=dt)
            cache[t_vert] = design_spring(mix, "ts", "ice", robot=robot).device
        return cache[t_vert]

    return make


def scara_drivetrain(screw: BallScrew = EXAMPLE_SCREW, motor: Motor | None = None) -> Drivetrain:
    """The example J1, J2, J4 drives with the ball-screw J3 (motor: :data:`EXAMPLE_SCARA_MOTOR`)."""
    m = motor if motor is not None else example_catalogue()[EXAMPLE_SCARA_MOTOR]
    return example_drivetrain().with_drive(2, screw.drive(m))


def task_of(params: RobotParams, trajectory: str, T_vert: float, stop_ratio: float, dt: float) -> Trajectory:
    """Task S or R at ``T_vert`` [s] with stops ``stop_ratio T_vert``, sampled at ``dt`` [s].

    The maps' scenario (:func:`rr4rr_pin.maps.cell.task_trajectory`), in this module's argument order.
    """
    return task_trajectory(params, trajectory, stop_ratio, T_vert, dt)


def scara_check(
    sp: ScaraParams,
    task: Trajectory,
    screw: BallScrew,
    spring: Callable[[ScaraParams], VerticalSpring | None],
) -> Callable[[Motor], AxisSizing]:
    """The sizing of the SCARA's J3 with a candidate motor on the screw (spring tuned with its rotor)."""
    shared: list[ScaraTask] = []  # the task on the SCARA, solved at the first check

    def check(motor: Motor) -> AxisSizing:
        if not shared:
            shared.append(ScaraTask(sp, task))
        dt = scara_drivetrain(screw, motor)
        run = shared[0].run(dt, spring(with_drives(sp, dt)))
        return size_axes(run.cycle, dt)[2]

    return check


@dataclass(frozen=True)
class Comparison:
    """Energy per cycle of the robots versus T_vert.

    Attributes:
        T_vert: the vertical periods [s], (M,).
        supply: ``{label: (M,)}`` energy from the supply per cycle [J] (NaN: no motor passes).
        motors: ``{label: [J3 motor name per T_vert]}``.
    """

    T_vert: np.ndarray
    supply: dict[str, np.ndarray]
    motors: dict[str, list[str]]


CRITERIA = ("smallest", "energy", "example")


def energy_vs_t_vert(
    T_vert: Sequence[float],
    params: RobotParams | None = None,
    scara: ScaraParams | None = None,
    screw: BallScrew = EXAMPLE_SCREW,
    trajectory: str = "S",
    stop_ratio: float = 0.2,
    dt: float = 2e-3,
    catalogue: Catalogue | None = None,
    criterion: str = "smallest",
) -> Comparison:
    """Energy per cycle [J] of the SCARA (three springs) and the RR-4R-R (EB, TS, LS) per T_vert.

    Args:
        T_vert: vertical periods [s].
        params: the RR-4R-R (default: the paper's).
        scara: the SCARA (default: built on ``params``).
        screw: the SCARA's ball screw.
        trajectory: ``"S"`` or ``"R"``.
        stop_ratio: stops as a fraction of ``T_vert``.
        dt: time step [s].
        catalogue: motors for J3 (default: the example catalogue, ILLUSTRATIVE).
        criterion: the J3 motor of each robot: ``"smallest"`` that passes the sizing
            check, the passing one of least ``"energy"``, or the ``"example"`` drives' own.
    """
    if criterion not in CRITERIA:
        raise ParameterError(f"criterion must be one of {CRITERIA}, got {criterion!r}")
    return comparisons(T_vert, params, scara, screw, trajectory, stop_ratio, dt, catalogue, (criterion,))[
        criterion
    ]


def comparisons(
    T_vert: Sequence[float],
    params: RobotParams | None = None,
    scara: ScaraParams | None = None,
    screw: BallScrew = EXAMPLE_SCREW,
    trajectory: str = "S",
    stop_ratio: float = 0.2,
    dt: float = 2e-3,
    catalogue: Catalogue | None = None,
    criteria: Sequence[str] = ("smallest", "energy"),
) -> dict[str, Comparison]:
    """:func:`energy_vs_t_vert` for each of ``criteria``, every robot, motor and T_vert run once.

    Returns:
        ``{criterion: Comparison}``, each equal to ``energy_vs_t_vert(..., criterion=criterion)``.
    """
    for criterion in criteria:
        if criterion not in CRITERIA:
            raise ParameterError(f"criterion must be one of {CRITERIA}, got {criterion!r}")
    p = params if params is not None else RobotParams()
    sp = scara if scara is not None else ScaraParams(p)
    cat = catalogue if catalogue is not None else example_catalogue()
    rr_dt = example_drivetrain()
    supply = {c: {label: np.full(len(T_vert), np.nan) for label in LABELS} for c in criteria}
    motors: dict[str, dict[str, list[str]]] = {c: {label: [] for label in LABELS} for c in criteria}
    devices = dict(RR_DEVICES) | {"TS opt": _optimal_ts(p, trajectory, stop_ratio, dt)}
    for i, tv in enumerate(T_vert):
        task = task_of(p, trajectory, float(tv), stop_ratio, dt)
        on_scara, on_rr = ScaraTask(sp, task), LinkDynamics(p, task)
        runs: dict[str, Callable[[Motor], tuple[AxisSizing, float]]] = {}
        for label, make_spring in SCARA_SPRINGS.items():

            def scara_eval(
                motor: Motor, f: Callable = make_spring, t: float = float(tv), on: ScaraTask = on_scara
            ) -> tuple[AxisSizing, float]:
                d = scara_drivetrain(screw, motor)
                run = on.run(d, f(with_drives(sp, d), t))
                return size_axes(run.cycle, d)[2], run.cycle.energy.supply

            runs[label] = _once(scara_eval)
        for label, make_device in devices.items():

            def rr_eval(
                motor: Motor, f: Callable = make_device, t: float = float(tv), on: LinkDynamics = on_rr
            ) -> tuple[AxisSizing, float]:
                d = rr_dt.with_drive(2, rr_dt.drives[2].with_motor(motor))
                cycle = on.drive_task(f(rr_with(p, d), t), d).cycle
                return size_axes(cycle, d)[2], cycle.energy.supply

            runs[label] = _once(rr_eval)
        for label, evaluate in runs.items():
            default = cat[EXAMPLE_SCARA_MOTOR] if label.startswith("SCARA") else rr_dt.drives[2].motor
            for criterion in criteria:
                motor, energy = _choose(cat, evaluate, criterion, default)
                motors[criterion][label].append(motor.name if motor is not None else "-")
                supply[criterion][label][i] = energy
    t_vert = np.asarray(T_vert, dtype=float)
    return {c: Comparison(t_vert.copy(), supply[c], motors[c]) for c in criteria}


def _once(
    evaluate: Callable[[Motor], tuple[AxisSizing, float]],
) -> Callable[[Motor], tuple[AxisSizing, float]]:
    """``evaluate`` run once per motor (the criteria of :func:`comparisons` share the runs)."""
    done: dict[Motor, tuple[AxisSizing, float]] = {}

    def run(motor: Motor) -> tuple[AxisSizing, float]:
        if motor not in done:
            done[motor] = evaluate(motor)
        return done[motor]

    return run


def _choose(
    catalogue: Catalogue,
    evaluate: Callable[[Motor], tuple[AxisSizing, float]],
    criterion: str,
    default: Motor,
) -> tuple[Motor | None, float]:
    """The J3 motor by ``criterion`` and its supply energy [J]; ``(None, nan)`` if none passes."""
    if criterion == "example":
        return default, evaluate(default)[1]
    best: tuple[Motor | None, float] = (None, float("nan"))
    for motor in catalogue.by_size():
        sizing, energy = evaluate(motor)
        if not sizing.passes:
            continue
        if criterion == "smallest":
            return motor, energy
        if best[0] is None or energy < best[1]:
            best = (motor, energy)
    return best


def screw_sensitivity(
    leads: Sequence[float],
    efficiencies: Sequence[float],
    T_vert: float = 0.8,
    scara: ScaraParams | None = None,
    counterbalance: bool = False,
    trajectory: str = "S",
    stop_ratio: float = 0.2,
    dt: float = 2e-3,
) -> np.ndarray:
    """The SCARA's energy per cycle [J] over screw leads [m] x efficiencies [-], (len(leads), len(eff)).

    The J3 motor is :data:`EXAMPLE_SCARA_MOTOR`; the screw inertia and friction are
    :data:`EXAMPLE_SCREW`'s; the back-drive efficiency follows ``2 - 1/eta``.
    """
    sp = scara if scara is not None else ScaraParams()
    task = ScaraTask(sp, task_of(sp.robot, trajectory, T_vert, stop_ratio, dt))
    out = np.empty((len(leads), len(efficiencies)))
    for i, lead in enumerate(leads):
        for j, eff in enumerate(efficiencies):
            screw = BallScrew(lead, eff, EXAMPLE_SCREW.screw_inertia, EXAMPLE_SCREW.friction)
            d = scara_drivetrain(screw)
            spring = VerticalSpring.counterbalance(sp) if counterbalance else None
            out[i, j] = task.run(d, spring).cycle.energy.supply
    return out


def assumptions(
    sp: ScaraParams | None = None, screw: BallScrew = EXAMPLE_SCREW
) -> list[tuple[str, str, str]]:
    """``(quantity, value, source)`` rows of the SCARA comparison, read from the objects used."""
    s = sp if sp is not None else ScaraParams()
    p = s.robot
    rr_dt = example_drivetrain()
    return [
        (
            "L0, L1 (lengths, L1 mass and inertia)",
            f"l0 {p.l0} m, l1 {p.l1} m, m1 {p.m1} kg",
            "RR-4R-R (Sec. 3, 6)",
        ),
        ("SCARA forearm", f"length l3 = {p.l3} m, one bar like L3: m3 {p.m3} kg", "Sec. 3; mass: assumption"),
        ("J2 housing at the elbow", f"m2 {p.m2} kg, IG2 {p.IG2} kg m^2", "RR-4R-R's L2 (assumption)"),
        (
            "tip housing (J3, J4 motors, nut)",
            f"m5 {p.m5} kg, IG5 {p.IG5} kg m^2",
            "RR-4R-R's L5 (assumption)",
        ),
        (
            "J3 motor position",
            "on the forearm tip, coaxial with the screw; never moves vertically",
            "assumption",
        ),
        ("quill", f"{s.m_quill} kg, {s.I_quill} kg m^2 (turns with J4)", "assumption"),
        ("end effector + payload", f"m6 = {p.m6} kg, IG6 {p.IG6} kg m^2", "RR-4R-R (Sec. 6)"),
        ("vertical stroke", f"q3 in [{s.stroke[0]:.4f}, {s.stroke[1]:.4f}] m", "Sec. 3: the RR-4R-R's"),
        (
            "ball screw",
            f"lead {screw.lead} m, eta {screw.efficiency}, back-drive {screw.back_efficiency:.3f}, "
            f"J_s {screw.screw_inertia} kg m^2",
            "ILLUSTRATIVE",
        ),
        (
            "vertical-axis friction",
            f"{screw.friction.coulomb} N + {screw.friction.viscous} N s/m",
            "ILLUSTRATIVE",
        ),
        (
            "J1, J2, J4 drives",
            ", ".join(d.motor.name for d in rr_dt.drives[:2]) + f", {rr_dt.drives[3].motor.name}",
            "example drivetrain, ILLUSTRATIVE",
        ),
        ("driver", f"{rr_dt.driver.mode}, regeneration {rr_dt.driver.efficiency}", "example drivetrain"),
        ("J3 motors", "smallest of the example catalogue that passes, per robot and T_vert", "selection"),
    ]
