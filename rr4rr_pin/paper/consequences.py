"""What a reading of Section 9 changes elsewhere in the paper: Sections 5.3 and 10, Figs. 18 and 20.

A reading of Fig. 19 (:mod:`rr4rr_pin.paper.readings`) that changes the tuning, the task, the model
or the index changes other printed numbers too. :func:`consequences` computes them under a
setting: the Section 5.3 spring (``l_und / l_o = 0.6``), the Section 10 stiffnesses, the four Fig. 20
percentages (:func:`~rr4rr_pin.paper.section10.fig20`) and the Fig. 18 thresholds at
``T_vert = 1 s`` with Section 9's statements on them.
"""

from __future__ import annotations

import math
from dataclasses import replace
from functools import lru_cache, partial
from typing import Any

import numpy as np

from ..balancing.linear import LinearSpring
from ..balancing.torsional import TorsionalSpring
from .alternatives import eq48, of_wb
from .readings import Setting, period_of, scenario, tuning_params
from .roots import first_root
from .section10 import fig20, section10_springs

#: Fig. 18: the thresholds are taken at this T_vert [s], on S, bracketed on this T_n grid [s].
FIG18_T_VERT = 1.0
FIG18_GRID = (0.4, 2.2, 0.1)
FIG18_XTOL = 5e-4
#: The printed values elsewhere that a reading may move (Sections 5.3, 10 and Fig. 20).
ELSEWHERE = (
    "sec5.k_ls",
    "sec5.theta3n_deg",
    "sec10.k_ts",
    "sec10.k_ls",
    "fig20a.ts_vs_eb_pct",
    "fig20a.ls_vs_eb_pct",
    "fig20b.ts_vs_eb_pct",
    "fig20b.ls_vs_eb_pct",
)


def tunings(setting: Setting) -> dict[str, float]:
    """Sections 5.3 and 10 under the setting: the LS of l_und / l_o = 0.6 and its TS; T_n = 1 s at 1 kg.

    Section 5.3 tunes on the robot of Sections 6-9 (the setting's tuning payload); Section 10 states
    its payload (1 kg), so only the setting's period rule applies there.
    """
    base = tuning_params(setting)
    ls = LinearSpring.from_length_ratio(base, 0.6)
    ts = TorsionalSpring.balanced(base, ls.equivalent_stiffness())
    sec10 = section10_springs(setting)
    return {
        "sec5.k_ls": ls.k_ls,
        "sec5.theta3n_deg": math.degrees(ts.theta3n),
        "sec10.k_ts": sec10["TS"].k_ts,  # type: ignore[attr-defined]
        "sec10.k_ls": sec10["LS"].k_ls,  # type: ignore[attr-defined]
    }


def fig18(setting: Setting) -> dict[str, float]:
    """The thresholds T_n [s] of Fig. 18 at T_vert = 1 s on S: ``"{spring}.{index}.{stops}"``.

    The threshold is the first T_n above 0.4 s where the spring and EB are equal (EB wins the
    stiffer springs, Section 9), bracketed on :data:`FIG18_GRID`. It is found in the linearized
    period of the tuning (cheap) and converted to the setting's period rule after (one free
    vibration for a nonlinear one).
    """
    return thresholds(setting, "ICE") | thresholds(replace(setting, ice=eq48), "tau3_max")


@lru_cache(maxsize=64)
def thresholds(setting: Setting, index: str) -> dict[str, float]:
    """:func:`fig18` for one index, memoized (tau3,max does not read the setting's ICE)."""
    lo, hi, step = FIG18_GRID
    grid = np.arange(lo, hi + 1e-12, step)
    out = {}
    for stops, ratio in (("nostop", 0.0), ("stop", 0.2)):
        run = scenario(setting, "S", ratio, FIG18_T_VERT)
        for label in ("TS", "LS"):
            root = first_root(partial(run.gap, label, index), grid, FIG18_XTOL)
            period = root if math.isnan(root) else period_of(setting, label, root, run.amplitude)
            out[f"{label}.{index}.{stops}"] = period
    return out


@lru_cache(maxsize=32)
def printed_elsewhere(setting: Setting) -> dict[str, float]:
    """The tunings and Fig. 20 under ``setting`` (neither reads the ICE: memoized without it)."""
    return tunings(setting) | fig20(setting)


def fig18_statements(thresholds: dict[str, float]) -> dict[str, bool]:
    """Section 9 on Fig. 18, tested on the thresholds at T_vert = 1 s.

    ``stops_widen_eb``: with stops EB's region is wider (the threshold T_n higher) for both
    springs and indexes; ``ls_wider_with_stops``: with stops LS's region is wider than TS's (its
    threshold lower) for both indexes.
    """
    t = thresholds
    return {
        "stops_widen_eb": all(
            t[f"{s}.{i}.stop"] > t[f"{s}.{i}.nostop"] for s in ("TS", "LS") for i in ("ICE", "tau3_max")
        ),
        "ls_wider_with_stops": all(t[f"LS.{i}.stop"] < t[f"TS.{i}.stop"] for i in ("ICE", "tau3_max")),
    }


@lru_cache(maxsize=32)
def consequences(setting: Setting) -> dict[str, Any]:
    """Sections 5.3 and 10, Fig. 20 and Fig. 18 under ``setting``, memoized.

    Readings that differ only in what these do not read share them (:func:`what_consequences_read`).
    """
    found = fig18(setting)
    return {
        "values": printed_elsewhere(replace(setting, ice=eq48)),
        "fig18": found,
        "fig18_statements": fig18_statements(found),
    }


def what_consequences_read(setting: Setting) -> Setting:
    """``setting`` without what :func:`consequences` does not read.

    That is Fig. 19's normalization, the timing of a movement between stops (S, the only task
    they run, has one move per stop) and stops of 0.2 s (0.2 T_vert at Fig. 18's T_vert = 1 s).
    """
    stop = None if setting.stop == 0.2 * FIG18_T_VERT else setting.stop
    return replace(setting, normalization=of_wb, movement_in_one_period=False, stop=stop)
