r"""URDF of the open-chain equivalent of the RR-4R-R (paper Sections 2 and 4).

The closed parallelogram L2-L3-L5-L4 is opened at the pivot between L4 and L5
(the *cut joint* ``P45``); the loop closure is restored by a constraint in
:mod:`rr4rr_pin.loop`. The kinematic tree is::

    base_link -J1(z)- L1 -J2(z)- L2 -J3(y)- L3 -P35(y)- L5 -J4(z)- L6
                                     \
                                      -P24(y)- L4

``J1..J4`` are the actuated joints, ``P35`` and ``P24`` the passive pivots kept
in the tree. Positive ``theta3`` turns the bars downwards (rotation about the
bar frame's y axis, Eq. 12), so ``z = l0 - l3 sin(theta3) - l5`` (Eq. 1).

Frame conventions, all at the zero configuration (bars horizontal, L1 along x):

* L3 and L4 are principal frames (Eq. 12): x along the bar, y along the J3 axis,
  z upwards; their COMs lie at ``lG3``/``lG4`` along x.
* The COMs of L2, L5 and L6 lie on vertical joint axes (J2, J4), as the kinetic
  energies (6), (9), (10) assume.
* The paper gives only the vertical moment of inertia of L1, L2, L5 and L6;
  their two horizontal moments are set equal to it. They only load the joint
  reactions, never the actuator torques (``tests/test_model.py`` proves it).

Fixed frames (massless links): ``ee`` (point E, Eq. 1), ``cut_L4`` and
``cut_L5`` (the two halves of the cut pivot) and ``pivot24`` (on L2, at the
pivot of L4, with the axes of L2): the linear spring's S2 is given from it and
S4 from the body frame of ``L4`` (Eq. 26), so the attachment points belong to the
spring alone (:class:`rr4rr_pin.balancing.Attachment`).

:func:`loop_description` closes the tree: a point constraint ``cut_L4 = cut_L5``
and the actuated joints J1..J4 (``urdf/rr4rr.loop.toml`` is its sidecar file).
"""

from __future__ import annotations

from pathlib import Path

from ..chain.loops import LoopConstraint, LoopDescription
from .params import RobotParams

#: The actuated joints, in the order of theta = [theta1..theta4].
ACTUATED_JOINTS = ("J1", "J2", "J3", "J4")
#: The frame on L2 at the pivot of L4 (S2 is given from it) and the body of L4 (S4 from its frame).
S2_FRAME, S4_FRAME = "pivot24", "L4"
#: The end-effector frame (point E).
EE_FRAME = "ee"

#: Width of the drawn links [m] (visual only).
LINK_WIDTH = 0.04

_COLORS = {
    "grey": "0.55 0.55 0.58 1",
    "black": "0.15 0.15 0.15 1",
    "green": "0.20 0.62 0.35 1",
    "orange": "0.95 0.55 0.15 1",
}


def _f(value: float) -> str:
    """Shortest round-trip text of a float, so regenerated files are identical."""
    return repr(float(value))


def _xyz(x: float, y: float, z: float) -> str:
    return f"{_f(x)} {_f(y)} {_f(z)}"


def _inertial(mass: float, com: tuple[float, float, float], ixx: float, iyy: float, izz: float) -> str:
    return (
        "    <inertial>\n"
        f'      <origin xyz="{_xyz(*com)}" rpy="0 0 0"/>\n'
        f'      <mass value="{_f(mass)}"/>\n'
        f'      <inertia ixx="{_f(ixx)}" ixy="0" ixz="0" iyy="{_f(iyy)}" iyz="0" izz="{_f(izz)}"/>\n'
        "    </inertial>\n"
    )


def _box(center: tuple[float, float, float], size: tuple[float, float, float], color: str) -> str:
    return (
        "    <visual>\n"
        f'      <origin xyz="{_xyz(*center)}" rpy="0 0 0"/>\n'
        f'      <geometry><box size="{_xyz(*size)}"/></geometry>\n'
        f'      <material name="{color}"/>\n'
        "    </visual>\n"
    )


def _cylinder(center: tuple[float, float, float], radius: float, length: float, color: str) -> str:
    return (
        "    <visual>\n"
        f'      <origin xyz="{_xyz(*center)}" rpy="0 0 0"/>\n'
        f'      <geometry><cylinder radius="{_f(radius)}" length="{_f(length)}"/></geometry>\n'
        f'      <material name="{color}"/>\n'
        "    </visual>\n"
    )


def _link(name: str, body: str = "") -> str:
    return f'  <link name="{name}">\n{body}  </link>\n'


