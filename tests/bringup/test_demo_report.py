"""The demo report measures a segment at the frequency the CPG ran at (cpg/state), not at the frequency_hz
parameter: cmd_vel drives the oscillators' frequency without touching the parameter (scripts/demo_report.py)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from demo_plan import Step
from demo_recorder import Recording
from demo_report import segments, sim_metrics

WALK_LAGS = {"LF": 0.0, "RF": 0.5, "RH": 0.25, "LH": 0.75}   # config/gaits.yaml
CPG_HZ, PARAMETER_HZ = 1.8, 1.5


def _walking_recording() -> Recording:
    """12 s of a perfect walk at 1.8 Hz while the frequency_hz parameter still says 1.5 (a cmd_vel drive)."""
    t = np.arange(0.0, 12.0, 0.005)
    cycles = CPG_HZ * t
    contacts = [[bool(((c - WALK_LAGS[leg]) % 1.0) < 0.75) for leg in WALK_LAGS] for c in cycles]
    state_t = np.arange(0.0, 12.0, 0.02)
    rec = Recording(odom_t=t.tolist(), odom_xyz=[[0.1 * s, 0.0, 0.14] for s in t],
                    odom_quat=[[0.0, 0.0, 0.0, 1.0]] * t.size, contact_t=t.tolist(), contacts=contacts,
                    cpg_t=state_t.tolist(),
                    cpg_phase=((2.0 * math.pi * CPG_HZ * state_t) % (2.0 * math.pi)).tolist())
    drive = Step(0.0, 'ros2 topic pub -r 10 -t 120 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}}"',
                 gait="walk")
    rec.marks = [(0.0, drive, PARAMETER_HZ)]
    return rec


def test_segment_frequency_is_the_cpg_s_not_the_parameter_s():
    rec = _walking_recording()
    (seg,) = segments(rec, end_t=12.0, settle_s=3.0)
    assert seg.frequency_hz == pytest.approx(CPG_HZ, abs=1e-3)


def test_footfall_lags_of_a_cmd_vel_segment_match_the_table():
    (row,) = sim_metrics(_walking_recording(), segments(_walking_recording(), end_t=12.0, settle_s=3.0), 3.0)
    for leg in ("RF", "RH", "LH"):
        assert row["footfall_lag"][leg] == pytest.approx(WALK_LAGS[leg], abs=0.01), (leg, row["footfall_lag"])


def test_a_recording_without_cpg_state_keeps_the_parameter_frequency():
    rec = _walking_recording()
    rec.cpg_t, rec.cpg_phase = [], []
    (seg,) = segments(rec, end_t=12.0, settle_s=3.0)
    assert seg.frequency_hz == PARAMETER_HZ



def test_a_segment_shorter_than_a_cycle_after_settling_gets_no_row():
    rec = _walking_recording()
    stop = Step(8.8, "ros2 service call /cpg/stop std_srvs/srv/Trigger")
    rec.marks.append((8.8, stop, PARAMETER_HZ))
    segs = segments(rec, end_t=12.0, settle_s=3.0)        # the stop: 3.2 s, 0.2 s after settling (a cycle 0.56 s)
    rows = sim_metrics(rec, segs, 3.0)
    assert [r["command"] for r in rows] == [segs[0].command] and segs[1].command == stop.label


def test_after_gait_auto_a_cmd_vel_segment_runs_the_gait_auto_picks_for_its_speed():
    from demo_report import auto_gait
    rec = _walking_recording()
    gait_pub = 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: %s}"'
    twist_pub = 'ros2 topic pub -r 10 -t 30 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: %g}}"'
    rec.marks = [(0.0, Step(0.0, gait_pub % "walk", gait="walk"), 2.0),
                 (2.0, Step(2.0, gait_pub % "auto", gait="auto"), 2.0),
                 (3.0, Step(3.0, twist_pub % 0.35), 2.0),
                 (6.0, Step(6.0, twist_pub % 0.10), 2.0)]
    segs = segments(rec, end_t=9.0, auto=auto_gait())   # sim_feet: walk up to 0.28 m/s, trot to 0.40
    assert [s.gait for s in segs] == ["walk", "walk", "trot", "walk"]
    assert segs[1].command == "gait: auto" and segs[2].command.endswith(", gait auto")
    assert [s.gait for s in segments(rec, end_t=9.0)] == ["walk"] * 4   # no AutoGait: the gait in force stays
