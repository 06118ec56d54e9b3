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

An element *bound* to a model (:meth:`ForceElement.bind`) has everything
that depends on the model alone (joint ids, anchor points, axes) computed
once; its wrenches and potential then read only the configurations and the
world placements of the joints it names (:attr:`BoundElement.joints`),
from :class:`~rr4rr_pin.chain.batched.BatchedTree` or from Pinocchio's
``data.oMi``: one formula for both.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..checks import real, shown, text, vector
from ..errors import ArgumentError, ParameterError
from .batched import joint_placements
from .closure import frame_id


class BoundElement(ABC):
    """A force element bound to one model: what depends on the model alone is computed once.

    Attributes:
        joints: the joints whose world placements :meth:`wrenches` and
            :meth:`potential` read; the entries of ``rot`` and ``pos`` for
            other joints may hold anything (and both may be ``None`` when it is empty).
    """

    joints: tuple[int, ...] = ()

    @abstractmethod
    def wrenches(self, q: np.ndarray, rot: np.ndarray | None, pos: np.ndarray | None) -> np.ndarray:
        """Spatial forces on the bodies, (N, njoints, 6), local joint frames [N, N m].

        Args:
            q: tree configurations (N, nq).
            rot: world rotations of the joint frames (N, njoints, 3, 3).
            pos: world origins of the joint frames (N, njoints, 3) [m].
        """

    @abstractmethod
    def potential(self, q: np.ndarray, rot: np.ndarray | None, pos: np.ndarray | None) -> np.ndarray:
        """Potential energy [J], (N,); arguments as for :meth:`wrenches`."""


class ForceElement(ABC):
    """Something that puts forces on the bodies of a model and stores energy."""

    def bind(self, model: pin.Model) -> BoundElement:
        """This element bound to ``model`` (checked first); elements without a bound form compute per call."""
        self.check(model)
        return _PerCall(self, model)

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


