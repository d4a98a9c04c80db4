"""The mock ERS-7's simulated body sensors: the accelerometer reads gravity in the (scripted) tilted trunk, the
paw switches follow the simulated legs; they answer queries and loops as URBI 1 devices (reference exchanges)."""
import copy
import math
import re

import pytest

from cpg_core.config import load_yaml
from cpg_core.controller import LocomotionController
from cpg_core.errors import CpgConfigError
from cpg_core.profile import load_robot_profile

from aibo_bridge.mock.session import Session
from aibo_bridge.mock.world import world_from_config
from aibo_bridge.urbi import NumberEvent, ServerError, UrbiParser
from support.processes import NodeProcess
from support.urbi_client import UrbiTestClient

CFG = load_yaml("mock_urbi_server.yaml")
PROFILE = load_robot_profile("aibo_ers7")
G = CFG["body"]["gravity_mps2"]
PAWS = ("pawLF", "pawRF", "pawRH", "pawLH")
LINE = re.compile(rb"\[(\d{8}):(\w+)\] (-?\d+\.\d{6})\n")      # [%08d:tag] %f


def make(cfg=CFG, servo="instant"):
    world = world_from_config(PROFILE, cfg, servo)
    return world, Session(world, "U1", [])


def ask(session, text):
    """Values of the session's answer to `text`; every line must be ``[%08d:tag] %f``."""
    lines = session.feed(text.encode()).splitlines(keepends=True)
    assert all(LINE.fullmatch(line) for line in lines), lines
    return [float(LINE.fullmatch(line).group(3)) for line in lines]


def stance_degrees():
    """The CPG's stance pose (mapping centres, after a stop) as URBI degrees per device."""
    ctrl = LocomotionController(gait="walk")
    ctrl.stop()
    for _ in range(1000):
        targets = ctrl.step(0.005)
    return {j.urbi.device: math.degrees(p) for j, p in zip(PROFILE.joints, targets.positions)}


def test_level_trunk_reads_minus_g_on_accelz_as_openr_and_queries_look_like_the_reference():
    world, s = make()
    out = s.feed(b"accelX.val; accelY.val; accelZ.val; t1: accelZ.val; accelZ;\n")
    assert out.decode().splitlines() == ["[00000000:notag] 0.000000", "[00000000:notag] 0.000000",
                                         "[00000000:notag] -9.806650", "[00000000:t1] -9.806650",
                                         "[00000000:notag] -9.806650"]       # a bare device is its .val
    errors = UrbiParser().feed(s.feed(b"accelX.val = 3; pawLF = 0; accelZ.load;\n"))
    assert [type(e) for e in errors] == [ServerError] * 3
    assert errors[0].message == "accelX.val is read-only" and errors[1].message == "pawLF.val is read-only"
    assert errors[2].message == "Unknown identifier: accelZ.load"


@pytest.mark.parametrize("roll,pitch,expected", [
    (0.0, 30.0, {"accelX": G * 0.5, "accelY": 0.0, "accelZ": -G * math.cos(math.radians(30))}),   # nose down
    (0.0, -90.0, {"accelX": -G, "accelY": 0.0, "accelZ": 0.0}),                  # sitting on its tail
    (-90.0, 0.0, {"accelX": 0.0, "accelY": -G, "accelZ": 0.0}),                  # lying on its left side
    (180.0, 0.0, {"accelX": 0.0, "accelY": 0.0, "accelZ": G}),                   # upside down
])
def test_tilt_moves_gravity_between_the_axes_with_openr_signs(roll, pitch, expected):
    world, s = make()
    world.set_tilt(roll, pitch)
    world.step(32.0)
    got = ask(s, "accelX.val; accelY.val; accelZ.val;\n")
    assert got == pytest.approx(list(expected.values()), abs=1e-5)
    assert math.isclose(math.sqrt(sum(v * v for v in got)), G, rel_tol=1e-6)


