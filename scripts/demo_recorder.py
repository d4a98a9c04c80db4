"""Records what the demo's graph publishes, and sends the plan's commands through `ros2`-equivalent calls."""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import JointState

from cpg_core.config import load_yaml
from demo_plan import Step
from ros2_commands import Ros2Cli


# The cpg/* command topics and the cpg_node parameter each one updates.
COMMAND_PARAMETERS = {"/cpg/gait": "gait", "/cpg/frequency": "frequency_hz", "/cpg/amplitude": "amplitude"}
# What a user types to put a fallen simulated robot back on its feet (sim_node's reset service).
PICK_UP_COMMAND = "ros2 service call /reset std_srvs/srv/Trigger"


def _stamp(msg) -> float:
    return msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec


@dataclass
class Recording:
    """Time series of one demo run. Times are seconds on the graph's clock (header stamps)."""
    joint_names: list[str] = field(default_factory=list)
    target_t: list[float] = field(default_factory=list)
    target_q: list[list[float]] = field(default_factory=list)
    state_t: list[float] = field(default_factory=list)
    state_q: list[list[float]] = field(default_factory=list)
    state_power: list[float] = field(default_factory=list)
    odom_t: list[float] = field(default_factory=list)
    odom_xyz: list[list[float]] = field(default_factory=list)
    odom_quat: list[list[float]] = field(default_factory=list)
    contact_t: list[float] = field(default_factory=list)
    contacts: list[list[bool]] = field(default_factory=list)
    cpg_t: list[float] = field(default_factory=list)
    cpg_phase: list[float] = field(default_factory=list)   # the first oscillator's phase (rad, wrapped), cpg/state
    marks: list[tuple[float, Step, float]] = field(default_factory=list)  # (graph time, step, frequency_hz after)
    resets: list[float] = field(default_factory=list)   # graph times the fallen robot was put back (sim reset)

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v) for k, v in self.__dict__.items() if k not in ("joint_names", "marks")}

    def save(self, path: Path) -> None:
        """Write the run to one .npz (the report can be redrawn from it: demo.py --from-recording)."""
        marks = json.dumps([[t, asdict(step), f] for t, step, f in self.marks])
        np.savez_compressed(path, joint_names=np.asarray(self.joint_names), marks=np.asarray(marks), **self.arrays())

    @classmethod
    def load(cls, path: Path) -> "Recording":
        data = np.load(path)
        rec = cls(joint_names=[str(n) for n in data["joint_names"]])
        for key in rec.arrays():
            if key in data:   # (recordings from before a field existed lack it)
                setattr(rec, key, data[key].tolist())
        rec.marks = [(t, Step(**step), f) for t, step, f in json.loads(str(data["marks"]))]
        return rec


