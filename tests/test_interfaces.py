"""The musel_msgs interfaces are built into the venv and carry the fields the graph relies on."""
import importlib

import pytest

SERVICES = ["Push", "PushBatch", "DescribeTask", "AddExperiences", "Train", "Predict", "TrainingErrors", "Reset",
            "Checkpoint", "Select"]
MESSAGES = ["PushResult", "Experience", "Evaluation", "TrainingStatus", "LearningProgressSnapshot"]


@pytest.mark.parametrize("name", SERVICES)
def test_every_service_response_reports_success_and_message(name):
    srv = getattr(importlib.import_module("musel_msgs.srv"), name)
    response = srv.Response()
    assert response.success is False and response.message == ""


@pytest.mark.parametrize("name", MESSAGES)
def test_messages_import(name):
    msg = getattr(importlib.import_module("musel_msgs.msg"), name)()
    assert msg.get_fields_and_field_types()


def test_the_push_conveniences_match_the_push_tasks_and_the_generic_services_fix_no_size():
    from musel_msgs.srv import AddExperiences, Execute, Predict, PushBatch, Select
    from musel_ros.world.config import WorldConfig

    space = WorldConfig().task_space()
    assert (PushBatch.Request.INPUT_DIM, PushBatch.Response.EFFECT_DIM) == (space.input_dim, space.effect_dim)
    for interface in (AddExperiences.Request, Predict.Request, Predict.Response, Select.Response, Execute.Request):
        assert not [name for name in dir(interface) if name.endswith("_DIM")], interface


def test_messages_serialize_round_trip():
    from rclpy.serialization import deserialize_message, serialize_message

    from musel_msgs.msg import Experience

    exp = Experience(iteration=7, strategy="musel", input_raw=[0.1, 0.5, 0.0], effect=[0.01, -0.02])
    back = deserialize_message(serialize_message(exp), Experience)
    assert back.iteration == 7 and back.strategy == "musel" and list(back.effect) == [0.01, -0.02]
