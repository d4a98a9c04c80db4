"""The link's timing rules as pure state (aibo_bridge.link_session): back-off, frame skipping, silence, pings,
stale targets and when a connection counts as healthy. Millisecond tests: no socket, no thread, no sleep."""
from __future__ import annotations

import dataclasses

import pytest

from aibo_bridge.link_config import LinkConfig
from aibo_bridge.link_session import LinkSession

CFG = LinkConfig(host="127.0.0.1", port=54000, frame_period_s=0.032, connect_timeout_s=2.0,
                 reconnect_backoff_initial_s=0.25, reconnect_backoff_max_s=2.0, silence_timeout_s=1.0,
                 ping_period_s=1.0, motors_off_on_shutdown=True, reconnect_backoff_reset_after_s=3.0,
                 targets_timeout_s=0.5)


def test_backoff_doubles_to_the_cap_and_a_short_lived_connection_does_not_reset_it():
    s = LinkSession(CFG)
    assert [s.failed() for _ in range(6)] == [0.25, 0.5, 1.0, 2.0, 2.0, 2.0]
    # a server that sends its banner and closes: up, streaming, but lost before proving healthy
    s.opened(10.0)
    s.streaming(10.0, readback_seq=0)
    assert not s.check_health(12.0, readback_seq=5)          # 2 s < reconnect_backoff_reset_after_s
    assert s.failed() == 2.0


def test_a_connection_healthy_for_the_reset_time_with_readback_starts_the_backoff_afresh():
    s = LinkSession(CFG)
    for _ in range(4):
        s.failed()
    s.opened(10.0)
    s.streaming(10.0, readback_seq=7)
    assert not s.check_health(13.5, readback_seq=7)          # long enough, but no read-back arrived
    assert s.check_health(13.5, readback_seq=8)
    assert s.failed() == 0.25 and s.failed() == 0.5


def test_frames_are_due_once_per_period_and_a_late_wakeup_skips_the_lost_ticks():
    s = LinkSession(CFG)
    s.opened(0.0)
    s.streaming(0.0, 0)
    assert s.frame_due(0.0) == 0.0 and s.frame_due(0.01) is None
    assert s.wait_s(0.01) == pytest.approx(0.022)
    assert s.frame_due(0.032) == pytest.approx(0.032)
    # woke up 2.5 periods late: one frame for the newest tick, two ticks counted as missed, no burst
    assert s.frame_due(0.064 + 2.5 * 0.032) == pytest.approx(0.064 + 2 * 0.032)
    assert s.frames_missed == 2
    assert s.frame_due(0.064 + 2.6 * 0.032) is None


def test_silence_is_measured_from_the_last_byte():
    s = LinkSession(CFG)
    s.opened(0.5)
    assert s.silence(1.4) is None
    reason = s.silence(1.8)
    assert reason and "silent for 1.30 s" in reason and "limit 1.0 s" in reason
    s.received(1.8)
    assert s.silence(2.7) is None and s.silence(2.9)


def test_pings_every_period_a_reply_gives_the_rtt_and_a_lost_reply_is_retried():
    s = LinkSession(CFG)
    s.opened(10.0)
    s.streaming(10.0, 0)
    assert s.ping_due(10.0)
    s.ping_sent(10.0)
    assert not s.ping_due(10.5)                               # outstanding, not yet given up
    assert s.ping_reply(10.6) == pytest.approx(0.6) and s.ping_reply(10.7) is None
    assert not s.ping_due(10.9) and s.ping_due(11.0)
    s.ping_sent(11.0)                                         # never answered
    assert not s.ping_due(11.9) and s.ping_due(12.1)         # given up after silence_timeout_s


def test_targets_go_stale_after_the_timeout():
    s = LinkSession(CFG)
    assert not s.targets_stale(10.4, targets_at=10.0) and s.targets_stale(10.6, targets_at=10.0)


def test_a_frame_that_is_due_or_overdue_has_no_wait():
    s = LinkSession(CFG)
    s.opened(0.0)
    s.streaming(0.0, 0)
    assert s.wait_s(0.0) == 0.0 and s.wait_s(5.0) == 0.0      # overdue: 0, never negative


def test_a_wakeup_exactly_one_period_late_skips_that_tick():
    s = LinkSession(dataclasses.replace(CFG, frame_period_s=0.25))   # binary-exact times: no rounding at the edge
    s.opened(0.0)
    s.streaming(0.0, 0)
    assert s.frame_due(0.0) == 0.0
    assert s.frame_due(0.5) == 0.5 and s.frames_missed == 1   # the 0.25 tick is lost, not sent late


def test_the_limits_are_exclusive_at_exactly_the_timeout():
    """silence_timeout_s 1.0, targets_timeout_s 0.5 and binary-exact times: at the limit itself nothing trips."""
    s = LinkSession(CFG)
    s.opened(0.5)
    assert s.silence(1.5) is None and s.silence(1.5 + 2 ** -20)
    assert not s.targets_stale(1.0, targets_at=0.5) and s.targets_stale(1.0 + 2 ** -20, targets_at=0.5)
    s.streaming(0.5, 0)
    s.ping_sent(0.5)
    assert not s.ping_due(1.5)                                # outstanding for exactly the timeout: kept
    assert s.ping_due(1.5 + 2 ** -20)                         # beyond it: given up, and the period has passed


def test_times_are_differences_whatever_the_clock_starts_at():
    """A clock near zero (a simulated clock, a fresh boot): now - then, not a ratio or remainder of the two."""
    s = LinkSession(CFG)
    s.opened(0.2)
    s.streaming(0.2, 0)
    s.ping_sent(0.2)
    assert s.ping_reply(0.5) == pytest.approx(0.3)
    s.ping_sent(0.4)
    assert s.ping_due(1.5)                                    # 1.1 s outstanding: given up and retried
    assert s.targets_stale(0.8, targets_at=0.2)               # 0.6 s without targets


def test_no_readback_since_connect_is_not_healthy_whatever_the_count():
    """The read-back counter passes 256 after 8 s of streaming: compared by value, not by identity."""
    s = LinkSession(CFG)
    s.opened(10.0)
    s.streaming(10.0, readback_seq=int("1000"))
    assert not s.check_health(20.0, readback_seq=int("1000"))
    assert s.check_health(20.0, readback_seq=int("1001"))
