"""cpg_node_kit.polled_inputs: sensor topics a control loop takes itself, over real rclpy and DDS (a publisher
node and the polled node in this process). Synchronised by polling with a deadline."""
from __future__ import annotations

import time

import pytest
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Imu
from std_msgs.msg import Float64

from cpg_node_kit.polled_inputs import PolledInputs

QOS = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)


def poll_until(inputs: PolledInputs, condition, timeout_s: float = 10.0, what: str = "") -> None:
    deadline = time.monotonic() + timeout_s
    while True:
        inputs.poll()
        if condition():
            return
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.001)


@pytest.fixture
def polled(probe):
    import rclpy
    node = rclpy.create_node("polled_inputs_test", namespace="/robot1")
    inputs = PolledInputs(node)
    yield probe, node, inputs
    inputs.destroy()
    node.destroy_node()


def test_every_handler_of_a_topic_gets_every_message_in_order_and_only_when_polled(polled):
    probe, node, inputs = polled
    first, second = [], []
    inputs.subscribe(Float64, "level", lambda m: first.append(m.data), QOS)
    inputs.subscribe(Float64, "level", lambda m: second.append(m.data), QOS)   # one subscription, two readers
    pub = probe.node.create_publisher(Float64, "/robot1/level", QOS)
    probe.spin_until(lambda: pub.get_subscription_count() == 1, timeout=10, what="the polled subscription")
    for i in range(20):
        pub.publish(Float64(data=float(i)))
    probe.spin_for(0.2)   # spinning the publisher's executor delivers nothing to a polled handler
    assert first == [] and second == []
    poll_until(inputs, lambda: len(first) == 20, what="20 messages")
    assert first == [float(i) for i in range(20)] and second == first
    assert inputs.taken == 20 and inputs.poll() == 0


def test_a_topic_polled_twice_must_keep_its_type_qos_and_form(polled):
    _probe, _node, inputs = polled
    inputs.subscribe(Imu, "imu", lambda m: None, QOS)
    with pytest.raises(ValueError, match=r"'imu' is polled as Imu with .*; asked for Float64 with"):
        inputs.subscribe(Float64, "imu", lambda m: None, QOS)
    inputs.subscribe(Imu, "stamps", lambda m, info: None, QOS, raw=True, with_info=True)
    with pytest.raises(ValueError) as refused:
        inputs.subscribe(Imu, "stamps", lambda m: None, QOS)
    known, asked = str(refused.value).split("; asked for ")
    assert known.endswith(", raw, with message info") and ", raw" not in asked and "message info" not in asked


def test_names_follow_the_namespace_and_destroy_ends_the_subscriptions(polled):
    probe, _node, inputs = polled
    inputs.subscribe(Imu, "imu", lambda m: None, QOS)
    assert inputs.topic_names() == ["/robot1/imu"]
    pub = probe.node.create_publisher(Imu, "/robot1/imu", QOS)
    probe.spin_until(lambda: pub.get_subscription_count() == 1, timeout=10, what="the polled subscription")
    inputs.destroy()
    probe.spin_until(lambda: pub.get_subscription_count() == 0, timeout=10, what="the subscription gone")
    assert inputs.poll() == 0
