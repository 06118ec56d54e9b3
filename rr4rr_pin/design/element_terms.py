r"""What a spring designer reads of a chain's motions, and the torque bases of its force elements.

For a motion of a closed chain (:class:`~rr4rr_pin.chain.motion.ChainMotion`)
the actuator torques with a force element added are the torques without it
plus the gradient of the element's potential in the actuated coordinates
(virtual work, :math:`\tau = \tau_0 + \partial V/\partial\theta`). For the two
springs a designer tunes, that gradient is linear in two coefficients:

* a **spring between two points** (:class:`~rr4rr_pin.chain.PointToPointSpring`),
  :math:`V = \tfrac12 k (d - l_0)^2`, :math:`d = \lVert p_a - p_b\rVert`:

  .. math::

      \tau_{el} = k (d - l_0) \frac{\partial d}{\partial\theta}
      = \Big[d\,\frac{\partial d}{\partial\theta},\ -\frac{\partial d}{\partial\theta}\Big]
        \begin{bmatrix} k \\ k l_0 \end{bmatrix},
      \qquad \frac{\partial d}{\partial\theta} = u^T (P_a - P_b),

  with :math:`u = (p_a - p_b)/d` and :math:`P = \partial p/\partial\theta`
  (3, na) the point's Jacobian, :math:`P = J_v S + \omega_J S \times r`
  from the joint frame's world Jacobian (Pinocchio's ``LOCAL_WORLD_ALIGNED``)
  and the chain's selection matrix :math:`S = \partial v/\partial\dot\theta`;
  only the attachment points enter nonlinearly;
* a **joint spring** (:class:`~rr4rr_pin.chain.JointSpring`),
  :math:`V = \tfrac12 k (q_j - q_0)^2`: :math:`\tau_{el} = [q_j s_j, -s_j]\,[k, k q_0]^T`
  with :math:`s_j = \partial q_j/\partial\theta` (the joint's row of S).

:class:`MotionTerms` holds, per motion, what does not depend on the elements:
the torques without them (Pinocchio's constrained RNEA,
:meth:`~rr4rr_pin.chain.ClosedChain.inverse_dynamics`, with any elements kept
fixed), the joint placements and the Jacobians of the joints the elements
ride on. ``tests/test_design_elements.py`` holds ``tau_0 + B c`` equal to the
chain's inverse dynamics with the element to 1e-12 relative, and the bases of
the RR-4R-R's TS and LS equal to their closed forms
(:meth:`~rr4rr_pin.balancing.base.Balancing.moment_basis`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..chain.closed_chain import ClosedChain
from ..chain.closure import frame_id
from ..chain.forces import ForceElement, joint_id, total_wrenches
from ..chain.motion import ChainMotion


@dataclass(frozen=True, eq=False)
class JointMotion:
    """World placement and actuated Jacobians of one joint frame over a motion's samples.

    Attributes:
        origin: the joint frame's origin [m], (N, 3).
        rotation: its orientation, (N, 3, 3).
        linear: ``d origin / d theta``, (N, 3, na) [m per actuated unit].
        angular: ``d omega / d theta_d``, (N, 3, na) [rad per actuated unit].
    """

    origin: np.ndarray
    rotation: np.ndarray
    linear: np.ndarray
    angular: np.ndarray

    def point(self, local: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A point ``local`` (3,) [m] fixed in the joint frame: world position (N, 3), Jacobian (N, 3, na)."""
        r = self.rotation @ local  # (N, 3)
        cross = np.cross(self.angular, r[:, :, None], axisa=1, axisb=1, axisc=1)  # omega_k x r per column
        return self.origin + r, self.linear + cross


@dataclass(frozen=True, eq=False)
class MotionTerms:
    """One motion of a chain, read once for every candidate element.

    Attributes:
        motion: the motion.
        tau: actuator torques without the designed elements [N m or N], (N, na).
        q: tree configurations (N, nq).
        selection: ``S_i = d v / d theta_d`` per sample, (N, nv, na).
        joints: ``{joint id: JointMotion}`` of the joints the elements ride on.
    """

    motion: ChainMotion
    tau: np.ndarray
    q: np.ndarray
    selection: np.ndarray
    joints: dict[int, JointMotion]

    @property
    def t(self) -> np.ndarray:
        """Sample times [s], (N,)."""
        return self.motion.t

    @property
    def theta_d(self) -> np.ndarray:
        """Actuated velocities, (N, na)."""
        return self.motion.theta_d


