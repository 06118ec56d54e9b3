"""The drives study: TS vs EB in joules, the assumptions table figure."""

from rr4rr_pin import Robot
from rr4rr_pin.paper.drive_plots import assumptions_table
from rr4rr_pin.paper.drives_study import _advantage
from rr4rr_pin.scara.compare import assumptions


def test_ts_advantage_grows_from_ice_to_joules(tmp_path):
    figures: dict = {}
    e = {x.id.rsplit(".", 1)[1]: x.computed for x in _advantage(Robot(), figures)}
    fig = figures["drives_j3_operating_points"]
    assert len(fig.axes[0].lines) == 3 + 2  # WB, EB, TS, the envelope, the continuous torque
    fig.savefig(tmp_path / "points.png")
    # S with stops at T_vert = T_n = 0.4 s: TS beats EB on every measure, ICE the least (it ignores braking)
    assert all(v < 0 for v in e.values())
    assert e["ice"] > e["tau_squared"] and e["ice"] > e["positive_work"] and e["ice"] > e["copper"]


def test_assumptions_table(tmp_path):
    rows = assumptions()
    fig = assumptions_table(rows)
    assert len(fig.axes[0].tables[0].get_celld()) == 3 * (len(rows) + 1)
    fig.savefig(tmp_path / "a.png")
