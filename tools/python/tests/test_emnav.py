"""The `emnav` module's graphs against an independent reading of the connectivity files
(R2R's load_nav_graphs and Dijkstra on euclidean edge lengths)."""
import math
import random

import pytest

import emnav
from conftest import load_graph, shortest_path


def check_graph(folder, scan, pairs=40):
    g = emnav.load_graph(folder / f"{scan}_connectivity.json")
    pos, nbrs = load_graph(folder, scan)
    assert g.scan == scan and sorted(g.ids) == sorted(pos) and len(g) == len(pos)
    for vp in pos:
        assert g.position(vp) == pytest.approx(pos[vp], abs=1e-4)
        assert set(g.neighbors(vp)) == nbrs[vp]
    rng = random.Random(3)
    for _ in range(pairs):
        a, b = rng.choice(sorted(pos)), rng.choice(sorted(pos))
        ref = shortest_path(nbrs, pos, a, b)
        if ref is None:
            assert g.distance(a, b) is None and g.shortest_path(a, b) == []
            continue
        length = sum(math.dist(pos[u], pos[v]) for u, v in zip(ref, ref[1:]))
        assert g.distance(a, b) == pytest.approx(length, rel=1e-5, abs=1e-5)
        path = g.shortest_path(a, b)
        assert path[0] == a and path[-1] == b
        assert g.path_length(path) == pytest.approx(length, rel=1e-5, abs=1e-5)


def test_generated_graph(generated):
    folder, scan, _ = generated
    check_graph(folder, scan)


def test_matterport_graphs(matterport):
    graphs = emnav.load_graphs(matterport)
    assert len(graphs) == len(list(matterport.glob("*_connectivity.json")))
    for scan in sorted(graphs)[:5]:
        check_graph(matterport, scan)


def test_bad_ids_raise(matterport):
    scan = sorted(p.name[: -len("_connectivity.json")] for p in matterport.glob("*_connectivity.json"))[0]
    g = emnav.load_graph(matterport / f"{scan}_connectivity.json")
    with pytest.raises(ValueError, match="nope"):
        g.distance("nope", g.ids[0])
    with pytest.raises(ValueError, match="missingScan"):
        emnav.load_graphs(matterport, ["missingScan"])
    assert "nope" not in g


def test_import_does_not_load_libtorch():
    import subprocess
    import sys

    code = "import emnav, MatterSim; print(open('/proc/self/maps').read())"
    maps = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout
    assert "libtorch" not in maps and "libc10" not in maps
