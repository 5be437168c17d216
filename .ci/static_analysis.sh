#!/bin/sh
# Static analysis of the generated C: cppcheck --enable=all with the MISRA C:2012
# addon over generated/ (double) and a float render, side by side, or over the
# folders given.  Fails on any finding .ci/misra_suppressions.txt does not accept;
# prints the counts per rule.  The rule and cppcheck's options live in one place,
# codegen/evidence/misra.py (what `marc-codegen evidence --against` applies in CI).
#
#   .ci/static_analysis.sh [FOLDER ...]          (env PYTHON)
set -eu
cd "$(dirname "$0")/.."
# (not `-m codegen.evidence.misra`: the package imports the module first, and runpy warns)
exec "${PYTHON:-python3}" -c 'import sys; from codegen.evidence.misra import main; sys.exit(main(sys.argv[1:]))' "$@"
