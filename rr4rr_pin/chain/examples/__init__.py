"""Example closed chains shipped as data: an open-chain URDF plus its loop sidecar each.

* ``four_bar.urdf`` / ``four_bar.loop.toml``: a planar four-bar crank-rocker
  in the vertical x-z plane (ground 0.30 m, crank 0.10 m, coupler 0.35 m,
  rocker 0.25 m), actuated at the crank, with the frames ``spring_ground`` and
  ``spring_coupler`` for an optional spring. Its zero configuration is
  assembled on the open branch.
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
