#!/usr/bin/python3
"""Self time per operator of a LibTorch profiler trace (`emnav bench train --profile FILE`).

  tools/profile_summary.py FILE [TOP]

A Chrome trace of complete ("X") events: an event's self time is its duration less that of the
events nested directly inside it (same thread). Prints the TOP operators by self time, with
their call counts and the mean microseconds a call.
"""
import collections
import json
import sys


def main():
    path = sys.argv[1]
    top = int(sys.argv[2]) if len(sys.argv) > 2 else 25
    events = [e for e in json.load(open(path)) if e.get("ph") == "X"]
    by_thread = collections.defaultdict(list)
    for e in events:
        by_thread[e.get("tid")].append(e)
    self_us = collections.Counter()
    calls = collections.Counter()
    total = 0.0
    for evs in by_thread.values():
        evs.sort(key=lambda e: (e["ts"], -e["dur"]))
        stack = []  # [end, name, child time]
        def close(until):
            while stack and stack[-1][0] <= until:
                end, name, child, dur = stack.pop()
                self_us[name] += dur - child
                if stack:
                    stack[-1][2] += dur
        for e in evs:
            close(e["ts"])
            stack.append([e["ts"] + e["dur"], e["name"], 0.0, e["dur"]])
            calls[e["name"]] += 1
        close(float("inf"))
    total = sum(self_us.values())
    print(f"{'operator':44} {'self ms':>9} {'share':>6} {'calls':>8} {'us/call':>8}")
    for name, us in self_us.most_common(top):
        print(f"{name[:44]:44} {us / 1e3:9.1f} {100 * us / total:5.1f}% {calls[name]:8d} {us / calls[name]:8.1f}")
    print(f"{'all':44} {total / 1e3:9.1f}        {sum(calls.values()):8d}")


if __name__ == "__main__":
    main()
