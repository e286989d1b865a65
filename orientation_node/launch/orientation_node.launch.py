r"""
Launch orientation_node with its parameters file.

    ros2 launch orientation_node orientation_node.launch.py
    ros2 launch orientation_node orientation_node.launch.py namespace:=arm \
        params_file:=/path/to/params.yaml
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare


def generate_launch_description():
    """Return the launch description: two arguments and the node."""
    params_file = DeclareLaunchArgument(
        'params_file',
        default_value=PathJoinSubstitution(
            [FindPackageShare('orientation_node'), 'config', 'orientation_node.yaml']),
        description='Parameters file of orientation_node (default: the installed config).')
    namespace = DeclareLaunchArgument(
        'namespace', default_value='',
        description='Namespace of the node and its topics (default: none).')
    node = Node(
        package='orientation_node',
        executable='orientation_node',
        name='orientation_node',
        namespace=LaunchConfiguration('namespace'),
        parameters=[LaunchConfiguration('params_file')],
        output='screen',
        emulate_tty=True,
    )
    return LaunchDescription([params_file, namespace, node])
