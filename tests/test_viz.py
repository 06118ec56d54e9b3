"""The meshcat viewer: static HTML, the spring geometry, a real headless browser, the live server."""

import os
import re
import shutil
import signal
import subprocess
import sys
import time
import urllib.request

import matplotlib.image as mpimg
import numpy as np
import pytest

from rr4rr_pin import LinearSpring, sample, square_task
from rr4rr_pin.app.chain_viewer import (
    FILL,
    FOV_DEG,
    MAX_FRAMES,
    OPEN_CONTROLS_JS,
    SPRING_NODE,
    ChainViewer,
    _segment_transform,
    camera_framing,
)
from rr4rr_pin.app.viz import RobotViewer, write_html

CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--enable-unsafe-swiftshader",
    "--use-angle=swiftshader",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--window-size=900,700",
    "--virtual-time-budget=8000",
]


@pytest.fixture(scope="module")
def html_file(tmp_path_factory, robot):
    path = tmp_path_factory.mktemp("view") / "rr4rr.html"
    task = sample(robot.params, square_task(1.0), dt=1e-3)
    return write_html(path, task, robot, LinearSpring.tuned(robot.params, 1.0))


def test_static_html_is_self_contained(html_file):
    text = html_file.read_text()
    assert "<script>" in text and "MeshCat" in text
    assert not re.search(r"""(src|href)=["']https?://""", text)  # opens offline
    assert "animation" in text.lower()


def test_static_html_opens_the_playback_controls_and_prints_nothing(robot, tmp_path, capsys):
    write_html(tmp_path / "a.html", sample(robot.params, square_task(1.0), dt=1e-2), robot)
    assert OPEN_CONTROLS_JS in (tmp_path / "a.html").read_text()
    assert capsys.readouterr().out == ""  # no server URL for a page that needs no server


def recorded_frames(animation):
    """The frames of every track of a meshcat animation (one set: every node is set on every frame)."""
    return {tuple(t.frames) for clip in animation.clips.values() for t in clip.tracks.values()}


def test_the_animation_has_a_frame_budget_independent_of_the_task_duration(robot):
    """A short task plays at 30 fps; one 100 times longer in MAX_FRAMES frames, still at real speed."""
    viewer = RobotViewer(robot, LinearSpring.tuned(robot.params, 1.0), serve=False)
    short = sample(robot.params, square_task(1.0), dt=1e-2)  # 4 s
    animation = viewer.animate(short, play=False)
    assert recorded_frames(animation) == {tuple(range(121))}  # 4 s at 30 fps, both ends
    assert animation.default_framerate == 30.0
    long = sample(robot.params, square_task(100.0), dt=1.0)  # 400 s: 12001 frames at 30 fps
    animation = viewer.animate(long, play=False)
    assert recorded_frames(animation) == {tuple(range(MAX_FRAMES))}
    # fewer frames per second of task, the last at the end of the task: real speed
    assert (MAX_FRAMES - 1) / animation.default_framerate == pytest.approx(long.duration, rel=1e-12)


def test_camera_frames_the_points():
    pts = np.array([[0.0, 0.0, 0.0], [1.0, 0.4, 0.9], [0.2, -0.4, 0.1]])
    target, eye = camera_framing(pts)
    assert np.allclose(target, [0.5, 0.0, 0.45], atol=1e-15)
    radius = 0.5 * np.linalg.norm([1.0, 0.8, 0.9])
    half_angle = np.arctan(radius / np.linalg.norm(eye - target))
    assert np.degrees(half_angle) == pytest.approx(FILL * FOV_DEG / 2, rel=1e-12)  # an identity
    assert eye[2] > target[2]  # from above: the floor is seen under the robot


def test_spring_cylinder_spans_the_attachment_points():
    a, b = np.array([0.1, 0.2, 0.3]), np.array([0.4, -0.1, 0.9])
    t = _segment_transform(a, b)
    ends = t @ np.array([[0, -0.5, 0, 1], [0, 0.5, 0, 1]]).T  # a unit meshcat cylinder is along y
    assert np.allclose(ends[:3, 0], a, atol=1e-15) and np.allclose(ends[:3, 1], b, atol=1e-15)
    r = t[:3, :3] / np.linalg.norm(t[:3, :3], axis=0)
    assert np.allclose(r.T @ r, np.eye(3), atol=1e-12)


#: What enables the browser test on a machine without Chromium (README, "Set-up").
CHROMIUM_HINT = "apt-get install chromium (or set RR4RR_CHROMIUM=/path/to/chromium)"


