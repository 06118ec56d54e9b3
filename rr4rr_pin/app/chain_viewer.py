"""Meshcat browser viewer of any closed chain: its URDF's visuals, its springs, a path, an animation.

The chain is drawn from the visual geometry of its URDF with Pinocchio's
``MeshcatVisualizer``, closed (the passive joints come from the loop closure);
each point-to-point spring as a cylinder between its ends. An animation plays
a motion at real speed; :meth:`ChainViewer.static_html` packs scene and
animation into one self-contained HTML file that opens offline.

The live viewer's server (:mod:`rr4rr_pin.app.meshcat_server`) listens on
127.0.0.1 only, its web page included (meshcat's own server would serve the
page on every interface). A static page is built without any server: the
scene commands are recorded in this process by meshcat's own scene tree
(:class:`_OfflineWindow`). The RR-4R-R's viewer is one user
(:class:`rr4rr_pin.app.viz.RobotViewer`).
"""

from __future__ import annotations

import atexit
import contextlib
import io
import math
import subprocess
from collections.abc import Sequence
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..chain.closed_chain import ClosedChain
from ..chain.forces import ForceElement, PointToPointSpring
from ..checks import instance, shown
from ..errors import ParameterError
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
GRID_NODE = "rr4rr_extras/grid"
GRID_COLOR = 0x9A9A9A
GRID_STEP = 0.1  # [m]
#: Meshcat's vertical field of view [deg] and the part of it the robot fills [-].
FOV_DEG, FILL = 75.0, 0.65
#: Where the camera looks from, relative to the robot (front right, above) [-].
VIEW_DIRECTION = (1.0, -1.1, 0.75)
#: Opens meshcat's control panel and its Animations folder (play, pause, time, speed) on load.
OPEN_CONTROLS_JS = (
    "window.addEventListener('load', () => { viewer.gui.open(); viewer.gui.__folders['Scene'].close(); "
    "viewer.animator.folder.open(); });"
)
#: Most frames of an animation: 30 s of task at 30 fps (the paper's tasks S and R play at full rate). A frame
#: costs about 3 ms to record and 1 kB of page, so any task's page builds in about 3 s and weighs about 1 MB
#: of animation; a longer task is recorded at a lower frame rate (:meth:`ChainViewer.animate_motion`).
MAX_FRAMES = 900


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


def _served_window() -> tuple[Any, subprocess.Popen[bytes]]:
    """A meshcat window on a new loopback server (:mod:`rr4rr_pin.app.meshcat_server`)."""
    proc, zmq_url, web_url = meshcat_server.start()
    window = ViewerWindow.__new__(ViewerWindow)  # its __init__ would start meshcat's own server
    window.server_proc, window.zmq_url, window.web_url = proc, zmq_url, web_url
    window.connect_zmq()
    return window, proc


