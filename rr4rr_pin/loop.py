r"""The loop closure of the parallelogram, behind one small interface.

The open chain of :mod:`rr4rr_pin.urdf` is closed again at the cut pivot
``P45`` by a Pinocchio ``RigidConstraintModel`` of type ``CONTACT_3D``: the
point ``cut_L4`` on L4 must coincide with the point ``cut_L5`` on L5. This
module is the only one that touches Pinocchio's constraint API (which changed
between Pinocchio 3 and 4).

A point closure of a planar loop has one identically zero row (the direction
normal to the plane of the parallelogram), so the constraint Jacobian has rank
2, not 3. Everything here works through least-squares/pseudo-inverse solves
that tolerate that, never a plain inverse.

With ``p_a(q)``, ``p_b(q)`` the world positions of the two cut points, the
closure and its derivatives are

.. math::

    \phi(q) = p_a - p_b = 0, \qquad J_c\,\dot q = 0, \qquad
    J_c\,\ddot q + \gamma(q, \dot q) = 0,

with :math:`J_c = J_a - J_b` (translational rows, world-aligned) and
:math:`\gamma` the relative classical acceleration at zero joint acceleration.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

#: Singular values below this (relative) are treated as zero in the solves.
RCOND = 1e-10
#: Closure residual [m] at which the Newton solve of the passive joints stops.
NEWTON_TOL = 1e-14
NEWTON_MAX_ITER = 50

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


class LoopClosure:
    """Point constraint closing the parallelogram at the cut pivot.

    Args:
        model: Pinocchio model of the open chain.
        frame_a: frame on one side of the cut (default ``cut_L4``).
        frame_b: frame on the other side (default ``cut_L5``).

    """

    def __init__(self, model: pin.Model, frame_a: str = "cut_L4", frame_b: str = "cut_L5") -> None:
        self.frame_a = model.getFrameId(frame_a)
        self.frame_b = model.getFrameId(frame_b)
        fa, fb = model.frames[self.frame_a], model.frames[self.frame_b]
        self.constraint_model = pin.RigidConstraintModel(
            pin.ContactType.CONTACT_3D,
            model,
            fa.parentJoint,
            fa.placement,
            fb.parentJoint,
            fb.placement,
            pin.ReferenceFrame.LOCAL,
        )
        self.constraint_model.name = f"{frame_a}={frame_b}"
        self.constraint_models = pin.StdVec_RigidConstraintModel()
        self.constraint_models.append(self.constraint_model)

    def create_datas(self) -> pin.StdVec_RigidConstraintData:
        """Fresh constraint datas, one per constraint model."""
        datas = pin.StdVec_RigidConstraintData()
        for cm in self.constraint_models:
            datas.append(cm.createData())
        return datas

    def residual(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """Closure error ``p_a - p_b`` in world coordinates [m], shape (3,)."""
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        return data.oMf[self.frame_a].translation - data.oMf[self.frame_b].translation

    def jacobian(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """Constraint Jacobian ``J_c = d(p_a - p_b)/dq`` [m/rad], shape (3, nv)."""
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        ja = pin.getFrameJacobian(model, data, self.frame_a, _LWA)[:3]
        jb = pin.getFrameJacobian(model, data, self.frame_b, _LWA)[:3]
        return ja - jb

    def drift(self, model: pin.Model, data: pin.Data, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Relative classical acceleration of the cut points at zero ``qdd`` [m/s^2], (3,)."""
        pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
        aa = pin.getFrameClassicalAcceleration(model, data, self.frame_a, _LWA).linear
        ab = pin.getFrameClassicalAcceleration(model, data, self.frame_b, _LWA).linear
        return aa - ab

    def pinocchio_jacobian(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """The same Jacobian as Pinocchio's ``getConstraintJacobian`` gives it.

        Pinocchio expresses it in the LOCAL frame of ``frame_a``; the result is
        rotated to world axes so that it compares with :meth:`jacobian`.
        """
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        cdata = self.constraint_model.createData()
        self.constraint_model.calc(model, data, cdata)
        jl = pin.getConstraintJacobian(model, data, self.constraint_model, cdata)
        return cdata.oMc1.rotation @ jl

    def solve_passive(
        self,
        model: pin.Model,
        data: pin.Data,
        q: np.ndarray,
        passive: np.ndarray,
    ) -> tuple[np.ndarray, float]:
        """Close the loop by Newton iterations on the passive coordinates.

        Args:
            model: Pinocchio model of the open chain.
            data: its data (overwritten).
            q: tree configuration; its actuated entries are kept, its passive
                entries are the initial guess.
            passive: indices of the passive coordinates in ``q`` (and ``v``).

        Returns:
            The closed configuration and its residual norm [m].

        """
        q = np.array(q, dtype=float)
        norm = np.inf
        for _ in range(NEWTON_MAX_ITER):
            r = self.residual(model, data, q)
            norm = float(np.linalg.norm(r))
            if norm < NEWTON_TOL:
                break
            jp = self.jacobian(model, data, q)[:, passive]
            q[passive] -= np.linalg.lstsq(jp, r, rcond=RCOND)[0]
        return q, norm

    def selection_matrix(
        self, model: pin.Model, data: pin.Data, q: np.ndarray, actuated: np.ndarray, passive: np.ndarray
    ) -> np.ndarray:
        """``S = d q / d theta`` on the closed loop at ``q``, shape (nv, na).

        The actuated rows are the identity; the passive rows are
        ``G = -J_p^+ J_a``, from ``J_p v_p + J_a theta_d = 0``. Loop-consistent
        velocities are ``v = S theta_d``, and ``J_c S = 0``, so the virtual work
        of the actuator torques of the closed chain is ``tau_a = S^T tau_tree``.
        """
        jc = self.jacobian(model, data, q)
        s = np.zeros((model.nv, len(actuated)))
        s[actuated, np.arange(len(actuated))] = 1.0
        s[passive] = -np.linalg.pinv(jc[:, passive], rcond=RCOND) @ jc[:, actuated]
        return s

    def passive_acceleration(
        self,
        model: pin.Model,
        data: pin.Data,
        q: np.ndarray,
        v: np.ndarray,
        a: np.ndarray,
        actuated: np.ndarray,
        passive: np.ndarray,
    ) -> np.ndarray:
        """Passive accelerations that keep the loop closed: ``-J_p^+ (J_a a_a + gamma)``."""
        jc = self.jacobian(model, data, q)
        gamma = self.drift(model, data, q, v)
        return -np.linalg.pinv(jc[:, passive], rcond=RCOND) @ (jc[:, actuated] @ a[actuated] + gamma)


def force_vector(forces: np.ndarray) -> pin.StdVec_Force:
    """Pinocchio's force vector from an array (njoints, 6) of ``[f, tau]`` in local joint frames."""
    vec = pin.StdVec_Force()
    for f in forces:
        vec.append(pin.Force(f))
    return vec


def affine_passive_map(
    model: pin.Model,
    data: pin.Data,
    loop: LoopClosure,
    actuated: np.ndarray,
    passive: np.ndarray,
    thetas: np.ndarray,
    tol: float = 1e-11,
    seed: int = 0,
) -> tuple[np.ndarray, np.ndarray] | None:
    """Check on sample configurations whether ``q_p = c + G theta``; return ``(c, G)`` or ``None``.

    Each sample is closed by Newton (:meth:`LoopClosure.solve_passive`); the map
    is accepted when the velocity maps ``G`` agree at all samples, the offsets
    ``q_p - G theta`` agree, and the drift ``gamma`` vanishes at random
    loop-consistent velocities, all within ``tol``. Then positions, velocities
    and accelerations of the passive joints are exactly affine in the
    actuated ones (a parallelogram passes; a general four-bar does not).

    Args:
        model: Pinocchio model.
        data: its data (overwritten).
        loop: the loop closure.
        actuated: indices of the actuated coordinates.
        passive: indices of the passive coordinates.
        thetas: sample actuated configurations, (n, na).
        tol: tolerance of every comparison [rad, rad/rad, m/s^2].
        seed: seed of the random velocities.
    """
    rng = np.random.default_rng(seed)
    qs, maps = [], []
    for theta in thetas:
        q = np.zeros(model.nq)
        q[actuated] = theta
        q, residual = loop.solve_passive(model, data, q, passive)
        if residual > 1e-12:
            return None
        qs.append(q)
        maps.append(loop.selection_matrix(model, data, q, actuated, passive)[passive])
    g = maps[0]
    if max(np.abs(m - g).max() for m in maps) > tol:
        return None
    offsets = np.array([q[passive] for q in qs]) - thetas @ g.T
    c = offsets.mean(axis=0)
    if np.abs(offsets - c).max() > tol:
        return None
    for q in qs:
        v = np.zeros(model.nv)
        v[actuated] = rng.normal(size=len(actuated))
        v[passive] = g @ v[actuated]
        if np.abs(loop.drift(model, data, q, v)).max() > tol:
            return None
    return c, g


#: Proximal settings of the constrained ABA: the point closure of a planar loop
#: is rank-deficient, and a proximal regularisation mu > 0 converges to the exact
#: accelerations (two iterations reach round-off here; five are allowed).
PROX_ACCURACY, PROX_MU, PROX_MAX_ITER = 1e-12, 1e-8, 5


class ConstrainedDynamics:
    """Pinocchio's constrained forward dynamics (``constraintDynamics``) of a closed loop.

    Args:
        model: Pinocchio model of the open chain.
        loop: its loop closure.
    """

    def __init__(self, model: pin.Model, loop: LoopClosure) -> None:
        self.model = model
        self.loop = loop
        self.data = model.createData()
        self.constraint_datas = loop.create_datas()
        pin.initConstraintDynamics(model, self.data, loop.constraint_models, self.constraint_datas)
        self.settings = pin.ProximalSettings(PROX_ACCURACY, PROX_MU, PROX_MAX_ITER)

    def acceleration(
        self, q: np.ndarray, v: np.ndarray, tau: np.ndarray, fext: pin.StdVec_Force | None = None
    ) -> np.ndarray:
        """Tree accelerations [rad/s^2] of the closed loop under joint torques ``tau``.

        External spatial forces ``fext`` (local joint frames) enter as their
        generalized force ``J^T f = rnea(q, v, 0) - rnea(q, v, 0, fext)``,
        since ``constraintDynamics`` takes none.
        """
        model, data = self.model, self.data
        if fext is not None:
            zero = np.zeros(model.nv)
            tau = tau + pin.rnea(model, data, q, v, zero) - pin.rnea(model, data, q, v, zero, fext)
        return pin.constraintDynamics(
            model, data, q, v, tau, self.loop.constraint_models, self.constraint_datas, self.settings
        )
