#!/usr/bin/env bash
# tools/check-tree.sh must fail on a tree where a lower layer includes a higher one, where a
# function is over 150 lines or where two modules include each other, and pass
# once each is fixed: a checker that cannot fail would pass every tree.
#   tests/check_tree_selftest.sh PATH/TO/check-tree.sh
set -euo pipefail
check=$1
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/assets/core" "$tree/sim/nav" "$tree/agent"
printf '#pragma once\n' > "$tree/agent/policy.h"
printf '#include "assets/core/error.h"\n#include "agent/policy.h"\n' > "$tree/sim/nav/nav_graph.cpp"
printf '#pragma once\n' > "$tree/assets/core/error.h"
git -C "$tree" init -q
if out=$(bash "$check" "$tree" 2>&1); then
  echo "FAIL: check-tree passed a tree where sim/nav includes agent/:"; echo "$out"; exit 1
fi
grep -q 'sim/nav/nav_graph.cpp (sim/nav) includes agent/policy.h (agent)' <<<"$out" ||
  { echo "FAIL: unexpected message: $out"; exit 1; }
printf '#include "assets/core/error.h"\n' > "$tree/sim/nav/nav_graph.cpp"
bash "$check" "$tree" >/dev/null || { echo "FAIL: check-tree rejects a clean tree"; exit 1; }
echo "check-tree catches an upward include and passes the fixed tree"

# A function of 151 lines, and an include cycle between two modules of one folder.
{
  echo 'int longFunction() {'
  for i in $(seq 1 149); do echo "  int v$i = $i;"; done
  echo '}'
} > "$tree/sim/nav/long.cpp"
if out=$(bash "$check" "$tree" 2>&1); then
  echo "FAIL: check-tree passed a function of 151 lines:"; echo "$out"; exit 1
fi
grep -q 'sim/nav/long.cpp:1: a function of 151 lines' <<<"$out" || { echo "FAIL: unexpected message: $out"; exit 1; }
rm "$tree/sim/nav/long.cpp"
printf '#pragma once\n' > "$tree/sim/nav/a.h"
printf '#pragma once\n' > "$tree/sim/nav/b.h"
printf '#include "sim/nav/a.h"\n#include "sim/nav/b.h"\n' > "$tree/sim/nav/a.cpp"
printf '#include "sim/nav/b.h"\n#include "sim/nav/a.h"\n' > "$tree/sim/nav/b.cpp"
if out=$(bash "$check" "$tree" 2>&1); then
  echo "FAIL: check-tree passed an include cycle:"; echo "$out"; exit 1
fi
grep -q 'include cycle sim/nav/a -> sim/nav/b -> sim/nav/a' <<<"$out" || { echo "FAIL: unexpected message: $out"; exit 1; }
printf '#include "sim/nav/b.h"\n' > "$tree/sim/nav/b.cpp"
bash "$check" "$tree" >/dev/null || { echo "FAIL: check-tree rejects the tree without the cycle"; exit 1; }
echo "check-tree catches a long function and an include cycle, and passes the fixed tree"
