"""An independent DDS peer for semnav's interop tests: Eclipse Cyclone DDS (the PyPI wheel bundles the C
library), with the ROS2 message types declared as IDL under their ROS DDS type names.

  map --timeout S    receive one rt/map (reliable, transient local) and describe it as one JSON line
"""

import argparse
import hashlib
import json
import sys
import time
from dataclasses import dataclass

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import float32, float64, int32, sequence, uint8, uint32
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
class Point(IdlStruct, typename="geometry_msgs::msg::dds_::Point_"):
    x: float64
    y: float64
    z: float64


@dataclass
class Quaternion(IdlStruct, typename="geometry_msgs::msg::dds_::Quaternion_"):
    x: float64
    y: float64
    z: float64
    w: float64


@dataclass
class Pose(IdlStruct, typename="geometry_msgs::msg::dds_::Pose_"):
    position: Point
    orientation: Quaternion


@dataclass
class MapMetaData(IdlStruct, typename="nav_msgs::msg::dds_::MapMetaData_"):
    map_load_time: Time
    resolution: float32
    width: uint32
    height: uint32
    origin: Pose


@dataclass
class OccupancyGrid(IdlStruct, typename="nav_msgs::msg::dds_::OccupancyGrid_"):
    header: Header
    info: MapMetaData
    data: sequence[uint8]


def main():
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="mode", required=True)
    m = sub.add_parser("map")
    m.add_argument("--timeout", type=float, default=20.0)
    args = parser.parse_args()

    import os

    participant = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    qos = Qos(
        Policy.Reliability.Reliable(duration(seconds=1)),
        Policy.Durability.TransientLocal,
        Policy.History.KeepLast(1),
    )
    topic = Topic(participant, "rt/map", OccupancyGrid, qos=qos)
    reader = DataReader(participant, topic, qos=qos)
    deadline = time.monotonic() + args.timeout
    while time.monotonic() < deadline:
        samples = reader.take(N=1)
        if samples:
            msg = samples[0]
            data = bytes(msg.data)
            print(
                json.dumps(
                    {
                        "frame_id": msg.header.frame_id,
                        "width": msg.info.width,
                        "height": msg.info.height,
                        "resolution": msg.info.resolution,
                        "origin": [msg.info.origin.position.x, msg.info.origin.position.y],
                        "data_sha256": hashlib.sha256(data).hexdigest(),
                        "occupied": sum(1 for b in data if b == 100),
                    }
                ),
                flush=True,
            )
            return 0
        time.sleep(0.02)
    raise SystemExit(f"no rt/map within {args.timeout} s")


if __name__ == "__main__":
    sys.exit(main())
