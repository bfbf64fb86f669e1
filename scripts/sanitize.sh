#!/usr/bin/env bash
# The hunt for crashes (`make sanitize`; .ci/run runs it after the tests):
# the core and VTK-level tests and the randomized stage cases built with
# clang's AddressSanitizer and UndefinedBehaviorSanitizer in a second build
# directory, then a bounded libFuzzer run (FUZZ_SECONDS, default 90) on the
# stages from the kept corpus. Any sanitizer report, broken invariant or
# crash fails it. Needs the packages of install-deps.sh (clang among them).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${SANITIZE_BUILD_DIR:-build-sanitize}"
FUZZ_SECONDS="${FUZZ_SECONDS:-90}"
FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [ ! -f "$BUILD/build.ninja" ]; then
  # RelWithDebInfo without NDEBUG: the asserts and the mesh checks after
  # every pass (CheckMeshInDebug) run too
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g" \
    -DBUILD_SHARED_LIBS=ON -DBUILD_TESTING=ON -DLOCALREMESH_FUZZ=ON \
    -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
fi
cmake --build "$BUILD" -j "$(nproc)" --target LocalRemeshCoreTests LocalRemeshFilterTests LocalRemeshFuzzCases FuzzStages
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# (fewer random cases than the normal suite: the sanitized core is slower)
LOCALREMESH_FUZZ_CASES="${LOCALREMESH_FUZZ_CASES:-600}" "$BUILD/bin/LocalRemeshFuzzCases"
"$BUILD/bin/LocalRemeshCoreTests" --gtest_filter=-*SolverTimings*:*Multigrid*
# hypre's multigrid starts Open MPI, whose allocations left at exit (from its
# unloaded components, so no suppression can name them) LeakSanitizer would
# report: those tests with every check but the leaks
ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" "$BUILD/bin/LocalRemeshCoreTests" --gtest_filter=*Multigrid*
"$BUILD/bin/LocalRemeshFilterTests"
# New inputs the fuzzer finds go to a scratch folder; the corpus in the
# repository is only read (copy a crashing input there to keep it as a test).
mkdir -p "$BUILD/fuzz-corpus"
"$BUILD/bin/FuzzStages" -max_total_time="$FUZZ_SECONDS" -timeout=60 -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$BUILD/" "$BUILD/fuzz-corpus" Testing/Fuzz/corpus
echo "sanitize: all passed"
