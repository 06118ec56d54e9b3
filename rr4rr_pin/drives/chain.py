r"""The energy of any closed chain's motion through one drive per actuator.

A :class:`~rr4rr_pin.chain.motion.ChainMotion` of a :class:`~rr4rr_pin.chain.ClosedChain`
gives the joint torques of its actuators (Pinocchio's constrained RNEA, with the chain's force
elements); each actuator's drive adds its rotor's reflected inertia on its own axis,

.. math::

    \tau_{j,a} = \tau_a + n_a^2 J_{m,a}\,\ddot\theta_a

(the armature, as the RR-4R-R's drives add theirs: ``rr4rr_pin.drives.with_drives``; a rotor's
gyroscopic terms on a moving body are left out), and the cycle's motor torques, electrical powers and
energies follow with the drives' model (:func:`~rr4rr_pin.drives.energy.axes_cycle`: copper loss,
friction, gear, the driver's regeneration), its balance closing to rounding. For the RR-4R-R this is
:func:`~rr4rr_pin.drives.energy.drive_cycle` of the robot carrying the rotors
(``tests/test_drive_chain.py`` holds them equal to 1e-12).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..chain.closed_chain import ClosedChain
from ..chain.forces import ForceElement
from ..chain.motion import ChainMotion
from ..checks import expects
from ..errors import ParameterError
from .drive import Drive
from .driver import Driver
from .energy import DriveCycle, axes_cycle


@expects(chain=ClosedChain, motion=ChainMotion)
def chain_cycle(
    chain: ClosedChain,
    motion: ChainMotion,
    drives: Sequence[Drive],
    driver: Driver | None = None,
    elements: Sequence[ForceElement] = (),
) -> DriveCycle:
    """The :class:`~rr4rr_pin.drives.energy.DriveCycle` of a chain's motion (module docstring).

    Args:
        chain: the closed chain.
        motion: a motion of its actuated joints.
        drives: one drive per actuated joint, in ``chain.description.actuated`` order.
        driver: the driver (default: :class:`~rr4rr_pin.drives.Driver`'s default).
        elements: the chain's force elements (springs) during the motion.

    Raises:
        ParameterError: not one drive per actuated joint.
    """
    if len(drives) != chain.n_actuated:
        raise ParameterError(
            f"drives must give one drive per actuated joint {list(chain.description.actuated)}, "
            f"got {len(drives)}"
        )
    motion.check(chain.n_actuated)
    tau = ClosedChain.inverse_dynamics(
        chain, motion.theta, motion.theta_d, motion.theta_dd, elements=elements
    )
    if not all(isinstance(d, Drive) for d in drives):
        raise ParameterError(f"drives must be Drive objects, got {[type(d).__name__ for d in drives]}")
    rotors = np.array([d.reflected_inertia for d in drives])
    tau = np.asarray(tau, dtype=float).reshape(motion.theta.shape) + motion.theta_dd * rotors
    return axes_cycle(motion.t, motion.theta_d, motion.theta_dd, tau, drives, driver or Driver())
