import glob
import os

from setuptools import find_packages, setup

package_name = 'sim_bridge'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        (os.path.join('share', package_name, 'launch'), sorted(glob.glob('launch/*.launch.py'))),
        (os.path.join('share', package_name, 'urdf'), sorted(glob.glob('urdf/*.urdf'))),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='CPG locomotion maintainers',
    maintainer_email='maintainers@cpg-locomotion.dev',
    description='PyBullet simulation of a Sony AIBO ERS-7 driven by joint targets over ROS 2.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'sim_node = sim_bridge.sim_node:main',
            'sim_gait_metrics = sim_bridge.metrics_cli:main',
            'sim_gait_grid = sim_bridge.gait_grid:main',
            'tune_gait = sim_bridge.tuning.cli:main',
            'assemble_mapping = sim_bridge.tuning.assemble:main',
            'viz_node = sim_bridge.viz_node:main',
            'sim_speed_map = sim_bridge.speed_map:main',
            'sim_touchdown_trim = sim_bridge.touchdown_trim:main',
        ],
    },
)
