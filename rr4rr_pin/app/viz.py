"""Meshcat browser viewer of the RR-4R-R: robot, closed parallelogram, spring, path, animation.

The robot is drawn from the visual geometry of its URDF with Pinocchio's
``MeshcatVisualizer``; the parallelogram is drawn closed (the passive joints
come from the loop closure), the linear spring as a cylinder between S2 and S4,
and a task's end-effector path as a line. An animation plays a task at real
speed; :meth:`RobotViewer.static_html` packs scene and animation into one
self-contained HTML file that opens offline.

The live viewer's server (:mod:`rr4rr_pin.app.meshcat_server`) listens on
127.0.0.1 only, its web page included (meshcat's own server would serve the
page on every interface); ``web_host`` opens it deliberately. A static page
is built without any server: the scene commands are recorded in this process
by meshcat's own scene tree (:class:`_OfflineWindow`).
"""

from __future__ import annotations

import atexit
import subprocess
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..balancing import Balancing, LinearSpring
from ..chain.forces import PointToPointSpring
from ..files import write_text
from ..robot.model import Robot
from ..tasks.trajectories import Trajectory
from . import meshcat_server

try:  # optional at import time: the science does not need a viewer
    import meshcat
    import meshcat.animation
    import meshcat.geometry as mg
    import umsgpack
    from meshcat.servers.tree import SceneTree
    from meshcat.servers.zmqserver import ZMQWebSocketBridge
    from meshcat.visualizer import ViewerWindow
    from pinocchio.visualize import MeshcatVisualizer
    from pinocchio.visualize.meshcat_visualizer import applyScalingOnHomegeneousTransform
except ImportError as err:  # pragma: no cover - meshcat is a declared dependency
    raise ImportError("the viewer needs meshcat: pip install meshcat") from err

ROOT = "rr4rr"
SPRING_NODE = "rr4rr_extras/spring"
PATH_NODE = "rr4rr_extras/path"
SPRING_RADIUS = 0.008  # [m], drawn only
SPRING_COLOR = 0xD62728
PATH_COLOR = 0x1F77B4


class _Reply:
    """Stands for the bridge's ZMQ socket: keeps the last reply."""

    reply = b""

    def send(self, data: bytes) -> None:
        self.reply = data


class _OfflineWindow:
    """A meshcat window without a server: meshcat's bridge logic run on an in-process scene tree."""

    server_proc = None
    web_url = ""

    def __init__(self) -> None:
        self._bridge = SimpleNamespace(
            tree=SceneTree(), websocket_pool=set(), zmq_socket=_Reply(), forward_to_websockets=lambda f: None
        )

    def _call(self, frames: list[bytes]) -> bytes:
        ZMQWebSocketBridge.handle_zmq(self._bridge, frames)
        return bytes(self._bridge.zmq_socket.reply)

    def send(self, command: Any) -> None:
        data = command.lower()
        self._call([data["type"].encode("utf-8"), data["path"].encode("utf-8"), umsgpack.packb(data)])

    def get_scene(self) -> str:
        return self._call([b"get_scene"]).decode("utf-8")


def _served_window(web_host: str) -> tuple[Any, subprocess.Popen[bytes]]:
    """A meshcat window on a new loopback server (:mod:`rr4rr_pin.app.meshcat_server`)."""
    proc, zmq_url, web_url = meshcat_server.start(web_host)
    window = ViewerWindow.__new__(ViewerWindow)  # its __init__ would start meshcat's own server
    window.server_proc, window.zmq_url, window.web_url = proc, zmq_url, web_url
    window.connect_zmq()
    return window, proc


