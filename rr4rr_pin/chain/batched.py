r"""Batched kinematics and generalized forces of a tree of 1-DoF joints: no Python loop over samples.

Pinocchio's Python API works one configuration at a time. For models whose
joints are all 1-DoF revolute (bounded, or continuous: a URDF ``continuous``
joint is Pinocchio's unbounded revolute, nq = 2, nv = 1, ``q = (cos, sin)``) or
prismatic (any axis; the RR-4R-R, most closed chains and most serial arms),
:class:`BatchedTree` computes the joint placements of N configurations at once
in numpy, with the same recursion Pinocchio runs,

.. math::

    {}^oM_j = {}^oM_{\lambda(j)}\; {}^{\lambda(j)}M_{j,0}\; M_j(q_j),

and the generalized forces of external body forces (the term RNEA subtracts),

.. math::

    Q = \sum_j J_j^T f_j, \qquad
    Q_k = a_k \cdot (n^{(k)} - o_k \times f^{(k)}) \ \text{(revolute)}, \quad
    Q_k = a_k \cdot f^{(k)} \ \text{(prismatic)},

where :math:`(f^{(k)}, n^{(k)})` is the world wrench (at the world origin) of
all forces on the subtree of joint :math:`k`, :math:`a_k` its world axis and
:math:`o_k` its world origin. Pinocchio's ``rnea(q, v, a, fext)`` equals
``rnea(q, v, a) - Q``; ``tests/test_batched.py`` checks both against
Pinocchio to 1e-12, ``tests/test_robot_data.py`` on the arms of ``example-robot-data``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin


def _rotation(axis: np.ndarray, c: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Rotations (N, 3, 3) about a unit ``axis`` by the angles of cosines ``c`` and sines ``s`` (Rodrigues).

    ``c`` and ``s`` are used as given, as Pinocchio uses an unbounded joint's ``q = (cos, sin)``.
    """
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + s[:, None, None] * k + (1.0 - c)[:, None, None] * (k @ k)


