"""The sans-I/O URBI 1 parser: real server lines from the reference, any chunking, and hostile bytes."""
import random

import pytest
from hypothesis import given, settings, strategies as st

from aibo_bridge.urbi import (END_OF_INPUT, NEED_DATA, BinaryEvent, ListEvent, LocalProtocolError,
                              MalformedLine, NumberEvent, RemoteProtocolError, ServerError, StringEvent,
                              SystemEvent, UrbiParser)

# Lines as the URBI 1.0 kernel printed them (reference: aibo_ers7.md).
REFERENCE = (
    b"[00006592:start] *** URBI Language specif 1.0 - Copyright (C) 2006  Gostai SAS\n"
    b"[00006592:start] *** URBI Kernel version 1.0 rev.kernel1-2006\n"
    b"[00006592:ident] *** ID: U94596130975280\n"
    b"[00007408:notag] 10.000000\n"
    b"[00007709:t1] 10.000000\n"
    b"[00008010:notag] !!! Unknown identifier: U94596130975280.foo\n"
    b"[00008311:error] !!! 5.14: syntax error, unexpected ;\n"
    b"[00008400:notag] 130.000000\n"
    b"[00008432:tag] 130.000000\n"
    b"[00008500:notag] *** pong time=8500\n"
    b"[00008600:notag] [1.000000,2.000000]\n"
    b'[00008700:notag] "hello \\"aibo\\""\n'
    b"[00008800:cam] BIN 4 jpeg 208 160\n\x00\n\xff\x10"
    b"[00008900:notag] -29.500000\n"
)
EXPECTED = [
    SystemEvent(6592, "start", "URBI Language specif 1.0 - Copyright (C) 2006  Gostai SAS"),
    SystemEvent(6592, "start", "URBI Kernel version 1.0 rev.kernel1-2006"),
    SystemEvent(6592, "ident", "ID: U94596130975280"),
    NumberEvent(7408, "notag", 10.0),
    NumberEvent(7709, "t1", 10.0),
    ServerError(8010, "notag", "Unknown identifier: U94596130975280.foo"),
    ServerError(8311, "error", "5.14: syntax error, unexpected ;"),
    NumberEvent(8400, "notag", 130.0),
    NumberEvent(8432, "tag", 130.0),
    SystemEvent(8500, "notag", "pong time=8500"),
    ListEvent(8600, "notag", (1.0, 2.0)),
    StringEvent(8700, "notag", 'hello "aibo"'),
    BinaryEvent(8800, "cam", "jpeg 208 160", b"\x00\n\xff\x10"),   # 4 raw bytes after the header line
    NumberEvent(8900, "notag", -29.5),
]


def feed_all(chunks, **kw):
    p = UrbiParser(**kw)
    events = []
    for c in chunks:
        if c:                          # b"" would mean end of input
            events += p.feed(c)
    events += p.feed(b"")
    return events


def test_reference_lines_parse_to_typed_events():
    assert feed_all([REFERENCE]) == EXPECTED


def test_ident_line_names_the_connection():
    ev = feed_all([b"[00006592:ident] *** ID: U94596130975280\n"])[0]
    assert ev.ident == "U94596130975280"
    assert SystemEvent(1, "start", "ID: U1").ident is None


def test_need_data_until_newline_and_trailing_bytes_stay_buffered():
    p = UrbiParser()
    p.receive_data(b"[00000001:notag] 1.5")
    assert p.next_event() is NEED_DATA
    assert p.buffered == len(b"[00000001:notag] 1.5")
    p.receive_data(b"00000\n[0000")
    assert p.next_event() == NumberEvent(1, "notag", 1.500000)
    assert p.next_event() is NEED_DATA
    assert p.buffered == 5
    p.receive_data(b"")
    ev = p.next_event()
    assert isinstance(ev, MalformedLine) and "middle of a line" in ev.reason
    assert p.next_event() is END_OF_INPUT


def test_crlf_line_endings_accepted():
    assert feed_all([b"[00000001:a] 2.000000\r\n"]) == [NumberEvent(1, "a", 2.0)]


@pytest.mark.parametrize("line,reason", [
    (b"garbage\n", "not a URBI 1 line"),
    (b"[00000001] 1\n", "not a URBI 1 line"),                       # Urbi 2's untagged form
    (b"[00000001:bad-tag] 1\n", "not a URBI 1 line"),
    (b"[00000001:notag] \xff\xfe\n", "not valid UTF-8"),
    (b"[00000001:notag] 12abc\n", "neither number"),
    (b"[00000001:notag] nan\n", "non-finite number"),
    (b"[00000001:notag] 1e999\n", "out of range"),
    (b'[00000001:notag] "unterminated\n', "unterminated string"),
    (b"[00000001:notag] [1.0,x]\n", "malformed list"),
    (b"[00000001:notag] BIN x\n", "malformed BIN header"),
])
def test_bad_lines_are_error_events_and_parsing_resumes(line, reason):
    events = feed_all([line + b"[00000002:notag] 3.000000\n"])
    assert isinstance(events[0], MalformedLine) and reason in events[0].reason, events
    assert isinstance(events[0].as_error(), RemoteProtocolError)
    assert events[1:] == [NumberEvent(2, "notag", 3.0)]


