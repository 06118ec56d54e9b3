r"""Forward dynamics and energy of a closed chain, with its force elements bound once.

:class:`ChainDynamics` is what :meth:`ClosedChain.forward_dynamics
<rr4rr_pin.chain.closed_chain.ClosedChain.forward_dynamics>` and
:meth:`~rr4rr_pin.chain.closed_chain.ClosedChain.energy` run, and what an
integrator calls once per right-hand side (:meth:`ChainDynamics.acceleration`).
Its per-sample cost is near Pinocchio's own:

* the force elements are bound to the model once
  (:meth:`~rr4rr_pin.chain.forces.ForceElement.bind`: anchors, axes, joint ids);
* the world placements of the joints they read come from the sample's
  ``pin.forwardKinematics`` (``data.oMi``), then the elements' wrenches are one
  numpy formula over all the samples;
* external body forces reach Pinocchio through one force vector filled in
  place (:class:`~rr4rr_pin.chain.closure.ConstrainedDynamics`): no
  ``pin.Force`` per sample.

Per sample the tree accelerations are Pinocchio's constrained ABA under the
actuator torques on the actuated joints and the generalized force of the body
forces :math:`f` (elements plus ``fext``),

.. math::

    \tau_{tree} = S_a\,\tau + \sum_j J_j^T f_j, \qquad
    \sum_j J_j^T f_j = \mathrm{RNEA}(q, v, 0) - \mathrm{RNEA}(q, v, 0, f),

and the energies are Pinocchio's kinetic energy :math:`\tfrac12 v^T M v`, its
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
from .closure import ConstrainedDynamics
from .forces import ForceElement, bound_wrenches

if TYPE_CHECKING:
    from .closed_chain import ClosedChain


class ChainDynamics:
    """The forward dynamics and energies of a closed chain under a fixed set of force elements.

    Args:
        chain: the closed chain.
        constrained: its constrained ABA (shared by every :class:`ChainDynamics` of the chain).
        elements: force elements (springs) acting on the chain; checked and bound here.

    Attributes:
        elements: the elements, as given.
        joints: the joints whose world placements the elements read.
    """

    def __init__(
        self, chain: ClosedChain, constrained: ConstrainedDynamics, elements: Sequence[ForceElement] = ()
    ) -> None:
        model = chain.model
        self.chain, self.model, self.constrained = chain, model, constrained
        self.elements = tuple(elements)
        self.bound = [element.bind(model) for element in self.elements]
        self.joints = tuple(sorted({j for b in self.bound for j in b.joints}))
        self.data = model.createData()
        self._tau = np.zeros(model.nv)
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
        q, v = self.chain.loop_state(th[None], thd[None])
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
        kinetic, gravity, elastic = self.energies(*self.chain.loop_state(th[None], thd[None]))
        return float(kinetic[0]), float(gravity[0]), float(elastic[0])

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
        if self.joints:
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
