"""model_node: the model a finished run learned (its folder's model.pt, musel_ros.run.trained_model), served to a
planner without the rest of the graph: the learner's Predict (mean, std per effect, sigma) as /musel/model/predict
and the task's description as /musel/model/describe_task, for as long as the node runs.

    ros2 run musel_ros model_node --ros-args -p run_folder:=runs/<id>

A folder that is not a run, a run without a model or a damaged checkpoint stops the node at start with one line
(status 2); a bad request answers success=false with the reason and the node keeps serving.
"""
from __future__ import annotations

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node

from learner_node.node import MAX_ROWS, answer_predict
from musel_msgs.srv import DescribeTask, Predict
from musel_ros import names
from musel_ros.ros.diagnostics import Diagnostics
from musel_ros.ros.node_support import declare_limit, end_process, refuse_undeclared_parameters, run_node, serve
from musel_ros.ros.task_client import description_message
from musel_ros.run.folder import RunFolder
from musel_ros.run.trained_model import load_run


class ModelNode(Node):
    def __init__(self, overrides: dict | None = None, **node_kwargs):
        super().__init__(names.MODEL_NODE, namespace=names.NAMESPACE, **node_kwargs)
        folder = self.declare_parameter("run_folder", (overrides or {}).get("run_folder", ""), ParameterDescriptor(
            description="the finished run whose model.pt this node serves", read_only=True)).value
        self.max_rows = declare_limit(self, "max_rows", MAX_ROWS, "most rows one predict call may carry")
        self.diagnostics = Diagnostics(self, lambda: {"run_folder": folder, "family": self.model.family,
                                                      "samples": self.model.n_samples})
        refuse_undeclared_parameters(self)
        if not folder:
            raise ValueError("model_node needs a run folder: --ros-args -p run_folder:=runs/<id>")
        self.model = load_run(folder)  # ValueError, one line: run_node ends the node with it
        space, record = self.model.task_space, RunFolder(folder).config()
        self.description = description_message(record.get("task_name", record["run"]["task"]),
                                               record.get("world_hash", ""), space)
        serve(self, Predict, f"~/{names.PREDICT}", self.on_predict)
        serve(self, DescribeTask, f"~/{names.DESCRIBE_TASK}", self.on_describe_task)
        self.get_logger().info(f"serving the {self.model.family} model of {folder} ({self.model.n_samples} samples): "
                               f"inputs {', '.join(space.input_names)} -> effects {', '.join(space.effect_names)}")

    def on_predict(self, request, response):
        answer_predict(self.model, self.model.task_space, self.max_rows, request, response)

    def on_describe_task(self, request, response):
        response.description = self.description


def main(args=None):
    end_process(run_node(ModelNode, args=args))


if __name__ == "__main__":
    main()
