"""cpg_node as users run it: one real process, commanded and observed over real DDS from this test process.

Every claim is proved from what a subscriber receives: the joint targets' rate, names and units, the paper's
eq. (4) ranges, each gait's footfall order and lags, commands, stop/start, parameters via the real parameter
services, bad input, a command flood. Tests share one node (module fixture) and reset it via commands.
"""
from __future__ import annotations

import math
import time

import numpy as np
import pytest

from support.cpg_streams import cyclic_error, footfall_order

RATE_HZ = 200.0
# Paper eq. (4): the LF joint ranges (degrees) at the nominal amplitude.
EQ4_RANGES_DEG = {"j1": (-40.3987, 16.1272), "j2": (-1.8532, 26.0041), "j3": (23.9449, 90.9948)}


@pytest.fixture(autouse=True)
def nominal(rig):
    rig.reset()
    yield


def test_publish_rate_joint_names_and_units(rig):
    s = rig.window(2.0)
    assert s.names == rig.profile.joint_names
    # The configured rate took effect: consecutive ticks are one period apart on average. A busy CI skips ticks
    # (gaps of whole periods, left out here) and publishes some late, which shortens the next gap as much as it
    # lengthened this one, so the mean of the one-period gaps is the period (the 25th percentile was not: with a
    # quarter of the ticks 1 ms late it read 4 ms). How punctual the loop is, is bench_ros's job.
    gaps = np.diff(s.stamp)
    one_period = gaps[(gaps > 0.5 / RATE_HZ) & (gaps < 1.5 / RATE_HZ)]
    assert len(one_period) > 0.5 * len(gaps), np.percentile(gaps, [10, 50, 90])
    assert np.mean(one_period) == pytest.approx(1.0 / RATE_HZ, rel=0.15)
    assert len(s) > 0.2 * RATE_HZ * (s.stamp[-1] - s.stamp[0])
    # Radians within the joint limits (a degree value would be far outside them).
    assert np.all(s.position >= rig.profile.lower - 1e-9) and np.all(s.position <= rig.profile.upper + 1e-9)
    assert np.max(np.abs(s.position)) < math.radians(100)
    # Velocity in rad/s: matches the central difference of the positions over the stamps.
    # (Only where both neighbouring ticks came on time: a tick skipped by a busy CPU widens the difference.)
    dt = np.diff(s.stamp)
    on_time = (dt[:-1] < 1.5 / RATE_HZ) & (dt[1:] < 1.5 / RATE_HZ)
    assert on_time.sum() > 100
    dp = ((s.position[2:] - s.position[:-2]) / (s.stamp[2:] - s.stamp[:-2])[:, None])[on_time]
    v = s.velocity[1:-1][on_time]
    assert np.sqrt(np.mean((v - dp) ** 2)) < 0.03 * np.sqrt(np.mean(v ** 2))


def test_lf_joint_ranges_match_paper_eq4(rig):
    def within(samples) -> bool:
        return all(abs(math.degrees(samples.column(rig.profile.joint("LF", r).name).min()) - lo) < 0.15 and
                   abs(math.degrees(samples.column(rig.profile.joint("LF", r).name).max()) - hi) < 0.15
                   for r, (lo, hi) in EQ4_RANGES_DEG.items())
    s = rig.wait_until_window(within, 1.5 / 2.0, timeout=8, what="LF ranges of eq. (4)")
    for role, (lo, hi) in EQ4_RANGES_DEG.items():
        x = np.degrees(s.column(rig.profile.joint("LF", role).name))
        assert x.min() == pytest.approx(lo, abs=0.15) and x.max() == pytest.approx(hi, abs=0.15), role


def test_walk_footfall_order_and_lags(rig):
    s = rig.wait_gait("walk")
    lags = rig.lags(s, "walk", 2.0)
    assert footfall_order(lags) == ["LF", "RH", "RF", "LH"]   # the paper's 1-3-2-4
    for leg, lag in rig.gaits["walk"]["lags"].items():
        assert cyclic_error(lags[leg], lag) < 0.03, (leg, lags)


