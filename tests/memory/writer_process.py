"""A separate process that writes preferences in a loop, for the crash and concurrency tests.

Usage: writer_process.py LOCATION USER PREFIX COUNT [--ack] [--wait] [--not-durable]
Writes keys "PREFIX 0" .. "PREFIX COUNT-1" with regions [PREFIX_region]. With --ack it prints the index
of each preference as soon as `set` has returned (committed); with --wait it prints "ready" after opening
the store and starts writing only when a line arrives on stdin, so several writers start together;
--not-durable opens the store with durable=False.
"""

from __future__ import annotations

import sys

from clarinav.memory import open_store


def main(argv: list[str]) -> int:
    location, user, prefix, count = argv[:4]
    flags = set(argv[4:])
    with open_store(location, durable="--not-durable" not in flags) as store:
        if "--wait" in flags:
            print("ready", flush=True)
            sys.stdin.readline()
        for index in range(int(count)):
            store.set(user, f"{prefix} {index}", [f"{prefix}_region"], "paper", f"utterance {index}")
            if "--ack" in flags:
                print(index, flush=True)
    print("done", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
