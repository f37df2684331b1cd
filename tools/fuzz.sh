#!/usr/bin/env bash
# libFuzzer runs of emnav's readers (issue #22), with ASan + UBSan, the corpus kept between runs.
#   tools/fuzz.sh TARGET SECONDS   fuzz one target (r2r, ndh, predictions, connectivity, sidecar,
#                                  mesh, home_xml, sh3d, ifc_spaces; features, run_config,
#                                  checkpoint, training_messages) or `all` (tools/test.sh runs
#                                  `all 60`), each for SECONDS
#   tools/fuzz.sh --list           the targets
#   tools/fuzz.sh --report         per target: runs, seconds, executions, coverage, corpus, crashes
# Layout of $EMNAV_FUZZ_DIR (default build-fuzz, the clang build tree itself):
#   seeds/T/    valid files emnav writes (a generated house, its graph, tasks, features and a
#               tiny training run), real ones from ../shared/data when present (trimmed to a
#               few entries), the Sweet Home 3D examples and assimp's test models when
#               installed; made once (again when the targets change)
#   corpus/T/   what libFuzzer found interesting, kept and grown by every run
#   crashes/T/  inputs that broke something (crash, sanitizer report, hang, memory); each is
#               reproduced by running the target on the file
#   log.tsv     one line per run: date, target, seconds, executions, cov, corpus files, crashes
# Exits 1 when a run found a crash. `EMNAV_FUZZ_JOBS=N` runs N targets of `all` at once;
# `EMNAV_FUZZ_SEED=S` fixes libFuzzer's seed (the test command's smoke run uses 1, so that a
# commit's run mutates the same way each time; 0, the default, draws one).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${EMNAV_FUZZ_DIR:-$root/build-fuzz}
targets=(r2r ndh predictions connectivity sidecar mesh home_xml sh3d ifc_spaces features run_config checkpoint
  training_messages)
# Issue #22's budgets: 10 million executions, or 30 minutes for a reader of user files and 10
# minutes for the rest (emnav's own run files: features, run_config, checkpoint; the
# actor-learner's messages).
budget_awk='function budget(t) { return (t == "features" || t == "run_config" || t == "checkpoint" || t == "training_messages") ? 600 : 1800 }
'
python=/usr/bin/python3  # Debian's (json, zipfile): the first python3 on PATH may be another

usage() { sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; }
case ${1:-} in
  --list) printf '%s\n' "${targets[@]}"; exit 0 ;;
  -h | --help | "") usage; exit 0 ;;
esac

report() {
  [[ -f $dir/log.tsv ]] || { echo "no runs yet ($dir/log.tsv)"; return; }
  printf "%-13s %5s %8s %13s %6s %7s %7s %s\n" target runs seconds executions cov corpus crashes budget
  awk -F'\t' "$budget_awk"'{ runs[$2]++; s[$2] += $3; e[$2] += $4; cov[$2] = $5; corp[$2] = $6; cr[$2] += $7 }
    END { for (t in runs) printf "%-13s %5d %8d %13d %6d %7d %7d %s\n", t, runs[t], s[t], e[t], cov[t], corp[t], cr[t],
          (e[t] >= 1e7 || s[t] >= budget(t)) ? "met" : sprintf("%d s to go", budget(t) - s[t]) }' \
    "$dir/log.tsv" | sort
}
[[ $1 == --report ]] && { report; exit 0; }

target=$1
seconds=${2:?usage: tools/fuzz.sh TARGET SECONDS}
if [[ $target != all ]] && [[ ! " ${targets[*]} " == *" $target "* ]]; then
  echo "tools/fuzz.sh: unknown target '$target' (tools/fuzz.sh --list)" >&2
  exit 2
fi
command -v clang++ >/dev/null || { echo "tools/fuzz.sh: needs clang (tools/install-deps.sh --fuzz)" >&2; exit 2; }

