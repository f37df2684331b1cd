#!/usr/bin/python3
"""Crash-safety soak (issue #22): SIGKILL emnav commands at random moments, check what is left,
rerun or resume, check the result.

  tools/soak.py --work DIR [--kills N] [--commands gen-houses,graph,...] [--emnav BIN] [--seed S]

For each command (toy sizes; each one's inputs are the previous ones' reference outputs):
  1. a reference run to completion, then a second one that must end equal to it; T is the
     shorter of their times;
  2. until N runs were killed: a fresh output folder, the command killed (SIGKILL, its whole
     process group) at a moment drawn uniformly from [0, T]; then every file it left must be
       - a temporary (a name with ".tmp."), which the rerun must remove, or
       - complete: equal to the reference's file, JSON compared without timings; a log
         (*.jsonl) a prefix of the reference's lines; a run's checkpoint (checkpoints/*.pt) one
         that `emnav evaluate` loads; a progress record (best.json, experiment.json,
         finished.json, stages.json) valid JSON,
     and then the same command (train: with --resume when it left a config.json) runs to
     completion: exit 0, no temporaries left, every file equal to the reference's (a run's
     checkpoints, whose archive bytes vary, by what they decode: its predictions and metrics).
  train also checks the work a kill loses: the last checkpoint it left is at most one
  checkpoint interval behind the last iteration it logged.
Writes DIR/soak.json (per command: kills, outcomes, failures) and prints a table. Exit 1 when
anything failed. Python: Debian's python3 (json, subprocess only).
"""
import argparse
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

# Keys whose values are timings or machine speed: never compared.
VOLATILE = {"seconds", "actor_ms", "learner_ms", "ms_per_iteration", "episodes_per_second", "blas_gflops",
            "wall_seconds", "elapsed_seconds", "started", "finished_at", "date"}

ROOT = Path(__file__).resolve().parent.parent


def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items()
                if k not in VOLATILE and not k.endswith("_seconds") and not k.startswith("seconds")}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v


def is_temp(p: Path) -> bool:
    return any(".tmp." in part for part in p.parts)


def content(p: Path):
    """What a file says, for comparison: parsed JSON without timings, JSONL lines, else bytes."""
    data = p.read_bytes()
    if p.suffix == ".json":
        return strip(json.loads(data))
    if p.suffix == ".jsonl":
        return [strip(json.loads(line)) for line in data.decode().splitlines()]
    return data


def files(d: Path):
    """The files to check: all but the human-readable logs (*.log), which hold timings."""
    return sorted(p.relative_to(d) for p in d.rglob("*")
                  if (p.is_file() and p.suffix != ".log") or (p.is_dir() and is_temp(p)))


