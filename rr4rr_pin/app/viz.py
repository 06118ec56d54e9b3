"""Meshcat browser viewer of the RR-4R-R: robot, closed parallelogram, spring, path, animation.

A :class:`~rr4rr_pin.app.chain_viewer.ChainViewer` of the robot's URDF and its
linear spring (drawn between S2 and S4), with a task's end-effector path; an
animation plays a task at real speed, and :func:`write_html` writes a static,
self-contained page (no server). The live viewer listens on 127.0.0.1 only
(:mod:`rr4rr_pin.app.chain_viewer`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..balancing import Balancing, LinearSpring
from ..checks import expects
from ..files import write_text
from ..robot.model import Robot
from ..tasks.trajectories import Trajectory
from .chain_viewer import ChainViewer, meshcat


class RobotViewer(ChainViewer):
    """A meshcat viewer of the RR-4R-R: a :class:`ChainViewer` of its URDF and its linear spring.

    Args:
        robot: the robot to draw; ``None`` is the paper's.
        spring: a linear spring to draw between S2 and S4 (other devices draw nothing).
        zmq_url: an existing meshcat server; ``None`` starts one (``serve``) or none.
        serve: start a server on loopback; ``False`` builds the scene in this process only
            (for :meth:`static_html`; nothing listens).
    """

    def __init__(
        self,
        robot: Robot | None = None,
        spring: Balancing | None = None,
        zmq_url: str | None = None,
        serve: bool = True,
    ):
        self.robot = robot if robot is not None else Robot()
        self.spring = spring if isinstance(spring, LinearSpring) else None
        elements = self.robot.balancing_elements(self.spring) if self.spring is not None else []
        super().__init__(self.robot, self.robot.urdf, elements, zmq_url, serve)

    def _robot_points(self, theta: np.ndarray) -> np.ndarray:
        """Joint and frame origins of the robot at configurations ``theta`` (K, 4), and the base [m]."""
        return self._points(theta)

    def animate(
        self, trajectory: Trajectory, fps: float = 30.0, play: bool = True
    ) -> meshcat.animation.Animation:
        """Record the task as a meshcat animation at real speed (:meth:`ChainViewer.animate_motion`).

        The end effector's path is drawn and framed with the robot.
        """
        self.draw_path(trajectory.x)
        return self.animate_motion(trajectory.t, trajectory.theta, fps, play, points=trajectory.x)


@expects(trajectory=Trajectory, robot=Robot, spring=Balancing)
def write_html(
    path: str | Path,
    trajectory: Trajectory | None = None,
    robot: Robot | None = None,
    spring: Balancing | None = None,
    *,
    atomic: bool = True,
) -> Path:
    """Write a static HTML page of the robot (animating ``trajectory`` if given) [path].

    No server is started. The file is written safely (:func:`rr4rr_pin.files.write_text`);
    with ``atomic=False``, ``path`` is written in place: a temporary of
    :func:`rr4rr_pin.files.staged` that the caller commits (the CLI, once it has printed).

    Raises:
        OutputError: ``path`` exists and is not a regular file, or its folder is not writable.
    """
    from ..files import check_target

    check_target(path, "html file")
    viewer = RobotViewer(robot, spring, serve=False)
    if trajectory is not None:
        viewer.animate(trajectory)
    if atomic:
        write_text(path, viewer.static_html(), "html file")
    else:
        Path(path).write_text(viewer.static_html(), encoding="utf-8")
    return Path(path)
