"""The demo: the whole node graph as separate processes, driven the way a user drives it from the command line.

    make demo                      cpg_node + sim_node (headless PyBullet)
    make demo-aibo                 cpg_node + aibo_node + mock_urbi_server (the hardware path, rehearsed)

It starts the executables exactly as `ros2 run` finds them, then plays a script of user commands (the same
String/Float64 topic messages and Trigger service calls as `ros2 topic pub` / `ros2 service call`):
walk -> trot -> pace -> bound -> walk, with a frequency and an amplitude change, then a stop. It prints progress,
a per-gait table at the end, and writes a report folder (PNG plots + summary.md).
The CPG node and its commands are identical for both bridges: only the bridge processes differ. With the
simulator the graph runs on simulated time (sim_node publishes /clock; cpg_node and this driver follow it), so the
plan's times and the 10 Hz cmd_vel streams are robot seconds however fast this machine simulates.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))

import rclpy  # noqa: E402
import rclpy.parameter  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402

from demo_plan import Step, load_plan, settle_seconds  # noqa: E402
from demo_recorder import PICK_UP_COMMAND, Recorder, Recording  # noqa: E402
from graph_processes import NodeProcess  # noqa: E402


@dataclass
class Graph:
    """The processes of one demo run (started in order, stopped in reverse)."""
    processes: list[NodeProcess] = field(default_factory=list)

    def start(self, package: str, executable: str, args: list[str]) -> NodeProcess:
        print(f"  ros2 run {package} {executable} {' '.join(args)}".rstrip(), flush=True)
        proc = NodeProcess(package, executable, args)
        self.processes.append(proc)
        return proc

    def stop(self) -> dict[str, int]:
        codes = {}
        for proc in reversed(self.processes):
            try:
                codes[proc.executable] = proc.interrupt(timeout=15)
            except Exception:  # a node that will not stop is killed; its code is reported as -9
                proc.kill()
                codes[proc.executable] = -9
        return codes


MOCK_PORT_LINE = "mock_urbi_server listening on"  # the mock server's one start-up line: "... on HOST:PORT"


def mock_port(line: str) -> int:
    return int(line.rsplit(":", 1)[1])


def robot_args(profile: str | None) -> tuple[list[str], list[str]]:
    """The `-p` arguments of cpg_node and sim_node for another robot profile: its profile and its own mapping
    (the profile's simulation.physics.runner.mapping); none for the nodes' defaults."""
    if profile is None:
        return [], []
    from sim_bridge.runner import runner_defaults
    mapping = runner_defaults(profile=profile)["mapping"]
    return ["-p", f"profile:={profile}", "-p", f"mapping:={mapping}"], ["-p", f"profile:={profile}"]


def start_graph(graph: Graph, bridge: str, sim_clock: bool = False, profile: str | None = None) -> None:
    print("Starting the node graph (each line is what you would type in its own terminal):", flush=True)
    # the same cpg_node whatever the bridge: the rehearsal against the mock robot swaps only the bridge
    # (in front of a REAL robot, aibo.launch.py and bringup.launch.py bridge:=aibo pass the profile's
    # hardware_mapping instead of the simulator's tuned one). Only its clock differs: with the simulator it
    # follows /clock, because a simulator that falls behind the wall clock (a busy machine) would otherwise
    # see a faster gait than commanded and a heading loop fed late (the demo's turns came out at a third).
    cpg_args, sim_args = robot_args(profile)
    cpg_args += ["-p", "use_sim_time:=true"] if sim_clock else []
    sim_args += ["-p", "sim_time:=true"] if sim_clock else []
    graph.start("cpg_ros", "cpg_node", ["--ros-args", *cpg_args] if cpg_args else [])
    if bridge == "sim":
        graph.start("sim_bridge", "sim_node", ["--ros-args", *sim_args] if sim_args else [])
    else:
        mock = graph.start("aibo_bridge", "mock_urbi_server", ["--port", "0"])
        port = mock_port(mock.wait_for_line(MOCK_PORT_LINE, 20))
        graph.start("aibo_bridge", "aibo_node", ["--ros-args", "-p", f"port:={port}"])


def run_plan(recorder: Recorder, executor: SingleThreadedExecutor, plan: list[Step],
             now: Callable[[], float] = time.monotonic) -> None:
    """Send each step at its time on `now` (the driver node's clock: the simulator's on simulated time, so the
    plan's durations, and the 10 Hz streams' timers, are robot seconds however fast the machine simulates)."""
    t0 = now()
    for step in plan:
        while now() - t0 < step.at_s:
            executor.spin_once(timeout_sec=0.02)
        down = recorder.robot_down()
        if down is not None:   # the rest of the plan would drive a robot lying on its side: pick it up first
            print(f"[{now() - t0:5.1f} s] the robot is down ({down}): {PICK_UP_COMMAND}", flush=True)
            recorder.pick_up()
        print(f"[{now() - t0:5.1f} s] {step.command}    {recorder.progress_line()}", flush=True)
        recorder.send(step)
        recorder.mark(step)
    # Let the last segment run to the plan's end.
    end = t0 + plan[-1].at_s + plan[-1].hold_s
    while now() < end:
        executor.spin_once(timeout_sec=0.02)
    print(f"[{now() - t0:5.1f} s] done    {recorder.progress_line()}", flush=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bridge", choices=("sim", "aibo"), default="sim")
    parser.add_argument("--out", type=Path, default=None, help="report folder (default reports/demo_<bridge>)")
    parser.add_argument("--profile", default=None,
                        help="sim bridge: another robot profile (e.g. a1, mini_cheetah) with its own mapping; "
                             "its default plan is demo_plan_gaits.yaml (no cmd_vel: no speed map is measured)")
    parser.add_argument("--plan", default=None, help="command script (default config/demo_plan.yaml)")
    parser.add_argument("--time-scale", type=float, default=1.0, help="shrink the plan's durations (e.g. 0.3)")
    parser.add_argument("--render", action=argparse.BooleanOptionalAction, default=False,
                        help="sim bridge: films of the robot per segment in <out>/render/ (make demo turns it on)")
    parser.add_argument("--sim-time", action=argparse.BooleanOptionalAction, default=True,
                        help="sim bridge: sim_node publishes /clock (sim_time:=true) and cpg_node follows it "
                             "(use_sim_time:=true), so the gait and the heading loop run on the robot's time "
                             "even when the machine cannot simulate in real time (--no-sim-time: wall clock)")
    parser.add_argument("--from-recording", action="store_true",
                        help="redraw the report from the folder's recording.npz instead of running the graph")
    args = parser.parse_args(argv)
    if args.profile is not None and args.bridge != "sim":
        parser.error(f"--profile {args.profile}: only with --bridge sim (aibo_node drives an ERS-7)")
    args.plan = args.plan or ("demo_plan.yaml" if args.profile is None else "demo_plan_gaits.yaml")
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    out = args.out or ROOT / "reports" / f"demo_{args.bridge}{'' if args.profile is None else '_' + args.profile}"
    plan = load_plan(args.plan, args.time_scale)
    if args.from_recording:
        return report(Recording.load(out / "recording.npz"), plan, out, args, exit_codes={})

    graph = Graph()
    rclpy.init()
    on_sim_clock = args.sim_time and args.bridge == "sim"
    node = rclpy.create_node("demo_driver", parameter_overrides=[
        rclpy.parameter.Parameter("use_sim_time", value=on_sim_clock)])
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    recorder = Recorder(node, bridge=args.bridge)
    exit_codes: dict[str, int] = {}
    try:
        start_graph(graph, args.bridge, on_sim_clock, args.profile)
        recorder.wait_for_data(executor, timeout=30.0)
        print(f"Driving the robot ({plan[-1].at_s + plan[-1].hold_s:.0f} s):", flush=True)
        run_plan(recorder, executor, plan,
                 (lambda: node.get_clock().now().nanoseconds * 1e-9) if on_sim_clock else time.monotonic)
    finally:
        exit_codes = graph.stop()
        executor.remove_node(node)
        node.destroy_node()
        rclpy.try_shutdown()
    out.mkdir(parents=True, exist_ok=True)
    recorder.data().save(out / "recording.npz")
    return report(recorder.data(), plan, out, args, exit_codes)


def report(rec: Recording, plan: list[Step], out: Path, args: argparse.Namespace, exit_codes: dict[str, int]) -> int:
    from demo_report import write_report  # matplotlib is imported only once the run is over
    settle_s = settle_seconds(args.plan, args.time_scale)
    summary = write_report(rec, plan, out, bridge=args.bridge, exit_codes=exit_codes, settle_s=settle_s,
                           profile=args.profile)
    print(summary["table"])
    print(f"\nReport: {out}/summary.md  (plots: {', '.join(summary['plots'])})")
    if args.render and args.bridge == "sim":
        from demo_render import render_films
        summary["json"]["films"] = render_films(rec, out, args.profile, settle_s)
    (out / "summary.json").write_text(json.dumps(summary["json"], indent=2))
    bad = {k: v for k, v in exit_codes.items() if v != 0}
    if bad:
        print(f"Nodes that did not exit cleanly: {bad}")
    return 0 if not bad and summary["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
