"""The MatterSim compatibility module against MatterSim's documented behaviour, on a
generated house's graph and on the real Matterport graphs (graphs only: rendering off)."""
import json
import math
import os
import random
import subprocess
import sys

import numpy as np
import pytest

import MatterSim
from conftest import load_graph, shortest_path

STEP = math.radians(30)


def make_sim(folder, batch=1, discretized=True, restricted=True, rendering=False):
    sim = MatterSim.Simulator()
    sim.setRenderingEnabled(rendering)
    sim.setDiscretizedViewingAngles(discretized)
    sim.setRestrictedNavigation(restricted)
    sim.setCameraResolution(640, 480)
    sim.setCameraVFOV(math.radians(60))
    sim.setBatchSize(batch)
    sim.setNavGraphPath(str(folder))
    sim.initialize()
    return sim


def scans_of(folder, n):
    return sorted(p.name[: -len("_connectivity.json")] for p in folder.glob("*_connectivity.json"))[:n]


def walk(sim, pos, nbrs, path):
    """Follows `path` through navigableLocations, turning right until the next hop is in
    view, as a shortest-path agent over MatterSim does; returns the viewpoints visited."""
    visited = [sim.getState()[0].location.viewpointId]
    for target in path[1:]:
        for _ in range(12):
            state = sim.getState()[0]
            ids = [loc.viewpointId for loc in state.navigableLocations]
            if target in ids:
                break
            sim.makeAction([0], [1.0], [0.0])
        assert target in ids, f"{target} never came into view from {visited[-1]}"
        loc = state.navigableLocations[ids.index(target)]
        here = pos[visited[-1]]
        assert loc.rel_distance == pytest.approx(math.dist(here, pos[target]), abs=1e-4)
        assert (loc.x, loc.y, loc.z) == pytest.approx(pos[target], abs=1e-4)
        sim.makeAction([ids.index(target)], [0.0], [0.0])
        visited.append(sim.getState()[0].location.viewpointId)
    return visited


def check_walks(folder, scan, pairs):
    pos, nbrs = load_graph(folder, scan)
    rng = random.Random(7)
    ids = sorted(pos)
    sim = make_sim(folder)
    walked = 0
    for _ in range(pairs):
        a, b = rng.choice(ids), rng.choice(ids)
        path = shortest_path(nbrs, pos, a, b)
        if path is None:
            continue
        sim.newEpisode([scan], [a], [rng.uniform(0, 2 * math.pi)], [0.0])
        assert walk(sim, pos, nbrs, path) == path
        assert sim.getState()[0].location.viewpointId == b
        walked += 1
    assert walked > 0


