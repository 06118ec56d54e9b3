import numpy as np
import pytest
import xarray as xr

from rr4rr_pin import ParameterError, RobotParams
from rr4rr_pin.balancing import ExactBalancing, LinearSpring, TorsionalSpring
from rr4rr_pin.maps.cell import task_trajectory
from rr4rr_pin.maps.sweep import (
    grid_from_step,
    load,
    robot_params,
    save,
    sweep,
)
from rr4rr_pin.tasks.simulate import simulate

P = RobotParams()
SMALL = {"T_n": [0.6, 0.9, 1.2], "T_vert": [0.7, 1.0], "stop_ratios": [0.0, 0.2]}


@pytest.fixture(scope="module")
def small():
    return sweep(P, **SMALL, executor="serial", progress=False)


@pytest.fixture(scope="module")
def coarse():
    """A 13 x 13 map of every scenario (the default closed form; equal to Pinocchio by test_pinocchio_and_closed_form_maps)."""
    grid = grid_from_step(0.15)
    return sweep(P, T_n=grid, T_vert=grid, progress=False)


def test_separated_map_value_equals_the_direct_computation(robot, small):
    """A map value recomputed by full inverse dynamics with the spring as Pinocchio body forces."""
    tr = task_trajectory(P, "S", 0.2, 0.7, 1e-3)
    for label, spring in (
        ("TS", TorsionalSpring.tuned(P, 0.9)),
        ("LS", LinearSpring.tuned(P, 0.9)),
        ("EB", ExactBalancing()),
    ):
        direct = simulate(robot, tr, spring)
        cell = small["value"].sel(trajectory="S", stop_ratio=0.2, T_vert=0.7, T_n=0.9, balancing=label)
        assert float(cell.sel(index="ICE")) == pytest.approx(direct.ice, rel=1e-9)
        assert float(cell.sel(index="tau3_max")) == pytest.approx(direct.tau3_max, rel=1e-9)


def test_pinocchio_and_closed_form_maps(small):
    """The default map (the compiled closed form) against Pinocchio, the referee.

    1e-9 relative: the torques agree to ~1e-14 N m; ICE integrates their squares and the
    thresholds are Brent roots to 1e-10 s of a difference of indexes (1e-6 s bound).
    """
    assert small.attrs["method"] == "closed_form"
    pin_map = sweep(P, **SMALL, method="pinocchio", executor="serial", progress=False)
    assert pin_map.attrs["method"] == "pinocchio"
    assert np.abs(pin_map["value"] / small["value"] - 1).max() < 1e-9
    assert np.nanmax(np.abs(pin_map["threshold"] - small["threshold"])) < 1e-6


def test_wb_is_100_percent_and_eb_does_not_depend_on_tn(small):
    assert np.allclose(small["pct_of_wb"].sel(balancing="WB"), 100.0, atol=1e-12)
    eb = small["value"].sel(balancing="EB")
    assert float(np.abs(eb - eb.isel(T_n=0)).max()) == 0.0


def test_save_load_round_trip(small, tmp_path):
    path = save(small, tmp_path / "map.nc")
    back = load(path)
    xr.testing.assert_identical(back, small)
    assert robot_params(back) == P
    assert back.attrs["rr4rr_pin_version"] and back.attrs["dt"] == 1e-3


def test_process_pool_gives_the_same_data_set(small, monkeypatch):
    monkeypatch.setenv("RR4RR_WORKERS", "2")  # a pool even on a one-core machine
    pooled = sweep(P, **SMALL, executor="process", progress=False)
    xr.testing.assert_identical(pooled, small)


def test_dask_executor_gives_the_same_data_set(small):
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            distributed = sweep(P, **SMALL, executor=client.get_executor(), progress=False)
    xr.testing.assert_identical(distributed, small)


# ---- the statements of Section 9 and Fig. 19, on computed maps ----


def test_minima_near_resonance_without_stops(coarse):
    for index in ("ICE", "tau3_max"):
        for spring in ("TS", "LS"):
            pct = coarse["pct_of_wb"].sel(stop_ratio=0.0, balancing=spring, index=index)
            best = pct["T_n"].values[pct.argmin("T_n").values]
            assert np.abs(best - pct["T_vert"].values).max() <= 0.15 + 1e-9  # one grid step


def test_with_stops_the_minima_move_to_softer_springs(coarse):
    """A finding recorded in docs/errata.md: stops shift the optimum to T_n > T_vert."""
    pct = coarse["pct_of_wb"].sel(stop_ratio=0.2, balancing=["TS", "LS"])
    best = pct["T_n"].values[pct.argmin("T_n").values]
    assert np.all(best >= pct["T_vert"].values[None, None, :] - 1e-9)


