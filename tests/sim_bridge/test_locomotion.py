"""CPG gaits on the simulated ERS-7 (real PyBullet, open loop, no ROS): the default mapping walks and trots.

The 60 s runs and the paper-mapping comparison are in `sim_gait_metrics --report` and benchmarks/bench_sim.py;
these runs are kept as short as still convincing (15 s simulated, >= 10 strides after the warm-up).
"""
import json
import subprocess
import sys

import pytest

from cpg_core.errors import CpgConfigError
from sim_bridge.metrics_table import metrics_table
from sim_bridge.runner import run_gait, runner_defaults

DURATION_S = 15.0


@pytest.fixture(scope="module")
def runs():
    mapping = runner_defaults()["mapping"]
    return {gait: run_gait(gait, DURATION_S, mapping=mapping, seed=0) for gait in ("walk", "trot")}


@pytest.mark.parametrize("gait", ["walk", "trot"])
def test_default_mapping_moves_forward_without_falling(runs, gait):
    m = runs[gait]
    assert not m.fell, m.fall_time_s
    assert m.forward_speed_mps > 0.05, m.forward_speed_mps
    assert m.duration_s == pytest.approx(DURATION_S)


@pytest.mark.parametrize("gait", ["walk", "trot"])
def test_footfall_lags_from_contacts_match_the_gait_table(runs, gait):
    m = runs[gait]
    assert m.strides >= 10
    assert m.max_lag_error <= 0.05, (m.footfall_lag, m.expected_lag)
    assert all(0.05 < d < 0.95 for d in m.duty_factor.values()), m.duty_factor  # every foot steps


def test_paper_mapping_stays_selectable_and_is_reported():
    m = run_gait("walk", 4.0, mapping="paper", warmup_s=1.0)
    assert m.mapping == "paper" and m.frequency_hz == pytest.approx(2.0)
    assert "paper" in metrics_table([m])


def test_bad_requests_are_rejected_with_the_allowed_values():
    with pytest.raises(CpgConfigError, match="gait.*gallop.*walk"):
        run_gait("gallop", 1.0)
    with pytest.raises(CpgConfigError, match="controller_rate_hz"):
        run_gait("walk", 1.0, controller_rate_hz=300.0)   # 3.33 ms is not a whole number of 1 ms steps
    with pytest.raises(CpgConfigError, match="duration_s"):
        run_gait("walk", -1.0)


def test_command_prints_json_for_a_short_run():
    out = subprocess.run([sys.executable, "-m", "sim_bridge.metrics_cli", "--gaits", "trot", "--duration", "2",
                          "--json", "-"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data[0]["gait"] == "trot" and set(data[0]["footfall_lag"]) == {"LF", "RF", "RH", "LH"}


def test_report_writes_the_table_and_a_gait_diagram_per_run(tmp_path):
    from sim_bridge.report import write_report
    rows = write_report(tmp_path, gaits=["trot"], mappings=["paper", "sim_tuned"], duration_s=2.0)
    assert [m.mapping for m in rows] == ["paper", "sim_tuned"]
    table = (tmp_path / "table.md").read_text()
    assert "| trot | paper |" in table and "| trot | sim_tuned |" in table
    for mapping in ("paper", "sim_tuned"):
        png = tmp_path / f"gait_{mapping}_trot.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert len(json.loads((tmp_path / "metrics.json").read_text())) == 2 + len(runner_defaults()["frictions"])
    assert "straightness" in (tmp_path / "straightness.md").read_text().lower()
