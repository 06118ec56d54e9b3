r"""The RR-4R-R as a Pinocchio model with its loop closure.

:class:`Robot` loads the URDF of the open chain (:mod:`rr4rr_pin.urdf`) into
Pinocchio, closes the parallelogram with :class:`rr4rr_pin.loop.LoopClosure`
and maps the actuated coordinates ``theta = [theta1..theta4]`` to the full
tree state and back.

Passive joints are solved from the loop closure (Newton on the constraint).
At load time the robot also checks whether the passive coordinates are an
*affine* function of the actuated ones, ``q_p = c + G theta`` with ``G`` the
loop's velocity map: it samples configurations, solves each one by Newton and
compares. For a parallelogram the check passes (``G`` is constant and the
constraint drift vanishes), and the batched paths then use the verified map,
vectorized over samples; ``method="newton"`` always runs the general
per-sample solve.

Inverse dynamics (virtual work): with ``S = d q_tree / d theta`` (the actuated
identity stacked with ``G``), the actuator torques of the closed chain are

.. math::

    \tau_a = S^T\,\mathrm{RNEA}(q, \dot q, \ddot q, f_{ext}),

since the constraint forces :math:`J_c^T\lambda` do no work on loop-consistent
motions (:math:`J_c S = 0`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from . import kinematics
from .errors import Rr4rrError, ShapeError
from .loop import ConstrainedDynamics, LoopClosure, affine_passive_map, force_vector
from .params import RobotParams
from .samples import as_samples, unbatch
from .springs import Balancing
from .urdf import urdf_text

ACTUATED_JOINTS = ("J1", "J2", "J3", "J4")
PASSIVE_JOINTS = ("P35", "P24")
EE_FRAME = "ee"

#: Tolerance [-] of the load-time check that the passive map is affine.
AFFINE_TOL = 1e-11

Method = Literal["auto", "newton"]


class Robot:
    """The RR-4R-R: Pinocchio model of the open chain plus the loop closure.

    Args:
        params: robot parameters; ``None`` means the paper robot.

    Attributes:
        params: the :class:`RobotParams` used.
        model, data: the Pinocchio model and data of the open chain.
        loop: the :class:`LoopClosure` of the parallelogram.
        actuated, passive: indices of the actuated / passive coordinates in
            the tree configuration (all joints are 1-DoF, so ``q`` and ``v``
            indices coincide).
        affine_map: ``(c, G)`` with ``q_p = c + G theta`` if the load-time check
            passed, else ``None``.

    """

    def __init__(self, params: RobotParams | None = None) -> None:
        self.params = params if params is not None else RobotParams()
        self.urdf = urdf_text(self.params)
        self.model = pin.buildModelFromXML(self.urdf)
        self.data = self.model.createData()
        self.loop = LoopClosure(self.model)
        self.actuated = np.array([self.model.idx_qs[self.model.getJointId(n)] for n in ACTUATED_JOINTS])
        self.passive = np.array([self.model.idx_qs[self.model.getJointId(n)] for n in PASSIVE_JOINTS])
        self.ee_frame = self.model.getFrameId(EE_FRAME)
        self.affine_map = self._check_affine_map()
        self._fd: ConstrainedDynamics | None = None
        self._payload_variants: dict[float, Robot] = {self.params.m_p: self}

    def with_payload(self, m_p: float) -> Robot:
        """The same robot carrying payload ``m_p`` [kg] (built once, then cached)."""
        if m_p not in self._payload_variants:
            self._payload_variants[m_p] = Robot(self.params.with_payload(m_p))
        return self._payload_variants[m_p]

    # ------------------------------------------------------------------ coordinates
    def closed_configuration(self, theta: ArrayLike, guess: ArrayLike | None = None) -> np.ndarray:
        """Tree configuration of a closed loop by Newton iterations (the general solve).

        Args:
            theta: actuated angles [rad], shape (4,) or (N, 4).
            guess: initial tree configurations (N, nq) whose passive entries
                start the iteration; zeros if ``None``.

        Returns:
            Tree configurations, shape (nq,) or (N, nq), with closure residual
            below :data:`rr4rr_pin.loop.NEWTON_TOL`.

        Raises:
            Rr4rrError: if the Newton iteration does not close the loop.

        """
        th, single = as_samples(theta, "theta")
        q = (
            np.zeros((th.shape[0], self.model.nq))
            if guess is None
            else np.array(guess, dtype=float).reshape(-1, self.model.nq)
        )
        q[:, self.actuated] = th
        for i in range(th.shape[0]):
            q[i], norm = self.loop.solve_passive(self.model, self.data, q[i], self.passive)
            if norm > 1e-12:
                raise Rr4rrError(f"loop closure failed at sample {i}: residual {norm:.3g} m")
        return unbatch(q, single)

    def tree_state(
        self,
        theta: ArrayLike,
        theta_d: ArrayLike | None = None,
        theta_dd: ArrayLike | None = None,
        method: Method = "auto",
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Full tree state ``(q, v, a)`` of the closed chain from the actuated state.

        Args:
            theta: actuated positions [rad], shape (4,) or (N, 4).
            theta_d: actuated velocities [rad/s], same shape; ``None`` is zero.
            theta_dd: actuated accelerations [rad/s^2], same shape; ``None`` is zero.
            method: ``"auto"`` uses the verified affine map when there is one;
                ``"newton"`` solves positions by Newton and velocities and
                accelerations through the constraint Jacobian and drift.

        Returns:
            ``(q, v, a)``, each (N, nq) (or (nq,) for one sample).

        """
        th, single = as_samples(theta, "theta")
        thd = np.zeros_like(th) if theta_d is None else self._same_shape(theta_d, "theta_d", th)
        thdd = np.zeros_like(th) if theta_dd is None else self._same_shape(theta_dd, "theta_dd", th)
        n, nv = th.shape[0], self.model.nv
        q, v, a = np.zeros((n, nv)), np.zeros((n, nv)), np.zeros((n, nv))
        for arr, act in ((q, th), (v, thd), (a, thdd)):
            arr[:, self.actuated] = act
        if method == "auto" and self.affine_map is not None:
            c, g = self.affine_map
            q[:, self.passive] = c + th @ g.T
            v[:, self.passive] = thd @ g.T
            a[:, self.passive] = thdd @ g.T
        elif method in ("auto", "newton"):
            q = self.closed_configuration(th)
            for i in range(n):
                v[i] = self.selection_matrix(q[i]) @ thd[i]
                a[i, self.passive] = self.loop.passive_acceleration(
                    self.model, self.data, q[i], v[i], a[i], self.actuated, self.passive
                )
        else:
            raise ValueError(f"method must be 'auto' or 'newton', got {method!r}")
        return unbatch(q, single), unbatch(v, single), unbatch(a, single)

    def actuated_coordinates(self, q_tree: ArrayLike) -> np.ndarray:
        """The actuated angles ``theta`` [rad] of tree configurations (nq,) or (N, nq)."""
        q, single = as_samples(q_tree, "q_tree", self.model.nq)
        return unbatch(q[:, self.actuated], single)

    def closure_residual(self, q_tree: ArrayLike) -> np.ndarray:
        """Loop-closure error [m] of tree configurations: shape (3,) or (N, 3)."""
        q, single = as_samples(q_tree, "q_tree", self.model.nq)
        out = np.array([self.loop.residual(self.model, self.data, qi) for qi in q])
        return unbatch(out, single)

    def selection_matrix(self, q_tree: np.ndarray | None = None) -> np.ndarray:
        """``S = d q_tree / d theta`` (nv, 4): the affine map's, or the Jacobian's at ``q_tree``."""
        if q_tree is not None:
            return self.loop.selection_matrix(self.model, self.data, q_tree, self.actuated, self.passive)
        if self.affine_map is None:
            raise ValueError("q_tree is required: this robot's passive map is not affine")
        s = np.zeros((self.model.nv, len(ACTUATED_JOINTS)))
        s[self.actuated, np.arange(len(ACTUATED_JOINTS))] = 1.0
        s[self.passive] = self.affine_map[1]
        return s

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
        q, single = self.tree_state(np.atleast_2d(theta))[0], np.ndim(theta) == 1
        out = np.empty((q.shape[0], 4))
        for i, qi in enumerate(q):
            pin.framesForwardKinematics(self.model, self.data, qi)
            placement = self.data.oMf[self.ee_frame]
            rot = placement.rotation
            out[i, :3] = placement.translation
            out[i, 3] = np.arctan2(rot[1, 0], rot[0, 0])
        return unbatch(out, single)

    def jacobian_pinocchio(self, theta: ArrayLike) -> np.ndarray:
        """``d[x, y, z, theta]/d theta`` from Pinocchio's frame Jacobian projected by ``S``."""
        q = self.tree_state(np.atleast_2d(theta))[0]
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
    def inverse_dynamics(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        fext: Sequence[pin.Force] | np.ndarray | None = None,
        method: Method = "auto",
    ) -> np.ndarray:
        """Actuator torques of the closed chain by Pinocchio RNEA and virtual work.

        Args:
            q: actuated positions [rad], shape (4,) or (N, 4).
            qd: actuated velocities [rad/s], same shape.
            qdd: actuated accelerations [rad/s^2], same shape.
            fext: external spatial forces on the bodies, in each joint's local
                frame ([N, N m], Pinocchio's convention): either one list of
                ``njoints`` ``pin.Force`` used for every sample, or an array
                (N, njoints, 6) of ``[f, tau]`` per sample.
            method: see :meth:`tree_state`; with ``"newton"`` the projection
                ``S`` is also recomputed per sample from the constraint Jacobian.

        Returns:
            Torques of J1..J4 [N m], same shape as ``q``.

        """
        qs, single = as_samples(q, "q")
        qds, qdds = self._same_shape(qd, "qd", qs), self._same_shape(qdd, "qdd", qs)
        tq, tv, ta = self.tree_state(qs, qds, qdds, method)
        forces = self._external_forces(fext, tq.shape[0])
        tau_tree = np.empty_like(tq)
        model, data = self.model, self.data
        for i in range(tq.shape[0]):
            if forces is None:
                tau_tree[i] = pin.rnea(model, data, tq[i], tv[i], ta[i])
            else:
                tau_tree[i] = pin.rnea(model, data, tq[i], tv[i], ta[i], forces[i])
        if method == "auto" and self.affine_map is not None:
            tau = tau_tree @ self.selection_matrix()
        else:
            tau = np.array([t @ self.selection_matrix(qi) for t, qi in zip(tau_tree, tq, strict=True)])
        return unbatch(tau, single)

    def balancing_forces(self, balancing: Balancing, theta: ArrayLike) -> np.ndarray:
        """Body forces of a balancing device at actuated angles, (N, njoints, 6), for ``fext``."""
        q = self.tree_state(np.atleast_2d(theta))[0]
        return balancing.body_forces(self.model, self.data, self.params, q)

    def forward_dynamics(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        tau: ArrayLike,
        balancing: Balancing | None = None,
    ) -> np.ndarray:
        """Actuated accelerations from actuator torques, by Pinocchio's constrained ABA.

        The tree state of the closed loop is built from ``(q, qd)``; the
        actuator torques act on J1..J4 (the passive joints are free); the
        balancing device enters as external body forces. Pinocchio's
        ``constraintDynamics`` (proximal, see :mod:`rr4rr_pin.loop`) returns the
        tree accelerations, of which the actuated ones are returned.

        Args:
            q: actuated positions [rad], shape (4,) or (N, 4).
            qd: actuated velocities [rad/s], same shape.
            tau: actuator torques [N m], same shape.
            balancing: balancing device; ``None`` is none (WB).

        Returns:
            Actuated accelerations [rad/s^2], same shape as ``q``.
        """
        qs, single = as_samples(q, "q")
        qds, taus = self._same_shape(qd, "qd", qs), self._same_shape(tau, "tau", qs)
        tq, tv, _ = self.tree_state(qs, qds)
        if self._fd is None:
            self._fd = ConstrainedDynamics(self.model, self.loop)
        forces = (
            None
            if balancing is None
            else self._external_forces(balancing.body_forces(self.model, self.data, self.params, tq), len(tq))
        )
        out = np.empty_like(qs)
        for i in range(len(tq)):
            tau_tree = np.zeros(self.model.nv)
            tau_tree[self.actuated] = taus[i]
            acc = self._fd.acceleration(tq[i], tv[i], tau_tree, None if forces is None else forces[i])
            out[i] = acc[self.actuated]
        return unbatch(out, single)

    # ------------------------------------------------------------------ internals
    def _external_forces(
        self, fext: Sequence[pin.Force] | np.ndarray | None, n: int
    ) -> Sequence[pin.StdVec_Force] | None:
        if fext is None:
            return None
        nj = self.model.njoints
        if isinstance(fext, np.ndarray):
            arr = fext.reshape(1, *fext.shape) if fext.ndim == 2 else fext
            if arr.shape != (n, nj, 6):
                raise ShapeError(f"fext must have shape ({n}, {nj}, 6), got {fext.shape}")
            return [force_vector(sample) for sample in arr]
        if len(fext) != nj:
            raise ShapeError(f"fext must hold one pin.Force per joint ({nj}), got {len(fext)}")
        vec = pin.StdVec_Force()
        for f in fext:
            vec.append(f)
        return [vec] * n

    @staticmethod
    def _same_shape(value: ArrayLike, name: str, like: np.ndarray) -> np.ndarray:
        arr, _ = as_samples(value, name)
        if arr.shape != like.shape:
            raise ShapeError(f"{name} must have the shape of theta {like.shape}, got {np.shape(value)}")
        return arr

    def _check_affine_map(self, n_samples: int = 6, seed: int = 0) -> tuple[np.ndarray, np.ndarray] | None:
        """Verify on sampled configurations that ``q_p = c + G theta`` holds; return ``(c, G)``."""
        lo, hi = np.array(self.params.joint_ranges).T
        thetas = np.random.default_rng(seed).uniform(lo, hi, size=(n_samples, 4))
        return affine_passive_map(
            self.model, self.data, self.loop, self.actuated, self.passive, thetas, AFFINE_TOL, seed
        )