class RobotViewer:
    """A meshcat viewer of a robot.

    Args:
        robot: the robot to draw; ``None`` is the paper's.
        spring: a linear spring to draw between S2 and S4 (other devices draw nothing).
        zmq_url: an existing meshcat server; ``None`` starts one (``serve``) or none.
        serve: start a server on loopback; ``False`` builds the scene in this process only
            (for :meth:`static_html`; nothing listens).
        web_host: the address the web page is served on; the default 127.0.0.1 is reachable
            from this machine only, ``"0.0.0.0"`` opens it to the network.
    """

    def __init__(
        self,
        robot: Robot | None = None,
        spring: Balancing | None = None,
        zmq_url: str | None = None,
        serve: bool = True,
        web_host: str = meshcat_server.LOOPBACK,
    ):
        self.robot = robot if robot is not None else Robot()
        self.spring = spring if isinstance(spring, LinearSpring) else None
        visual = pin.buildGeomFromUrdfString(self.robot.model, self.robot.urdf, pin.GeometryType.VISUAL)
        self.viz = MeshcatVisualizer(self.robot.model, visual, visual)
        self._server: subprocess.Popen[bytes] | None = None
        if zmq_url is not None:
            self.viewer = meshcat.Visualizer(zmq_url=zmq_url)
        elif serve:
            window, self._server = _served_window(web_host)
            atexit.register(self.close)  # never leave a server behind
            self.viewer = meshcat.Visualizer(window=window)
        else:
            self.viewer = meshcat.Visualizer(window=_OfflineWindow())
        self.viz.initViewer(viewer=self.viewer)
        self.viz.loadViewerModel(rootNodeName=ROOT)
        if self.spring is not None:
            material = mg.MeshLambertMaterial(color=SPRING_COLOR)
            self.viewer[SPRING_NODE].set_object(mg.Cylinder(1.0, SPRING_RADIUS), material)
        self.look_at(target=(0.55, 0.0, 0.45), eye=(1.9, -1.7, 1.3))
        self.display(np.zeros(4))

    def look_at(self, target: ArrayLike, eye: ArrayLike) -> None:
        """Point the camera from ``eye`` at ``target`` (world coordinates [m]).

        Meshcat's camera orbits the origin of ``/Cameras/default``; its
        ``rotated`` child is y-up, so world ``(dx, dy, dz)`` is ``(dx, dz, -dy)`` there.
        """
        t = np.asarray(target, dtype=float)
        d = np.asarray(eye, dtype=float) - t
        placement = np.eye(4)
        placement[:3, 3] = t
        self.viewer["/Cameras/default"].set_transform(placement)
        self.viewer["/Cameras/default/rotated/<object>"].set_property("position", [d[0], d[2], -d[1]])

    @property
    def url(self) -> str:
        """The address of the viewer in a browser (on 127.0.0.1); empty without a server."""
        return str(self.viewer.url())

    def display(self, theta: ArrayLike) -> None:
        """Show the robot at actuated angles ``theta`` [rad], (4,)."""
        q = self.robot.tree_state(np.asarray(theta, dtype=float))[0]
        self.viz.display(q)
        for node, transform in self._extras(q):
            self.viewer[node].set_transform(transform)

    def draw_path(self, points: ArrayLike) -> None:
        """Draw a polyline through end-effector points (N, 3) [m]."""
        pts = np.asarray(points, dtype=float)[:, :3].T.astype(np.float32)
        self.viewer[PATH_NODE].set_object(
            mg.Line(mg.PointsGeometry(pts), mg.LineBasicMaterial(color=PATH_COLOR, linewidth=2))
        )

    def animate(
        self, trajectory: Trajectory, fps: float = 30.0, play: bool = True
    ) -> meshcat.animation.Animation:
        """Record the task as a meshcat animation at real speed (``fps`` frames per second)."""
        self.draw_path(trajectory.x)
        anim = meshcat.animation.Animation(default_framerate=fps)
        times = np.arange(0.0, trajectory.duration + 1e-12, 1.0 / fps)
        rows = np.minimum(np.searchsorted(trajectory.t, times), len(trajectory.t) - 1)
        model, data = self.robot.model, self.viz.data
        for frame_index, row in enumerate(rows):
            q = self.robot.tree_state(trajectory.theta[row])[0]
            pin.forwardKinematics(model, data, q)
            pin.updateGeometryPlacements(model, data, self.viz.visual_model, self.viz.visual_data)
            with anim.at_frame(self.viewer, frame_index) as frame:
                for obj in self.viz.visual_model.geometryObjects:
                    node = self.viz.getViewerNodeName(obj, pin.GeometryType.VISUAL)
                    placement = self.viz.visual_data.oMg[self.viz.visual_model.getGeometryId(obj.name)]
                    frame[node].set_transform(
                        applyScalingOnHomegeneousTransform(placement.homogeneous, obj.meshScale)
                    )
                for node, transform in self._extras(q):
                    frame[node].set_transform(transform)
        self.viewer.set_animation(anim, play=play, repetitions=1000)
        return anim

    def static_html(self) -> str:
        """The scene (and animation, if any) as one self-contained HTML page."""
        return str(self.viewer.static_html())

    def close(self) -> None:
        """Stop the meshcat server this viewer started (if any)."""
        proc = self._server
        if proc is not None and proc.poll() is None:
            proc.terminate()
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:  # pragma: no cover - a server that ignores SIGTERM
                proc.kill()
                proc.wait()
        if proc is not None and proc.stdout is not None:
            proc.stdout.close()

    def _extras(self, q: np.ndarray) -> list[tuple[str, np.ndarray]]:
        if self.spring is None:
            return []
        (element,) = self.robot.balancing_elements(self.spring)
        assert isinstance(element, PointToPointSpring)
        a, b = element.endpoints(self.robot.model, self.robot.data, q)
        return [(SPRING_NODE, _segment_transform(a[0], b[0]))]


def _segment_transform(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Transform of a unit meshcat cylinder (along y, centred) onto the segment a-b."""
    axis = b - a
    length = float(np.linalg.norm(axis))
    y = axis / length
    helper = np.array([1.0, 0.0, 0.0]) if abs(y[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    x = np.cross(y, helper)
    x /= np.linalg.norm(x)
    z = np.cross(x, y)
    out = np.eye(4)
    out[:3, 0], out[:3, 1], out[:3, 2] = x, y * length, z
    out[:3, 3] = 0.5 * (a + b)
    return out


def write_html(
    path: str | Path,
    trajectory: Trajectory | None = None,
    robot: Robot | None = None,
    spring: Balancing | None = None,
) -> Path:
    """Write a static HTML page of the robot (animating ``trajectory`` if given) [path].

    No server is started. The file is written safely (:func:`rr4rr_pin.files.write_text`).

    Raises:
        OutputError: ``path`` exists and is not a regular file, or its folder is not writable.
    """
    from ..files import check_target

    check_target(path, "html file")
    viewer = RobotViewer(robot, spring, serve=False)
    if trajectory is not None:
        viewer.animate(trajectory)
    write_text(path, viewer.static_html(), "html file")
    return Path(path)