def test_transition_to_each_gait_after_a_string_command(rig):
    # walk -> trot -> pace (the symmetric switch that stalls without a deliberate symmetry break) -> bound
    # -> walk, each commanded with one String message, as `ros2 topic pub --once /cpg/gait ...` does.
    for gait in ("trot", "pace", "bound", "walk"):
        t0 = time.monotonic()
        rig.send_gait(gait)
        s = rig.wait_gait(gait, timeout=8.0)
        took = time.monotonic() - t0
        lags = rig.lags(s, gait, 2.0)
        pairs = {"trot": [("LF", "RH"), ("RF", "LH")], "pace": [("LF", "LH"), ("RF", "RH")],
                 "bound": [("LF", "RF"), ("RH", "LH")], "walk": []}[gait]
        for a, b in pairs:
            assert abs(((lags[a] - lags[b] + 0.5) % 1.0) - 0.5) < 0.03, (gait, a, b, lags)
        assert rig.params.get("gait") == gait
        assert took < 8.0


def test_frequency_command_takes_effect_and_updates_the_parameter(rig):
    rig.send_frequency(3.0)
    rig.wait_param("frequency_hz", 3.0)

    def at_3hz(s) -> bool:
        _, amp, resid = rig.lf_fit_deg(s, "j1", 3.0)
        # (resid: at 3 Hz the joint moves 0.5 deg per ms, so a few ms of scheduling jitter in the stamps is
        # degrees of residual; the 2 Hz check below is what tells the frequencies apart.)
        return amp == pytest.approx(28.2629, rel=0.03) and resid < 2.0
    s = rig.wait_until_window(at_3hz, 1.0, timeout=10, what="LF J1 oscillating at 3 Hz")
    _, _, resid_at_2 = rig.lf_fit_deg(s, "j1", 2.0)
    assert resid_at_2 > 5.0          # it is really no longer the 2 Hz motion
    assert rig.lag_error(s, "walk", 3.0) < 0.05   # the gait survives the frequency change


def test_amplitude_command_scales_the_swing_around_fixed_centres(rig):
    rig.send_amplitude(0.5)
    rig.wait_param("amplitude", 0.5)
    gains = {r: rig.mapping["joints"][r]["gain_deg"] for r in ("j1", "j2", "j3")}
    centres = {r: rig.mapping["joints"][r]["centre_deg"] for r in ("j1", "j2", "j3")}

    def half_swing_about_the_centres(s) -> bool:
        fits = {r: rig.lf_fit_deg(s, r, 2.0) for r in gains}
        return all(abs(fits[r][1] - 0.5 * gains[r]) < 0.03 * gains[r] and abs(fits[r][0] - centres[r]) < 0.3
                   for r in gains)
    rig.wait_until_window(half_swing_about_the_centres, 1.0, timeout=6, what="half swing about the centres")


def test_stop_ramps_smoothly_to_the_stance_pose_and_start_ramps_back(rig):
    rig.targets.clear()
    assert rig.trigger("stop").success
    centres = np.radians([rig.mapping["joints"][j.role]["centre_deg"] for j in rig.profile.joints])

    def standing(s) -> bool:
        return bool(np.all(np.ptp(s.position, axis=0) < math.radians(0.2)) and
                    np.all(np.abs(s.position.mean(axis=0) - centres) < math.radians(0.5)))
    rig.wait_until_window(standing, 0.25, timeout=6, what="stance pose held")
    assert rig.trigger("start").success
    rig.wait_until_window(lambda s: abs(rig.lf_fit_deg(s, "j1", 2.0)[1] - 28.2629) < 0.85, 1.0,
                          timeout=8, what="full swing back")


def test_stop_and_start_are_continuous(rig):
    rig.targets.clear()
    rig.trigger("stop")
    s = rig.targets.wait_for(int(1.5 * RATE_HZ), timeout=10)
    rig.trigger("start")
    s2 = rig.targets.wait_for(len(s) + int(1.5 * RATE_HZ), timeout=10)
    steps = np.abs(np.diff(s2.position, axis=0)) / np.diff(s2.stamp)[:, None]
    # Never faster than the fastest nominal swing (2 pi f * gain, knee: ~7.4 rad/s at 2 Hz), with margin.
    assert np.max(steps) < 2 * math.pi * 2.0 * math.radians(33.5249) * 1.3


