"""Task-optimal spring design: task mixes, objectives, optimal TS and LS, a coil spring to order.

* :mod:`~rr4rr_pin.design.mix`: the weighted tasks a spring is chosen for (TOML/YAML or Python);
* :mod:`~rr4rr_pin.design.objectives`: ICE, tau3,max, weighted sums, any registered metric;
* :mod:`~rr4rr_pin.design.torsional`: the optimal torsional spring, grid-certified;
* :mod:`~rr4rr_pin.design.packaging`, :mod:`~rr4rr_pin.design.linear`: the optimal coil spring and
  its attachment within packaging bounds;
* :mod:`~rr4rr_pin.design.materials`, :mod:`~rr4rr_pin.design.coil`, :mod:`~rr4rr_pin.design.sizing`,
  :mod:`~rr4rr_pin.design.order`: a helical spring to order (Shigley's data and formulas);
* :mod:`~rr4rr_pin.design.element_terms`, :mod:`~rr4rr_pin.design.elements`: the springs of any
  closed chain (a URDF plus its loops), designed for a mix of motions (:func:`optimize_element`).
"""

from .api import design_spring, load_bounds
from .elements import ElementDesign, optimize_element
from .linear import optimize_ls
from .materials import MATERIALS, Material
from .mix import TaskDynamics, TaskMix, TaskSpec, load_mix
from .objectives import MixEvaluator, Objective, objective
from .order import order_spring, requirements
from .packaging import LSBounds
from .result import SpringDesign
from .sizing import CoilSpring, Requirements, Sizing, size_spring
from .torsional import TSBounds, optimize_ts

__all__ = [
    "MATERIALS",
    "design_spring",
    "load_bounds",
    "CoilSpring",
    "ElementDesign",
    "Material",
    "Requirements",
    "Sizing",
    "order_spring",
    "requirements",
    "size_spring",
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
    "optimize_element",
    "optimize_ls",
    "optimize_ts",
]
