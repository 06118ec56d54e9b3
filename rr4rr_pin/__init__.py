"""rr4rr_pin: dynamics, elastic balancing and natural motion of the RR-4R-R robot on Pinocchio.

Reference: L. Bruzzone, M. Verotti, P. Fanghella, "Dynamic model and
performance assessment of the natural motion of a SCARA-like manipulator in
pick-and-place tasks". Corrections to printed equations: ``docs/errata.md``.

The layout (``docs/design.md``): :mod:`~rr4rr_pin.chain` (any closed chain:
URDF plus loop description), :mod:`~rr4rr_pin.robot` (the RR-4R-R and its
closed forms), :mod:`~rr4rr_pin.balancing` (the devices, their registry, the
natural motion), :mod:`~rr4rr_pin.tasks` (trajectories, simulation, metrics),
:mod:`~rr4rr_pin.maps` (design maps), :mod:`~rr4rr_pin.design` (task-optimal
springs, down to a coil spring to order), :mod:`~rr4rr_pin.paper` (the
reproduction) and :mod:`~rr4rr_pin.app` (command line, config, viewer).
"""

from importlib.metadata import PackageNotFoundError, version

import lazy_loader

try:
    __version__ = version("rr4rr_pin")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"

# The public API is the list of imports in ``__init__.pyi``; each name is
# imported on first use, so ``import rr4rr_pin`` (and every ``rr4rr`` command)
# loads only the modules it needs.
__getattr__, _, _names = lazy_loader.attach_stub(__name__, __file__)
__all__ = [*_names, "__version__"]


def __dir__() -> list[str]:
    """The public names (``__all__``)."""
    return list(__all__)