# The clang build: only the fuzz targets and the libraries they need.
if [[ ! -f $dir/build.ninja ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DEMNAV_FUZZ=ON \
    -DEMNAV_WITH_AGENT=OFF -DBUILD_TESTING=OFF >/dev/null
fi
cmake --build "$dir" -j "$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null

# trim IN OUT N: the first N entries of a JSON list.
trim() { "$python" -c 'import json,sys; json.dump(json.load(open(sys.argv[1]))[:int(sys.argv[3])], open(sys.argv[2],"w"))' "$@"; }

# Seeds made once: emnav's own files from one generated house (the normal build's emnav,
# $EMNAV_BINARY or build/tools/emnav), real files, installed examples.
make_seeds() {
  local s=$dir/seeds gen=$dir/seeds/.gen emnav=${EMNAV_BINARY:-$root/build/tools/emnav}
  local shared=$root/../shared/data/mp3d sep=$'\n--emnav-fuzz-next-file--\n'
  mkdir -p "${targets[@]/#/$s/}"
  if [[ -x $emnav ]]; then
    "$emnav" gen-houses --count 3 --seed 5 --out "$gen/houses" >/dev/null 2>&1
    "$emnav" gen-tasks --houses "$gen/houses" --out "$gen/tasks" --vln-per-house 2 --ndh-per-house 1 >/dev/null 2>&1
    for f in "$gen"/tasks/R2R_*.json; do trim "$f" "$s/r2r/emnav_$(basename "$f")" 3; done
    for f in "$gen"/tasks/NDH_*.json; do trim "$f" "$s/ndh/emnav_$(basename "$f")" 2; done
    for g in "$gen"/tasks/graphs/*_connectivity.json; do
      { cat "$g"; printf '%s' "$sep"; cat "${g%_connectivity.json}_graph.json"; } >"$s/connectivity/emnav_$(basename "$g")"
    done
    "$python" -c 'import json,sys; d=json.load(open(sys.argv[1])); d["objects"]=d["objects"][:6]; json.dump(d,open(sys.argv[2],"w"))' \
      "$gen/houses/train_000/house.glb.semantics.json" "$s/sidecar/emnav_house.json"
    # The agent's files: tiny features (4 floats a view, no pre-training) and a one-iteration run
    # of a tiny model, so that its checkpoint (~120 KB) fits -max_len.
    if "$emnav" features --houses "$gen/houses" --graphs "$gen/tasks/graphs" --out "$gen/features" --epochs 0 \
      --feature-dim 4 --width 16 --height 16 --views-per-node 1 >/dev/null 2>&1; then
      cp "$gen/features/features.bin" "$s/features/emnav_features.bin"
      printf '{"train": {"model": {"embedding_dim": 4, "encoder_hidden": 4, "decoder_hidden": 8, "attention_dim": 4, "classifier_hidden": 4}}}' \
        >"$gen/tiny.json"
      rm -rf "$gen/run"
      if "$emnav" train --config "$gen/tiny.json" --out "$gen/run" --houses "$gen/houses" --tasks "$gen/tasks" \
        --features "$gen/features/features.bin" --iterations 1 --eval-every 0 --batch-size 2 >/dev/null 2>&1; then
        { cat "$gen/run/config.json"; printf '%s' "$sep"; cat "$gen/run/vocab.json"; } >"$s/run_config/emnav_run.json"
        cp "$gen/run/checkpoints/last.pt" "$s/checkpoint/emnav_last.pt"
      fi
    fi
  else
    echo "tools/fuzz.sh: no emnav at $emnav: seeds without emnav's own files" >&2
  fi
  if [[ -d $shared ]]; then
    for f in "$shared"/tasks/R2R/R2R_val_*.json; do trim "$f" "$s/r2r/real_$(basename "$f")" 3; done
    for f in "$shared"/tasks/NDH/NDH_val_*.json; do trim "$f" "$s/ndh/real_$(basename "$f")" 2; done
    ls -S "$shared"/connectivity/*_connectivity.json | tail -3 | while read -r f; do cp "$f" "$s/connectivity/real_$(basename "$f")"; done
  fi
  # The actor-learner's messages: one valid message of each kind, written by the target itself.
  "$dir/tests/fuzz/fuzz_training_messages" -emnav_write_seeds="$s/training_messages" >/dev/null 2>&1
  # Predictions: each R2R seed's reference paths as a trajectory; one NDH-style file.
  for f in "$s"/r2r/*.json; do
    "$python" -c 'import json,sys
d=json.load(open(sys.argv[1]))
json.dump([{"instr_id": "%s_%d" % (e["path_id"], k), "trajectory": [[v, 0.0, 0.0] for v in e["path"]]} for e in d for k in range(len(e["instructions"]))], open(sys.argv[2], "w"))' \
      "$f" "$s/predictions/$(basename "$f")" 2>/dev/null || true
  done
  printf '[{"inst_idx": 7, "trajectory": [["a", 0, 0], ["b", 1.5, 0]]}]' >"$s/predictions/ndh_style.json"
  cat >"$s/sidecar/boxes.json" <<'JSON'
{"version": 1, "objects": [{"id": 1, "name": "floor_0", "category": "floor", "triangles": [[0, 12]]},
 {"id": 2, "name": "bed_0", "category": "bed", "region": 0, "node": "bed_0", "bbox": [[2, 0, 0], [3, 1, 1]]}],
 "regions": [{"id": 0, "label": "bedroom", "name": "bedroom_0", "level": 0, "floor_z": 0.0, "height": 2.5,
   "polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]}]}
JSON
  printf "ISO-10303-21;\nDATA;\n#1=IFCSPACE('2a\\\\X2\\\\00FC\\\\X0\\\\b',#2,'1',\$,\$,#3,#4,'K\\\\S\\\\|che',.ELEMENT.,.INTERNAL.,\$);\nENDSEC;\n" \
    >"$s/ifc_spaces/small.ifc"
  local fzk=/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc
  [[ -f $fzk ]] && { head -c 2000 "$fzk"; grep 'IFCSPACE(' "$fzk"; } >"$s/ifc_spaces/fzk_spaces.ifc"
  cat >"$s/home_xml/small.xml" <<'XML'
<?xml version='1.0'?>
<home version='6400' wallHeight='250'>
  <level id='l0' name='Level 0' elevation='0' floorThickness='12' height='250' elevationIndex='0'/>
  <room level='l0' name='Kitchen' floorColor='FF808080'><point x='0' y='0'/><point x='400' y='0'/><point x='400' y='300'/><point x='0' y='300'/></room>
  <wall id='w0' level='l0' xStart='0' yStart='0' xEnd='400' yEnd='0' thickness='10' height='250'/>
  <doorOrWindow level='l0' catalogId='eTeks#door' name='Door' x='200' y='0' width='90' depth='10' height='210' doorOrWindow='true'/>
  <pieceOfFurniture level='l0' name='Table' x='100' y='150' width='80' depth='80' height='75' angle='0.5'/>
</home>
XML
  local jar=/usr/share/sweethome3d/sweethome3d.jar
  if [[ -f $jar ]]; then
    unzip -o -q -j "$jar" 'com/eteks/sweethome3d/io/resources/examples/*.xml' -d "$s/home_xml" 2>/dev/null || true
  fi
  for x in "$s"/home_xml/small.xml "$s"/home_xml/Studio.xml "$s"/home_xml/2BedroomApartment.xml; do
    [[ -f $x ]] || continue
    "$python" -c 'import sys,zipfile; z=zipfile.ZipFile(sys.argv[2],"w",zipfile.ZIP_DEFLATED); z.write(sys.argv[1],"Home.xml"); z.close()' \
      "$x" "$s/sh3d/$(basename "${x%.xml}").sh3d"
  done
  # Meshes: fuzz_mesh's first byte picks the extension (0 obj, 1 ply, 2 glb, 3 gltf, 4 stl, 5 off, 6 ifc, 7 dae).
  local m=/usr/share/assimp/models k f
  for pair in "0 OBJ/box.obj" "0 OBJ/regr_3429812.obj" "1 PLY/cube.ply" "1 PLY/cube_binary.ply" \
    "2 glTF2/BoxTextured-glTF-Binary/BoxTextured.glb" "4 STL/triangle_with_two_solids.stl" "5 OFF/Cube.off" \
    "7 Collada/cube_emptyTags.dae"; do
    k=${pair%% *} f=$m/${pair#* }
    [[ -f $f ]] && { printf "\\x0$k"; cat "$f"; } >"$s/mesh/$(basename "$f")"
  done
  printf '\x00v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$s/mesh/triangle.obj"
  echo "${targets[*]}" >"$s/.done"
}
# Made again when the targets changed.
[[ -f $dir/seeds/.done && $(cat "$dir/seeds/.done") == "${targets[*]}" ]] || make_seeds

# run T: one libFuzzer run of target T for $seconds; appends to log.tsv.
run() {
  local t=$1 log=$dir/logs/$1.log
  mkdir -p "$dir/corpus/$t" "$dir/crashes/$t" "$dir/logs"
  local rc=0 leaks=1
  # assimp (not instrumented, not ours) leaks on some malformed files; a leak check after each
  # such input stalls the run to a few executions a minute, so targets that hand files to
  # assimp run without it (emnav's own leaks are the other targets' and the sanitizer run's).
  case $t in mesh | sh3d | sidecar) leaks=0 ;; esac
  ASAN_OPTIONS=detect_leaks=$leaks${ASAN_OPTIONS:+:$ASAN_OPTIONS} EMNAV_FUZZ_SCRATCH=${TMPDIR:-/tmp} "$dir/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=20 \
    -seed="${EMNAV_FUZZ_SEED:-0}" -detect_leaks=$leaks -rss_limit_mb=2560 -max_len=262144 -print_final_stats=1 -artifact_prefix="$dir/crashes/$t/" \
    "$dir/corpus/$t" "$dir/seeds/$t" >"$log" 2>&1 || rc=$?
  local execs cov corpus crashed=0
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  corpus=$(find "$dir/corpus/$t" -type f | wc -l)
  if ((rc != 0)); then
    crashed=1
    echo "fuzz_$t: FOUND A CRASH (exit $rc); log $log; input: $(ls -t "$dir/crashes/$t" | head -1 | sed "s#^#$dir/crashes/$t/#")" >&2
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$t" "$seconds" "${execs:-0}" "${cov:-0}" "$corpus" "$crashed" \
    >>"$dir/log.tsv"
  printf 'fuzz_%-12s %4s s  %10s execs  cov %5s  corpus %5s  %s\n' "$t" "$seconds" "${execs:-0}" "${cov:-0}" "$corpus" \
    "$( ((crashed)) && echo CRASH || echo ok)"
  return $crashed
}

status=0
if [[ $target == all ]]; then
  jobs=${EMNAV_FUZZ_JOBS:-1}
  pids=()
  for t in "${targets[@]}"; do
    run "$t" &
    pids+=($!)
    if ((${#pids[@]} >= jobs)); then wait "${pids[0]}" || status=1; pids=("${pids[@]:1}"); fi
  done
  for p in "${pids[@]}"; do wait "$p" || status=1; done
else
  run "$target" || status=1
fi
exit $status
