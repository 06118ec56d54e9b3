"""numba port of :func:`rr4rr_pin.robot.closed_form.torques` (loaded lazily by :mod:`rr4rr_pin.jit`).

The expressions are not copied: ``torque_terms`` of the closed form is compiled as is.
"""

from __future__ import annotations

import numba
import numpy as np

from .closed_form import torque_terms

_terms = numba.njit(cache=True, nogil=True)(torque_terms)


@numba.njit(cache=True, nogil=True)
def torques(
    c: np.ndarray, theta: np.ndarray, theta_d: np.ndarray, theta_dd: np.ndarray, el: np.ndarray
) -> np.ndarray:  # pragma: no cover - compiled; tested through closed_form.torques
    """Torques (N, 4) [N m], one sample at a time."""
    n = theta.shape[0]
    out = np.empty((n, 4))
    for i in range(n):
        t1, t2, t3, t4 = _terms(
            c,
            theta[i, 1],
            theta[i, 2],
            theta_d[i, 0],
            theta_d[i, 1],
            theta_d[i, 2],
            theta_dd[i, 0],
            theta_dd[i, 1],
            theta_dd[i, 2],
            theta_dd[i, 3],
            el[i],
        )
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = t1, t2, t3, t4
    return out


KERNELS = {"torques": torques}