def test_overlong_line_is_one_error_then_resync():
    long_line = b"[00000001:notag] " + b"9" * 200 + b"\n"
    for chunks in ([long_line], [long_line[i:i + 1] for i in range(len(long_line))]):
        events = feed_all(list(chunks) + [b"[00000002:x] 1.000000\n"], max_line_bytes=64)
        assert len(events) == 2
        assert isinstance(events[0], MalformedLine) and "longer than 64" in events[0].reason
        assert events[1] == NumberEvent(2, "x", 1.0)


def test_endless_line_does_not_grow_the_buffer():
    p = UrbiParser(max_line_bytes=1024)
    errors = []
    for _ in range(1000):
        errors += p.feed(b"x" * 1000)
        assert p.buffered <= 1024 + 1000
    assert len(errors) == 1 and isinstance(errors[0], MalformedLine)


def test_truncated_bin_payload_at_end_of_input():
    events = feed_all([b"[00000001:cam] BIN 10 jpeg\n12345"])
    assert len(events) == 1 and isinstance(events[0], MalformedLine)
    assert "truncated BIN payload: got 5 of 10" in events[0].reason


def test_oversized_bin_header_rejected():
    events = feed_all([b"[00000001:cam] BIN 999999999 jpeg\n[00000002:x] 1.000000\n"], max_binary_bytes=100)
    assert isinstance(events[0], MalformedLine) and events[1] == NumberEvent(2, "x", 1.0)


def test_local_misuse_raises_local_error():
    p = UrbiParser()
    p.receive_data(b"")
    with pytest.raises(LocalProtocolError, match="after end of input"):
        p.receive_data(b"x")
    with pytest.raises(LocalProtocolError):
        UrbiParser().receive_data("text, not bytes")


def test_chunking_invariance_on_reference():
    whole = feed_all([REFERENCE])
    assert feed_all([REFERENCE[i:i + 1] for i in range(len(REFERENCE))]) == whole
    rng = random.Random(7)
    for _ in range(50):
        cuts = sorted(rng.sample(range(1, len(REFERENCE)), rng.randint(1, 20)))
        parts = [REFERENCE[a:b] for a, b in zip([0] + cuts, cuts + [len(REFERENCE)])]
        assert feed_all(parts) == whole


line_bodies = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False, width=32).map(lambda v: f"{v:f}"),
    st.text(st.characters(blacklist_characters='"\\\n\r', blacklist_categories=("Cs",)), max_size=20)
      .map(lambda s: f'"{s}"'),
    st.text(max_size=30).map(lambda s: "*** " + s.replace("\n", " ")),
    st.text(max_size=30).map(lambda s: "!!! " + s.replace("\n", " ")),
)


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 99999999), st.from_regex(r"[A-Za-z0-9_]{1,8}", fullmatch=True),
                          line_bodies), max_size=10))
def test_well_formed_lines_never_become_errors(lines):
    data = b"".join(f"[{t:08d}:{tag}] {body}\n".encode("utf-8", "surrogatepass") for t, tag, body in lines)
    events = feed_all([data])
    assert len(events) == len(lines)
    assert not any(isinstance(e, MalformedLine) for e in events)
    assert [(e.time_ms, e.tag) for e in events] == [(t, tag) for t, tag, _ in lines]


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=600), st.lists(st.integers(1, 600), max_size=10))
def test_arbitrary_bytes_never_raise_and_chunking_does_not_matter(data, cuts):
    whole = feed_all([data], max_line_bytes=64)
    points = sorted({c for c in cuts if c < len(data)})
    parts = [data[a:b] for a, b in zip([0] + points, points + [len(data)])]
    assert feed_all(parts, max_line_bytes=64) == whole
    assert feed_all([data[i:i + 1] for i in range(len(data))], max_line_bytes=64) == whole


# -- sensor stream lines (accelerometer, paw switches) ---------------------------------------------------------
def test_sensor_stream_lines_are_number_events_tagged_with_the_device():
    lines = (b"[00001000:accelX] 0.000000\n[00001000:accelY] -0.125000\n[00001000:accelZ] -9.806650\n"
             b"[00001000:pawLF] 1.000000\n[00001032:pawRH] 0.000000\n")
    expected = [NumberEvent(1000, "accelX", 0.0), NumberEvent(1000, "accelY", -0.125),
                NumberEvent(1000, "accelZ", -9.80665), NumberEvent(1000, "pawLF", 1.0), NumberEvent(1032, "pawRH", 0.0)]
    assert feed_all([lines]) == expected
    assert feed_all([lines[i:i + 1] for i in range(len(lines))]) == expected      # any chunking