def test_parameters_via_real_parameter_services(rig):
    res = rig.params.set("frequency_hz", 2)             # an integer, as `ros2 param set ... frequency_hz 2`
    assert res.successful, res.reason
    value = rig.params.get("frequency_hz")
    assert isinstance(value, float) and value == 2.0
    res = rig.params.set("frequency_hz", 2.5)
    assert res.successful
    rig.wait_until_window(lambda s: rig.lf_fit_deg(s, "j1", 2.5)[2] < 0.5, 1.0, timeout=6,
                          what="2.5 Hz after the parameter set")
    res = rig.params.set("gait", "trot")
    assert res.successful
    rig.wait_gait("trot", frequency_hz=2.5)
    # Rejected: the reason names the value and the range; the value in force stays.
    res = rig.params.set("frequency_hz", 50.0)
    assert not res.successful
    assert "50.0" in res.reason and "[0.1, 5]" in res.reason, res.reason
    assert rig.params.get("frequency_hz") == 2.5
    # `ros2 param describe` tells the allowed values; the configuration is read-only.
    assert rig.params.describe("frequency_hz").additional_constraints == "a finite number in [0.1, 5]"
    assert "trot" in rig.params.describe("gait").additional_constraints
    assert rig.params.describe("profile").read_only
    # The command ranges are read-only parameters whose default is the network file's `commands:` section.
    from cpg_core import load_network_config
    assert rig.params.get("amplitude_range") == list(load_network_config().amplitude_range) == [0.1, 1.5]
    assert rig.params.get("frequency_range_hz") == [0.1, 5.0]
    assert rig.params.describe("amplitude_range").read_only
    res = rig.params.set("profile", "other_robot")
    assert not res.successful and "read-only" in res.reason.lower()
    # The publish rate is a parameter too.
    assert rig.params.set("rate_hz", 100).successful
    rig.targets.collect(5, timeout=5)      # messages already in flight at 200 Hz
    s = rig.targets.collect(100, timeout=10)
    assert (len(s) - 1) / (s.stamp[-1] - s.stamp[0]) == pytest.approx(100.0, rel=0.3)
    assert rig.params.set("rate_hz", 10).successful            # the low end of the allowed range
    rig.targets.collect(2, timeout=5)
    s = rig.targets.collect(8, timeout=10)
    assert (len(s) - 1) / (s.stamp[-1] - s.stamp[0]) == pytest.approx(10.0, rel=0.1)
    assert rig.params.set("rate_hz", 200.0).successful
    assert rig.params.get("rate_hz") == 200.0


BAD_TOPIC_COMMANDS = [
    ("gait", "gallop", "one of ['walk', 'trot', 'pace', 'bound']"),
    ("gait", "", "one of ['walk', 'trot', 'pace', 'bound']"),
    ("gait", "Trot", "one of"),
    ("frequency", float("nan"), "[0.1, 5] Hz"),
    ("frequency", float("inf"), "[0.1, 5] Hz"),
    ("frequency", -2.0, "[0.1, 5] Hz"),
    ("frequency", 0.0, "[0.1, 5] Hz"),
    ("frequency", 1e6, "[0.1, 5] Hz"),
    ("amplitude", float("nan"), "[0.1, 1.5]"),
    ("amplitude", float("-inf"), "[0.1, 1.5]"),
    ("amplitude", -0.5, "[0.1, 1.5]"),
    ("amplitude", 0.0, "[0.1, 1.5]"),
    ("amplitude", 100.0, "[0.1, 1.5]"),
]


def test_bad_topic_commands_are_rejected_with_the_reason_and_motion_unchanged(rig):
    rig.wait_steady()
    for kind, value, allowed in BAD_TOPIC_COMMANDS:
        {"gait": rig.send_gait, "frequency": rig.send_frequency, "amplitude": rig.send_amplitude}[kind](value)
        line = rig.proc.wait_for_line(lambda l: "rejected" in l and f"cpg/{kind}" in l and repr(value) in l,
                                      timeout=5)
        assert allowed in line and "ERROR" in line, line
    # The reason reaches /diagnostics.
    rig.probe.spin_until(lambda: (d := rig.latest_diagnostic()) is not None and
                         "100.0" in d["last_rejection_reason"], timeout=4, what="rejection in /diagnostics")
    assert rig.params.get("gait") == "walk" and rig.params.get("frequency_hz") == 2.0
    assert rig.params.get("amplitude") == 1.0
    # Still the same steady walk (a window, not a single sample: a scheduling stall must not count as a change).
    rig.wait_steady(timeout=4)


@pytest.mark.parametrize("name,value", [
    ("gait", "gallop"), ("gait", ""), ("frequency_hz", float("nan")), ("frequency_hz", float("inf")),
    ("frequency_hz", -1.0), ("frequency_hz", 0), ("frequency_hz", 1e9), ("frequency_hz", "fast"),
    ("amplitude", float("nan")), ("amplitude", -1.0), ("amplitude", 0.0), ("amplitude", 7.0),
    ("rate_hz", 5000.0), ("rate_hz", 0),
])
def test_bad_parameter_values_are_rejected_with_the_reason(rig, name, value):
    before = rig.params.get(name)
    res = rig.params.set(name, value)
    assert not res.successful
    assert repr(value) in res.reason or repr(float(value)) in res.reason, res.reason
    assert "expected" in res.reason
    assert rig.params.get(name) == before


