"""The mock URBI 1 AIBO server over real loopback TCP: the reference's exchanges, servos, streams, faults."""
import math
import socket
import time

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from cpg_core.config import load_yaml
from cpg_core.profile import load_robot_profile

from aibo_bridge.mock.session import Session
from aibo_bridge.mock.world import world_from_config
from aibo_bridge.mock_server import ServerThread
from aibo_bridge.urbi import MalformedLine, NumberEvent, ServerError, SystemEvent, UrbiParser
from support.urbi_client import UrbiTestClient

CFG = load_yaml("mock_urbi_server.yaml")


@pytest.fixture(scope="module")
def instant_server():
    """A kernel without a robot, like the one the reference log was taken from: .val reads what was set."""
    with ServerThread(CFG, port=0, servo_model="instant") as srv:
        yield srv


@pytest.fixture
def servo_server():
    with ServerThread(CFG, port=0, servo_model="rate_limited") as srv:
        yield srv


def test_banner_then_ident(instant_server):
    c = UrbiTestClient(instant_server.port)
    try:
        assert c.ident.startswith("U") and c.ident[1:].isdigit()
        text = c.raw.decode()
        lines = text.splitlines()
        assert all(l.startswith("[") and l[9] == ":" for l in lines)          # [%08d:tag]
        assert [l[10:15] for l in lines[:-1]] == ["start"] * (len(lines) - 1) and "[" in lines[0]
        assert "URBI Language specif 1.0" in lines[0] and lines[-1].endswith(f":ident] *** ID: {c.ident}")
    finally:
        c.close()


def test_reference_exchanges_exactly(instant_server):
    c = UrbiTestClient(instant_server.port)
    try:
        c.send("legLF1.val = 10;\n")
        ev = c.ask("legLF1.val;\n")
        assert ev == NumberEvent(ev.time_ms, "notag", 10.0)
        raw_tail = c.raw.decode().splitlines()[-1]
        assert raw_tail.endswith(":notag] 10.000000") and len(raw_tail.split("]")[0]) == 15  # %08d and %f
        assert c.ask("t1: legLF1.val;\n", "t1").value == 10.0
        err = c.ask("foo;\n")
        assert isinstance(err, ServerError) and err.message == f"Unknown identifier: {c.ident}.foo"
        # fifth line of this connection, ';' in column 14
        perr = c.ask("legLF1.val = ;\n", "error")
        assert perr.message == "5.14: syntax error, unexpected ;"
        assert c.ask("bar.val;\n").message == "Unknown identifier: bar.val"
        ev = c.ask("legLF1.val = 500; legLF1.val;\n")                  # clamped to rangemax
        assert ev.value == PROFILE_RANGE["legLF1"][1]
        pong = c.ask("ping;\n")
        assert isinstance(pong, SystemEvent) and pong.text.startswith("pong time=")
        # `<<` is not URBI 1.0 syntax
        assert "syntax error, unexpected <<" in c.ask("tag: loop tag << legLF1.val,\n", "error").message
    finally:
        c.close()


PROFILE_RANGE = {j.urbi.device: j.urbi.range_deg for j in load_robot_profile("aibo_ers7").joints}


def test_parse_errors_come_first_then_earlier_commands_output(instant_server):
    c = UrbiTestClient(instant_server.port)
    try:
        c.send("legLF2.val = 20;\n")
        c.send("legLF2.val; legLF2.val = ;\n")
        first = c.wait_for(lambda e: getattr(e, "tag", "") in ("error", "notag"))
        assert isinstance(first, ServerError) and first.tag == "error" and first.message.startswith("2.26:")
        assert c.wait_for(lambda e: e.tag == "notag").value == 20.0
    finally:
        c.close()


def test_separators_variables_lists_and_strict(instant_server):
    c = UrbiTestClient(instant_server.port)
    try:
        c.send("x = 2 & y = 3 | z = x * y, legRF3.val = 45;\n")
        assert c.ask("z;\n").value == 6.0
        assert c.ask("legRF3;\n").value == 45.0                          # bare device = device.val
        assert c.ask('l: [1, 2.5, "a"];\n', "l").items == (1.0, 2.5, "a")
        assert c.ask('s: "hi";\n', "s").text == "hi"
        c.send("strict;\n")
        assert c.ask("newvar = 1;\n").message == f"Unknown identifier: {c.ident}.newvar"
        assert c.ask("accelZ = 1;\n").message == "accelZ.val is read-only"
        assert c.ask("accelZ;\n").value == pytest.approx(-9.80665)   # OPEN-R: -g standing level
        assert c.ask("neck.val = -200; neck.val;\n").value == -79.0
        assert c.ask("legLF1.val = 1/0;\n").message == "Division by zero"
        assert c.ask("m: legLF1.rangemax;\n", "m").value == PROFILE_RANGE["legLF1"][1]
    finally:
        c.close()