class ChainViewer:
    """A meshcat viewer of any closed chain (its URDF's visuals) and its point-to-point springs.

    Args:
        chain: the chain (:class:`~rr4rr_pin.chain.ClosedChain`; from ``from_files``, or with ``urdf``).
        urdf: the URDF's text or path (default the chain's ``urdf_path``); meshes are looked for in
            its folder.
        elements: force elements; each :class:`~rr4rr_pin.chain.PointToPointSpring` is drawn as a
            cylinder between its ends (others draw nothing).
        zmq_url: an existing meshcat server; ``None`` starts one (``serve``) or none.
        serve: start a server on loopback; ``False`` builds the scene in this process only
            (for :meth:`static_html`; nothing listens).
    """

    def __init__(
        self,
        chain: ClosedChain,
        urdf: str | Path | None = None,
        elements: Sequence[ForceElement] = (),
        zmq_url: str | None = None,
        serve: bool = True,
    ):
        instance(chain, ClosedChain, "chain")
        if not isinstance(elements, (list, tuple)) or not all(isinstance(e, ForceElement) for e in elements):
            raise ParameterError(f"elements must be force elements, got {shown(elements)}")
        self.chain = chain
        self.springs = [e for e in elements if isinstance(e, PointToPointSpring)]
        for spring in self.springs:
            spring.check(chain.model)
        visual = _visuals(chain, urdf)
        self.viz = MeshcatVisualizer(chain.model, visual, visual)
        self._server: subprocess.Popen[bytes] | None = None
        if zmq_url is not None:
            with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints its URL; self.url tells it
                self.viewer = meshcat.Visualizer(zmq_url=zmq_url)
        elif serve:
            window, self._server = _served_window()
            atexit.register(self.close)  # never leave a server behind
            self.viewer = meshcat.Visualizer(window=window)
        else:
            self.viewer = meshcat.Visualizer(window=_OfflineWindow())
        self.viz.initViewer(viewer=self.viewer)
        self.viz.loadViewerModel(rootNodeName=ROOT)
        material = mg.MeshLambertMaterial(color=SPRING_COLOR)
        for node in self.spring_nodes:
            self.viewer[node].set_object(mg.Cylinder(1.0, SPRING_RADIUS), material)
        self.viewer["/Grid"].set_property("visible", False)  # meshcat's 20 m grid: ours is under the robot
        rest = self.chain.actuated_coordinates(self.chain.reference)
        self.display(rest)
        self.frame(self._points(np.atleast_2d(rest)))

    @property
    def spring_nodes(self) -> list[str]:
        """The meshcat node of each spring drawn (the first is :data:`SPRING_NODE`)."""
        return [SPRING_NODE if i == 0 else f"{SPRING_NODE}_{i}" for i in range(len(self.springs))]

    def frame(self, points: ArrayLike) -> None:
        """Put the camera on ``points`` (N, 3) [m] and a floor grid under them.

        The camera looks from the front right, above, at the centre of the points'
        bounding box, from the distance at which their bounding sphere fills
        :data:`FILL` of meshcat's 75 deg vertical field of view; the grid spans
        the points' footprint (and the base) on the floor z = 0, in steps of
        :data:`GRID_STEP`.
        """
        pts = np.asarray(points, dtype=float)[:, :3]
        self.look_at(*camera_framing(pts))
        self._draw_grid(pts.min(axis=0)[:2], pts.max(axis=0)[:2])

    def _draw_grid(self, lo: np.ndarray, hi: np.ndarray) -> None:
        lo = np.floor(lo / GRID_STEP - 1) * GRID_STEP
        hi = np.ceil(hi / GRID_STEP + 1) * GRID_STEP
        xs = np.arange(lo[0], hi[0] + 0.5 * GRID_STEP, GRID_STEP)
        ys = np.arange(lo[1], hi[1] + 0.5 * GRID_STEP, GRID_STEP)
        ends = [((x, ys[0]), (x, ys[-1])) for x in xs] + [((xs[0], y), (xs[-1], y)) for y in ys]
        pts = np.array([[*p, 0.0] for seg in ends for p in seg], dtype=np.float32).T
        material = mg.LineBasicMaterial(color=GRID_COLOR, linewidth=1)
        self.viewer[GRID_NODE].set_object(mg.LineSegments(mg.PointsGeometry(pts), material))

    def _points(self, theta: np.ndarray) -> np.ndarray:
        """Joint and frame origins of the chain at actuated coordinates ``theta`` (K, na), the origin [m]."""
        model, data = self.chain.model, self.chain.data
        points = [np.zeros(3)]
        for row in np.atleast_2d(theta):
            q = self.chain.tree_state(row)[0]
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacements(model, data)
            points += [f.translation.copy() for f in data.oMf]
        return np.array(points)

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
        """Show the chain at actuated coordinates ``theta`` [rad or m], (na,)."""
        q = self.chain.tree_state(np.asarray(theta, dtype=float))[0]
        self.viz.display(q)
        for node, transform in self._extras(q):
            self.viewer[node].set_transform(transform)

    def draw_path(self, points: ArrayLike) -> None:
        """Draw a polyline through points (N, 3) [m]."""
        pts = np.asarray(points, dtype=float)[:, :3].T.astype(np.float32)
        self.viewer[PATH_NODE].set_object(
            mg.Line(mg.PointsGeometry(pts), mg.LineBasicMaterial(color=PATH_COLOR, linewidth=2))
        )

    def animate_motion(
        self,
        t: ArrayLike,
        theta: ArrayLike,
        fps: float = 30.0,
        play: bool = True,
        points: ArrayLike | None = None,
    ) -> meshcat.animation.Animation:
        """Record a motion, times ``t`` (N,) [s] and actuated coordinates ``theta`` (N, na), at real speed.

        At most :data:`MAX_FRAMES` frames, whatever the duration: a motion longer than
        ``(MAX_FRAMES - 1) / fps`` seconds is recorded at the lower rate ``(MAX_FRAMES - 1) / duration``
        frames per second (meshcat interpolates between frames, so it still plays at real speed). The
        camera frames the chain over the whole motion (and ``points`` (M, 3) [m], if given). Meshcat's
        controls (Open Controls > Animations: play, pause, reset, time, speed) play it back.
        """
        times_in = np.asarray(t, dtype=float)
        th = np.asarray(theta, dtype=float).reshape(len(times_in), -1)
        every = max(len(times_in) // 12, 1)
        framed = self._points(th[::every])
        if points is not None:
            framed = np.vstack((framed, np.asarray(points, dtype=float)[:, :3]))
        self.frame(framed)
        duration = float(times_in[-1] - times_in[0])
        rate = min(fps, (MAX_FRAMES - 1) / duration) if duration > 0.0 else fps
        anim = meshcat.animation.Animation(default_framerate=rate)
        times = times_in[0] + np.arange(0.0, duration + 1e-12, 1.0 / rate)[:MAX_FRAMES]
        rows = np.minimum(np.searchsorted(times_in, times), len(times_in) - 1)
        model, data = self.chain.model, self.viz.data
        for frame_index, row in enumerate(rows):
            q = self.chain.tree_state(th[row])[0]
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
        """The scene (and animation, if any) as one self-contained HTML page, its controls open."""
        page = str(self.viewer.static_html())
        return page.replace("</body>", f"<script>{OPEN_CONTROLS_JS}</script></body>", 1)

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
        out = []
        for node, spring in zip(self.spring_nodes, self.springs, strict=True):
            a, b = spring.endpoints(self.chain.model, self.chain.data, q)
            out.append((node, _segment_transform(a[0], b[0])))
        return out


def _visuals(chain: ClosedChain, urdf: str | Path | None) -> Any:
    """The chain's visual geometry from its URDF (text or path; meshes found beside the file)."""
    source = urdf if urdf is not None else chain.urdf_path
    if source is None:
        raise ParameterError(
            "the viewer needs the chain's URDF: load it with ClosedChain.from_files, or give urdf="
        )
    if isinstance(source, Path) or (isinstance(source, str) and "<robot" not in source):
        path = Path(source)
        if not path.is_file():
            raise ParameterError(f"URDF not found: {path}")
        return pin.buildGeomFromUrdf(
            chain.model, str(path), pin.GeometryType.VISUAL, package_dirs=[str(path.parent)]
        )
    return pin.buildGeomFromUrdfString(chain.model, source, pin.GeometryType.VISUAL)


def camera_framing(points: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Camera ``(target, eye)`` [m] that frames points (N, 3) [m].

    The target is the centre of the points' bounding box; the eye lies along
    :data:`VIEW_DIRECTION` at the distance where the bounding sphere (radius
    at least 0.1 m) spans :data:`FILL` of the vertical field of view :data:`FOV_DEG`.
    """
    pts = np.asarray(points, dtype=float)[:, :3]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    target = 0.5 * (lo + hi)
    radius = max(0.5 * float(np.linalg.norm(hi - lo)), 0.1)
    distance = radius / math.tan(math.radians(0.5 * FOV_DEG) * FILL)
    direction = np.asarray(VIEW_DIRECTION, dtype=float) / np.linalg.norm(VIEW_DIRECTION)
    return target, target + distance * direction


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
