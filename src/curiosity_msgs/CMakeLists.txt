cmake_minimum_required(VERSION 3.8)
project(curiosity_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(sensor_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/MotorCommand.msg"
  "msg/RobotPose.msg"
  "msg/Observation.msg"
  "msg/GroundTruth.msg"
  "msg/Turn.msg"
  "msg/Region.msg"
  "msg/InterestTree.msg"
  "msg/InterestTreeUpdate.msg"
  "msg/RunInfo.msg"
  "msg/CategoryPrediction.msg"
  "msg/Arena.msg"
  "srv/Perceive.srv"
  "srv/LabelCategory.srv"
  "srv/Classify.srv"
  "srv/SetPose.srv"
  "action/ExecuteMotion.action"
  "action/Recentre.action"
  DEPENDENCIES builtin_interfaces std_msgs sensor_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
