#!/bin/sh
# malformed.sh BUILD: every file in tests/malformed/ is refused with the
# message in the .expected file beside it: scenes (*.xml, which also point
# at the broken models and textures there) by render-frame, patch files by
# the generator. Each must exit 1 within 10 s, write no output file and
# leave no temporary file behind. strict_*.xml are scenes that render, with
# warnings, and are refused with --strict. Prints "N passed, N failed".
set -u
build=$1
out=$build/malformed-out
rm -rf "$out"
mkdir -p "$out"
pass=0
fail=0
for input in tests/malformed/*.xml tests/malformed/*.patch; do
    base=$(basename "$input")
    want=$(cat "${input%.*}.expected")
    case $base in
        # strict_*.xml render as they are; --strict refuses them.
        strict_*.xml) msg=$(timeout 10 "$build/render-frame" "$input" --strict --size 8x8 -q -o "$out/$base.png" 2>&1)
               rc=$?; msg=$(printf '%s\n' "$msg" | head -n 1 | sed 's/^render-frame: //') ;;
        *.xml) msg=$(timeout 10 "$build/render-frame" "$input" --size 8x8 -q -o "$out/$base.png" 2>&1)
               rc=$?; msg=$(printf '%s\n' "$msg" | head -n 1 | sed 's/^render-frame: //') ;;
        *)     msg=$(timeout 10 "$build/generator" patch "$input" 3 "$out/$base.3d" 2>&1)
               rc=$?; msg=$(printf '%s\n' "$msg" | head -n 1 | sed 's/^generator: //') ;;
    esac
    left=$(ls -A "$out" | wc -l)
    if [ $rc -eq 1 ] && [ "$msg" = "$want" ] && [ "$left" -eq 0 ]; then
        pass=$((pass + 1))
    else
        echo "malformed: FAIL $base: exit $rc, files left $left"
        echo "    expected: $want"
        echo "    got:      $msg"
        fail=$((fail + 1))
        rm -f "$out"/* "$out"/.[!.]*
    fi
done
echo "malformed: $pass inputs refused as expected"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
