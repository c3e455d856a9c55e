#!/usr/bin/env bash
# The unit suite under AddressSanitizer and UndefinedBehaviorSanitizer, in its own build folder
# (build-sanitize); any report fails. With `scenes`, also the scene tests and a short scene run by
# dfsi-run (the scene library's build under the sanitizers takes as long again).
#   usage: scripts/sanitize.sh [scenes]
# (scripts/test.sh runs it after the test suite when DFSI_SANITIZE=ON, as in CI, and with scenes
# when DFSI_SANITIZE=all; scripts/setup.sh must have run.)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build-sanitize"
scenes=${1:-}
targets=(dfsi_unit dfsi_unit_cholmod)
[[ $scenes == scenes ]] && targets+=(dfsi_unit_scene dfsi-run)
# -O1 with line tables: quicker to build than -O2 -g, and the reports still name lines.
# (-Wno-maybe-uninitialized: GCC 12 reports false positives in std::variant copies under ASan)
flags="-O1 -g1 -DNDEBUG -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -Wno-maybe-uninitialized"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DDFSI_WITH_PETSC=OFF \
      -DDFSI_BUILD_EXAMPLES=OFF -DDFSI_BUILD_BENCHMARKS=OFF > "$build.log"
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}" >> "$build.log"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export OPENBLAS_NUM_THREADS=1
for t in "${targets[@]}"; do
  [[ $t == dfsi-run ]] && continue
  "$build/tests/$t" > "$build/$t.log" 2>&1 || { tail -40 "$build/$t.log"; echo "sanitize: $t failed"; exit 1; }
  tail -2 "$build/$t.log"
done
if [[ $scenes == scenes ]]; then
  "$build/dfsi-run" --end 0.02 --output "$build/settling_disk" "$here/examples/05-settling-disk/settling_disk.toml" \
    > "$build/scene.log" 2>&1 || { tail -40 "$build/scene.log"; echo "sanitize: the scene failed"; exit 1; }
  echo "sanitize: the scene tests and the settling-disk scene ran clean under ASan and UBSan too"
fi
echo "sanitize: the unit suite ran clean under ASan and UBSan"
