"""Real-time scheduling for a node's control loop, as ros2_control's controller_manager offers it.

On a machine that other processes load, the scheduler preempts a Python control loop for several milliseconds
at a time, and a 1 kHz joint_targets stream then has gaps of many control periods. SCHED_FIFO (POSIX real-time
scheduling) lets the node's threads run as soon as they are ready, ahead of every normally scheduled process.
The policy applies per thread, so every thread of the process gets it (rclpy's executor and the DDS threads
that carry the messages; threads they start later inherit it). The kernel caps real-time tasks at 95 % of each
CPU by default (/proc/sys/kernel/sched_rt_runtime_us), so a runaway loop cannot freeze the machine.

Permission: root, CAP_SYS_NICE, or an rtprio limit for the user (e.g. a file in /etc/security/limits.d with
``@realtime - rtprio 98`` and the user in group realtime). Without it the request fails with the reason and the
node runs on normal scheduling. No rclpy here.
"""
from __future__ import annotations

import os

MAX_PRIORITY = 99   # SCHED_FIFO priorities on Linux: 1 (lowest) .. 99


def set_fifo_priority(priority: int) -> str:
    """Put every thread of this process on SCHED_FIFO at `priority` (1..99); 0 changes nothing.

    Returns what is in force, for a log line and /diagnostics ("off", "SCHED_FIFO 50 (14 threads)").
    Raises OSError (PermissionError when not permitted) with the priority and the remedy in its text.
    """
    if priority == 0:
        return "off"
    if not 1 <= priority <= MAX_PRIORITY:
        raise ValueError(f"realtime priority {priority!r}: expected 0 (off) or 1..{MAX_PRIORITY}")
    param = os.sched_param(priority)
    threads = sorted(int(t) for t in os.listdir("/proc/self/task"))
    try:
        for tid in threads:
            try:
                os.sched_setscheduler(tid, os.SCHED_FIFO, param)
            except ProcessLookupError:   # a thread that ended meanwhile
                continue
    except PermissionError as exc:
        raise PermissionError(exc.errno, f"SCHED_FIFO {priority} not permitted ({exc.strerror}): needs root, "
                                         "CAP_SYS_NICE or an rtprio limit (/etc/security/limits.d: "
                                         f"'@realtime - rtprio {MAX_PRIORITY - 1}')") from exc
    return f"SCHED_FIFO {priority} ({len(threads)} threads)"
