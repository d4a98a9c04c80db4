import glob
import os

from setuptools import setup

package_name = 'cpg_bringup'

setup(
    name=package_name,
    version='0.1.0',
    packages=[],
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        (os.path.join('share', package_name, 'launch'), sorted(glob.glob('launch/*.launch.py'))),
        (os.path.join('share', package_name, 'rviz'), sorted(glob.glob('rviz/*.rviz'))),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='CPG locomotion maintainers',
    maintainer_email='maintainers@cpg-locomotion.dev',
    description='System bring-up: the CPG node with the simulated or the real robot, and the RViz view.',
    license='Apache-2.0',
)
