#!/bin/sh
# structure.sh BUILD: the pipeline's structure rule (src/pipeline/stages.h)
# holds: no two files of src/pipeline and src/reference call each other,
# directly or round a circle, and the pipeline's headers include each
# other without a circle. The calls
# are read from the objects (nm: what each defines, what each needs), the
# includes from the sources; tsort finds any circle. Prints the order the
# files call each other in, top first.
set -u
name=structure
. "$(dirname "$0")/report.sh"
build=$1
objs=$(ls "$build"/src/pipeline/*.o "$build"/src/reference/*.o 2>/dev/null)
[ -n "$objs" ] || { echo "structure: no objects in $build/src/pipeline (build first)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Who defines each global symbol.
for o in $objs; do
    f=$(basename "$o" .o)
    nm --defined-only -g "$o" | awk -v f="$f" 'NF == 3 { print $3, f }'
done | sort > "$tmp/defs"
# Caller file, callee file: each undefined symbol of a file that another
# pipeline file defines.
for o in $objs; do
    f=$(basename "$o" .o)
    nm -u "$o" | awk '{ print $NF }' | sort -u | join - "$tmp/defs" | awk -v f="$f" '$2 != f { print f, $2 }'
done | sort -u > "$tmp/calls"

if order=$(tsort "$tmp/calls" 2>"$tmp/err") && [ ! -s "$tmp/err" ]; then
    ok "no circle among the calls between src/pipeline and src/reference files ($(wc -l < "$tmp/calls") caller-callee pairs)"
    echo "structure: call order: $(echo $order)"
else
    bad "the calls between src/pipeline files go round a circle:"
    sed 's/^/    /' "$tmp/err"
fi

# Headers: an edge from each pipeline file to each pipeline header it includes.
for s in src/pipeline/*.[ch]; do
    b=$(basename "$s")
    sed -n 's/^#include "\([^"/]*\.h\)".*/\1/p' "$s" | while read -r h; do
        [ -f "src/pipeline/$h" ] && echo "$b $h"
    done
done | awk '$1 != $2' | sort -u > "$tmp/includes"
if tsort "$tmp/includes" > /dev/null 2>"$tmp/err" && [ ! -s "$tmp/err" ]; then
    ok "no circle among the includes of src/pipeline ($(wc -l < "$tmp/includes") edges)"
else
    bad "the includes of src/pipeline go round a circle:"
    sed 's/^/    /' "$tmp/err"
fi

# Every .c has a header of its own or is a named exception: the API files
# that define ff.h's functions, and the AVX2 twins (X_avx2.c), declared in
# their stage's X.h or X_quad.h beside the original (doc/simd.md).
missing=0
for c in src/pipeline/*.c; do
    b=$(basename "$c" .c)
    case $b in context|state|draw|readback|gl_table) continue ;; esac
    case $b in *_avx2)
        [ -f "src/pipeline/${b%_avx2}.h" ] || { bad "$c: no ${b%_avx2}.h for its original"; missing=1; }
        continue ;;
    esac
    [ -f "src/pipeline/$b.h" ] || { bad "src/pipeline/$b.c has no header of its own"; missing=1; }
done
[ $missing -eq 0 ] && ok "each stage file has its header"
report_end
