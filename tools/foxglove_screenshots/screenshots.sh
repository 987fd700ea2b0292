#!/usr/bin/env bash
# Screenshots of an srocket MCAP file as a user sees it: Lichtblick (the open-source fork of
# Foxglove Studio), built from its public source, served on 127.0.0.1, opened in headless Debian
# Chromium with the file (remote-file source) and foxglove/srocket-layout.json, one screenshot
# per seek time. Not run by CI; see README.md beside this script.
#
#   tools/foxglove_screenshots/screenshots.sh FILE.mcap [OUT_DIR] [T_S ...]
#
# Environment: VIEWER_CACHE (default ~/.cache/srocket-viewer: tools, Lichtblick source and
# build), LICHTBLICK_SRC (an existing Lichtblick checkout to build or reuse instead of cloning),
# LICHTBLICK_REF (tag to clone, default v1.28.1), PORT (default 8765), CHROMIUM (default
# /usr/bin/chromium), SETTLE_MS (wait before each screenshot, default 20000), SHOTS_AT_MS (a
# series of screenshots per seek time instead, at these comma-separated times after loading),
# LAYOUT (another layout file), LOG_RANGES=1 (log the viewer's reads of the file).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
[ $# -ge 1 ] || { sed -n 2,16p "$0"; exit 2; }
mcap=$(realpath "$1")
out=$(realpath -m "${2:-screenshots}")
shift $(( $# >= 2 ? 2 : 1 ))
times=("$@")
[ ${#times[@]} -gt 0 ] || times=(0 30 60 200 400 700)
cache=${VIEWER_CACHE:-$HOME/.cache/srocket-viewer}
ref=${LICHTBLICK_REF:-v1.28.1}
src=${LICHTBLICK_SRC:-$cache/lichtblick}
port=${PORT:-8765}
export CHROMIUM=${CHROMIUM:-/usr/bin/chromium}

[ -f "$mcap" ] || { echo "no such file: $mcap" >&2; exit 2; }
command -v node >/dev/null || { echo "node (>= 20) is needed" >&2; exit 2; }
[ -x "$CHROMIUM" ] || { echo "no Chromium at $CHROMIUM: apt-get install chromium" >&2; exit 2; }
mkdir -p "$cache/tools"

# 1. tools from the npm registry: yarn (Lichtblick's pinned 4.17.0, as @yarnpkg/cli-dist, so no
#    corepack download), playwright-core (driving the system Chromium; no browser download),
#    @mcap/core (the file's start time)
if [ ! -f "$cache/tools/node_modules/@yarnpkg/cli-dist/bin/yarn.js" ]; then
  npm install --prefix "$cache/tools" --no-audit --no-fund \
    @yarnpkg/cli-dist@4.17.0 playwright-core@1.66.1 @mcap/core@2.2.2
fi
yarn="$cache/tools/node_modules/@yarnpkg/cli-dist/bin/yarn.js"

# 2. Lichtblick: clone, install, build (CPU-heavy: tens of minutes, at the lowest priority)
if [ ! -f "$src/web/.webpack/index.html" ]; then
  if [ ! -d "$src" ]; then
    git clone --depth 1 --branch "$ref" https://github.com/lichtblick-suite/lichtblick "$src"
  fi
  (
    cd "$src"
    # bypass .yarn/yarn-wrapper.js (it requires corepack) and let yarn adjust the lock file
    # where a pinned version is not on the registry
    export YARN_IGNORE_PATH=1 YARN_ENABLE_IMMUTABLE_INSTALLS=false
    export NODE_OPTIONS=--max-old-space-size=6144
    # the swaps of the README (pinned versions the registry lacks), merged into package.json
    node -e '
      const fs = require("fs");
      const p = JSON.parse(fs.readFileSync("package.json", "utf8"));
      p.resolutions = Object.assign({
        "@lichtblick/eslint-plugin": "1.0.4",
        "@lichtblick/rosbag2": "1.0.0",
        "@lichtblick/rosbag2-web": "1.0.0",
        "@lichtblick/tsconfig": "1.0.0",
        "flatbuffers_reflection": "0.0.7",
      }, p.resolutions || {});
      fs.writeFileSync("package.json", JSON.stringify(p, null, 2) + "\n");'
    nice -n 19 node "$yarn" install
    # the substituted tsconfig's "moduleResolution": "node" needs this under TypeScript 6 (the
    # file is JSON with comments: a text edit, once)
    node -e '
      const fs = require("fs");
      const f = "node_modules/@lichtblick/tsconfig/base.json";
      if (fs.existsSync(f)) {
        const t = fs.readFileSync(f, "utf8");
        if (!t.includes("ignoreDeprecations")) {
          fs.writeFileSync(f, t.replace(/"compilerOptions"\s*:\s*\{/,
            (m) => m + "\n    \"ignoreDeprecations\": \"6.0\","));
        }
      }'
    nice -n 19 node "$yarn" run web:build:prod
  )
fi

# 3. serve the build, the file and the layout on 127.0.0.1
served=$(mktemp -d)
trap 'kill $server 2>/dev/null || true; rm -rf "$served"' EXIT
ln -s "$mcap" "$served/flight.mcap"
ln -s "$(realpath "${LAYOUT:-$repo/foxglove/srocket-layout.json}")" "$served/layout.json"
node "$here/serve.mjs" "$src/web/.webpack" "$port" "$served" &
server=$!
sleep 1

# 4. screenshots
base="http://127.0.0.1:$port/"
# (run from the tools directory, so that its node_modules resolve the imports)
cp "$here/shoot.mjs" "$cache/tools/shoot.mjs"
node "$cache/tools/shoot.mjs" "$base" "$mcap" \
  "${base}srocket/flight.mcap" "${base}srocket/layout.json" "$out" "${times[@]}"
echo "screenshots in $out"
