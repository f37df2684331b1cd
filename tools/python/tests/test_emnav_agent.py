"""`emnav_agent.decode` (a trained run's greedy decoding from Python) against `emnav evaluate`
on the same run and task file, and `emnav.load_features` against the graphs it was made for."""
import json
import os
import subprocess

import numpy as np
import pytest

import emnav


def test_features_memmap(toy_run):
    _, tasks, features = toy_run
    x, index = emnav.load_features(features)
    assert isinstance(x, np.memmap) and x.dtype == np.float32 and x.ndim == 3 and x.shape[1] == 36
    assert not x.flags["WRITEABLE"] and len(index) == x.shape[0]
    graphs = emnav.load_graphs(tasks / "graphs")
    assert {(scan, vp) for scan, g in graphs.items() for vp in g.ids} <= set(index)
    assert np.isfinite(x[:5]).all() and float(np.abs(x[:5]).sum()) > 0
    with pytest.raises(ValueError, match="not an emnav feature file"):
        emnav.load_features(tasks / "R2R_train.json")


def test_decode_equals_emnav_evaluate(toy_run, tmp_path):
    import emnav_agent

    run, tasks, _ = toy_run
    out = tmp_path / "eval"
    subprocess.run([os.environ["EMNAV_BINARY"], "evaluate", "--run", str(run), "--split", "val_unseen",
                    "--checkpoint", "selected", "--out", str(out)], check=True, capture_output=True)
    for task, file in (("vln", "R2R_val_unseen.json"), ("ndh", "NDH_val_unseen.json")):
        ours = emnav_agent.decode(run, tasks / file, "selected")
        ref = json.loads((out / f"{task}_predictions.json").read_text())
        # R2R predictions carry instr_id, CVDN's inst_idx.
        assert [e["instr_id"] for e in ours] == [str(r.get("instr_id", r.get("inst_idx"))) for r in ref]
        for e, r in zip(ours, ref):
            assert [s[0] for s in e["trajectory"]] == [s[0] for s in r["trajectory"]]
            assert len(e["probabilities"]) == len(e["trajectory"])
            for p in e["probabilities"]:
                assert p["stop"] + sum(p["moves"].values()) == pytest.approx(1.0, abs=1e-4)
    with pytest.raises(ValueError, match="config.json"):
        emnav_agent.decode(tmp_path, tasks / "R2R_val_unseen.json")


def test_emnav_agent_is_what_loads_libtorch():
    import sys

    code = "import emnav_agent; print(open('/proc/self/maps').read())"
    maps = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout
    assert "libtorch" in maps or "libc10" in maps
