#!/usr/bin/env bash
# FieldLab's test command: installs what is missing, builds into build/, runs the whole suite, then
# the checks of issue 6: the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-sanitize/, zero reports allowed), and the libFuzzer targets (build-fuzz/, about a minute
# of processor time each, side by side, on a copy of their seed corpora). FIELDLAB_QUICK_TEST=1
# stops after the suite; arguments go to that ctest. Each build compiles through ccache when it is
# installed (the checks' packages include it) and links with lld (docs/guide.md, "Building").
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
quick=${FIELDLAB_QUICK_TEST:-0}
packages=("${FIELDLAB_BUILD_PACKAGES[@]}")
[ "$quick" = 1 ] || packages+=("${FIELDLAB_CHECK_PACKAGES[@]}")
fieldlab_ensure_packages "${packages[@]}"

stage_start=$SECONDS
stage() { # stage NAME: reports how long the previous stage took
  echo "FieldLab test.sh: ${1} ($((SECONDS - stage_start)) s since the start)"
}

stage "build and suite"
fieldlab_build build
(cd build && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j"$(nproc)" "$@")
if [ "$quick" = 1 ]; then
  echo "FieldLab test.sh: FIELDLAB_QUICK_TEST=1, the fuzz stage is skipped"
  exit 0
fi

stage "sanitize: ASan + UBSan build of the suite"
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j"$(nproc)"
stage "sanitize: the suite under ASan + UBSan"
ctest --preset sanitize -j"$(nproc)"

stage "fuzz: clang build of the libFuzzer targets"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)"
stage "fuzz: running each target"
tests/fuzz/run.sh build-fuzz "${FIELDLAB_FUZZ_SECONDS:-60}"
stage "done"
