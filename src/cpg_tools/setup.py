from setuptools import find_packages, setup

package_name = 'cpg_tools'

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
    description=('Offline tools around cpg_core: the paper figures (cpg_figures), the reference gait and its CPG '
                 'mapping (cpg_reference), ERS-7 leg kinematics.'),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'cpg_figures = cpg_tools.figures:main',
            'cpg_reference = cpg_tools.reference:main',
        ],
    },
)
