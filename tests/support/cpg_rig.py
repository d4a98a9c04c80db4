"""A running cpg_node seen from a test: `start_cpg_node` and `CpgRig`.

`CpgRig` bundles the node process (started as `ros2 run cpg_ros cpg_node --ros-args --params-file ...`), a
test-side Probe, recorders of its topics, command publishers, service and parameter clients, and the
helpers that wait for the motion to reach a state (always with a deadline, never a fixed sleep).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable, Optional

import numpy as np
from ament_index_python.packages import get_package_share_directory

from cpg_core import load_robot_profile, load_yaml
from .cpg_streams import (JointStream, ParamClient, Samples, cyclic_error, fit_phase, j1_lags,
                                 leg_polarity)
from .processes import NodeProcess
from .rosgraph import Probe

READY_LINE = "publishing 12 joint targets"


def params_file() -> Path:
    return Path(get_package_share_directory("cpg_core")) / "config" / "cpg_node.yaml"


def start_cpg_node(*ros_args: str, params: bool = True, prefix: tuple[str, ...] = ()) -> NodeProcess:
    # These tests check the paper's eq. (4) as published, whatever mapping the params file makes the default.
    # Raw targets too (limit_joint_velocity false): eq. (4) itself, not its slew-limited version; the limit is
    # tested in tests/reliability.
    args = ["--ros-args"] + (["--params-file", str(params_file())] if params else []) + \
        ["-p", "mapping:=paper", "-p", "limit_joint_velocity:=false"] + list(ros_args)
    return NodeProcess("cpg_ros", "cpg_node", args, prefix=prefix)


class CpgRig:
    """A running cpg_node and everything a test needs to command and observe it."""

    def __init__(self, proc: NodeProcess, probe: Probe, namespace: str = "") -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from std_msgs.msg import Float64, String
        from std_srvs.srv import Trigger

        self.proc, self.probe, self.ns = proc, probe, namespace
        node = probe.node
        self.profile = load_robot_profile("aibo_ers7")
        self.mapping = load_yaml("mapping_paper.yaml")
        self.gaits = load_yaml("gaits.yaml")["gaits"]
        self.targets = JointStream(probe, f"{namespace}/joint_targets")
        self.state = JointStream(probe, f"{namespace}/cpg/state")
        self.outputs = JointStream(probe, f"{namespace}/cpg/outputs")
        self.diagnostics: list = []
        node.create_subscription(DiagnosticArray, "/diagnostics", self.diagnostics.append, 10)
        self.gait_pub = node.create_publisher(String, f"{namespace}/cpg/gait", 10)
        self.freq_pub = node.create_publisher(Float64, f"{namespace}/cpg/frequency", 10)
        self.amp_pub = node.create_publisher(Float64, f"{namespace}/cpg/amplitude", 10)
        self.stop_client = node.create_client(Trigger, f"{namespace}/cpg/stop")
        self.start_client = node.create_client(Trigger, f"{namespace}/cpg/start")
        self.params = ParamClient(probe, f"{namespace}/cpg_node")
        self._String, self._Float64, self._Trigger = String, Float64, Trigger
        self.j1 = {leg: self.profile.joint(leg, "j1").name for leg in self.profile.legs}
        # Wait until the node is up, the targets flow and the commands' subscriptions are matched.
        proc.wait_for_line(READY_LINE, timeout=20)
        self.targets.wait_for(5, timeout=20)
        probe.spin_until(lambda: all(p.get_subscription_count() > 0
                                     for p in (self.gait_pub, self.freq_pub, self.amp_pub)),
                         timeout=10, what="cpg_node's command subscriptions")

    # ------------------------------------------------------------------------------------------ commands
    def send_gait(self, gait: str) -> None:
        self.gait_pub.publish(self._String(data=gait))

    def send_frequency(self, value: float) -> None:
        self.freq_pub.publish(self._Float64(data=value))

    def send_amplitude(self, value: float) -> None:
        self.amp_pub.publish(self._Float64(data=value))

    def trigger(self, which: str):
        client = self.stop_client if which == "stop" else self.start_client
        return self.probe.call(client, self._Trigger.Request())

    def wait_param(self, name: str, value, timeout: float = 5.0) -> None:
        self.probe.spin_until(lambda: self.params.get(name) == value, timeout, f"parameter {name} == {value!r}")

    def reset(self) -> None:
        """Back to the nominal motion (walk, mapping frequency, amplitude 1, running), if anything differs."""
        self.trigger("start")
        for name, value, send in (("gait", "walk", self.send_gait), ("frequency_hz", 2.0, self.send_frequency),
                                  ("amplitude", 1.0, self.send_amplitude)):
            if self.params.get(name) != value:
                send(value)
                self.wait_param(name, value)

    # ------------------------------------------------------------------------------------------ analysis
    def window(self, seconds: float, rate_hz: float = 200.0) -> Samples:
        """Fresh targets covering `seconds` of motion."""
        return self.targets.collect(int(seconds * rate_hz), timeout=seconds * 4 + 5)

    def lags(self, samples: Samples, gait: str, frequency_hz: float) -> dict[str, float]:
        polarity = leg_polarity(self.mapping, gait, self.profile.legs)
        return j1_lags(samples, self.j1, polarity, frequency_hz)

    def lag_error(self, samples: Samples, gait: str, frequency_hz: float) -> float:
        lags = self.lags(samples, gait, frequency_hz)
        return max(cyclic_error(lags[leg], self.gaits[gait]["lags"][leg]) for leg in lags)

    def wait_until_window(self, check: Callable[[Samples], bool], seconds: float, timeout: float,
                          what: str) -> Samples:
        """Take successive fresh windows until one passes `check` (deadline `timeout`)."""
        import time
        deadline = time.monotonic() + timeout
        last: Optional[Samples] = None
        while time.monotonic() < deadline:
            last = self.window(seconds)
            if check(last):
                return last
        raise AssertionError(f"timed out after {timeout} s waiting for {what}")

    def wait_gait(self, gait: str, frequency_hz: float = 2.0, tolerance: float = 0.03,
                  timeout: float = 8.0) -> Samples:
        return self.wait_until_window(lambda s: self.lag_error(s, gait, frequency_hz) < tolerance,
                                      1.0 / frequency_hz, timeout, f"gait {gait} locked")

    def is_steady(self, s: Samples, gait: str = "walk", frequency_hz: float = 2.0,
                  amplitude: float = 1.0) -> bool:
        """The window shows `gait` locked and the LF joints swinging amplitude x gain about their centres."""
        if self.lag_error(s, gait, frequency_hz) >= 0.03:
            return False
        for role in ("j1", "j2", "j3"):
            offset, amp, resid = self.lf_fit_deg(s, role, frequency_hz)
            joint = self.mapping["joints"][role]
            if abs(offset - joint["centre_deg"]) > 0.3 or abs(amp - amplitude * joint["gain_deg"]) > 0.4:
                return False
        return True

    def wait_steady(self, gait: str = "walk", frequency_hz: float = 2.0, amplitude: float = 1.0,
                    timeout: float = 8.0) -> Samples:
        return self.wait_until_window(lambda s: self.is_steady(s, gait, frequency_hz, amplitude),
                                      1.0 / frequency_hz, timeout, f"steady {gait} at {frequency_hz} Hz")

    def lf_fit_deg(self, samples: Samples, role: str, frequency_hz: float) -> tuple[float, float, float]:
        """(offset, amplitude, rms residual) in degrees of the LF joint `role` fitted at `frequency_hz`."""
        t = samples.stamp - samples.stamp[0]
        x = np.degrees(samples.column(self.profile.joint("LF", role).name))
        offset, amp, phi = fit_phase(t, x, frequency_hz)
        resid = x - (offset + amp * np.sin(2 * math.pi * frequency_hz * t + phi))
        return offset, amp, float(np.sqrt(np.mean(resid ** 2)))

    def latest_diagnostic(self) -> Optional[dict]:
        for arr in reversed(self.diagnostics):
            for status in arr.status:
                if status.name.startswith(f"{self.ns}/cpg_node"):
                    return {"level": status.level, "message": status.message,
                            **{kv.key: kv.value for kv in status.values}}
        return None
