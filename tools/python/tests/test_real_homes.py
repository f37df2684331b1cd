"""tools/real_homes.py's zero-shot figures per kind of home, on per-episode scores written for
the test (the `emnav eval` runs replaced by a stand-in): each kind's skill above chance from its
own episodes, Sweet Home 3D homes apart from IFC ones, an eval that fails named, and relit homes
rendered while the unlit ones give the episodes."""
import importlib.util
import json
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "real_homes.py"
spec = importlib.util.spec_from_file_location("real_homes", SCRIPT)
real_homes = importlib.util.module_from_spec(spec)
spec.loader.exec_module(real_homes)

# Per episode (scan, agent, random, shortest) success: the IFC home's agent succeeds in 1 of 2,
# the Sweet Home 3D home's in 2 of 2; random never; shortest always.
EPISODES = [("duplex", 1, 0, 1), ("duplex", 0, 0, 1), ("flat", 1, 0, 1), ("flat", 1, 0, 1)]


def fake_run(fail=None):
    def run(cmd, log):
        who = "agent" if "--predictions" in cmd else cmd[cmd.index("--baseline") + 1]
        if who == fail:
            return 1, "no such file", 0.0
        col = {"agent": 1, "random": 2, "shortest": 3}[who]
        dest = cmd[cmd.index("--out") + 1]
        Path(dest).write_text(json.dumps({"per_episode": [{"scan": e[0], "sr": e[col]} for e in EPISODES]}))
        return 0, "", 0.0
    return run


def houses(tmp_path):
    (tmp_path / "houses.json").write_text(json.dumps({"houses": [
        {"name": "duplex", "dir": "duplex", "source": "/data/Duplex_A.ifc"},
        {"name": "flat", "dir": "flat", "source": "/data/2BedroomApartment.xml"}]}))
    return str(tmp_path)


def test_each_kind_is_scored_on_its_own_episodes(tmp_path, monkeypatch):
    monkeypatch.setattr(real_homes, "run", fake_run())
    out = real_homes.by_kind("emnav", houses(tmp_path), str(tmp_path / "tasks"), str(tmp_path), "test", "vln", "sr",
                             str(tmp_path / "log.txt"))
    assert set(out) == {"IFC", "Sweet Home 3D"}
    assert out["IFC"]["episodes"] == 2 and out["IFC"]["skill"] == 0.5
    assert out["Sweet Home 3D"]["episodes"] == 2 and out["Sweet Home 3D"]["skill"] == 1.0


def test_the_kind_comes_from_the_source_file():
    assert real_homes.home_kind("/x/AC20-FZK-Haus.IFC") == "IFC"
    assert real_homes.home_kind("/x/floorplan.sh3d") == "Sweet Home 3D"
    assert real_homes.home_kind("/x/Home.xml") == "Sweet Home 3D"
    assert real_homes.home_kind("/x/scan.glb") == "other"
    assert real_homes.home_kind(None) == "other"


def test_a_failing_eval_is_named(tmp_path, monkeypatch):
    monkeypatch.setattr(real_homes, "run", fake_run(fail="random"))
    out = real_homes.by_kind("emnav", houses(tmp_path), str(tmp_path / "tasks"), str(tmp_path), "test", "ndh",
                             "sr", str(tmp_path / "log.txt"))
    assert out == {"error": "eval ndh random: no such file"}


def test_relit_homes_are_what_the_agent_sees_and_the_unlit_ones_give_the_episodes(tmp_path, monkeypatch):
    # --relight: gen-tasks (graphs, episodes) on the homes as imported, features rendered from the
    # relit copies; the first failing step is named.
    calls = []

    def run(cmd, log):
        calls.append(cmd)
        return (1, "stop here", 0.0) if cmd[1] == "features" else (0, "", 0.0)
    monkeypatch.setattr(real_homes, "run", run)
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "config.json").write_text(json.dumps({"features": "/d/features/features.bin"}))
    out = real_homes.zero_shot("emnav", str(tmp_path / "run"), "/h/houses", str(tmp_path / "out"),
                               str(tmp_path / "log.txt"), "/h/relit")
    assert out == {"error": "features: stop here"}
    gen_tasks, features = calls
    assert gen_tasks[gen_tasks.index("--houses") + 1] == "/h/houses"
    assert features[features.index("--houses") + 1] == "/h/relit"
    assert features[features.index("--vision") + 1] == "/d/features/vision.pt"
