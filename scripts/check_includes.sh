#!/usr/bin/env bash
# The include boundaries (docs/architecture.md): a library's detail/ headers are included only
# by that library, its tests (tests/<lib>/), its benchmark (bench/<lib>_bench.cpp) and a
# benchmark the build grants them (`telltale_internal_headers(<bench> <lib>)` in
# bench/CMakeLists.txt: one list for the build and this check); nothing
# spells a path through the source tree ("solver/...") around the per-library include folders.
# The build enforces the first for solver/ (each library sees only the public headers of what
# it links); this check also covers viz, app and the tests. Exit 1 naming every violation.
set -euo pipefail
cd "$(dirname "$0")/.."
bad=0
# "bench/<target>.cpp <lib> [<lib> ...]" for each grant in bench/CMakeLists.txt
granted=$(sed -nE 's/^telltale_internal_headers\(([a-z_]+) ([a-z_ ]+)\).*/bench\/\1.cpp \2 /p' bench/CMakeLists.txt)
while IFS= read -r line; do
  file=${line%%:*}
  inc=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"$line")
  lib=${inc%%/*}
  case "$file" in
    solver/$lib/*|tests/$lib/*|bench/${lib}_bench.cpp|viz/*) [ "$lib" = viz ] || [[ "$file" != viz/* ]] && continue ;;
  esac
  grep -qE "^$file( [a-z_]+)* $lib " <<<"$granted" && continue
  echo "check_includes: $file includes $inc, an internal header of $lib" >&2
  bad=1
done < <(git grep -n -E '#include "[a-z_]+/detail/' -- '*.cpp' '*.h' || true)
if git grep -n -E '#include "solver/' -- '*.cpp' '*.h'; then
  echo "check_includes: the lines above reach into solver/ by its source path" >&2
  bad=1
fi
[ "$bad" = 0 ] && echo "check_includes: every detail/ header is included only by its own library and tests"
exit "$bad"
