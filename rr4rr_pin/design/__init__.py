"""Task-optimal spring design: task mixes, objectives, optimal TS and LS, a coil spring to order.

* :mod:`~rr4rr_pin.design.mix`: the weighted tasks a spring is chosen for (TOML/YAML or Python);
* :mod:`~rr4rr_pin.design.objectives`: ICE, tau3,max, weighted sums, any registered metric;
* :mod:`~rr4rr_pin.design.torsional`: the optimal torsional spring, grid-certified;
* :mod:`~rr4rr_pin.design.packaging`, :mod:`~rr4rr_pin.design.linear`: the optimal coil spring and
  its attachment within packaging bounds;
"""

from .mix import TaskDynamics, TaskMix, TaskSpec, load_mix
from .linear import optimize_ls
from .objectives import MixEvaluator, Objective, objective
from .packaging import LSBounds
from .result import SpringDesign
from .torsional import TSBounds, optimize_ts

__all__ = [
    "LSBounds",
    "MixEvaluator",
    "Objective",
    "SpringDesign",
    "TSBounds",
    "TaskDynamics",
    "TaskMix",
    "TaskSpec",
    "load_mix",
    "objective",
    "optimize_ls",
    "optimize_ts",
]
