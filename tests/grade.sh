#!/bin/sh
# grade.sh BUILD: the grading recipe (scripts/ffgrade) as a teacher uses it.
#
# 1. A mock class: five submissions graded against reference images, and
#    the tool's lines and exit status compared with what they must be: a
#    correct scene passes, a sphere moved by one unit fails, a scene graded
#    without the overlays its reference has fails, a scene that is not
#    well-formed is refused with the loader's message, a scene with no
#    reference is skipped.
# 2. Every golden frame graded exactly (--exact, a list built from
#    golden/golden.txt): all pass.
# 3. ffcompare's own rules on images made here: the share, the mean, the
#    crop with an offset search, the sizes, the exit statuses.
# Prints a line per check and "N passed, N failed".
set -u
build=$1
grade=scripts/ffgrade
work=$build/grade-test
rm -rf "$work"
mkdir -p "$work"
name=grade
. tests/report.sh
# check WHAT EXPECTED-STATUS EXPECTED-FILE ACTUAL-FILE STATUS
check() {
    if [ "$5" -ne "$2" ]; then
        bad "$1: exit status $5, expected $2"; cat "$4"
    elif ! diff -u "$3" "$4" > "$work/diff.txt"; then
        bad "$1: output differs"; cat "$work/diff.txt"
    else
        ok "$1"
    fi
}

# ---- 1. a mock class ----------------------------------------------------------
class=$work/class
refs=$work/refs
mkdir -p "$class/alice" "$class/bob" "$class/carol" "$class/dave" "$class/erin" "$refs"
cp golden/lights.png "$refs/lights.png"
"$build/render-frame" scenes/materials.xml --size 320x120 --axes -q -o "$refs/materials.png"
cp scenes/lights.xml "$class/alice/lights.xml"
sed 's/<translate x="2" y="0" z="0" \/>/<translate x="3" y="0" z="0" \/>/' scenes/lights.xml \
    > "$class/bob/lights.xml"
cp scenes/materials.xml "$class/carol/materials.xml"
sed 's/<\/world>//' scenes/lights.xml > "$class/dave/lights.xml"
cp scenes/hierarchy.xml "$class/erin/hierarchy.xml"
status=0
"$grade" --render-frame "$build/render-frame" --ffcompare "$build/ffcompare" \
    --references "$refs" "$class" -- --search scenes > "$work/class.txt" 2>&1 || status=$?
sed "s|$class/||g; s|$refs/||g" "$work/class.txt" > "$work/class-rel.txt"
cat > "$work/class-expected.txt" <<'EOT'
PASS     alice/lights.xml  match: within2 100.000% (rule 99.9%) mean 0.000 (rule < 0.5) max 0 differing 0 of 64000
FAIL     bob/lights.xml  differ: within2 98.652% (rule 99.9%) mean 0.719 (rule < 0.5) max 160 differing 863 of 64000 first 209,76
FAIL     carol/materials.xml  differ: within2 99.396% (rule 99.9%) mean 0.531 (rule < 0.5) max 255 differing 232 of 38400 first 159,0
REFUSED  dave/lights.xml  dave/lights.xml:36:1: not well-formed XML: Premature end of data in tag world line 4 (--lenient tries to recover)
SKIP     erin/hierarchy.xml  no reference image (hierarchy.png)
1 passed, 3 failed, 1 skipped
EOT
check "a mock class of five" 1 "$work/class-expected.txt" "$work/class-rel.txt" "$status"

# ---- 2. the golden frames, exactly ------------------------------------------------
while read -r name scene time size opts; do
    case $name in ''|'#'*) continue ;; esac
    echo "scenes/$scene golden/$name.png --time $time --size $size $opts"
done < golden/golden.txt > "$work/golden.list"
status=0
"$grade" --render-frame "$build/render-frame" --ffcompare "$build/ffcompare" --exact \
    --list "$work/golden.list" > "$work/golden.txt" 2>&1 || status=$?
n=$(grep -c . "$work/golden.list")
if [ "$status" -eq 0 ] && [ "$(grep -c '^PASS ' "$work/golden.txt")" -eq "$n" ] &&
    grep -qx "$n passed, 0 failed, 0 skipped" "$work/golden.txt"; then
    ok "all $n golden frames graded exactly"
