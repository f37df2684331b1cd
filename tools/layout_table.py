#!/usr/bin/env python3
"""Generated houses against real homes, laid out: one markdown table from `emnav audit --json`
files (their "layout" block, sim/nav/layout_stats.h), one column per set of houses.

    tools/layout_table.py "classic=A.json" "homes=B.json" "real homes=C.json" > table.md

Each figure is measured the same way on every set: rooms are the indoor regions of 1 m2 or more
(stairs and outdoor rooms counted apart), a room's doors are the rooms its doors and stairs lead
to, and a room is open-plan when the nav graph walks from it into another room that is no
hallway, landing or stairs where no door of the file joins them."""
import json
import statistics
import sys

GROUPS = [("living room", {"living room"}), ("kitchen", {"kitchen"}), ("dining room", {"dining room"}),
          ("bedroom", {"bedroom"}), ("bathroom, toilet", {"bathroom", "toilet"}),
          ("hallway, entryway", {"hallway", "entryway", "landing", "corridor"}), ("unknown", {"unknown"})]


def load(path):
    try:
        with open(path) as f:
            houses = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"layout_table: {path}: {e}")
    out = [h for h in houses if "layout" in h]
    if not out:
        sys.exit(f"layout_table: {path}: no house has a layout block (an emnav audit --json file of this version?)")
    return out


def figures(houses):
    lay = [h["layout"] for h in houses]
    rooms = [r for x in lay for r in x["rooms"]]
    n = len(lay)
    f = {
        "houses": f"{n}",
        "storeys (mean; share with 2 or more)":
            f"{statistics.mean(x['storeys'] for x in lay):.2f}; {100 * sum(x['storeys'] > 1 for x in lay) / n:.0f} %",
        "rooms per house (median)": f"{statistics.median(len(x['rooms']) for x in lay):g}",
        "room area (median m²)": f"{statistics.median(r['area'] for r in rooms):.1f}" if rooms else "-",
        "doors per room (mean)": f"{statistics.mean(r['doors'] for r in rooms):.2f}" if rooms else "-",
        "open-plan floor": f"{100 * sum(x['open_plan_area'] for x in lay) / max(1e-9, sum(x['indoor_area'] for x in lay)):.0f} %",
        "non-rectangular rooms": f"{100 * sum(not r['rectangular'] for r in rooms) / max(1, len(rooms)):.0f} %",
        "terraces and balconies per house": f"{sum(x['outdoor_rooms'] for x in lay) / n:.2f}",
    }
    for name, labels in GROUPS:
        f[f"rooms: {name}"] = f"{100 * sum(r['label'] in labels for r in rooms) / max(1, len(rooms)):.0f} %"
    known = set().union(*(labels for _, labels in GROUPS))
    f["rooms: other"] = f"{100 * sum(r['label'] not in known for r in rooms) / max(1, len(rooms)):.0f} %"
    return f


def main(argv):
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        sys.exit(__doc__.split("\n\n")[1] if len(argv) < 2 else "layout_table: each argument is NAME=AUDIT.json")
    sets = [(a.split("=", 1)[0], figures(load(a.split("=", 1)[1]))) for a in argv[1:]]
    keys = list(sets[0][1])
    print("| | " + " | ".join(name for name, _ in sets) + " |")
    print("|---|" + "---:|" * len(sets))
    for k in keys:
        print(f"| {k} | " + " | ".join(f[k] for _, f in sets) + " |")


if __name__ == "__main__":
    main(sys.argv)
