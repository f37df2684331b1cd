#!/usr/bin/env python3
"""Agent-steps per second of MatterSim's loop (makeAction + getState), from Python and, in the
same run, the same loop in C++ (Simulator._benchmarkLoop: the class the module wraps), so the
ratio is the Python binding's cost. Rendering off by default; --dataset HOUSES renders RGB
(<scan>/house.glb) at --size and the Python loop reads every state's image as numpy.
   PYTHONPATH=build/python /usr/bin/python3 tools/python/bench_mattersim.py GRAPH_DIR
       [--batch 64] [--dataset HOUSES --size 640x480]"""
import argparse
import json
import math
import random
import time
from pathlib import Path

import numpy as np

import MatterSim

ap = argparse.ArgumentParser()
ap.add_argument("graphs", help="a folder of <scan>_connectivity.json")
ap.add_argument("--batch", type=int, default=64)
ap.add_argument("--seconds", type=float, default=3.0)
ap.add_argument("--dataset", help="houses folder (<scan>/house.glb): render RGB")
ap.add_argument("--size", default="640x480")
args = ap.parse_args()
w, h = (int(v) for v in args.size.split("x"))

scans = sorted(p.name[: -len("_connectivity.json")] for p in Path(args.graphs).glob("*_connectivity.json"))


def simulator():
    sim = MatterSim.Simulator()
    sim.setRenderingEnabled(bool(args.dataset))
    if args.dataset:
        sim.setDatasetPath(args.dataset)
    sim.setDiscretizedViewingAngles(True)
    sim.setCameraResolution(w, h)
    sim.setCameraVFOV(math.radians(60))
    sim.setBatchSize(args.batch)
    sim.setNavGraphPath(args.graphs)
    sim.initialize()
    # Start points: the first connected viewpoint of each scan, round robin.
    starts = []
    for i in range(args.batch):
        scan = scans[i % len(scans)]
        entries = json.loads((Path(args.graphs) / f"{scan}_connectivity.json").read_text())
        vp = next(e["image_id"] for e in entries if e["included"] and sum(e["unobstructed"]) > 0)
        starts.append((scan, vp))
    sim.newEpisode([s for s, _ in starts], [v for _, v in starts], [0.0] * args.batch, [0.0] * args.batch)
    return sim


def python_loop(sim):
    rng = random.Random(1)
    states = sim.getState()
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < args.seconds:
        # An agent's choice: a random navigable location, or a turn when only "stay" is offered.
        idx = [rng.randrange(len(s.navigableLocations)) for s in states]
        sim.makeAction(idx, [1.0 if i == 0 else 0.0 for i in idx], [0.0] * args.batch)
        states = sim.getState()
        if args.dataset:
            for s in states:
                np.array(s.rgb, copy=False)
        steps += args.batch
    return steps / (time.perf_counter() - t0)


py_rate = python_loop(simulator())
cpp_rate = simulator()._benchmarkLoop(args.seconds)
what = f"RGB {w}x{h}" if args.dataset else "rendering off"
print(f"MatterSim makeAction+getState, batch {args.batch}, {what}: Python {py_rate:,.0f} agent-steps/s, "
      f"C++ {cpp_rate:,.0f} agent-steps/s, C++/Python {cpp_rate / py_rate:.2f}x")
