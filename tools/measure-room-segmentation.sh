#!/usr/bin/env bash
# Room segmentation's quality bar (issue #18): labelled homes imported with their rooms withheld
# (`emnav import --segment-rooms`), each true room's best IoU with a segment, and per set the
# rooms matched at IoU >= 0.7. Sets: the FZK-Haus (assimp-testmodels), the Sweet Home 3D
# example homes (the sweethome3d jar), generated houses (one- and two-storey). Sets whose
# files are missing are skipped.
#   tools/measure-room-segmentation.sh [EMNAV] [WORK_DIR]   (per-room lines in WORK_DIR/iou.txt)
set -euo pipefail
emnav=${1:-$(cd "$(dirname "$0")/.." && pwd)/build/tools/emnav}
work=${2:-$(mktemp -d)}
mkdir -p "$work"
: >"$work/iou.txt"

# measure SET SOURCE...: imports each source with --segment-rooms, appends "SET NAME IoU ..." lines.
measure() {
  local set=$1 src name
  shift
  for src in "$@"; do
    name=$(basename "$src")
    name=${name%.*}
    [[ $name == house ]] && name=$(basename "$(dirname "$src")")
    "$emnav" import "$src" --out "$work/$set/$name" --segment-rooms --force 2>/dev/null |
      sed -n "s/^  IoU /$set $name IoU /p" >>"$work/iou.txt"
  done
  awk -v s="$set" '$1 == s { n++; if ($4 >= 0.7) k++ } END { if (n) printf "%-10s %d of %d rooms at IoU >= 0.7 (%.0f %%)\n", s, k, n, 100 * k / n }' "$work/iou.txt"
}

fzk=/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc
[[ -f $fzk ]] && measure fzk "$fzk"
jar=/usr/share/sweethome3d/sweethome3d.jar
if [[ -f $jar ]]; then
  unzip -o -q -j "$jar" 'com/eteks/sweethome3d/io/resources/examples/*.xml' -d "$work/sh3d_xml"
  measure sh3d "$work"/sh3d_xml/*.xml
fi
"$emnav" gen-houses --count 20 --seed 1 --out "$work/gen1" >/dev/null 2>&1
measure gen1 "$work"/gen1/*/house.glb
"$emnav" gen-houses --count 10 --seed 7 --floors 2 --out "$work/gen2" >/dev/null 2>&1
measure gen2 "$work"/gen2/*/house.glb
echo "per room: $work/iou.txt"