class BatchedTree:
    """The joint placements and body-force generalized forces of a model, for N configurations at once.

    Args:
        model: a Pinocchio model; :attr:`supported` tells whether all its joints
            are 1-DoF revolute or prismatic (else the batched paths must not be used).

    Attributes:
        supported: every joint is 1-DoF: revolute or prismatic with nq = nv = 1, or
            unbounded revolute (continuous) with nq = 2, nv = 1.
    """

    def __init__(self, model: pin.Model) -> None:
        self.model = model
        self.njoints = int(model.njoints)
        self.parents = [int(p) for p in model.parents]
        self.idx_q = [int(i) for i in model.idx_qs]
        self.idx_v = [int(i) for i in model.idx_vs]
        self.placement_rot = [np.array(m.rotation) for m in model.jointPlacements]
        self.placement_pos = [np.array(m.translation) for m in model.jointPlacements]
        self.axes: list[np.ndarray] = [np.zeros(3)]
        self.revolute: list[bool] = [False]
        self.unbounded: list[bool] = [False]
        self.supported = True
        data = model.createData()
        pin.forwardKinematics(model, data, pin.neutral(model))
        for j in range(1, self.njoints):
            unbounded = model.nqs[j] == 2
            self.unbounded.append(unbounded)
            if model.nvs[j] != 1 or model.nqs[j] not in (1, 2):
                self.supported = False
                self.axes.append(np.zeros(3))
                self.revolute.append(False)
                continue
            s = np.asarray(data.joints[j].S).reshape(6, -1)[:, 0]
            lin, ang = s[:3], s[3:]
            is_rev = bool(np.linalg.norm(ang) > 0.5 and np.linalg.norm(lin) < 1e-14)
            is_pri = bool(np.linalg.norm(lin) > 0.5 and np.linalg.norm(ang) < 1e-14)
            self.supported &= is_rev or (is_pri and not unbounded)  # nq = 2: cos and sin of an angle
            self.axes.append(ang if is_rev else lin)
            self.revolute.append(is_rev)

    def placements(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World rotations (N, njoints, 3, 3) and origins (N, njoints, 3) [m] of the joint frames.

        Args:
            q: tree configurations (N, nq).

        Returns:
            Views of arrays stored joint-major, so that ``rot[:, j]`` is contiguous.
        """
        rot, pos = self._placements(q)
        return rot.transpose(1, 0, 2, 3), pos.transpose(1, 0, 2)

    def _placements(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Rotations (njoints, N, 3, 3) and origins (njoints, N, 3), joint-major."""
        n = len(q)
        rot = np.empty((self.njoints, n, 3, 3))
        pos = np.empty((self.njoints, n, 3))
        rot[0], pos[0] = np.eye(3), 0.0
        for j in range(1, self.njoints):
            p = self.parents[j]
            r0 = rot[p] @ self.placement_rot[j]  # parent * joint placement
            p0 = pos[p] + rotate(rot[p], self.placement_pos[j])
            qj = q[:, self.idx_q[j]]
            if self.unbounded[j]:
                rot[j] = r0 @ _rotation(self.axes[j], qj, q[:, self.idx_q[j] + 1])
                pos[j] = p0
            elif self.revolute[j]:
                rot[j] = r0 @ _rotation(self.axes[j], np.cos(qj), np.sin(qj))
                pos[j] = p0
            else:
                rot[j] = r0
                pos[j] = p0 + rotate(r0, self.axes[j]) * qj[:, None]
        return rot, pos

    def generalized_forces(self, q: np.ndarray, fext: np.ndarray) -> np.ndarray:
        """``Q = sum_j J_j^T f_j`` (N, nv) [N m or N] of body forces ``fext`` (N, njoints, 6), local frames.

        ``fext[:, 0]`` (the ground) is ignored, as in Pinocchio.
        """
        rot, pos = self._placements(q)
        force = np.empty((self.njoints, len(q), 3))
        moment = np.empty((self.njoints, len(q), 3))
        for j in range(1, self.njoints):
            force[j] = np.einsum("nab,nb->na", rot[j], fext[:, j, :3])  # world axes
            local_moment = np.einsum("nab,nb->na", rot[j], fext[:, j, 3:])
            moment[j] = local_moment + cross_rows(pos[j], force[j])  # about the world origin
        out = np.zeros((len(q), self.model.nv))
        for j in range(self.njoints - 1, 0, -1):  # children come after their parents
            p = self.parents[j]
            axis = rotate(rot[j], self.axes[j])
            if self.revolute[j]:
                arm = moment[j] - cross_rows(pos[j], force[j])
                out[:, self.idx_v[j]] = np.einsum("na,na->n", axis, arm)
            else:
                out[:, self.idx_v[j]] = np.einsum("na,na->n", axis, force[j])
            if p != 0:
                force[p] += force[j]
                moment[p] += moment[j]
        return out


def rotate(rot: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``rot @ v`` for rotations (N, 3, 3) and one vector (3,), (N, 3)."""
    return np.einsum("nab,b->na", rot, v)


def cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross products of (N, 3) arrays, written out (``np.cross`` costs more for short rows)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def joint_placements(model: pin.Model, data: pin.Data, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World rotations (N, njoints, 3, 3) and origins (N, njoints, 3) [m] of the joints at ``q`` (N, nq).

    Batched (:class:`BatchedTree`) when the model allows it, else Pinocchio's
    ``forwardKinematics`` sample by sample (``data`` is used as scratch).
    """
    qs = np.atleast_2d(q)
    tree = BatchedTree(model)
    if tree.supported:
        return tree.placements(qs)
    n, nj = len(qs), model.njoints
    rot, pos = np.empty((n, nj, 3, 3)), np.empty((n, nj, 3))
    for i, qi in enumerate(qs):
        pin.forwardKinematics(model, data, qi)
        for j in range(nj):
            rot[i, j], pos[i, j] = data.oMi[j].rotation, data.oMi[j].translation
    return rot, pos
