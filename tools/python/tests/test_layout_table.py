"""tools/layout_table.py on audit files written for it: every figure of the table from known
rooms (medians, shares, open-plan floor by area), and one line naming the file for bad input."""
import json
import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "layout_table.py"


def room(label, area, rectangular=True, doors=1, open_plan=False, level=0):
    return {"label": label, "level": level, "area": area, "rectangular": rectangular, "doors": doors,
            "open_plan": open_plan}


def house(rooms, storeys=1, outdoor=0):
    area = sum(r["area"] for r in rooms)
    return {"house": "h", "layout": {"storeys": storeys, "rooms": rooms, "stairs_rooms": 0, "outdoor_rooms": outdoor,
                                     "indoor_area": area,
                                     "open_plan_area": sum(r["area"] for r in rooms if r["open_plan"])}}


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True)


def test_every_figure_comes_from_the_rooms(tmp_path):
    a = [house([room("living room", 20, open_plan=True, doors=2), room("kitchen", 10, open_plan=True),
                room("bedroom", 12, rectangular=False)], storeys=2, outdoor=1),
         house([room("bedroom", 14), room("bathroom", 4, doors=3)])]
    (tmp_path / "a.json").write_text(json.dumps(a))
    r = run(f"set A={tmp_path / 'a.json'}")
    assert r.returncode == 0, r.stderr
    rows = {line.split("|")[1].strip(): line.split("|")[2].strip() for line in r.stdout.splitlines()[2:]}
    assert rows["houses"] == "2"
    assert rows["storeys (mean; share with 2 or more)"] == "1.50; 50 %"
    assert rows["rooms per house (median)"] == "2.5"
    assert rows["room area (median m²)"] == "12.0"
    assert rows["doors per room (mean)"] == "1.60"
    assert rows["open-plan floor"] == "50 %"  # 30 of 60 m²
    assert rows["non-rectangular rooms"] == "20 %"
    assert rows["terraces and balconies per house"] == "0.50"
    assert rows["rooms: bedroom"] == "40 %"
    assert rows["rooms: other"] == "0 %"


def test_bad_input_names_the_file(tmp_path):
    (tmp_path / "old.json").write_text(json.dumps([{"house": "h"}]))
    r = run(f"x={tmp_path / 'old.json'}")
    assert r.returncode != 0 and "old.json" in r.stderr and "layout" in r.stderr
    r = run(f"x={tmp_path / 'missing.json'}")
    assert r.returncode != 0 and "missing.json" in r.stderr
    r = run("no-equals-sign")
    assert r.returncode != 0 and "NAME=AUDIT.json" in r.stderr