class Soak:
    def __init__(self, args):
        self.emnav = args.emnav
        self.work = Path(args.work).resolve()
        self.rng = random.Random(args.seed)
        self.kills = args.kills
        self.out = self.work / "out"
        self.ref = {}  # command -> reference folder

    def run(self, argv, check=True, timeout=3600):
        r = subprocess.run([self.emnav] + argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           timeout=timeout)
        if check and r.returncode != 0:
            raise RuntimeError(f"emnav {' '.join(argv)} failed ({r.returncode}):\n{r.stdout[-2000:]}")
        return r

    def killed(self, argv, at):
        """Starts argv, SIGKILLs its process group after `at` seconds; True if it was still running."""
        p = subprocess.Popen([self.emnav] + argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             start_new_session=True)
        try:
            p.wait(timeout=at)
            return False
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            return True

    def loads(self, run_dir: Path, ckpt: Path) -> bool:
        r = self.run(["evaluate", "--run", str(run_dir), "--split", "val_seen", "--checkpoint", str(ckpt), "--out",
                      str(self.work / "eval_check")], check=False)
        return r.returncode == 0

    # --- the commands, at toy size -------------------------------------------------------------
    def commands(self):
        h, t, f = (str(self.work / "ref" / c) for c in ("gen-houses", "gen-tasks", "features"))
        o = str(self.out)
        return {
            "gen-houses": lambda: ["gen-houses", "--count", "3", "--out", o],
            "graph": lambda: ["graph", "--scene", h + "/train_000/house.glb", "--out", o, "--no-image"],
            "gen-tasks": lambda: ["gen-tasks", "--houses", h, "--out", o, "--vln-per-house", "3", "--ndh-per-house",
                                  "1"],
            "features": lambda: ["features", "--houses", h, "--graphs", t + "/graphs", "--out", o, "--width", "32",
                                 "--height", "24", "--epochs", "1", "--no-progress"],
            "train": lambda: ["train", "--out", o, "--houses", h, "--tasks", t, "--features", f + "/features.bin",
                              "--iterations", "60", "--checkpoint-every", "10", "--eval-every", "20",
                              "--batch-size", "8", "--log-every", "1"],
            "experiment": lambda: ["experiment", "--plan", "env", "--seeds", "1", "--out", o, "--train-houses",
                                   "3", "--val-houses", "1", "--test-houses", "1", "--iterations", "4",
                                   "--eval-every", "2", "--batch-size", "8", "--view-size", "32x24",
                                   "--vision-epochs", "1", "--vln-per-house", "3", "--ndh-per-house", "1",
                                   "--replicates", "200"],
        }

    def rerun_argv(self, name, argv):
        if name == "train" and (self.out / "config.json").exists():
            return argv + ["--resume"]
        return argv

    # --- checks ----------------------------------------------------------------------------------
    def check_partial(self, name, ref: Path, problems):
        temps = 0
        for rel in files(self.out):
            p = self.out / rel
            if is_temp(rel):
                temps += 1
                continue
            r = ref / rel
            try:
                if p.suffix == ".pt" and p.parent.name == "checkpoints":  # a run's: changes as it trains
                    if not self.loads(p.parent.parent, p):
                        problems.append(f"{rel}: a checkpoint `emnav evaluate` cannot load")
                    continue
                got = content(p)
            except (ValueError, UnicodeDecodeError) as e:
                problems.append(f"{rel}: half-written ({e})")
                continue
            if not r.exists():
                problems.append(f"{rel}: not in the reference run")
                continue
            want = content(r)
            if p.suffix == ".jsonl":
                if got != want[:len(got)]:
                    problems.append(f"{rel}: not a prefix of the reference's log")
            elif got != want and rel.name not in ("best.json", "experiment.json", "finished.json", "stages.json"):
                problems.append(f"{rel}: differs from the reference")
        return temps

    def check_final(self, ref: Path, problems):
        got, want = files(self.out), files(ref)
        temps = [str(r) for r in got if is_temp(r)]
        if temps:
            problems.append(f"temporaries left after the rerun: {temps[:3]}")
        missing = sorted(set(want) - set(got))
        extra = sorted(set(r for r in got if not is_temp(r)) - set(want))
        if missing:
            problems.append(f"missing after the rerun: {[str(m) for m in missing[:3]]}")
        if extra:
            problems.append(f"extra after the rerun: {[str(m) for m in extra[:3]]}")
        for rel in sorted(set(got) & set(want)):
            if rel.suffix == ".pt" and rel.parent.name == "checkpoints":
                continue  # torch's archive bytes vary; compared by what it decodes: predictions/, metrics.jsonl
            if content(self.out / rel) != content(ref / rel):
                problems.append(f"{rel}: differs from the reference after the rerun")

    def soak(self, name):
        argv = self.commands()[name]()
        shutil.rmtree(self.out, ignore_errors=True)
        t0 = time.monotonic()
        self.run(argv)
        seconds = time.monotonic() - t0
        ref = self.work / "ref" / name
        shutil.rmtree(ref, ignore_errors=True)
        ref.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(self.out), str(ref))
        stats = {"reference_seconds": round(seconds, 2), "kills": 0, "finished_before_kill": 0, "temporaries_left": 0,
                 "partial_outputs_checked": 0, "failures": []}
        # A second uninterrupted run: it must end equal to the first, and the kill moments are
        # drawn over the faster of the two (a first run on a busy machine drew most moments after
        # the end: the experiment soak's 57 of 80).
        shutil.rmtree(self.out, ignore_errors=True)
        t0 = time.monotonic()
        self.run(argv)
        seconds = min(seconds, time.monotonic() - t0)
        problems = []
        self.check_final(ref, problems)
        stats["failures"] += [f"second uninterrupted run: {p}" for p in problems]
        stats["reference_seconds"] = round(seconds, 2)
        k = -1
        while stats["kills"] < self.kills and k < 3 * self.kills:
            k += 1
            shutil.rmtree(self.out, ignore_errors=True)
            at = self.rng.uniform(0, seconds)
            if self.killed(argv, at):
                stats["kills"] += 1
            else:  # it finished first (a fast start): checked all the same, not counted as a kill
                stats["finished_before_kill"] += 1
            problems = []
            stats["temporaries_left"] += self.check_partial(name, ref, problems)
            stats["partial_outputs_checked"] += len([r for r in files(self.out) if not is_temp(r)])
            logged = self.logged_iteration() if name == "train" else 0
            r = self.run(self.rerun_argv(name, argv), check=False)
            if name == "train" and r.returncode == 0:
                self.check_lost(logged, r.stdout, stats, problems)
            if r.returncode != 0:
                problems.append(f"the rerun failed ({r.returncode}): {r.stdout.strip().splitlines()[-1:]}")
            else:
                self.check_final(ref, problems)
            for p in problems:
                stats["failures"].append(f"kill {k + 1} at {at:.2f} s: {p}")
                print(f"{name}: kill {k + 1} at {at:.2f} s: {p}", flush=True)
            if (k + 1) % 10 == 0:  # a long soak stopped early still tells its counts
                print(f"{name}: {k + 1} runs so far, {stats['kills']} killed, {len(stats['failures'])} failures",
                      flush=True)
        print(f"{name}: {k + 1} runs, {stats['kills']} killed, {len(stats['failures'])} failures", flush=True)
        return stats

    def logged_iteration(self):
        """train: the last iteration in train.jsonl (--log-every 1), 0 when none."""
        log = self.out / "train.jsonl"
        lines = [x for x in log.read_text().splitlines() if x.strip()] if log.exists() else []
        return json.loads(lines[-1])["iteration"] if lines else 0

    def check_lost(self, logged, rerun_output, stats, problems):
        """train: the iterations a kill lost, from the last one logged and the one resumed from."""
        m = re.search(r"^resumed from iteration (\d+)", rerun_output, re.M)
        lost = logged - int(m.group(1)) if m else logged  # no checkpoint: a fresh run
        stats["most_iterations_lost"] = max(stats.get("most_iterations_lost", 0), lost)
        if lost > 10:  # --checkpoint-every 10
            problems.append(f"{lost} iterations lost (more than one checkpoint interval)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--work", required=True, help="scratch folder (replaced)")
    ap.add_argument("--kills", type=int, default=50, help="kills per command (issue #22: at least 50)")
    ap.add_argument("--commands", default="gen-houses,graph,gen-tasks,features,train,experiment")
    ap.add_argument("--emnav", default=str(ROOT / "build" / "tools" / "emnav"))
    ap.add_argument("--seed", type=int, default=1, help="seed of the kill moments")
    args = ap.parse_args()
    if not Path(args.emnav).exists():
        sys.exit(f"{args.emnav}: no emnav binary (build first, or --emnav)")
    s = Soak(args)
    shutil.rmtree(s.work, ignore_errors=True)
    s.work.mkdir(parents=True)
    order = ["gen-houses", "graph", "gen-tasks", "features", "train", "experiment"]
    wanted = args.commands.split(",")
    for w in wanted:
        if w not in order:
            sys.exit(f"--commands: unknown command '{w}' (one of {', '.join(order)})")
    deps = {"graph": ["gen-houses"], "gen-tasks": ["gen-houses"], "features": ["gen-houses", "gen-tasks"],
            "train": ["gen-houses", "gen-tasks", "features"]}
    needed = set(wanted) | {d for w in wanted for d in deps.get(w, [])}
    results = {}
    for name in order:
        if name in wanted:
            results[name] = s.soak(name)
        elif name in needed:  # only the reference, as another command's input
            shutil.rmtree(s.out, ignore_errors=True)
            s.run(s.commands()[name]())
            (s.work / "ref").mkdir(exist_ok=True)
            shutil.move(str(s.out), str(s.work / "ref" / name))
    (s.work / "soak.json").write_text(json.dumps(results, indent=2) + "\n")
    print(f"{'command':<11} {'kills':>5} {'done':>5} {'checked':>8} {'temps':>6} {'failures':>8}  reference")
    bad = 0
    for name, r in results.items():
        print(f"{name:<11} {r['kills']:>5} {r['finished_before_kill']:>5} {r['partial_outputs_checked']:>8} "
              f"{r['temporaries_left']:>6} {len(r['failures']):>8}  {r['reference_seconds']} s")
        for f in r["failures"][:5]:
            print(f"  {f}")
        bad += len(r["failures"])
    print(f"details: {s.work / 'soak.json'}")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
