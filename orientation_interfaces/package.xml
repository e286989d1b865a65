<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>orientation_interfaces</name>
  <version>0.1.0</version>
  <description>
    Messages and services of orientation_node: one rotation as axis-angle, Euler
    parameters, Euler angles, quaternion, rotation vector and rotation matrix, and
    the services that convert, compose, rotate and interpolate them and re-frame
    point clouds.
  </description>
  <maintainer email="dev@orientation-node.invalid">orientation_node developers</maintainer>
  <license>Apache-2.0</license>

  <url type="website">https://orientation-node.invalid/</url>
  <url type="repository">https://orientation-node.invalid/repository</url>
  <url type="bugtracker">https://orientation-node.invalid/issues</url>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
