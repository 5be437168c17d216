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
status=0
for dir in "$GENERATED" "$work/float"; do
    name=$([ "$dir" = "$GENERATED" ] && echo "generated (double)" || echo "float render")
    args="--enable=all --inconclusive --std=c99 --addon=misra --suppress=missingIncludeSystem -q"
    tmpl='{file}:{line}:{severity}:{id}:{message}'
    # shellcheck disable=SC2086
    "$CPPCHECK" $args --template="$tmpl" "$dir"/*.c 2> "$work/raw.txt" || true
    # shellcheck disable=SC2086
    "$CPPCHECK" $args --template="$tmpl" --suppressions-list="$work/supp.txt" "$dir"/*.c 2> "$work/left.txt" || true
    raw=$(wc -l < "$work/raw.txt"); left=$(wc -l < "$work/left.txt")
    errors=$(grep -c ':error:' "$work/raw.txt" || true)
    echo "cppcheck $name: $raw findings ($errors errors), $left not covered by .ci/misra_suppressions.txt"
    cut -d: -f3,4 "$work/raw.txt" | sort | uniq -c | sort -rn | sed 's/^/    /'
    if [ "$left" -ne 0 ] || [ "$errors" -ne 0 ]; then
        cat "$work/left.txt"; status=1
    fi
done
[ $status -eq 0 ] && echo "static analysis OK" || echo "static analysis FAILED"
exit $status
