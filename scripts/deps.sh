#!/usr/bin/env bash
# Installs the Debian 12 packages FieldLab needs, when they are missing. Sourced by run.sh and test.sh.

# qt6-l10n-tools compiles the translations (lrelease) and checks them (lupdate, in the suite);
# qt6-translations-l10n is Qt's own French for the standard dialogs and buttons (optional at run time).
# lld links the programs and the suites (about four times faster than ld.bfd on their debug info).
# libgif-dev and FFmpeg's libavcodec/libavformat/libswscale-dev write the animated exports (GIF, WebM, MP4).
FIELDLAB_BUILD_PACKAGES=(
  cmake ninja-build g++ lld
  libeigen3-dev libmuparser-dev nlohmann-json3-dev libginac-dev pkgconf
  qt6-base-dev qt6-svg-dev qt6-l10n-tools libqcustomplot-dev libgl-dev
  qt6-translations-l10n
  libgif-dev libavcodec-dev libavformat-dev libswscale-dev
)

# The checks stage of test.sh (issue 6): clang and its runtime libraries for the libFuzzer targets
# (libFuzzer, ASan and UBSan for clang). The g++ sanitizer runtimes come with g++ (libgcc-12-dev).
# ccache keeps the objects of one run of test.sh for the next (the build uses it when present).
FIELDLAB_CHECK_PACKAGES=(
  clang libclang-rt-14-dev ccache
)

# The package stage (scripts/package.sh): dpkg-shlibdeps, which writes the .deb's Depends line.
FIELDLAB_PACKAGE_PACKAGES=(
  dpkg-dev
)

fieldlab_missing_packages() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  echo "${missing[@]}"
}

# fieldlab_ensure_packages PKG...: apt-get installs what is missing (as root, or through sudo).
fieldlab_ensure_packages() {
  local missing
  missing=$(fieldlab_missing_packages "$@")
  [ -z "$missing" ] && return 0
  echo "FieldLab: installing missing Debian packages: $missing"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
      echo "FieldLab: please install as root: apt-get install $missing" >&2
      return 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  # shellcheck disable=SC2086
  $sudo apt-get install -y --no-install-recommends $missing
}

# fieldlab_build [BUILD_DIR] [CMAKE ARGS...]: configures with Ninja and builds everything on every
# core; FIELDLAB_BUILD_TARGETS (space-separated) builds only those targets instead.
fieldlab_build() {
  local dir=${1:-build}
  shift || true
  cmake -S . -B "$dir" -G Ninja "$@"
  local targets=()
  # shellcheck disable=SC2206
  [ -n "${FIELDLAB_BUILD_TARGETS:-}" ] && targets=(--target ${FIELDLAB_BUILD_TARGETS})
  cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
}
