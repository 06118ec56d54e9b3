"""A line's year: energy and CO2 from explicit inputs."""

import pytest

from rr4rr_pin import ParameterError
from rr4rr_pin.drives.year import LineYear, cycles_per_year


def test_known_answer():
    n = cycles_per_year(cycle_time=2.4, hours_per_day=16.0, days_per_year=250.0)
    assert n == pytest.approx(16 * 3600 * 250 / 2.4, rel=1e-15)
    a = LineYear(n, energy_per_cycle=120.0, grid_intensity=0.3, robots=10)
    assert a.energy_kwh == pytest.approx(n * 120.0 * 10 / 3.6e6, rel=1e-15)
    assert a.co2_kg == pytest.approx(a.energy_kwh * 0.3, rel=1e-15)
    b = LineYear(n, energy_per_cycle=60.0, grid_intensity=0.3, robots=10)
    saved_kwh, saved_co2 = b.saving_against(a)
    assert saved_kwh == pytest.approx(a.energy_kwh / 2, rel=1e-14) and saved_co2 == pytest.approx(
        a.co2_kg / 2
    )


def test_every_input_is_required_and_checked():
    with pytest.raises(TypeError):
        LineYear(1e6, 100.0)  # type: ignore[call-arg]  # no default grid intensity
    with pytest.raises(
        ParameterError, match=r"hours_per_day must be a finite number in \[0.0, 24.0\], got 25"
    ):
        cycles_per_year(2.0, 25, 200)