def find_chromium():
    """The headless browser: $RR4RR_CHROMIUM, else chromium on the PATH.

    CI (env CI=true) installs Chromium (.ci/run), so there a missing browser fails the test;
    elsewhere the test is reported as skipped with the command that enables it.
    """
    explicit = os.environ.get("RR4RR_CHROMIUM")
    candidates = [explicit] if explicit else ["chromium", "chromium-browser", "google-chrome"]
    for name in candidates:
        if shutil.which(name):
            return shutil.which(name)
    message = f"headless Chromium is needed for the browser test: {CHROMIUM_HINT}"
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        pytest.fail(message)
    pytest.skip(message)


def check_framing(rgb):
    """The robot is drawn, framed near the middle of the 900 x 700 frame, on a grid under it."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    green = (g > r + 0.15) & (g > b + 0.1)  # bars L3, L4 (0.20, 0.62, 0.35)
    orange = (r > 0.7) & (g > 0.35) & (g < 0.7) & (b < 0.3)  # end effector L6
    red = (r > 0.55) & (g < 0.3) & (b < 0.3)  # the coil spring
    assert green.sum() > 500, f"only {green.sum()} green pixels: the robot is not drawn"
    assert orange.sum() > 10 and red.sum() > 30
    assert rgb.std() > 0.05  # not a blank canvas
    # framing: the robot's coloured parts span a good part of the 900 x 700 frame, near its middle
    # (measured: 16 % of the width, 32 % of the height, centre at (0.60, 0.41))
    h, w = r.shape
    ys, xs = np.nonzero(green | orange | red)
    assert (xs.max() - xs.min()) / w > 0.12 and (ys.max() - ys.min()) / h > 0.25
    assert 0.25 < (xs.max() + xs.min()) / 2 / w < 0.75 and 0.25 < (ys.max() + ys.min()) / 2 / h < 0.75
    # the floor grid (light grey lines) lies under the robot, none above it; the right 30 % of the
    # frame holds meshcat's control panel and is left out (measured: 921 grid pixels below, 0 above;
    # the view before the fix, docs/gallery/viewer.png of 1402ac0: 2 below, 4053 above)
    grey = (np.abs(r - g) < 0.06) & (np.abs(g - b) < 0.06) & (r > 0.45) & (r < 0.8)
    grey[:, int(0.7 * w) :] = False
    assert grey[ys.max() :].sum() > 400, "no floor grid under the robot"
    assert grey[: ys.min() - 10].sum() < 20, "grid lines above the robot"


def rendered(page, tmp_path):
    """Headless Chromium's screenshot of a static page, as RGB in [0, 1] (H, W, 3)."""
    shot = tmp_path / "shot.png"
    run = subprocess.run(
        [
            find_chromium(),
            *CHROMIUM_FLAGS,
            f"--user-data-dir={tmp_path / 'profile'}",
            f"--screenshot={shot}",
            page.as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=180,
    )
    assert shot.exists(), run.stderr[-2000:]
    return mpimg.imread(shot)[..., :3]


def test_browser_draws_the_robot(html_file, tmp_path):
    """Headless Chromium renders the static page; the robot's colours are on the screenshot."""
    rgb = rendered(html_file, tmp_path)
    check_framing(rgb)
    # the playback controls are open: meshcat's dark panel fills the top right (measured 39 %)
    h, w = rgb.shape[:2]
    dark = rgb.max(axis=-1) < 0.12
    assert dark[: h // 2, w // 2 :].mean() > 0.2, "the animation controls are not shown"


def test_live_viewer_serves_on_localhost():
    run = subprocess.Popen(
        [sys.executable, "-m", "rr4rr_pin.app.cli", "view", "--seconds", "20"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 60
        line = ""
        while time.monotonic() < deadline and "meshcat viewer:" not in line:
            line = run.stdout.readline()
        url = re.search(r"http://127\.0\.0\.1:\d+/static/", line)
        assert url, line
        with urllib.request.urlopen(url.group(0), timeout=10) as page:
            assert page.status == 200 and b"meshcat" in page.read().lower()
    finally:
        run.send_signal(signal.SIGINT)  # the CLI stops its meshcat server on Ctrl-C, and says so
        try:
            assert run.wait(timeout=20) == 130  # 128 + SIGINT, as every command
        finally:
            run.kill()


def screenshot(url, path, window="900,700"):
    flags = [f for f in CHROMIUM_FLAGS if not f.startswith("--window-size")]
    run = subprocess.run(
        [find_chromium(), *flags, f"--window-size={window}", f"--user-data-dir={path.parent / 'profile'}",
         f"--screenshot={path}", url],
        capture_output=True,
        text=True,
        timeout=180,
    )  # fmt: skip
    assert path.exists(), run.stderr[-2000:]
    return mpimg.imread(path)[..., :3]


def test_browser_sees_the_live_viewer_framed(robot, tmp_path):
    """The served viewer (websocket scene) frames the robot as the static page does."""
    viewer = RobotViewer(robot, LinearSpring.tuned(robot.params, 1.0))
    try:
        viewer.animate(sample(robot.params, square_task(1.0), dt=1e-2), play=False)
        check_framing(screenshot(viewer.url, tmp_path / "live.png"))
    finally:
        viewer.close()


def test_viewer_displays_a_configuration(robot):
    viewer = RobotViewer(robot, LinearSpring.tuned(robot.params, 1.0))
    try:
        viewer.display([0.1, 1.2, 0.3, -0.5])
        viewer.draw_path(np.array([[0.7, 0.0, 0.3], [0.8, 0.1, 0.4]]))
        assert viewer.url.startswith("http://127.0.0.1:")
    finally:
        viewer.close()


def _magenta_study(robot):
    import matplotlib.pyplot as plt

    from rr4rr_pin.paper.results import StudyResult, compared

    out = StudyResult()
    out.entries.append(compared("sec5.k_ls", 799.7))
    fig = plt.figure(figsize=(8, 3), facecolor=(1.0, 0.0, 1.0))  # a figure of one colour, to measure
    out.figures["fig05_free_vibration"] = fig
    return out


def test_browser_shows_the_report_figures_at_full_width(tmp_path):
    """The report's figures span the text column (they were capped at 560 px, half of it)."""
    from rr4rr_pin.paper.report import reproduce

    page = reproduce(tmp_path / "results", progress=False, studies=[("Natural motion", _magenta_study)])
    shot = tmp_path / "report.png"
    flags = [f for f in CHROMIUM_FLAGS if not f.startswith("--window-size")]
    subprocess.run(
        [find_chromium(), *flags, "--window-size=1200,2200", f"--user-data-dir={tmp_path / 'p'}",
         f"--screenshot={shot}", page.as_uri()],
        capture_output=True,
        timeout=180,
    )  # fmt: skip
    rgb = mpimg.imread(shot)[..., :3]
    magenta = (rgb[..., 0] > 0.9) & (rgb[..., 1] < 0.1) & (rgb[..., 2] > 0.9)
    assert magenta.any(), "the figure is not on the page"
    width = magenta.sum(axis=1).max() / rgb.shape[1]
    # measured 92 % (the 1100 px column); the old 560 px cap would give 47 %
    assert width > 0.8, f"the figure spans {width:.0%} of a 1200 px window"


def test_a_chain_and_its_springs_are_drawn_from_its_urdf(tmp_path):
    """The five-bar of the examples with two springs: the cylinders span the springs' ends over a motion,
    and headless Chromium shows the links and the (red) springs on the page."""
    from rr4rr_pin.chain import ChainMotion, PointToPointSpring
    from rr4rr_pin.chain.examples import five_bar

    chain = five_bar()
    springs = [
        PointToPointSpring("spring_ground_1", "spring_distal_1", 50.0, 0.1),
        PointToPointSpring("spring_ground_2", "spring_distal_2", 50.0, 0.1),
    ]
    viewer = ChainViewer(chain, elements=springs, serve=False)
    assert viewer.spring_nodes == [SPRING_NODE, f"{SPRING_NODE}_1"]
    motion = ChainMotion.from_waypoints([[-0.4, 0.3], [0.4, -0.3]], [0.0, 1.0], dt=1e-2)
    q = chain.tree_state(motion.theta[50])[0]
    for (node, transform), spring in zip(viewer._extras(q), springs, strict=True):
        a, b = spring.endpoints(chain.model, chain.data, q)
        ends = transform @ np.array([[0, -0.5, 0, 1], [0, 0.5, 0, 1]]).T
        assert np.allclose(ends[:3, 0], a[0], atol=1e-12) and np.allclose(ends[:3, 1], b[0], atol=1e-12), node
    animation = viewer.animate_motion(motion.t, motion.theta, play=False)
    assert recorded_frames(animation) == {tuple(range(31))}  # 1 s at 30 fps, both ends
    page = tmp_path / "chain.html"
    page.write_text(viewer.static_html(), encoding="utf-8")
    rgb = rendered(page, tmp_path)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    red = (r > 0.55) & (g < 0.3) & (b < 0.3)
    assert red.sum() > 30, f"only {red.sum()} red pixels: the springs are not drawn"
    assert rgb.std() > 0.05
