"""Soak: the whole graph for 10 minutes at the default rates (cpg_node at 1 kHz), commanded every few seconds.

One graph: cpg_node (rate_hz 1000) -> joint_targets -> sim_node AND aibo_node -> mock_urbi_server, plus the
same-run baseline benchmarks/ros_bare_publisher.py at 1000 Hz on bare/joint_targets. Every `--command-period`
seconds a gait, frequency or amplitude command goes to cpg_node (topics, in turn). Sampled once a second for
every process: resident memory (VmRSS) and open file descriptors (/proc/<pid>/fd). A subscriber here records
the writer's DDS source timestamp (taken when the publisher published) of every joint_targets and bare
message: a gap between consecutive ones is a stretch in which the publisher did not publish (or its messages
were lost on the way: the message counts show that).

Goals: RSS and fd growth < 1 % from the end of the warm-up to the end (median of the first and the last 10
samples); no gap in joint_targets longer than 5 control periods (5 ms) that the bare publisher does not also
show at the same time (an overlapping bare gap > 5 ms: the machine, not the node, stalled).

What the recorder missed is told apart from what the publishers did not publish by the writer's DDS publication
sequence number: a gap counts only between two messages with consecutive numbers (nothing was published in
between); a stretch after which the number jumps was not observed (the recorder, one process on a loaded
machine, lost messages there) and is reported as such, with each stream's published and received counts.
The recorder takes the serialized messages (raw) and keeps only their info.

Scheduling (`--realtime-priority P`, default 50, ros2_control's default thread priority; 0 with --quick):
cpg_node runs with its parameter realtime_priority:=P and the bare publisher with the same priority, so both
publishers are scheduled alike; the recorder runs at P - 10 (below the publishers it measures, above every
normal process). sim_node, aibo_node and the mock run on normal scheduling. `--realtime-priority 0` runs
everything on normal scheduling (as a user without real-time permission would).

Scheduling in the node: cpg_node's tick thread (and the bare publisher's) runs at P and every other thread of
the process at P - 1 (cpg_node_kit.realtime), so neither the executor nor a DDS thread holds a CPU a tick waits
for. (This VM's DAMON reclaim drops cold file pages, so a tick may wait for one to be read back: one 102 ms gap
with both CPUs idle. Locking memory, all of it or only the code's read-only mappings, made gaps more frequent,
and a locked bare publisher still had a 100 ms gap: see the README.)

What else limits the loops, found with sched_switch traces (tracefs) on this 2-core VM, kernel 7.3:
- The fair server (Linux >= 6.12; replaces real-time throttling): when real-time tasks leave the normal tasks of
  a CPU no time, the kernel runs those for up to 50 ms a second anyway, preempting real-time threads in 3-4 ms
  slices (one tick thread was held 48 ms). This recorder once took 70 % of a CPU on real-time scheduling (an
  executor callback per message), which with the two publishers left sim_node ~5 % of the machine: cpg_node's
  tick, on a CPU 0.6 ms of every 1 ms against the bare publisher's 0.1 ms, was hit six times as often. The
  recorder now drains both streams in batches (below) and takes ~5 % of a CPU.
- Pinning (`--cpu N`: both ticks on CPU N, cpg_node's cpu_affinity, the bare publisher's --cpu; default -1,
  any CPU) keeps a preempted loop from moving to the other CPU, so it is for a CPU kept free of other work
  (isolcpus), as ros2_control says of its cpu_affinity; here, on a shared CPU, it did not remove the gaps
  (90 s runs with the old recorder: 19 and 183 gaps in the two streams pinned, 175 and 59 not).
Each CPU's steal time (/proc/stat: time the hypervisor ran something else) is reported for the run.

Usage: python benchmarks/bench_soak.py [--quick] [--duration S] [--realtime-priority P] [--cpu N] [--json PATH]
(in scripts/in_workspace.sh)
"""
from __future__ import annotations

import os
import re
import signal
import sys
import time
from array import array
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from node_parameters import ros_args  # noqa: E402
from results import bench_parser, write_json  # noqa: E402

