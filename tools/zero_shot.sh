#!/usr/bin/env bash
# Zero-shot table (issue #18): a trained run's agent (the checkpoints `emnav evaluate --checkpoint
# best` picks: best_vln.pt for VLN, best_ndh.pt for NDH), with the CNN its features came from,
# on houses it never trained on (e.g. imported real homes): graph -> gen-tasks -> features
# --vision -> evaluate, VLN and NDH, every split gen-tasks gave episodes for, all episodes, next
# to the random and shortest-path agents on the same episodes.
#
#   tools/zero_shot.sh RUN_DIR HOUSES_DIR OUT_DIR
#
# RUN_DIR: `emnav train` / `emnav demo` run (only read); its CNN is the vision.pt beside the
# run's features file (override: VISION=FILE). HOUSES_DIR: house folders NAME/house.glb with a
# houses.json (`emnav import --out HOUSES_DIR/NAME`, or gen-houses). Writes OUT_DIR/graphs,
# tasks, features, eval/<split>/ and OUT_DIR/table.md (Markdown). Extra flags: GRAPH_FLAGS
# (emnav graph), TASK_FLAGS (emnav gen-tasks); EMNAV=path to the binary (default build/tools/emnav).
set -euo pipefail

if [ $# -ne 3 ]; then
  echo "usage: $0 RUN_DIR HOUSES_DIR OUT_DIR" >&2
  exit 2
fi
run=$1 houses=$2 out=$3
here=$(cd "$(dirname "$0")/.." && pwd)
emnav=${EMNAV:-$here/build/tools/emnav}
[ -x "$emnav" ] || { echo "$emnav: no emnav binary (build first, or set EMNAV)" >&2; exit 1; }
[ -f "$run/config.json" ] || { echo "$run/config.json: not a training run" >&2; exit 1; }
[ -f "$houses/houses.json" ] || { echo "$houses/houses.json: no houses index" >&2; exit 1; }

# The run's CNN: RunSpec's top-level "features" (an absolute path, as the run stores it).
if [ -z "${VISION:-}" ]; then
  features=$(grep -o '"features": *"[^"]*"' "$run/config.json" | head -n1 | sed 's/.*: *"\(.*\)"/\1/')
  VISION=$(dirname "$features")/vision.pt
fi
[ -f "$VISION" ] || { echo "$VISION: no vision model (set VISION=FILE)" >&2; exit 1; }

mkdir -p "$out"
echo "== graphs" >&2
for glb in "$houses"/*/house.glb; do
  [ -f "$glb" ] || continue
  # shellcheck disable=SC2086
  "$emnav" graph --scene "$glb" --out "$out/graphs" ${GRAPH_FLAGS:-} >&2
done
echo "== tasks" >&2
# shellcheck disable=SC2086
"$emnav" gen-tasks --houses "$houses" --graphs "$out/graphs" --out "$out/tasks" ${TASK_FLAGS:-} >&2
echo "== features ($VISION)" >&2
"$emnav" features --houses "$houses" --graphs "$out/tasks/graphs" --vision "$VISION" --out "$out/features" >&2

table=$out/table.md
rows=$out/.rows.md
: >"$rows"
header=""
for split in train val_seen val_unseen test; do
  # A split with episodes: its R2R or NDH file lists at least one.
  grep -qs '"scan"' "$out/tasks/R2R_$split.json" "$out/tasks/NDH_$split.json" || continue
  echo "== evaluate $split" >&2
  "$emnav" evaluate --run "$run" --split "$split" --tasks "$out/tasks" --features "$out/features/features.bin" \
    --out "$out/eval/$split"
  header=$(head -n2 "$out/eval/$split/table.md")
  tail -n +3 "$out/eval/$split/table.md" >>"$rows"
done
[ -n "$header" ] || { echo "$out/tasks: no split has episodes" >&2; exit 1; }

hash=$(grep -o '"fnv1a64": *"[^"]*"' "$out/features/vision_report.json" | head -n1 | sed 's/.*: *"\(.*\)"/\1/')
{
  echo "# Zero-shot: $(basename "$(cd "$run" && pwd)") on $(cd "$houses" && pwd)"
  echo
  echo "Agent: \`$run\` (VLN and NDH each with the checkpoint named in its row, @ iteration);"
  echo "CNN: \`$VISION\` (fnv1a64 $hash), applied with \`emnav features --vision\`."
  echo "Houses: $(find "$houses" -mindepth 2 -maxdepth 2 -name house.glb | wc -l); episodes from \`emnav gen-tasks\`, all evaluated."
  echo "PL, NE in metres; SR, OSR, SPL, CLS, nDTW, SDTW in [0, 1]; progress: NDH goal progress (m)."
  echo
  echo "$header"
  cat "$rows"
} >"$table.tmp"
mv "$table.tmp" "$table"
rm -f "$rows"
cat "$table"