@pytest.mark.parametrize("body", [b"nan", b"-nan", b"NaN", b"inf", b"-inf", b"+Infinity", b"nan(0x8000)"])
def test_non_finite_sensor_values_are_malformed_lines_that_name_their_device(body):
    events = feed_all([b"[00001000:accelZ] " + body + b"\n[00001000:accelZ] -9.806650\n"])
    bad = events[0]
    assert isinstance(bad, MalformedLine) and bad.tag == "accelZ" and "non-finite number" in bad.reason, events
    assert body in bad.raw
    assert events[1] == NumberEvent(1000, "accelZ", -9.80665)          # the stream goes on


def test_malformed_line_has_a_tag_only_when_its_prefix_was_valid():
    tagged, garbage, overlong = feed_all([b"[00000001:pawLF] pressed\n", b"pawLF 1\n"]), \
        feed_all([b"[1:pawLF 1\n"]), UrbiParser(max_line_bytes=16).feed(b"[00000001:pawLF] 1.000000\n")
    assert tagged[0].tag == "pawLF" and "neither number" in tagged[0].reason
    assert tagged[1].tag is None and garbage[0].tag is None and overlong[0].tag is None


# -- edges the mutation run found unpinned (make mutation MUTATION_ARGS="--only urbi_parser") -----------------------

def test_the_default_limits_are_16_kib_a_line_and_16_mib_a_binary():
    from aibo_bridge.urbi.parser import MAX_BINARY_BYTES, MAX_LINE_BYTES
    assert (MAX_LINE_BYTES, MAX_BINARY_BYTES) == (16 * 1024, 16 * 1024 * 1024)    # README "aibo_node" promises
    prefix = b"[00000001:t] "
    text = "a" * (MAX_LINE_BYTES - len(prefix) - 2)
    at_limit = prefix + b'"' + text.encode() + b'"'
    assert UrbiParser().feed(at_limit + b"\n") == [StringEvent(1, "t", text)]
    over = UrbiParser().feed(at_limit + b" \n")
    assert len(over) == 1 and isinstance(over[0], MalformedLine) and "longer than 16384 bytes" in over[0].reason
    header = b"[00000001:cam] BIN %d jpeg\n"
    assert UrbiParser().feed(header % MAX_BINARY_BYTES) == []                       # allowed: waits for the bytes
    big = UrbiParser().feed(header % (MAX_BINARY_BYTES + 1))
    assert isinstance(big[0], MalformedLine) and "exceeds 16777216" in big[0].reason


def test_a_line_limit_below_16_bytes_is_refused():
    assert UrbiParser(max_line_bytes=16).max_line_bytes == 16
    with pytest.raises(LocalProtocolError, match="max_line_bytes = 15: expected >= 16"):
        UrbiParser(max_line_bytes=15)


def test_an_overlong_unterminated_line_is_skipped_and_the_next_one_parsed_whole():
    for extra in (1, 2, 7):                      # odd and even lengths: the cut is exactly after the newline
        p = UrbiParser(max_line_bytes=16)
        first = p.feed(b"x" * (16 + extra))
        assert len(first) == 1 and isinstance(first[0], MalformedLine)
        assert p.feed(b"yy" * extra + b"\n[00000002:t] 3.5\n") == [NumberEvent(2, "t", 3.5)]


def test_a_binary_payload_is_delivered_as_soon_as_its_last_byte_arrives():
    p = UrbiParser()
    assert p.feed(b"[00000003:cam] BIN 3 raw\nab") == []
    assert p.feed(b"c") == [BinaryEvent(3, "cam", "raw", b"abc")]


def test_crlf_lines_lose_only_the_cr():
    assert UrbiParser().feed(b"[00000004:t] 12\r\n") == [NumberEvent(4, "t", 12.0)]
    assert UrbiParser().feed(b'[00000004:t] "ab"\r\n') == [StringEvent(4, "t", "ab")]


def test_string_escapes_and_lists_of_strings():
    assert UrbiParser().feed(b'[00000005:t] "a\\nb\\tc\\\\d\\"e"\n') == [StringEvent(5, "t", 'a\nb\tc\\d"e')]
    assert UrbiParser().feed(b'[00000005:t] ["a", "bc", ""]\n') == [ListEvent(5, "t", ("a", "bc", ""))]
    assert UrbiParser().feed(b'[00000005:t] [1.5,"x",2.5]\n') == [ListEvent(5, "t", (1.5, "x", 2.5))]
    for bad in (b'["]', b'["a]', b'[a"]', b'[1.5'):
        ev = UrbiParser().feed(b"[00000005:t] " + bad + b"\n")
        assert len(ev) == 1 and isinstance(ev[0], MalformedLine), bad
