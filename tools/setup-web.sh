#!/usr/bin/env bash
# Installs the browser-side pieces, with npm, into a gitignored folder: the players `stride walk --web-runtime
# local|embed` copies beside or into its pages (the pinned versions of x3d/include/stride/x3d/web_runtime.hpp),
# and what the page tests drive them with:
#   x3dom        X3DOM (npm ships the core build: no HAnim nodes; the X3DOM page uses plain Transforms)
#   x_ite        X_ITE (plays HAnim nodes)
#   playwright-core  drives Debian's chromium (no browser download)
# Folder: $STRIDE_WEB_DIR, default build/web in the repository (build*/ is gitignored). Idempotent: when the pinned
# versions are already there nothing is fetched. The tests and the stride command look in the same place
# (tests/x3d/browser_test.cpp; stride --web-dir, STRIDE_WEB_DIR, else build/web beside build/tools/stride).
set -euo pipefail
cd "$(dirname "$0")/.."
web_dir=${STRIDE_WEB_DIR:-$PWD/build/web}
packages=(x3dom@1.8.3 x_ite@15.0.1 playwright-core@1.66.0)

if ! command -v npm >/dev/null 2>&1; then
  echo "setup-web: npm not found (tools/setup.sh installs nodejs/npm)" >&2
  exit 1
fi

mkdir -p "$web_dir"
have_all=1
for spec in "${packages[@]}"; do
  name=${spec%@*}
  version=${spec##*@}
  manifest="$web_dir/node_modules/$name/package.json"
  if [ ! -f "$manifest" ] || ! grep -q "\"version\": *\"$version\"" "$manifest"; then
    have_all=0
  fi
done

if [ "$have_all" = 1 ]; then
  echo "setup-web: ${packages[*]} present in $web_dir"
  exit 0
fi

[ -f "$web_dir/package.json" ] || echo '{ "name": "stride-web-checks", "private": true }' >"$web_dir/package.json"
echo "setup-web: installing ${packages[*]} into $web_dir"
# playwright-core never downloads a browser; the tests use /usr/bin/chromium.
PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm install --prefix "$web_dir" --no-audit --no-fund --save-exact "${packages[@]}"
