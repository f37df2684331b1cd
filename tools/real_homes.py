#!/usr/bin/python3
"""Every real-home figure from one tool: a folder of homes (IFC, Sweet Home 3D, any mesh) imported,
graphed and audited, and, with a trained run, its agent evaluated on them zero-shot next to the
random and shortest-path agents.

  tools/real-homes.sh [--run RUN] [--graph-flags "..."] OUT HOME...
  tools/real-homes.sh [--run RUN [--relight]] --imported HOUSES OUT    homes already imported: HOUSES/houses.json

HOME: a home file (.ifc, .sh3d, a Sweet Home 3D Home.xml or .xml, or any mesh emnav imports), or
a folder holding one. Its name is the folder's (or the file's stem). Per home, in OUT:
  houses/NAME/   `emnav import` (split test)     graphs/   `emnav graph`     audit/NAME.json
  plans/NAME_plans.png   each storey's graph over its plan, islands ringed red (`emnav audit --plans`)
and OUT/real_homes.json (every figure) and OUT/table.md:
  import       ok, or the one-line error emnav gave
  nodes        graph nodes;  components  how many
  largest      share of the nodes in the largest component (per dwelling unit when the graph
               statistics list units)
  storeys      storeys with rooms that the largest component reaches, of those the home has
  rooms        typed / unknown (a room whose type is "unknown" cannot be named in an episode)
  by contents  of the furnished rooms whose names give a type, how many their contents alone
               type the same (`emnav import --withhold-room-names`, in OUT/withheld/: how well
               rooms that name nothing are typed); the rooms typed otherwise are listed
  free floor   share of free room floor within 1 m of a node (`emnav audit`); all floor too
  crossings    edges through wall triangles; other: through any other geometry but doors
               (0.3-1.5 m above the floor; `emnav audit` names what each crosses)
  time         import + graph wall time (s), on this machine
With --run RUN (an `emnav train` / `emnav demo` run): `gen-tasks` on the imported homes,
`features --vision` with the run's own CNN, `evaluate --tasks --features` on the test split, and
per task the agent, random and shortest agents and the skill above chance,
(agent - random) / (shortest - random), of VLN SR and NDH goal progress; also per kind of home
(Sweet Home 3D homes, which share the catalogs' models, apart from IFC ones), from per-episode
scores (`emnav eval --out`). --relight: the agent sees the homes relit (`emnav relight`, in
OUT/relit: daylight through their windows and a lamp in each room, baked), as the houses of
`gen-houses --light homes` are lit; graphs and episodes stay the unlit homes'.

EMNAV: the binary (default build/tools/emnav). Exit status 1 when OUT cannot be written or no
home imports; a home that fails to import is a row, not a failure."""
import argparse
import json
import os
import shlex
import subprocess
import sys
import time

HOME_SUFFIXES = (".ifc", ".sh3d", ".xml", ".obj", ".glb", ".gltf", ".fbx", ".dae", ".ply", ".3ds")


def home_file(path):
    """The home file a HOME argument names, or None."""
    if os.path.isfile(path):
        return path
    if os.path.isdir(path):
        for name in sorted(os.listdir(path)):
            if name.lower().endswith(HOME_SUFFIXES) and not name.startswith("."):
                return os.path.join(path, name)
    return None


def home_name(path):
    base = os.path.basename(os.path.normpath(path))
    return os.path.splitext(base)[0] if os.path.isfile(path) else base


def run(cmd, log):
    """Runs a command; (exit code, last stderr line, seconds)."""
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    with open(log, "a") as f:
        f.write("$ " + " ".join(shlex.quote(c) for c in cmd) + "\n" + p.stdout + p.stderr + "\n")
    lines = [l for l in p.stderr.splitlines() if l.strip() and not l.startswith("warning")]
    return p.returncode, (lines[-1] if lines else ""), time.monotonic() - t0


