"""`clarinav robot send DIR --rosbridge ws://HOST:9090`: drive a Nav2 robot with an exported plan."""

from __future__ import annotations

import argparse


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("robot", help="send an exported plan to a robot",
                                   description="Hand a plan exported with 'clarinav plan ... --export nav2 DIR' "
                                               "to a live robot. Needs: pip install 'clarinav[ros]'.")
    commands = parser.add_subparsers(dest="robot_command", metavar="ACTION", required=True)
    send = commands.add_parser("send", help="send an exported plan to Nav2 over rosbridge",
                               description="Send DIR's plan to Nav2 through rosbridge (FollowPath by default) "
                                           "and print its progress. Exit 0 when Nav2 succeeds, 3 when it "
                                           "cannot be reached or does not complete the task.")
    send.add_argument("directory", metavar="DIR", help="the directory written by --export nav2")
    send.add_argument("--rosbridge", required=True, metavar="ws://HOST:9090", help="the robot's rosbridge server")
    send.add_argument("--mode", choices=("path", "waypoints", "through"), default="path",
                      help="path: FollowPath (default); waypoints: FollowWaypoints; through: NavigateThroughPoses")
    send.add_argument("--laps", type=int, metavar="N", help="laps of an ongoing task's loop (default: forever)")
    send.add_argument("--timeout", type=float, default=600.0, metavar="S", help="seconds to wait for each task")
    send.set_defaults(handler=_send)


def _send(args: argparse.Namespace) -> int:
    from clarinav.ros.rosbridge import send_over_rosbridge

    send_over_rosbridge(args.directory, args.rosbridge, mode=args.mode, laps=args.laps, timeout=args.timeout,
                        say=lambda line: print(line, flush=True))
    return 0
