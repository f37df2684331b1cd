#!/usr/bin/env bash
# tools/docs/check-docs.py must fail on documentation that breaks each of its rules, and pass
# once each is fixed: a checker that cannot fail would pass every tree.
#   tests/docs_check_selftest.sh PATH/TO/check-docs.py
set -euo pipefail
check=$1
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/docs/results" "$tree/docs/images"
printf '# x\n\nSee [the commands](docs/commands.md) and ![a picture](docs/images/p.png).\n' > "$tree/README.md"
printf '# Commands\n\nMeasured on 2026-12-24.\n' > "$tree/docs/commands.md"
printf '# Results\n\nMeasured on 2026-12-24 (issue #40, part 2).\n' > "$tree/docs/results/README.md"
expect_fail() {  # $1: the message expected
  if out=$(/usr/bin/python3 "$check" "$tree" 2>&1); then
    echo "FAIL: check-docs passed: $1"; exit 1
  fi
  grep -q -- "$1" <<<"$out" || { echo "FAIL: expected '$1' in: $out"; exit 1; }
}
expect_fail "docs/commands.md:3: a date ('2026-12-24')"
expect_fail "README.md:3: 'docs/images/p.png' does not resolve"
printf '# Commands\n\nMeasured today.\n' > "$tree/docs/commands.md"
head -c 310000 /dev/zero > "$tree/docs/images/p.png"
expect_fail "'docs/images/p.png' is 310 KB"
head -c 1000 /dev/zero > "$tree/docs/images/p.png"
printf 'Issue #12 says so.\n' >> "$tree/docs/commands.md"
expect_fail "an issue number ('Issue #12')"
printf '# Commands\n' > "$tree/docs/commands.md"
for i in $(seq 1 200); do echo "line $i" >> "$tree/README.md"; done
expect_fail "README.md:203: 203 lines"
printf '# x\n\nSee [the commands](docs/commands.md) and ![a picture](docs/images/p.png).\n' > "$tree/README.md"
/usr/bin/python3 "$check" "$tree" >/dev/null || { echo "FAIL: check-docs rejects fixed docs"; exit 1; }
echo "check-docs catches a date, an issue number, a long README, a broken link and a large image, and passes the fixed docs"