def test_loop_streams_every_cycle_until_stop(instant_server):
    c = UrbiTestClient(instant_server.port)
    try:
        c.send("legLH3.val = 30; tag: loop tag: legLH3.val,\n")
        stamps = [c.wait_for(lambda e: e.tag == "tag", 2.0).time_ms for _ in range(12)]
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        assert sum(gaps) / len(gaps) == pytest.approx(32.0, abs=8.0)
        c.send("stop tag;\n")
        c.ask("done: 1;\n", "done")                 # the stop has been executed before this reply
        with pytest.raises(TimeoutError):            # a 0.3 s window (about 9 cycles) with no stream line
            c.wait_for(lambda e: e.tag == "tag", 0.3)
        # `loop t: x` streams tagged t but `stop t` does not stop it (only the outer tag does)
        c.send("outer: loop inner: legLH3.val,\n")
        c.wait_for(lambda e: e.tag == "inner", 2.0)
        c.send("stop inner;\n")
        c.ask("sync: 1;\n", "sync")
        c.wait_for(lambda e: e.tag == "inner", 2.0)
        c.send("stop outer;\n")
    finally:
        c.close()


def test_untagged_loop_streams_with_notag(instant_server):
    c = UrbiTestClient(instant_server.port)
    try:
        c.send("legRH2.val = 12; s: loop legRH2.val,\n")
        assert c.wait_for(lambda e: e.tag == "notag", 2.0).value == 12.0
        c.send("stop s;\n")
    finally:
        c.close()


def test_several_clients_share_the_robot(instant_server):
    a, b = UrbiTestClient(instant_server.port), UrbiTestClient(instant_server.port)
    try:
        assert a.ident != b.ident
        a.send("legRF2.val = 33;\n")
        assert b.ask("legRF2.val;\n").value == 33.0
        a.send("v = 1;\n")                                   # variables are per connection
        assert b.ask("v;\n").message == f"Unknown identifier: {b.ident}.v"
    finally:
        a.close()
        b.close()


def test_servo_moves_at_the_joint_speed_and_goes_limp_with_motors_off(servo_server):
    c = UrbiTestClient(servo_server.port)
    try:
        c.send("motors on; legLF1.val = 500; t0: legLF1.val;\n")
        t0 = c.wait_for(lambda e: e.tag == "t0")
        assert t0.value < 10.0                                  # it has not jumped there
        c.send("rb: loop legLF1: legLF1.val,\n")
        samples = []
        while True:
            ev = c.wait_for(lambda e: e.tag == "legLF1", 3.0)
            samples.append((ev.time_ms, ev.value))
            if ev.value >= 134.0:
                break
        speed = max((v2 - v1) / (t2 - t1) * 1000.0 for (t1, v1), (t2, v2) in zip(samples, samples[1:]) if t2 > t1)
        vmax = math.degrees(4.87)
        assert speed <= vmax * 1.05 + 1e-6                      # never faster than the ERS-7 J1
        elapsed = (samples[-1][0] - t0.time_ms) / 1000.0
        assert elapsed == pytest.approx(134.0 / vmax, abs=0.15)  # ~0.48 s to reach rangemax
        c.send("legLF1.val = 0; motors off;\n")
        c.ask("sync: 1;\n", "sync")
        held = c.wait_for(lambda e: e.tag == "legLF1", 2.0).value
        later = [c.wait_for(lambda e: e.tag == "legLF1", 2.0).value for _ in range(8)]
        assert all(v == pytest.approx(held) for v in later)      # limp: stays where it was
        assert c.ask("legLF1.load;\n").value == 0.0
        c.send("motor on; legLF1.val = 100 time:320;\n")          # timed assignment: smooth, not a jump
        c.ask("sync2: 1;\n", "sync2")
        mid = c.wait_for(lambda e: e.tag == "legLF1", 2.0).value
        assert 100.0 < mid < held                                # on its way from 134 down to 100
        c.send("stop rb;\n")
    finally:
        c.close()


