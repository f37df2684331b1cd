#!/usr/bin/env bash
# tools/check-tree.sh must fail on a tree where a lower layer includes a higher one, and pass
# once the include is gone: a checker that cannot fail would pass every tree.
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
