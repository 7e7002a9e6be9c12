#!/usr/bin/env bash
# The README's run command: set up, build, and run the main job on the bundled example.
# With a display: opens the desktop application on the default example.
# Without one: runs the command-line solver on it and says where the results are.
set -euo pipefail
cd "$(dirname "$0")/.."
example=${1:-resources/examples/default-sloop.json}
bash scripts/setup-debian.sh
bash scripts/build.sh release
if [ -n "${DISPLAY:-}" ] && [ -x build/release/app/gui/telltale ]; then
  exec build/release/app/gui/telltale "$example"
fi
out=out/$(basename "$example" .json)
build/release/app/cli/telltale-cli run "$example" --out "$out"
echo "run.sh: results written to $out/ (summary.json, history.csv, flying shape, ParaView series)"