def storeys(sidecar):
    """The file's storeys (room levels) a person can reach: the lowest, and each above it with an
    interior room of 4 m² or more that a stair or ramp of the file climbs to (its top within
    0.5 m of the storey's floor). Levels of only small rooms (a roof space, a stair's landing
    box) or that nothing climbs to are not storeys."""
    regions = sidecar.get("regions", [])
    floor = {}
    for r in regions:
        if r.get("area", 0) >= 4.0:
            floor[r.get("level", 0)] = min(floor.get(r.get("level", 0), 1e9), r.get("floor_z", 0.0))
    if not floor:
        return []
    lowest = min(floor, key=floor.get)
    climbs = [o["bbox"] for o in sidecar.get("objects", []) if o.get("category") in ("stairs", "ramp")]
    return sorted(lvl for lvl, z in floor.items() if lvl == lowest or any(
        b[0][2] < z - 0.5 and abs(b[1][2] - z) < 1.5 for b in climbs))


def storeys_reached(sidecar, graph_extras, audit):
    """(storeys the largest component reaches, storeys: see storeys())."""
    levels = storeys(sidecar)
    comps = audit.get("components", [])
    reached = set(comps[0]["levels"]) if comps else set()
    floor_of_level = {}
    # Graph floors count from the lowest walkable level; rooms' levels are the file's storeys.
    for n in graph_extras.get("nodes", []):
        room = n.get("room", -1)
        if 0 <= room < len(sidecar.get("regions", [])):
            floor_of_level.setdefault(sidecar["regions"][room].get("level", 0), set()).add(n.get("floor", 0))
    reached_levels = {lvl for lvl, floors in floor_of_level.items() if floors & reached}
    return len([l for l in levels if l in reached_levels]), len(levels)


def home_row(emnav, src, name, out, graph_flags, log):
    row = {"home": name, "source": src}
    house = os.path.join(out, "houses", name)
    code, err, t_import = run([emnav, "import", src, "--out", house, "--split", "test", "--force"], log)
    row["import_seconds"] = round(t_import, 2)
    if code != 0:
        row["import"] = err or f"exit {code}"
        return row
    row["import"] = "ok"
    row.update(typing_by_contents(emnav, src, name, out, log))
    graphs = os.path.join(out, "graphs")
    code, err, t_graph = run([emnav, "graph", "--scene", os.path.join(house, "house.glb"), "--out", graphs] +
                             shlex.split(graph_flags), log)
    row["graph_seconds"] = round(t_graph, 2)
    if code != 0:
        row["graph"] = err or f"exit {code}"
        return row
    return audit_row(emnav, row, house, name, graphs, out, log)


def typing_by_contents(emnav, src, name, out, log):
    """The home imported again with its room names withheld: its rooms typed by contents alone."""
    house = os.path.join(out, "withheld", name)
    code, err, _ = run([emnav, "import", src, "--out", house, "--withhold-room-names", "--force"], log)
    if code != 0:
        return {"by_contents": err or f"exit {code}"}
    typing = json.load(open(os.path.join(house, "house.json")))["room_types"]
    w = typing["withheld"]
    missed = [{"room": r["name"], "by_name": r["by_name"], "by_contents": r["by_contents"], "contents": r["contents"]}
              for r in typing["rooms"] if r.get("by_name") and r["pieces"] > 0 and r["by_name"] != r["by_contents"]]
    return {"by_contents": {"furnished": w["furnished"], "correct": w["correct"], "missed": missed}}


def audit_row(emnav, row, house, name, graphs, out, log):
    """The audit's figures of a graphed home, added to its row."""
    audit_file = os.path.join(out, "audit", name + ".json")
    os.makedirs(os.path.dirname(audit_file), exist_ok=True)
    code, err, _ = run([emnav, "audit", house, "--graphs", graphs, "--json", audit_file, "--plans",
                        os.path.join(out, "plans")], log)
    if code != 0:
        row["audit"] = err or f"exit {code}"
        return row
    audit = json.load(open(audit_file))[0]
    sidecar = json.load(open(os.path.join(house, "house.glb.semantics.json")))
    extras = json.load(open(os.path.join(graphs, name + "_graph.json")))
    comps = audit["components"]
    units = extras.get("units")
    row.update({
        "nodes": audit["nodes"],
        "components": len(comps),
        "largest_share": (comps[0]["nodes"] / audit["nodes"]) if audit["nodes"] else 0.0,
        "units": units,
        "rooms": len(sidecar.get("regions", [])),
        "rooms_unknown": sum(1 for r in sidecar.get("regions", []) if r.get("label", "unknown") == "unknown"),
        "free_coverage": audit["free_coverage"],
        "coverage": audit["coverage"],
        "crossings": len(audit["edges_through_walls"]),
        "other_crossings": len(audit.get("edges_through_other_geometry", [])),
        "other_crossed": sorted({f"{x['category']} at {x['height']:.1f} m"
                                 for x in audit.get("edges_through_other_geometry", [])}),
        "edges": audit["edges"],
        "islands": [c["reason"] for c in comps[1:]],
    })
    row["storeys_reached"], row["storeys"] = storeys_reached(sidecar, extras, audit)
    return row


