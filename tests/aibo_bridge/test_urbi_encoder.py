"""The URBI 1 encoder: frame format, clamping, sign/offset, and that no caller text ever reaches the wire."""
import math
import re

import pytest
import yaml
from hypothesis import given, settings, strategies as st

from cpg_core.config import find_config
from cpg_core.profile import load_robot_profile

from aibo_bridge.mock.session import Session
from aibo_bridge.mock.world import world_from_config
from aibo_bridge.urbi import LocalProtocolError, NumberEvent, UrbiEncoder, UrbiParser

PROFILE = load_robot_profile("aibo_ers7")
ENC = UrbiEncoder(PROFILE)
NAMES = ENC.joint_names
ASSIGN = re.compile(r"(leg(?:LF|RF|RH|LH)[123])\.val = (-?\d+\.\d{3})")
FRAME = re.compile(r"leg(LF|RF|RH|LH)[123]\.val = -?\d+\.\d{3}( & leg(LF|RF|RH|LH)[123]\.val = -?\d+\.\d{3})*;\n")


def frame_values(frame: bytes) -> dict:
    return {dev: float(v) for dev, v in ASSIGN.findall(frame.decode("ascii"))}


def test_frame_assigns_all_twelve_devices_together_in_degrees():
    frame, clamped = ENC.joint_frame({n: 0.1 for n in NAMES})
    assert FRAME.fullmatch(frame.decode("ascii"))
    assert frame.count(b"&") == 11 and frame.count(b";") == 1       # one statement, all at the same instant
    values = frame_values(frame)
    assert list(values) == [j.urbi.device for j in PROFILE.joints]
    assert all(v == pytest.approx(math.degrees(0.1), abs=5e-4) for v in values.values())
    assert b"legLF1.val = 5.730 &" in frame and clamped == 0


def test_values_are_clamped_to_the_device_range_and_counted():
    frame, clamped = ENC.joint_frame({"lf_j1_rotator": 3.0, "rf_j1_rotator": -3.0, "lf_j2_abductor": -1.0})
    v = frame_values(frame)
    assert v == {"legLF1": 134.0, "legRF1": -134.0, "legLF2": -9.0} and clamped == 3


def test_timed_frame():
    frame, _ = ENC.joint_frame({"lf_j3_knee": 0.5}, duration_ms=32)
    assert frame == b"legLF3.val = 28.648 time:32;\n"
    with pytest.raises(LocalProtocolError, match="duration_ms"):
        ENC.joint_frame({"lf_j3_knee": 0.5}, duration_ms=0)


def test_sign_and_offset_from_the_profile(tmp_path):
    data = yaml.safe_load(find_config("aibo_ers7.yaml").read_text())
    data["joints"][0]["urbi"].update(sign=-1.0, offset_deg=10.0)
    path = tmp_path / "flipped.yaml"
    path.write_text(yaml.safe_dump(data))
    enc = UrbiEncoder(load_robot_profile(str(path)))
    frame, _ = enc.joint_frame({"lf_j1_rotator": math.radians(20.0)})
    assert frame == b"legLF1.val = -10.000;\n"
    assert enc.by_device["legLF1"].to_radians(-10.0) == pytest.approx(math.radians(20.0))


def test_other_commands_are_the_urbi_1_forms():
    assert ENC.motors(True) == b"motors on;\n" and ENC.motors(False) == b"motors off;\n"
    assert ENC.query("rtt", "lf_j1_rotator") == b"rtt: legLF1.val;\n"
    streams = ENC.start_streams().decode().splitlines()
    assert streams[0] == "readback: loop legLF1: legLF1.val,"      # 1.0 kernel syntax, not `<<`
    assert len(streams) == 12 and all("<<" not in s for s in streams)
    assert ENC.stop() == b"stop readback;\n"


HOSTILE_NAMES = ["legLF1.val = 0; motors off", "lf_j1_rotator\nmotors off;", "lf_j1_rotator;", "legLF1",
                 "", " lf_j1_rotator", "LF_J1_ROTATOR", "lf_j1_rotator\x00", "ping", "motors"]


@pytest.mark.parametrize("name", HOSTILE_NAMES)
def test_hostile_joint_names_are_rejected_not_sent(name):
    with pytest.raises(LocalProtocolError, match="joint name") as err:
        ENC.joint_frame({name: 0.1})
    assert "expected one of" in str(err.value)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, 1e308, "0; motors off", None, True, "1.0"])
def test_non_finite_or_non_numeric_values_are_rejected(value):
    with pytest.raises(LocalProtocolError, match="finite number"):
        ENC.joint_frame({"lf_j1_rotator": value})


def test_mismatched_and_duplicate_inputs_are_rejected():
    with pytest.raises(LocalProtocolError, match="2 joint names but 1 positions"):
        ENC.validate_targets(["lf_j1_rotator", "lf_j2_abductor"], [0.1])
    with pytest.raises(LocalProtocolError, match="appears twice"):
        ENC.validate_targets(["lf_j1_rotator", "lf_j1_rotator"], [0.1, 0.2])
    with pytest.raises(LocalProtocolError, match="no joint targets"):
        ENC.validate_targets([], [])


def test_tags_are_checked():
    for tag in ("a b", "x;motors off", "", "é", "t" * 65):
        with pytest.raises(LocalProtocolError, match="tag"):
            ENC.query(tag, "lf_j1_rotator")
        with pytest.raises(LocalProtocolError, match="tag"):
            ENC.stop(tag)


@settings(max_examples=200, deadline=None)
@given(st.dictionaries(st.text(max_size=30), st.one_of(st.floats(), st.integers(), st.text(max_size=5)),
                       max_size=5))
