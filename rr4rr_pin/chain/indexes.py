r"""The indexes of a chain's motion, over several actuators: ICE (Eq. 48) and the peak torques.

For the actuator torques :math:`\tau` (N, na) of a :class:`~rr4rr_pin.chain.motion.ChainMotion`,

.. math::

    ICE = \sum_{a=1}^{n_a} \int \sigma_a \tau_a^2\,dt, \qquad
    \sigma_a = [\tau_a \dot\theta_a \ge 0], \qquad
    \tau_{a,max} = \max_t |\tau_a(t)|

each actuator with its own power sign, by the rule of
:func:`~rr4rr_pin.tasks.indexes.ice_integral` (trapezoids, jumps, the
sign-change correction): the RR-4R-R's ICE is the case na = 4. The units are
those of the actuators: N^2 m^2 s for revolute ones (N^2 s for prismatic ones).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import ShapeError
from ..tasks.indexes import ice_integral
from .motion import ChainMotion


def _torques(motion: ChainMotion, tau: ArrayLike) -> np.ndarray:
    arr = np.asarray(tau, dtype=float)
    if arr.ndim == 1 and motion.n_actuated == 1:
        arr = arr[:, None]
    if arr.shape != motion.theta.shape:
        raise ShapeError(f"tau must be of shape {motion.theta.shape} like the motion, got {arr.shape}")
    return arr


def ice_per_actuator(motion: ChainMotion, tau: ArrayLike) -> np.ndarray:
    """ICE of each actuator [N^2 m^2 s], (na,): Eq. 48 with the actuator's own power sign."""
    return np.asarray(ice_integral(motion.t, _torques(motion, tau), motion.theta_d), dtype=float)


def peak_per_actuator(motion: ChainMotion, tau: ArrayLike) -> np.ndarray:
    """``max |tau_a|`` of each actuator [N m], (na,)."""
    return np.asarray(np.abs(_torques(motion, tau)).max(axis=0), dtype=float)


def motion_indexes(motion: ChainMotion, tau: ArrayLike) -> dict[str, np.ndarray | float]:
    """``{"ICE": sum, "ICE_per_actuator": (na,), "tau_max": (na,)}`` of a motion's actuator torques."""
    per = ice_per_actuator(motion, tau)
    return {"ICE": float(per.sum()), "ICE_per_actuator": per, "tau_max": peak_per_actuator(motion, tau)}
