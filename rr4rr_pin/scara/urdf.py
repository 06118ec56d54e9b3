"""URDF of the conventional SCARA (RRPR, vertical axes) from :class:`ScaraParams`.

The tree is::

    base_link -J1(z)- L1 -J2(z)- L2 [+ forearm + tip, fixed] -J3(prismatic z)- quill -J4(z)- L6

As in :mod:`rr4rr_pin.robot.urdf`, the paper gives only the vertical moments of
inertia of the links, and the two horizontal ones are set equal to them (they
load the joint reactions only). The fixed forearm and tip bodies are merged
into L2 by Pinocchio. The quill's mass slides with J3 (a point mass on the
J4 axis) and its moment of inertia turns with J4 (on L6), as a ball-screw
spline's shaft does. The frame ``ee`` is the end-effector point E.
"""

from __future__ import annotations

from ..robot.urdf import _f, _inertial, _xyz
from .params import ScaraParams

JOINTS = ("J1", "J2", "J3", "J4")
EE_FRAME = "ee"


def _link(name: str, mass: float, com: tuple[float, float, float], inertia: float) -> str:
    return f'  <link name="{name}">\n' + _inertial(mass, com, inertia, inertia, inertia) + "  </link>\n"


def _joint(
    name: str, kind: str, parent: str, child: str, xyz: tuple[float, float, float], limits: str
) -> str:
    return (
        f'  <joint name="{name}" type="{kind}">\n'
        f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
        f'    <origin xyz="{_xyz(*xyz)}" rpy="0 0 0"/>\n'
        + ('    <axis xyz="0 0 1"/>\n' if kind != "fixed" else "")
        + limits
        + "  </joint>\n"
    )


def _limit(lo: float, hi: float) -> str:
    return f'    <limit lower="{_f(lo)}" upper="{_f(hi)}" effort="1e6" velocity="1e6"/>\n'


def urdf_text(sp: ScaraParams) -> str:
    """The URDF of the SCARA ``sp`` (module docstring)."""
    p = sp.robot
    s3 = sp.stroke
    return (
        '<?xml version="1.0"?>\n<robot name="scara">\n'
        '  <link name="base_link"/>\n'
        + _joint("J1", "revolute", "base_link", "L1", (0.0, 0.0, p.l0), _limit(*p.theta1_range))
        + _link("L1", p.m1, (p.lG1, 0.0, 0.0), p.IG1)
        + _joint("J2", "revolute", "L1", "L2", (p.l1, 0.0, 0.0), _limit(*p.theta2_range))
        + _link("L2", p.m2, (0.0, 0.0, 0.0), p.IG2)
        + _joint("forearm_joint", "fixed", "L2", "forearm", (0.0, 0.0, 0.0), "")
        + _link("forearm", p.m3, (p.lG3, 0.0, 0.0), p.IP3zz)
        + _joint("tip_joint", "fixed", "L2", "tip", (p.l3, 0.0, 0.0), "")
        + _link("tip", p.m5, (0.0, 0.0, 0.0), p.IG5)
        + _joint("J3", "prismatic", "L2", "quill", (p.l3, 0.0, -p.l5), _limit(*s3))
        + _link("quill", sp.m_quill, (0.0, 0.0, 0.0), 0.0)
        + _joint("J4", "revolute", "quill", "L6", (0.0, 0.0, 0.0), _limit(*p.theta4_range))
        + _link("L6", p.m6, (0.0, 0.0, 0.0), p.IG6 + sp.I_quill)
        + _joint("ee_joint", "fixed", "L6", EE_FRAME, (0.0, 0.0, 0.0), "")
        + f'  <link name="{EE_FRAME}"/>\n'
        + "</robot>\n"
    )
