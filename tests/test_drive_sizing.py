"""Motor sizing of a cycle: RMS, peak, speed margins and the envelope, on known cycles."""

import math

import numpy as np
import pytest

from rr4rr_pin.drives import Drive, Drivetrain, Motor, drive_cycle, size_axes


def test_margins_of_a_known_cycle():
    # half the cycle at 2 N m, half at 0 (a step: sampled twice at t = 1): RMS = 2 / sqrt(2)
    t = np.array([0.0, 1.0, 1.0, 2.0])
    tau = np.zeros((4, 4))
    tau[:2] = 2.0
    qd = np.full((4, 4), 10.0)
    m = Motor(k_t=1.0, R=1.0, J_m=0.0, tau_cont=1.5, tau_peak=2.5, speed_max=20.0, voltage=30.0, name="x")
    dt = Drivetrain((Drive(m),) * 4)  # type: ignore[arg-type]
    s = size_axes(drive_cycle(t, qd, np.zeros((4, 4)), tau, dt), dt)[0]
    assert s.rms == pytest.approx(math.sqrt(2.0), rel=1e-15)
    assert s.margins["rms"] == pytest.approx(1.5 / math.sqrt(2) - 1, rel=1e-14)
    assert s.margins["peak"] == pytest.approx(2.5 / 2 - 1, rel=1e-15)
    assert s.margins["speed"] == pytest.approx(20 / 10 - 1, rel=1e-15)
    # the voltage line at 10 rad/s: k_t (U - k_t w) / R = 20 N m, so every point is inside
    assert s.outside == 0 and s.passes and s.failed == []
    slow = Motor(k_t=1.0, R=4.0, J_m=0.0, tau_cont=1.0, tau_peak=2.5, speed_max=20.0, voltage=15.0)
    dt = Drivetrain((Drive(slow),) * 4)  # type: ignore[arg-type]
    s = size_axes(drive_cycle(t, qd, np.zeros((4, 4)), tau, dt), dt)[0]
    # limit (15 - 10) / 4 = 1.25 N m: the two 2 N m points are outside; RMS 1.41 > 1.0 fails
    assert s.outside == 2 and not s.passes and s.failed == ["rms", "envelope"]
