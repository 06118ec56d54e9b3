"""Exceptions raised by rr4rr_pin.

Every error the package raises on bad input derives from :class:`Rr4rrError`.
The specific subclasses also derive from :class:`ValueError`, so code that
already catches ``ValueError`` keeps working. Messages name the parameter,
the offending value and the valid range.
"""

from __future__ import annotations


class Rr4rrError(Exception):
    """Base class of every error raised by rr4rr_pin."""


class ParameterError(Rr4rrError, ValueError):
    """A robot, spring or task parameter is unphysical or out of range."""


class UnreachableError(Rr4rrError, ValueError):
    """A Cartesian point lies outside the workspace of the robot."""


class JointLimitError(Rr4rrError, ValueError):
    """A joint coordinate lies outside its range."""


class ShapeError(Rr4rrError, ValueError):
    """An array argument does not have the expected shape."""


class ArgumentError(Rr4rrError, TypeError):
    """An argument of the API is not of the class it must be (a ``RobotParams`` where a ``Robot`` goes)."""


class OutputError(Rr4rrError, OSError):
    """An output path cannot be written without replacing something the package did not write."""
