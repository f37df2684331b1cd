"""Fixtures for the Python modules' tests: a generated house's graph and the real
Matterport graphs. Run from ctest (tests/CMakeLists.txt sets PYTHONPATH, EMNAV_BINARY and
EMNAV_SHARED_DATA), or by hand with those set."""
import json
import os
import subprocess
from pathlib import Path

import pytest


def load_graph(folder, scan):
    """The graph as R2R's load_nav_graphs reads it: included viewpoints with an
    unobstructed link; {id: (x, y, z)} and {id: set(neighbours)}."""
    entries = json.loads((Path(folder) / f"{scan}_connectivity.json").read_text())
    pos, nbrs = {}, {}
    for e in entries:
        if not e["included"]:
            continue
        for j, ok in enumerate(e["unobstructed"]):
            other = entries[j]
            if ok and other["included"]:
                nbrs.setdefault(e["image_id"], set()).add(other["image_id"])
                nbrs.setdefault(other["image_id"], set()).add(e["image_id"])
    for e in entries:
        if e["image_id"] in nbrs:
            p = e["pose"]
            pos[e["image_id"]] = (p[3], p[7], p[11])
    return pos, nbrs


def shortest_path(nbrs, pos, a, b):
    """Dijkstra on euclidean edge lengths (as R2R); the list of ids a..b, None if unreachable."""
    import heapq

    dist, prev, heap = {a: 0.0}, {}, [(0.0, a)]
    while heap:
        d, u = heapq.heappop(heap)
        if u == b:
            break
        if d > dist[u]:
            continue
        for v in nbrs[u]:
            nd = d + sum((p - q) ** 2 for p, q in zip(pos[u], pos[v])) ** 0.5
            if nd < dist.get(v, float("inf")):
                dist[v], prev[v] = nd, u
                heapq.heappush(heap, (nd, v))
    if b not in dist:
        return None
    path = [b]
    while path[-1] != a:
        path.append(prev[path[-1]])
    return path[::-1]


@pytest.fixture(scope="session")
def generated(tmp_path_factory):
    """(graph folder, scan, houses folder) of one small generated house."""
    emnav = os.environ.get("EMNAV_BINARY")
    if not emnav or not Path(emnav).exists():
        pytest.skip("EMNAV_BINARY is not set to the emnav program (run through ctest)")
    root = tmp_path_factory.mktemp("house")
    subprocess.run([emnav, "gen-houses", "--count", "1", "--seed", "5", "--out", str(root / "houses")],
                   check=True, capture_output=True)
    scan = next(p.name for p in (root / "houses").iterdir() if (p / "house.glb").exists())
    subprocess.run([emnav, "graph", "--scene", str(root / "houses" / scan / "house.glb"), "--out",
                    str(root / "graphs")], check=True, capture_output=True)
    return root / "graphs", scan, root / "houses"


@pytest.fixture(scope="session")
def matterport():
    """The real Matterport connectivity folder in ../shared/data."""
    base = Path(os.environ.get("EMNAV_SHARED_DATA", Path(__file__).resolve().parents[4] / "shared" / "data"))
    folder = base / "mp3d" / "connectivity"
    if not any(folder.glob("*_connectivity.json")):
        pytest.skip(f"no Matterport graphs in {folder} (the real-data tests need ../shared/data)")
    return folder


@pytest.fixture(scope="session")
def toy_run(tmp_path_factory):
    """(run folder, task folder, features file) of a 2-iteration training run on 4 small
    generated houses, made with the emnav program."""
    emnav = os.environ.get("EMNAV_BINARY")
    if not emnav or not Path(emnav).exists():
        pytest.skip("EMNAV_BINARY is not set to the emnav program (run through ctest)")
    if subprocess.run([emnav, "train", "--help"], capture_output=True).returncode != 0:
        pytest.skip("emnav was built without the agent (-DEMNAV_WITH_AGENT=OFF): no training run")
    root = tmp_path_factory.mktemp("toy")
    houses, tasks, features, run = root / "houses", root / "tasks", root / "features", root / "run"

    def emnav_run(*args):
        subprocess.run([emnav, *args], check=True, capture_output=True)

    emnav_run("gen-houses", "--count", "4", "--seed", "2", "--out", str(houses))
    emnav_run("gen-tasks", "--houses", str(houses), "--out", str(tasks), "--vln-per-house", "3", "--ndh-per-house",
              "1")
    emnav_run("features", "--no-progress", "--houses", str(houses), "--graphs", str(tasks / "graphs"), "--out",
              str(features), "--width", "32", "--height", "24", "--epochs", "1", "--views-per-node", "2", "--threads",
              "2")
    emnav_run("train", "--houses", str(houses), "--tasks", str(tasks), "--features", str(features / "features.bin"),
              "--out", str(run), "--iterations", "2", "--batch-size", "4", "--eval-every", "2", "--eval-splits",
              "val_unseen", "--threads", "1")
    return run, tasks, features / "features.bin"
