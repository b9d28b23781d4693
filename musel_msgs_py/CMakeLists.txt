cmake_minimum_required(VERSION 3.8)
project(musel_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/PushResult.msg"
  "msg/Experience.msg"
  "msg/Evaluation.msg"
  "msg/TrainingStatus.msg"
  "msg/LearningProgressSnapshot.msg"
  "msg/InputDimension.msg"
  "msg/EffectDimension.msg"
  "msg/TaskDescription.msg"
  "msg/GraphState.msg"
  "srv/Push.srv"
  "srv/PushBatch.srv"
  "srv/DescribeTask.srv"
  "srv/Execute.srv"
  "srv/AddExperiences.srv"
  "srv/Train.srv"
  "srv/Predict.srv"
  "srv/Features.srv"
  "srv/JointCovariance.srv"
  "srv/TrainingErrors.srv"
  "srv/Reset.srv"
  "srv/Checkpoint.srv"
  "srv/ExportModel.srv"
  "srv/Select.srv"
  "srv/Lease.srv"
  "srv/ManageGraph.srv"
  "srv/GetGraphState.srv"
  "action/RunExperiment.action"
  DEPENDENCIES builtin_interfaces
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
