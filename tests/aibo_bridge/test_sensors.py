"""The sensor boundary, sans-I/O: the profile's accelerometer/paw map (axes, signs, ranges) and the read-back store
that rejects what the robot cannot have measured."""
import copy
import math

import pytest
import yaml

from cpg_core.config import find_config
from cpg_core.errors import CpgConfigError

from aibo_bridge.sensor_readback import SensorReadback
from aibo_bridge.urbi import MalformedLine, NumberEvent, UrbiParser
from aibo_bridge.urbi.sensors import SensorValueError, load_sensor_map, sensor_map_from_config

G = 9.80665
SENSORS = load_sensor_map("aibo_ers7")
PROFILE_YAML = yaml.safe_load(find_config("aibo_ers7.yaml").read_text())
LEGS = tuple(PROFILE_YAML["legs"])


def accel(x, y, z):
    return SENSORS.acceleration({"accelX": x, "accelY": y, "accelZ": z})


@pytest.mark.parametrize("pose,devices,trunk", [
    # OPEN-R's readings as Tekkotsu documents them (specific force along backward, left, down) -> REP 103
    ("standing still", (0.0, 0.0, -G), (0.0, 0.0, G)),                     # "downward: negative standing up"
    ("nose down (faceplant)", (G, 0.0, 0.0), (-G, 0.0, 0.0)),              # "backward: positive for faceplant"
    ("sitting on its tail", (-G, 0.0, 0.0), (G, 0.0, 0.0)),
    ("lying on its left side", (0.0, -G, 0.0), (0.0, -G, 0.0)),            # "left: negative lying on left side"
])
def test_profile_maps_openr_accelerometer_readings_to_rep103_trunk_frame(pose, devices, trunk):
    assert accel(*devices) == pytest.approx(trunk), pose


def test_device_values_invert_the_map_and_saturate_at_the_sensor_range():
    for trunk in [(0.0, 0.0, G), (1.5, -2.0, 9.0), (-G, 0.3, 0.1)]:
        values = SENSORS.device_values(trunk)
        assert accel(values["accelX"], values["accelY"], values["accelZ"]) == pytest.approx(trunk)
    assert SENSORS.device_values((0.0, 0.0, 100.0))["accelZ"] == SENSORS.accel_range[0]


@pytest.mark.parametrize("device,value,why", [
    ("accelZ", math.nan, "finite number"), ("accelZ", math.inf, "finite number"), ("accelX", -math.inf, "finite"),
    ("accelY", 19.62, "outside the sensor's range [-19.6133, 19.6133]"), ("accelX", -1e9, "outside"),
    ("pawLF", 2.0, "outside the sensor's range [0, 1]"), ("pawRH", -0.5, "outside"),
    ("pawLH", True, "finite number"), ("accelX", "1.0", "finite number"),
])
def test_impossible_values_are_rejected_naming_device_value_and_range(device, value, why):
    with pytest.raises(SensorValueError, match=r"rejected") as err:
        SENSORS.check(device, value)
    assert device in str(err.value) and repr(value) in str(err.value) and why in str(err.value)


def test_possible_values_pass_and_paws_are_pressed_from_the_threshold():
    assert SENSORS.check("accelZ", -19.6133) == -19.6133 and SENSORS.check("pawLF", 1) == 1.0
    assert [SENSORS.pressed(v) for v in (0.0, 0.49, 0.5, 1.0)] == [False, False, True, True]
    assert SENSORS.devices == ("accelX", "accelY", "accelZ", "pawLF", "pawRF", "pawRH", "pawLH")
    assert SENSORS.legs == ("LF", "RF", "RH", "LH") and SENSORS.accel_noise_mps2 > 0


def _broken(edit):
    data = copy.deepcopy(PROFILE_YAML["sensors"])
    edit(data)
    return data


@pytest.mark.parametrize("edit,names", [
    (lambda d: d["accelerometer"]["x"].update(sign=0.5), "sensors.accelerometer.x.sign"),
    (lambda d: d["accelerometer"]["y"].update(device="accelY; motors off"), "sensors.accelerometer.y.device"),
    (lambda d: d["accelerometer"].pop("z"), "sensors.accelerometer.z"),
    (lambda d: d["accelerometer"].update(range=[5, -5]), "sensors.accelerometer.range"),
    (lambda d: d["accelerometer"].update(noise_mps2=0.0), "sensors.accelerometer.noise_mps2"),
    (lambda d: d["accelerometer"].update(scale=math.nan), "sensors.accelerometer.scale"),
    (lambda d: d["paws"]["devices"].pop("LH"), "sensors.paws.devices"),
    (lambda d: d["paws"]["devices"].update(RF="pawLF"), "sensor devices"),
    (lambda d: d["accelerometer"]["z"].update(device="accelX"), "sensor devices"),
    (lambda d: d["paws"].update(pressed_at=1.5), "sensors.paws.pressed_at"),
    (lambda d: d["paws"].update(pressed_at=0.0), "sensors.paws.pressed_at"),    # the range's low end: never off
    (lambda d: d["accelerometer"].update(scale=0.0), "sensors.accelerometer.scale"),
    (lambda d: d["accelerometer"].update(scale=-0.5), "sensors.accelerometer.scale"),
    (lambda d: d["accelerometer"].update(noise_mps2=-0.1), "sensors.accelerometer.noise_mps2"),
    (lambda d: d.update(paws="pawLF"), "sensors.paws"),
    (lambda d: d["paws"].update(devices="pawLF"), "sensors.paws"),
    (lambda d: d["paws"]["devices"].update(XX="pawXX"), "sensors.paws.devices"),   # a leg the profile lacks
    (lambda d: d["paws"].update(range=[0.0, 0.5, 1.0]), "sensors.paws.range"),
    (lambda d: d["paws"].update(range=[0.0]), "sensors.paws.range"),
    (lambda d: d["paws"].update(range=[0.5, 0.5]), "sensors.paws.range"),
])
def test_bad_sensor_config_is_refused_naming_the_field(edit, names):
    with pytest.raises(CpgConfigError) as err:
        sensor_map_from_config(_broken(edit), LEGS)
    assert err.value.parameter == names