class Recorder:
    def __init__(self, node: Node, bridge: str) -> None:
        self.node = node
        self.bridge = bridge
        self.rec = Recording()
        self.cli: Ros2Cli | None = None
        self._state_names: list[str] | None = None
        node.create_subscription(JointState, "joint_targets", self._on_targets, 50)
        node.create_subscription(JointState, "joint_states", self._on_states, qos_profile_sensor_data)
        node.create_subscription(JointState, "cpg/state", self._on_cpg_state, 50)
        if bridge == "sim":
            node.create_subscription(Odometry, "odom", self._on_odom, qos_profile_sensor_data)
            node.create_subscription(JointState, "foot_contacts", self._on_contacts, qos_profile_sensor_data)

    # --- subscriptions --------------------------------------------------------------------------------------
    def _on_targets(self, msg: JointState) -> None:
        if not self.rec.joint_names:
            self.rec.joint_names = list(msg.name)
        self.rec.target_t.append(_stamp(msg))
        self.rec.target_q.append(list(msg.position))

    def _on_states(self, msg: JointState) -> None:
        if not self.rec.joint_names:
            return
        if self._state_names != list(msg.name):
            self._state_names = list(msg.name)
            self._order = [msg.name.index(n) for n in self.rec.joint_names]
        q = np.asarray(msg.position)[self._order]
        self.rec.state_t.append(_stamp(msg))
        self.rec.state_q.append(q.tolist())
        if len(msg.velocity) == len(msg.name) and len(msg.effort) == len(msg.name):
            self.rec.state_power.append(float(np.sum(np.abs(np.asarray(msg.effort) * np.asarray(msg.velocity)))))
        else:
            self.rec.state_power.append(float("nan"))

    def _on_cpg_state(self, msg: JointState) -> None:
        # The oscillator frequency in force: cmd_vel sets it without touching the frequency_hz parameter.
        if msg.position:
            self.rec.cpg_t.append(_stamp(msg))
            self.rec.cpg_phase.append(float(msg.position[0]))

    def _on_odom(self, msg: Odometry) -> None:
        p, o = msg.pose.pose.position, msg.pose.pose.orientation
        self.rec.odom_t.append(_stamp(msg))
        self.rec.odom_xyz.append([p.x, p.y, p.z])
        self.rec.odom_quat.append([o.x, o.y, o.z, o.w])

    def _on_contacts(self, msg: JointState) -> None:
        self.rec.contact_t.append(_stamp(msg))
        self.rec.contacts.append([p > 0.5 for p in msg.position])

    # --- driving --------------------------------------------------------------------------------------------
    def wait_for_data(self, executor: SingleThreadedExecutor, timeout: float) -> None:
        """Block until targets and the bridge's joint states both flow (the graph is up)."""
        self.cli = Ros2Cli(self.node, executor, timeout=timeout)
        need = [("joint_targets", lambda: self.rec.target_t), ("joint_states", lambda: self.rec.state_t)]
        if self.bridge == "sim":
            need.append(("odom", lambda: self.rec.odom_t))
        for topic, got in need:
            self.cli.spin_until(lambda: bool(got()), timeout, f"messages on {topic}")
        print("Graph is up: " + ", ".join(t for t, _ in need) + " flowing.", flush=True)

    def send(self, step: Step) -> None:
        """Run the step's command; for a cpg/* topic command, wait until `ros2 param get` shows it in force."""
        assert self.cli is not None
        result = self.cli.run(step.command)
        if not getattr(result, "ok", True):
            raise RuntimeError(f"command failed: {step.command}: {result.text}")
        topic_value = step.topic_command()
        if topic_value is not None and topic_value[0] in COMMAND_PARAMETERS:
            parameter = COMMAND_PARAMETERS[topic_value[0]]
            self.cli.spin_until(lambda: self._param(parameter) == topic_value[1], 10.0,
                                f"cpg_node's {parameter} to become {topic_value[1]!r}")

    def robot_down(self) -> str | None:
        """Why the simulated robot counts as fallen now (the runner's fall rule, config/sim_physics.yaml), or None."""
        if self.bridge != "sim" or not self.rec.odom_t:
            return None
        from sim_bridge.metrics import fall_index, tilt_from_quaternions

        fall = load_yaml("sim_physics.yaml")["fall"]
        roll, pitch, _ = tilt_from_quaternions(np.asarray(self.rec.odom_quat[-1:]))
        height, standing = self.rec.odom_xyz[-1][2], self.rec.odom_xyz[0][2]
        if fall_index(roll, pitch, np.array([height]), standing, fall["max_tilt_rad"],
                      fall["min_height_fraction"]) is None:
            return None
        return (f"roll {math.degrees(roll[0]):+.0f} deg, pitch {math.degrees(pitch[0]):+.0f} deg, trunk at "
                f"{height:.3f} m (standing {standing:.3f} m)")

    def pick_up(self) -> None:
        """Put the fallen simulated robot back at its start pose, as a user would with the reset service."""
        assert self.cli is not None
        result = self.cli.run(PICK_UP_COMMAND)
        if not getattr(result, "ok", True):
            raise RuntimeError(f"command failed: {PICK_UP_COMMAND}: {result.text}")
        self.rec.resets.append(self.rec.target_t[-1] if self.rec.target_t else 0.0)

    def _param(self, name: str):
        assert self.cli is not None
        return self.cli.run(f"ros2 param get /cpg_node {name}").value

    def mark(self, step: Step) -> None:
        """Remember when a command was sent and the gait frequency in force after it (`ros2 param get`)."""
        assert self.cli is not None
        t = self.rec.target_t[-1] if self.rec.target_t else 0.0
        self.rec.marks.append((t, step, float(self._param("frequency_hz"))))

    def progress_line(self) -> str:
        if self.bridge == "sim" and self.rec.odom_t:
            x = np.asarray(self.rec.odom_xyz[-1])
            return f"trunk at x={x[0]:+.2f} m y={x[1]:+.2f} m z={x[2]:.3f} m"
        if self.rec.state_q and self.rec.target_q:
            err = np.degrees(np.abs(np.asarray(self.rec.state_q[-1]) - np.asarray(self.rec.target_q[-1])))
            return f"joint tracking |err| max {err.max():.1f} deg"
        return ""

    def data(self) -> Recording:
        return self.rec
