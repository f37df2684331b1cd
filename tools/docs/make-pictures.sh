#!/usr/bin/env bash
# Makes the README's and docs/' pictures from the current binary and a finished `emnav demo`
# folder (tools/quickstart.sh's), each a PNG under 300 KB in docs/images/:
#   panorama.png   the 36-view contact sheet at a viewpoint of a test house (`emnav render`)
#   plan_graph.png the house's plan with its nav graph (`emnav graph`)
#   rollout.png    one step of the trained agent's image log (`emnav rollout --run`)
#   training.png   the agent's val_unseen success and progress during training, with the
#                  random and shortest agents on test (the demo's run and summary.json)
#   tools/docs/make-pictures.sh [DEMO_DIR] [OUT_DIR]   (defaults: emnav-demo, docs/images)
# Needs Debian's python3 with python3-matplotlib (tools/install-deps.sh installs it).
set -euo pipefail
cd "$(dirname "$0")/../.."
DEMO=$(cd "${1:-emnav-demo}" && pwd)
OUT=${2:-docs/images}
E=${EMNAV_BINARY:-build/tools/emnav}
PY=/usr/bin/python3
[[ -x $E ]] || { echo "make-pictures: $E: no emnav binary (build first)" >&2; exit 1; }
[[ -f $DEMO/summary.json ]] || { echo "make-pictures: $DEMO: not a finished emnav demo (no summary.json)" >&2; exit 1; }
mkdir -p "$OUT"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The first test house and its viewpoint nearest the house's centre.
scan=$($PY -c "import json,sys; h=json.load(open(sys.argv[1]))['houses']; print(next(x['name'] for x in h if x['split']=='test'))" "$DEMO/houses/houses.json")
read -r x y z < <($PY - "$DEMO/tasks/graphs/${scan}_connectivity.json" <<'PY'
import json, sys
nodes = [n for n in json.load(open(sys.argv[1])) if n["included"]]
pts = [(n["pose"][3], n["pose"][7], n["pose"][11]) for n in nodes]
cx, cy = sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)
p = min(pts, key=lambda p: (p[0] - cx) ** 2 + (p[1] - cy) ** 2)
print(*p)
PY
)
echo "make-pictures: house $scan, viewpoint at ($x, $y, $z)"
"$E" render --scene "$DEMO/houses/$scan/house.glb" --position "$x,$y,$z" --size 160x120 --outputs rgb \
  --out "$tmp/render" >/dev/null
cp "$(ls "$tmp"/render/pano_0000/*contact*rgb*.png 2>/dev/null | head -1 || ls "$tmp"/render/pano_0000/*.png | head -1)" \
  "$tmp/panorama.png"
"$E" graph --scene "$DEMO/houses/$scan/house.glb" --out "$tmp/graph" >/dev/null
cp "$tmp/graph/${scan}_graph.png" "$tmp/plan_graph.png"
"$E" rollout --run "$DEMO/run" --houses "$DEMO/houses" --tasks "$DEMO/tasks/R2R_test.json" --episodes 1 \
  --size 320x240 --out "$tmp/rollout" >/dev/null
cp "$(ls "$tmp"/rollout/episodes/*/step_001.png | head -1)" "$tmp/rollout.png"

$PY - "$DEMO" "$tmp/training.png" <<'PY'
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
demo, out = sys.argv[1], sys.argv[2]
lines = [json.loads(l) for l in open(f"{demo}/run/metrics.jsonl") if l.strip()]
summary = json.load(open(f"{demo}/summary.json"))
fig, axes = plt.subplots(1, 2, figsize=(8, 3), dpi=100)
for ax, task, key, label in [(axes[0], "vln", "sr", "VLN success rate"), (axes[1], "ndh", "progress", "NDH goal progress (m)")]:
    pts = sorted((l["iteration"], l["metrics"][key]) for l in lines if l["split"] == "val_unseen" and l["task"] == task)
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color="tab:blue", label="agent, val_unseen")
    for agent, style in [("random", ":"), ("shortest", "--")]:
        ax.axhline(summary["test"][task][agent][key], linestyle=style, color="grey", label=f"{agent}, test")
    ax.set_xlabel("training iteration")
    ax.set_title(label)
    ax.grid(alpha=0.3)
axes[0].legend(fontsize=7, loc="lower right")
fig.tight_layout()
fig.savefig(out)
PY

# Under 300 KB each: fewer colours, then smaller, until it fits.
$PY - "$tmp" "$OUT" <<'PY'
import os, sys
from PIL import Image
src, dst = sys.argv[1], sys.argv[2]
for name in ["panorama.png", "plan_graph.png", "rollout.png", "training.png"]:
    im = Image.open(os.path.join(src, name)).convert("RGB")
    path = os.path.join(dst, name)
    while True:
        im.quantize(colors=128, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)
        if os.path.getsize(path) < 300_000:
            break
        im = im.resize((im.width * 3 // 4, im.height * 3 // 4), Image.LANCZOS)
    print(f"make-pictures: {path} {im.width}x{im.height} {os.path.getsize(path) // 1000} KB")
PY
