"""Every name of the node graph, once: namespace, nodes, services and topics.

The nodes create their services and topics under these names, the graph backend and the scripts call them by
these names, and the run log records each topic under the name it has live (so a logged run replays onto the
same topics). ROS-free: plain strings.
"""
from __future__ import annotations

NAMESPACE = "musel"

SIM_NODE, LEARNER_NODE, SELECTOR_NODE, ORCHESTRATOR_NODE = "sim", "learner", "selector", "orchestrator"
NODES = (SIM_NODE, LEARNER_NODE, SELECTOR_NODE)
EXPERIMENT_NODE = "experiment"          # serves the experiment action (experiment_node.node)
MODEL_NODE = "model"                    # serves a finished run's model (learner_node.model_node)
EXPERIMENT_RUN_NODE = "experiment_run"  # the client node of the run an experiment goal runs
LIFECYCLE_MANAGER_NODE = "lifecycle_manager"  # brings the managed nodes up in order (musel_ros.ros.lifecycle_manager)


def node_path(node: str) -> str:
    """Fully qualified name of one of the graph's nodes: /musel/<node>."""
    return f"/{NAMESPACE}/{node}"


def _under(node: str, name: str) -> str:
    return f"{node_path(node)}/{name}"


# Services (relative names: what the node creates as ~/<name>).
PUSH, PUSH_BATCH, DESCRIBE_TASK, EXECUTE = "push", "push_batch", "describe_task", "execute"
ADD_EXPERIENCES, TRAIN, PREDICT, FEATURES, TRAINING_ERRORS, RESET = (
    "add_experiences", "train", "predict", "features", "training_errors", "reset")
JOINT_COVARIANCE = "joint_covariance"
SAVE_CHECKPOINT, LOAD_CHECKPOINT, EXPORT_MODEL = "save_checkpoint", "load_checkpoint", "export_model"
ACQUIRE_GRAPH, RELEASE_GRAPH = "acquire_graph", "release_graph"
SELECT = "select"

PUSH_SERVICE = _under(SIM_NODE, PUSH)
PUSH_BATCH_SERVICE = _under(SIM_NODE, PUSH_BATCH)
DESCRIBE_TASK_SERVICE = _under(SIM_NODE, DESCRIBE_TASK)   # the task's node: sim_node, or any (examples/)
ADD_EXPERIENCES_SERVICE = _under(LEARNER_NODE, ADD_EXPERIENCES)
TRAIN_SERVICE = _under(LEARNER_NODE, TRAIN)
PREDICT_SERVICE = _under(LEARNER_NODE, PREDICT)
FEATURES_SERVICE = _under(LEARNER_NODE, FEATURES)
JOINT_COVARIANCE_SERVICE = _under(LEARNER_NODE, JOINT_COVARIANCE)
TRAINING_ERRORS_SERVICE = _under(LEARNER_NODE, TRAINING_ERRORS)
RESET_SERVICE = _under(LEARNER_NODE, RESET)
SAVE_CHECKPOINT_SERVICE = _under(LEARNER_NODE, SAVE_CHECKPOINT)
LOAD_CHECKPOINT_SERVICE = _under(LEARNER_NODE, LOAD_CHECKPOINT)
EXPORT_MODEL_SERVICE = _under(LEARNER_NODE, EXPORT_MODEL)       # the model as a checkpoint's bytes (run folders)
ACQUIRE_GRAPH_SERVICE = _under(LEARNER_NODE, ACQUIRE_GRAPH)   # the graph's lease (musel_ros.lease) is the learner's
RELEASE_GRAPH_SERVICE = _under(LEARNER_NODE, RELEASE_GRAPH)
SELECT_SERVICE = _under(SELECTOR_NODE, SELECT)

MANAGE_GRAPH, GET_GRAPH_STATE = "manage_graph", "get_graph_state"
MANAGE_GRAPH_SERVICE = _under(LIFECYCLE_MANAGER_NODE, MANAGE_GRAPH)
GET_GRAPH_STATE_SERVICE = _under(LIFECYCLE_MANAGER_NODE, GET_GRAPH_STATE)
GRAPH_STATE_TOPIC = f"/{NAMESPACE}/graph_state"  # the managed graph's state, latched (musel_msgs/GraphState)

