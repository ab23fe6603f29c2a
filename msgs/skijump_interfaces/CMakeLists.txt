cmake_minimum_required(VERSION 3.8)
project(skijump_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/DeckState.msg"
  "msg/Wind.msg"
  "msg/AircraftState.msg"
  "msg/GearLeg.msg"
  "msg/GearState.msg"
  "msg/LaunchCommand.msg"
  "msg/LsoStatus.msg"
  "msg/PilotInput.msg"
  "msg/Event.msg"
  "msg/Tick.msg"
  "msg/StepAck.msg"
  "msg/Bundle.msg"
  "msg/ClockStatus.msg"
  "srv/Register.srv"
  "srv/StepN.srv"
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