RATE_HZ = 1000.0
GAP_PERIODS = 5.0
GOAL_GROWTH = 0.01
COMMANDS = [("gait", "trot"), ("frequency", 2.5), ("amplitude", 0.8), ("gait", "pace"), ("frequency", 1.5),
            ("amplitude", 1.2), ("gait", "bound"), ("frequency", 2.0), ("amplitude", 1.0), ("gait", "walk")]


def proc_sample(pid: int) -> tuple[int, int]:
    """(RSS kB, open fds) of a process."""
    with open(f"/proc/{pid}/status") as f:
        rss = next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))
    return rss, len(os.listdir(f"/proc/{pid}/fd"))


def growth(samples: list[int], warmup: int) -> dict:
    """Growth from the end of the warm-up to the end: medians of the first and the last 10 samples."""
    after = samples[warmup:]
    if len(after) < 4:
        return {"start": None, "end": None, "growth": None}
    k = min(10, len(after) // 2)
    start, end = float(np.median(after[:k])), float(np.median(after[-k:]))
    return {"start": start, "end": end, "growth": (end - start) / start if start else None,
            "max": max(after)}


def _times_and_steps(stamps_ns: array, seqs: array) -> tuple[np.ndarray, np.ndarray]:
    """Publish times (s) in arrival order and the sequence-number step to each from the one before."""
    t = np.frombuffer(stamps_ns, dtype=np.int64).astype(float) * 1e-9 if len(stamps_ns) else np.zeros(0)
    n = np.frombuffer(seqs, dtype=np.int64) if len(seqs) else np.zeros(0, dtype=np.int64)
    return t, np.diff(n)


def gaps(stamps_ns: array, seqs: array, limit_s: float) -> list[tuple[float, float]]:
    """(start, end) in s of every interval longer than limit_s between two messages published one after the
    other (consecutive sequence numbers): the publisher published nothing in it."""
    t, step = _times_and_steps(stamps_ns, seqs)
    if t.size < 2:
        return []
    return [(float(t[i]), float(t[i + 1])) for i in np.nonzero((np.diff(t) > limit_s) & (step == 1))[0]]


def unobserved(stamps_ns: array, seqs: array) -> list[tuple[float, float]]:
    """(start, end) in s of every interval after which messages are missing (the sequence number jumps)."""
    t, step = _times_and_steps(stamps_ns, seqs)
    if t.size < 2:
        return []
    return [(float(t[i]), float(t[i + 1])) for i in np.nonzero(step > 1)[0]]


def stream_counts(stamps_ns: array, seqs: array) -> dict:
    """Published (by sequence number) and received messages, the publish rate and the unobserved time share."""
    t, step = _times_and_steps(stamps_ns, seqs)
    if t.size < 2:
        return {"received": int(t.size), "published": int(t.size), "received_share": None,
                "publish_rate_hz": None, "unobserved_time_share": None}
    n = np.frombuffer(seqs, dtype=np.int64)
    published, span = int(n[-1] - n[0] + 1), float(t[-1] - t[0])
    hidden = float(np.sum(np.diff(t)[step > 1]))
    return {"received": int(t.size), "published": published, "received_share": t.size / published,
            "publish_rate_hz": (published - 1) / span if span > 0 else None,
            "unobserved_time_share": hidden / span if span > 0 else None}


def _overlaps(g: tuple[float, float], spans: list) -> bool:
    return any(b0 < g[1] and g[0] < b1 for b0, b1 in spans)


def unexplained(cpg_gaps: list, bare_gaps: list) -> list:
    """cpg gaps that no bare gap overlaps."""
    return [g for g in cpg_gaps if not _overlaps(g, bare_gaps)]


def containing(gap_list: list, times_s: list[float], slack_s: float = 0.0) -> int:
    """How many gaps hold one of the times (within slack_s of their ends): what the node was doing then."""
    t = np.asarray(times_s, dtype=float)
    return sum(bool(np.any((t >= a - slack_s) & (t <= b + slack_s))) for a, b in gap_list)


class Graph:
    """The processes of the soak, started as `ros2 run` would."""

    def __init__(self, realtime_priority: int, cpu: int) -> None:
        import ros_bare_publisher
        from graph_processes import NodeProcess
        self.mock = NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", "0"])
        self.cpg = self.sim = self.aibo = self.bare_proc = None
        try:
            line = self.mock.wait_for_line("listening on", 20)
            port = int(re.search(r"127\.0\.0\.1:(\d+)", line).group(1))
            self.cpg = NodeProcess("cpg_ros", "cpg_node", ros_args("cpg_node", rate_hz=RATE_HZ,
                                                                   realtime_priority=realtime_priority,
                                                                   cpu_affinity=cpu))
            self.sim = NodeProcess("sim_bridge", "sim_node")
            self.aibo = NodeProcess("aibo_bridge", "aibo_node", ros_args("aibo_node", port=port))
            self.bare_proc = ros_bare_publisher.start(RATE_HZ, realtime_priority=realtime_priority, cpu=cpu)
            self.cpg.wait_for_line("publishing 12 joint targets", 30)
            self.sim.wait_for_line("sim_node ready", 60)
            self.aibo.wait_for_line("connected to", 30)
        except BaseException:
            self.stop()
            raise

    def pids(self) -> dict[str, int]:
        return {"cpg_node": self.cpg.proc.pid, "sim_node": self.sim.proc.pid, "aibo_node": self.aibo.proc.pid,
                "mock_urbi_server": self.mock.proc.pid, "bare_publisher": self.bare_proc.pid}

    def stop(self) -> dict[str, int]:
        codes = {}
        for name, node in (("cpg_node", self.cpg), ("sim_node", self.sim), ("aibo_node", self.aibo),
                           ("mock_urbi_server", self.mock)):
            if node is None:
                continue
            try:
                codes[name] = node.interrupt(20)
            except Exception:   # noqa: BLE001 - a stop that hangs is reported as such
                codes[name] = None
            node.kill()
        if self.bare_proc is not None:
            os.killpg(self.bare_proc.pid, signal.SIGINT)
            codes["bare_publisher"] = self.bare_proc.wait(10)
        return codes


def steal_ms() -> dict[str, float]:
    """Each CPU's steal time so far (/proc/stat, in USER_HZ ticks of 10 ms): time the hypervisor ran others."""
    out = {}
    with open("/proc/stat") as f:
        for line in f:
            fields = line.split()
            if re.fullmatch(r"cpu\d+", fields[0]) and len(fields) > 8:
                out[fields[0]] = int(fields[8]) * 1000.0 / os.sysconf("SC_CLK_TCK")
    return out


def run(duration_s: float, warmup_s: float, command_period_s: float, realtime_priority: int = 0,
        cpu: int = -1) -> dict:
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64, String

    from cpg_node_kit.polled_inputs import PolledInputs
    from cpg_node_kit.realtime import set_fifo_priority

    graph = Graph(realtime_priority, cpu)
    rclpy.init()
    node = rclpy.create_node("bench_soak")
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    received = {"cpg": array("q"), "bare": array("q")}
    sequence = {"cpg": array("q"), "bare": array("q")}

    # The two 1 kHz streams are taken in batches, about 100 times a second, from subscriptions no executor waits
    # on (cpg_node_kit.polled_inputs, as cpg_node reads its sensors): an executor callback per message costs
    # ~0.35 ms of Python, and 2,000 of them a second on real-time scheduling left the normally scheduled nodes so
    # little CPU that the kernel's fair server preempted the publishers to run them (module docstring).
    streams = PolledInputs(node)
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)

    def record(key: str):
        stamps, seqs = received[key], sequence[key]

        def on_message(_serialized: bytes, info: dict) -> None:
            stamps.append(info["source_timestamp"])
            seqs.append(info["publication_sequence_number"])
        return on_message

    for key, topic in (("cpg", "joint_targets"), ("bare", "bare/joint_targets")):
        streams.subscribe(JointState, topic, record(key), qos, raw=True, with_info=True)
    # cpg_node's other work, to tell what it was doing in a gap: its /diagnostics publishes and our commands
    diagnostics_ns, commands_ns = array("q"), array("q")
    node.create_subscription(DiagnosticArray, "/diagnostics",
                             lambda _m, info: diagnostics_ns.append(info["source_timestamp"]), 10, raw=True)
    recorder_scheduling = set_fifo_priority(max(realtime_priority - 10, 1) if realtime_priority else 0)
    pubs = {"gait": node.create_publisher(String, "cpg/gait", 10),
            "frequency": node.create_publisher(Float64, "cpg/frequency", 10),
            "amplitude": node.create_publisher(Float64, "cpg/amplitude", 10)}
    pids = graph.pids()
    samples: dict[str, dict[str, list[int]]] = {n: {"rss_kb": [], "fds": []} for n in pids}
    commands_sent = 0
    steal_start = steal_ms()
    try:
        start = time.monotonic()
        next_sample = next_command = start
        while (now := time.monotonic()) < start + duration_s:
            if now >= next_sample:
                next_sample += 1.0
                for name, pid in pids.items():
                    rss, fds = proc_sample(pid)
                    samples[name]["rss_kb"].append(rss)
                    samples[name]["fds"].append(fds)
            if now >= next_command:
                next_command += command_period_s
                kind, value = COMMANDS[commands_sent % len(COMMANDS)]
                pubs[kind].publish(String(data=value) if kind == "gait" else Float64(data=float(value)))
                commands_ns.append(time.time_ns())   # the same clock as DDS source timestamps
                commands_sent += 1
            executor.spin_once(timeout_sec=0.01)
            streams.poll()
        streams.poll()
        alive = {name: os.path.exists(f"/proc/{pid}") for name, pid in pids.items()}
        steal_end = steal_ms()
    finally:
        codes = graph.stop()
        streams.destroy()
        node.destroy_node()
        rclpy.try_shutdown()
    warmup = int(warmup_s)
    limit = GAP_PERIODS / RATE_HZ
    cpg_gaps, bare_gaps = (gaps(received[k], sequence[k], limit) for k in ("cpg", "bare"))
    bare_unseen = unobserved(received["bare"], sequence["bare"])
    not_in_bare = unexplained(cpg_gaps, bare_gaps)
    # a cpg gap beside a stretch of the bare stream the recorder did not see can be told neither way
    bad = [g for g in not_in_bare if not _overlaps(g, bare_unseen)]
    undecided = [g for g in not_in_bare if _overlaps(g, bare_unseen)]
    procs = {name: {"rss": growth(s["rss_kb"], warmup), "fds": growth(s["fds"], warmup)}
             for name, s in samples.items()}
    worst_rss = max((p["rss"]["growth"] or 0.0) for p in procs.values())
    worst_fds = max((p["fds"]["growth"] or 0.0) for p in procs.values())
    return {
        "benchmark": "soak", "duration_s": duration_s, "warmup_s": warmup_s, "rate_hz": RATE_HZ,
        "realtime_priority": realtime_priority, "recorder_scheduling": recorder_scheduling, "publishers_cpu": cpu,
        "steal_ms": {c: steal_end[c] - steal_start.get(c, 0.0) for c in steal_end},
        "commands_sent": commands_sent,
        "processes": procs, "exit_codes": codes, "alive_at_end": alive,
        "messages": {k: len(v) for k, v in received.items()},
        "streams": {k: stream_counts(received[k], sequence[k]) for k in received},
        "cpg_gaps_undecided": len(undecided),
        "messages_expected": int(duration_s * RATE_HZ),
        "gap_limit_ms": limit * 1e3,
        "cpg_gaps": len(cpg_gaps), "bare_gaps": len(bare_gaps), "cpg_gaps_not_in_bare": len(bad),
        "cpg_gaps_not_in_bare_ms": [round((b - a) * 1e3, 2) for a, b in bad[:50]],
        "cpg_gaps_not_in_bare_holding": {
            "diagnostics_publish": containing(bad, [t * 1e-9 for t in diagnostics_ns]),
            "command_within_5ms": containing(bad, [t * 1e-9 for t in commands_ns], slack_s=0.005)},
        "cpg_gap_max_ms": max(((b - a) * 1e3 for a, b in cpg_gaps), default=0.0),
        "bare_gap_max_ms": max(((b - a) * 1e3 for a, b in bare_gaps), default=0.0),
        "goals": {"rss_growth_below_1pct": worst_rss < GOAL_GROWTH, "fd_growth_below_1pct": worst_fds < GOAL_GROWTH,
                  "no_gap_the_bare_publisher_does_not_show": not bad and not undecided,
                  "every_process_alive_and_exit_0": all(alive.values()) and all(c == 0 for c in codes.values())},
    }


