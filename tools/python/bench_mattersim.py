#!/usr/bin/env python3
"""Agent-steps per second of MatterSim's loop (makeAction + getState, rendering off).
   PYTHONPATH=build/python /usr/bin/python3 tools/python/bench_mattersim.py GRAPH_DIR [--batch 64]"""
import argparse
import json
import math
import random
import time
from pathlib import Path

import MatterSim

ap = argparse.ArgumentParser()
ap.add_argument("graphs", help="a folder of <scan>_connectivity.json")
ap.add_argument("--batch", type=int, default=64)
ap.add_argument("--seconds", type=float, default=3.0)
args = ap.parse_args()

scans = sorted(p.name[: -len("_connectivity.json")] for p in Path(args.graphs).glob("*_connectivity.json"))
sim = MatterSim.Simulator()
sim.setRenderingEnabled(False)
sim.setDiscretizedViewingAngles(True)
sim.setCameraResolution(640, 480)
sim.setCameraVFOV(math.radians(60))
sim.setBatchSize(args.batch)
sim.setNavGraphPath(args.graphs)
sim.initialize()

# Start points: the first viewpoint each scan's simulator accepts (any node of its graph).
starts = []
for i in range(args.batch):
    scan = scans[i % len(scans)]
    entries = json.loads((Path(args.graphs) / f"{scan}_connectivity.json").read_text())
    vp = next(e["image_id"] for e in entries if e["included"] and sum(e["unobstructed"]) > 0)
    starts.append((scan, vp))
sim.newEpisode([s for s, _ in starts], [v for _, v in starts], [0.0] * args.batch, [0.0] * args.batch)

rng = random.Random(1)
states = sim.getState()
steps, t0 = 0, time.perf_counter()
while time.perf_counter() - t0 < args.seconds:
    # An agent's choice: a random navigable location, or a turn when only "stay" is offered.
    idx = [rng.randrange(len(s.navigableLocations)) for s in states]
    sim.makeAction(idx, [1.0 if i == 0 else 0.0 for i in idx], [0.0] * args.batch)
    states = sim.getState()
    steps += args.batch
dt = time.perf_counter() - t0
print(f"MatterSim makeAction+getState, batch {args.batch}, rendering off: {steps / dt:,.0f} agent-steps/s")
