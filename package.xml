<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>musel_ros</name>
  <version>0.1.0</version>
  <description>
    MUSEL (Model Uncertainty for Sample-Efficient Learning) as a ROS 2 node graph: a pybullet push world
    (sim_node), an SVDKL effect model (learner_node) and model-uncertainty sample selection (selector_node),
    with a ROS-free core library (musel_ros).
  </description>
  <maintainer email="maintainers@musel-ros.org">MUSEL maintainers</maintainer>
  <license>Apache-2.0</license>

  <depend>rclpy</depend>
  <depend>rcl_interfaces</depend>
  <depend>musel_msgs</depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- pybullet, torch (CPU), gpytorch and mcap have no rosdep keys: scripts/bootstrap.sh installs the pins
       from requirements.txt into the project venv. -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