# -- SensorReadback: what the link thread stores and the node publishes ----------------------------------------
def events(text: bytes):
    return UrbiParser().feed(text)


def test_a_sample_is_complete_only_when_every_axis_has_a_new_valid_value():
    rb = SensorReadback(SENSORS)
    assert rb.take_acceleration() is None
    results = [rb.offer(ev) for ev in events(b"[00000032:accelX] 0.500000\n[00000032:accelY] 0.000000\n")]
    assert results == ["", ""] and rb.take_acceleration() is None          # accelZ missing
    assert rb.offer(events(b"[00000032:accelZ] -9.806650\n")[0]) == ""
    assert rb.take_acceleration() == pytest.approx((-0.5, 0.0, G))
    assert rb.take_acceleration() is None                                   # taken: nothing new
    assert rb.accepted == 3 and rb.rejected == 0


def test_rejected_values_are_counted_never_stored_and_never_reused_as_stale():
    rb = SensorReadback(SENSORS)
    good = b"[00000032:accelX] 0.000000\n[00000032:accelY] 0.000000\n[00000032:accelZ] -9.806650\n"
    for ev in events(good):
        rb.offer(ev)
    assert rb.take_acceleration() == pytest.approx((0.0, 0.0, G))
    bad = events(b"[00000064:accelX] 0.100000\n[00000064:accelY] 0.000000\n[00000064:accelZ] nan\n"
                 b"[00000064:accelZ] 99.000000\n[00000064:accelZ] bogus\n")
    reasons = [rb.offer(ev) for ev in bad]
    assert reasons[:2] == ["", ""] and all(reasons[2:])
    assert "non-finite number 'nan'" in reasons[2] and "outside the sensor's range" in reasons[3]
    assert "neither number" in reasons[4] and rb.rejected == 3 and "accelZ" in rb.last_rejection
    assert rb.take_acceleration() is None              # accelZ has no new valid value: no sample at all
    rb.offer(events(b"[00000096:accelZ] -9.706650\n")[0])
    assert rb.take_acceleration() == pytest.approx((-0.1, 0.0, 9.70665))


def test_paws_give_one_contact_per_leg_in_profile_order_and_other_lines_are_left_alone():
    rb = SensorReadback(SENSORS)
    lines = b"".join(f"[00000032:{d}] {v:f}\n".encode() for d, v in
                     (("pawLF", 1.0), ("pawRF", 0.0), ("pawRH", 1.0), ("pawLH", 0.0)))
    assert [rb.offer(ev) for ev in events(lines)] == [""] * 4
    assert rb.take_contacts() == (True, False, True, False)
    assert rb.offer(NumberEvent(1, "legLF1", 3.0)) is None                  # a joint: the link's
    assert rb.offer(MalformedLine("garbage", b"x")) is None                # no tag: the link counts it
    assert rb.offer(events(b"[00000001:accelX] !!! Unknown identifier: accelX\n")[0]) is None   # robot error
    assert "expected a number" in rb.offer(events(b'[00000001:pawLF] "pressed"\n')[0])
    assert "expected a number" in rb.offer(events(b"[00000001:accelX] [1.000000,2.000000]\n")[0])
    assert rb.rejected == 2 and rb.take_contacts() is None


def test_the_pressed_threshold_may_sit_at_the_top_of_the_range_and_a_scale_multiplies():
    data = _broken(lambda d: d["paws"].update(pressed_at=1.0))
    assert sensor_map_from_config(data, LEGS).paw_pressed_at == 1.0    # pressed only at full travel
    scaled = sensor_map_from_config(_broken(lambda d: d["accelerometer"].update(scale=2.0)), LEGS)
    assert scaled.acceleration({"accelX": 0.0, "accelY": 0.0, "accelZ": -3.0}) == pytest.approx((0.0, 0.0, 6.0))
    assert scaled.device_values((0.0, 0.0, 6.0))["accelZ"] == pytest.approx(-3.0)