def largest_text(row):
    units = row.get("units")
    if units:
        return ", ".join(f"{100 * u['largest_share']:.0f} %" for u in units)
    return f"{100 * row['largest_share']:.0f} %"


def contents_text(row):
    b = row.get("by_contents")
    if not isinstance(b, dict):
        return "–"
    return f"{b['correct']} of {b['furnished']}" if b["furnished"] else "–"


def imported_row(emnav, house, name, out, graph_flags, log):
    """The figures of a home imported before (no import step)."""
    row = {"home": name, "source": house, "import": "ok", "import_seconds": 0.0}
    graphs = os.path.join(out, "graphs")
    code, err, t_graph = run([emnav, "graph", "--scene", os.path.join(house, "house.glb"), "--out", graphs] +
                             shlex.split(graph_flags), log)
    row["graph_seconds"] = round(t_graph, 2)
    if code != 0:
        row["graph"] = err or f"exit {code}"
        return row
    return audit_row(emnav, row, house, name, graphs, out, log)


def home_kind(source):
    """Sweet Home 3D homes share the look of the catalogs generated houses may be furnished
    from; IFC homes share nothing with them."""
    ext = os.path.splitext(source or "")[1].lower()
    return "IFC" if ext == ".ifc" else "Sweet Home 3D" if ext in (".sh3d", ".xml") else "other"


def by_kind(emnav, houses, tasks, evaluation, split, task, key, log):
    """The split's skill per kind of home, from per-episode scores (`emnav eval --out`)."""
    kinds = {h["name"]: home_kind(h.get("source")) for h in json.load(open(os.path.join(houses, "houses.json")))["houses"]}
    file = os.path.join(tasks, f"{'R2R' if task == 'vln' else 'NDH'}_{split}.json")
    scores = {}
    for who in ("agent", "random", "shortest"):
        dest = os.path.join(evaluation, f"{task}_{who}_episodes.json")
        cmd = [emnav, "eval", "--tasks", file, "--graphs", os.path.join(tasks, "graphs"), "--out", dest]
        cmd += ["--predictions", os.path.join(evaluation, f"{task}_predictions.json")] if who == "agent" else \
            ["--baseline", who]
        code, err, _ = run(cmd, log)
        if code != 0:
            return {"error": f"eval {task} {who}: {err or 'exit ' + str(code)}"}
        scores[who] = json.load(open(dest))["per_episode"]
    out = {}
    for kind in sorted(set(kinds.values())):
        mean = {}
        for who, eps in scores.items():
            mine = [e[key] for e in eps if kinds.get(e["scan"]) == kind]
            mean[who] = sum(mine) / len(mine) if mine else None
        if mean["agent"] is None:
            continue
        n = sum(1 for e in scores["agent"] if kinds.get(e["scan"]) == kind)
        out[kind] = {"episodes": n, **mean, "skill": (mean["agent"] - mean["random"]) / (mean["shortest"] - mean["random"])
                     if mean["shortest"] != mean["random"] else None}
    return out


