#!/bin/sh
# Build the libFuzzer harness against a double and a float render of the
# generated C (clang -fsanitize=fuzzer,address,undefined) and fuzz each for a
# bounded time.  Exit status non-zero on any invariant violation, sanitizer
# report or build failure.
#
#   fuzz/run_fuzz.sh [SECONDS_PER_PRECISION]     (default 20; env PYTHON, CLANG)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
secs=${1:-20}
PYTHON=${PYTHON:-python3}
CLANG=${CLANG:-clang}
out=${FUZZ_BUILD:-$here/build}
mkdir -p "$out"
for prec in double float; do
    gen="$out/gen_$prec"
    (cd "$root" && "$PYTHON" -c "
import sys
from pathlib import Path
from codegen import config, generate
files = generate.render_files(generate.build_model(config.load()), generate.CBackend('$prec'))
generate.write_atomic(files, Path(sys.argv[1]))
" "$gen")
    bin="$out/fuzz_step_$prec"
    # shellcheck disable=SC2046  # the flags are words (codegen/toolchain.py FUZZ)
    "$CLANG" $(cd "$root" && "$PYTHON" -m codegen.toolchain fuzz) -I"$gen" "$here/fuzz_step.c" "$gen/arc.c" "$gen/marc.c" \
        -lm -o "$bin"
    corpus="$out/corpus_$prec"
    mkdir -p "$corpus"
    # seeds: arc and marc, a good sample repeated, and one with a NaN in F
    printf '\000\001\000\020\001\000\020\001\000\001' > "$corpus/seed_arc"
    printf '\001\001\000\020\001\000\020\001\000\001\001\000\020\002\000\000\001\000\001' > "$corpus/seed_marc"
    echo "fuzz ($prec): $secs s"
    "$bin" -max_total_time="$secs" -max_len=2048 -print_final_stats=1 "$corpus" \
        > "$out/fuzz_$prec.log" 2>&1 || { tail -40 "$out/fuzz_$prec.log"; echo "fuzz ($prec): FAILED"; exit 1; }
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/fuzz_$prec.log")
    cov=$(grep -o 'cov: [0-9]*' "$out/fuzz_$prec.log" | tail -1)
    echo "fuzz ($prec): OK, $execs executions, $cov"
    # Every controller of the model, harness generated from the block metadata.
    (cd "$root" && "$PYTHON" "$here/gen_harness.py" "$out/fuzz_all_$prec.c")
    ctrl=$(ls "$gen"/*.c | grep -v -e '/sim\.c$' -e '/plant\.c$' -e '/example_main\.c$')
    # shellcheck disable=SC2046
    "$CLANG" $(cd "$root" && "$PYTHON" -m codegen.toolchain fuzz) -I"$gen" "$out/fuzz_all_$prec.c" $ctrl \
        -lm -o "$out/fuzz_all_$prec"
    mkdir -p "$out/corpus_all_$prec"
    "$out/fuzz_all_$prec" -max_total_time="$secs" -max_len=2048 -print_final_stats=1 "$out/corpus_all_$prec" \
        > "$out/fuzz_all_$prec.log" 2>&1 || { tail -40 "$out/fuzz_all_$prec.log"; echo "fuzz all ($prec): FAILED"; exit 1; }
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/fuzz_all_$prec.log")
    echo "fuzz all controllers ($prec): OK, $execs executions ($(echo $ctrl | wc -w) controllers)"
done
