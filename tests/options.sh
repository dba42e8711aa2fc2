#!/bin/sh
# options.sh BUILD: each program's long options are the same in its --help,
# its man page (doc/PROGRAM.1) and the README's table of them. Prints a
# line per program and list, and "N passed, N failed".
set -u
build=$1
work=$build/options-test
rm -rf "$work"
mkdir -p "$work"
pass=0
fail=0
# The README's section of a program: from its "## " heading to the next
# "## " (ffcompare and ffgrade share the grading section, in prose: their
# --help and man page are compared with each other).
readme_section() {
    awk -v h="$1" 'index($0, "## ") == 1 { on = index($0, h) > 0; next } on' README.md
}
longs() { grep -o -- '--[a-z][a-z0-9-]*' | grep -v -- '--$' | sort -u; }
for prog in render-frame generator ffcompare ffgrade; do
    if [ "$prog" = ffgrade ]; then sh scripts/ffgrade --help; else "$build/$prog" --help; fi | longs > "$work/$prog.help"
    # (the man page up to its examples: those may show another program's options)
    sed '/^\.SH EXAMPLE/,$d; s/\\-/-/g' "doc/$prog.1" | longs > "$work/$prog.man"
    lists="help man"
    if [ "$prog" != ffcompare ] && [ "$prog" != ffgrade ]; then
        readme_section "$prog" | grep '^| `' | longs > "$work/$prog.readme"
        lists="help man readme"
    fi
    for l in $lists; do
        [ "$l" = help ] && continue
        if diff "$work/$prog.help" "$work/$prog.$l" > "$work/$prog.$l.diff"; then
            echo "options: $prog: --help and the $l name the same $(wc -l < "$work/$prog.help") long options"
            pass=$((pass + 1))
        else
            echo "options: FAIL $prog: --help (<) and the $l (>) differ:"
            cat "$work/$prog.$l.diff"
            fail=$((fail + 1))
        fi
    done
done
# The one version (include/ffraster/ff.h) is the one each man page and
# each program's --version report.
version=$(sed -n 's/^#define FF_VERSION_STRING "\(.*\)"/\1/p' include/ffraster/ff.h)
for prog in render-frame generator ffcompare ffgrade; do
    if [ "$prog" = ffgrade ]; then said=$(sh scripts/ffgrade --ffcompare "$build/ffcompare" --version)
    else said=$("$build/$prog" --version); fi
    if grep -q "^\.TH .*\"ffraster $version\"" "doc/$prog.1" && echo "$said" | grep -q "$version"; then
        pass=$((pass + 1))
    else
        echo "options: FAIL $prog: the man page's header or --version does not say ffraster $version"
        fail=$((fail + 1))
    fi
done
[ "$fail" -eq 0 ] && echo "options: every man page and --version says ffraster $version"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
