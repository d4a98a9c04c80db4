"""End-to-end joint-target latency into the simulator: published in one process -> applied in sim_node.

"Applied" = sim_node handed the targets to the physics engine (AiboSim.set_targets) right before the physics step
that first uses them. sim_node (with debug_latency:=true) publishes, per applied target message,
[stamp_to_apply_s, receive_to_apply_s, sim_time_s] on /sim_node/apply_latency; stamps are system time, one machine.

Scenarios (each in the same invocation, so the numbers compare):
- stamped_publisher: this benchmark process publishes joint_targets at 200 Hz, stamping each message right before
  publish: stamp->applied is publish->applied (DDS + sim_node's executor + waiting for the next 1 kHz step).
- cpg_node: cpg_node (another process, trotting with the simulator's walking mapping) publishes at its default
  rate; its stamp is taken at the start of its timer callback, so stamp->applied also includes the CPG's own
  computation.
Reported per scenario: stamp->applied, receive->applied (the simulator's own share: waiting for the next step) and
their difference (transport + executor). Goal: stamp->applied p99 <= 2 ms with the stamped publisher.
Baseline, same run: benchmarks/ros_bare_publisher.py (another process) publishing the same JointState at 200 Hz,
stamped right before publish, received in THIS process: stamp -> subscriber callback is DDS plus one Python
executor, the floor under stamp->applied before any simulator work.
Also the simulated-time speed: sim seconds per wall second on /clock with sim_time:=true, unpaced
(real_time_factor:=0) and asked for 2x with cpg_node on use_sim_time driving it (not with --quick).

Usage: python benchmarks/bench_sim_ros.py [--quick] [--json PATH]   (inside scripts/in_workspace.sh)
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "scripts"), str(ROOT / "benchmarks")]   # the launcher; the benchmarks' helpers
import ros_bare_publisher  # noqa: E402
from node_parameters import node_defaults, ros_args  # noqa: E402
from results import bench_parser, write_json  # noqa: E402

GOAL_P99_MS = 2.0
RATE_HZ = 200.0


def _stats(values_s: np.ndarray) -> dict[str, float]:
    a = np.asarray(values_s, dtype=float) * 1e3
    a = a[np.isfinite(a)]
    if a.size == 0:
        return {"n": 0}
    return {"n": int(a.size), "p50_ms": float(np.percentile(a, 50)), "p99_ms": float(np.percentile(a, 99)),
            "max_ms": float(a.max()), "mean_ms": float(a.mean())}


def _collect(probe, samples: list, seconds: float, publish=None) -> None:
    """Spin the probe for `seconds` (a measurement window), calling publish() every 1/RATE_HZ if given."""
    period = 1.0 / RATE_HZ
    end = time.monotonic() + seconds
    next_pub = time.monotonic()
    while (now := time.monotonic()) < end:
        if publish is not None and now >= next_pub:
            publish()
            next_pub += period
            if next_pub < now:               # we fell behind: don't burst
                next_pub = now + period
        wait = min(end - now, (next_pub - now) if publish is not None else 0.05)
        probe.executor.spin_once(timeout_sec=max(0.0, wait))


def run(seconds: float, quick: bool = False) -> dict:
    import rclpy
    from graph_processes import NodeProcess
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64MultiArray

    sys.path.insert(0, str(ROOT / "tests"))
    from support.rosgraph import Probe

    from sim_bridge.physics import AiboSim

    params = node_defaults("sim_node")
    with AiboSim(profile=params["profile"], config=params["physics_config"]) as model:   # sim_node's robot
        names, stand = list(model.joint_names), model.stand_pose()
    results: dict[str, dict] = {}
    probe = Probe("bench_sim_ros")
    results["bare_publisher"] = _bare_baseline(probe, seconds)
    with NodeProcess("sim_bridge", "sim_node", ros_args("sim_node", debug_latency=True)) as sim:
        sim.wait_for_line("sim_node ready", timeout=30)
        samples: list[tuple[float, float]] = []
        probe.node.create_subscription(Float64MultiArray, "/sim_node/apply_latency",
                                       lambda m: samples.append((m.data[0], m.data[1])), 1000)
        pub = probe.node.create_publisher(JointState, "joint_targets", 10)
        probe.spin_until(lambda: pub.get_subscription_count() > 0, 20, "sim_node subscribed to joint_targets")
        msg = JointState(name=names)
        t0 = time.monotonic()

        def publish() -> None:
            phase = 2 * math.pi * 1.0 * (time.monotonic() - t0)
            msg.position = (stand + 0.1 * math.sin(phase)).tolist()
            msg.header.stamp = probe.node.get_clock().now().to_msg()   # stamped right before publish
            pub.publish(msg)

        deadline = time.monotonic() + 20
        while len(samples) <= 10:                     # warm-up: discovery of /sim_node/apply_latency
            if time.monotonic() > deadline:
                raise TimeoutError("no apply_latency samples from sim_node within 20 s")
            _collect(probe, samples, 0.2, publish)
        samples.clear()
        _collect(probe, samples, seconds, publish)
        results["stamped_publisher"] = _summarise(samples, seconds)
        probe.node.destroy_publisher(pub)

        with NodeProcess("cpg_ros", "cpg_node", _cpg_args()) as cpg:
            cpg.wait_for_line("publishing", timeout=30)
            probe.spin_until(lambda: len(samples) > 10, 20, "apply_latency samples from cpg_node's targets")
            samples.clear()
            _collect(probe, samples, seconds)
            results["cpg_node"] = _summarise(samples, seconds)
    cases = {"unpaced": (0.0, False), "asked_2x_with_cpg_node": (2.0, True)}
    if quick:   # two more node start-ups are most of a smoke check's time: only their arguments are checked
        for factor, with_cpg in cases.values():
            _sim_speed_args(factor, with_cpg)
        cases = {}
    results["sim_time_speed"] = {case: _sim_speed(probe, seconds, *args) for case, args in cases.items()}
    probe.close()
    rclpy.try_shutdown()
    return results


def _bare_baseline(probe, seconds: float) -> dict:
    """stamp -> callback of ros_bare_publisher's messages, received by the probe (a bare DDS hop)."""
    from sensor_msgs.msg import JointState
    delays: list[float] = []

    def on_msg(msg: JointState) -> None:
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        delays.append((time.time_ns() - stamp_ns) * 1e-9)
    sub = probe.node.create_subscription(JointState, "bare/joint_targets", on_msg, 10)
    bare = ros_bare_publisher.start(RATE_HZ)
    try:
        probe.spin_until(lambda: len(delays) > 10, 20, "the bare publisher's messages")
        delays.clear()
        _collect(probe, [], seconds)
    finally:
        ros_bare_publisher.stop(bare)
        probe.node.destroy_subscription(sub)
    return {"messages": len(delays), "window_s": seconds, "stamp_to_receive": _stats(np.array(delays))}


