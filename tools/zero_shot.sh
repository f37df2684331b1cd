#!/usr/bin/env bash
# A trained run's agent on houses it never trained on, zero-shot: now a use of the one real-home
# tool (tools/real-homes.sh --run), kept for the scripts that call it.
#   tools/zero_shot.sh RUN_DIR HOUSES_DIR OUT_DIR     HOUSES_DIR: imported house folders + houses.json
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: $0 RUN_DIR HOUSES_DIR OUT_DIR" >&2
  exit 2
fi
exec "$(dirname "$0")/real-homes.sh" --run "$1" --imported "$2" ${GRAPH_FLAGS:+--graph-flags "$GRAPH_FLAGS"} "$3"