def test_tilt_script_is_followed_in_server_time():
    cfg = copy.deepcopy(CFG)
    cfg["body"]["tilt_script"] = [{"t_s": 1.0, "roll_deg": 0.0, "pitch_deg": 0.0},
                                  {"t_s": 3.0, "roll_deg": 0.0, "pitch_deg": 90.0}]
    world, s = make(cfg)
    readings = {}
    for t_ms in (500.0, 2000.0, 3000.0, 9000.0):
        world.step(t_ms)
        readings[t_ms] = ask(s, "accelX.val;\n")[0]
    assert readings[500.0] == pytest.approx(0.0, abs=1e-6)                        # before the first key: held
    assert readings[2000.0] == pytest.approx(G * math.sin(math.radians(45.0)), abs=1e-5)   # halfway
    assert readings[3000.0] == pytest.approx(G, abs=1e-5) and readings[9000.0] == pytest.approx(G, abs=1e-5)
    bad = copy.deepcopy(cfg)
    bad["body"]["tilt_script"][1]["t_s"] = 0.5
    with pytest.raises(CpgConfigError, match="tilt_script"):
        make(bad)


def test_paws_are_pressed_in_the_stance_pose_and_a_raised_leg_releases_its_paw():
    world, s = make()
    s.feed(b"motors on;\n")
    stance = stance_degrees()
    s.feed("".join(f"{d}.val = {v:.3f};\n" for d, v in stance.items()).encode())
    world.step(32.0)
    assert ask(s, "pawLF.val; pawRF.val; pawRH.val; pawLH.val;\n") == [1.0] * 4
    s.feed(b"legLF1.val = 90; legRH1.val = 90; legRH3.val = 0;\n")   # LF swung forward, RH backward, stretched
    world.step(64.0)
    assert ask(s, "pawLF.val; pawRF.val; pawRH.val; pawLH.val;\n") == [0.0, 1.0, 0.0, 1.0]


def test_paws_follow_the_simulated_servo_not_the_target():
    world, s = make(servo="rate_limited")
    s.feed(b"motors on;\n")
    world.step(32.0)
    assert ask(s, "pawLF.val;\n") == [1.0]                 # legs straight down
    s.feed(b"legLF1.val = 90;\n")                          # 90 deg at 4.87 rad/s takes ~ 0.32 s
    world.step(64.0)
    assert ask(s, "pawLF.val;\n") == [1.0]                 # 32 ms later the leg has barely moved
    t = 64.0
    while world.devices["legLF1"].position < 90.0:
        t += 32.0
        world.step(t)
    assert ask(s, "pawLF.val;\n") == [0.0] and t < 64.0 + 32.0 * 12


def test_sensor_loops_stream_tagged_values_every_cycle_until_stop():
    world, s = make()
    assert s.feed(b"readback: loop accelZ: accelZ.val,\nreadback: loop pawRH: pawRH.val,\n") == b""
    for k in range(1, 4):
        world.step(32.0 * k)
        evs = UrbiParser().feed(s.cycle())
        assert evs == [NumberEvent(32 * k, "accelZ", -G), NumberEvent(32 * k, "pawRH", 1.0)]
    s.feed(b"stop readback;\n")
    world.step(128.0)
    assert s.cycle() == b""


def test_constant_config_may_not_shadow_a_simulated_sensor():
    cfg = copy.deepcopy(CFG)
    cfg["sensors"]["accelZ"] = 9.81
    with pytest.raises(ValueError, match="accelZ is simulated"):
        make(cfg)


def test_executable_tilt_flag_over_tcp():
    with NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", "0", "--tilt", "0", "30"]) as mock:
        port = int(mock.wait_for_line("listening on", 15).rsplit(":", 1)[1])
        c = UrbiTestClient(port)
        try:
            assert c.ask("accelX.val;\n").value == pytest.approx(G / 2, abs=1e-5)
            assert c.ask("p: pawLH.val;\n", "p").value == 1.0
        finally:
            c.close()
        assert mock.interrupt() == 0
    with NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", "0", "--tilt", "nan", "0"]) as bad:
        assert bad.proc.wait(10) == 2 and "--tilt" in bad.output
