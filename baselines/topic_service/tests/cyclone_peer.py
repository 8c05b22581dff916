"""An independent ROS 2 peer for the interoperability tests, written with Cyclone DDS.

Usage: cyclone_peer.py DOMAIN LIMIT_SECONDS MODE, MODE being

- "scan": reads sensor_msgs/msg/LaserScan from rt/scan, printing each scan's fields as one
  JSON line, and writes std_msgs/msg/String on rt/from_cyclone until the Rust side
  acknowledges it (by publishing scans with frame_id "laser_ack") and at least three scans
  have arrived;
- "action": watches DDS discovery for the endpoints of the action /fibonacci, and reads its
  feedback (example_interfaces/action/Fibonacci_FeedbackMessage) and status
  (action_msgs/msg/GoalStatusArray), printing each as a JSON line, until it has seen the
  action's eight topics with ROS 2's type names and three feedback messages; then prints
  the endpoints it saw.

Loopback-only configuration comes from CYCLONEDDS_URI, set by the test.
"""

import json
import sys
import time
from dataclasses import dataclass

from cyclonedds.builtin import (
    BuiltinDataReader,
    BuiltinTopicDcpsPublication,
    BuiltinTopicDcpsSubscription,
)
from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import array, float32, int8, int32, sequence, uint8, uint32
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration


@dataclass
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32
    nanosec: uint32


@dataclass
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time
    frame_id: str


@dataclass
class LaserScan(IdlStruct, typename="sensor_msgs::msg::dds_::LaserScan_"):
    header: Header
    angle_min: float32
    angle_max: float32
    angle_increment: float32
    time_increment: float32
    scan_time: float32
    range_min: float32
    range_max: float32
    ranges: sequence[float32]
    intensities: sequence[float32]


@dataclass
class String(IdlStruct, typename="std_msgs::msg::dds_::String_"):
    data: str


@dataclass
class UUID(IdlStruct, typename="unique_identifier_msgs::msg::dds_::UUID_"):
    uuid: array[uint8, 16]


@dataclass
class FibonacciFeedback(IdlStruct, typename="example_interfaces::action::dds_::Fibonacci_Feedback_"):
    sequence: sequence[int32]


@dataclass
class FibonacciFeedbackMessage(
    IdlStruct, typename="example_interfaces::action::dds_::Fibonacci_FeedbackMessage_"
):
    goal_id: UUID
    feedback: FibonacciFeedback


@dataclass
class GoalInfo(IdlStruct, typename="action_msgs::msg::dds_::GoalInfo_"):
    goal_id: UUID
    stamp: Time


@dataclass
class GoalStatus(IdlStruct, typename="action_msgs::msg::dds_::GoalStatus_"):
    goal_info: GoalInfo
    status: int8


@dataclass
class GoalStatusArray(IdlStruct, typename="action_msgs::msg::dds_::GoalStatusArray_"):
    status_list: sequence[GoalStatus]


def qos(durability=Policy.Durability.Volatile, depth=10) -> Qos:
    return Qos(
        Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)),
        durability,
        Policy.History.KeepLast(depth),
        Policy.DataRepresentation(use_cdrv0_representation=True),
    )


def main() -> int:
    domain = int(sys.argv[1])
    limit = time.monotonic() + float(sys.argv[2])
    participant = DomainParticipant(domain)
    if sys.argv[3] == "action":
        return action(participant, limit)
    return scan(participant, limit)


ACTION_ENDPOINTS = 8


def action(participant: DomainParticipant, limit: float) -> int:
    discovery = [
        BuiltinDataReader(participant, BuiltinTopicDcpsPublication),
        BuiltinDataReader(participant, BuiltinTopicDcpsSubscription),
    ]
    feedback_reader = DataReader(
        participant,
        Topic(participant, "rt/fibonacci/_action/feedback", FibonacciFeedbackMessage),
        qos=qos(),
    )
    status_reader = DataReader(
        participant,
        Topic(participant, "rt/fibonacci/_action/status", GoalStatusArray),
        qos=qos(Policy.Durability.TransientLocal, 1),
    )
    endpoints = set()
    feedback = 0
    while not (len(endpoints) >= ACTION_ENDPOINTS and feedback >= 3):
        if time.monotonic() > limit:
            print(f"timeout: {sorted(endpoints)}, {feedback} feedback", file=sys.stderr)
            return 2
        for reader in discovery:
            for endpoint in reader.take(N=100):
                if "fibonacci" in endpoint.topic_name:
                    endpoints.add((endpoint.topic_name, endpoint.type_name))
        for message in feedback_reader.take(N=10):
            feedback += 1
            print(json.dumps({
                "kind": "feedback",
                "goal_id": list(message.goal_id.uuid),
                "sequence": list(message.feedback.sequence),
            }), flush=True)
        for message in status_reader.take(N=10):
            print(json.dumps({
                "kind": "status",
                "status": [
                    [list(s.goal_info.goal_id.uuid), s.status] for s in message.status_list
                ],
            }), flush=True)
        time.sleep(0.01)
    print(json.dumps({"kind": "endpoints", "endpoints": sorted(endpoints)}), flush=True)
    return 0


def scan(participant: DomainParticipant, limit: float) -> int:
    reliable = qos()
    reader = DataReader(participant, Topic(participant, "rt/scan", LaserScan), qos=reliable)
    writer = DataWriter(participant, Topic(participant, "rt/from_cyclone", String), qos=reliable)
    scans = 0
    acknowledged = False
    next_write = 0.0
    while not (acknowledged and scans >= 3):
        now = time.monotonic()
        if now > limit:
            print(f"timeout: {scans} scans, acknowledged={acknowledged}", file=sys.stderr)
            return 2
        if now >= next_write:
            writer.write(String(data="hello from cyclone"))
            next_write = now + 0.1
        for scan in reader.take(N=10):
            if scan.header.frame_id == "laser_ack":
                acknowledged = True
            scans += 1
            print(json.dumps({
                "sec": scan.header.stamp.sec,
                "nanosec": scan.header.stamp.nanosec,
                "frame_id": scan.header.frame_id,
                "angle_min": scan.angle_min,
                "angle_max": scan.angle_max,
                "angle_increment": scan.angle_increment,
                "time_increment": scan.time_increment,
                "scan_time": scan.scan_time,
                "range_min": scan.range_min,
                "range_max": scan.range_max,
                "ranges": list(scan.ranges),
                "intensities": list(scan.intensities),
            }), flush=True)
        time.sleep(0.01)
    return 0


if __name__ == "__main__":
    sys.exit(main())
