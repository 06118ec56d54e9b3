r"""Loop-closure constraints of a closed chain, behind one small interface.

An open-chain model (a URDF tree) is closed again at its *cut* points by
Pinocchio ``RigidConstraintModel`` s: a ``"point"`` loop (``CONTACT_3D``) makes
two frames' origins coincide, a ``"weld"`` loop (``CONTACT_6D``) makes the
two frames coincide. This module is the only one that touches Pinocchio's
constraint API (which changed between Pinocchio 3 and 4).

A point closure of a planar loop has one identically zero row (the direction
normal to the plane of the loop), so the constraint Jacobian is
rank-deficient. Everything here works through least-squares/pseudo-inverse
solves that tolerate that, never a plain inverse.

With :math:`p_a(q)`, :math:`p_b(q)` the world positions of the two cut frames
(and :math:`R_a`, :math:`R_b` their orientations for a weld), the closure and
its derivatives are

.. math::

    \phi(q) = \begin{bmatrix} p_a - p_b \\ \log(R_a R_b^T)\end{bmatrix} = 0, \qquad
    J_c\,v = 0, \qquad J_c\,\dot v + \gamma(q, v) = 0,

with :math:`J_c = J_a - J_b` (world-aligned rows) and :math:`\gamma` the
relative classical acceleration at zero joint acceleration. Configurations
change through ``pin.integrate`` (so ``nq != nv`` joints are handled).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from ..errors import ParameterError
from .loops import LoopConstraint

#: Singular values below this (relative) are treated as zero in the solves.
RCOND = 1e-10
#: Closure residual [m, rad] at which the Newton solve of the passive joints stops.
NEWTON_TOL = 1e-14
NEWTON_MAX_ITER = 50
#: Step halvings of the Newton line search before the solve gives up.
LINE_SEARCH_HALVINGS = 30

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
_CONTACT = {"point": pin.ContactType.CONTACT_3D, "weld": pin.ContactType.CONTACT_6D}


def frame_id(model: pin.Model, name: str, what: str = "frame") -> int:
    """The id of frame ``name`` in ``model``; a :class:`ParameterError` naming both if absent.

    A URDF may give a link and a joint one name (the Unitree Z1's ``gripperStator`` in
    ``example-robot-data``): Pinocchio then holds a ``BODY`` and a ``FIXED_JOINT`` frame of that name,
    and the link's ``BODY`` frame is taken (``model.getFrameId`` would refuse the name). A name that
    still matches several frames is refused, with their types.
    """
    if not model.existFrame(name):
        known = sorted({f.name for f in model.frames})
        shown = ", ".join(known[:30]) + (", ..." if len(known) > 30 else "")
        raise ParameterError(f"{what} {name!r} is not a frame of model {model.name!r}; its frames: {shown}")
    ids = [i for i, frame in enumerate(model.frames) if frame.name == name]
    if len(ids) > 1:
        bodies = [i for i in ids if model.frames[i].type == pin.FrameType.BODY]
        if len(bodies) != 1:
            types = ", ".join(str(model.frames[i].type).rsplit(".", 1)[-1] for i in ids)
            raise ParameterError(
                f"{what} {name!r} names {len(ids)} frames of model {model.name!r} ({types}), "
                "not one BODY frame: rename them in the URDF"
            )
        return bodies[0]
    return ids[0]


class LoopClosure:
    """The loop-closure constraints of a model, bound to one ``(model, data)`` pair.

    Args:
        model: Pinocchio model of the open chain.
        loops: the cut constraints.
        data: scratch data of ``model`` (created if ``None``).
    """

    def __init__(
        self, model: pin.Model, loops: Sequence[LoopConstraint], data: pin.Data | None = None
    ) -> None:
        if not loops:
            raise ParameterError("a closed chain needs at least one loop constraint")
        self.model = model
        self.data = data if data is not None else model.createData()
        self.loops = tuple(loops)
        self.frames = [
            (
                frame_id(model, lp.frame_a, f"loop {lp.name!r} frame_a"),
                frame_id(model, lp.frame_b, f"loop {lp.name!r} frame_b"),
            )
            for lp in self.loops
        ]
        self.rows = [3 if lp.kind == "point" else 6 for lp in self.loops]
        self.constraint_models = pin.StdVec_RigidConstraintModel()
        for lp, (fa, fb) in zip(self.loops, self.frames, strict=True):
            a, b = model.frames[fa], model.frames[fb]
            cm = pin.RigidConstraintModel(
                _CONTACT[lp.kind],
                model,
                a.parentJoint,
                a.placement,
                b.parentJoint,
                b.placement,
                pin.ReferenceFrame.LOCAL,
            )
            cm.name = lp.name
            self.constraint_models.append(cm)

    @property
    def size(self) -> int:
        """Number of constraint rows (3 per point loop, 6 per weld)."""
        return sum(self.rows)

    def create_datas(self) -> pin.StdVec_RigidConstraintData:
        """Fresh constraint datas, one per constraint model."""
        datas = pin.StdVec_RigidConstraintData()
        for cm in self.constraint_models:
            datas.append(cm.createData())
        return datas

    def residual(self, q: np.ndarray) -> np.ndarray:
        """Closure error [m, rad] in world axes, shape (rows,)."""
        model, data = self.model, self.data
        pin.framesForwardKinematics(model, data, q)
        out = []
        for lp, (fa, fb) in zip(self.loops, self.frames, strict=True):
            ma, mb = data.oMf[fa], data.oMf[fb]
            out.append(ma.translation - mb.translation)
            if lp.kind == "weld":
                out.append(pin.log3(ma.rotation @ mb.rotation.T))
        return np.concatenate(out)

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """Constraint Jacobian ``J_c = J_a - J_b`` (world-aligned) [m/rad, -], shape (rows, nv)."""
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        out = []
        for lp, (fa, fb) in zip(self.loops, self.frames, strict=True):
            rel = pin.getFrameJacobian(model, data, fa, _LWA) - pin.getFrameJacobian(model, data, fb, _LWA)
            out.append(rel[:3] if lp.kind == "point" else rel)
        return np.vstack(out)

    def drift(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Relative classical acceleration of the cut frames at zero joint acceleration, (rows,)."""
        model, data = self.model, self.data
        pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
        out = []
        for lp, (fa, fb) in zip(self.loops, self.frames, strict=True):
            aa = pin.getFrameClassicalAcceleration(model, data, fa, _LWA)
            ab = pin.getFrameClassicalAcceleration(model, data, fb, _LWA)
            out.append(aa.linear - ab.linear)
            if lp.kind == "weld":
                out.append(aa.angular - ab.angular)
        return np.concatenate(out)

    def pinocchio_jacobian(self, q: np.ndarray) -> np.ndarray:
        """The Jacobian as Pinocchio's ``getConstraintJacobian`` gives it, rotated to world axes.

        Pinocchio expresses it in the LOCAL frame of each ``frame_a``; for a
        comparison with :meth:`jacobian` (point loops only).
        """
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        out = []
        for cm in self.constraint_models:
            cdata = cm.createData()
            cm.calc(model, data, cdata)
            out.append(cdata.oMc1.rotation @ pin.getConstraintJacobian(model, data, cm, cdata)[:3])
        return np.vstack(out)

    def solve_passive(self, q: np.ndarray, passive_v: np.ndarray) -> tuple[np.ndarray, float]:
        """Close the loops by Newton iterations on the passive joints (``pin.integrate`` steps).

        Args:
            q: tree configuration (nq,); its actuated entries are kept, its
                passive entries are the initial guess.
            passive_v: indices of the passive coordinates in the velocity space.

        Returns:
            The closed configuration and its residual norm [m, rad].
        """
        q = np.array(q, dtype=float)
        if not np.all(np.isfinite(q)):
            raise ParameterError(f"the configuration guess must be finite, got {q.tolist()}")
        step = np.zeros(self.model.nv)
        r = self.residual(q)
        norm = float(np.linalg.norm(r))
        for _ in range(NEWTON_MAX_ITER):
            if norm < NEWTON_TOL:
                break
            jp = self.jacobian(q)[:, passive_v]
            step[:] = 0.0
            step[passive_v] = -np.linalg.lstsq(jp, r, rcond=RCOND)[0]
            for _ in range(LINE_SEARCH_HALVINGS):  # backtracking: the residual must decrease
                trial = pin.integrate(self.model, q, step)
                r_trial = self.residual(trial)
                if np.linalg.norm(r_trial) < norm:
                    break
                step *= 0.5
            else:
                break  # no descent: a singular or unassemblable configuration
            q, r = trial, r_trial
            norm = float(np.linalg.norm(r))
        return q, norm

    def passive_velocity_map(
        self, q: np.ndarray, actuated_v: np.ndarray, passive_v: np.ndarray
    ) -> np.ndarray:
        """``G = -J_p^+ J_a`` at ``q``: passive velocities ``v_p = G theta_d`` that keep the loops closed."""
        jc = self.jacobian(q)
        return -np.linalg.pinv(jc[:, passive_v], rcond=RCOND) @ jc[:, actuated_v]

    def passive_acceleration(
        self, q: np.ndarray, v: np.ndarray, a: np.ndarray, actuated_v: np.ndarray, passive_v: np.ndarray
    ) -> np.ndarray:
        """Passive accelerations that keep the loops closed: ``-J_p^+ (J_a a_a + gamma)``."""
        jc = self.jacobian(q)
        gamma = self.drift(q, v)
        return -np.linalg.pinv(jc[:, passive_v], rcond=RCOND) @ (jc[:, actuated_v] @ a[actuated_v] + gamma)


