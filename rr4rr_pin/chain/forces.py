r"""Force elements of a closed chain, attached by the frame and joint names of its model.

A force element (a spring, a balancing couple) acts on the bodies of a
Pinocchio model. It gives, for tree configurations ``q`` (N, nq):

* its *wrenches*: spatial forces ``[f, tau]`` on each joint's body, in the
  joint's local frame (Pinocchio's ``fext`` convention), (N, njoints, 6);
* its *potential* energy [J], (N,), so that the energy of a free motion is
  conserved and checkable.

:class:`PointToPointSpring` is a linear spring between two points, each fixed
on a body (a frame plus an offset in that frame):

.. math::

    d = \lVert p_a - p_b \rVert, \qquad F = k (d - l_0), \qquad
    V = \tfrac12 k (d - l_0)^2,

pulling ``b`` towards ``a`` with ``F > 0`` (tension). :class:`JointCouple` is
an internal couple ``M(q_j)`` about the axis of a 1-DoF revolute joint
``j``, acting ``-M`` on its child body and ``+M`` on its parent (a torsional
spring, or any moment that depends on the joint angle alone), with potential
``V(q_j)`` such that ``dV/dq_j = M``. Elements on bodies merged into the
universe (locked joints of a reduced model) act on the ground and are dropped,
as Pinocchio drops ``fext[0]``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..errors import ParameterError
from .batched import cross_rows, joint_placements, rotate
from .closure import frame_id


class ForceElement(ABC):
    """Something that puts forces on the bodies of a model and stores energy."""

    @abstractmethod
    def wrenches(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """Spatial forces on the bodies, (N, njoints, 6), local joint frames [N, N m]."""

    @abstractmethod
    def potential(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """Potential energy [J], (N,)."""

    def check(self, model: pin.Model) -> None:  # noqa: B027 - an element may fit every model
        """Raise :class:`ParameterError` if the element does not fit ``model`` (names both)."""


def joint_id(model: pin.Model, name: str, what: str = "joint") -> int:
    """The id of joint ``name``; a :class:`ParameterError` naming the model and its joints if absent."""
    if not model.existJointName(name):
        raise ParameterError(
            f"{what} {name!r} is not a joint of model {model.name!r}; its joints: {list(model.names)[1:]}"
        )
    return int(model.getJointId(name))


@dataclass(frozen=True)
class PointToPointSpring(ForceElement):
    """A linear spring between a point on one body and a point on another.

    Attributes:
        frame_a, frame_b: the frames the two ends are fixed to.
        stiffness: ``k`` [N/m], > 0.
        free_length: ``l_0`` [m], >= 0.
        offset_a, offset_b: the ends in their frames [m] (default the frame origins).
    """

    frame_a: str
    frame_b: str
    stiffness: float
    free_length: float
    offset_a: tuple[float, float, float] = (0.0, 0.0, 0.0)
    offset_b: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def check(self, model: pin.Model) -> None:
        """Both frames exist in ``model``."""
        frame_id(model, self.frame_a, "spring end frame_a")
        frame_id(model, self.frame_b, "spring end frame_b")

    def _anchors(self, model: pin.Model) -> list[tuple[int, np.ndarray]]:
        """``(joint id, point in the joint frame)`` of the two ends."""
        out = []
        for name, offset, what in (
            (self.frame_a, self.offset_a, "frame_a"),
            (self.frame_b, self.offset_b, "frame_b"),
        ):
            frame = model.frames[frame_id(model, name, f"spring end {what}")]
            out.append((int(frame.parentJoint), frame.placement.act(np.asarray(offset, dtype=float))))
        return out

    def endpoints(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World positions of the two ends [m], each (N, 3)."""
        (ja, la), (jb, lb) = self._anchors(model)
        rot, pos = joint_placements(model, data, q)
        return pos[:, ja] + rotate(rot[:, ja], la), pos[:, jb] + rotate(rot[:, jb], lb)

    def length(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """Spring length ``d`` [m], (N,)."""
        pa, pb = self.endpoints(model, data, q)
        return np.linalg.norm(pa - pb, axis=1)

    def wrenches(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """``F (p_a - p_b)/d`` on body b at its end, the reaction on body a."""
        (ja, la), (jb, lb) = self._anchors(model)
        rot, pos = joint_placements(model, data, q)
        n = len(rot)
        rot_a, rot_b, pos_a, pos_b = rot[:, ja], rot[:, jb], pos[:, ja], pos[:, jb]
        pa = pos_a + rotate(rot_a, la)
        pb = pos_b + rotate(rot_b, lb)
        d = np.linalg.norm(pa - pb, axis=1, keepdims=True)
        force = self.stiffness * (d - self.free_length) * (pa - pb) / d  # on b [N], world axes
        out = np.zeros((n, model.njoints, 6))
        fb = np.einsum("nji,nj->ni", rot_b, force)  # into the local frames
        fa = -np.einsum("nji,nj->ni", rot_a, force)
        out[:, jb, :3] += fb
        out[:, jb, 3:] += cross_rows(lb, fb)
        out[:, ja, :3] += fa
        out[:, ja, 3:] += cross_rows(la, fa)
        out[:, 0] = 0.0  # the ground takes no force
        return out

    def potential(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """``k (d - l_0)^2 / 2`` [J]."""
        return 0.5 * self.stiffness * (self.length(model, data, q) - self.free_length) ** 2


@dataclass(frozen=True)
class JointCouple(ForceElement):
    """An internal couple ``M(q_j)`` about a 1-DoF revolute joint, between its parent and child bodies.

    Attributes:
        joint: the joint's name.
        moment: ``M(q_j)`` [N m], vectorized over joint angles [rad]; the
            couple is ``-M`` on the child, ``+M`` on the parent (a spring with
            ``M = k (q_j - q_0)`` resists the joint's motion).
        energy: ``V(q_j)`` [J] with ``dV/dq_j = M``.
    """

    joint: str
    moment: Callable[[np.ndarray], np.ndarray] = field(compare=False)
    energy: Callable[[np.ndarray], np.ndarray] = field(compare=False)

    def check(self, model: pin.Model) -> None:
        """The joint exists and is 1-DoF (nq = nv = 1)."""
        j = joint_id(model, self.joint, "couple joint")
        if model.nqs[j] != 1 or model.nvs[j] != 1:
            raise ParameterError(
                f"couple joint {self.joint!r} of model {model.name!r} must be 1-DoF (nq = nv = 1), "
                f"got nq = {model.nqs[j]}, nv = {model.nvs[j]}"
            )

    def _axis(self, model: pin.Model, j: int) -> np.ndarray:
        """The joint's axis in its own frame (the angular part of its motion subspace)."""
        data = model.createData()
        pin.forwardKinematics(model, data, pin.neutral(model))
        axis = np.asarray(data.joints[j].S).reshape(6, -1)[3:, 0]
        if np.linalg.norm(axis) < 0.5:
            raise ParameterError(f"couple joint {self.joint!r} of model {model.name!r} is not revolute")
        return axis

    def angle(self, model: pin.Model, q: np.ndarray) -> np.ndarray:
        """The joint angle [rad], (N,)."""
        self.check(model)
        j = model.getJointId(self.joint)
        return np.atleast_2d(q)[:, model.idx_qs[j]]

    def wrenches(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """``-M`` on the child body about the axis, ``+M`` on the parent body."""
        theta = self.angle(model, q)
        j = int(model.getJointId(self.joint))
        axis = self._axis(model, j)
        moment = np.asarray(self.moment(theta), dtype=float)
        out = np.zeros((len(theta), model.njoints, 6))
        out[:, j, 3:] = -moment[:, None] * axis
        parent = model.parents[j]
        if parent != 0:
            out[:, parent, 3:] += moment[:, None] * (model.jointPlacements[j].rotation @ axis)
        return out

    def potential(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """``V(q_j)`` [J]."""
        return np.asarray(self.energy(self.angle(model, q)), dtype=float)


def joint_spring(joint: str, stiffness: float, rest: float = 0.0) -> JointCouple:
    """A linear torsional spring ``M = k (q_j - q_0)`` on a revolute joint [N m/rad, rad]."""
    k, q0 = float(stiffness), float(rest)
    return JointCouple(joint, lambda t: k * (t - q0), lambda t: 0.5 * k * (t - q0) ** 2)


def total_wrenches(
    elements: Sequence[ForceElement],
    model: pin.Model,
    data: pin.Data,
    q: np.ndarray,
    fext: ArrayLike | None = None,
) -> np.ndarray | None:
    """The sum of the elements' wrenches and ``fext`` (N, njoints, 6), or ``None`` when both are empty."""
    total = None if fext is None else np.array(fext, dtype=float)
    for element in elements:
        w = element.wrenches(model, data, q)
        total = w if total is None else total + w
    return total
