"""StopRequest: Ctrl-C raises KeyboardInterrupt only until rclpy handles SIGINT, then is only recorded."""
import os
import signal

import pytest

from cpg_core.stop_request import StopRequest


@pytest.fixture
def restore_sigint():
    previous = signal.getsignal(signal.SIGINT)
    yield
    signal.signal(signal.SIGINT, previous)


def test_ctrl_c_before_rclpy_init_interrupts(restore_sigint):
    stop = StopRequest()
    stop.install()
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
    assert stop.requested


def test_ctrl_c_after_rclpy_init_is_only_recorded(restore_sigint):
    stop = StopRequest()
    stop.install()
    stop.rclpy_ready()
    assert not stop.expected(context_ok=True)
    os.kill(os.getpid(), signal.SIGINT)   # must not raise
    assert stop.requested and stop.expected(context_ok=True)
    assert StopRequest().expected(context_ok=False)   # a shut-down context is always an expected end