def _joint(
    name: str,
    kind: str,
    parent: str,
    child: str,
    origin: tuple[float, float, float],
    axis: str | None = None,
    limits: tuple[float, float] | None = None,
) -> str:
    text = (
        f'  <joint name="{name}" type="{kind}">\n'
        f'    <parent link="{parent}"/>\n'
        f'    <child link="{child}"/>\n'
        f'    <origin xyz="{_xyz(*origin)}" rpy="0 0 0"/>\n'
    )
    if axis is not None:
        text += f'    <axis xyz="{axis}"/>\n'
    if limits is not None:
        text += f'    <limit lower="{_f(limits[0])}" upper="{_f(limits[1])}" effort="1000" velocity="100"/>\n'
    return text + "  </joint>\n"


def urdf_text(params: RobotParams | None = None) -> str:
    """Write the URDF of the open-chain equivalent of a robot.

    Args:
        params: robot parameters; ``None`` means the paper robot.

    Returns:
        The URDF document as text (deterministic: equal parameters give
        byte-identical text).

    """
    p = params if params is not None else RobotParams()
    w = LINK_WIDTH
    z_arm = max(p.l0 - p.l2 - 1.5 * w, 0.5 * w)  # height at which L1 is drawn
    passive = (-0.5 * 3.141592653589793, 0.5 * 3.141592653589793)
    parts = ['<?xml version="1.0"?>\n', '<robot name="rr4rr">\n']
    parts += [f'  <material name="{n}"><color rgba="{c}"/></material>\n' for n, c in _COLORS.items()]
    parts.append(_link("base_link", _cylinder((0, 0, z_arm / 2), 1.5 * w, z_arm, "black")))
    parts.append(
        _link(
            "L1",
            _inertial(p.m1, (p.lG1, 0, 0), p.IG1, p.IG1, p.IG1)
            + _box((p.l1 / 2, 0, z_arm), (p.l1 + 2 * w, w, w), "grey"),
        )
    )
    parts.append(_joint("J1", "revolute", "base_link", "L1", (0, 0, 0), "0 0 1", p.theta1_range))
    parts.append(
        _link(
            "L2",
            _inertial(p.m2, (0, 0, p.l0 - p.l2 / 2), p.IG2, p.IG2, p.IG2)
            + _box((0, 0, (z_arm + p.l0) / 2 + w / 2), (w, w, p.l0 - z_arm + w), "grey"),
        )
    )
    parts.append(_joint("J2", "revolute", "L1", "L2", (p.l1, 0, 0), "0 0 1", p.theta2_range))
    parts.append(
        _link(
            "L3",
            _inertial(p.m3, (p.lG3, 0, 0), p.IP3xx, p.IP3yy, p.IP3zz)
            + _box((p.l3 / 2, -w, 0), (p.l3, w / 2, w), "green"),
        )
    )
    parts.append(_joint("J3", "revolute", "L2", "L3", (0, 0, p.l0), "0 1 0", p.theta3_range))
    parts.append(
        _link(
            "L5",
            _inertial(p.m5, (0, 0, -p.l2 / 2), p.IG5, p.IG5, p.IG5)
            + _box((0, 0, -p.l2 / 2), (w, w, p.l2 + w), "grey")
            + _cylinder((0, 0, -p.l5 / 2), w / 4, p.l5, "black"),
        )
    )
    parts.append(_joint("P35", "revolute", "L3", "L5", (p.l3, 0, 0), "0 1 0", passive))
    parts.append(
        _link(
            "L6",
            _inertial(p.m6, (0, 0, 0), p.IG6, p.IG6, p.IG6)
            + _box((0, 0, w / 2), (2.5 * w, w, w / 2), "orange"),
        )
    )
    parts.append(_joint("J4", "revolute", "L5", "L6", (0, 0, -p.l5), "0 0 1", p.theta4_range))
    parts.append(
        _link(
            "L4",
            _inertial(p.m4, (p.lG4, 0, 0), p.IP4xx, p.IP4yy, p.IP4zz)
            + _box((p.l3 / 2, -w, 0), (p.l3, w / 2, w), "green"),
        )
    )
    parts.append(_joint("P24", "revolute", "L2", "L4", (0, 0, p.l0 - p.l2), "0 1 0", passive))
    for name, parent, origin in (
        ("ee", "L6", (0, 0, 0)),
        ("cut_L4", "L4", (p.l3, 0, 0)),
        ("cut_L5", "L5", (0, 0, -p.l2)),
        (S2_FRAME, "L2", (0, 0, p.l0 - p.l2)),
    ):
        parts.append(_link(name))
        parts.append(_joint(f"{name}_fixed", "fixed", parent, name, origin))
    parts.append("</robot>\n")
    return "".join(parts)


def loop_description() -> LoopDescription:
    """The loop description of the RR-4R-R tree: the cut pivot P45 and the actuated J1..J4."""
    return LoopDescription(
        ACTUATED_JOINTS, (LoopConstraint("P45", "cut_L4", "cut_L5", "point"),), Path("rr4rr.urdf")
    )


def write_urdf(path: str | Path, params: RobotParams | None = None) -> Path:
    """Write :func:`urdf_text` to ``path`` and return the path."""
    path = Path(path)
    path.write_text(urdf_text(params))
    return path
