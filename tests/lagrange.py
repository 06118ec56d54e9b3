"""An independent Lagrange model of a planar closed chain, for tests: yourdfpy and sympy, no Pinocchio.

The chain is read from its URDF (the open-chain equivalent) by ``yourdfpy`` and
derived symbolically with ``sympy``:

* coordinates: the tree's joint angles ``q`` (n,), in the order Pinocchio's URDF
  parser numbers the joints (depth first from the root link, the child joints of
  a link in the byte order of their names, as urdfdom stores them), so that
  ``q`` compares entry by entry with ``ClosedChain``'s;
* kinematics: every link's pose in the x-z plane, ``(x, z)`` and the angle
  ``beta`` of its rotation about +y, from the joint origins (translations and
  pitches) and the joint angles (a joint axis ``s y``, ``s = +-1``, adds
  ``s q_j`` to ``beta``);
* kinetic energy ``T = sum_i m_i |v_Ci|^2 / 2 + I_yy,i beta_i'^2 / 2`` (the
  inertia about the y axis through the COM), so the mass matrix
  ``M = sum_i m_i J_Ci^T J_Ci + I_yy,i J_beta,i^T J_beta,i`` and the velocity
  terms by the Christoffel symbols of ``M``: ``h_i = sum_jk (dM_ij/dq_k -
  dM_jk/dq_i / 2) q_j' q_k'``;
* potential: gravity ``V = -sum_i m_i g . p_Ci`` plus the springs passed to
  :meth:`LagrangeModel.torques`;
* loop closure: for each point loop ``(frame_a, frame_b)`` the holonomic
  constraint ``Phi = (x_a - x_b, z_a - z_b) = 0``, with its Jacobian ``Phi_q``
  and the acceleration term ``gamma = d(Phi_q q')/dq q'``;
* closed configurations: Newton on ``Phi`` over the passive angles, from the
  URDF's zero configuration (which must assemble) for the first sample and
  from the previous sample for each later one, in steps of the actuated angles
  of at most :data:`STEP` (predictor along the tangent, Newton corrector):
  continuation, so a batch stays on the zero configuration's branch;
* torques: Lagrange's equations with multipliers, ``M q'' + h + dV/dq =
  S^T tau + Phi_q^T lambda``, reduced to the actuated coordinates: with
  ``q' = G theta'`` (``G`` = identity on the actuated rows and
  ``-Phi_p^-1 Phi_a`` on the passive ones, which spans the null space of
  ``Phi_q``), ``tau = G^T (M q'' + h + dV/dq)``, and ``q''`` from ``Phi_q q'' +
  gamma = 0``.

Springs enter through their potential only: a point-to-point spring
``(frame_a, offset_a, frame_b, offset_b, k, l0)`` stores ``k (d - l0)^2 / 2``
and adds ``k (d - l0) dd/dq`` to ``dV/dq``, with the length ``d`` and its
gradient derived symbolically (the offsets are symbols, so one ``lambdify``
per pair of frames serves every offset); a joint spring ``(joint, k, q0)``
stores ``k (q_j - q0)^2 / 2``.

Every expression is ``lambdify``-ed once per model (with the URDF's numbers as
arguments, so no decimal printing rounds them); a batch of N samples is one
vectorized numpy evaluation, apart from the sequential continuation.

Only planar chains are accepted: every joint origin a translation and a
rotation about y, every moving joint a revolute (or continuous) joint about
+-y, point loops whose two frames lie at the same y. Anything else is refused
with a ``ValueError`` that says why.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import sympy as sp
import yourdfpy

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

#: Largest step of the actuated angles [rad] between two corrector solves of the continuation.
STEP = 0.05
#: Newton stops when the closure residual is below this [m].
TOL = 1e-14
#: A joint origin's rotation must be a pitch to this tolerance.
PLANAR_TOL = 1e-12
MOVING = ("revolute", "continuous")

Spring = tuple[str, Sequence[float], str, Sequence[float], float, float]
JointSpring = tuple[str, float, float]


def _pitch(origin: np.ndarray, what: str) -> float:
    """The rotation angle about +y [rad] of a 4x4 origin, which must rotate about y only."""
    rot = np.asarray(origin, dtype=float)[:3, :3]
    if not (
        np.allclose(rot[1], [0, 1, 0], atol=PLANAR_TOL) and np.allclose(rot[:, 1], [0, 1, 0], atol=PLANAR_TOL)
    ):
        raise ValueError(
            f"{what}: its origin rotates about another axis than y, so the chain is not planar in x-z"
        )
    return float(np.arctan2(rot[0, 2], rot[0, 0]))


def _rotate(beta: sp.Expr, x: sp.Expr, z: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """``R_y(beta) (x, z)``: a rotation about +y by beta in the x-z plane."""
    c, s = sp.cos(beta), sp.sin(beta)
    return c * x + s * z, -s * x + c * z


class LagrangeModel:
    """A planar closed chain's Lagrange model: closed configurations, actuator torques, spring lengths.

    Args:
        urdf: the URDF of the open-chain equivalent.
        actuated: names of the actuated joints, the order of ``theta``.
        loops: ``(frame_a, frame_b)`` pairs of frames (link names, or joint names
            for their child links) whose origins coincide (point loops).
        gravity: gravity vector [m/s^2] in world axes, in the x-z plane
            (keyword only; default -9.81 along z).

    Attributes:
        joints: names of the tree's moving joints, in the order of ``q`` (Pinocchio's;
            a continuous joint is one angle here, where Pinocchio's ``q`` holds its
            ``(cos, sin)``).
        actuated, passive: indices in ``q`` of the actuated (in the order given)
            and passive joints.
    """

    def __init__(
        self,
        urdf: Path,
        actuated: Sequence[str],
        loops: Sequence[tuple[str, str]],
        *,
        gravity: Sequence[float] = (0.0, 0.0, -9.81),
    ) -> None:
        robot = yourdfpy.URDF.load(str(urdf), load_meshes=False, build_scene_graph=False).robot
        self.name = robot.name
        g = np.asarray(gravity, dtype=float)
        if g.shape != (3,) or g[1] != 0.0:
            raise ValueError(f"gravity must be a 3-vector in the x-z plane, got {gravity!r}")
        links = {link.name: link for link in robot.links}
        children: dict[str, list] = {name: [] for name in links}
        parent_of: dict[str, str] = {}
        for joint in robot.joints:
            children[joint.parent].append(joint)
            parent_of[joint.child] = joint.parent
        roots = [name for name in links if name not in parent_of]
        if len(roots) != 1:
            raise ValueError(f"{urdf}: expected one root link, got {roots}")
        order: list = []  # the joints, depth first, children by name (urdfdom's std::map)

        def visit(link: str) -> None:
            for joint in sorted(children[link], key=lambda j: j.name.encode()):
                order.append(joint)
                visit(joint.child)

        visit(roots[0])
        moving = [j for j in order if j.type in MOVING]
        other = [f"{j.name} ({j.type})" for j in order if j.type not in (*MOVING, "fixed")]
        if other:
            raise ValueError(
                f"{urdf}: only revolute, continuous and fixed joints are planar here, got {other}"
            )
        self.joints = [j.name for j in moving]
        n = len(moving)
        self.q = sp.symbols(f"q0:{n}", real=True)
        self.qd = sp.symbols(f"qd0:{n}", real=True)
        column = {name: i for i, name in enumerate(self.joints)}

        # Numeric parameters enter as symbols, so that lambdify never prints (and rounds) a float.
        self._params: tuple[sp.Symbol, ...] = ()
        self._values = np.zeros(0)
        self._open = True  # parameters may be added until the functions are lambdified

        # Poses: (x, z, beta) of every link in the world, beta the rotation about +y, and its y.
        self._pose: dict[str, tuple] = {roots[0]: (sp.Integer(0), sp.Integer(0), sp.Integer(0))}
        self._y: dict[str, float] = {roots[0]: 0.0}
        self._frame_link: dict[str, str] = {name: name for name in links}
        for joint in order:
            x, z, beta = self._pose[joint.parent]
            origin = np.asarray(joint.origin if joint.origin is not None else np.eye(4), dtype=float)
            ox, oy, oz = origin[:3, 3]
            dx, dz = _rotate(beta, self._value(ox), self._value(oz))
            angle = beta + self._value(_pitch(origin, f"joint {joint.name!r}"))
            if joint.type in MOVING:
                axis = np.asarray(joint.axis, dtype=float)
                axis = axis / np.linalg.norm(axis)
                if not np.allclose(np.abs(axis), [0, 1, 0], atol=PLANAR_TOL):
                    raise ValueError(
                        f"joint {joint.name!r} turns about {axis.tolist()}, not +-y: the chain is not planar in x-z"
                    )
                angle = angle + int(np.sign(axis[1])) * self.q[column[joint.name]]
            self._pose[joint.child] = (x + dx, z + dz, angle)
            self._y[joint.child] = self._y[joint.parent] + float(oy)
            self._frame_link[joint.name] = joint.child
        self._y_symbol = {link: self._value(y) for link, y in self._y.items()}

        # Energies: the mass matrix from the links' COM and rotation Jacobians, gravity's potential.
        q, qd = sp.Matrix(self.q), sp.Matrix(self.qd)
        M = sp.zeros(n, n)
        potential = sp.Integer(0)
        gx, gz = self._value(g[0]), self._value(g[2])
        for name, link in links.items():
            inertial = link.inertial
            if inertial is None or inertial.mass is None or inertial.mass == 0.0:
                continue
            origin = np.asarray(inertial.origin if inertial.origin is not None else np.eye(4), dtype=float)
            rot = origin[:3, :3]
            iyy = (rot @ np.asarray(inertial.inertia, dtype=float) @ rot.T)[1, 1]
            cx, _, cz = self._point(name, origin[:3, 3])
            m = self._value(inertial.mass)
            jc = sp.Matrix([cx, cz]).jacobian(q)
            jb = sp.Matrix([self._pose[name][2]]).jacobian(q)
            M += m * (jc.T * jc) + self._value(iyy) * (jb.T * jb)
            potential -= m * (gx * cx + gz * cz)
        h = sp.zeros(n, 1)
        dM = [M.diff(qk) for qk in self.q]
        for i in range(n):
            h[i] = sum((dM[k][i, j] - dM[i][j, k] / 2) * qd[j] * qd[k] for j in range(n) for k in range(n))
        gradient = sp.Matrix([potential]).jacobian(q).T

        # Loop closure: two equations per point loop, the x and z of frame_a - frame_b.
        phi = []
        for a, b in loops:
            la, lb = self._link(a), self._link(b)
            if abs(self._y[la] - self._y[lb]) > PLANAR_TOL:
                raise ValueError(
                    f"loop ({a!r}, {b!r}): the frames lie at y = {self._y[la]} and {self._y[lb]}, never together"
                )
            pa, pb = self._point(la, (0, 0, 0)), self._point(lb, (0, 0, 0))
            phi += [pa[0] - pb[0], pa[2] - pb[2]]
        Phi = sp.Matrix(phi)
        Phi_q = Phi.jacobian(q)
        gamma = (Phi_q * qd).jacobian(q) * qd

        self.actuated = np.array([self._joint(name) for name in actuated], dtype=int)
        self.passive = np.array(sorted(set(range(n)) - set(self.actuated.tolist())), dtype=int)
        if len(Phi) != len(self.passive):
            raise ValueError(
                f"{len(loops)} point loop(s) give {len(Phi)} planar equations for {len(self.passive)} "
                f"passive joints: only chains whose loops fix the passive joints are handled"
            )
        self.n, self.m = n, len(Phi)
        self._open = False
        args = (*self.q, *self._params)
        self._closure = sp.lambdify(args, [*Phi, *Phi_q], modules="math", cse=True)
        self._phi_q = sp.lambdify(args, list(Phi_q), modules="numpy", cse=True)
        state = (*self.q, *self.qd, *self._params)
        self._gamma = sp.lambdify(state, list(gamma), modules="numpy", cse=True)
        self._mass = sp.lambdify(args, list(M), modules="numpy", cse=True)
        self._h = sp.lambdify(state, list(h), modules="numpy", cse=True)
        self._gravity = sp.lambdify(args, list(gradient), modules="numpy", cse=True)
        self._springs: dict[tuple[str, str], object] = {}
        self.reference = self._close(np.zeros(n), "the URDF's zero configuration")

    @classmethod
    def from_sidecar(cls, loops: Path, **kwargs) -> LagrangeModel:
        """The model of a loop sidecar (``.loop.toml``, read by tomllib): its URDF, actuated joints, point loops."""
        with open(loops, "rb") as file:
            spec = tomllib.load(file)
        pairs = []
        for loop in spec["loop"]:
            if loop.get("type", "point") != "point":
                raise ValueError(f"{loops}: only point loops are modelled, got {loop}")
            pairs.append((loop["frame_a"], loop["frame_b"]))
        return cls(Path(loops).parent / spec["urdf"], spec["actuated"], pairs, **kwargs)

    # ------------------------------------------------------------------ symbols
    def _link(self, frame: str) -> str:
        if frame not in self._frame_link:
            raise ValueError(f"{frame!r} is neither a link nor a joint of {self.name!r}")
        return self._frame_link[frame]

    def _joint(self, name: str) -> int:
        if name not in self.joints:
            raise ValueError(f"{name!r} is not a moving joint of {self.name!r}; its joints: {self.joints}")
        return self.joints.index(name)

    def _point(self, link: str, local: Sequence | np.ndarray) -> tuple:
        """World ``(x, y, z)`` of a point given in a link's frame (numbers, or symbols)."""
        x, z, beta = self._pose[link]
        lx, ly, lz = (self._value(v) for v in local)
        dx, dz = _rotate(beta, lx, lz)
        return x + dx, self._y_symbol[link] + ly, z + dz

    def _value(self, value) -> sp.Expr:
        """A symbol as it is, zero as 0, any other number as a new parameter symbol."""
        if isinstance(value, sp.Basic):
            return value
        if value == 0:
            return sp.Integer(0)
        if not self._open:
            raise RuntimeError("the model's parameters are fixed once its functions are lambdified")
        symbol = sp.Symbol(f"p{len(self._params)}", real=True)
        self._params = (*self._params, symbol)
        self._values = np.append(self._values, float(value))
        return symbol

    # ------------------------------------------------------------------ closure
    def _eval_closure(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        out = self._closure(*q, *self._values)
        return np.array(out[: self.m]), np.array(out[self.m :]).reshape(self.m, self.n)

    def _close(self, q: np.ndarray, where: str) -> np.ndarray:
        """Newton on the passive angles of q (a copy), to a residual below TOL."""
        q = np.array(q, dtype=float)
        norm = np.inf
        for _ in range(30):
            phi, jac = self._eval_closure(q)
            norm = np.abs(phi).max()
            if norm < TOL:
                return q
            q[self.passive] -= np.linalg.solve(jac[:, self.passive], phi)
        phi, _ = self._eval_closure(q)
        if np.abs(phi).max() < 10 * TOL:
            return q
        raise ValueError(f"{self.name!r} does not close at {where}: residual {np.abs(phi).max():.3g} m")

    def _continue(self, q: np.ndarray, theta: np.ndarray) -> np.ndarray:
        start = q[self.actuated]
        steps = max(1, int(np.ceil(np.abs(theta - start).max() / STEP)))
        for k in range(1, steps + 1):
            target = start + (theta - start) * (k / steps)
            _, jac = self._eval_closure(q)
            delta = target - q[self.actuated]
            q = q.copy()
            q[self.passive] -= np.linalg.solve(jac[:, self.passive], jac[:, self.actuated] @ delta)
            q[self.actuated] = target
            q = self._close(q, f"theta = {target.tolist()}")
        return q

    def _samples(self, value: np.ndarray, name: str) -> np.ndarray:
        x = np.asarray(value, dtype=float)
        if x.ndim != 2 or x.shape[1] != len(self.actuated):
            raise ValueError(f"{name} must have shape (N, {len(self.actuated)}), got {x.shape}")
        return x

    def closed(self, theta: np.ndarray) -> np.ndarray:
        """Closed tree angles (N, n) [rad] in the order of :attr:`joints`, for actuated angles (N, na).

        Sample 0 is reached from the URDF's zero configuration, each later
        sample from the previous one, by continuation.
        """
        th = self._samples(theta, "theta")
        out = np.empty((len(th), self.n))
        q = self.reference
        for i, target in enumerate(th):
            out[i] = q = self._continue(q, target)
        return out

    # ------------------------------------------------------------------ dynamics
    def _matrix(self, f, args: Sequence[np.ndarray], rows: int, cols: int) -> np.ndarray:
        """A lambdified list of expressions evaluated on (N,) arrays, as (N, rows, cols)."""
        n = len(args[0])
        values = f(*args, *self._values)
        return np.stack([np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in values], axis=-1).reshape(
            n, rows, cols
        )

    def _spring_functions(self, frame_a: str, frame_b: str):
        """``(offset_a, offset_b, q) -> (d, dd/dq)`` of a spring between two frames, lambdified once."""
        key = (frame_a, frame_b)
        if key not in self._springs:
            oa, ob = sp.symbols("oa0:3", real=True), sp.symbols("ob0:3", real=True)
            pa = self._point(self._link(frame_a), oa)
            pb = self._point(self._link(frame_b), ob)
            d = sp.sqrt(sum((u - v) ** 2 for u, v in zip(pa, pb)))
            grad = [sp.diff(d, qk) for qk in self.q]
            self._springs[key] = sp.lambdify(
                (*self.q, *oa, *ob, *self._params), [d, *grad], modules="numpy", cse=True
            )
        return self._springs[key]

    def _spring(self, q: np.ndarray, spring: Spring) -> tuple[np.ndarray, np.ndarray]:
        """Length (N,) [m] and its gradient (N, n) [m/rad] of a spring at tree angles q (N, n)."""
        frame_a, offset_a, frame_b, offset_b, _, _ = spring
        f = self._spring_functions(frame_a, frame_b)
        offsets = [*np.asarray(offset_a, dtype=float), *np.asarray(offset_b, dtype=float)]
        out = f(*q.T, *offsets, *self._values)
        n = len(q)
        d, *grad = (np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in out)
        return d, np.stack(grad, axis=-1)

    def spring_length(self, theta: np.ndarray, spring: Spring) -> np.ndarray:
        """The length (N,) [m] of ``spring`` at actuated angles (N, na)."""
        return self._spring(self.closed(theta), spring)[0]

    def torques(
        self,
        theta: np.ndarray,
        theta_d: np.ndarray,
        theta_dd: np.ndarray,
        springs: Sequence[Spring] = (),
        joint_springs: Sequence[JointSpring] = (),
    ) -> np.ndarray:
        """Actuator torques (N, na) [N m] of a motion (actuated angles, velocities, accelerations, each (N, na)).

        Args:
            springs: ``(frame_a, offset_a, frame_b, offset_b, k, l0)``: a spring
                of stiffness k [N/m] and free length l0 [m] between points given
                in two frames [m]; potential ``k (d - l0)^2 / 2``.
            joint_springs: ``(joint, k, q0)``: potential ``k (q_j - q0)^2 / 2``
                on a tree joint angle [N m/rad, rad].
        """
        th = self._samples(theta, "theta")
        thd, thdd = self._samples(theta_d, "theta_d"), self._samples(theta_dd, "theta_dd")
        if thd.shape != th.shape or thdd.shape != th.shape:
            raise ValueError(
                f"theta, theta_d, theta_dd must share a shape, got {th.shape}, {thd.shape}, {thdd.shape}"
            )
        q = self.closed(th)
        a, p = self.actuated, self.passive
        jac = self._matrix(self._phi_q, q.T, self.m, self.n)
        ja, jp = jac[:, :, a], jac[:, :, p]
        qd = np.empty_like(q)
        qd[:, a] = thd
        qd[:, p] = -np.linalg.solve(jp, (ja @ thd[:, :, None]))[:, :, 0]
        gamma = self._matrix(self._gamma, (*q.T, *qd.T), self.m, 1)[:, :, 0]
        qdd = np.empty_like(q)
        qdd[:, a] = thdd
        qdd[:, p] = -np.linalg.solve(jp, (ja @ thdd[:, :, None]) + gamma[:, :, None])[:, :, 0]
        mass = self._matrix(self._mass, q.T, self.n, self.n)
        force = (mass @ qdd[:, :, None])[:, :, 0]
        force += self._matrix(self._h, (*q.T, *qd.T), self.n, 1)[:, :, 0]
        force += self._matrix(self._gravity, q.T, self.n, 1)[:, :, 0]
        for spring in springs:
            k, l0 = float(spring[4]), float(spring[5])
            d, grad = self._spring(q, spring)
            force += (k * (d - l0))[:, None] * grad
        for joint, k, q0 in joint_springs:
            j = self._joint(joint)
            force[:, j] += float(k) * (q[:, j] - float(q0))
        # tau = G^T F with G = [I; -Phi_p^-1 Phi_a]: F_a - Phi_a^T Phi_p^-T F_p
        lam = np.linalg.solve(np.transpose(jp, (0, 2, 1)), force[:, p, None])
        return force[:, a] - (np.transpose(ja, (0, 2, 1)) @ lam)[:, :, 0]
