import glob
import os

from setuptools import find_packages, setup

package_name = 'cpg_ros'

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
    description='ROS 2 node that runs the cpg_core network and publishes sensor_msgs/JointState joint targets.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'cpg_node = cpg_ros.cpg_node:main',
        ],
    },
)