DIAGNOSTICS_TOPIC = "/diagnostics"  # every node's health (musel_ros.ros.diagnostics), where ROS tools look
RUN_EXPERIMENT_ACTION = f"/{NAMESPACE}/run_experiment"   # musel_msgs/action/RunExperiment
ACTION_SEND_GOAL = f"{RUN_EXPERIMENT_ACTION}/_action/send_goal"  # the service an action server offers first

def sim_node(index: int) -> str:
    """Graph name of the index-th of several sim nodes (the k pushes of an iteration are spread over them):
    sim, sim_1, sim_2, ... so that one sim is the plain /musel/sim."""
    if index < 0:
        raise ValueError(f"a sim node index is >= 0, got {index}")
    return SIM_NODE if index == 0 else f"{SIM_NODE}_{index}"


def task_node_services(index: int) -> tuple[str, str]:
    """describe_task and execute of the index-th task node: what every task's node serves (push and push_batch
    are the push tasks' conveniences)."""
    return tuple(_under(sim_node(index), name) for name in (DESCRIBE_TASK, EXECUTE))


def services_of_node(node: str) -> tuple[str, ...]:
    """Every service a graph node serves: sim, sim_<i>, learner, selector, experiment (its action's goal
    service) or model; ValueError for another name."""
    if node in SERVICES_OF_NODE:
        return SERVICES_OF_NODE[node]
    prefix, _, index = node.partition("_")
    if prefix == SIM_NODE and index.isdigit() and int(index) > 0:
        return task_node_services(int(index))
    raise ValueError(f"no graph node {node!r}: sim, sim_<i> (i >= 1), learner, selector, experiment or model")


SERVICES_OF_NODE = {
    SIM_NODE: task_node_services(0),
    LEARNER_NODE: (ADD_EXPERIENCES_SERVICE, TRAIN_SERVICE, PREDICT_SERVICE, FEATURES_SERVICE,
                   JOINT_COVARIANCE_SERVICE, TRAINING_ERRORS_SERVICE, RESET_SERVICE, SAVE_CHECKPOINT_SERVICE, LOAD_CHECKPOINT_SERVICE, EXPORT_MODEL_SERVICE,
                   ACQUIRE_GRAPH_SERVICE, RELEASE_GRAPH_SERVICE),
    SELECTOR_NODE: (SELECT_SERVICE,),
    EXPERIMENT_NODE: (ACTION_SEND_GOAL,),
    MODEL_NODE: (_under(MODEL_NODE, PREDICT), _under(MODEL_NODE, DESCRIBE_TASK)),
}

# Topics, live and logged under the same names.
TRAINING_STATUS, LEARNING_PROGRESS = "training_status", "learning_progress"
TRAINING_STATUS_TOPIC = _under(LEARNER_NODE, TRAINING_STATUS)      # one message per training round
LEARNING_PROGRESS_TOPIC = _under(SELECTOR_NODE, LEARNING_PROGRESS)  # LP of every region after an LP update
EXPERIENCE_TOPIC = f"/{NAMESPACE}/experience"                      # the orchestrator: every experience
EVALUATION_TOPIC = f"/{NAMESPACE}/evaluation"                      # the orchestrator: every test-RMSE evaluation
SCENE_TOPIC = f"/{NAMESPACE}/scene"              # the orchestrator: table, walls, allowed region (MarkerArray, latched)
MARKERS_TOPIC = f"/{NAMESPACE}/markers"          # the orchestrator: every iteration's candidates and pushes (MarkerArray)
LP_MARKERS_TOPIC = f"/{NAMESPACE}/lp_markers"    # the orchestrator: the LP regions at each logged snapshot (MarkerArray)

# Logs written before the logged names were made the live ones spelled two topics differently.
LEGACY_TOPICS = {"/musel/training_status": TRAINING_STATUS_TOPIC,
                 "/musel/learning_progress": LEARNING_PROGRESS_TOPIC}

# Starts the message of a response that failed because a node behind the answering one is gone (not because the
# request was bad), so that callers know that waiting for the graph and retrying can help.
UNAVAILABLE = "unavailable:"
# Starts the message of a response that failed on the node's side (an exception no handler expected), not because
# the request was bad: another node of the same kind may answer it (musel_ros.ros.node_support.serve).
INTERNAL_ERROR = "internal error:"
