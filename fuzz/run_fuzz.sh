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
# Build both precisions' harnesses first, then fuzz the precisions side by side (one
# libFuzzer per CPU: the bounded time is per harness, so the wall time halves).
for prec in double float; do
    gen="$out/gen_$prec"
    (cd "$root" && "$PYTHON" -c "
import sys
from pathlib import Path
from codegen import config, generate
files = generate.render_files(generate.build_model(config.load()), generate.CBackend('$prec'))
generate.write_atomic(files, Path(sys.argv[1]))
" "$gen")
    # shellcheck disable=SC2046  # the flags are words (codegen/toolchain.py FUZZ)
    "$CLANG" $(cd "$root" && "$PYTHON" -m codegen.toolchain fuzz) -I"$gen" "$here/fuzz_step.c" "$gen/arc.c" "$gen/marc.c" \
        -lm -o "$out/fuzz_step_$prec"
    corpus="$out/corpus_$prec"
    mkdir -p "$corpus"
    # seeds: arc and marc, a good sample repeated, and one with a NaN in F
    printf '\000\001\000\020\001\000\020\001\000\001' > "$corpus/seed_arc"
    printf '\001\001\000\020\001\000\020\001\000\001\001\000\020\002\000\000\001\000\001' > "$corpus/seed_marc"
    # Every controller of the model, harness generated from the block metadata.
    (cd "$root" && "$PYTHON" "$here/gen_harness.py" "$out/fuzz_all_$prec.c")
    ctrl=$(ls "$gen"/*.c | grep -v -e '/sim\.c$' -e '/plant\.c$' -e '/example_main\.c$')
    echo "$ctrl" | wc -w > "$out/n_ctrl_$prec"
    # shellcheck disable=SC2046
    "$CLANG" $(cd "$root" && "$PYTHON" -m codegen.toolchain fuzz) -I"$gen" "$out/fuzz_all_$prec.c" $ctrl \
        -lm -o "$out/fuzz_all_$prec"
    mkdir -p "$out/corpus_all_$prec"
done

fuzz_one() {   # precision: the arc/marc harness, then every controller's; its report in $out/report_$1
    prec=$1
    {
        echo "fuzz ($prec): $secs s"
        if ! "$out/fuzz_step_$prec" -max_total_time="$secs" -max_len=2048 -print_final_stats=1 "$out/corpus_$prec" \
                > "$out/fuzz_$prec.log" 2>&1; then
            tail -40 "$out/fuzz_$prec.log"; echo "fuzz ($prec): FAILED"; return 1
        fi
        execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/fuzz_$prec.log")
        cov=$(grep -o 'cov: [0-9]*' "$out/fuzz_$prec.log" | tail -1)
        echo "fuzz ($prec): OK, $execs executions, $cov"
        if ! "$out/fuzz_all_$prec" -max_total_time="$secs" -max_len=2048 -print_final_stats=1 "$out/corpus_all_$prec" \
                > "$out/fuzz_all_$prec.log" 2>&1; then
            tail -40 "$out/fuzz_all_$prec.log"; echo "fuzz all ($prec): FAILED"; return 1
        fi
        execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/fuzz_all_$prec.log")
        echo "fuzz all controllers ($prec): OK, $execs executions ($(cat "$out/n_ctrl_$prec") controllers)"
    } > "$out/report_$prec" 2>&1
}
fuzz_one double & d=$!
fuzz_one float & f=$!
status=0
wait $d || status=1
wait $f || status=1
cat "$out/report_double" "$out/report_float"
exit $status
