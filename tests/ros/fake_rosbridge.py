"""A local stand-in for rosbridge_server: a websocket server (autobahn, the library roslibpy uses) that
answers each `send_action_goal` with two feedback messages and a result, and records the goals."""

from __future__ import annotations

import asyncio
import json
import socket
import threading

from autobahn.asyncio.websocket import WebSocketServerFactory, WebSocketServerProtocol

FEEDBACK = {
    "/follow_path": [{"distance_to_goal": 2.5, "speed": 0.4}, {"distance_to_goal": 0.5, "speed": 0.4}],
    "/follow_waypoints": [{"current_waypoint": 0}, {"current_waypoint": 1}],
    "/navigate_through_poses": [{"distance_remaining": 3.0}, {"distance_remaining": 1.0}],
}


class FakeRosbridge:
    """Serve on 127.0.0.1 in a thread; `goals` lists every goal received; `status` is the result sent."""

    def __init__(self, status: int = 4) -> None:
        self.goals: list[dict] = []
        self.status = status
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            self.port = probe.getsockname()[1]
        self.loop = asyncio.new_event_loop()
        self.ready = threading.Event()
        self.thread = threading.Thread(target=self._serve, daemon=True)

    @property
    def url(self) -> str:
        return f"ws://127.0.0.1:{self.port}"

    def __enter__(self) -> FakeRosbridge:
        self.thread.start()
        self.ready.wait(10)
        return self

    def __exit__(self, *exc: object) -> None:
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(10)

    def _serve(self) -> None:
        bridge = self

        class Protocol(WebSocketServerProtocol):
            def onMessage(self, payload: bytes, isBinary: bool) -> None:  # noqa: N802, N803
                message = json.loads(payload.decode("utf-8"))
                if message.get("op") != "send_action_goal":
                    return
                bridge.goals.append(message)
                name = message["action"]
                for values in FEEDBACK.get(name, []):
                    self.sendMessage(json.dumps({"op": "action_feedback", "id": message["id"], "action": name,
                                                 "values": values}).encode("utf-8"))
                self.sendMessage(json.dumps({"op": "action_result", "id": message["id"], "action": name,
                                             "values": {}, "status": bridge.status,
                                             "result": bridge.status == 4}).encode("utf-8"))

        asyncio.set_event_loop(self.loop)
        factory = WebSocketServerFactory(self.url)
        factory.protocol = Protocol
        server = self.loop.run_until_complete(self.loop.create_server(factory, "127.0.0.1", self.port))
        self.ready.set()
        try:
            self.loop.run_forever()
        finally:
            server.close()
