#!/usr/bin/env bash
# Every real-home figure from one tool (tools/real_homes.py, Debian's python3): homes imported,
# graphed and audited, and with --run a trained agent evaluated on them zero-shot.
#   tools/real-homes.sh [--run RUN] [--graph-flags "..."] OUT HOME...
#   tools/real-homes.sh OUT $(tools/development-homes.sh CACHE)     the development set
exec /usr/bin/python3 "$(dirname "$0")/real_homes.py" "$@"
