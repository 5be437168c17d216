#!/bin/sh
# Static analysis of the generated C: cppcheck --enable=all with the MISRA C:2012
# addon, over generated/ (double) and a float render.  Fails on any error-severity
# finding and on any finding not listed in .ci/misra_suppressions.txt; prints the
# counts per rule before and after the listed suppressions.
#
#   .ci/static_analysis.sh            (env PYTHON, CPPCHECK, GENERATED)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
PYTHON=${PYTHON:-python3}
CPPCHECK=${CPPCHECK:-cppcheck}
GENERATED=${GENERATED:-$root/generated}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$root" && "$PYTHON" -c "
import sys
from pathlib import Path
from codegen import config, generate
files = generate.render_files(generate.build_model(config.load()), generate.CBackend('float'))
generate.write_atomic(files, Path(sys.argv[1]))
" "$work/float")
sed -e 's/#.*//' -e 's/[[:space:]]*$//' -e '/^$/d' "$root/.ci/misra_suppressions.txt" > "$work/supp.txt"
# The list holds finding ids only (cppcheck's plain form), so one cppcheck run per
# folder gives both counts: the ids in the list are filtered out of the raw findings.
if grep -q ':' "$work/supp.txt"; then
    echo "static analysis: .ci/misra_suppressions.txt: only plain finding ids are supported"; exit 2
fi
args="--enable=all --inconclusive --std=c99 --addon=misra --suppress=missingIncludeSystem -q"
tmpl='{file}:{line}:{severity}:{id}:{message}'
# The two folders are independent: analyse them side by side (cppcheck is single-threaded
# here, and -j would turn off the unusedFunction check).
for tag in double float; do
    dir=$([ "$tag" = double ] && echo "$GENERATED" || echo "$work/float")
    # shellcheck disable=SC2086
    ( "$CPPCHECK" $args --template="$tmpl" "$dir"/*.c 2> "$work/raw.$tag.txt" || true ) &
done
wait
status=0
for tag in double float; do
    name=$([ "$tag" = double ] && echo "generated (double)" || echo "float render")
    raw_f="$work/raw.$tag.txt"
    awk -F: 'NR == FNR { supp[$1] = 1; next } !($4 in supp)' "$work/supp.txt" "$raw_f" > "$work/left.$tag.txt"
    raw=$(wc -l < "$raw_f"); left=$(wc -l < "$work/left.$tag.txt")
    errors=$(grep -c ':error:' "$raw_f" || true)
    echo "cppcheck $name: $raw findings ($errors errors), $left not covered by .ci/misra_suppressions.txt"
    cut -d: -f3,4 "$raw_f" | sort | uniq -c | sort -rn | sed 's/^/    /'
    if [ "$left" -ne 0 ] || [ "$errors" -ne 0 ]; then
        cat "$work/left.$tag.txt"; status=1
    fi
done
[ $status -eq 0 ] && echo "static analysis OK" || echo "static analysis FAILED"
exit $status
