"""Design maps over (T_n, T_vert): one cell's separated evaluation, the sweep over executors (Section 9)."""

from ..tasks.dynamics import BaseDynamics, DeviceColumns
from .cell import base_dynamics, scenario, task_trajectory, thresholds
from .grid import DEFAULT_GRID, INDEXES, STOP_RATIOS, grid_from_step
from .sweep import infeasible_summary, load, robot_params, save, sweep

__all__ = [
    "DEFAULT_GRID",
    "INDEXES",
    "STOP_RATIOS",
    "BaseDynamics",
    "DeviceColumns",
    "base_dynamics",
    "grid_from_step",
    "infeasible_summary",
    "load",
    "robot_params",
    "scenario",
    "save",
    "sweep",
    "task_trajectory",
    "thresholds",
]
