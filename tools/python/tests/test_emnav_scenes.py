"""The `emnav` module's scenes, rendering, graph extraction and metrics against the C++
program on the same inputs: a generated house (rendered, graphed) and the real Matterport
graphs with R2R / NDH files and a real agent's predictions (graphs only; no images exist)."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import emnav


def test_render_and_panorama(generated):
    graphs, scan, houses = generated
    scene = emnav.load_scene(houses / scan / "house.glb")
    assert scene.triangles > 1000 and "wall" in scene.categories and scene.regions
    g = emnav.load_graph(graphs / f"{scan}_connectivity.json")
    r = emnav.Renderer(scene, threads=1)
    pos = g.position(g.ids[0])
    view = r.render(pos, heading=0.5, width=64, height=48)
    assert view["rgb"].shape == (48, 64, 3) and view["rgb"].dtype == np.uint8
    assert view["depth"].shape == (48, 64) and view["depth"].dtype == np.float32
    assert not view["rgb"].flags["OWNDATA"]  # a view over the C++ frame, no copy
    assert view["depth"].max() > 0.3 and view["rgb"].max() > 0
    names = [scene.categories[c] for c in np.unique(view["category"])]
    assert set(names) & {"wall", "floor", "door"}, names
    # Straight down from a node the floor is the camera height away (the node's "height").
    node = next(e for e in json.loads((graphs / f"{scan}_connectivity.json").read_text())
                if e["image_id"] == g.ids[0])
    down = r.render(pos, elevation=-math.pi / 2, width=9, height=9, outputs="depth")
    assert set(down) == {"depth"}
    assert down["depth"][4, 4] == pytest.approx(node["height"], abs=0.02)
    # The panorama's view 12 + k is the horizon view at heading 30 k degrees.
    pano = r.panorama(pos, width=32, height=24, outputs="rgb,depth")
    assert len(pano) == 36
    for k in (0, 5, 11):
        same = r.render(pos, heading=math.radians(30 * k), width=32, height=24, outputs="rgb,depth")
        np.testing.assert_array_equal(pano[12 + k]["rgb"], same["rgb"])
        np.testing.assert_allclose(pano[12 + k]["depth"], same["depth"], atol=1e-5)
    with pytest.raises(ValueError, match="unknown output 'normals'"):
        r.render(pos, outputs="rgb,normals")
    with pytest.raises(ValueError, match="out of range"):
        r.render(pos, width=0)


def test_build_graph_equals_the_cli(generated, tmp_path):
    graphs, scan, houses = generated
    g = emnav.build_graph(emnav.load_scene(houses / scan / "house.glb"), scan)
    cli = emnav.load_graph(graphs / f"{scan}_connectivity.json")
    assert sorted(g.ids) == sorted(cli.ids)
    for a in cli.ids[:5]:
        assert sorted(g.neighbors(a)) == sorted(cli.neighbors(a))
    emnav.save_graph(g, tmp_path)
    back = emnav.load_graph(tmp_path / f"{scan}_connectivity.json")
    assert sorted(back.ids) == sorted(g.ids)
    a, b = g.ids[0], g.ids[-1]
    assert back.distance(a, b) == pytest.approx(g.distance(a, b), abs=1e-4)


def test_build_graph_takes_the_field_lists_settings_and_ranges(generated):
    graphs, scan, houses = generated
    scene = emnav.load_scene(houses / scan / "house.glb")
    defaults = emnav.graph_settings()
    assert defaults["spacing"] == pytest.approx(2.25) and defaults["agent"]["radius"] == pytest.approx(0.25)
    dense = emnav.build_graph(scene, scan, cover_ratio=0.44)
    assert len(dense.ids) > len(emnav.load_graph(graphs / f"{scan}_connectivity.json").ids)
    # The same range as `emnav graph --spacing` and house.json's graph_settings.
    with pytest.raises(ValueError, match=r"'spacing' must be in \[0.5, 10\], got 0.2"):
        emnav.build_graph(scene, scan, spacing=0.2)
    with pytest.raises(ValueError, match=r"agent: 'radius' must be in \[0.05, 1\], got 2"):
        emnav.build_graph(scene, scan, agent={"radius": 2.0})
    with pytest.raises(ValueError, match="unknown entry 'spacin'"):
        emnav.build_graph(scene, scan, spacin=2.0)
    with pytest.raises(ValueError, match="'indoor' must be one of auto, ceiling, building, rooms, any"):
        emnav.build_graph(scene, scan, indoor="roof")


def test_missing_mesh_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="nothing.glb"):
        emnav.load_scene(tmp_path / "nothing.glb")


def cli_report(args, tmp_path):
    out = tmp_path / "report.json"
    subprocess.run([os.environ["EMNAV_BINARY"], "eval", *args, "--out", str(out)], check=True, capture_output=True)
    return json.loads(out.read_text())


def assert_same_report(ours, cli):
    keys = set(cli) - {"tasks", "predictions"}  # the command adds its inputs' names
    assert keys and keys <= set(ours), (sorted(keys), sorted(ours))
    for k in keys:
        assert ours[k] == cli[k], k


def test_evaluate_equals_emnav_eval(matterport, tmp_path):
    if not os.environ.get("EMNAV_BINARY"):
        pytest.skip("EMNAV_BINARY is not set to the emnav program (run through ctest)")
    data = matterport.parent
    r2r = data / "tasks" / "R2R" / "R2R_val_unseen.json"
    preds = data / "fixtures" / "val_unseen_shortest_agent.json"
    ours = emnav.evaluate(r2r, matterport, predictions=preds)
    cli = cli_report(["--tasks", str(r2r), "--graphs", str(matterport), "--predictions", str(preds),
                      "--no-per-episode"], tmp_path)
    assert_same_report(ours, cli)
    assert ours["sr"] == pytest.approx(1.0) and ours["episodes"] == 2349
    ndh = data / "tasks" / "NDH" / "NDH_val_seen.json"
    rnd = emnav.evaluate(ndh, matterport, baseline="random", seed=3)
    cli = cli_report(["--tasks", str(ndh), "--graphs", str(matterport), "--baseline", "random", "--seed", "3",
                      "--no-per-episode"], tmp_path)
    assert_same_report(rnd, cli)
    assert rnd["task"] == "ndh" and rnd["episodes"] > 0
    tasks = emnav.load_tasks(ndh)
    assert tasks[0]["kind"] == "ndh" and tasks[0]["goal_region"]
    with pytest.raises(ValueError, match="exactly one"):
        emnav.evaluate(r2r, matterport)
    with pytest.raises(ValueError, match="noSuchBaseline|baseline"):
        emnav.evaluate(r2r, matterport, baseline="noSuchBaseline")


def test_continuous_agent_walks_and_stops_at_walls(generated):
    graphs, scan, houses = generated
    scene = emnav.load_scene(houses / scan / "house.glb")
    g = emnav.load_graph(graphs / f"{scan}_connectivity.json")
    agent = emnav.ContinuousAgent(scene)
    start = g.ids[0]
    x, y, z = g.position(start)
    agent.reset((x, y, z), heading=0.0)
    assert agent.snap(g) == start
    assert agent.floor_point[2] == pytest.approx(z - 1.5, abs=0.05)  # the node's camera is 1.5 m up
    # Towards a neighbour along the edge: the agent covers the edge and arrives at it.
    nb = g.neighbors(start)[0]
    nx, ny, _ = g.position(nb)
    agent.turn(math.atan2(nx - x, ny - y) - agent.heading)  # headings clockwise from +y
    length = math.hypot(nx - x, ny - y)
    step = agent.move_forward(length)
    assert step["moved"] == pytest.approx(length, abs=0.05) and not step["blocked"]
    assert agent.snap(g) == nb
    # Walking on, it is stopped by a wall somewhere within the house, never through it.
    lo, hi = scene.bounds
    total = 0.0
    for _ in range(200):
        r = agent.move_forward(0.5)
        total += r["moved"]
        if r["blocked"]:
            break
    assert r["blocked"] and total < math.hypot(hi[0] - lo[0], hi[1] - lo[1])
    fx, fy, _ = agent.floor_point
    assert lo[0] <= fx <= hi[0] and lo[1] <= fy <= hi[1]
    with pytest.raises(ValueError):
        agent.reset((lo[0] - 50, lo[1] - 50, 1.5))  # no floor out there


def test_batch_simulator_steps_and_renders(generated):
    graphs, scan, houses = generated
    scene = emnav.load_scene(houses / scan / "house.glb")
    g = emnav.load_graph(graphs / f"{scan}_connectivity.json")
    sim = emnav.Simulator(batch_size=2, width=32, height=24, render=True)
    sim.add_scan(g, scene)
    a, b = g.ids[0], g.ids[1]
    sim.new_episode([scan, scan], [a, b], [0.0, math.pi], [0.0, 0.0])
    s0, s1 = sim.get_state()
    assert (s0["location"]["viewpoint"], s1["location"]["viewpoint"]) == (a, b)
    assert s0["navigable"][0]["viewpoint"] == a  # [0] is where the agent stands
    assert s0["view_index"] == 12 and s1["view_index"] == 18  # horizon, heading 0 and 180 degrees
    assert s0["rgb"].shape == (24, 32, 3) and s0["depth"].shape == (24, 32) and s0["depth"].max() > 0
    assert {c["viewpoint"] for c in sim.candidates(0)} == set(g.neighbors(a))
    # Turning right by 30 degrees three times (discretized), then moving to the first neighbour in view.
    for _ in range(3):
        sim.make_action([0, 0], [1.0, 0.0], [0.0, 0.0])
    s0, s1 = sim.get_state()
    assert s0["view_index"] == 15 and s0["step"] == 3 and s1["view_index"] == 18
    sim.make_action([0, 0], [0.0, 0.0], [-1.0, 1.0])
    s0, s1 = sim.get_state()
    assert s0["view_index"] == 3 and s1["view_index"] == 30  # looking down / up
    while len(s0["navigable"]) < 2:
        sim.make_action([0, 0], [1.0, 0.0], [0.0, 0.0])
        s0, s1 = sim.get_state()
    target = s0["navigable"][1]["viewpoint"]
    sim.make_action([1, 0], [0.0, 0.0], [0.0, 0.0])
    assert sim.get_state()[0]["location"]["viewpoint"] == target
    with pytest.raises(ValueError):
        sim.new_episode([scan, scan], ["nope", a], [0.0, 0.0], [0.0, 0.0])
