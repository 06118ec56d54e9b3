r"""The conventional SCARA on Pinocchio: kinematics, inverse dynamics, energy.

Joint coordinates ``q = [theta1, theta2, q3, theta4]`` [rad, rad, m, rad].
The direct kinematics is the planar 2R arm of links ``l1``, ``l3`` plus the
vertical stroke:

.. math::

    x = l_1 c_1 + l_3 c_{12},\; y = l_1 s_1 + l_3 s_{12},\;
    z = l_0 - l_5 + q_3,\; \theta = \theta_1 + \theta_2 + \theta_4

The vertical axis is decoupled from the horizontal motion (every other axis
is vertical), so its force balance is, by hand,

.. math::

    F_3 = (m_{quill} + m_6)(\ddot q_3 + g) + J_{r3}\ddot q_3 - F_s(q_3)

which ``tests/test_scara.py`` checks against Pinocchio's RNEA.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..checks import expects
from ..errors import ParameterError, UnreachableError
from ..samples import as_samples, same_shape, unbatch
from .params import ScaraParams
from .spring import VerticalSpring
from .urdf import EE_FRAME, JOINTS, urdf_text


class Scara:
    """The SCARA of :class:`ScaraParams` as a Pinocchio model (an open chain).

    Args:
        params: the SCARA; ``None`` is the one built on the paper's RR-4R-R.
    """

    @expects(params=ScaraParams)
    def __init__(self, params: ScaraParams | None = None) -> None:
        self.params = params if params is not None else ScaraParams()
        self.urdf = urdf_text(self.params)
        self.model = pin.buildModelFromXML(self.urdf)
        self.model.gravity = pin.Motion(np.array([0.0, 0.0, -self.params.robot.g]), np.zeros(3))
        self.idx_v = [self.model.joints[self.model.getJointId(n)].idx_v for n in JOINTS]
        for i, rotor in zip(self.idx_v, self.params.armature, strict=True):
            self.model.armature[i] = rotor
        self.data = self.model.createData()
        self.ee_frame = self.model.getFrameId(EE_FRAME)
        if self.idx_v != [0, 1, 2, 3]:
            raise ParameterError(f"unexpected joint order in the SCARA model: {self.idx_v}")

    # ------------------------------------------------------------------ kinematics
    def fk(self, q: ArrayLike) -> np.ndarray:
        """``[x, y, z, theta]`` of joint coordinates ``q`` (module docstring), (4,) or (N, 4)."""
        qs, single = as_samples(q, "q")
        p = self.params.robot
        t1, t2, q3, t4 = qs.T
        out = np.column_stack(
            (
                p.l1 * np.cos(t1) + p.l3 * np.cos(t1 + t2),
                p.l1 * np.sin(t1) + p.l3 * np.sin(t1 + t2),
                self.params.z_offset + q3,
                t1 + t2 + t4,
            )
        )
        return unbatch(out, single)

    def fk_pinocchio(self, q: ArrayLike) -> np.ndarray:
        """``[x, y, z, theta]`` of the ``ee`` frame from Pinocchio, (N, 4)."""
        qs, _ = as_samples(q, "q")
        out = np.empty_like(qs)
        for i, qi in enumerate(qs):
            pin.framesForwardKinematics(self.model, self.data, qi)
            m = self.data.oMf[self.ee_frame]
            out[i, :3] = m.translation
            out[i, 3] = np.arctan2(m.rotation[1, 0], m.rotation[0, 0])
        return out

    def ik(
        self, x: ArrayLike, xd: ArrayLike, xdd: ArrayLike, elbow: int = 1
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Joint positions, velocities, accelerations of a Cartesian motion, each (N, 4).

        Args:
            x: ``[x, y, z, theta]`` [m, m, m, rad], (N, 4).
            xd: its time derivative, (N, 4).
            xdd: its second derivative, (N, 4).
            elbow: ``+1`` for ``theta2 >= 0``, ``-1`` for ``theta2 <= 0``.

        Raises:
            UnreachableError: a point out of the arm's reach or of the stroke.
        """
        xs, _ = as_samples(x, "x")
        xds, xdds = same_shape(xd, "xd", xs), same_shape(xdd, "xdd", xs)
        p = self.params.robot
        c2 = (xs[:, 0] ** 2 + xs[:, 1] ** 2 - p.l1**2 - p.l3**2) / (2 * p.l1 * p.l3)
        lo, hi = self.params.stroke
        q3 = xs[:, 2] - self.params.z_offset
        bad = (np.abs(c2) > 1.0) | (q3 < lo - 1e-12) | (q3 > hi + 1e-12)
        if bad.any():
            i = int(np.argmax(bad))
            raise UnreachableError(f"the SCARA cannot reach {xs[i].tolist()} (sample {i})")
        t2 = elbow * np.arccos(c2)
        t1 = np.arctan2(xs[:, 1], xs[:, 0]) - np.arctan2(p.l3 * np.sin(t2), p.l1 + p.l3 * np.cos(t2))
        s1, c1, s12, c12 = np.sin(t1), np.cos(t1), np.sin(t1 + t2), np.cos(t1 + t2)
        jac = np.empty((len(xs), 2, 2))
        jac[:, 0, 0], jac[:, 0, 1] = -p.l1 * s1 - p.l3 * s12, -p.l3 * s12
        jac[:, 1, 0], jac[:, 1, 1] = p.l1 * c1 + p.l3 * c12, p.l3 * c12
        w12 = np.linalg.solve(jac, xds[:, :2, None])[:, :, 0]
        w1, w12s = w12[:, 0], w12[:, 0] + w12[:, 1]
        bias = np.column_stack(
            (-p.l1 * c1 * w1**2 - p.l3 * c12 * w12s**2, -p.l1 * s1 * w1**2 - p.l3 * s12 * w12s**2)
        )
        a12 = np.linalg.solve(jac, (xdds[:, :2] - bias)[:, :, None])[:, :, 0]
        q = np.column_stack((t1, t2, q3, xs[:, 3] - t1 - t2))
        qd = np.column_stack((w12, xds[:, 2], xds[:, 3] - w12.sum(axis=1)))
        qdd = np.column_stack((a12, xdds[:, 2], xdds[:, 3] - a12.sum(axis=1)))
        return q, qd, qdd

    # ------------------------------------------------------------------ dynamics
    def inverse_dynamics(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, spring: VerticalSpring | None = None
    ) -> np.ndarray:
        """Joint torques and the J3 force [N m, N m, N, N m], (N, 4), by Pinocchio RNEA minus the spring."""
        qs, single = as_samples(q, "q")
        qds, qdds = same_shape(qd, "qd", qs), same_shape(qdd, "qdd", qs)
        m, d = self.model, self.data
        tau = np.array([pin.rnea(m, d, a, b, c) for a, b, c in zip(qs, qds, qdds, strict=True)])
        if spring is not None:
            tau[:, 2] -= spring.force(qs[:, 2])
        return unbatch(tau, single)

    def energy(self, q: ArrayLike, qd: ArrayLike, spring: VerticalSpring | None = None) -> np.ndarray:
        """Kinetic (with the rotors) + gravity + spring energy [J], (N,)."""
        qs, _ = as_samples(q, "q")
        qds = same_shape(qd, "qd", qs)
        m, d = self.model, self.data
        total = np.array(
            [
                pin.computeKineticEnergy(m, d, a, b) + pin.computePotentialEnergy(m, d, a)
                for a, b in zip(qs, qds, strict=True)
            ]
        )
        return total + (spring.potential(qs[:, 2]) if spring is not None else 0.0)