#: Proximal settings of the constrained ABA: the point closure of a planar loop
#: is rank-deficient, and a proximal regularisation mu > 0 converges to the exact
#: accelerations (two iterations reach round-off here; five are allowed).
PROX_ACCURACY, PROX_MU, PROX_MAX_ITER = 1e-12, 1e-8, 5


class ConstrainedDynamics:
    """Pinocchio's constrained forward dynamics (``constraintDynamics``) of a closed chain.

    Args:
        closure: the loop closure (its model is used; a data of its own is created).
    """

    def __init__(self, closure: LoopClosure) -> None:
        self.model = closure.model
        self.closure = closure
        self.data = self.model.createData()
        self.constraint_datas = closure.create_datas()
        pin.initConstraintDynamics(self.model, self.data, closure.constraint_models, self.constraint_datas)
        self.settings = pin.ProximalSettings(PROX_ACCURACY, PROX_MU, PROX_MAX_ITER)
        self._zero = np.zeros(self.model.nv)
        # one force vector, filled in place from arrays: no pin.Force per call (``.np`` views its storage)
        self._fext = pin.StdVec_Force(self.model.njoints, pin.Force.Zero())
        self._fext_views = [self._fext[j].np for j in range(self.model.njoints)]

    def acceleration(
        self,
        q: np.ndarray,
        v: np.ndarray,
        tau: np.ndarray,
        fext: pin.StdVec_Force | np.ndarray | None = None,
    ) -> np.ndarray:
        """Tree accelerations [rad/s^2] of the closed chain under joint torques ``tau`` (nv,).

        External spatial forces ``fext`` (local joint frames [N, N m]; a
        ``pin.StdVec_Force`` or an array (njoints, 6) of ``[f, tau]``) enter as
        their generalized force ``J^T f = rnea(q, v, 0) - rnea(q, v, 0, fext)``,
        since ``constraintDynamics`` takes none.
        """
        model, data = self.model, self.data
        if isinstance(fext, np.ndarray):
            for view, f in zip(self._fext_views, fext, strict=True):
                view[:] = f
            fext = self._fext
        if fext is not None:
            zero = self._zero
            tau = tau + pin.rnea(model, data, q, v, zero) - pin.rnea(model, data, q, v, zero, fext)
        return pin.constraintDynamics(
            model, data, q, v, tau, self.closure.constraint_models, self.constraint_datas, self.settings
        )


def force_vector(forces: np.ndarray) -> pin.StdVec_Force:
    """Pinocchio's force vector from an array (njoints, 6) of ``[f, tau]`` in local joint frames."""
    vec = pin.StdVec_Force()
    for f in forces:
        vec.append(pin.Force(f))
    return vec
