"""Real-time scheduling for a node's control loop, as ros2_control's controller_manager offers it.

On a machine that other processes load, the scheduler preempts a Python control loop for several milliseconds
at a time, and a 1 kHz joint_targets stream then has gaps of many control periods. SCHED_FIFO (POSIX real-time
scheduling) lets the node's threads run as soon as they are ready, ahead of every normally scheduled process.
The policy applies per thread: the control loop's thread (cpg_node_kit.tick_thread) runs at the priority asked
for and every other thread of the process (rclpy's executor and the DDS threads that carry the messages; threads
they start later inherit it) one below, as ros2_control runs its update loop above the rest, so neither a
callback nor a DDS thread holds a CPU the loop is waiting for. The kernel caps real-time tasks at 95 % of each
CPU by default (/proc/sys/kernel/sched_rt_runtime_us), so a runaway loop cannot freeze the machine.

Permission: root, CAP_SYS_NICE, or an rtprio limit for the user (e.g. a file in /etc/security/limits.d with
``@realtime - rtprio 98`` and the user in group realtime). Without it the request fails with the reason and the
node runs on normal scheduling. No rclpy here.
"""
from __future__ import annotations

import os

from cpg_core.errors import CpgConfigError

MAX_PRIORITY = 99   # SCHED_FIFO priorities on Linux: 1 (lowest) .. 99


def set_fifo_priority(priority: int) -> str:
    """Put every thread of this process on SCHED_FIFO one below `priority` (1..99; at 1, at 1), the control
    loop's priority (`set_thread_fifo_priority` from its thread); 0 changes nothing.

    Returns what is in force, for a log line and /diagnostics ("off", "SCHED_FIFO 50 (14 threads at 49)").
    Raises OSError (PermissionError when not permitted) with the priority and the remedy in its text.
    """
    if priority == 0:
        return "off"
    if not 1 <= priority <= MAX_PRIORITY:
        raise ValueError(f"realtime priority {priority!r}: expected 0 (off) or 1..{MAX_PRIORITY}")
    others = max(1, priority - 1)
    param = os.sched_param(others)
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
    return f"SCHED_FIFO {priority} ({len(threads)} threads at {others})"


def set_thread_fifo_priority(priority: int) -> None:
    """The calling thread on SCHED_FIFO at `priority` (0: leave it as it is): the control loop's own."""
    if priority > 0:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))   # pid 0: the calling thread


def check_cpu(cpu: int, where: str = "cpu_affinity") -> int:
    """`cpu` if this process may run on it (or -1: any CPU); else CpgConfigError naming the CPUs allowed."""
    allowed = sorted(os.sched_getaffinity(0))
    if isinstance(cpu, bool) or not isinstance(cpu, int) or (cpu != -1 and cpu not in allowed):
        raise CpgConfigError(where, cpu, f"-1 (any CPU) or one of this process's CPUs {allowed}")
    return cpu


def pin_this_thread(cpu: int) -> None:
    """Keep the calling thread on `cpu` (one `check_cpu` passed; -1: leave it where the scheduler puts it), as
    ros2_control's ``cpu_affinity`` pins its update loop: a control loop on a core of its own (isolcpus) is not
    disturbed by other processes."""
    if cpu != -1:
        os.sched_setaffinity(0, {cpu})   # pid 0: the calling thread

