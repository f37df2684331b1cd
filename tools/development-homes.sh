#!/usr/bin/env bash
# The development set of real homes (frozen: docs/real-homes-development.md), one path a line,
# for tools/real-homes.sh: the 9 example homes of Debian's Sweet Home 3D (extracted from its jar
# into CACHE), the FZK-Haus of assimp-testmodels, and the homes in ../shared/data/real_homes that
# are present. A home whose package or folder is missing is left out, with a line on stderr.
#   tools/development-homes.sh CACHE
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 CACHE" >&2; exit 2; }
cache=$1
root=$(cd "$(dirname "$0")/.." && pwd)
jar=/usr/share/sweethome3d/sweethome3d.jar
if [ -f "$jar" ]; then
  mkdir -p "$cache/sweethome3d"
  unzip -o -q -j "$jar" 'com/eteks/sweethome3d/io/resources/examples/*.xml' -d "$cache/sweethome3d"
  ls "$cache"/sweethome3d/*.xml
else
  echo "development-homes: $jar missing (apt-get install sweethome3d): no Sweet Home 3D examples" >&2
fi
fzk=/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc
if [ -f "$fzk" ]; then echo "$fzk"; else echo "development-homes: $fzk missing (apt-get install assimp-testmodels)" >&2; fi
shared=$root/../shared/data/real_homes
for h in duplex_a jasmin_sun_105 smiley_west_allplan vlg_apartment fzk_haus_ac20; do
  if [ -d "$shared/$h" ]; then echo "$shared/$h"; else echo "development-homes: $shared/$h missing" >&2; fi
done
