"""bench_soak's gap verdict: a gap is a stretch the publisher did not publish in, told apart from messages the
recorder lost by the writer's publication sequence numbers."""
from __future__ import annotations

import sys
from array import array
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

import bench_soak  # noqa: E402

MS = 1_000_000


def stream(times_ms: list[float], seqs: list[int]) -> tuple[array, array]:
    return array("q", [int(t * MS) for t in times_ms]), array("q", seqs)


def test_a_pause_between_consecutive_messages_is_a_gap_and_lost_messages_are_not():
    # 1 kHz; the publisher pauses 8 ms after #3; the recorder loses #7..#12 (sequence jump, 7 ms apart)
    t, n = stream([0, 1, 2, 3, 11, 12, 13, 20, 21], [1, 2, 3, 4, 5, 6, 7, 14, 15])
    assert bench_soak.gaps(t, n, 0.005) == [pytest.approx((0.003, 0.011))]
    assert bench_soak.unobserved(t, n) == [pytest.approx((0.013, 0.020))]
    counts = bench_soak.stream_counts(t, n)
    assert counts["published"] == 15 and counts["received"] == 9
    assert abs(counts["unobserved_time_share"] - 7 / 21) < 1e-9


def test_a_cpg_gap_beside_a_bare_stretch_the_recorder_missed_is_undecided_not_explained():
    cpg = [(0.100, 0.110)]
    assert bench_soak.unexplained(cpg, [(0.105, 0.112)]) == []          # the bare publisher paused too
    assert bench_soak.unexplained(cpg, [(0.200, 0.210)]) == cpg
    assert bench_soak._overlaps(cpg[0], [(0.090, 0.101)])                # bare not observed there


def test_gaps_are_attributed_to_what_the_node_did_in_them():
    gaps = [(0.100, 0.110), (0.500, 0.507), (0.900, 0.906)]
    assert bench_soak.containing(gaps, [0.104, 0.2, 0.9055]) == 2        # a /diagnostics publish inside two
    assert bench_soak.containing(gaps, [0.512]) == 0
    assert bench_soak.containing(gaps, [0.512], slack_s=0.005) == 1     # a command just after the gap
    assert bench_soak.containing(gaps, []) == 0
