"""RejectionLog: counts per kind, the same rejection logged once per period, floods bounded, last reason kept."""
from __future__ import annotations

from support.log_lines import Lines


class Clock:
    def __init__(self) -> None:
        self.t = 1000.0

    def __call__(self) -> float:
        return self.t


def make(period_s: float = 1.0):
    from cpg_node_kit.rejections import RejectionLog
    clock, log = Clock(), Lines()
    return RejectionLog(log, period_s, clock=clock), clock, log


def test_the_same_rejection_is_logged_once_per_period_then_with_the_count():
    rej, clock, log = make(1.0)
    for _ in range(5):
        rej.reject("gait", "gait = 'x' is not allowed", what="/cpg/gait command", consequence="motion unchanged")
    assert log.lines == [("error", "rejected /cpg/gait command: gait = 'x' is not allowed; motion unchanged")]
    clock.t += 1.5
    rej.reject("gait", "gait = 'x' is not allowed", what="/cpg/gait command")
    assert len(log.lines) == 2 and "(4 rejections since the last line not logged)" in log.lines[1][1]
    assert rej.counts == {"gait": 6} and rej.total == 6


def test_different_rejections_are_logged_line_by_line_until_the_bucket_is_empty():
    rej, clock, log = make(1.0)
    for i in range(1000):
        rej.reject("gait", f"gait = 'x{i}' is not allowed")
    assert len(log.lines) == 20                  # the burst; the rest is counted
    clock.t += 1.0
    rej.reject("gait", "gait = 'y' is not allowed")
    assert len(log.lines) == 21 and "980 rejections" in log.lines[-1][1]
    assert len(rej._logged_at) <= 4 * 20 + 1      # bounded memory


def test_last_reason_and_report_flag_for_diagnostics():
    rej, clock, log = make(2.0)
    assert rej.diagnostic_values()["last_rejected"] == "none" and not rej.take_report()
    rej.reject("length", "joint_targets has 2 names but 1 positions", what="joint_targets", warning=True)
    clock.t += 0.5
    values = rej.diagnostic_values()
    assert values["last_rejected"] == "joint_targets" and values["rejected_length"] == 1
    assert values["last_rejection_reason"].startswith("joint_targets has 2 names")
    assert values["last_rejection_age_s"] == 0.5 and values["rejected_total"] == 1
    assert log.lines[0][0] == "warning"
    assert rej.take_report() and not rej.take_report()
