r"""The RR-4R-R as a closed chain on Pinocchio: one user of :class:`~rr4rr_pin.chain.ClosedChain`.

:class:`Robot` writes the URDF of the open chain from :class:`RobotParams`
(:mod:`rr4rr_pin.robot.urdf`), loads it into Pinocchio with the robot's
gravity ``g`` and closes the parallelogram with the loop description of the
cut pivot P45. Actuated coordinates ``theta = [theta1..theta4]`` [rad].

For the parallelogram the load-time check of the chain finds the passive
joints affine in ``theta`` (``P35 = -theta3``, ``P24 = theta3``), so whole
trajectories map to tree states with one matrix product; ``method="newton"``
always runs the general per-sample solve.

A balancing device enters the Pinocchio path as force elements attached to
the frames of this model (:meth:`Robot.balancing_elements`): the same numbers
the closed form reads, from the device alone. The drives' reflected rotor
inertias (``params.armature``) are Pinocchio's ``model.armature`` of J1..J4.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..chain.closed_chain import ClosedChain, Method
from ..chain.forces import ForceElement
from ..checks import expects
from ..samples import unbatch
from . import kinematics
from .params import RobotParams
from .urdf import ACTUATED_JOINTS, EE_FRAME, loop_description, urdf_text

if TYPE_CHECKING:  # the devices import the robot's frames, not the reverse
    from ..balancing.base import Balancing


class Robot(ClosedChain):
    """The RR-4R-R: Pinocchio model of the open chain, its loop closure and its gravity.

    Args:
        params: robot parameters; ``None`` means the paper robot.

    Attributes:
        params: the :class:`RobotParams` used (the one owner of every robot quantity).
        urdf: the URDF text the model was built from.
    """

    @expects(params=RobotParams)
    def __init__(self, params: RobotParams | None = None) -> None:
        self.params = params if params is not None else RobotParams()
        self.urdf = urdf_text(self.params)
        model = pin.buildModelFromXML(self.urdf)
        for name, rotor in zip(ACTUATED_JOINTS, self.params.armature, strict=True):
            model.armature[model.joints[model.getJointId(name)].idx_v] = rotor  # reflected rotor inertia
        super().__init__(model, loop_description(), gravity=(0.0, 0.0, -self.params.g))
        self.ee_frame = self.model.getFrameId(EE_FRAME)
        self._payload_variants: dict[float, Robot] = {self.params.m_p: self}

    def with_payload(self, m_p: float) -> Robot:
        """The same robot carrying payload ``m_p`` [kg] (built once, then cached)."""
        if m_p not in self._payload_variants:
            self._payload_variants[m_p] = Robot(self.params.with_payload(m_p))
        return self._payload_variants[m_p]

    # ------------------------------------------------------------------ kinematics
    def fk(self, theta: ArrayLike) -> np.ndarray:
        """End-effector coordinates ``[x, y, z, theta]`` of Eq. (1); see :func:`kinematics.fk`."""
        return kinematics.fk(self.params, theta)

    def ik(self, x: ArrayLike, elbow: int = 1, check_limits: bool = True) -> np.ndarray:
        """Joint angles of Eq. (2) for ``x = [x, y, z, theta]``; see :func:`kinematics.ik`."""
        return kinematics.ik(self.params, x, elbow=elbow, check_limits=check_limits)

    def jacobian(self, theta: ArrayLike) -> np.ndarray:
        """Analytic Jacobian of Eq. (3), (4, 4) or (N, 4, 4); see :func:`kinematics.jacobian`."""
        return kinematics.jacobian(self.params, theta)

    def fk_pinocchio(self, theta: ArrayLike) -> np.ndarray:
        """``[x, y, z, theta]`` of the ``ee`` frame from Pinocchio's frame placement."""
        q = np.atleast_2d(self.tree_state(np.atleast_2d(theta))[0])
        out = np.empty((q.shape[0], 4))
        for i, qi in enumerate(q):
            pin.framesForwardKinematics(self.model, self.data, qi)
            placement = self.data.oMf[self.ee_frame]
            rot = placement.rotation
            out[i, :3] = placement.translation
            out[i, 3] = np.arctan2(rot[1, 0], rot[0, 0])
        return unbatch(out, np.ndim(theta) == 1)

    def jacobian_pinocchio(self, theta: ArrayLike) -> np.ndarray:
        """``d[x, y, z, theta]/d theta`` from Pinocchio's frame Jacobian projected by ``S``."""
        q = np.atleast_2d(self.tree_state(np.atleast_2d(theta))[0])
        out = np.empty((q.shape[0], 4, 4))
        for i, qi in enumerate(q):
            pin.computeJointJacobians(self.model, self.data, qi)
            pin.updateFramePlacements(self.model, self.data)
            jf = pin.getFrameJacobian(
                self.model, self.data, self.ee_frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
            )
            out[i] = jf[[0, 1, 2, 5]] @ self.selection_matrix(None if self.affine_map else qi)
        return unbatch(out, np.ndim(theta) == 1)

    # ------------------------------------------------------------------ dynamics
    def balancing_elements(self, balancing: Balancing | None) -> list[ForceElement]:
        """The force elements of a balancing device on this robot (checked to fit it)."""
        if balancing is None:
            return []
        balancing.check_fits(self.params)
        return balancing.elements(self.params)

    def inverse_dynamics(  # type: ignore[override]
        self,
        theta: ArrayLike,
        theta_d: ArrayLike,
        theta_dd: ArrayLike,
        fext: Sequence[pin.Force] | np.ndarray | None = None,
        balancing: Balancing | None = None,
        method: Method = "auto",
    ) -> np.ndarray:
        """Actuator torques [N m] of J1..J4 by Pinocchio RNEA and virtual work (see :class:`ClosedChain`).

        Args:
            theta: joint angles [rad], (4,) or (N, 4).
            theta_d: joint velocities [rad/s], same shape.
            theta_dd: joint accelerations [rad/s^2], same shape.
            fext: external spatial forces (see :meth:`ClosedChain.inverse_dynamics`).
            balancing: a balancing device, applied as its body forces.
            method: ``"auto"`` or ``"newton"``.
        """
        return super().inverse_dynamics(
            theta, theta_d, theta_dd, fext, self.balancing_elements(balancing), method
        )

    def forward_dynamics(  # type: ignore[override]
        self,
        theta: ArrayLike,
        theta_d: ArrayLike,
        tau: ArrayLike,
        fext: Sequence[pin.Force] | np.ndarray | None = None,
        balancing: Balancing | None = None,
    ) -> np.ndarray:
        """Joint accelerations [rad/s^2] from torques [N m] by Pinocchio's constrained ABA."""
        return super().forward_dynamics(theta, theta_d, tau, fext, self.balancing_elements(balancing))

    def balancing_forces(self, balancing: Balancing, theta: ArrayLike) -> np.ndarray:
        """Body forces of a balancing device at joint angles ``theta``, (N, njoints, 6), for ``fext``."""
        q = np.atleast_2d(self.tree_state(np.atleast_2d(theta))[0])
        total = np.zeros((len(q), self.model.njoints, 6))
        for element in self.balancing_elements(balancing):
            total += element.wrenches(self.model, self.data, q)
        return total


_LOCAL = threading.local()


def shared_robot(params: RobotParams) -> Robot:
    """One :class:`Robot` per parameter set and thread: a pool worker builds its own once.

    Per thread, because a Pinocchio ``Data`` is scratch memory that two threads must not share
    (thread executors such as dask's run calls concurrently).
    """
    robots: dict[RobotParams, Robot] = _LOCAL.__dict__.setdefault("robots", {})
    if params not in robots:
        robots[params] = Robot(params)
    return robots[params]
