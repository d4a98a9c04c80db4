"""Counters of the simulator node and its /diagnostics status (one DiagnosticStatus)."""
from __future__ import annotations

from dataclasses import dataclass

from diagnostic_msgs.msg import DiagnosticStatus

from cpg_node_kit.diagnostics import OK, WARN, diagnostic_status
from cpg_node_kit.joint_targets import JointTargetContract
from cpg_node_kit.rejections import RejectionLog


@dataclass
class SimCounters:
    """What the node counts besides the contract; written by the executor and physics threads (int stores)."""
    targets_received: int = 0        # accepted joint_targets messages that named a known joint
    targets_applied: int = 0         # target vectors handed to the physics (a burst between steps counts once)
    resets: int = 0


def sim_status(name: str, hardware_id: str, counters: SimCounters, contract: JointTargetContract,
               rejections: RejectionLog, *, stale: bool, since_target_s: float | None,
               sim_time_s: float, dt: float, rtf_target: float, rtf_measured: float | None, lag_resets: int,
               receive_to_apply: dict[str, float], stamp_to_apply: dict[str, float],
               behind_below: float | None = None, rtf_sustained: float | None = None) -> DiagnosticStatus:
    """One DiagnosticStatus: WARN while the targets are stale (none yet, or none within the watchdog timeout), and
    on the wall clock (``behind_below`` set) while the real-time factor over the last window, ``rtf_sustained``,
    is below that."""
    if counters.targets_received == 0:
        level, message = WARN, "no joint_targets received yet: holding the start pose"
    elif stale:
        level, message = WARN, f"joint_targets stale ({since_target_s:.2f} s): holding the last targets"
    elif behind_below is not None and rtf_sustained is not None and rtf_sustained < behind_below:
        # the controller runs on the wall clock, so the robot sees a faster gait than commanded
        level, message = WARN, (f"simulation behind the wall clock: real_time_factor {rtf_sustained:.2f} "
                                f"(below {behind_below:g}); run sim_node with sim_time:=true and cpg_node with "
                                "use_sim_time:=true")
    else:
        level, message = OK, "following joint_targets"
    values = {
        "targets_received": counters.targets_received,
        "targets_applied": counters.targets_applied,
        "targets_stale": stale,
        "seconds_since_last_target": float("nan") if since_target_s is None else since_target_s,
        **rejections.diagnostic_values(),
        **contract.diagnostic_values(),
        "resets": counters.resets,
        "sim_time_s": sim_time_s,
        "physics_dt_s": dt,
        "real_time_factor_target": rtf_target,
        "real_time_factor": float("nan") if rtf_measured is None else rtf_measured,
        "real_time_factor_window": float("nan") if rtf_sustained is None else rtf_sustained,
        "lag_resets": lag_resets,
    }
    for prefix, stats in (("receive_to_apply", receive_to_apply), ("stamp_to_apply", stamp_to_apply)):
        for key in ("p50_ms", "p99_ms", "max_ms", "count"):
            if key in stats:
                values[f"{prefix}_{key}"] = stats[key] if key != "count" else int(stats[key])
    return diagnostic_status(name, hardware_id, level, message, values)
