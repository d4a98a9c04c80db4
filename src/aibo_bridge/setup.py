import glob
import os

from setuptools import find_packages, setup

package_name = 'aibo_bridge'

# Its node's defaults live in the workspace's config folder, installed once with cpg_core (share/cpg_core/config).

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        (os.path.join('share', package_name, 'launch'), sorted(glob.glob('launch/*.launch.py'))),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='CPG locomotion maintainers',
    maintainer_email='maintainers@cpg-locomotion.dev',
    description='ROS 2 bridge that drives a real Sony AIBO ERS-7 over the URBI 1 TCP protocol, plus a mock URBI server for dry runs.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'aibo_node = aibo_bridge.aibo_node:main',
            'mock_urbi_server = aibo_bridge.mock_server:main',
        ],
    },
)
