<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>orientation_node</name>
  <version>0.1.0</version>
  <description>
    Converts rotations between axis-angle, Euler parameters, quaternions, rotation
    vectors, rotation matrices and Euler angles, and composes them, as a ROS 2 node;
    ships the plain-Python rotation library orientation_node.rotation.
  </description>
  <maintainer email="dev@orientation-node.invalid">orientation_node developers</maintainer>
  <license>Apache-2.0</license>

  <url type="website">https://orientation-node.invalid/</url>
  <url type="repository">https://orientation-node.invalid/repository</url>
  <url type="bugtracker">https://orientation-node.invalid/issues</url>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <!-- orientation-calibrate reads bags with rosbags (PyPI; rosdep installs it with pip) -->
  <exec_depend>python3-rosbags-pip</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>orientation_interfaces</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>ament_index_python</exec_depend>

  <test_depend>ament_flake8</test_depend>
  <test_depend>rosidl_adapter</test_depend>
  <test_depend>domain_coordinator</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
  <!-- test_alignment.py's reference for align_vectors (scipy's Rotation.align_vectors) -->
  <test_depend>python3-scipy</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
