#!/usr/bin/env bash
# Runs the regression-gate example of docs/ci.md exactly as written there (its `- run:` lines, the build
# step left out), in a scratch folder that holds the checkout's data_samples/, configs/ and ci/ and the
# binary as build/scoretrack; fails unless every command succeeds and the JUnit report is written.
# Usage: SCORETRACK=build/scoretrack scripts/test_ci_example.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${SCORETRACK:-$root/build/scoretrack}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/build"
ln -s "$bin" "$work/build/scoretrack"
for d in data_samples configs ci; do ln -s "$root/$d" "$work/$d"; done
# The yaml block of the section "A regression gate for your tracker": each `- run:` line with the lines
# indented below it is one command.
python3 - "$root/docs/ci.md" >"$work/commands.sh" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
section = text.split("## A regression gate for your tracker", 1)[1]
block = re.search(r"```yaml\n(.*?)```", section, re.S).group(1)
commands, current = [], None
for line in block.split("\n"):
    m = re.match(r"\s*- run: (.*)", line)
    if m:
        current = [m.group(1).split("#")[0].strip()]
        commands.append(current)
    elif current is not None and re.match(r"\s{8,}\S", line) and not re.match(r"\s*- ", line):
        current.append(line.strip())
    else:
        current = None
for c in commands:
    cmd = " ".join(c)
    if not cmd.startswith("scripts/build.sh"):
        print(cmd)
PY
[[ $(grep -c . "$work/commands.sh") -eq 4 ]] || { echo "test_ci_example: expected 4 commands in docs/ci.md:" >&2; cat "$work/commands.sh" >&2; exit 1; }
(cd "$work" && bash -euo pipefail commands.sh >"$work/log" 2>&1) || {
  echo "test_ci_example: the docs/ci.md example failed:" >&2; cat "$work/commands.sh" "$work/log" >&2; exit 1; }
grep -q "<testsuite" "$work/out/compare.xml" || { echo "test_ci_example: no JUnit report" >&2; exit 1; }
echo "test_ci_example: the docs/ci.md regression gate runs as written ($(grep -c '<testcase' "$work/out/compare.xml") checks)"
