import glob
import os

from setuptools import find_packages, setup

package_name = 'cpg_core'

# The workspace's single config folder (robot profile, gaits, node parameters) is installed with cpg_core.
CONFIG_DIR = os.path.join('..', '..', 'config')  # relative to this file: colcon requires relative data_files

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        (os.path.join('share', package_name, 'config'), sorted(glob.glob(os.path.join(CONFIG_DIR, '*.yaml')))),
        (os.path.join('share', package_name, 'config', 'tuning'),
         sorted(glob.glob(os.path.join(CONFIG_DIR, 'tuning', '*.yaml')))),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='CPG locomotion maintainers',
    maintainer_email='maintainers@cpg-locomotion.dev',
    description=('Coupled amplitude-controlled phase oscillator (CPG) network for quadruped gaits: gaits, '
                 'transitions, joint mapping. Pure Python + numpy.'),
    license='Apache-2.0',
)
