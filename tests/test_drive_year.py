"""A line's year: energy and CO2 from explicit inputs."""

import pytest

from rr4rr_pin import ParameterError
from rr4rr_pin.drives import summary_units, year_summary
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
        ParameterError, match=r"^hours_per_day must be a finite number in \[0, 24\] h, got 25$"
    ):
        cycles_per_year(2.0, 25, 200)
    with pytest.raises(ParameterError, match=r"^cycle_time must be a finite number > 0 s, got 0$"):
        cycles_per_year(0, 16, 200)
    with pytest.raises(
        ParameterError, match=r"^grid_intensity must be a finite number in \[0, 100\] kg CO2/kWh, got -0.1$"
    ):
        LineYear(1e6, 100.0, -0.1)
    with pytest.raises(ParameterError, match=r"^robots must be an integer in \[1, 1000000\], got 2.5$"):
        LineYear(1e6, 100.0, 0.3, robots=2.5)  # type: ignore[arg-type]


def test_year_summary_numbers_and_units():
    year = LineYear(cycles_per_year(2.4, 16.0, 250.0), energy_per_cycle=120.0, grid_intensity=0.3, robots=10)
    s = year_summary(year)
    assert s == {
        "energy": year.energy_kwh * 3.6e6,  # J, SI
        "co2": year.co2_kg,
        "robots": 10,
        "cycles_per_year": year.cycles_per_year,
        "grid_intensity": 0.3,
    }
    units = summary_units()
    assert {k: units[k] for k in s} == {
        "energy": "J (per year; 1 kWh = 3.6e6 J)",
        "co2": "kg CO2",
        "robots": "-",
        "cycles_per_year": "- (cycles of one robot per year)",
        "grid_intensity": "kg CO2/kWh",
    }
