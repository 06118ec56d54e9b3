"""Task-optimal spring design: task mixes, objectives, optimal TS and LS, a coil spring to order.

* :mod:`~rr4rr_pin.design.mix`: the weighted tasks a spring is chosen for (TOML/YAML or Python);
* :mod:`~rr4rr_pin.design.objectives`: ICE, tau3,max, weighted sums, any registered metric;
* :mod:`~rr4rr_pin.design.torsional`: the optimal torsional spring, grid-certified;
"""

from .mix import TaskDynamics, TaskMix, TaskSpec, load_mix
from .objectives import MixEvaluator, Objective, objective
from .result import SpringDesign
from .torsional import TSBounds, optimize_ts

__all__ = [
    "MixEvaluator",
    "Objective",
    "SpringDesign",
    "TSBounds",
    "TaskDynamics",
    "TaskMix",
    "TaskSpec",
    "load_mix",
    "objective",
    "optimize_ts",
]
