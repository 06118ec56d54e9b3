r"""What the LS search reads of a mix, computed once, and its compiled inner steps.

The outer search of :func:`~rr4rr_pin.design.linear.optimize_ls` evaluates
thousands of attachments ``a`` on the same tasks. What does not depend on
``a`` is computed once per mix (:class:`LSTerms`): the cosines and sines of
every task's crank angle, its trapezoid weights times the task weight, its
WB crank torque. Per attachment only the three scalars ``A, B, C`` of Eq. (26)
change, so

* :meth:`LSTerms.bases` is :func:`~rr4rr_pin.design.linear.ls_bases` without
  the trigonometry (:meth:`~rr4rr_pin.balancing.Attachment.basis_of`, the
  bits of :meth:`~rr4rr_pin.balancing.LinearSpring.moment_basis`);
* :meth:`LSTerms.quadratic` is ``(G, h)`` of
  :func:`~rr4rr_pin.design.search.quadratic` in one compiled pass over the
  samples of the mix, the basis built on the fly (numba, see
  :mod:`rr4rr_pin.jit`); without numba it is the reference itself.

``tests/test_design_kernels.py`` checks both paths against the references to 1e-12 relative.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..balancing.base import as_angles
from ..jit import kernel
from ..tasks.dynamics import TaskDynamics, shares
from .packaging import abc_gradient, attachment_of
from .search import quadratic, trapezoid_weights

_MODULE = "rr4rr_pin.design._compiled"


@dataclass(frozen=True, eq=False)
class LSTerms:
    """The per-task arrays of the LS search (module docstring), each task's and the mix's concatenation.

    Attributes:
        dynamics: the tasks' WB dynamics.
        cos, sin: ``cos theta3``, ``sin theta3`` of each task [-], (N_i,).
        c3, s3, weights, tau3: the same over the mix, concatenated, with the trapezoid weights
            times the task weights [s] and the WB crank torque [N m], (sum N_i,).
    """

    dynamics: tuple[TaskDynamics, ...]
    cos: tuple[np.ndarray, ...]
    sin: tuple[np.ndarray, ...]
    c3: np.ndarray
    s3: np.ndarray
    weights: np.ndarray
    tau3: np.ndarray

    @classmethod
    def of(cls, dynamics: Sequence[TaskDynamics]) -> LSTerms:
        """The terms of a mix's dynamics."""
        angles = [np.ravel(as_angles(d.base.theta3)) for d in dynamics]
        cos = tuple(np.cos(t) for t in angles)
        sin = tuple(np.sin(t) for t in angles)
        weights = [trapezoid_weights(d.base.t) * w for d, w in zip(dynamics, shares(dynamics), strict=True)]
        return cls(
            tuple(dynamics),
            cos,
            sin,
            np.ascontiguousarray(np.concatenate(cos)),
            np.ascontiguousarray(np.concatenate(sin)),
            np.ascontiguousarray(np.concatenate(weights)),
            np.ascontiguousarray(np.concatenate([d.base.tau[:, 2] for d in dynamics]), dtype=float),
        )

    def bases(self, a: np.ndarray) -> list[np.ndarray]:
        """The LS moment basis on every task for attachment ``a`` (N_i, 2), as :func:`ls_bases`.

        Raises:
            ParameterError: ``a`` is no attachment (``C <= 0``).
        """
        attachment = attachment_of(a)
        return [attachment.basis_of(c, s) for c, s in zip(self.cos, self.sin, strict=True)]

    def quadratic(self, a: np.ndarray, use_numba: bool | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(G, h)`` of :func:`~rr4rr_pin.design.search.quadratic` at attachment ``a``.

        Args:
            a: ``(xS2, zS2, xS4, zS4)`` [m].
            use_numba: force the compiled (``True``) or numpy (``False``) path (:func:`rr4rr_pin.jit.kernel`).

        Raises:
            ParameterError: ``a`` is no attachment (``C <= 0``).
            ImportError: ``use_numba=True`` without numba.
        """
        compiled = kernel(_MODULE, "ls_quadratic", use_numba)
        if compiled is None:
            G, h, _ = quadratic(self.dynamics, self.bases(a))
            return G, h
        att = attachment_of(a)
        G, h = compiled(att.A, att.B, att.C, self.c3, self.s3, self.weights, self.tau3)
        return np.asarray(G), np.asarray(h)

    def gradient(self, a: np.ndarray, c: np.ndarray, use_numba: bool | None = None) -> np.ndarray:
        r"""The derivative of the integral of tau3^2 over the mix at fixed ``c`` w.r.t. ``a``, (4,).

        With the moment :math:`m = B c = \tfrac12 u (c_1 - c_2 / d)` of every sample,

        .. math::

            \frac{\partial}{\partial a_j} \sum_n w_n (\tau_n + m_n)^2
            = 2 \sum_n w_n (\tau_n + m_n) \Big(\tfrac12 (c_1 - \tfrac{c_2}{d})\, u_{,j}
            + \tfrac{u c_2}{2 d^2}\, d_{,j}\Big),

        :math:`u_{,j} = C_{,j} c_3 - B_{,j} s_3`, :math:`d_{,j} = (A_{,j} + B_{,j} c_3 + C_{,j} s_3) / (2 d)`
        [N^2 m s]. The numpy path is the reference (tested against finite differences).

        Raises:
            ParameterError: ``a`` is no attachment (``C <= 0``).
        """
        att = attachment_of(a)
        dA, dB, dC = abc_gradient(a)
        c1, c2 = float(c[0]), float(c[1])
        compiled = kernel(_MODULE, "ls_gradient", use_numba)
        if compiled is not None:
            args = (self.c3, self.s3, self.weights, self.tau3, c1, c2)
            return np.asarray(compiled(att.A, att.B, att.C, dA, dB, dC, *args))
        u = att.C * self.c3 - att.B * self.s3
        d = np.sqrt(att.A + att.B * self.c3 + att.C * self.s3)
        residual = self.weights * (self.tau3 + 0.5 * u * (c1 - c2 / d))
        du = dC[:, None] * self.c3 - dB[:, None] * self.s3
        dd = (dA[:, None] + dB[:, None] * self.c3 + dC[:, None] * self.s3) / (2.0 * d)
        dm = 0.5 * (c1 - c2 / d) * du + 0.5 * u * c2 / d**2 * dd
        return np.asarray(2.0 * np.einsum("jn,n->j", dm, residual))


def compiled_qp(use_numba: bool | None = None) -> Callable[..., Any] | None:
    """The compiled 2-D QP of :func:`rr4rr_pin.design.linear.qp_2d`, or ``None`` for the numpy path."""
    return kernel(_MODULE, "qp_2d", use_numba)
