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


def test_batch_shapes_match_the_core():
    from musel_msgs.srv import Predict, PushBatch
    from musel_ros.task import EFFECT_DIM, INPUT_DIM

    assert PushBatch.Request.INPUT_DIM == INPUT_DIM == Predict.Request.INPUT_DIM
    assert PushBatch.Response.EFFECT_DIM == EFFECT_DIM == Predict.Response.EFFECT_DIM


def test_messages_serialize_round_trip():
    from rclpy.serialization import deserialize_message, serialize_message

    from musel_msgs.msg import Experience

    exp = Experience(iteration=7, strategy="musel", input_raw=[0.1, 0.5, 0.0], effect=[0.01, -0.02])
    back = deserialize_message(serialize_message(exp), Experience)
    assert back.iteration == 7 and back.strategy == "musel" and list(back.effect) == [0.01, -0.02]
