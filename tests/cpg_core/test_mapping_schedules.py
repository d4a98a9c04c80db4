"""Mapping schedules over frequency (and amplitude): interpolation, validation, continuity in the controller."""
import math
import textwrap

import numpy as np
import pytest

from cpg_core import CpgConfigError, LocomotionController, load_mapping, load_robot_profile
from cpg_core.mapping import Schedule

PROFILE = load_robot_profile("aibo_ers7")

# Small swings (so a plain gait stays well under the servo speed) but gait overrides and schedules that move the
# centres by 10-20 deg: a switch or a slew that jumped instead of blending would exceed the servo speed at once.
SCHEDULED = """
    name: scheduled
    description: test fixture with per-gait overrides and schedules
    frequency_hz: 2.0
    joints:
      j1: {centre_deg: -10.0, gain_deg: {frequency_hz: [1.5, 2.5], values: [4.0, 6.0]}, lead_cycles: 0.0, polarity: 1}
      j2: {centre_deg: 12.0, gain_deg: 4.0, lead_cycles: 0.25, polarity: 1}
      j3: {centre_deg: {frequency_hz: [1.5, 2.0, 2.5], values: [50.0, 55.0, 60.0]}, gain_deg: 5.0,
           lead_cycles: {frequency_hz: [1.5, 2.5], values: [0.2, 0.3]}, polarity: 1}
    legs:
      RH: {j1: {polarity: -1}}
      LH: {j1: {polarity: -1}}
    gaits:
      trot:
        legs:
          RH: {j3: {centre_deg: {frequency_hz: [1.5, 2.5], amplitude: [0.8, 1.2], values: [[65, 70], [68, 75]]},
                    gain_deg: 6.0}}
          LH: {j3: {centre_deg: {frequency_hz: [1.5, 2.5], values: [65.0, 70.0]}, lead_cycles: 0.1}}
      pace:
        frequency_hz: 2.2
        joints: {j2: {centre_deg: {frequency_hz: [2.0], values: [24.0]}}}
"""


