"""The generated Python messages import, carry their constants and round-trip."""

import io

from swipebot_msgs.msg import NavigationState, SemanticObject, SemanticObjectArray, WheelCurrents
from swipebot_msgs.srv import LoadScenario, LoadScenarioRequest, SetObjectState


def round_trip(msg):
    buf = io.BytesIO()
    msg.serialize(buf)
    out = type(msg)()
    out.deserialize(buf.getvalue())
    return out


def test_semantic_object_array_round_trip():
    array = SemanticObjectArray()
    array.header.frame_id = "map"
    array.objects.append(
        SemanticObject(id=3, class_id=1, class_name="box", push_cost=4.0, state=SemanticObject.STATE_TOO_HEAVY)
    )
    back = round_trip(array)
    assert back.header.frame_id == "map"
    assert back.objects[0].class_name == "box"
    assert back.objects[0].state == SemanticObject.STATE_TOO_HEAVY


def test_constants_and_types():
    assert NavigationState.MODE_PUSHING == 3
    assert SemanticObject.STATE_FRAGILE == 3
    assert WheelCurrents._type == "swipebot_msgs/WheelCurrents"
    assert SetObjectState._type == "swipebot_msgs/SetObjectState"
    assert round_trip(LoadScenarioRequest(scenario="paper_1")).scenario == "paper_1"
    assert LoadScenario._request_class is LoadScenarioRequest
