"""An independent ROS 2 peer for the interoperability test, written with Cyclone DDS.

Reads sensor_msgs/msg/LaserScan from rt/scan, printing each scan's fields as one JSON line,
and writes std_msgs/msg/String on rt/from_cyclone until the Rust side acknowledges it (by
publishing scans with frame_id "laser_ack") and at least three scans have arrived.
Loopback-only configuration comes from CYCLONEDDS_URI, set by the test.
"""

import json
import sys
import time
from dataclasses import dataclass

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import float32, int32, sequence, uint32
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


def main() -> int:
    domain = int(sys.argv[1])
    limit = time.monotonic() + float(sys.argv[2])
    qos = Qos(
        Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)),
        Policy.Durability.Volatile,
        Policy.History.KeepLast(10),
        Policy.DataRepresentation(use_cdrv0_representation=True),
    )
    participant = DomainParticipant(domain)
    reader = DataReader(participant, Topic(participant, "rt/scan", LaserScan), qos=qos)
    writer = DataWriter(participant, Topic(participant, "rt/from_cyclone", String), qos=qos)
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