def _write(tmp_path, text, name="mapping_scheduled.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def test_schedule_interpolates_linearly_and_clamps_at_the_end_knots():
    s = Schedule((1.5, 2.0, 2.5), None, (50.0, 55.0, 65.0))
    assert s.evaluate(1.75, 1.0) == pytest.approx((52.5, 10.0, 0.0))
    assert s.evaluate(2.25, 1.0) == pytest.approx((60.0, 20.0, 0.0))
    assert s.evaluate(1.0, 1.0) == pytest.approx((50.0, 0.0, 0.0))     # clamped below
    assert s.evaluate(3.0, 1.0) == pytest.approx((65.0, 0.0, 0.0))     # clamped above
    assert s.evaluate(2.0, 0.3)[0] == pytest.approx(55.0)               # no amplitude knots: amplitude ignored
    grid = Schedule((1.5, 2.5), (0.8, 1.2), ((65.0, 70.0), (68.0, 75.0)))
    assert grid.evaluate(1.5, 0.8)[0] == pytest.approx(65.0)
    assert grid.evaluate(2.5, 1.2)[0] == pytest.approx(75.0)
    v, dv_df, dv_da = grid.evaluate(2.0, 1.0)                          # the middle of the cell: bilinear
    assert v == pytest.approx((65 + 70 + 68 + 75) / 4)
    assert dv_df == pytest.approx(((70 - 65) + (75 - 68)) / 2 / 1.0)
    assert dv_da == pytest.approx(((68 - 65) + (75 - 70)) / 2 / 0.4)
    assert Schedule((2.0,), None, (7.0,)).evaluate(9.0, 1.0) == pytest.approx((7.0, 0.0, 0.0))
    many = Schedule((1.0, 1.5, 2.0, 2.5, 3.0), None, (10.0, 20.0, 40.0, 80.0, 160.0))   # the segment of each x
    assert [many.evaluate(f, 1.0)[0] for f in (1.25, 1.75, 2.25, 2.75)] == pytest.approx([15.0, 30.0, 60.0, 120.0])
    uneven = Schedule((0.5, 2.0), None, (0.0, 3.0))                                # knots not evenly spaced
    assert uneven.evaluate(1.25, 1.0) == pytest.approx((1.5, 2.0, 0.0))
    rows = Schedule((1.5, 2.5), (0.8, 1.0, 1.2), ((0.0, 0.0), (10.0, 10.0), (20.0, 40.0)))   # three amplitude rows
    assert rows.evaluate(2.5, 1.1) == pytest.approx((25.0, 0.0, 150.0))
    one_amplitude = Schedule((1.5, 2.5), (1.0,), ((4.0, 6.0),))                      # one amplitude knot: a row
    assert one_amplitude.evaluate(2.0, 0.5) == pytest.approx((5.0, 2.0, 0.0))


def test_scheduled_mapping_resolves_per_gait_and_evaluates_at_a_command(tmp_path):
    m = load_mapping(_write(tmp_path, SCHEDULED), PROFILE)
    walk, trot = m.for_gait("walk"), m.for_gait("trot")
    k_lf3, k_rh3, k_lh3 = (PROFILE.index(PROFILE.joint(leg, "j3").name) for leg in ("LF", "RH", "LH"))
    # plain arrays = the schedule at the gait's frequency and amplitude 1
    assert math.degrees(walk.centre[k_lf3]) == pytest.approx(55.0)
    assert math.degrees(trot.centre[k_rh3]) == pytest.approx((65 + 70 + 68 + 75) / 4)
    assert walk.lead_cycles[k_lf3] == pytest.approx(0.25)
    p = trot.at(1.5, 0.8)
    assert math.degrees(p.centre[k_rh3]) == pytest.approx(65.0)
    assert math.degrees(p.centre[k_lh3]) == pytest.approx(65.0)
    assert p.lead_cycles[k_lh3] == pytest.approx(0.1) and p.lead_cycles[k_lf3] == pytest.approx(0.2)
    k_rh1 = PROFILE.index("rh_j1_rotator")                             # polarity applies to a scheduled gain
    assert math.degrees(p.signed_gain[k_rh1]) == pytest.approx(-4.0)
    assert math.degrees(walk.at(2.5, 1.0).dgain_df[k_rh1]) == pytest.approx(0.0)   # clamped: flat
    assert math.degrees(walk.at(2.0, 1.0).dgain_df[k_rh1]) == pytest.approx(-2.0)
    # a mapping without schedules is unchanged
    paper = load_mapping("paper", PROFILE).for_gait("walk")
    assert not paper.scheduled and np.array_equal(paper.at(1.0, 0.5).centre, paper.centre)


def _scenario(ctrl, dt, seconds=2.8):
    """Frequency slews, gait switches during a slew and during another switch, an amplitude change."""
    events = {0.2: lambda: ctrl.set_frequency(2.5), 0.3: lambda: ctrl.set_gait("trot"),
              0.45: lambda: ctrl.set_amplitude(1.2), 0.5: lambda: ctrl.set_gait("pace"),
              1.2: lambda: (ctrl.set_frequency(1.5), ctrl.set_gait("walk")), 1.6: lambda: ctrl.set_gait("trot"),
              1.65: lambda: ctrl.set_amplitude(0.8)}
    pending = sorted(events)
    pos, vel = [ctrl.targets.positions.copy()], [ctrl.targets.velocities.copy()]
    for k in range(int(round(seconds / dt))):
        while pending and k * dt >= pending[0] - 1e-9:
            events[pending.pop(0)]()
        t = ctrl.step(dt)
        pos.append(t.positions.copy())
        vel.append(t.velocities.copy())
    return np.array(pos), np.array(vel)


def test_targets_stay_within_the_servo_speed_through_slews_and_blended_switches(tmp_path):
    ctrl = LocomotionController(mapping=_write(tmp_path, SCHEDULED), gait="walk", frequency_hz=1.5)
    dt = 0.005                                                          # one 200 Hz control period
    pos, _ = _scenario(ctrl, dt)
    assert ctrl.clamp_count == 0
    jump = np.max(np.abs(np.diff(pos, axis=0)), axis=0)
    assert np.all(jump <= PROFILE.max_velocity * dt), jump / (PROFILE.max_velocity * dt)
    # the scenario really moved the mapping: the hind knee centre went from walk's to trot's schedule
    k_rh3 = PROFILE.index("rh_j3_knee")
    p = ctrl.mapping.for_gait("trot").at(ctrl.frequency_hz, ctrl.amplitude)
    assert np.ptp(pos[:, k_rh3]) > math.radians(15.0)
    last_cycle = pos[-int(round(1.0 / (1.5 * dt))) - 1:, k_rh3]       # settled: trot, 1.5 Hz, amplitude 0.8
    centre = 0.5 * (last_cycle.max() + last_cycle.min())
    assert math.degrees(p.centre[k_rh3]) == pytest.approx(65.0)
    assert centre == pytest.approx(p.centre[k_rh3], abs=math.radians(1.0))


def test_joint_target_velocity_is_the_derivative_through_slews_and_switches(tmp_path):
    ctrl = LocomotionController(mapping=_write(tmp_path, SCHEDULED), gait="walk", frequency_hz=1.5)
    dt = 0.0005
    pos, vel = _scenario(ctrl, dt)
    # integrate the reported velocity (trapezoid): it must reproduce the position change; a dropped blend,
    # slew or schedule term would leave the offset it should have carried (degrees)
    integrated = pos[0] + np.concatenate([np.zeros((1, 12)), np.cumsum(0.5 * dt * (vel[1:] + vel[:-1]), axis=0)])
    assert np.max(np.abs(integrated - pos)) < math.radians(0.1)


def test_lead_schedule_moves_the_pattern_with_the_frequency(tmp_path):
    ctrl = LocomotionController(mapping=_write(tmp_path, SCHEDULED), gait="walk", frequency_hz=1.5)
    k1, k3 = PROFILE.index("lf_j1_rotator"), PROFILE.index("lf_j3_knee")

    def lead():
        th = ctrl.state().phases
        return (th[k3] - th[k1]) % (2 * math.pi) / (2 * math.pi)

    for _ in range(200):
        ctrl.step(0.005)
    assert lead() == pytest.approx(0.2, abs=0.01)
    ctrl.set_frequency(2.5)
    for _ in range(400):
        ctrl.step(0.005)
    assert lead() == pytest.approx(0.3, abs=0.01)


@pytest.mark.parametrize("patch,parameter,allowed", [
    (("values: [4.0, 6.0]", "values: [4.0, -6.0]"), "joints.j1.gain_deg.values", "gain >= 0"),
    (("values: [4.0, 6.0]", "values: [4.0]"), "joints.j1.gain_deg.values", "2 values"),
    (("gain_deg: {frequency_hz: [1.5, 2.5]", "gain_deg: {frequency_hz: [2.5, 1.5]"), "joints.j1.gain_deg.frequency_hz",
     "strictly increasing"),
    (("gain_deg: {frequency_hz: [1.5, 2.5], values", "gain_deg: {frequency: [1.5, 2.5], values"), "joints.j1.gain_deg",
     "schedule"),
    (("polarity: -1}}\n      LH", "polarity: {frequency_hz: [2.0], values: [-1]}}}\n      LH"), "legs.RH.j1.polarity",
     "cannot be scheduled"),
    (("values: [[65, 70], [68, 75]]", "values: [[65, 70]]"), "gaits.trot.legs.RH.j3.centre_deg.values",
     "2 rows"),
    (("values: [0.2, 0.3]", "values: [0.2, 1.3]"), "joints.j3.lead_cycles.values", "[-1, 1]"),
])
def test_bad_schedules_are_rejected_naming_the_key_path(tmp_path, patch, parameter, allowed):
    text = SCHEDULED.replace(*patch)
    assert text != SCHEDULED
    with pytest.raises(CpgConfigError) as exc:
        load_mapping(_write(tmp_path, text), PROFILE)
    assert parameter in exc.value.parameter and allowed in exc.value.allowed, str(exc.value)
