"""experiments/robustness_sensing.py without running a shift: the threshold of each imperfection, the robustness
table and the figure from given rows, and two halves of a run joined by --from-json."""

from __future__ import annotations

import json

import pytest
from helpers import load_experiment


@pytest.fixture(scope="module")
def rs():
    return load_experiment("robustness_sensing")


def _row(sweep: str, level: str, strategy: str, clashes: int, failed: int = 0) -> dict:
    return {"sweep": sweep, "level": level, "strategy": strategy, "speeds": "all", "n": 24, "clashes": clashes,
            "failed": failed, "peak_axial_force_median_n": 100.0 * clashes, "peak_axial_force_max_n": 300.0 * clashes,
            "takeup_torque_max_n_m": 90.0, "shift_time_median_ms": 320.0, "shift_time_max_ms": 340.0,
            "failures": []}


SKEW = "output/motor sample skew [ms]"
LAG = "drive-motor torque lag [× nominal]"


def _rows() -> list[dict]:
    return [_row(SKEW, "2", "active", 0), _row(SKEW, "4", "active", 0), _row(SKEW, "8", "active", 3),
            _row(LAG, "3", "active", 0), _row(LAG, "4", "active", 0, failed=1), _row(LAG, "6", "active", 0),
            *(_row(s, lv, "conventional", 12) for s, lv in ((SKEW, "2"), (SKEW, "4"), (SKEW, "8"), (LAG, "3"),
                                                            (LAG, "4"), (LAG, "6")))]


def test_the_threshold_is_the_last_level_before_the_first_clash_or_failure(rs):
    thresholds = rs._thresholds(_rows())
    assert thresholds == {SKEW: "4", LAG: "3"}  # a failure ends the clean run as a clash does
    assert rs._thresholds([_row(SKEW, "2", "active", 1)]) == {SKEW: None}


def test_the_table_has_the_level_before_and_both_strategies_per_level(rs):
    lines = rs._summary(_rows(), rs._thresholds(_rows()))
    skew = next(line for line in lines if line.startswith(f"| {SKEW}"))
    assert rs.BEFORE[SKEW] in skew
    assert "| 4 |" in skew and "8: 3/24" in skew and "2: 12/24" in skew
    lag = next(line for line in lines if line.startswith(f"| {LAG}"))
    assert "4: 0/24 (1 failed)" in lag


def test_halves_joined_from_json_give_the_table_and_the_figure(rs, tmp_path):
    rows = _rows()
    for name, strategy in (("a", "active"), ("b", "conventional")):
        rs._write([r for r in rows if r["strategy"] == strategy], {"angles": 8}, tmp_path / name, must_show=False)
    rs.main(["--from-json", str(tmp_path / "a" / "robustness_sensing.json"),
             str(tmp_path / "b" / "robustness_sensing.json"), "--out", str(tmp_path / "j")])
    joined = json.loads((tmp_path / "j" / "robustness_sensing.json").read_text())
    assert len(joined["rows"]) == len(rows)
    assert joined["largest_level_without_active_clash"] == {SKEW: "4", LAG: "3"}
    assert (tmp_path / "j" / "robustness_sensing.png").stat().st_size > 0
    assert "| level before |" in (tmp_path / "j" / "robustness_sensing.md").read_text()


def test_one_strategy_at_one_level_draws_its_bars(rs, tmp_path):
    """A half of the combination run (--strategies active): one level, one strategy, still a table and a figure."""
    rs._write([_row("realistic combination", "default sensors", "active", 0)], {"angles": 200}, tmp_path,
              must_show=False)
    assert (tmp_path / "robustness_sensing.png").stat().st_size > 0
