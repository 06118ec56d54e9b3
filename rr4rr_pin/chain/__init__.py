"""The generic closed-chain layer: any open-chain URDF plus a loop description, on Pinocchio.

* :mod:`~rr4rr_pin.chain.loops`: the loop description (the sidecar file beside a URDF);
* :mod:`~rr4rr_pin.chain.closure`: the loop-closure constraints (the only user of
  Pinocchio's constraint API);
* :mod:`~rr4rr_pin.chain.forces`: springs and couples attached by frame and joint names;
* :mod:`~rr4rr_pin.chain.closed_chain`: :class:`ClosedChain`, passive-joint solve,
  constrained inverse and forward dynamics, energy;
* :mod:`~rr4rr_pin.chain.dynamics`: :class:`ChainDynamics`, the forward dynamics and
  energy with the force elements bound once (an integrator's right-hand side).
"""

from .closed_chain import ClosedChain
from .closure import LoopClosure
from .dynamics import ChainDynamics
from .forces import ForceElement, JointCouple, PointToPointSpring, joint_spring
from .loops import LoopConstraint, LoopDescription

__all__ = [
    "ChainDynamics",
    "ClosedChain",
    "ForceElement",
    "JointCouple",
    "LoopClosure",
    "LoopConstraint",
    "LoopDescription",
    "PointToPointSpring",
    "joint_spring",
]
