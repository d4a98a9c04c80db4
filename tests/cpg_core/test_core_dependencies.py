"""cpg_core is the core: importing every one of its modules loads numpy and PyYAML, never a plotting or ROS library."""
import json
import subprocess
import sys

FORBIDDEN = ("matplotlib", "rclpy", "pybullet", "cpg_tools", "cpg_node_kit", "cpg_ros")

PROBE = """
import importlib, json, pkgutil, sys
import cpg_core
for m in pkgutil.iter_modules(cpg_core.__path__):
    importlib.import_module("cpg_core." + m.name)
print(json.dumps(sorted({name.split(".")[0] for name in sys.modules})))
"""


def test_importing_all_of_cpg_core_loads_no_plotting_or_ros_library():
    # a fresh interpreter: this test process has imported rclpy and matplotlib for other tests already
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, timeout=60, check=True)
    loaded = set(json.loads(out.stdout.strip().splitlines()[-1]))
    assert {"cpg_core", "numpy", "yaml"} <= loaded   # the probe really imported the package
    assert not loaded & set(FORBIDDEN), f"cpg_core imports {sorted(loaded & set(FORBIDDEN))}"
