cmake_minimum_required(VERSION 3.8)
project(orientation_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(sensor_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/AxisAngle.msg"
  "msg/EulerParameters.msg"
  "msg/EulerAngles.msg"
  "msg/Orientation.msg"
  "srv/ConvertAxisAngle.srv"
  "srv/ConvertEulerParameters.srv"
  "srv/ConvertQuaternion.srv"
  "srv/ConvertRotationMatrix.srv"
  "srv/ConvertRotationVector.srv"
  "srv/ConvertEulerAngles.srv"
  "srv/ComposePoses.srv"
  "srv/RotatePoints.srv"
  "srv/Interpolate.srv"
  "srv/RotateCloud.srv"
  DEPENDENCIES geometry_msgs sensor_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
