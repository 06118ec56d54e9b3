r"""A closed kinematic chain on Pinocchio: any open-chain URDF plus its loop description.

:class:`ClosedChain` loads the open chain, closes it with
:class:`~rr4rr_pin.chain.closure.LoopClosure` and maps the actuated
coordinates :math:`\theta` (one per actuated 1-DoF joint, in the order of the
:class:`~rr4rr_pin.chain.loops.LoopDescription`) to the full tree state
:math:`(q, v, \dot v)` and back. Nothing here assumes ``nq == nv``:
configurations change through ``pin.integrate`` and start at ``pin.neutral``.

Passive joints are solved from the loop closure by Newton iterations (warm
started along a batch, so a trajectory stays on one assembly branch). At load
time the chain also checks whether the passive coordinates are an *affine*
function of the actuated ones, :math:`q_p = c + G\theta` (a parallelogram
passes, a general four-bar does not); the batched paths then use that
verified map.

Inverse dynamics (virtual work): with :math:`S = \partial v / \partial\dot\theta`
(the actuated identity stacked with :math:`G = -J_p^+ J_a`), the actuator
torques of the closed chain are

.. math::

    \tau_a = S^T\,\mathrm{RNEA}(q, v, \dot v, f_{ext} + \textstyle\sum f_{elements}),

since the constraint forces :math:`J_c^T\lambda` do no work on loop-consistent
motions (:math:`J_c S = 0`).
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from collections.abc import Sequence
from pathlib import Path
from typing import Literal

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..checks import expects, finite_result
from ..errors import ParameterError, Rr4rrError, ShapeError
from ..samples import as_samples, unbatch
from .batched import BatchedTree
from .closure import ConstrainedDynamics, LoopClosure, force_vector
from .dynamics import ChainDynamics
from .forces import ForceElement, joint_id, total_wrenches
from .loops import LoopDescription, q_order, reference_hint

#: Tolerance [-] of the load-time check that the passive map is affine.
AFFINE_TOL = 1e-11
#: Closure residual [m] above which a Newton solve counts as failed.
CLOSURE_TOL = 1e-12
#: Largest step of the actuated coordinates [rad or m] of the continuation (predictor-corrector)
#: that carries a closed configuration to the next sample, so that the solve stays on one
#: assembly branch and the passive angles stay continuous (no jumps by whole turns).
CONTINUATION_STEP = 0.1

#: Fewer samples than this run ``pin.rnea`` one by one (cheaper than building a ``pin.ModelPool``).
BATCH_MIN = 8
#: :class:`ChainDynamics` kept per chain (one per set of force elements, the most recent).
DYNAMICS_CACHE = 4

Method = Literal["auto", "newton"]

#: Most verified affine maps kept per process (:func:`kinematic_key` -> ``(c, G)`` or ``None``).
AFFINE_CACHE_SIZE = 256
_AFFINE_CACHE: OrderedDict[str, tuple[np.ndarray, np.ndarray] | None] = OrderedDict()
#: Model vectors that are dynamics, not kinematics (zeroed in :func:`kinematic_key`; absent ones skipped).
_DYNAMIC_FIELDS = (
    "armature",
    "damping",
    "friction",
    "rotorInertia",
    "rotorGearRatio",
    "effortLimit",
    "velocityLimit",
    "lowerEffortLimit",
    "upperEffortLimit",
    "lowerVelocityLimit",
    "upperVelocityLimit",
    "lowerDryFrictionLimit",
    "upperDryFrictionLimit",
)


def kinematic_key(model: pin.Model, description: LoopDescription, reference: np.ndarray, n: int) -> str:
    """A digest of everything the affine-map check reads, and nothing else.

    The check (:meth:`ClosedChain._check_affine_map`) depends on the model's
    kinematics: the joints with all their parameters (types, axes, parents,
    placements, mimic relations), the position limits it samples within and
    the frames the loops close; and on the loop description, the reference
    configuration and the sample count. The digest serializes a copy of the
    model whose inertias, rotor and friction data, effort and velocity limits
    and gravity are set to zero, so robots that differ only in those (another
    payload, other motors) share one verified map.
    """
    kinematics = model.copy()
    for j in range(kinematics.njoints):
        kinematics.inertias[j] = pin.Inertia.Zero()
    for i in range(len(kinematics.frames)):
        frame = kinematics.frames[i]
        frame.inertia = pin.Inertia.Zero()
        kinematics.frames[i] = frame
    for name in _DYNAMIC_FIELDS:
        if hasattr(kinematics, name):
            setattr(kinematics, name, np.zeros_like(getattr(kinematics, name)))
    kinematics.gravity = pin.Motion.Zero()
    h = hashlib.sha256(kinematics.saveToString().encode())
    h.update(np.ascontiguousarray(reference, dtype=float).tobytes())
    h.update(f"{description.actuated!r}|{description.loops!r}|{n}".encode())
    return h.hexdigest()


METHODS = ("auto", "newton")


class ClosedChain:
    """A closed chain: a Pinocchio model of its open-chain equivalent, its loops, its actuators.

    Coordinates: a tree configuration ``q`` (nq,) is in Pinocchio's order, by
    joint index (the URDF's tree order, depth first; joint ``j`` holds
    ``q[model.idx_qs[j] : model.idx_qs[j] + model.nqs[j]]``; list it with
    ``[model.names[j] for j in range(1, model.njoints)]``), velocities ``v``
    (nv,) likewise by ``model.idx_vs``. The actuated coordinates ``theta``
    (na,) or (N, na) [rad or m] follow the order of ``description.actuated``,
    whatever their order in ``q`` (:attr:`actuated_q` maps one to the other).

    The assembly branch is fixed by continuation from :attr:`reference`, a
    closed configuration found at load time by Newton from ``reference``, else
    from the description's ``reference``, else from the zero configuration
    ``pin.neutral``; a chain none of which closes is refused (see
    ``docs/chains.md``).

    Args:
        model: the open-chain model (e.g. ``pin.buildModelFromUrdf``).
        description: loops and actuated joints (and optionally a reference).
        gravity: gravity vector [m/s^2] in world axes; ``None`` keeps ``model.gravity``.
        affine_samples: configurations sampled for the affine-map check (0 skips it).
        reference: a tree configuration (nq,) [rad or m] on the wanted assembly
            branch (closed by Newton at load time); ``None`` takes
            ``description.reference``, or ``pin.neutral`` if that is ``None`` too.

    Raises:
        ShapeError: a ``reference=`` argument that is not of shape (nq,).
        ParameterError: a description's reference of another length than nq, a
            non-finite reference, or one (or the zero configuration) that does
            not assemble; the message lists the joint order of ``q``.

    Attributes:
        model, data: the Pinocchio model (with ``gravity`` set) and its data.
        closure: the :class:`LoopClosure`.
        actuated_v, passive_v: indices of actuated / passive coordinates in the velocity space.
        actuated_q: indices of the actuated coordinates in the configuration (1-DoF joints).
        affine_map: ``(c, G)`` with ``q_p = c + G theta`` if verified, else ``None``.
        reference: the closed configuration that fixes the assembly branch: every
            batch is reached from it by continuation.
    """

    @expects(model=pin.Model, description=LoopDescription)
    def __init__(
        self,
        model: pin.Model,
        description: LoopDescription,
        gravity: ArrayLike | None = None,
        affine_samples: int = 6,
        reference: ArrayLike | None = None,
    ) -> None:
        self.model = model
        if gravity is not None:
            g = np.asarray(gravity, dtype=float)
            if g.shape != (3,) or not np.all(np.isfinite(g)):
                raise ParameterError(f"gravity must be a finite 3-vector [m/s^2], got {gravity!r}")
            self.model.gravity = pin.Motion(g, np.zeros(3))
        self.description = description
        self.data = model.createData()
        self.closure = LoopClosure(model, description.loops, self.data)
        ids = [joint_id(model, name, "actuated joint") for name in description.actuated]
        for name, j in zip(description.actuated, ids, strict=True):
            if model.nqs[j] != 1 or model.nvs[j] != 1:
                raise ParameterError(
                    f"actuated joint {name!r} of model {model.name!r} must be 1-DoF with nq = nv = 1, "
                    f"got nq = {model.nqs[j]}, nv = {model.nvs[j]}"
                )
        self.actuated_q = np.array([model.idx_qs[j] for j in ids], dtype=int)
        self.actuated_v = np.array([model.idx_vs[j] for j in ids], dtype=int)
        self.passive_v = np.array(sorted(set(range(model.nv)) - set(self.actuated_v.tolist())), dtype=int)
        self.passive_joints = [j for j in range(1, model.njoints) if j not in ids and model.nvs[j] > 0]
        self._fd: ConstrainedDynamics | None = None
        self._dynamics: list[ChainDynamics] = []  # the last few, by the identity of their elements
        self._tree: BatchedTree | None = None  # batched placements, built at the first dynamics
        self.urdf_path: Path | None = None  # the URDF read by from_files (the viewer draws its visuals)
        self.reference = self._reference(reference)
        self.affine_map = self._cached_affine_map(affine_samples) if affine_samples else None

    @classmethod
    def from_files(
        cls,
        urdf: str | Path | None = None,
        loops: str | Path | None = None,
        gravity: ArrayLike | None = None,
        reference: ArrayLike | None = None,
    ) -> ClosedChain:
        """Load a URDF and its loop sidecar (``loops``; the URDF may be named inside it).

        Args:
            urdf: the URDF of the open-chain equivalent; ``None`` takes the sidecar's ``urdf``.
            loops: the loop sidecar (``.toml``, ``.yaml``; see :mod:`~rr4rr_pin.chain.loops`).
            gravity: gravity vector [m/s^2] in world axes; ``None`` keeps Pinocchio's default (-9.81 along z).
            reference: a tree configuration (nq,) [rad or m] on the wanted assembly
                branch, in Pinocchio's ``q`` order; it overrides the sidecar's
                ``reference``; ``None`` takes that, or ``pin.neutral``.

        Raises:
            ParameterError: a missing file, an invalid sidecar, names that are not in the URDF,
                or a reference (or zero configuration) that does not assemble.
            ShapeError: a ``reference`` that is not of shape (nq,).
        """
        if loops is None:
            raise ParameterError("a closed chain needs its loop description file (loops=...)")
        description = LoopDescription.load(loops)
        path = Path(urdf) if urdf is not None else description.urdf
        if path is None:
            raise ParameterError(f"{loops} names no urdf and none was given")
        if not Path(path).is_file():
            raise ParameterError(f"URDF not found: {path}")
        chain = cls(pin.buildModelFromUrdf(str(path)), description, gravity, reference=reference)
        chain.urdf_path = Path(path)
        return chain

    @property
    def n_actuated(self) -> int:
        """Number of actuated coordinates."""
        return len(self.actuated_v)

    # ------------------------------------------------------------------ coordinates
    def neutral(self) -> np.ndarray:
        """Pinocchio's neutral configuration of the tree (nq,)."""
        return pin.neutral(self.model)

    def closed_configuration(self, theta: ArrayLike, guess: ArrayLike | None = None) -> np.ndarray:
        """Tree configurations that close the loops (the general solve).

        Without a ``guess``, sample 0 is reached from :attr:`reference` and every
        later sample from the previous one by continuation: the actuated
        coordinates move in steps of at most :data:`CONTINUATION_STEP`, each
        step predicted along the loop's tangent (``v_p = G theta_d``) and
        corrected by Newton. So a batch stays on the reference's assembly
        branch and the passive angles stay continuous.

        Args:
            theta: actuated coordinates [rad or m], (na,) or (N, na).
            guess: tree configuration(s) (nq,) or (N, nq) whose passive entries
                start a direct Newton solve (no continuation).

        Raises:
            Rr4rrError: the loops cannot be closed (an actuated configuration the
                mechanism cannot assemble in, or a singularity on the way).
        """
        th, single = as_samples(theta, "theta", self.n_actuated)
        n, nq = th.shape[0], self.model.nq
        out = np.empty((n, nq))
        if guess is not None:
            g = np.asarray(guess, dtype=float)
            if g.shape not in ((nq,), (n, nq)):
                raise ShapeError(f"guess must have shape ({nq},) or ({n}, {nq}), got {g.shape}")
            start = np.broadcast_to(g, (n, nq))
            for i in range(n):
                q = np.array(start[i])
                q[self.actuated_q] = th[i]
                out[i] = self._newton(q, i, th[i])
            return unbatch(out, single)
        previous = self.reference
        for i in range(n):
            out[i] = previous = self._continue(previous, th[i], i)
        return unbatch(out, single)

    def _newton(self, q: np.ndarray, i: int, theta: np.ndarray) -> np.ndarray:
        q, norm = self.closure.solve_passive(q, self.passive_v)
        if not norm < CLOSURE_TOL:
            raise Rr4rrError(
                f"loop closure failed at sample {i} (theta = {theta.tolist()}): residual {norm:.3g}; "
                "the mechanism cannot assemble there"
            )
        return q

    def _continue(self, q: np.ndarray, theta: np.ndarray, i: int) -> np.ndarray:
        """Carry the closed configuration ``q`` to actuated coordinates ``theta`` (predictor-corrector)."""
        start = q[self.actuated_q]
        steps = max(1, int(np.ceil(np.abs(theta - start).max() / CONTINUATION_STEP)))
        for k in range(1, steps + 1):
            target = start + (theta - start) * (k / steps)
            step = np.zeros(self.model.nv)
            delta = target - q[self.actuated_q]
            step[self.passive_v] = (
                self.closure.passive_velocity_map(q, self.actuated_v, self.passive_v) @ delta
            )
            q = pin.integrate(self.model, q, step)
            q[self.actuated_q] = target
            q = self._newton(q, i, target)
        return q

    def _reference(self, reference: ArrayLike | None) -> np.ndarray:
        """The closed configuration from the ``reference=`` argument, the description's, or pin.neutral."""
        model, nq = self.model, self.model.nq
        if reference is not None:
            q, where = np.array(reference, dtype=float), "the given reference (reference= argument)"
            if q.shape != (nq,):
                raise ShapeError(
                    f"reference must have shape (nq,) = ({nq},) for model {model.name!r}, got {q.shape}; "
                    f"Pinocchio's q order: {q_order(model)}"
                )
        elif self.description.reference is not None:
            q, where = np.array(self.description.reference), "the given reference (the loop file's reference)"
            if q.shape != (nq,):
                raise ParameterError(
                    f"the loop description's reference has {len(q)} values, but model {model.name!r} has "
                    f"nq = {nq}; Pinocchio's q order: {q_order(model)}"
                )
        else:
            q, where = self.neutral(), "its zero configuration pin.neutral"
        if not np.all(np.isfinite(q)):
            raise ParameterError(f"reference must be finite [rad or m], got {q.tolist()}")
        closed, norm = self.closure.solve_passive(q, self.passive_v)
        if not norm < CLOSURE_TOL:
            raise ParameterError(
                f"model {model.name!r} does not assemble at {where}: Newton from it stops at a closure "
                f"residual of {norm:.3g} [m, rad]. The assembly branch is fixed by continuation from a "
                f"closed configuration, so {reference_hint(model)}"
            )
        return closed

    def actuated_coordinates(self, q: ArrayLike) -> np.ndarray:
        """The actuated coordinates ``theta`` of tree configurations (nq,) or (N, nq)."""
        qs, single = as_samples(q, "q", self.model.nq)
        return unbatch(qs[:, self.actuated_q], single)

    def closure_residual(self, q: ArrayLike) -> np.ndarray:
        """Loop-closure error [m, rad] of tree configurations: (rows,) or (N, rows)."""
        qs, single = as_samples(q, "q", self.model.nq)
        return unbatch(np.array([self.closure.residual(qi) for qi in qs]), single)

    def selection_matrix(self, q: np.ndarray | None = None) -> np.ndarray:
        """``S = d v / d theta_d`` (nv, na): the affine map's, or the constraint Jacobian's at ``q``."""
        s = np.zeros((self.model.nv, self.n_actuated))
        s[self.actuated_v, np.arange(self.n_actuated)] = 1.0
        if q is not None:
            s[self.passive_v] = self.closure.passive_velocity_map(q, self.actuated_v, self.passive_v)
        elif self.affine_map is not None:
            s[self.passive_v] = self.affine_map[1]
        else:
            raise ParameterError("q is required: this chain's passive map is not affine")
        return s

    def tree_state(
        self,
        theta: ArrayLike,
        theta_d: ArrayLike | None = None,
        theta_dd: ArrayLike | None = None,
        method: Method = "auto",
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Full tree state ``(q, v, a)`` of the closed chain from the actuated state.

        Args:
            theta: actuated positions, (na,) or (N, na).
            theta_d: actuated velocities, same shape; ``None`` is zero.
            theta_dd: actuated accelerations, same shape; ``None`` is zero.
            method: ``"auto"`` uses the verified affine map when there is one;
                ``"newton"`` solves positions by Newton and velocities and
                accelerations through the constraint Jacobian and drift.

        Returns:
            ``q`` (N, nq), ``v`` and ``a`` (N, nv) (or unbatched for one sample).
        """
        if method not in METHODS:
            raise ParameterError(f"method must be one of {METHODS}, got {method!r}")
        th, single = as_samples(theta, "theta", self.n_actuated)
        thd = np.zeros_like(th) if theta_d is None else self.same_shape(theta_d, "theta_d", th)
        thdd = np.zeros_like(th) if theta_dd is None else self.same_shape(theta_dd, "theta_dd", th)
        n, nv = th.shape[0], self.model.nv
        v, a = np.zeros((n, nv)), np.zeros((n, nv))
        v[:, self.actuated_v], a[:, self.actuated_v] = thd, thdd
        if method == "auto" and self.affine_map is not None:
            c, g = self.affine_map
            q = np.zeros((n, self.model.nq))
            q[:, self.actuated_q] = th
            q[:, self.passive_v] = c + th @ g.T  # affine maps exist only where passive nq == nv
            v[:, self.passive_v] = thd @ g.T
            a[:, self.passive_v] = thdd @ g.T
        else:
            q = np.atleast_2d(self.closed_configuration(th))
            for i in range(n):
                v[i] = self.selection_matrix(q[i]) @ thd[i]
                a[i, self.passive_v] = self.closure.passive_acceleration(
                    q[i], v[i], a[i], self.actuated_v, self.passive_v
                )
        return unbatch(q, single), unbatch(v, single), unbatch(a, single)

    # ------------------------------------------------------------------ dynamics
    def external_forces(self, fext: Sequence[pin.Force] | np.ndarray | None, n: int) -> np.ndarray | None:
        """``fext`` as an array (n, njoints, 6) [N, N m]; a list of ``pin.Force`` applies to every sample.

        Raises:
            ShapeError: wrong shape, or a value that is not finite.
        """
        if fext is None:
            return None
        nj = self.model.njoints
        if isinstance(fext, np.ndarray):
            if fext.shape == (nj, 6):  # one set of forces for every sample
                arr = np.broadcast_to(np.asarray(fext, dtype=float), (n, nj, 6))
            elif fext.shape == (n, nj, 6):
                arr = np.asarray(fext, dtype=float)
            else:
                raise ShapeError(f"fext must have shape ({nj}, 6) or ({n}, {nj}, 6), got {fext.shape}")
        else:
            forces = list(fext)
            if len(forces) != nj:
                raise ShapeError(f"fext must hold one pin.Force per joint ({nj}), got {len(forces)}")
            arr = np.broadcast_to(np.array([f.vector for f in forces], dtype=float), (n, nj, 6))
        if not np.all(np.isfinite(arr)):
            raise ShapeError("fext must be finite")
        return arr

    def inverse_dynamics(
        self,
        theta: ArrayLike,
        theta_d: ArrayLike,
        theta_dd: ArrayLike,
        fext: Sequence[pin.Force] | np.ndarray | None = None,
        elements: Sequence[ForceElement] = (),
        method: Method = "auto",
    ) -> np.ndarray:
        """Actuator torques of the closed chain, by Pinocchio's RNEA and virtual work.

        Args:
            theta: actuated positions, (na,) or (N, na) [rad or m].
            theta_d: actuated velocities, same shape [rad/s or m/s].
            theta_dd: actuated accelerations, same shape [rad/s^2 or m/s^2].
            fext: external spatial forces on the bodies, in each joint's local
                frame [N, N m]: one list of ``njoints`` ``pin.Force`` for every
                sample, or an array (N, njoints, 6) of ``[f, tau]``.
            elements: force elements (springs) acting on the chain.
            method: see :meth:`tree_state`; with ``"newton"`` the projection
                ``S`` is recomputed per sample from the constraint Jacobian.

        Returns:
            Actuator torques [N m or N], same shape as ``theta``.
        """
        th, single = as_samples(theta, "theta", self.n_actuated)
        thd, thdd = self.same_shape(theta_d, "theta_d", th), self.same_shape(theta_dd, "theta_dd", th)
        q, v, a = (np.atleast_2d(x) for x in self.tree_state(th, thd, thdd, method))
        forces = self._forces(q, fext, elements)
        tau_tree = self.tree_torques(q, v, a, forces)
        if method == "auto" and self.affine_map is not None:
            tau = tau_tree @ self.selection_matrix()
        else:
            tau = np.array([t @ self.selection_matrix(qi) for t, qi in zip(tau_tree, q, strict=True)])
        return unbatch(finite_result(tau, "the inverse dynamics"), single)

    def tree_torques(
        self, q: np.ndarray, v: np.ndarray, a: np.ndarray, forces: np.ndarray | None = None
    ) -> np.ndarray:
        """RNEA of the open tree for N states at once, (N, nv) [N m or N].

        Without body forces: Pinocchio's batched ``rneaInParallel`` on one thread
        (the same C++ RNEA as ``pin.rnea``, bitwise). Body forces ``forces``
        (N, njoints, 6), local joint frames, enter linearly: ``rnea(q, v, a, f) =
        rnea(q, v, a) - sum_j J_j^T f_j``, the sum computed for all samples at
        once by :class:`~rr4rr_pin.chain.batched.BatchedTree` (a model with
        other than 1-DoF revolute, continuous or prismatic joints falls back to
        ``pin.rnea`` with ``fext`` sample by sample).

        Args:
            q: tree configurations (N, nq).
            v: tree velocities (N, nv).
            a: tree accelerations (N, nv).
            forces: external body forces [N, N m], or ``None``.
        """
        model, data = self.model, self.data
        n = len(q)
        if n < BATCH_MIN:
            tau = np.array([pin.rnea(model, data, q[i], v[i], a[i]) for i in range(n)]).reshape(n, model.nv)
        else:  # the pool copies the model now, so a model changed since is read afresh
            pool = pin.ModelPool(model, 1)
            tau = np.array(pin.rneaInParallel(1, pool, q.T, v.T, a.T).T)
        if forces is None:
            return tau
        tree = BatchedTree(model)  # built per call, like the pool: never stale
        if tree.supported:
            return tau - tree.generalized_forces(q, forces)
        for i in range(n):
            tau[i] = pin.rnea(model, data, q[i], v[i], a[i], force_vector(forces[i]))
        return tau

    def forward_dynamics(
        self,
        theta: ArrayLike,
        theta_d: ArrayLike,
        tau: ArrayLike,
        fext: Sequence[pin.Force] | np.ndarray | None = None,
        elements: Sequence[ForceElement] = (),
    ) -> np.ndarray:
        """Actuated accelerations from actuator torques, by Pinocchio's constrained ABA.

        The actuator torques act on the actuated joints (the passive joints
        are free); ``fext`` and the elements enter as external body forces.
        Pinocchio's ``constraintDynamics`` (proximal, see
        :mod:`rr4rr_pin.chain.closure`) gives the tree accelerations, of which
        the actuated ones are returned. It runs :meth:`ChainDynamics.accelerations
        <rr4rr_pin.chain.dynamics.ChainDynamics.accelerations>`; an integrator
        calls :meth:`dynamics` once and its ``acceleration`` per step.
        """
        th, single = as_samples(theta, "theta", self.n_actuated)
        thd, taus = self.same_shape(theta_d, "theta_d", th), self.same_shape(tau, "tau", th)
        q, v, _ = (np.atleast_2d(x) for x in self.tree_state(th, thd))
        out = self.dynamics(elements).accelerations(q, v, taus, self.external_forces(fext, len(q)))
        return unbatch(finite_result(out, "the forward dynamics"), single)

    def energy(
        self, theta: ArrayLike, theta_d: ArrayLike, elements: Sequence[ForceElement] = ()
    ) -> dict[str, np.ndarray]:
        """Kinetic, gravity and elastic energy [J] of closed-chain states, and their sum.

        Args:
            theta: actuated positions, (na,) or (N, na) [rad or m].
            theta_d: actuated velocities, same shape [rad/s or m/s].
            elements: force elements (springs) whose potentials make the elastic energy.

        Returns:
            A dict of arrays (N,) [J], or floats [J] for one sample (na,):
            ``"kinetic"`` (``v^T M(q) v / 2``), ``"gravity"`` (Pinocchio's
            potential ``- m g . c``, zero at the world origin), ``"elastic"``
            (the sum of the elements' potentials) and ``"total"``, the sum of
            the three (conserved by an unforced, undamped motion).
        """
        th, single = as_samples(theta, "theta", self.n_actuated)
        thd = self.same_shape(theta_d, "theta_d", th)
        q, v, _ = (np.atleast_2d(x) for x in self.tree_state(th, thd))
        kinetic, gravity, elastic = self.dynamics(elements).energies(q, v)
        out = {
            "kinetic": kinetic,
            "gravity": gravity,
            "elastic": elastic,
            "total": kinetic + gravity + elastic,
        }
        return {k: (float(x[0]) if single else x) for k, x in out.items()}  # type: ignore[misc]

    def dynamics(self, elements: Sequence[ForceElement] = ()) -> ChainDynamics:
        """The chain's forward dynamics and energies under ``elements``, bound once.

        The last :data:`DYNAMICS_CACHE` are kept, found again by the identity of
        their elements (which they hold, so an id is never reused while cached).
        """
        elements = tuple(elements)
        for i, cached in enumerate(self._dynamics):
            if len(cached.elements) == len(elements) and all(
                a is b for a, b in zip(cached.elements, elements, strict=True)
            ):
                self._dynamics.append(self._dynamics.pop(i))
                return cached
        if self._fd is None or self._tree is None:
            self._fd = ConstrainedDynamics(LoopClosure(self.model, self.description.loops))
            self._tree = BatchedTree(self.model)
        found = ChainDynamics(self, self._fd, self._tree, elements)
        self._dynamics = [*self._dynamics[-(DYNAMICS_CACHE - 1) :], found]
        return found

    # ------------------------------------------------------------------ internals
    def _forces(
        self, q: np.ndarray, fext: Sequence[pin.Force] | np.ndarray | None, elements: Sequence[ForceElement]
    ) -> np.ndarray | None:
        for element in elements:
            element.check(self.model)
        return total_wrenches(elements, self.model, self.data, q, self.external_forces(fext, len(q)))

    def same_shape(self, value: ArrayLike, name: str, like: np.ndarray) -> np.ndarray:
        """``value`` as samples of the shape of ``like``, or a :class:`ShapeError` naming it."""
        arr, _ = as_samples(value, name, like.shape[1])
        if arr.shape != like.shape:
            raise ShapeError(f"{name} must have the shape of theta {like.shape}, got {np.shape(value)}")
        return arr

    def joint_ranges(self) -> np.ndarray:
        """Position limits of the actuated coordinates from the model, (na, 2)."""
        lo = self.model.lowerPositionLimit[self.actuated_q]
        hi = self.model.upperPositionLimit[self.actuated_q]
        return np.column_stack((lo, hi))

    def _cached_affine_map(self, n_samples: int) -> tuple[np.ndarray, np.ndarray] | None:
        """:meth:`_check_affine_map`, run once per :func:`kinematic_key` in this process (an exact memo)."""
        key = kinematic_key(self.model, self.description, self.reference, n_samples)
        if key in _AFFINE_CACHE:
            _AFFINE_CACHE.move_to_end(key)
        else:
            found = self._check_affine_map(n_samples)
            if found is not None:
                for arr in found:
                    arr.setflags(write=False)  # shared by every chain of these kinematics
            _AFFINE_CACHE[key] = found
            if len(_AFFINE_CACHE) > AFFINE_CACHE_SIZE:
                _AFFINE_CACHE.popitem(last=False)
        return _AFFINE_CACHE[key]

    def _check_affine_map(self, n_samples: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray] | None:
        """Verify on sampled configurations that ``q_p = c + G theta``; return ``(c, G)`` or ``None``.

        Each sample is closed by Newton; the map is accepted when the velocity
        maps ``G`` agree at all samples, the offsets ``q_p - G theta`` agree,
        and the drift ``gamma`` vanishes at random loop-consistent velocities,
        all within :data:`AFFINE_TOL`. It requires passive joints with
        ``nq == nv``.
        """
        model = self.model
        if any(model.nqs[j] != model.nvs[j] for j in self.passive_joints):
            return None
        ranges = self.joint_ranges()
        lo = np.where(np.isfinite(ranges[:, 0]) & (np.abs(ranges[:, 0]) < 1e3), ranges[:, 0], -1.0)
        hi = np.where(np.isfinite(ranges[:, 1]) & (np.abs(ranges[:, 1]) < 1e3), ranges[:, 1], 1.0)
        rng = np.random.default_rng(seed)
        thetas = rng.uniform(lo, hi, size=(n_samples, self.n_actuated))
        qs, maps = [], []
        for theta in thetas:
            try:
                q = self._continue(self.reference, theta, 0)
            except Rr4rrError:
                return None
            qs.append(q)
            maps.append(self.closure.passive_velocity_map(q, self.actuated_v, self.passive_v))
        g = maps[0]
        if max(np.abs(m - g).max() for m in maps) > AFFINE_TOL:
            return None
        offsets = np.array([q[self.passive_v] for q in qs]) - thetas @ g.T
        c = offsets.mean(axis=0)
        if np.abs(offsets - c).max() > AFFINE_TOL:
            return None
        for q in qs:
            v = np.zeros(model.nv)
            v[self.actuated_v] = rng.normal(size=self.n_actuated)
            v[self.passive_v] = g @ v[self.actuated_v]
            if np.abs(self.closure.drift(q, v)).max() > AFFINE_TOL:
                return None
        return c, g