#: Bounds of a spring between two frames: a stiffness [N/m], lengths and offsets [m] of any machine.
MAX_STIFFNESS = 1e10
MAX_LENGTH = 100.0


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

    def __post_init__(self) -> None:
        text(self.frame_a, "frame_a")
        text(self.frame_b, "frame_b")
        real(self.stiffness, "stiffness", 0.0, MAX_STIFFNESS, low_open=True, unit="N/m")
        real(self.free_length, "free_length", 0.0, MAX_LENGTH, unit="m")
        for name in ("offset_a", "offset_b"):
            offset = getattr(self, name)
            offset = tuple(offset) if isinstance(offset, (list, np.ndarray)) else offset
            vector(offset, name, 3, -MAX_LENGTH, MAX_LENGTH, unit="m")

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

    def bind(self, model: pin.Model) -> BoundSpring:
        """The spring on ``model``: its two anchors found once."""
        (ja, la), (jb, lb) = self._anchors(model)
        return BoundSpring(self.stiffness, self.free_length, ja, la, jb, lb, int(model.njoints))

    def endpoints(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World positions of the two ends [m], each (N, 3)."""
        return self.bind(model).endpoints(*joint_placements(model, data, q))

    def length(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """Spring length ``d`` [m], (N,)."""
        pa, pb = self.endpoints(model, data, q)
        return np.linalg.norm(pa - pb, axis=1)

    def wrenches(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """``F (p_a - p_b)/d`` on body b at its end, the reaction on body a."""
        return self.bind(model).wrenches(q, *joint_placements(model, data, q))

    def potential(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """``k (d - l_0)^2 / 2`` [J]."""
        return self.bind(model).potential(q, *joint_placements(model, data, q))


def _placements(rot: np.ndarray | None, pos: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """``(rot, pos)``, which an element that reads joint placements requires."""
    if rot is None or pos is None:
        raise ParameterError("a spring reads the world placements of its joints: rot and pos are required")
    return rot, pos


def _lever(point: np.ndarray) -> np.ndarray:
    """``L`` (6, 3) with ``L f = [f, p x f]``: a force at ``point`` [m] as a wrench about the frame origin."""
    x, y, z = point
    return np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [0, -z, y], [z, 0, -x], [-y, x, 0]])


class BoundSpring(BoundElement):
    """A :class:`PointToPointSpring` bound to a model: its ends ``la`` in joint ``ja``, ``lb`` in ``jb``.

    Args:
        stiffness: ``k`` [N/m].
        free_length: ``l_0`` [m].
        ja: the joint carrying end ``a``.
        la: end ``a`` in that joint's frame [m].
        jb: the joint carrying end ``b``.
        lb: end ``b`` in that joint's frame [m].
        njoints: the model's number of joints.
    """

    def __init__(
        self,
        stiffness: float,
        free_length: float,
        ja: int,
        la: np.ndarray,
        jb: int,
        lb: np.ndarray,
        njoints: int,
    ) -> None:
        self.stiffness, self.free_length, self.njoints = stiffness, free_length, njoints
        self.ja, self.jb, self.la, self.lb = ja, jb, la, lb
        self.joints = (ja, jb)
        self.lever_a, self.lever_b = _lever(la).T, _lever(lb).T  # transposed for row samples

    def endpoints(self, rot: np.ndarray, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World positions of the two ends [m], each (N, 3), from the joint placements."""
        return pos[:, self.ja] + rot[:, self.ja] @ self.la, pos[:, self.jb] + rot[:, self.jb] @ self.lb

    def wrenches(self, q: np.ndarray, rot: np.ndarray | None, pos: np.ndarray | None) -> np.ndarray:
        """``F (p_a - p_b)/d`` on body b at its end, the reaction on body a."""
        rot, pos = _placements(rot, pos)
        pa, pb = self.endpoints(rot, pos)
        diff = pa - pb
        d = np.sqrt(np.add.reduce(diff * diff, axis=1, keepdims=True))  # np.linalg.norm's sum, unchecked
        force = (self.stiffness * (d - self.free_length) * diff / d)[:, None]  # on b [N], world axes
        out = np.zeros((len(pa), self.njoints, 6))
        out[:, self.jb] += (force @ rot[:, self.jb])[:, 0] @ self.lever_b  # R^T F into the local frame
        out[:, self.ja] -= (force @ rot[:, self.ja])[:, 0] @ self.lever_a
        out[:, 0] = 0.0  # the ground takes no force
        return out

    def potential(self, q: np.ndarray, rot: np.ndarray | None, pos: np.ndarray | None) -> np.ndarray:
        """``k (d - l_0)^2 / 2`` [J]."""
        pa, pb = self.endpoints(*_placements(rot, pos))
        return 0.5 * self.stiffness * (np.linalg.norm(pa - pb, axis=1) - self.free_length) ** 2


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

    def __post_init__(self) -> None:
        text(self.joint, "joint")
        for name in ("moment", "energy"):
            if not callable(getattr(self, name)):
                raise ArgumentError(
                    f"{name} must be a function of the joint angle [rad], got {shown(getattr(self, name))}"
                )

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

    def bind(self, model: pin.Model) -> BoundCouple:
        """The couple on ``model``: its joint, axis and parent found once."""
        self.check(model)
        j = int(model.getJointId(self.joint))
        axis = self._axis(model, j)
        parent = int(model.parents[j])
        return BoundCouple(
            self,
            j,
            int(model.idx_qs[j]),
            axis,
            parent,
            model.jointPlacements[j].rotation @ axis,
            model.njoints,
        )

    def wrenches(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """``-M`` on the child body about the axis, ``+M`` on the parent body."""
        return self.bind(model).wrenches(np.atleast_2d(q), None, None)

    def potential(self, model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
        """``V(q_j)`` [J]."""
        return self.bind(model).potential(np.atleast_2d(q), None, None)


class BoundCouple(BoundElement):
    """A :class:`JointCouple` bound to a model: joint ``j`` (configuration index ``iq``), its axis.

    Args:
        couple: the couple (its moment and energy functions).
        j: the joint's id.
        iq: its index in the configuration.
        axis: its axis in its own frame.
        parent: its parent joint (0: the ground, which takes no couple).
        parent_axis: the axis in the parent's frame.
        njoints: the model's number of joints.
    """

    def __init__(
        self,
        couple: JointCouple,
        j: int,
        iq: int,
        axis: np.ndarray,
        parent: int,
        parent_axis: np.ndarray,
        njoints: int,
    ) -> None:
        self.couple, self.j, self.iq, self.njoints = couple, j, iq, njoints
        self.axis, self.parent, self.parent_axis = axis, parent, parent_axis

    def wrenches(self, q: np.ndarray, rot: np.ndarray | None, pos: np.ndarray | None) -> np.ndarray:
        """``-M`` on the child body about the axis, ``+M`` on the parent body."""
        moment = np.asarray(self.couple.moment(q[:, self.iq]), dtype=float)
        out = np.zeros((len(q), self.njoints, 6))
        out[:, self.j, 3:] = -moment[:, None] * self.axis
        if self.parent != 0:
            out[:, self.parent, 3:] += moment[:, None] * self.parent_axis
        return out

    def potential(self, q: np.ndarray, rot: np.ndarray | None, pos: np.ndarray | None) -> np.ndarray:
        """``V(q_j)`` [J]."""
        return np.asarray(self.couple.energy(q[:, self.iq]), dtype=float)


class _PerCall(BoundElement):
    """An element without a bound form: its own ``wrenches`` and ``potential`` on a data of its own."""

    def __init__(self, element: ForceElement, model: pin.Model) -> None:
        self.element, self.model, self.data = element, model, model.createData()

    def wrenches(self, q: np.ndarray, rot: np.ndarray | None, pos: np.ndarray | None) -> np.ndarray:
        """The element's wrenches at ``q``."""
        return self.element.wrenches(self.model, self.data, q)

    def potential(self, q: np.ndarray, rot: np.ndarray | None, pos: np.ndarray | None) -> np.ndarray:
        """The element's potential at ``q``."""
        return self.element.potential(self.model, self.data, q)


#: Largest rest angle of a joint spring [rad]: eight turns either way.
MAX_REST = 16 * np.pi


@dataclass(frozen=True)
class JointSpring(JointCouple):
    """A linear torsional spring ``M = k (q_j - q_0)`` on a 1-DoF revolute joint.

    A :class:`JointCouple` whose moment and energy are those of a spring of
    stiffness ``k`` and rest angle ``q_0``, kept as numbers (so a designer can
    return the optimal spring as one of its own class, and a file can hold it).

    Attributes:
        joint: the joint's name.
        stiffness: ``k`` [N m/rad], > 0.
        rest: ``q_0`` [rad], the joint angle at which the spring is unloaded.
    """

    moment: Callable[[np.ndarray], np.ndarray] = field(init=False, compare=False, repr=False)
    energy: Callable[[np.ndarray], np.ndarray] = field(init=False, compare=False, repr=False)
    stiffness: float = 1.0
    rest: float = 0.0

    def __post_init__(self) -> None:
        real(self.stiffness, "stiffness", 0.0, MAX_STIFFNESS, low_open=True, unit="N m/rad")
        real(self.rest, "rest", -MAX_REST, MAX_REST, unit="rad")
        k, q0 = float(self.stiffness), float(self.rest)
        object.__setattr__(self, "moment", lambda t: k * (t - q0))
        object.__setattr__(self, "energy", lambda t: 0.5 * k * (t - q0) ** 2)
        super().__post_init__()


def joint_spring(joint: str, stiffness: float, rest: float = 0.0) -> JointSpring:
    """A linear torsional spring ``M = k (q_j - q_0)`` on a revolute joint [N m/rad, rad]."""
    return JointSpring(joint, stiffness=float(stiffness), rest=float(rest))


def total_wrenches(
    elements: Sequence[ForceElement],
    model: pin.Model,
    data: pin.Data,
    q: np.ndarray,
    fext: ArrayLike | None = None,
) -> np.ndarray | None:
    """The sum of the elements' wrenches and ``fext`` (N, njoints, 6), or ``None`` when both are empty.

    The elements are bound to ``model`` and the joint placements computed once
    for all of them (:func:`~rr4rr_pin.chain.batched.joint_placements`).
    """
    bound = [element.bind(model) for element in elements]
    rot = pos = None
    if any(b.joints for b in bound):
        rot, pos = joint_placements(model, data, q)
    return bound_wrenches(bound, q, rot, pos, fext)


def bound_wrenches(
    bound: Sequence[BoundElement],
    q: np.ndarray,
    rot: np.ndarray | None,
    pos: np.ndarray | None,
    fext: ArrayLike | None = None,
) -> np.ndarray | None:
    """The sum of ``fext`` and the bound elements' wrenches (N, njoints, 6), or ``None`` when both are empty.

    Args:
        bound: elements bound to the model.
        q: tree configurations (N, nq).
        rot: world rotations (N, njoints, 3, 3) of (at least) the joints the elements read.
        pos: world origins (N, njoints, 3) [m] of those joints.
        fext: external body forces (N, njoints, 6) [N, N m], or ``None``.
    """
    total = None if fext is None else np.array(fext, dtype=float)
    for element in bound:
        w = element.wrenches(q, rot, pos)
        total = w if total is None else total + w
    return total
