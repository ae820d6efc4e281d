"""An independent ROS2 peer for semnav's interop tests: real rclpy on Fast DDS (installed from PyPI).

Modes (each prints one JSON object per line on stdout, then exits; errors go to stderr, exit status 1):
  map [--topic T] [--settle S2] --timeout S
                             receive an occupancy grid on T (/map by default; reliable, transient
                             local) and describe the last one heard within S2 s of the first
  robot --start X Y H --goals JSON --plans N --timeout S
                             play the robot: publish the goals (latched) and the pose at 20 Hz; on each
                             non-empty /plan print it, then move the pose to its last point; stop after N
"""

import argparse
import hashlib
import json
import math
import sys
import time

import rclpy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Path
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

LATCHED = QoSProfile(
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
)


def now_ns(node):
    return node.get_clock().now().nanoseconds


def stamp_ns(stamp):
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def emit(obj):
    print(json.dumps(obj), flush=True)


def receive_map(node, topic, timeout_s, settle_s):
    got = []

    def on_map(msg):
        got.append((msg, now_ns(node)))

    node.create_subscription(OccupancyGrid, topic, on_map, LATCHED)
    deadline = time.monotonic() + timeout_s
    while not got and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)
    if not got:
        raise SystemExit(f"no {topic} within {timeout_s} s")
    # A late joiner may be sent earlier values before the current one: take what arrives within
    # settle_s of the first, and describe the last.
    settle = time.monotonic() + settle_s
    while time.monotonic() < settle:
        rclpy.spin_once(node, timeout_sec=0.05)
    msg, received_ns = got[-1]
    data = bytes(b & 0xFF for b in msg.data)
    emit(
        {
            "frame_id": msg.header.frame_id,
            "width": msg.info.width,
            "height": msg.info.height,
            "resolution": msg.info.resolution,
            "origin": [msg.info.origin.position.x, msg.info.origin.position.y],
            "data_sha256": hashlib.sha256(data).hexdigest(),
            "occupied": sum(1 for b in data if b == 100),
            "latency_ms": (received_ns - stamp_ns(msg.header.stamp)) / 1e6,
            "received": len(got),
        }
    )


def play_robot(node, start, goals_json, plans, timeout_s):
    x, y, heading = start
    goals_pub = node.create_publisher(String, "/goals", LATCHED)
    pose_pub = node.create_publisher(PoseStamped, "/pose", 10)
    goals_pub.publish(String(data=goals_json))
    received = []

    def on_plan(msg):
        received.append(msg)

    node.create_subscription(Path, "/plan", on_plan, LATCHED)
    done = 0
    deadline = time.monotonic() + timeout_s
    next_pose = 0.0
    while done < plans and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.01)
        while received:
            msg = received.pop(0)
            points = [[p.pose.position.x, p.pose.position.y] for p in msg.poses]
            if not points:
                continue  # the stop that follows every execution
            emit({"plan": points, "frame_id": msg.header.frame_id})
            done += 1
            x, y = points[-1]
            if len(points) > 1:
                (ax, ay), (bx, by) = points[-2], points[-1]
                heading = math.atan2(by - ay, bx - ax)
        if time.monotonic() >= next_pose:
            next_pose = time.monotonic() + 0.05
            pose_pub.publish(pose_message(node, x, y, heading))
    if done < plans:
        raise SystemExit(f"{done} of {plans} plans within {timeout_s} s")
    # Keep publishing the final pose a little so the other side sees the arrival.
    until = time.monotonic() + 1.0
    while time.monotonic() < until:
        rclpy.spin_once(node, timeout_sec=0.05)
        pose_pub.publish(pose_message(node, x, y, heading))


def pose_message(node, x, y, heading):
    pose = PoseStamped()
    pose.header.frame_id = "map"
    pose.header.stamp = node.get_clock().now().to_msg()
    pose.pose.position.x, pose.pose.position.y = x, y
    pose.pose.orientation.z = math.sin(heading / 2)
    pose.pose.orientation.w = math.cos(heading / 2)
    return pose


def main():
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="mode", required=True)
    m = sub.add_parser("map")
    m.add_argument("--topic", default="/map")
    m.add_argument("--settle", type=float, default=0.0, help="seconds to wait for later values")
    m.add_argument("--timeout", type=float, default=20.0)
    r = sub.add_parser("robot")
    r.add_argument("--start", type=float, nargs=3, required=True)
    r.add_argument("--goals", required=True)
    r.add_argument("--plans", type=int, required=True)
    r.add_argument("--timeout", type=float, default=60.0)
    args = parser.parse_args()
    rclpy.init()
    node = rclpy.create_node("semnav_interop_peer")
    try:
        if args.mode == "map":
            receive_map(node, args.topic, args.timeout, args.settle)
        else:
            play_robot(node, args.start, args.goals, args.plans, args.timeout)
    finally:
        node.destroy_node()
        rclpy.shutdown()


if __name__ == "__main__":
    sys.exit(main())