def test_command_flood_never_stalls_the_publish_loop(rig):
    rig.targets.clear()
    values = (1.8, 2.2)
    gaits = ("walk", "trot")
    t0 = time.monotonic()
    for sent in range(900):                   # as fast as this process can: valid and invalid commands mixed
        k = sent % 4
        if k == 0:
            rig.send_frequency(values[(sent // 4) % 2])
        elif k == 1:
            rig.send_gait(gaits[(sent // 4) % 2])
        elif k == 2:
            rig.send_amplitude(float("nan"))
        else:
            rig.send_amplitude(1.0)
        rig.probe.executor.spin_once(timeout_sec=0.0)
    rig.probe.spin_for(0.3)
    elapsed = time.monotonic() - t0
    s = rig.targets.samples()
    gaps = np.diff(s.stamp)
    assert gaps.max() < 0.25, f"publish loop stalled for {gaps.max() * 1e3:.1f} ms"
    assert len(s) >= 0.5 * RATE_HZ * elapsed   # the loop kept publishing (how punctually: bench_ros)
    # The node is still responsive and ends in the last commanded state.
    rig.send_frequency(2.0)
    rig.send_gait("walk")
    rig.wait_param("frequency_hz", 2.0)
    rig.wait_param("gait", "walk")
    rig.wait_gait("walk")


def test_diagnostics_report_the_motion_and_the_loop(rig):
    rig.diagnostics.clear()
    rig.probe.spin_until(lambda: len(rig.diagnostics) >= 2, timeout=5, what="two /diagnostics reports")
    d = rig.latest_diagnostic()
    assert d is not None
    assert d["gait"] == "walk" and float(d["frequency_hz"]) == 2.0 and float(d["amplitude"]) == 1.0
    assert d["running"] == "true" and d["transition_in_progress"] in ("true", "false")
    assert float(d["rate_hz_achieved"]) == pytest.approx(RATE_HZ, rel=0.3)
    for key in ("jitter_p50_ms", "jitter_p99_ms", "jitter_max_ms", "last_rejected",
                "last_rejection_reason", "steps_clamped_total"):
        assert key in d


def test_state_topic_carries_phases_rates_and_amplitudes(rig):
    s = rig.state.collect(20, timeout=5)
    assert len(s.names) == 12
    assert np.all((s.position >= 0) & (s.position < 2 * math.pi))
    # Phase rate = 2 pi f at lock; amplitude (effort) = the nominal radius, the same for every oscillator.
    assert np.median(s.velocity[1:]) == pytest.approx(2 * math.pi * 2.0, rel=0.05)
    assert np.ptp(s.effort[-1]) < 1e-6 and s.effort[-1][0] > 0
    # cpg/outputs: the normalised outputs s_i = r_i sin(theta_i) / R_ref, +-1 at the nominal amplitude.
    out = rig.outputs.collect(30, timeout=5)
    assert out.names == s.names
    assert 0.9 < np.max(np.abs(out.position)) <= 1.05


def test_the_documented_command_lines_work_verbatim(rig):
    """The brief's/README's `ros2` lines, carried out as the CLI would (scripts/ros2_commands.py)."""
    from ros2_commands import Ros2Cli
    cli = Ros2Cli(rig.probe.node, rig.probe.executor)
    try:
        assert cli.run('ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: trot}"').ok
        rig.wait_param("gait", "trot")
        assert cli.run('ros2 topic pub --once /cpg/frequency std_msgs/msg/Float64 "{data: 2.5}"').ok
        rig.wait_param("frequency_hz", 2.5)
        rig.wait_gait("trot", frequency_hz=2.5)
        assert cli.run("ros2 param set /cpg_node frequency_hz 2").ok          # an integer for a double
        got = cli.run("ros2 param get /cpg_node frequency_hz").value
        assert got == 2.0 and isinstance(got, float)
        bad = cli.run("ros2 param set /cpg_node frequency_hz 9")
        assert not bad.ok and "frequency_hz = 9.0 is not allowed" in bad.text
        assert cli.run("ros2 service call /cpg/stop std_srvs/srv/Trigger").ok
        assert cli.run("ros2 service call /cpg/start std_srvs/srv/Trigger").ok
    finally:
        cli.close()
