#!/usr/bin/env bash
# Builds the Debian package: installs what is missing (dpkg-dev for the Depends line besides the
# build packages), builds into build/ and runs CPack there. The package lands in build/, named
# fieldlab_<version>_amd64.deb.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
fieldlab_ensure_packages "${FIELDLAB_BUILD_PACKAGES[@]}" "${FIELDLAB_PACKAGE_PACKAGES[@]}"
fieldlab_build build "$@"
(cd build && cpack -G DEB)