def zero_shot(emnav, run_dir, houses, out, log, render_houses=None):
    """Per split with episodes and task: agent, random and shortest figures, and the skill.
    render_houses: the same homes relit (`emnav relight`), whose views the agent sees."""
    tasks, features = os.path.join(out, "tasks"), os.path.join(out, "features")
    config = json.load(open(os.path.join(run_dir, "config.json")))
    vision = os.environ.get("VISION") or os.path.join(os.path.dirname(config["features"]), "vision.pt")
    for cmd in ([emnav, "gen-tasks", "--houses", houses, "--graphs", os.path.join(out, "graphs"), "--out", tasks],
                [emnav, "features", "--houses", render_houses or houses, "--graphs", os.path.join(tasks, "graphs"), "--vision", vision,
                 "--out", features, "--no-progress"]):
        code, err, _ = run(cmd, log)
        if code != 0:
            return {"error": f"{cmd[1]}: {err or 'exit ' + str(code)}"}
    result = {}
    for split in ("train", "val_seen", "val_unseen", "test"):
        files = [os.path.join(tasks, f"{p}_{split}.json") for p in ("R2R", "NDH")]
        if not any(os.path.exists(f) and json.load(open(f)) for f in files):
            continue
        evaluation = os.path.join(out, "eval", split)
        code, err, _ = run([emnav, "evaluate", "--run", run_dir, "--split", split, "--checkpoint", "selected",
                            "--tasks", tasks, "--features", os.path.join(features, "features.bin"), "--out",
                            evaluation], log)
        if code != 0:
            return {"error": f"evaluate {split}: {err or 'exit ' + str(code)}"}
        metrics = json.load(open(os.path.join(evaluation, "metrics.json")))
        baselines = json.load(open(os.path.join(evaluation, "baselines.json")))
        for task, key in (("vln", "sr"), ("ndh", "progress")):
            if task not in metrics:
                continue
            agent = metrics[task]["metrics"][key]
            rnd, best = baselines[task]["random"][key], baselines[task]["shortest"][key]
            result[f"{split} {task}"] = {
                "metric": key, "agent": agent, "random": rnd, "shortest": best,
                "episodes": metrics[task]["metrics"].get("episodes"),
                "skill": (agent - rnd) / (best - rnd) if best != rnd else None,
                "by_kind": by_kind(emnav, houses, tasks, evaluation, split, task, key, log)}
    return result


