"""Type stub of :mod:`rr4rr_pin`: the public API, the one list :func:`lazy_loader.attach_stub` reads."""

from . import (
    app,
    balancing,
    chain,
    design,
    drives,
    errors,
    files,
    jit,
    maps,
    paper,
    robot,
    samples,
    scara,
    tasks,
    workers,
)
from .app.chain_viewer import ChainViewer
from .app.viz import RobotViewer, write_html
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
from .chain import (
    ChainMotion,
    ClosedChain,
    ForceElement,
    JointCouple,
    JointSpring,
    LoopConstraint,
    LoopDescription,
    PointToPointSpring,
)
from .design import (
    ElementDesign,
    SpringDesign,
    TaskMix,
    TaskSpec,
    design_spring,
    load_mix,
    optimize_element,
    optimize_ls,
    optimize_ts,
    order_spring,
    size_spring,
)
from .design_file import Config, DesignFile, load_config, load_design, load_params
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
from .tasks.simulate import simulate_devices

__version__: str