else
    bad "the golden frames graded exactly (exit $status)"; cat "$work/golden.txt"
fi

# ---- 3. ffcompare's rules -----------------------------------------------------------
cmp=$build/ffcompare
# A frame of lights.xml at a corner of a bigger "screenshot": a window's
# client area, found again within 3 pixels of where it is said to be.
"$build/render-frame" scenes/lights.xml --size 160x100 -q -o "$work/small.png"
"$build/render-frame" scenes/lights.xml --size 160x100 -q --background 0.5,0.5,0.5 -o "$work/grey.png"
status=0
"$cmp" --crop 0,0 "$work/small.png" golden/lights.png > "$work/out.txt" || status=$?
[ "$status" -eq 1 ] && ok "a frame laid on the wrong part of a bigger image differs" ||
    bad "crop at 0,0: exit $status"
for case in "0 --exact $work/small.png $work/small.png" \
            "1 --exact $work/small.png $work/grey.png" \
            "0 --tolerance 255 --mean 255 $work/small.png $work/grey.png" \
            "1 --tolerance 255 --mean 1 $work/small.png $work/grey.png" \
            "0 --share 0 --mean 255 $work/small.png $work/grey.png" \
            "1 golden/lights.png $work/small.png" \
            "2 $work/grey.png $work/nonexistent.png" \
            "2 --share 101 $work/small.png $work/small.png" \
            "2 --bogus $work/small.png $work/small.png"; do
    # shellcheck disable=SC2086
    set -- $case
    want=$1
    shift
    status=0
    "$cmp" -q "$@" 2>/dev/null || status=$?
    if [ "$status" -eq "$want" ]; then ok "ffcompare $* -> $status"; else bad "ffcompare $*: exit $status, expected $want"; fi
done
# The offset search: the 160x100 frame pasted at (5,7) into a grey 200x150
# image (a PPM put together here, row by row) is found from (3,5) with
# --offset 2, and not with --offset 1.
"$build/render-frame" scenes/lights.xml --size 160x100 -q -o "$work/small.ppm"
grey() { head -c "$1" /dev/zero | tr '\000' '\200'; }
{
    printf 'P6\n200 150\n255\n'
    y=0
    while [ $y -lt 150 ]; do
        if [ $y -ge 7 ] && [ $y -lt 107 ]; then
            grey 15
            dd if="$work/small.ppm" bs=1 skip=$((15 + 480 * (y - 7))) count=480 2>/dev/null
            grey 105
        else
            grey 600
        fi
        y=$((y + 1))
    done
} > "$work/pasted.ppm"
s2=0; "$cmp" -q --exact --crop 3,5 --offset 2 "$work/small.png" "$work/pasted.ppm" || s2=$?
s1=0; "$cmp" -q --exact --crop 3,5 --offset 1 "$work/small.png" "$work/pasted.ppm" || s1=$?
line=$("$cmp" --exact --crop 3,5 --offset 2 "$work/small.png" "$work/pasted.ppm")
case "$s2 $s1 $line" in
"0 1 match:"*" at 5,7  "*) ok "the offset search finds the frame at 5,7" ;;
*) bad "offset search: $s2 $s1 $line" ;;
esac
# JSON carries the same figures.
"$cmp" --json "$work/small.png" "$work/grey.png" > "$work/json.txt" || true
if grep -q '"match": false}' "$work/json.txt" && grep -q '"pixels": 16000' "$work/json.txt"; then
    ok "--json"
else
    bad "--json: $(cat "$work/json.txt")"
fi
# The pictures: a heat map of the frame's size, a side-by-side three times as wide.
"$cmp" -q --diff "$work/heat.png" --side-by-side "$work/side.png" "$work/small.png" "$work/grey.png" || true
if [ "$("$cmp" --identify "$work/heat.png")" = 160x100 ] &&
    [ "$("$cmp" --identify "$work/side.png")" = 480x100 ]; then
    ok "--diff and --side-by-side pictures"
else
    bad "--diff/--side-by-side sizes"
fi
report_end