def table(rows, zs, run_dir):
    md = ["| home | import | nodes | components | largest component | storeys reached | rooms typed / unknown "
          "| by contents | free floor ≤1 m | all floor ≤1 m | edges through walls (other) | import + graph s |",
          "|---|---|---:|---:|---|---|---|---|---:|---:|---:|---:|"]
    furnished = sum(r["by_contents"]["furnished"] for r in rows if isinstance(r.get("by_contents"), dict))
    correct = sum(r["by_contents"]["correct"] for r in rows if isinstance(r.get("by_contents"), dict))
    for r in rows:
        if r.get("import") != "ok" or "nodes" not in r:
            why = r.get("import") if r.get("import") != "ok" else r.get("graph", r.get("audit", "?"))
            md.append(f"| {r['home']} | {why} | | | | | | | | | | {r.get('import_seconds', '')} |")
            continue
        md.append(f"| {r['home']} | ok | {r['nodes']} | {r['components']} | {largest_text(r)} | "
                  f"{r['storeys_reached']} of {r['storeys']} | {r['rooms'] - r['rooms_unknown']} / "
                  f"{r['rooms_unknown']} | {contents_text(r)} | {100 * r['free_coverage']:.1f} % | "
                  f"{100 * r['coverage']:.1f} % | "
                  f"{r['crossings']} of {r['edges']} ({r['other_crossings']}) | "
                  f"{r['import_seconds'] + r['graph_seconds']:.1f} |")
    if furnished:
        md += ["", f"Furnished named rooms typed as their names say by their contents alone: {correct} of "
               f"{furnished} ({100 * correct / furnished:.1f} %). Typed otherwise:", ""]
        md += [f"- {r['home']}: {m['room']} ({m['by_name']}) typed {m['by_contents']} from "
               + ", ".join(f"{k} {v}" for k, v in m["contents"].items())
               for r in rows if isinstance(r.get("by_contents"), dict) for m in r["by_contents"]["missed"]]
    islands = [f"- {r['home']}: {i}" for r in rows for i in r.get("islands", [])]
    if islands:
        md += ["", "Islands (every component but the largest, with its reason):", ""] + islands
    crossed = [f"- {r['home']}: {r['other_crossings']} edge(s) through {', '.join(r['other_crossed'])}"
               for r in rows if r.get("other_crossings")]
    if crossed:
        md += ["", "Edges through geometry other than walls and doors (0.3-1.5 m above the floor):", ""] + crossed
    if zs is not None:
        md += ["", f"Zero-shot: `{run_dir}` (its `best.pt`, its own CNN) on the homes' episodes.", ""]
        if "error" in zs:
            md.append(f"Not evaluated: {zs['error']}")
        else:
            md += ["| split and task | metric | episodes | random | agent | shortest | skill above chance |",
                   "|---|---|---:|---:|---:|---:|---:|"]
            for task, z in zs.items():
                skill = "–" if z["skill"] is None else f"{z['skill']:.3f}"
                md.append(f"| {task} | {z['metric']} | {z['episodes']} | {z['random']:.3f} | {z['agent']:.3f} | "
                          f"{z['shortest']:.3f} | {skill} |")
                for kind, k in sorted(z.get("by_kind", {}).items()):
                    if "episodes" not in k:
                        continue
                    ks = "–" if k["skill"] is None else f"{k['skill']:.3f}"
                    md.append(f"| {task}: {kind} homes | {z['metric']} | {k['episodes']} | {k['random']:.3f} | "
                              f"{k['agent']:.3f} | {k['shortest']:.3f} | {ks} |")
    return "\n".join(md) + "\n"


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="output folder")
    ap.add_argument("homes", nargs="*", help="home files, or folders holding one")
    ap.add_argument("--imported", help="instead of HOMEs: house folders imported before, HOUSES/houses.json")
    ap.add_argument("--run", help="a trained run: evaluate its agent zero-shot on the homes")
    ap.add_argument("--graph-flags", default="", help="extra `emnav graph` flags")
    ap.add_argument("--relight", action="store_true",
                    help="with --run: the agent sees the homes relit (`emnav relight`: windows and room lamps, "
                         "baked), as `--light homes` houses are; graphs and episodes stay the unlit homes'")
    a = ap.parse_args(argv[1:])
    here = os.path.dirname(os.path.abspath(__file__))
    emnav = os.environ.get("EMNAV") or os.path.join(here, "..", "build", "tools", "emnav")
    if not os.access(emnav, os.X_OK):
        print(f"real-homes: {emnav}: no emnav binary (build first, or set EMNAV)", file=sys.stderr)
        return 1
    if a.run and not os.path.isfile(os.path.join(a.run, "config.json")):
        print(f"real-homes: {a.run}/config.json: not a training run", file=sys.stderr)
        return 1
    os.makedirs(a.out, exist_ok=True)
    log = os.path.join(a.out, "log.txt")
    open(log, "w").close()
    rows = []
    if a.imported:
        index = os.path.join(a.imported, "houses.json")
        if not os.path.isfile(index):
            print(f"real-homes: {index}: no houses index", file=sys.stderr)
            return 1
        houses = os.path.abspath(a.imported)
        for h in json.load(open(index))["houses"]:
            print(f"real-homes: {h['name']}", file=sys.stderr)
            rows.append(imported_row(emnav, os.path.join(houses, h["dir"]), h["name"], a.out, a.graph_flags, log))
    else:
        if not a.homes:
            print("real-homes: give HOME files or folders, or --imported HOUSES", file=sys.stderr)
            return 2
        houses = os.path.join(os.path.abspath(a.out), "houses")
        for h in a.homes:
            src = home_file(h)
            if src is None:
                rows.append({"home": home_name(h), "import": f"{h}: no home file here"})
                continue
            name = home_name(h)
            print(f"real-homes: {name}", file=sys.stderr)
            rows.append(home_row(emnav, os.path.abspath(src), name, a.out, a.graph_flags, log))
    if not any(r.get("import") == "ok" for r in rows):
        print(f"real-homes: no home imported (see {log})", file=sys.stderr)
        return 1
    relit = None
    if a.run and a.relight:
        relit = os.path.join(os.path.abspath(a.out), "relit")
        code, err, _ = run([emnav, "relight", "--houses", houses, "--out", relit], log)
        if code != 0:
            print(f"real-homes: relight: {err or 'exit ' + str(code)}", file=sys.stderr)
            return 1
    zs = zero_shot(emnav, os.path.abspath(a.run), houses, a.out, log, relit) if a.run else None
    json.dump({"homes": rows, "zero_shot": zs}, open(os.path.join(a.out, "real_homes.json"), "w"), indent=2)
    md = table(rows, zs, a.run)
    open(os.path.join(a.out, "table.md"), "w").write(md)
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
