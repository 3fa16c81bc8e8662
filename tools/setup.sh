#!/usr/bin/env bash
# Installs every Debian package that stride's build, tests and scripts need. Idempotent: a package already
# installed is left as it is. Run as root (or with sudo) on Debian 12.
#   tools/setup.sh            build + test dependencies, and the real programs the tests check output with
#   STRIDE_SETUP_MINIMAL=1    only what is needed to build the library and the CLI
set -euo pipefail

build_packages=(cmake g++ make pkg-config libglm-dev libxml2-dev libcli11-dev
                googletest libgtest-dev libgmock-dev libbenchmark-dev clang-format)
check_packages=(libxml2-utils clang libclang-rt-14-dev view3dscene xvfb xauth chromium chromium-driver
                imagemagick fonts-dejavu-core nodejs default-jre-headless libsaxonhe-java)

wanted=("${build_packages[@]}")
[ "${STRIDE_SETUP_MINIMAL:-0}" = 1 ] || wanted+=("${check_packages[@]}")

missing=()
for package in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" = 0 ] || sudo_cmd=(sudo)
  echo "setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi

# npm ships inside the nodesource nodejs package on some machines and as Debian's npm package on others.
if [ "${STRIDE_SETUP_MINIMAL:-0}" != 1 ] && ! command -v npm >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends npm || true
fi
