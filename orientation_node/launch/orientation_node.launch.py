r"""
Launch orientation_node with its parameters file, optionally RViz and a security enclave.

    ros2 launch orientation_node orientation_node.launch.py
    ros2 launch orientation_node orientation_node.launch.py rviz:=true
    ros2 launch orientation_node orientation_node.launch.py namespace:=arm \
        params_file:=/path/to/params.yaml enclave:=/orientation_node
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition, UnlessCondition
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution, PythonExpression
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare


def generate_launch_description():
    """Return the launch description: the arguments, the node and (if asked) rviz2."""
    share = FindPackageShare('orientation_node')
    args = [
        DeclareLaunchArgument(
            'params_file',
            default_value=PathJoinSubstitution([share, 'config', 'orientation_node.yaml']),
            description='Parameters file of orientation_node (default: the installed config).'),
        DeclareLaunchArgument(
            'namespace', default_value='',
            description='Namespace of the node and its topics (default: none; /tf stays '
                        'absolute).'),
        DeclareLaunchArgument(
            'rviz', default_value='false', choices=['true', 'false'],
            description='Also start rviz2 with rviz/orientation_node.rviz.'),
        DeclareLaunchArgument(
            'enclave', default_value='',
            description='SROS2 enclave of the node, e.g. /orientation_node (empty: none). '
                        'Needs ROS_SECURITY_ENABLE=true and ROS_SECURITY_KEYSTORE.'),
    ]
    enclave = LaunchConfiguration('enclave')
    has_enclave = PythonExpression(["'", enclave, "' != ''"])

    def orientation_node(**extra):
        return Node(package='orientation_node', executable='orientation_node',
                    name='orientation_node', namespace=LaunchConfiguration('namespace'),
                    parameters=[LaunchConfiguration('params_file')], output='screen', **extra)

    # --enclave only when one is given: an empty value is not a valid enclave
    nodes = [orientation_node(condition=UnlessCondition(has_enclave)),
             orientation_node(condition=IfCondition(has_enclave),
                              ros_arguments=['--enclave', enclave])]
    # rviz2 in the node's namespace: the config names its topics relative (markers, pose),
    # so namespace:=arm makes the displays read /arm/markers and /arm/pose
    rviz = Node(
        package='rviz2',
        executable='rviz2',
        name='rviz2',
        namespace=LaunchConfiguration('namespace'),
        arguments=['-d', PathJoinSubstitution([share, 'rviz', 'orientation_node.rviz'])],
        condition=IfCondition(LaunchConfiguration('rviz')),
        output='screen',
    )
    return LaunchDescription(args + nodes + [rviz])