def motion_terms(
    chain: ClosedChain, motion: ChainMotion, joints: Iterable[int], others: Sequence[ForceElement] = ()
) -> MotionTerms:
    """The :class:`MotionTerms` of ``motion`` on ``chain``, with the placements of ``joints``.

    Args:
        chain: the closed chain.
        motion: a motion of its actuated joints.
        joints: the joint ids whose placements and Jacobians the elements need (0, the ground, is
            fixed: zero Jacobians).
        others: force elements that stay as they are (their forces are in ``tau``).
    """
    motion.check(chain.n_actuated)
    q, v, a = (np.atleast_2d(x) for x in chain.tree_state(motion.theta, motion.theta_d, motion.theta_dd))
    n, model, data = len(q), chain.model, chain.model.createData()
    if chain.affine_map is not None:
        selection = np.broadcast_to(chain.selection_matrix(), (n, model.nv, chain.n_actuated))
    else:
        selection = np.array([chain.selection_matrix(qi) for qi in q])
    for element in others:
        element.check(model)
    forces = total_wrenches(others, model, data, q)
    tau_tree = chain.tree_torques(q, v, a, forces)  # ClosedChain.inverse_dynamics, its state computed once
    tau = np.einsum("nv,nva->na", tau_tree, selection)
    wanted = sorted(set(joints))
    origin = {j: np.zeros((n, 3)) for j in wanted}
    rotation = {j: np.broadcast_to(np.eye(3), (n, 3, 3)).copy() for j in wanted}
    jac = {j: np.zeros((n, 6, chain.n_actuated)) for j in wanted}
    moving = [j for j in wanted if j != 0]
    if moving:
        frame = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        for i in range(n):
            pin.computeJointJacobians(model, data, q[i])
            for j in moving:
                origin[j][i] = data.oMi[j].translation
                rotation[j][i] = data.oMi[j].rotation
                jac[j][i] = pin.getJointJacobian(model, data, j, frame) @ selection[i]
    placed = {j: JointMotion(origin[j], rotation[j], jac[j][:, :3], jac[j][:, 3:]) for j in wanted}
    return MotionTerms(motion, tau, q, selection, placed)


def spring_anchor(chain: ClosedChain, frame: str, what: str) -> tuple[int, np.ndarray, np.ndarray]:
    """``(joint id, R, p)`` of a frame: a point ``x`` in the frame is ``R x + p`` in the joint's frame."""
    placement = chain.model.frames[frame_id(chain.model, frame, what)]
    m = placement.placement
    return int(placement.parentJoint), np.array(m.rotation), np.array(m.translation)


def spring_basis(
    terms: MotionTerms, ja: int, la: np.ndarray, jb: int, lb: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The basis ``[d dd/dtheta, -dd/dtheta]`` (N, na, 2) of a spring from ``la`` (joint ``ja``) to ``lb``.

    Coefficients ``(k, k l_0)``; also returns the spring's length ``d`` [m], (N,).
    """
    pa, jac_a = terms.joints[ja].point(la)
    pb, jac_b = terms.joints[jb].point(lb)
    diff = pa - pb
    d = np.sqrt(np.einsum("ni,ni->n", diff, diff))
    u = diff / d[:, None]
    rate = np.einsum("ni,nik->nk", u, jac_a - jac_b)
    return np.stack((d[:, None] * rate, -rate), axis=2), d


def joint_basis(terms: MotionTerms, iq: int, iv: int) -> tuple[np.ndarray, np.ndarray]:
    """The basis ``[q_j s_j, -s_j]`` (N, na, 2) of a joint spring on coordinate ``iq`` (velocity ``iv``).

    Coefficients ``(k, k q_0)``; also returns the joint angle ``q_j`` [rad], (N,).
    """
    qj = terms.q[:, iq]
    s = terms.selection[:, iv, :]
    return np.stack((qj[:, None] * s, -s), axis=2), qj


def joint_coordinates(chain: ClosedChain, joint: str) -> tuple[int, int]:
    """``(idx_q, idx_v)`` of a 1-DoF joint of the chain (named in errors by :func:`joint_id`)."""
    j = joint_id(chain.model, joint, "spring joint")
    return int(chain.model.idx_qs[j]), int(chain.model.idx_vs[j])
