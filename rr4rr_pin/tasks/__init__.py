"""Pick-and-place tasks: trajectories, task simulation, indexes and metrics (Sections 6-10)."""

from .indexes import change_pct, ice, ice_integral, mechanical_power, percent_of, tau3_max
from .metrics import METRICS, Metric, metric, register_metric
from .simulate import TaskResult, simplified_tau3, simulate, simulate_devices
from .stream import TaskSummary, simulate_stream
from .trajectories import Move, Trajectory, radial_task, sample, square_task, waypoint_task

__all__ = [
    "METRICS",
    "Metric",
    "Move",
    "TaskResult",
    "TaskSummary",
    "Trajectory",
    "change_pct",
    "ice",
    "ice_integral",
    "mechanical_power",
    "metric",
    "percent_of",
    "radial_task",
    "register_metric",
    "sample",
    "simplified_tau3",
    "simulate",
    "simulate_devices",
    "simulate_stream",
    "square_task",
    "tau3_max",
    "waypoint_task",
]
