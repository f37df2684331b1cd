#!/usr/bin/env bash
# Checks the source tree's structure, as a test (tests/CMakeLists.txt runs it):
#   1. no file includes a header of a layer above its own (the table below: each module and
#      the modules it may include; DESIGN.md "Lower layers never include higher ones");
#   2. no source file over 1,000 lines;
#   3. <torch/torch.h> only in agent/ (every file that includes it costs ~15 s and 1 GB to build);
#   4. no function or lambda over 150 lines outside tests/, counted brace to brace (DESIGN.md "A
#      pipeline is stages, each a function");
#   5. no include cycle between modules (a header and its .cpp), which the layering table cannot
#      see inside one folder.
#   Rules 4 and 5: tools/tree/tree_rules.py (Debian's python3).
#   tools/check-tree.sh [ROOT]   (default: the checkout this script is in)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"

declare -A allowed=(
  [assets/core]="assets/core"
  [assets]="assets/core assets"
  [render]="assets/core assets render"
  [scenes]="assets/core assets render scenes"
  [sim/nav]="assets/core assets render sim/nav"
  [sim/tasks]="assets/core sim/nav sim/tasks"
  [sim/eval]="assets/core sim/nav sim/tasks sim/eval"
  [sim/episodes]="assets/core assets render sim/nav sim/tasks sim/eval sim/episodes"
  [sim/rollout]="assets/core assets render sim/nav sim/tasks sim/eval sim/episodes sim/rollout"
  [agent/formats]="assets/core assets sim/nav sim/tasks agent/formats"
  [agent/experiment]="assets/core agent/experiment"
  [agent/model]="assets/core agent/formats agent/model"
  [agent/train]="assets/core assets sim/nav sim/tasks agent/formats agent/model agent/train"
  [agent/vision]="assets/core assets render sim/nav sim/tasks sim/episodes agent/formats agent/model agent/vision"
  [agent/distributed]="assets/core agent/formats agent/model agent/train agent/distributed"
  [agent/run]="assets/core assets render sim/nav sim/tasks sim/eval sim/episodes sim/rollout agent/formats agent/model agent/train agent/vision agent/distributed agent/run"
  [agent]="agent"
)

# The module a path belongs to: the longest key of `allowed` that prefixes it; "" = unrestricted
# (tools/, tests/, scenes/example/ sit above every layer).
module_of() {
  local p=$1 best="" m
  for m in "${!allowed[@]}"; do
    if [[ $p == "$m"/* && ${#m} -gt ${#best} ]]; then best=$m; fi
  done
  printf '%s' "$best"
}

failures=0
fail() { echo "check-tree: $*" >&2; failures=$((failures + 1)); }

mapfile -t files < <(git ls-files -co --exclude-standard -- '*.h' '*.cpp' | grep -v -E '^build')
for f in "${files[@]}"; do
  [[ -f $f ]] || continue
  mod=$(module_of "$f")
  if [[ -n $mod ]]; then
    while IFS= read -r inc; do
      target=$(module_of "$inc")
      [[ -z $target ]] && { [[ $inc == tools/* || $inc == tests/* ]] && fail "$f includes $inc (tools/ and tests/ are above every layer)"; continue; }
      case " ${allowed[$mod]} " in
        *" $target "*) ;;
        *) fail "$f ($mod) includes $inc ($target), which $mod may not depend on" ;;
      esac
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f")
  fi
  lines=$(wc -l < "$f")
  (( lines <= 1000 )) || fail "$f has $lines lines (at most 1,000: split it by concern)"
  if [[ $f != agent/* ]] && grep -q '#include <torch/' "$f"; then
    fail "$f includes LibTorch outside agent/"
  fi
done

# 4 and 5.
tree_rules=$(dirname "${BASH_SOURCE[0]}")/tree/tree_rules.py
mapfile -t sources < <(for f in "${files[@]}"; do [[ -f $f ]] && printf '%s\n' "$f"; done)
mapfile -t non_test < <(printf '%s\n' "${sources[@]}" | grep -v '^tests/')
while IFS= read -r line; do fail "$line"; done < <(/usr/bin/python3 "$tree_rules" functions 150 "${non_test[@]}" || true)
while IFS= read -r line; do fail "$line"; done < <(/usr/bin/python3 "$tree_rules" cycles "${sources[@]}" || true)

if (( failures > 0 )); then
  echo "check-tree: $failures problem(s) in $root" >&2
  exit 1
fi
echo "check-tree: ${#files[@]} files: layering, sizes, function lengths, include cycles and LibTorch includes ok"
