"""A plain WebSocket client of the Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1), written
from the protocol's specification with the `websockets` package alone: connects to URL, subscribes to the
TOPICS given as they are advertised, and collects their messages until the server closes the connection.
Prints one JSON object: the subprotocol, each topic's schema name, each topic's messages as
[log time in ns, payload in hex], and the wall-clock spread of their arrival in seconds."""

import asyncio
import json
import struct
import sys
import time

import websockets


async def main(url, topics):
    async with websockets.connect(url, subprotocols=["foxglove.websocket.v1"], max_size=None) as ws:
        schemas, by_subscription, messages, arrivals = {}, {}, {t: [] for t in topics}, []
        try:
            while True:
                frame = await asyncio.wait_for(ws.recv(), timeout=60)
                if isinstance(frame, str):
                    op = json.loads(frame)
                    if op.get("op") == "advertise":
                        subscribe = []
                        for c in op["channels"]:
                            if c["topic"] in topics and c["topic"] not in schemas:
                                schemas[c["topic"]] = c["schemaName"]
                                sid = len(by_subscription) + 1
                                by_subscription[sid] = c["topic"]
                                subscribe.append({"id": sid, "channelId": c["id"]})
                        if subscribe:
                            await ws.send(json.dumps({"op": "subscribe", "subscriptions": subscribe}))
                elif frame[0] == 0x01:
                    sid, log_time = struct.unpack_from("<IQ", frame, 1)
                    messages[by_subscription[sid]].append([log_time, frame[13:].hex()])
                    arrivals.append(time.monotonic())
        except websockets.ConnectionClosed:
            pass
        print(json.dumps({
            "subprotocol": ws.subprotocol,
            "schemas": schemas,
            "messages": messages,
            "spread_s": (arrivals[-1] - arrivals[0]) if arrivals else 0.0,
        }))


if __name__ == "__main__":
    asyncio.run(main(sys.argv[1], sys.argv[2:]))