def test_fault_drop_connections_and_garbage(servo_server):
    c = UrbiTestClient(servo_server.port)
    try:
        servo_server.call(lambda s: s.send_garbage())
        bad = c.wait_for(lambda e: isinstance(e, MalformedLine), 2.0)
        assert bad.raw.startswith(b"\xff\xfe")
        assert c.ask("legLF1.val;\n").value == 0.0                # still serving after the garbage
        servo_server.call(lambda s: s.drop_all())
        c.wait_closed(3.0)
    finally:
        c.close()
    c2 = UrbiTestClient(servo_server.port)                         # the server still accepts
    c2.close()


def test_fault_latency_and_silence(servo_server):
    c = UrbiTestClient(servo_server.port)
    try:
        servo_server.call(lambda s: setattr(s.faults, "latency_ms", 200.0))
        t = time.monotonic()
        c.ask("legLF1.val;\n")
        assert time.monotonic() - t >= 0.19
        servo_server.call(lambda s: setattr(s.faults, "latency_ms", 0.0))
        servo_server.call(lambda s: setattr(s.faults, "silent", True))
        c.send("legLF1.val;\n")
        with pytest.raises(TimeoutError):
            c.wait_for(lambda e: True, 0.5)
    finally:
        c.close()


def test_drop_after_closes_each_connection():
    with ServerThread(CFG, port=0) as srv:
        srv.call(lambda s: setattr(s.faults, "drop_after_s", 0.3))
        c = UrbiTestClient(srv.port)
        t = time.monotonic()
        c.wait_closed(3.0)
        assert time.monotonic() - t == pytest.approx(0.3, abs=0.25)
        c.close()


def test_never_crashes_on_hostile_socket_input(servo_server):
    import random
    rng = random.Random(3)
    for _ in range(5):
        s = socket.create_connection(("127.0.0.1", servo_server.port), timeout=3)
        s.sendall(bytes(rng.randrange(256) for _ in range(5000)) + b";\n" + b"(" * 5000 + b";" + b"x" * 70000)
        s.close()
    c = UrbiTestClient(servo_server.port)
    try:
        assert isinstance(c.ask("legLF1.val;\n"), NumberEvent)
    finally:
        c.close()


def new_session():
    world = world_from_config(load_robot_profile("aibo_ers7"), CFG)
    return Session(world, "U7", CFG["banner"])


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.one_of(
    st.binary(max_size=80),
    st.text(alphabet="legLF1.val=;,&|:() -+*/[]\"0123456789 loopstopmotorsonffping\n", max_size=60)
      .map(str.encode)), max_size=6))
def test_session_never_raises_and_answers_valid_urbi_lines(chunks):
    session = new_session()
    parser = UrbiParser()
    out = session.greeting()
    for chunk in chunks:
        out += session.feed(chunk)
        out += session.cycle()
    events = parser.feed(out)
    assert not any(isinstance(e, MalformedLine) for e in events), events


def test_executable_prints_its_port_applies_fault_flags_and_exits_0_on_ctrl_c():
    import re
    from support.processes import NodeProcess
    with NodeProcess("aibo_bridge", "mock_urbi_server",
                     ["--port", "0", "--servo", "instant", "--garble-after", "0.5", "--latency-ms", "100"]) as mock:
        line = mock.wait_for_line("mock_urbi_server listening on", 10)
        port = int(re.fullmatch(r"mock_urbi_server listening on 127\.0\.0\.1:(\d+)", line).group(1))
        c = UrbiTestClient(port)
        try:
            t = time.monotonic()
            c.send("legLF1.val = 7;\n")
            assert c.ask("legLF1.val;\n").value == 7.0
            assert time.monotonic() - t >= 0.09                        # --latency-ms 100
            assert isinstance(c.wait_for(lambda e: isinstance(e, MalformedLine), 3.0), MalformedLine)
        finally:
            c.close()
        assert mock.interrupt() == 0
    with NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", "0", "--drop-after", "-1"]) as bad:
        assert bad.proc.wait(10) == 2 and "--drop-after" in bad.output
