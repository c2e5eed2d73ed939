#!/usr/bin/env bash
# Quadra's one entry point for a fresh Debian 12 machine (run as root):
#   ./setup.sh demo   install what is missing, build, run the main job on data/floorplan.poly.txt
#   ./setup.sh test   install what is missing, build, run every test through ctest, then the
#                     same suite built with AddressSanitizer + UBSan (build-asan/; skip that part
#                     with QUADRA_SKIP_SANITIZE=1)
#   ./setup.sh sanitize   only the ASan + UBSan suite (build-asan/)
# Both are idempotent: packages already present are skipped, and the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

BUILD_DIR=${QUADRA_BUILD_DIR:-build}
OUT_DIR=${QUADRA_OUT_DIR:-out}
JOBS=${QUADRA_JOBS:-2}

# Every Debian package the build, the tests and the tools need (see docs/dependencies.md).
PACKAGES=(
  build-essential cmake pkg-config git
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libboost-graph-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libmuparser-dev
  libcairo2-dev libcpp-httplib-dev libsuitesparse-dev libopenblas-dev libhypre-dev
  python3 python3-numpy
  chromium
)

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    local sudo=""
    [[ $(id -u) -ne 0 ]] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

# playwright-core for the studio's browser test (tests/web/package-lock.json pins it).
install_web_test_tools() {
  if ! command -v node > /dev/null; then
    local sudo=""
    [[ $(id -u) -ne 0 ]] && sudo="sudo"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nodejs npm
  fi
  if [[ ! -d tests/web/node_modules/playwright-core ]]; then
    (cd tests/web && npm ci --no-audit --no-fund --loglevel=error)
  fi
}

build() {
  if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
    cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "$@"
  fi
  cmake --build "$BUILD_DIR" -j"$JOBS"
}

run_demo() {
  mkdir -p "$OUT_DIR"
  local quadra="$BUILD_DIR/apps/quadra" poly=data/floorplan.poly.txt
  "$quadra" check "$poly"
  "$quadra" mesh "$poly" -a 0.02 -o "$OUT_DIR/floorplan.msh" --stats "$OUT_DIR/floorplan.stats.json"
  "$quadra" mesh "$poly" -a 0.02 -o "$OUT_DIR/floorplan.png" --color-quality
  "$quadra" quality "$OUT_DIR/floorplan.msh"
  "$quadra" solve data/floorplan.problem.json -o "$OUT_DIR/floorplan-heat"
  echo
  echo "outputs in $(realpath "$OUT_DIR"):"
  ls -1 "$OUT_DIR" | sed 's/^/  /'
}

run_tests() {
  ctest --test-dir "$BUILD_DIR" -j"$JOBS" --output-on-failure "$@"
}

# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (any report fails the test:
# UBSan does not recover, LSan reports leaks; tests/lsan.supp lists the known leaks of others).
# -O1 -g1: ASan's recommended level, line tables for the reports, and a lighter build than
# -O2 -g. The heavy tests shrink under QUADRA_SANITIZED_TESTS (tests/CMakeLists.txt). The
# browser end-to-end test runs here too: it drives the sanitized `quadra serve`.
run_sanitized_tests() {
  BUILD_DIR=${QUADRA_ASAN_BUILD_DIR:-build-asan}
  build -DQUADRA_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0} \
    UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    run_tests -E "$SANITIZE_EXCLUDE"
}

# Tests left out of the sanitizer run (a ctest -E regex; they still run in the normal suite),
# each with its reason in docs/robustness.md. None today: the four once here (the browser test,
# tri_merge's UBSan in Boost.Graph, bench's heap counter under ASan, sweep's thread comparison)
# are fixed and run sanitized ("Formerly excluded" there). An empty regex excludes nothing.
SANITIZE_EXCLUDE=''

case "${1:-}" in
  demo) install_packages; build; run_demo ;;
  test)
    install_packages; install_web_test_tools; build; run_tests
    [[ -n ${QUADRA_SKIP_SANITIZE:-} ]] || run_sanitized_tests
    ;;
  sanitize) install_packages; run_sanitized_tests ;;
  *) echo "usage: $0 demo|test|sanitize" >&2; exit 2 ;;
esac