def _sim_speed(probe, seconds: float, real_time_factor: float, with_cpg: bool) -> dict:
    """Sim seconds per wall second seen on /clock over a window."""
    from contextlib import ExitStack

    from graph_processes import NodeProcess
    from rosgraph_msgs.msg import Clock

    clocks: list[tuple[float, float]] = []
    sub = probe.node.create_subscription(Clock, "/clock", lambda m: clocks.append(
        (time.monotonic(), m.clock.sec + 1e-9 * m.clock.nanosec)), 100)
    sim_args, cpg_args = _sim_speed_args(real_time_factor, with_cpg)
    with ExitStack() as stack:
        sim = stack.enter_context(NodeProcess("sim_bridge", "sim_node", sim_args))
        sim.wait_for_line("sim_node ready", timeout=30)
        if cpg_args is not None:
            cpg = stack.enter_context(NodeProcess("cpg_ros", "cpg_node", cpg_args))
            cpg.wait_for_line("publishing", timeout=30)
        probe.spin_until(lambda: len(clocks) > 10, 20, "/clock")
        clocks.clear()
        _collect(probe, clocks, seconds)
    probe.node.destroy_subscription(sub)
    (w0, s0), (w1, s1) = clocks[0], clocks[-1]
    return {"sim_s": s1 - s0, "wall_s": w1 - w0, "real_time_factor": (s1 - s0) / (w1 - w0)}


def _sim_speed_args(real_time_factor: float, with_cpg: bool) -> tuple[list[str], list[str] | None]:
    """sim_node's (and, with the CPG, cpg_node's) arguments for a /clock speed case."""
    return (ros_args("sim_node", sim_time=True, real_time_factor=real_time_factor),
            _cpg_args(use_sim_time=True) if with_cpg else None)


def _cpg_args(**extra) -> list[str]:
    """cpg_node trotting with the simulator's walking mapping (config/sim_physics.yaml, runner.mapping)."""
    from sim_bridge.runner import runner_defaults
    return ros_args("cpg_node", gait="trot", mapping=runner_defaults()["mapping"], **extra)


def _summarise(samples: list[tuple[float, float]], seconds: float) -> dict:
    a = np.array(samples, dtype=float).reshape(-1, 2)
    stamp, receive = a[:, 0], a[:, 1]
    return {"messages": int(a.shape[0]), "window_s": seconds, "stamp_to_apply": _stats(stamp),
            "receive_to_apply": _stats(receive), "transport_and_executor": _stats(stamp - receive)}


def table(results: dict) -> str:
    rows = [f"{'scenario':<18} {'measure':<24} {'n':>6} {'p50 ms':>8} {'p99 ms':>8} {'max ms':>8}"]
    for scenario, r in results.items():
        if scenario == "sim_time_speed":
            continue
        for key in ("stamp_to_receive", "stamp_to_apply", "receive_to_apply", "transport_and_executor"):
            s = r.get(key, {})
            if s.get("n"):
                rows.append(f"{scenario:<18} {key:<24} {s['n']:>6} {s['p50_ms']:>8.3f} {s['p99_ms']:>8.3f} "
                            f"{s['max_ms']:>8.3f}")
    for case, r in results.get("sim_time_speed", {}).items():
        rows.append(f"sim_time speed     {case:<24} {r['sim_s']:.2f} sim s in {r['wall_s']:.2f} wall s = "
                    f"{r['real_time_factor']:.2f}x real time")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    args = bench_parser(__doc__, "1 s windows instead of 15 s, no /clock speed runs (a smoke check)").parse_args(argv)
    seconds = 1.0 if args.quick else 15.0
    results = run(seconds, args.quick)
    p99 = results["stamped_publisher"]["stamp_to_apply"].get("p99_ms", float("inf"))
    report = {"benchmark": "sim_ros", "quick": args.quick, "rate_hz": RATE_HZ,
              "definition": "stamp = header stamp set right before publish (stamped_publisher) or at the start of "
                            "cpg_node's tick; applied = AiboSim.set_targets before the next physics step",
              "goal": {"stamp_to_apply_p99_ms": GOAL_P99_MS, "measured_p99_ms": p99, "met": p99 <= GOAL_P99_MS},
              "results": results}
    print(table(results))
    print(f"goal: stamped_publisher stamp->applied p99 <= {GOAL_P99_MS} ms: measured {p99:.3f} ms -> "
          f"{'met' if p99 <= GOAL_P99_MS else 'NOT met'}")
    write_json(args.json, report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