def test_eb_wins_slow_motions_and_natural_balancing_fast_ones(coarse):
    pct = coarse["pct_of_wb"]
    slow = pct.sel(T_n=0.4, T_vert=2.2)
    fast = pct.sel(T_n=2.2, T_vert=0.4)
    for spring in ("TS", "LS"):
        assert bool((slow.sel(balancing="EB") < slow.sel(balancing=spring)).all())
        assert bool((fast.sel(balancing="EB") > fast.sel(balancing=spring)).all())


def test_ls_beats_ts_with_stop_phases(coarse):
    pct = coarse["pct_of_wb"].sel(stop_ratio=0.2)
    better = pct.sel(balancing="LS") < pct.sel(balancing="TS")
    assert float(better.sel(index="ICE").mean()) > 0.95  # 'almost all the plane'
    assert float(better.sel(index="tau3_max").mean()) > 0.5


def test_thresholds_and_the_effect_of_stops(coarse):
    th = coarse["threshold"]
    no_stop = th.sel(stop_ratio=0.0, index="ICE")
    spread = no_stop.max(["trajectory", "spring"]) - no_stop.min(["trajectory", "spring"])
    assert float(spread.max()) < 0.03  # nearly identical without stops
    assert float((th.sel(stop_ratio=0.2) - th.sel(stop_ratio=0.0)).min()) > 0  # stops widen the EB region
    assert float((th.sel(stop_ratio=0.2, spring="LS") - th.sel(stop_ratio=0.2, spring="TS")).max()) < 0.01


def test_resonance_ls_always_beats_eb_and_ts_can_lose_with_stops(coarse):
    res = coarse["resonance"].sel(index="tau3_max")
    assert float(res.sel(spring="LS").max()) < 0
    assert float(res.sel(spring="TS", stop_ratio=0.2).max()) > 0


def test_quoted_values_at_the_fastest_motion(coarse):
    """Section 9 quotes, as recomputed (docs/errata.md, Section 9, explains the differences)."""
    res = coarse["resonance"].sel(T_vert=0.4)
    assert float(res.sel(trajectory="R", stop_ratio=0.0, spring="TS", index="ICE")) == pytest.approx(
        -61.2, abs=0.1
    )
    assert float(res.sel(trajectory="S", stop_ratio=0.2, spring="TS", index="ICE")) == pytest.approx(
        -5.3, abs=0.1
    )
    assert float(res.sel(trajectory="S", stop_ratio=0.0, spring="LS", index="tau3_max")) == pytest.approx(
        -60.2, abs=0.1
    )
    assert float(res.sel(trajectory="R", stop_ratio=0.2, spring="TS", index="tau3_max")) == pytest.approx(
        -0.9, abs=0.1
    )


def test_bad_sweep_arguments():
    with pytest.raises(ParameterError, match="T_n must be at least two finite periods > 0 s"):
        sweep(P, T_n=[1.0], executor="serial", progress=False)
    with pytest.raises(ParameterError, match="T_vert must be increasing"):
        sweep(P, T_vert=[1.0, 0.5], executor="serial", progress=False)
    with pytest.raises(ParameterError, match=r"trajectory must be one of \['S', 'R'\], got 'X'"):
        sweep(P, trajectories=["X"], executor="serial", progress=False)


def test_thread_executor_gives_the_same_data_set(small):
    """Cells running concurrently in threads must not share Pinocchio scratch data."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = sweep(P, **SMALL, executor=pool, progress=False)
    xr.testing.assert_identical(threaded, small)


def test_an_infeasible_period_is_nan_and_the_rest_of_the_map_is_computed():
    """No LS with l_und >= 0 reaches T_n = 2.5 s: those cells are NaN with the reason; WB, EB, TS are kept."""
    ds = sweep(
        P,
        T_n=[0.4, 1.0, 2.5],
        T_vert=[0.7, 1.0],
        trajectories=["S"],
        stop_ratios=[0.0],
        method="closed_form",
        executor="serial",
        progress=False,
    )
    ls = ds["value"].sel(balancing="LS", T_n=2.5)
    assert bool(np.isnan(ls).all()) and bool(np.isfinite(ds["value"].sel(balancing="LS", T_n=1.0)).all())
    assert bool(np.isfinite(ds["value"].sel(balancing=["WB", "EB", "TS"])).all())
    assert ds["feasible"].sel(balancing="LS").values.tolist() == [True, True, False]
    assert "no linear spring" in str(ds["infeasible_reason"].sel(balancing="LS", T_n=2.5).values)
    from rr4rr_pin.maps import infeasible_summary

    (summary,) = infeasible_summary(ds)
    assert summary[:2] == ("LS", 1)


def test_unknown_executor_is_a_parameter_error():
    with pytest.raises(
        ParameterError,
        match="executor must be 'process', 'serial' or a concurrent.futures.Executor, got 'thread'",
    ):
        sweep(P, **SMALL, executor="thread", progress=False)  # type: ignore[arg-type]
