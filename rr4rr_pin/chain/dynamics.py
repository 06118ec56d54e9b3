r"""Forward dynamics and energy of a closed chain, with its force elements bound once.

:class:`ChainDynamics` is what :meth:`ClosedChain.forward_dynamics
<rr4rr_pin.chain.closed_chain.ClosedChain.forward_dynamics>` and
:meth:`~rr4rr_pin.chain.closed_chain.ClosedChain.energy` run, and what an
integrator calls once per right-hand side (:meth:`ChainDynamics.acceleration`).
Its per-sample cost is near Pinocchio's own:

* the force elements are bound to the model once
  (:meth:`~rr4rr_pin.chain.forces.ForceElement.bind`: anchors, axes, joint ids);
* the world placements of the joints they read come from the sample's
  ``pin.forwardKinematics`` (``data.oMi``) for a few samples, from the chain's
  :class:`~rr4rr_pin.chain.batched.BatchedTree` (built once) for
  :data:`PLACEMENTS_BATCH_MIN` or more; then the elements' wrenches are one numpy formula
  over all the samples;
* external body forces reach Pinocchio through one force vector filled in
  place (:class:`~rr4rr_pin.chain.closure.ConstrainedDynamics`): no
  ``pin.Force`` per sample.

Per sample the tree accelerations are Pinocchio's constrained ABA under the
actuator torques on the actuated joints and the generalized force of the body
forces :math:`f` (elements plus ``fext``),

.. math::

    \tau_{tree} = S_a\,\tau + \sum_j J_j^T f_j, \qquad
    \sum_j J_j^T f_j = \mathrm{RNEA}(q, v, 0) - \mathrm{RNEA}(q, v, 0, f),

:func:`reference_accelerations` is the general path it replaced (batched
numpy placements per call, a ``pin.Force`` vector built per sample), kept as
its cross-check: ``tests/test_dynamics.py`` holds the two equal to 1e-12. The
energies are Pinocchio's kinetic energy :math:`\tfrac12 v^T M v`, its
gravity potential :math:`-\sum_i m_i\, g \cdot c_i` and the elements'
potentials [J]. A chain's kinematics are fixed once it is built (its affine map
and constraint models are too): the bound constants follow the model as it was
at binding.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..errors import ShapeError
from .batched import BatchedTree
from .closure import ConstrainedDynamics, force_vector
from .forces import ForceElement, bound_wrenches, total_wrenches

if TYPE_CHECKING:
    from .closed_chain import ClosedChain

#: From this many samples on, the joint placements are batched numpy (:class:`BatchedTree`), not read
#: from Pinocchio's ``data.oMi`` sample by sample (measured on the RR-4R-R: the batch costs about 0.1 ms
#: plus 1.5 us per sample, the reads 4-7 us per sample; they break even near 25 samples).
PLACEMENTS_BATCH_MIN = 32


class ChainDynamics:
    """The forward dynamics and energies of a closed chain under a fixed set of force elements.

    Args:
        chain: the closed chain.
        constrained: its constrained ABA (shared by every :class:`ChainDynamics` of the chain).
        tree: its batched placements (shared likewise).
        elements: force elements (springs) acting on the chain; checked and bound here.

    Attributes:
        elements: the elements, as given.
        joints: the joints whose world placements the elements read.
    """

    def __init__(
        self,
        chain: ClosedChain,
        constrained: ConstrainedDynamics,
        tree: BatchedTree,
        elements: Sequence[ForceElement] = (),
    ) -> None:
        model = chain.model
        self.chain, self.model, self.constrained, self.tree = chain, model, constrained, tree
        self.elements = tuple(elements)
        self.bound = [element.bind(model) for element in self.elements]
        self.joints = tuple(sorted({j for b in self.bound for j in b.joints}))
        self.data = model.createData()
        self._tau = np.zeros(model.nv)
        self._affine = self._affine_state_maps(chain)
        self._single = self._new_buffers(1)  # one sample's placements, refilled per call

    # ------------------------------------------------------------------ one sample
    def acceleration(
        self, theta: ArrayLike, theta_d: ArrayLike, tau: ArrayLike, fext: np.ndarray | None = None
    ) -> np.ndarray:
        """Actuated accelerations (na,) of one state: the integrator's right-hand side.

        The same computation as :meth:`accelerations` on one sample, without its batch set-up.

        Args:
            theta: actuated positions (na,) [rad or m].
            theta_d: actuated velocities (na,) [rad/s or m/s].
            tau: actuator torques (na,) [N m or N].
            fext: external body forces (njoints, 6) [N, N m] in local joint frames, or ``None``.

        Raises:
            ShapeError: an argument of the wrong shape, or a state or torque that is not finite.
        """
        th, thd, ta = self._one(theta, "theta"), self._one(theta_d, "theta_d"), self._one(tau, "tau")
        q, v = self.loop_state(th[None], thd[None])
        forces = self.wrenches(q, None if fext is None else fext[None])
        chain = self.chain
        self._tau[chain.actuated_v] = ta
        acc = self.constrained.acceleration(q[0], v[0], self._tau, None if forces is None else forces[0])
        out = acc[chain.actuated_v]
        if not np.isfinite(out).all():  # only then pay for naming the culprit
            for x, name in ((th, "theta"), (thd, "theta_d"), (ta, "tau")):
                if not np.isfinite(x).all():
                    raise ShapeError(f"{name} must be finite, got {x.tolist()}")
        return out

    def energy(self, theta: ArrayLike, theta_d: ArrayLike) -> tuple[float, float, float]:
        """``(kinetic, gravity, elastic)`` energies [J] of one state (na,), as :meth:`energies`."""
        th, thd = self._one(theta, "theta"), self._one(theta_d, "theta_d")
        if not (np.isfinite(th).all() and np.isfinite(thd).all()):
            raise ShapeError(f"theta and theta_d must be finite, got {th.tolist()} and {thd.tolist()}")
        kinetic, gravity, elastic = self.energies(*self.loop_state(th[None], thd[None]))
        return float(kinetic[0]), float(gravity[0]), float(elastic[0])

    def loop_state(self, theta: np.ndarray, theta_d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tree ``(q, v)``, (N, nq) and (N, nv), of actuated states (N, na), unchecked.

        With the chain's verified affine map ``q_p = c + G theta``, ``v_p = G
        theta_d`` (as :meth:`ClosedChain.tree_state
        <rr4rr_pin.chain.closed_chain.ClosedChain.tree_state>`), written as
        ``q = q_0 + theta A_q`` and ``v = theta_d A_v`` with the actuated
        identity and ``G^T`` in ``A``: the same sums, as the added terms are exact
        zeros. Without one, ``tree_state`` itself.
        """
        if self._affine is None:
            q, v, _ = self.chain.tree_state(theta, theta_d)
            return np.atleast_2d(q), np.atleast_2d(v)
        q0, a_q, a_v = self._affine
        return q0 + theta @ a_q, theta_d @ a_v

    @staticmethod
    def _affine_state_maps(chain: ClosedChain) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """``(q_0, A_q, A_v)`` of :meth:`loop_state`, or ``None`` without an affine map."""
        if chain.affine_map is None:
            return None
        c, g = chain.affine_map
        na, nq, nv = chain.n_actuated, chain.model.nq, chain.model.nv
        q0, a_q, a_v = np.zeros(nq), np.zeros((na, nq)), np.zeros((na, nv))
        q0[chain.passive_v] = c  # affine maps exist only where passive nq == nv
        a_q[np.arange(na), chain.actuated_q] = 1.0
        a_q[:, chain.passive_v] = g.T
        a_v[np.arange(na), chain.actuated_v] = 1.0
        a_v[:, chain.passive_v] = g.T
        return q0, a_q, a_v

    def _one(self, value: ArrayLike, name: str) -> np.ndarray:
        arr = np.asarray(value, dtype=float)
        if arr.shape != (self.chain.n_actuated,):
            raise ShapeError(f"{name} must have shape ({self.chain.n_actuated},), got {arr.shape}")
        return arr

    # ------------------------------------------------------------------ N samples
    def accelerations(
        self, q: np.ndarray, v: np.ndarray, tau: np.ndarray, fext: np.ndarray | None = None
    ) -> np.ndarray:
        """Actuated accelerations (N, na) [rad/s^2 or m/s^2] of tree states under actuator torques.

        Args:
            q: closed tree configurations (N, nq).
            v: loop-consistent tree velocities (N, nv).
            tau: actuator torques (N, na) [N m or N].
            fext: external body forces (N, njoints, 6) [N, N m] in local joint frames, or ``None``.
        """
        forces = self.wrenches(q, fext)
        av = self.chain.actuated_v
        out = np.empty((len(q), len(av)))
        for i in range(len(q)):
            self._tau[av] = tau[i]
            acc = self.constrained.acceleration(q[i], v[i], self._tau, None if forces is None else forces[i])
            out[i] = acc[av]
        return out

    def wrenches(self, q: np.ndarray, fext: np.ndarray | None = None) -> np.ndarray | None:
        """``fext`` plus the elements' wrenches (N, njoints, 6) [N, N m] at ``q`` (N, nq), or ``None``."""
        rot = pos = None
        if self.joints and len(q) >= PLACEMENTS_BATCH_MIN and self.tree.supported:
            rot, pos = self.tree.placements(q)
        elif self.joints:
            rot, pos = self._placements(q)
        return bound_wrenches(self.bound, q, rot, pos, fext)

    def energies(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Kinetic, gravity and elastic energies [J], each (N,), of tree states ``q`` (N, nq) and ``v``."""
        model, data = self.model, self.data
        n = len(q)
        kinetic, gravity = np.empty(n), np.empty(n)
        rot, pos = self._buffers(n)
        for i in range(n):
            pin.forwardKinematics(model, data, q[i], v[i])
            kinetic[i] = pin.computeKineticEnergy(model, data)
            gravity[i] = pin.computePotentialEnergy(model, data)
            self._read(i, rot, pos)
        elastic = np.zeros(n)
        for element in self.bound:
            elastic = elastic + element.potential(q, rot, pos)
        return kinetic, gravity, elastic

    # ------------------------------------------------------------------ placements
    def _placements(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World rotations and origins of :attr:`joints` (others identity, zero) by ``forwardKinematics``."""
        model, data = self.model, self.data
        rot, pos = self._buffers(len(q))
        for i in range(len(q)):
            pin.forwardKinematics(model, data, q[i])
            self._read(i, rot, pos)
        return rot, pos

    def _buffers(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        return self._single if n == 1 else self._new_buffers(n)

    def _new_buffers(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        nj = self.model.njoints
        rot = np.zeros((n, nj, 3, 3))
        rot[:] = np.eye(3)
        return rot, np.zeros((n, nj, 3))

    def _read(self, i: int, rot: np.ndarray, pos: np.ndarray) -> None:
        """Copy ``data.oMi`` of :attr:`joints` into sample ``i`` of ``rot`` and ``pos``."""
        omi = self.data.oMi
        for j in self.joints:
            placement = omi[j]
            rot[i, j] = placement.rotation
            pos[i, j] = placement.translation


def reference_accelerations(
    chain: ClosedChain,
    constrained: ConstrainedDynamics,
    q: np.ndarray,
    v: np.ndarray,
    tau: np.ndarray,
    fext: np.ndarray | None = None,
    elements: Sequence[ForceElement] = (),
) -> np.ndarray:
    """The general path of :meth:`ChainDynamics.accelerations`, its cross-check (same arguments).

    Every call checks the elements, computes their wrenches through
    :func:`~rr4rr_pin.chain.forces.total_wrenches` (the batched numpy joint
    placements) and gives them to Pinocchio as a ``pin.StdVec_Force`` built
    per sample (:func:`~rr4rr_pin.chain.closure.force_vector`).
    """
    model = chain.model
    for element in elements:
        element.check(model)
    forces = total_wrenches(elements, model, chain.data, q, fext)
    av = chain.actuated_v
    out = np.empty((len(q), len(av)))
    for i in range(len(q)):
        tau_tree = np.zeros(model.nv)
        tau_tree[av] = tau[i]
        vector = None if forces is None else force_vector(forces[i])
        out[i] = constrained.acceleration(q[i], v[i], tau_tree, vector)[av]
    return out
