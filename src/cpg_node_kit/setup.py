from setuptools import find_packages, setup

package_name = 'cpg_node_kit'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='CPG locomotion maintainers',
    maintainer_email='maintainers@cpg-locomotion.dev',
    description='What the workspace\'s three nodes share: main/shutdown, YAML parameters, rejection log, '
                'diagnostics, sample windows and the joint_targets contract of the bridges.',
    license='Apache-2.0',
)
