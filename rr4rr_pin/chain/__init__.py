"""The generic closed-chain layer: any open-chain URDF plus a loop description, on Pinocchio.

* :mod:`~rr4rr_pin.chain.loops`: the loop description (the sidecar file beside a URDF);
* :mod:`~rr4rr_pin.chain.closure`: the loop-closure constraints (the only user of
  Pinocchio's constraint API);
* :mod:`~rr4rr_pin.chain.forces`: springs and couples attached by frame and joint names;
* :mod:`~rr4rr_pin.chain.closed_chain`: :class:`ClosedChain`, passive-joint solve,
  constrained inverse and forward dynamics, energy;
* :mod:`~rr4rr_pin.chain.dynamics`: :class:`ChainDynamics`, the forward dynamics and
  energy with the force elements bound once (an integrator's right-hand side);
* :mod:`~rr4rr_pin.chain.motion`: :class:`ChainMotion`, a motion of the actuated joints
  (samples, waypoints with a motion law, or a CSV file);
* :mod:`~rr4rr_pin.chain.indexes`: ICE (Eq. 48) and the peak torques over several actuators.
"""

from .closed_chain import ClosedChain
from .closure import LoopClosure
from .dynamics import ChainDynamics
from .forces import ForceElement, JointCouple, JointSpring, PointToPointSpring, joint_spring
from .loops import LoopConstraint, LoopDescription
from .motion import ChainMotion

__all__ = [
    "ChainDynamics",
    "ChainMotion",
    "ClosedChain",
    "ForceElement",
    "JointCouple",
    "JointSpring",
    "LoopClosure",
    "LoopConstraint",
    "LoopDescription",
    "PointToPointSpring",
    "joint_spring",
]