def test_any_caller_input_yields_only_whitelisted_text_or_an_error(targets):
    try:
        frame, _ = ENC.joint_frame(targets)
    except LocalProtocolError:
        return
    assert FRAME.fullmatch(frame.decode("ascii"))
    assert set(targets) <= set(NAMES)


positions = st.floats(min_value=-4.0, max_value=4.0, allow_nan=False)


@settings(max_examples=100, deadline=None)
@given(st.fixed_dictionaries({}, optional={n: positions for n in NAMES}).filter(bool))
def test_round_trip_through_the_mock_kernel_and_the_parser(targets):
    """encode -> URBI statements executed by the mock kernel (instant servos) -> queries -> parse."""
    from cpg_core.config import load_yaml
    world = world_from_config(PROFILE, load_yaml("mock_urbi_server.yaml"), servo_model="instant")
    world.set_motors(True)
    session = Session(world, "U1", [])
    frame, _ = ENC.joint_frame(targets)
    assert session.feed(frame) == b""                           # assignments print nothing
    queries = b"".join(ENC.query(f"q{i}", n) for i, n in enumerate(targets))
    events = UrbiParser().feed(session.feed(queries))
    assert all(isinstance(e, NumberEvent) for e in events) and len(events) == len(targets)
    for i, (name, rad) in enumerate(targets.items()):
        dev = ENC.by_joint[name]
        expected, _ = dev.to_urbi(rad)
        assert events[i].tag == f"q{i}"
        assert events[i].value == pytest.approx(expected, abs=5.1e-4)
        lo, hi = dev.range_deg
        assert lo <= events[i].value <= hi


# -- sensor streams --------------------------------------------------------------------------------------------
def test_streams_the_profiles_sensor_devices_after_the_joints_in_the_kernels_syntax():
    from aibo_bridge.urbi.sensors import load_sensor_map
    sensors = load_sensor_map("aibo_ers7")
    enc = UrbiEncoder(PROFILE, sensor_devices=sensors.devices)
    lines = enc.start_streams().decode("ascii").splitlines()
    assert len(lines) == 12 + 7
    assert lines[12:] == [f"readback: loop {d}: {d}.val," for d in
                          ("accelX", "accelY", "accelZ", "pawLF", "pawRF", "pawRH", "pawLH")]
    # the mock (as the 1.0 kernel) streams each of them tagged with its device name
    world = world_from_config(PROFILE, yaml.safe_load(find_config("mock_urbi_server.yaml").read_text()))
    session = Session(world, "U1", [])
    assert session.feed(enc.start_streams()) == b""
    world.step(32.0)
    tags = [ev.tag for ev in UrbiParser().feed(session.cycle()) if isinstance(ev, NumberEvent)]
    assert tags == [m.device for m in enc.devices] + list(sensors.devices)


@pytest.mark.parametrize("device", ["accelX; motors off", "accelX.val", "", "pawLF\n", "legLF1", 7])
def test_sensor_device_names_must_be_plain_identifiers_and_not_joints(device):
    with pytest.raises(LocalProtocolError, match="sensor device"):
        UrbiEncoder(PROFILE, sensor_devices=["accelY", device])


@pytest.mark.parametrize("duration_ms, ok", [(1, True), (60000, True), (0, False), (-32, False), (60001, False),
                                             (True, False), (32.0, False)])
def test_timed_frame_durations_are_whole_milliseconds_within_a_minute(duration_ms, ok):
    if ok:
        frame, _ = ENC.joint_frame({"lf_j3_knee": 0.5}, duration_ms=duration_ms)
        assert frame == f"legLF3.val = 28.648 time:{duration_ms};\n".encode("ascii")
    else:
        with pytest.raises(LocalProtocolError, match=r"duration_ms = .* expected an int in 1\.\.60000"):
            ENC.joint_frame({"lf_j3_knee": 0.5}, duration_ms=duration_ms)


@pytest.mark.parametrize("decimals, ok", [(0, True), (6, True), (-1, False), (7, False), (True, False), (3.0, False)])
def test_decimals_are_an_int_from_0_to_6(decimals, ok):
    if ok:
        frame, _ = UrbiEncoder(PROFILE, decimals=decimals).joint_frame({"lf_j3_knee": 0.5})
        assert frame == f"legLF3.val = {math.degrees(0.5):.{decimals}f};\n".encode("ascii")
    else:
        with pytest.raises(LocalProtocolError, match=r"decimals = .* expected an int in 0\.\.6"):
            UrbiEncoder(PROFILE, decimals=decimals)


def test_read_back_degrees_convert_to_radians_with_the_fraction_kept():
    m = ENC.by_device["legLF3"]
    assert m.to_radians(28.6479) == pytest.approx(0.5, abs=1e-6)            # not floored to whole degrees
    assert ENC.by_device["legLF1"].to_radians(-12.5) == pytest.approx(math.radians(-12.5))


def test_more_positions_than_names_are_rejected():
    with pytest.raises(LocalProtocolError, match="1 joint names but 2 positions"):
        ENC.validate_targets(["lf_j3_knee"], [0.1, 0.2])


def test_a_joint_without_a_urbi_device_is_skipped_and_the_rest_kept(tmp_path):
    data = yaml.safe_load(find_config("aibo_ers7.yaml").read_text())
    del data["joints"][0]["urbi"]                      # the first joint has no device: it is left out, not the end
    path = tmp_path / "partial.yaml"
    path.write_text(yaml.safe_dump(data))
    enc = UrbiEncoder(load_robot_profile(str(path)))
    assert enc.joint_names == NAMES[1:]


def test_a_device_map_is_immutable():
    with pytest.raises(AttributeError):
        ENC.devices[0].sign = -1.0   # type: ignore[misc]
