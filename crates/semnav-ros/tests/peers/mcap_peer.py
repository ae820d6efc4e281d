"""Reads a semnav recording with the MCAP project's own Python reader and its ROS2 decoder (independent of
semnav's Rust code) and prints what it decoded, one JSON line each: first the channels with their schemas,
then every message with its log time and decoded contents. Exits non-zero if anything cannot be read."""

import json
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory


def stamp_ns(header):
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def int8(values):
    return [v - 256 if v > 127 else v for v in values]


def main(path):
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        header = reader.get_header()
        channels = {}
        for c in summary.channels.values():
            schema = summary.schemas[c.schema_id]
            channels[c.topic] = {
                "schema": schema.name,
                "schema_encoding": schema.encoding,
                "message_encoding": c.message_encoding,
            }
        print(json.dumps({"profile": header.profile, "channels": channels}))
        for schema, channel, message, decoded in reader.iter_decoded_messages(log_time_order=False):
            line = {"topic": channel.topic, "log_time": message.log_time}
            if schema.name == "nav_msgs/msg/OccupancyGrid":
                info = decoded.info
                line.update(
                    stamp=stamp_ns(decoded.header),
                    frame_id=decoded.header.frame_id,
                    width=info.width,
                    height=info.height,
                    resolution=info.resolution,
                    origin=[info.origin.position.x, info.origin.position.y],
                    data=int8(list(decoded.data)),
                )
            elif schema.name == "nav_msgs/msg/Path":
                line.update(
                    stamp=stamp_ns(decoded.header),
                    poses=[[p.pose.position.x, p.pose.position.y] for p in decoded.poses],
                )
            elif schema.name == "geometry_msgs/msg/PoseStamped":
                q = decoded.pose.orientation
                line.update(
                    stamp=stamp_ns(decoded.header),
                    xy=[decoded.pose.position.x, decoded.pose.position.y],
                    qzw=[q.z, q.w],
                )
            elif schema.name == "std_msgs/msg/String":
                line.update(data=decoded.data)
            else:
                raise SystemExit(f"unexpected schema {schema.name} on {channel.topic}")
            print(json.dumps(line))


if __name__ == "__main__":
    main(sys.argv[1])
