"""rr4rr_pin: dynamics, elastic balancing and natural motion of the RR-4R-R robot on Pinocchio.

Reference: L. Bruzzone, M. Verotti, P. Fanghella, "Dynamic model and
performance assessment of the natural motion of a SCARA-like manipulator in
pick-and-place tasks". Corrections to printed equations: ``docs/errata.md``.

The layout (``docs/design.md``): :mod:`~rr4rr_pin.chain` (any closed chain:
URDF plus loop description), :mod:`~rr4rr_pin.robot` (the RR-4R-R and its
closed forms), :mod:`~rr4rr_pin.balancing` (the devices, their registry, the
natural motion), :mod:`~rr4rr_pin.tasks` (trajectories, simulation, metrics),
:mod:`~rr4rr_pin.maps` (design maps), :mod:`~rr4rr_pin.design` (task-optimal
springs, down to a coil spring to order), :mod:`~rr4rr_pin.paper` (the
reproduction) and :mod:`~rr4rr_pin.app` (command line, config, viewer).
"""

from importlib.metadata import PackageNotFoundError, version

from .app.config import Config, load_config, load_params
from .balancing import (
    DEVICES,
    PAPER_ATTACHMENT,
    Attachment,
    Balancing,
    DeviceEntry,
    ExactBalancing,
    LinearSpring,
    TorsionalSpring,
    WithoutBalancing,
    make_device,
)
from .balancing.natural_motion import (
    FreeResponse,
    LockedFourBar,
    free_vibration,
    natural_period,
    period_vs_payload,
    static_equilibrium,
)
from .chain import ClosedChain, ForceElement, JointCouple, LoopConstraint, LoopDescription, PointToPointSpring
from .design import (
    SpringDesign,
    TaskMix,
    TaskSpec,
    design_spring,
    load_mix,
    optimize_ls,
    optimize_ts,
    order_spring,
    size_spring,
)
from .drives import (
    Drive,
    Driver,
    Drivetrain,
    Friction,
    LineYear,
    Motor,
    drive_cycle,
    drive_task,
    example_catalogue,
    example_drivetrain,
    load_catalogue,
    load_drivetrain,
    select_motor,
    size_axes,
    with_drives,
)
from .errors import JointLimitError, ParameterError, Rr4rrError, ShapeError, UnreachableError
from .maps import grid_from_step, load, save, sweep
from .robot import (
    NearSingularWarning,
    Robot,
    RobotParams,
    Workspace,
    constants,
    fk,
    gravity_torque,
    ik,
    jacobian,
    rr4rr_workspace,
    scara_workspace,
    tau3_simplified,
    torques,
    urdf_text,
    vertical_range,
    vertical_section,
    workspace_volume,
)
from .robot.links import UniformBar
from .scara import BallScrew, Scara, ScaraParams, VerticalSpring, scara_run
from .tasks import (
    METRICS,
    Metric,
    Move,
    TaskResult,
    Trajectory,
    change_pct,
    ice,
    percent_of,
    radial_task,
    sample,
    simulate,
    square_task,
    tau3_max,
    waypoint_task,
)

try:
    __version__ = version("rr4rr_pin")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"


def __getattr__(name: str) -> object:
    """The viewer, imported on first use (it starts nothing until a :class:`RobotViewer` is made)."""
    if name in ("RobotViewer", "write_html"):
        from .app import viz

        return getattr(viz, name)
    raise AttributeError(f"module 'rr4rr_pin' has no attribute {name!r}")


__all__ = [
    "size_spring",
    "order_spring",
    "optimize_ts",
    "optimize_ls",
    "load_mix",
    "design_spring",
    "TaskSpec",
    "TaskMix",
    "SpringDesign",
    "DEVICES",
    "METRICS",
    "PAPER_ATTACHMENT",
    "Attachment",
    "Balancing",
    "BallScrew",
    "ClosedChain",
    "Config",
    "DeviceEntry",
    "Drive",
    "Driver",
    "Drivetrain",
    "ExactBalancing",
    "ForceElement",
    "FreeResponse",
    "Friction",
    "JointCouple",
    "JointLimitError",
    "LineYear",
    "LinearSpring",
    "LockedFourBar",
    "LoopConstraint",
    "LoopDescription",
    "Metric",
    "Motor",
    "Move",
    "NearSingularWarning",
    "ParameterError",
    "PointToPointSpring",
    "Robot",
    "RobotParams",
    "RobotViewer",
    "Rr4rrError",
    "Scara",
    "ScaraParams",
    "ShapeError",
    "TaskResult",
    "TorsionalSpring",
    "Trajectory",
    "UniformBar",
    "UnreachableError",
    "VerticalSpring",
    "WithoutBalancing",
    "Workspace",
    "__version__",
    "change_pct",
    "constants",
    "drive_cycle",
    "drive_task",
    "example_catalogue",
    "example_drivetrain",
    "fk",
    "free_vibration",
    "gravity_torque",
    "grid_from_step",
    "ice",
    "ik",
    "jacobian",
    "load",
    "load_catalogue",
    "load_config",
    "load_drivetrain",
    "load_params",
    "make_device",
    "natural_period",
    "percent_of",
    "period_vs_payload",
    "radial_task",
    "rr4rr_workspace",
    "sample",
    "save",
    "scara_run",
    "scara_workspace",
    "select_motor",
    "simulate",
    "size_axes",
    "square_task",
    "static_equilibrium",
    "sweep",
    "tau3_max",
    "tau3_simplified",
    "torques",
    "urdf_text",
    "vertical_range",
    "vertical_section",
    "waypoint_task",
    "with_drives",
    "workspace_volume",
    "write_html",
]
