#!/usr/bin/env bash
# clang-tidy with the root .clang-tidy on the C++ files changed since the last landing CI
# passed: tidy.sh [build dir with compile_commands.json, default build/release].
# The base is the commit in .ci/tidy-base (main's HEAD when the landing now being prepared
# began; update it then: `git rev-parse HEAD > .ci/tidy-base`). A base left old only lints
# more files. Where it is unknown (a shallow clone) or not an ancestor of HEAD, the files of
# the last commit (HEAD~1); with no parent at all, every file. Uncommitted edits count too.
# Only the checks in .clang-tidy's WarningsAsErrors fail the run; the others are counted.
set -euo pipefail
cd "$(dirname "$0")/.."
db=${1:-build/release}
jobs=${TELLTALE_JOBS:-$(nproc)}
[ -f "$db/compile_commands.json" ] || { echo "tidy: no $db/compile_commands.json (configure first)" >&2; exit 2; }

base=$(tr -d '[:space:]' <.ci/tidy-base 2>/dev/null || true)
if [ -n "$base" ] && git cat-file -e "$base^{commit}" 2>/dev/null && git merge-base --is-ancestor "$base" HEAD; then
  changed=$(git diff --name-only --diff-filter=d "$base" --)
  since="since $(git rev-parse --short "$base") (.ci/tidy-base)"
elif git rev-parse -q --verify HEAD~1 >/dev/null; then
  changed=$(git diff --name-only --diff-filter=d HEAD~1 --)
  since="of the last commit (.ci/tidy-base '$base' is not in this clone's history)"
else
  changed=$(git ls-files)
  since="of the whole tree (no history)"
fi

# Translation units: a changed .cpp itself; a changed header through the .cpp beside it of
# the same name, else the first .cpp that includes it (its diagnostics come with that unit:
# HeaderFilterRegex).
units=$(python3 - "$db/compile_commands.json" "$changed" <<'PY'
import json, os, subprocess, sys
db = {os.path.relpath(e["file"]) for e in json.load(open(sys.argv[1]))}
out = []
for f in sys.argv[2].split():
    stem, ext = os.path.splitext(f)
    if ext == ".cpp" and f in db:
        out.append(f)
    elif ext == ".h":
        if stem + ".cpp" in db:
            out.append(stem + ".cpp")
            continue
        users = subprocess.run(["git", "grep", "-l", "--", '#include "' + f.split("/", 1)[-1] + '"', "*.cpp"],
                               capture_output=True, text=True).stdout.split()
        users += subprocess.run(["git", "grep", "-l", "--", '#include "' + f + '"', "*.cpp"],
                                capture_output=True, text=True).stdout.split()
        users = sorted(u for u in set(users) if u in db)
        if users:
            out.append(users[0])
print("\n".join(sorted(set(out))))
PY
)
n=$(printf '%s' "$units" | grep -c . || true)
echo "tidy: $n translation units for the files changed $since"
[ "$n" -eq 0 ] && exit 0
# The test programs compile with GCC's precompiled header (tests/CMakeLists.txt), which clang
# cannot read ("not a valid precompiled PCH file"): a copy of the database without the
# `-include .../cmake_pch.hxx` lets clang-tidy compile each unit from its own includes alone,
# so a unit that leans on the PCH for a header it does not include fails here.
tmpdb=$(mktemp -d)
log=$(mktemp)
trap 'rm -rf "$tmpdb" "$log"' EXIT
python3 - "$db/compile_commands.json" "$tmpdb/compile_commands.json" <<'PY'
import json, re, sys
db = json.load(open(sys.argv[1]))
pch = re.compile(r" -Winvalid-pch| -include \S*/cmake_pch\.hxx")
for e in db:
    if "command" in e:
        e["command"] = pch.sub("", e["command"])
json.dump(db, open(sys.argv[2], "w"), indent=0)
PY
status=0
printf '%s\n' "$units" | xargs -P "$jobs" -I{} sh -c 'clang-tidy -p "$1" --quiet "$2" 2>&1' _ "$tmpdb" {} >"$log" || status=$?
# The errors with the source line and caret clang prints under each; "N warnings generated"
# chatter dropped.
grep -v -E "^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$" "$log" | grep -A2 -E "error:|Error while processing" || true
echo "tidy: warnings not kept as errors, by check:"
grep -oE "warning: .*\[[a-z.-]+[^]]*\]$" "$log" | grep -oE "\[[^]]*\]$" | sort | uniq -c | sort -rn || true
if [ "$status" -ne 0 ]; then
  echo "tidy: FAILED (the errors above: checks in .clang-tidy WarningsAsErrors)" >&2
  exit 1
fi
echo "tidy: passed"