def sweep(folder, scan, vps):
    """MatterSim's feature-precomputation loop over the 36 views, the whole scan as one batch."""
    sim = make_sim(folder, batch=len(vps))
    n = len(vps)
    for ix in range(36):
        if ix == 0:
            sim.newEpisode([scan] * n, vps, [0] * n, [math.radians(-30)] * n)
        elif ix % 12 == 0:
            sim.makeAction([0] * n, [1.0] * n, [1.0] * n)
        else:
            sim.makeAction([0] * n, [1.0] * n, [0] * n)
        for vp, state in zip(vps, sim.getState()):
            assert state.viewIndex == ix
            assert state.location.viewpointId == vp
            assert state.heading == pytest.approx((ix % 12) * STEP, abs=1e-5)
            assert state.elevation == pytest.approx((ix // 12 - 1) * STEP, abs=1e-5)
            assert state.step == ix


def test_import_does_not_load_libtorch():
    code = "import MatterSim; print(open('/proc/self/maps').read())"
    maps = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout
    assert "libtorch" not in maps and "libc10" not in maps


def test_generated_shortest_paths(generated):
    folder, scan, _ = generated
    check_walks(folder, scan, 20)


def test_generated_36_view_sweep(generated):
    folder, scan, _ = generated
    pos, _ = load_graph(folder, scan)
    sweep(folder, scan, sorted(pos))


def test_matterport_shortest_paths(matterport):
    for scan in scans_of(matterport, 3):
        check_walks(matterport, scan, 15)


def test_matterport_36_view_sweep(matterport):
    scan = scans_of(matterport, 1)[0]
    pos, _ = load_graph(matterport, scan)
    sweep(matterport, scan, sorted(pos))


def test_navigable_locations(matterport):
    scan = scans_of(matterport, 1)[0]
    pos, nbrs = load_graph(matterport, scan)
    half_hfov = math.atan(math.tan(math.radians(30)) * 640 / 480)
    free = make_sim(matterport, restricted=False)
    limited = make_sim(matterport)
    for vp in sorted(pos)[:20]:
        for heading in (0.0, 2.0):
            for sim in (free, limited):
                sim.newEpisode([scan], [vp], [heading], [0.0])
            state = free.getState()[0]
            locs = state.navigableLocations
            assert locs[0].viewpointId == vp == state.location.viewpointId
            assert (locs[0].rel_heading, locs[0].rel_elevation, locs[0].rel_distance) == (0, 0, 0)
            assert {loc.viewpointId for loc in locs[1:]} == nbrs[vp]
            angles = [loc.rel_heading**2 + loc.rel_elevation**2 for loc in locs[1:]]
            assert angles == sorted(angles)
            in_view = {loc.viewpointId for loc in locs[1:] if abs(loc.rel_heading) <= half_hfov}
            assert {loc.viewpointId for loc in limited.getState()[0].navigableLocations[1:]} == in_view
            entries = json.loads((matterport / f"{scan}_connectivity.json").read_text())
            file_ix = {e["image_id"]: i for i, e in enumerate(entries)}
            for loc in locs:
                assert loc.ix == file_ix[loc.viewpointId]  # MatterSim's ix: the file's entry
            for loc in locs[1:]:
                dx, dy = pos[loc.viewpointId][0] - pos[vp][0], pos[loc.viewpointId][1] - pos[vp][1]
                rel = (math.atan2(dx, dy) - state.heading + math.pi) % (2 * math.pi) - math.pi
                assert math.isclose(math.cos(rel - loc.rel_heading), 1.0, abs_tol=1e-6)


def test_discretized_turns_and_elevation_limits(matterport):
    scan = scans_of(matterport, 1)[0]
    vp = sorted(load_graph(matterport, scan)[0])[0]
    sim = make_sim(matterport)
    sim.newEpisode([scan], [vp], [math.radians(44)], [math.radians(10)])  # snaps to 30 deg, 0
    s = sim.getState()[0]
    assert (s.viewIndex, s.heading, s.elevation) == (13, pytest.approx(STEP), 0)
    sim.makeAction([0], [-0.2], [0])  # any negative heading: one step left
    sim.makeAction([0], [-5.0], [0])
    s = sim.getState()[0]
    assert s.viewIndex == 12 + 11 and s.heading == pytest.approx(11 * STEP)
    for _ in range(3):
        sim.makeAction([0], [0], [1.0])
    assert sim.getState()[0].viewIndex == 24 + 11 and sim.getState()[0].elevation == pytest.approx(STEP)
    for _ in range(3):
        sim.makeAction([0], [0], [-1.0])
    s = sim.getState()[0]
    assert s.viewIndex == 11 and s.elevation == pytest.approx(-STEP) and s.step == 8


def test_continuous_elevation_limits(matterport):
    scan = scans_of(matterport, 1)[0]
    vp = sorted(load_graph(matterport, scan)[0])[0]
    sim = MatterSim.Simulator()
    sim.setRenderingEnabled(False)
    sim.setElevationLimits(-0.5, 0.4)
    sim.setNavGraphPath(str(matterport))
    sim.initialize()
    sim.newEpisode([scan], [vp], [0.1], [0.0])
    sim.makeAction([0], [0.25], [1.0])
    s = sim.getState()[0]
    assert s.heading == pytest.approx(0.35) and s.elevation == pytest.approx(0.4)
    sim.makeAction([0], [-1.0], [-2.0])
    s = sim.getState()[0]
    assert s.heading == pytest.approx(0.35 - 1.0 + 2 * math.pi) and s.elevation == pytest.approx(-0.5)


def test_states_survive_the_next_action(matterport):
    scan = scans_of(matterport, 1)[0]
    vp = sorted(load_graph(matterport, scan)[0])[0]
    sim = make_sim(matterport)
    sim.newEpisode([scan], [vp], [0], [0])
    first = sim.getState()[0]
    sim.makeAction([0], [1.0], [0])
    assert first.step == 0 and first.viewIndex == 12 and sim.getState()[0].step == 1


def one_line_error(kind, call, *words):
    with pytest.raises(kind) as err:
        call()
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith("MatterSim: ")
    for w in words:
        assert w in msg
    return msg


def test_bad_ids_and_calls_raise(matterport, tmp_path):
    scan = scans_of(matterport, 1)[0]
    vp = sorted(load_graph(matterport, scan)[0])[0]
    sim = make_sim(matterport, batch=2)
    one_line_error(RuntimeError, sim.getState, "before newEpisode")
    one_line_error(ValueError, lambda: sim.newEpisode(["nope", scan], [vp, vp], [0, 0], [0, 0]), "nope")
    one_line_error(ValueError, lambda: sim.newEpisode([scan, scan], [vp, "bad_vp"], [0, 0], [0, 0]), "bad_vp", scan)
    one_line_error(ValueError, lambda: sim.newEpisode([scan], [vp], [0], [0]), "batch size 2")
    sim.newEpisode([scan, scan], [vp, vp], [0, 0], [0, 0])
    n = len(sim.getState()[1].navigableLocations)
    one_line_error(ValueError, lambda: sim.makeAction([0, n], [0, 0], [0, 0]), f"index {n}", "episode 1")
    one_line_error(ValueError, lambda: sim.makeAction([0, -1], [0, 0], [0, 0]), "index -1")
    one_line_error(ValueError, lambda: sim.makeAction([0], [0], [0]), "batch size 2")
    assert sim.getState()[0].step == 0  # a rejected action moves no episode
    one_line_error(RuntimeError, lambda: MatterSim.Simulator().newEpisode([scan], [vp], [0], [0]), "initialize")
    # Rendering needs the dataset's meshes; the Matterport graphs come without any.
    render = MatterSim.Simulator()
    render.setNavGraphPath(str(matterport))
    render.setDatasetPath(str(tmp_path))
    render.initialize()
    one_line_error(ValueError, lambda: render.newEpisode([scan], [vp], [0], [0]), "house.glb",
                   "setRenderingEnabled(False)")
    # scans.txt, when present, lists the scans a folder offers.
    (tmp_path / "graphs").mkdir()
    os.symlink(matterport / f"{scan}_connectivity.json", tmp_path / "graphs" / f"{scan}_connectivity.json")
    (tmp_path / "graphs" / "scans.txt").write_text("someOtherScan\n")
    listed = make_sim(tmp_path / "graphs")
    one_line_error(ValueError, lambda: listed.newEpisode([scan], [vp], [0], [0]), "scans.txt")
    one_line_error(ValueError, lambda: MatterSim.Simulator().setBatchSize(0), "setBatchSize")


def test_rendering_on_a_generated_house(generated):
    folder, scan, houses = generated
    vp = sorted(load_graph(folder, scan)[0])[0]
    sim = MatterSim.Simulator()
    sim.setDatasetPath(str(houses))
    sim.setNavGraphPath(str(folder))
    sim.setCameraResolution(64, 48)
    sim.setDepthEnabled(True)
    sim.setDiscretizedViewingAngles(True)
    sim.initialize()
    sim.newEpisode([scan], [vp], [0], [0])
    state = sim.getState()[0]
    rgb = np.array(state.rgb, copy=False)
    depth = np.array(state.depth, copy=False)
    assert rgb.shape == (48, 64, 3) and rgb.dtype == np.uint8 and rgb.std() > 0
    assert depth.shape == (48, 64, 1) and depth.dtype == np.uint16 and depth.max() > 0


def test_readme_greedy_loop_reaches_r2r_goals(matterport):
    """docs/python.md's greedy MatterSim loop on the first 30 real R2R val_seen episodes: with the
    geodesic distances of `emnav`, always moving to the navigable location nearest the goal
    (turning right when none is nearer) reaches every goal."""
    import emnav

    episodes = json.loads((matterport.parent / "tasks" / "R2R" / "R2R_val_seen.json").read_text())[:30]
    sim = MatterSim.Simulator()
    sim.setNavGraphPath(str(matterport))
    sim.setRenderingEnabled(False)
    sim.setDiscretizedViewingAngles(True)
    sim.setCameraVFOV(math.radians(60))
    sim.initialize()
    for ep in episodes:
        g = emnav.load_graph(matterport / f"{ep['scan']}_connectivity.json")
        sim.newEpisode([ep["scan"]], [ep["path"][0]], [ep["heading"]], [0])
        goal, s = ep["path"][-1], sim.getState()[0]
        while s.location.viewpointId != goal and s.step < 60:
            locs = s.navigableLocations
            best = min(range(len(locs)), key=lambda i: g.distance(locs[i].viewpointId, goal))
            sim.makeAction([best], [1.0 if best == 0 else 0.0], [0])
            s = sim.getState()[0]
        assert s.location.viewpointId == goal, ep["path_id"]


# MatterSim's Room-to-Room baseline environment (tasks/R2R/env.py's EnvBatch, with its feature
# reader), as R2R codebases carry it in Python 3: base64.decodebytes for decodestring and the
# TSV opened as text. Nothing else changed: the default ./connectivity graph folder, the
# (36, 2048) reshape, the batched API.
R2R_TSV_FIELDNAMES = ["scanId", "viewpointId", "image_w", "image_h", "vfov", "features"]


class EnvBatch:
    """A simple wrapper for a batch of MatterSim environments, using discretized viewpoints
    and pretrained features."""

    def __init__(self, feature_store=None, batch_size=100):
        import base64
        import csv

        csv.field_size_limit(sys.maxsize)
        self.features = {}
        with open(feature_store, "r") as tsv_in_file:
            reader = csv.DictReader(tsv_in_file, delimiter="\t", fieldnames=R2R_TSV_FIELDNAMES)
            for item in reader:
                self.image_h = int(item["image_h"])
                self.image_w = int(item["image_w"])
                self.vfov = int(item["vfov"])
                long_id = self._make_id(item["scanId"], item["viewpointId"])
                self.features[long_id] = np.frombuffer(base64.decodebytes(item["features"].encode("ascii")),
                                                       dtype=np.float32).reshape((36, 2048))
        self.batch_size = batch_size
        self.sim = MatterSim.Simulator()
        self.sim.setRenderingEnabled(False)
        self.sim.setDiscretizedViewingAngles(True)
        self.sim.setBatchSize(self.batch_size)
        self.sim.setCameraResolution(self.image_w, self.image_h)
        self.sim.setCameraVFOV(math.radians(self.vfov))
        self.sim.initialize()

    def _make_id(self, scanId, viewpointId):
        return scanId + "_" + viewpointId

    def newEpisodes(self, scanIds, viewpointIds, headings):
        self.sim.newEpisode(scanIds, viewpointIds, headings, [0] * self.batch_size)

    def getStates(self):
        feature_states = []
        for state in self.sim.getState():
            long_id = self._make_id(state.scanId, state.location.viewpointId)
            feature_states.append((self.features[long_id][state.viewIndex, :], state))
        return feature_states

    def makeActions(self, actions):
        ix, heading, elevation = [], [], []
        for i, h, e in actions:
            ix.append(int(i))
            heading.append(float(h))
            elevation.append(float(e))
        self.sim.makeAction(ix, heading, elevation)


def test_r2r_baseline_env_runs_on_exported_features(toy_run, tmp_path, monkeypatch):
    """The R2R baseline's EnvBatch on an emnav run's houses, once `emnav features --export
    r2r-tsv --pad-to 2048` has converted the features: it walks R2R episodes' reference paths by
    navigable-location index, and every state's feature is the feature file's view, zero-padded."""
    run, tasks, features = toy_run
    tsv = tmp_path / "ResNet-152-imagenet.tsv"
    subprocess.run([os.environ["EMNAV_BINARY"], "features", "--export", "r2r-tsv", "--features", str(features),
                    "--out", str(tsv), "--pad-to", "2048"], check=True, capture_output=True)
    (tmp_path / "connectivity").symlink_to(tasks / "graphs")
    monkeypatch.chdir(tmp_path)  # MatterSim's default graph folder, ./connectivity
    episodes = [e for e in json.loads((tasks / "R2R_val_unseen.json").read_text())][:4]
    assert episodes
    env = EnvBatch(feature_store=str(tsv), batch_size=len(episodes))
    import emnav

    x, index = emnav.load_features(str(features))
    row = {f"{s}_{v}": i for i, (s, v) in enumerate(index)}
    env.newEpisodes([e["scan"] for e in episodes], [e["path"][0] for e in episodes], [e["heading"] for e in episodes])
    step = [1] * len(episodes)  # the next reference viewpoint of each episode
    for _ in range(40):
        states = env.getStates()
        actions = []
        for k, (feature, state) in enumerate(states):
            want = x[row[f"{state.scanId}_{state.location.viewpointId}"], state.viewIndex]
            assert feature.shape == (2048,)
            np.testing.assert_array_equal(feature[: want.shape[0]], want)
            assert not feature[want.shape[0]:].any()
            path = episodes[k]["path"]
            if step[k] >= len(path):
                actions.append((0, 0.0, 0.0))  # at the goal: stay
                continue
            ids = [loc.viewpointId for loc in state.navigableLocations]
            if path[step[k]] in ids:
                actions.append((ids.index(path[step[k]]), 0.0, 0.0))
                step[k] += 1
            else:
                actions.append((0, STEP, 0.0))  # turn right until the next viewpoint is in view
        env.makeActions(actions)
        if all(s >= len(e["path"]) for s, e in zip(step, episodes)):
            break
    final = [state.location.viewpointId for _, state in env.getStates()]
    assert final == [e["path"][-1] for e in episodes]
