"""cpg_node's publish loop and command latency over real DDS, next to a bare rclpy publisher in the same run.

For each rate (200, 500, 1000 Hz), measured by a subscriber in THIS process (cpg_node and the baseline are other
processes, started as `ros2 run` would):
- bare: benchmarks/ros_bare_publisher.py, the same tick loop publishing the same 12-joint JointState, nothing else;
- cpg: cpg_node with rate_hz set through its parameter service (one node for all rates).
Receipt times are the middleware's reception timestamps (rmw message info, system clock, one machine), so the
subscriber's own Python executor does not colour the numbers. Reported: achieved rate as received,
publish-interval jitter |interval - period| (p50/p99/max), one-way DDS latency (writer source timestamp ->
reception), and the command latency: from publishing a std_msgs/String gait command to the reception of the first
joint target that reflects it. "Reflects" is detected without any help from the node: every target is compared
with a cubic extrapolation of the four before it (over their header stamps, i.e. the node's integration times). A smooth
trajectory predicts itself with an error that scales as h^4 (h = the widest stamp spacing involved: ~1e-8 rad at
1 kHz), so the departure is divided by h^4; the first target whose scaled departure exceeds 10x the 90th
percentile seen in the 0.2 s before the command is the first one computed after the command took effect (checked
offline against LocomotionController: the first step after set_gait departs 60-900x above the floor).
Goals: rate >= 99.5 % of nominal; cpg p99 jitter <= 1.25x the bare publisher's; command latency p99 <=
2 control periods + the bare publisher's DDS latency p99 measured in the same run.

Usage: python benchmarks/bench_ros.py [--quick] [--json PATH] [--rates 200 500 1000]  (in scripts/in_workspace.sh)
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "scripts"), str(ROOT / "benchmarks")]   # the launcher; the benchmarks' helpers
import ros_bare_publisher  # noqa: E402
from node_parameters import node_defaults, ros_args  # noqa: E402
from results import bench_parser, write_json  # noqa: E402

RATES_HZ = (200.0, 500.0, 1000.0)
GOAL_RATE_FRACTION = 0.995
GOAL_JITTER_RATIO = 1.25
GOAL_LATENCY_PERIODS = 2.0
SETTLE_S = 0.6          # after a gait command: the 0.3 s transition plus margin before the next command
HISTORY_S = 0.2         # trajectory seen before a command, to set the detection threshold
DETECT_WINDOW_S = 0.3     # a command must show in the targets within this time
DETECT_FACTOR = 10.0
DETECT_PERCENTILE = 90.0   # of the pre-command departures: robust to a rare stall in the history


def _ms_stats(values_s) -> dict:
    a = np.asarray(values_s, dtype=float) * 1e3
    if a.size == 0:
        return {"n": 0, "p50_ms": float("nan"), "p99_ms": float("nan"), "max_ms": float("nan")}
    return {"n": int(a.size), "p50_ms": float(np.percentile(a, 50)), "p99_ms": float(np.percentile(a, 99)),
            "max_ms": float(a.max())}


class Recorder:
    """Every JointState of one topic, with the middleware's reception time (system clock, ns: taken when DDS
    received the sample, so this process's own executor delays do not count), the writer's source timestamp,
    the header stamp (integer ns: a float of epoch seconds keeps only ~0.2 us, too coarse for 1 kHz
    extrapolation) and the positions."""

    def __init__(self, node, topic: str) -> None:
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import JointState
        self.rows: list[tuple[int, int, int, tuple]] = []
        node.create_subscription(JointState, topic, self._on_msg,
                                 QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))

    def _on_msg(self, msg, info) -> None:
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        self.rows.append((info["received_timestamp"], info["source_timestamp"], stamp_ns, msg.position))

    def clear(self) -> None:
        self.rows = []


class Bench:
    def __init__(self) -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from std_msgs.msg import String
        rclpy.init()
        self.node = rclpy.create_node("bench_ros_probe")
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)
        self.cpg = Recorder(self.node, "/joint_targets")
        self.bare = Recorder(self.node, "/bare/joint_targets")
        self.gait_pub = self.node.create_publisher(String, "/cpg/gait", 10)
        self._String = String

    def spin_for(self, seconds: float) -> None:
        """A measurement window: spin and record for `seconds`."""
        end = time.monotonic() + seconds
        while (left := end - time.monotonic()) > 0:
            self.executor.spin_once(timeout_sec=min(left, 0.01))

    def spin_until(self, cond, timeout: float, what: str) -> None:
        end = time.monotonic() + timeout
        while not cond():
            if time.monotonic() > end:
                raise TimeoutError(f"bench_ros: timed out after {timeout} s waiting for {what}")
            self.executor.spin_once(timeout_sec=0.01)

    def set_rate(self, rate_hz: float) -> None:
        from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
        from rcl_interfaces.srv import SetParameters
        ros_args("cpg_node", rate_hz=rate_hz)       # the name is cpg_node's (KeyError after a rename)
        client = self.node.create_client(SetParameters, "/cpg_node/set_parameters")
        self.spin_until(lambda: client.wait_for_service(timeout_sec=0.0), 20, "cpg_node's parameter service")
        req = SetParameters.Request(parameters=[Parameter(name="rate_hz", value=ParameterValue(
            type=ParameterType.PARAMETER_DOUBLE, double_value=rate_hz))])
        future = client.call_async(req)
        self.spin_until(future.done, 10, "rate_hz set")
        result = future.result().results[0]
        if not result.successful:
            raise RuntimeError(f"cpg_node refused rate_hz {rate_hz}: {result.reason}")
        self.node.destroy_client(client)

    def stream(self, rec: Recorder, rate_hz: float, seconds: float) -> dict:
        rec.clear()
        self.spin_for(seconds)
        rows = np.array([r[:3] for r in rec.rows], dtype=np.int64)
        recv_s = (rows[:, 0] - rows[0, 0]) * 1e-9
        intervals = np.diff(recv_s)
        achieved = (len(recv_s) - 1) / recv_s[-1] if len(recv_s) > 1 else 0.0
        return {"messages": len(rows), "achieved_hz": float(achieved), "achieved_fraction": float(achieved / rate_hz),
                "jitter": _ms_stats(np.abs(intervals - 1.0 / rate_hz)),
                "dds_latency": _ms_stats((rows[:, 0] - rows[:, 1]) * 1e-9),       # writer -> reader
                "stamp_to_receipt": _ms_stats((rows[:, 0] - rows[:, 2]) * 1e-9)}  # + the node's own tick work

    def command_latency(self, commands: int) -> dict:
        latencies, misses = [], 0
        gaits = ("trot", "walk")
        for k in range(commands):
            self.spin_for(SETTLE_S - HISTORY_S)
            self.cpg.clear()
            self.spin_for(HISTORY_S)
            history = len(self.cpg.rows)
            t_pub_ns = time.time_ns()
            self.gait_pub.publish(self._String(data=gaits[k % 2]))
            self.spin_for(DETECT_WINDOW_S)
            rows = list(self.cpg.rows)
            residuals = _extrapolation_residuals(rows[:history])
            if residuals.size < 10:
                misses += 1
                continue
            threshold = DETECT_FACTOR * float(np.percentile(residuals, DETECT_PERCENTILE))
            found = next((rows[i][0] - t_pub_ns for i in range(max(history, 4), len(rows))
                          if rows[i][0] > t_pub_ns and _residual(rows[i - 4:i], rows[i]) > threshold), None)
            if found is None:
                misses += 1
            else:
                latencies.append(found * 1e-9)
        return {**_ms_stats(latencies), "missed": misses}


def _residual(before: list, row: tuple) -> float:
    """Departure of `row` from the cubic through the four rows `before` (over header stamps), divided by h^4."""
    t = np.array([r[2] - row[2] for r in before], dtype=float) * 1e-9
    x = np.array([r[3] for r in before])
    # Lagrange extrapolation to t = 0.
    w = np.array([np.prod([-t[m] / (t[j] - t[m]) for m in range(4) if m != j]) for j in range(4)])
    h = float(np.max(np.diff(np.append(t, 0.0))))
    return float(np.max(np.abs(w @ x - np.asarray(row[3])))) / h ** 4


def _extrapolation_residuals(rows: list) -> np.ndarray:
    return np.array([_residual(rows[i - 4:i], rows[i]) for i in range(4, len(rows))])


def run(rates: tuple[float, ...], seconds: float, commands: int) -> dict:
    from graph_processes import NodeProcess

    from cpg_core.profile import load_robot_profile
    bench = Bench()
    results = {}
    # raw targets: the detector extrapolates a smooth trajectory, and slew-limited targets have kinks where the
    # limit starts and ends (cpg_core.limits)
    cpg = NodeProcess("cpg_ros", "cpg_node", ros_args("cpg_node", rate_hz=rates[0], limit_joint_velocity=False))
    try:
        joints = len(load_robot_profile(node_defaults("cpg_node")["profile"]).joint_names)
        cpg.wait_for_line(f"publishing {joints} joint targets", timeout=30)
        bench.spin_until(lambda: len(bench.cpg.rows) > 10 and bench.gait_pub.get_subscription_count() > 0, 20,
                         "cpg_node's targets and gait subscription")
        for rate in rates:
            bare = ros_bare_publisher.start(rate)
            try:
                bench.bare.clear()
                bench.spin_until(lambda: len(bench.bare.rows) > 10, 20, "the bare publisher's messages")
                bench.spin_for(0.5)
                bare_stats = bench.stream(bench.bare, rate, seconds)
            finally:
                ros_bare_publisher.stop(bare)
            bench.set_rate(rate)
            bench.spin_for(0.5)
            cpg_stats = bench.stream(bench.cpg, rate, seconds)
            latency = bench.command_latency(commands)
            limit_ms = GOAL_LATENCY_PERIODS * 1e3 / rate + bare_stats["dds_latency"]["p99_ms"]
            ratio = cpg_stats["jitter"]["p99_ms"] / bare_stats["jitter"]["p99_ms"]
            results[f"{rate:g}"] = {
                "rate_hz": rate, "bare": bare_stats, "cpg": cpg_stats, "jitter_p99_ratio": float(ratio),
                "command_latency": latency, "command_latency_limit_ms": limit_ms,
                "goals": {"rate": bool(cpg_stats["achieved_fraction"] >= GOAL_RATE_FRACTION),
                          "jitter": bool(ratio <= GOAL_JITTER_RATIO),
                          "command_latency": bool(latency["n"] > 0 and latency["missed"] == 0
                                                  and latency["p99_ms"] <= limit_ms)}}
            print(f"  measured {rate:g} Hz", flush=True)
    finally:
        cpg.interrupt()
        bench.node.destroy_node()
        import rclpy
        rclpy.try_shutdown()
    return results


def print_table(results: dict) -> None:
    head = (f"{'rate':>6} {'who':>4} {'achieved':>14} {'jitter p50/p99/max ms':>24} {'p99 x':>6} "
            f"{'DDS p50/p99 ms':>15} {'cmd p50/p99/max ms':>22} {'limit':>7}  goals")
    print(head)
    print("-" * len(head))
    for r in results.values():
        for who in ("bare", "cpg"):
            s = r[who]
            j = s["jitter"]
            line = (f"{r['rate_hz']:>6g} {who:>4} {s['achieved_hz']:>8.1f} {100 * s['achieved_fraction']:>5.1f}%"
                    f" {j['p50_ms']:>8.3f}/{j['p99_ms']:.3f}/{j['max_ms']:.2f}"
                    f" {'' if who == 'bare' else format(r['jitter_p99_ratio'], '.2f'):>6}"
                    f" {s['dds_latency']['p50_ms']:>7.3f}/{s['dds_latency']['p99_ms']:.3f}")
            if who == "cpg":
                c = r["command_latency"]
                goals = " ".join(f"{k}:{'ok' if v else 'MISS'}" for k, v in r["goals"].items())
                missed = f" ({c['missed']} missed)" if c["missed"] else ""
                line += (f" {c['p50_ms']:>8.2f}/{c['p99_ms']:.2f}/{c['max_ms']:.2f}{missed}"
                         f" {r['command_latency_limit_ms']:>7.2f}  {goals}")
            print(line)


def main(argv: list[str] | None = None) -> int:
    parser = bench_parser(__doc__, "a smoke check: the first rate only, 1 s per publisher and 2 commands "
                                   "(instead of 20 s and 40 per rate)",
                          json_default=ROOT / "bench_results" / "ros.json")
    parser.add_argument("--rates", type=float, nargs="*", default=None, help=f"Hz (default {RATES_HZ})")
    args = parser.parse_args(argv)
    seconds, commands = (1.0, 2) if args.quick else (20.0, 40)
    rates = args.rates or (list(RATES_HZ[:1]) if args.quick else list(RATES_HZ))
    print(f"bench_ros: {seconds:g} s per rate and publisher, {commands} gait commands per rate "
          f"(ROS_DOMAIN_ID={os.environ.get('ROS_DOMAIN_ID')})", flush=True)
    results = run(tuple(rates), seconds, commands)
    print_table(results)
    write_json(args.json, {"benchmark": "ros", "quick": args.quick, "seconds_per_rate": seconds,
                           "commands_per_rate": commands, "results": results})
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
