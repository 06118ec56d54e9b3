"""The meshcat server of the viewer, bound to the loopback interface.

meshcat 0.3.2's ``meshcat.servers.zmqserver`` binds its ZMQ socket to
127.0.0.1 but starts its web server with tornado's ``app.listen(port)``,
which listens on every interface (``0.0.0.0`` and ``[::]``): anyone on the
network could watch. This module runs the same bridge with the web server
bound to 127.0.0.1, as its ZMQ socket: the viewer is reachable from this
machine only (an SSH tunnel serves another).

Run as ``python -m rr4rr_pin.app.meshcat_server``; it prints
``zmq_url=...`` and ``web_url=...`` like meshcat's server, and ends with its
parent on Linux (so a killed viewer leaves no server behind).
"""

from __future__ import annotations

import argparse
import ctypes
import signal
import subprocess
import sys
from typing import Any

LOOPBACK = "127.0.0.1"


def _die_with_parent() -> None:
    """Ask Linux to send SIGTERM to this process when its parent ends (no-op elsewhere)."""
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):  # pragma: no cover - no libc
            pass


def main(argv: list[str] | None = None) -> None:
    """Serve meshcat with its web server and its ZMQ socket on 127.0.0.1."""
    argparse.ArgumentParser(description=__doc__).parse_args(argv)
    _die_with_parent()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    from meshcat.servers.zmqserver import ZMQWebSocketBridge

    class LoopbackBridge(ZMQWebSocketBridge):  # type: ignore[misc]
        def make_app(self) -> Any:
            app = super().make_app()
            listen = app.listen
            app.listen = lambda port, **kw: listen(port, address=LOOPBACK, **kw)
            return app

    bridge = LoopbackBridge(host=LOOPBACK)
    print(f"zmq_url={bridge.zmq_url}", flush=True)
    print(f"web_url={bridge.web_url}", flush=True)
    try:
        bridge.run()
    except KeyboardInterrupt:
        pass


def start() -> tuple[subprocess.Popen[bytes], str, str]:
    """Start the server as a child process; return it, its ZMQ URL and its web URL.

    Raises:
        RuntimeError: the server ended before printing its addresses.
    """
    proc = subprocess.Popen(
        [sys.executable, "-u", "-m", "rr4rr_pin.app.meshcat_server"],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
    )
    urls: dict[str, str] = {}
    assert proc.stdout is not None
    while len(urls) < 2:
        line = proc.stdout.readline().decode("utf-8", "replace").strip()
        if not line and proc.poll() is not None:
            raise RuntimeError(f"the meshcat server ended with status {proc.returncode} before serving")
        key, _, value = line.partition("=")
        if key in ("zmq_url", "web_url"):
            urls[key] = value
    return proc, urls["zmq_url"], urls["web_url"]


if __name__ == "__main__":
    main()