def table(r: dict) -> str:
    rows = ["| process | RSS start → end MB | RSS growth | fds start → end | fd growth | exit |",
            "|---|---|---|---|---|---|"]
    for name, p in r["processes"].items():
        rss, fds = p["rss"], p["fds"]
        fmt = lambda g: "-" if g is None else f"{g * 100:+.2f} %"   # noqa: E731
        rows.append(f"| {name} | {rss['start'] / 1024:.1f} → {rss['end'] / 1024:.1f} | {fmt(rss['growth'])} | "
                    f"{fds['start']:.0f} → {fds['end']:.0f} | {fmt(fds['growth'])} | {r['exit_codes'].get(name)} |"
                    if rss["start"] else f"| {name} | - | - | - | - | {r['exit_codes'].get(name)} |")
    rows.append("")
    rows.append("| stream | published | received | publish rate Hz | time not observed | gaps > limit (max ms) |")
    rows.append("|---|---|---|---|---|---|")
    pct = lambda x: "-" if x is None else f"{x * 100:.1f} %"   # noqa: E731
    for key, label, n_gaps, worst in (("cpg", "joint_targets (cpg_node)", r["cpg_gaps"], r["cpg_gap_max_ms"]),
                                      ("bare", "bare/joint_targets", r["bare_gaps"], r["bare_gap_max_ms"])):
        st = r["streams"][key]
        rate = "-" if st["publish_rate_hz"] is None else f"{st['publish_rate_hz']:.1f}"
        rows.append(f"| {label} | {st['published']} | {st['received']} ({pct(st['received_share'])}) | {rate} | "
                    f"{pct(st['unobserved_time_share'])} | {n_gaps} ({worst:.1f}) |")
    rows.append("")
    rows.append(f"expected ~{r['messages_expected']} messages a stream; gap limit {r['gap_limit_ms']:.0f} ms "
                f"(between messages with consecutive sequence numbers). cpg gaps the bare publisher does not show: "
                f"{r['cpg_gaps_not_in_bare']} {r['cpg_gaps_not_in_bare_ms'][:10]}; beside a stretch of the bare "
                f"stream the recorder missed (undecided): {r['cpg_gaps_undecided']}; of those not in the bare "
                f"stream, holding a /diagnostics publish: {r['cpg_gaps_not_in_bare_holding']['diagnostics_publish']}"
                f", within 5 ms of a command: {r['cpg_gaps_not_in_bare_holding']['command_within_5ms']}")
    rows.append(f"scheduling: both publishers realtime_priority {r['realtime_priority']} (0: normal), their ticks on "
                f"{'any CPU' if r['publishers_cpu'] == -1 else 'CPU ' + str(r['publishers_cpu'])}, recorder "
                f"{r['recorder_scheduling']}; steal time in the run: "
                + ", ".join(f"{c} {ms:.0f} ms" for c, ms in r["steal_ms"].items()))
    rows.append(f"{r['commands_sent']} commands in {r['duration_s']:.0f} s; goals: " +
                ", ".join(f"{k} {'met' if v else 'NOT met'}" for k, v in r["goals"].items()))
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    parser = bench_parser(__doc__, "8 s with 3 s of warm-up (a smoke check)")
    parser.add_argument("--duration", type=float, default=600.0, help="s of soak")
    parser.add_argument("--warmup", type=float, default=60.0, help="s excluded from the growth figures")
    parser.add_argument("--command-period", type=float, default=3.0, help="s between commands")
    parser.add_argument("--realtime-priority", type=int, default=None,
                        help="SCHED_FIFO priority of both publishers (the recorder 10 below); 0: normal scheduling; "
                             "default 50, and 0 with --quick (a smoke check must not starve the machine's other "
                             "jobs, e.g. the test suite's second worker)")
    parser.add_argument("--cpu", type=int, default=-1,
                        help="the CPU both publishers' ticks stay on (a CPU kept free of other work); -1: any")
    args = parser.parse_args(argv)
    duration, warmup = (8.0, 3.0) if args.quick else (args.duration, args.warmup)
    priority = args.realtime_priority if args.realtime_priority is not None else (0 if args.quick else 50)
    result = {**run(duration, warmup, args.command_period, priority, args.cpu), "quick": args.quick}
    print(table(result))
    write_json(args.json, result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
