#!/usr/bin/env bash
# The 9 example homes of Debian's sweethome3d jar imported, their graphs built and audited
# (issue #18's figures): OUT/houses/<Home>/, OUT/graphs/, OUT/audit.md, OUT/audit.json.
#   tools/sweethome-examples.sh OUT [SPLIT]     (GRAPH_FLAGS: extra `emnav graph` flags,
#                                                EMNAV: the binary, default build/tools/emnav)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 OUT [train|val_unseen|test]" >&2; exit 2; }
out=$1 split=${2:-test}
here=$(cd "$(dirname "$0")/.." && pwd)
emnav=${EMNAV:-$here/build/tools/emnav}
jar=/usr/share/sweethome3d/sweethome3d.jar
[ -f "$jar" ] || { echo "$jar: not installed (apt-get install sweethome3d)" >&2; exit 1; }
mkdir -p "$out/xml"
unzip -o -q -j "$jar" 'com/eteks/sweethome3d/io/resources/examples/*.xml' -d "$out/xml"
for xml in "$out"/xml/*.xml; do
  name=$(basename "$xml" .xml)
  "$emnav" import "$xml" --out "$out/houses/$name" --split "$split" --force >/dev/null
  # shellcheck disable=SC2086
  "$emnav" graph --scene "$out/houses/$name/house.glb" --out "$out/graphs" --no-image ${GRAPH_FLAGS:-} >/dev/null
done
"$emnav" audit "$out"/houses/*/ --graphs "$out/graphs" --json "$out/audit.json" | tee "$out/audit.md"
