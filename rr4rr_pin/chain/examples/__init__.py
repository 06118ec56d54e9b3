"""Example closed chains shipped as data: an open-chain URDF plus its loop sidecar each.

* ``four_bar.urdf`` / ``four_bar.loop.toml``: a planar four-bar crank-rocker
  in the vertical x-z plane (ground 0.30 m, crank 0.10 m, coupler 0.35 m,
  rocker 0.25 m), actuated at the crank, with the frames ``spring_ground`` and
  ``spring_coupler`` for an optional spring. Its zero configuration is
  assembled on the open branch.
* ``five_bar.urdf`` / ``five_bar.loop.toml``: a planar five-bar with two
  actuated ground pivots in the vertical x-z plane (ground 0.20 m, proximal
  links 0.15 m, distal links 0.25 m), actuated at ``shoulder_1`` and
  ``shoulder_2``, cut at the distal-distal pin, with the frames
  ``spring_ground_1`` / ``spring_distal_1`` and ``spring_ground_2`` /
  ``spring_distal_2`` for two optional springs. Its zero configuration is
  assembled elbows out; every pair of shoulder angles assembles, and the
  working box ``|shoulder_i| <= 0.5`` rad stays clear of the singularities
  (see the URDF's comment).
"""

from __future__ import annotations

from pathlib import Path

from numpy.typing import ArrayLike

from ..closed_chain import ClosedChain

#: The directory of the example files.
EXAMPLES = Path(__file__).parent


def four_bar(gravity: ArrayLike = (0.0, 0.0, -9.81)) -> ClosedChain:
    """The four-bar crank-rocker of ``four_bar.urdf``, closed by ``four_bar.loop.toml``.

    Args:
        gravity: gravity vector [m/s^2] in world axes (the mechanism moves in
            the x-z plane, so the default points down, along -z).

    Returns:
        The closed chain; its one actuated coordinate is the crank angle [rad].
    """
    return ClosedChain.from_files(loops=EXAMPLES / "four_bar.loop.toml", gravity=gravity)


def five_bar(gravity: ArrayLike = (0.0, 0.0, -9.81)) -> ClosedChain:
    """The five-bar of ``five_bar.urdf``, closed by ``five_bar.loop.toml``.

    Args:
        gravity: gravity vector [m/s^2] in world axes (the mechanism moves in
            the x-z plane, so the default points down, along -z).

    Returns:
        The closed chain; its two actuated coordinates are the shoulder angles
        ``(shoulder_1, shoulder_2)`` [rad] from the zero configuration (elbows
        out), with the working box ``|shoulder_i| <= 0.5`` rad.
    """
    return ClosedChain.from_files(loops=EXAMPLES / "five_bar.loop.toml", gravity=gravity)
