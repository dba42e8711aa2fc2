#!/bin/sh
# peers.sh BUILD SHARED: the assignment's own files against render-frame.
#
# 1. Every scene file under SHARED/peers renders, or is refused with the
#    message tests/peers_expected.txt gives for it. Models come from our
#    generator, run with the commands the files' own comments give (a sphere
#    where a comment names none); every texture the files name is stood in
#    for by our checker (the files' own textures are used where they ship).
# 2. The official tests (world-2023-2025) are rendered as the teachers'
#    engine showed them (axes; wireframe for phases 1 to 3) and compared
#    with the 512x512 client area of each screenshot, at (1,31): the share
#    of pixels within 8/255 must reach the figure in peers_expected.txt.
# Prints a line per file and "N passed, N failed".
set -u
build=$1
peers=$2/peers
expected=tests/peers_expected.txt
assets=$build/peers-assets/a/b     # two levels down, for names like ../Fase_4/x.3d
out=$build/peers-out
rm -rf "$build/peers-assets" "$out"
mkdir -p "$assets" "$out"
if [ ! -d "$peers" ]; then
    # A clone of the repository has no peers folder: skipped, not failed.
    echo "peers: skipped: $peers not found (set FF_SHARED to the folder that holds peers/)"
    echo "0 passed, 0 failed, 1 skipped"
    exit 0
fi

# ---- stand-in assets --------------------------------------------------------
cmds=$build/peers-assets/commands.txt
find "$peers" -name '*.xml' -exec cat {} + |
    grep -o 'generator[a-z.]* *\(sphere\|box\|cone\|plane\|torus\|patch\|bezier\|cylinder\|ring\) [^<>]*\.3d' |
    sed 's/^generator[a-z.]* *//' > "$cmds"
find "$peers" -name '*.xml' -exec cat {} + | grep -o "file *= *[\"'][^\"']*\\.3d[\"']" |
    sed "s/^file *= *[\"']//; s/[\"']\$//" | sort -u |
while read -r model; do
    args=$(awk -v m="$(basename "$model")" '$NF == m { $NF = ""; print; exit }' "$cmds")
    mkdir -p "$assets/$(dirname "$model")"
    # shellcheck disable=SC2086
    [ -n "$args" ] && "$build/generator" $(echo $args | sed "s|teapot.patch|$peers/world-2023-2025/teapot.patch|") \
        "$assets/$model" 2>/dev/null || "$build/generator" sphere 1 16 16 "$assets/$model"
done
find "$peers" -name '*.xml' -exec cat {} + | grep -o "texture\( *= *\| [^>]*file *= *\)[\"'][^\"']*[\"']" |
    sed "s/.*[\"']\([^\"']*\)[\"']\$/\1/" | sort -u |
while read -r tex; do
    mkdir -p "$assets/$(dirname "$tex")"
    cp textures/checker.png "$assets/$tex"
done

pass=0
fail=0
ok() { echo "peers: $1"; pass=$((pass + 1)); }
bad() { echo "peers: FAIL $1"; fail=$((fail + 1)); }

# ---- every file: renders, or the expected refusal --------------------------------
grep '^file|' "$expected" | while IFS='|' read -r _ rel flags want; do
    # shellcheck disable=SC2086
    msg=$("$build/render-frame" "$peers/$rel" $flags --search "$assets" --size 96x96 -q \
          -o "$out/$(echo "$rel" | tr '/' '_').png" 2>&1)
    rc=$?
    msg=$(printf '%s' "$msg" | sed "s|$peers/||g" | head -n 1)
    if [ "$want" = render ]; then
        [ $rc -eq 0 ] && echo "ok $rel renders" || echo "FAIL $rel: expected to render, got: $msg"
    elif [ $rc -eq 1 ] && [ "$msg" = "render-frame: $want" ]; then
        echo "ok $rel refused: $want"
    else
        echo "FAIL $rel: expected 'render-frame: $want', got (exit $rc) '$msg'"
    fi
done > "$out/files.txt"
while read -r status rest; do
    if [ "$status" = ok ]; then ok "$rest"; else bad "$rest"; fi
done < "$out/files.txt"
n_files=$(find "$peers" -name '*.xml' | wc -l)
n_listed=$(grep "^file|" "$expected" | cut -d"|" -f2 | sort -u | wc -l)
if [ "$n_files" -eq "$n_listed" ]; then ok "all $n_files scene files are listed"; else bad "$n_files scene files, $n_listed listed in $expected"; fi

# ---- the official tests against the teachers' screenshots --------------------------
# Graded as a teacher would, with scripts/ffgrade: the frame laid on the
# screenshot's client area at (1,31), corners within 3 pixels tried, a pixel
# within when no channel is off by more than 8/255, no rule on the mean.
grep '^shot|' "$expected" | while IFS='|' read -r _ rel floor; do
    dir=$(dirname "$peers/$rel")
    name=$(basename "$rel" .xml)
    shot=$dir/$name.png
    [ -f "$shot" ] || shot=$dir/${name#test_}.png
    flags=--axes
    case $name in test_[123]_*) flags="--axes --wireframe" ;; esac
    echo "$peers/$rel $shot $flags --search $assets -- --tolerance 8 --share $floor --mean 255 --crop 1,31 --offset 3"
done > "$out/shots.list"
scripts/ffgrade --render-frame "$build/render-frame" --ffcompare "$build/ffcompare" --out "$out" \
    --list "$out/shots.list" > "$out/shots.txt" 2>&1
while read -r status scene rest; do
    case $status in
    PASS) ok "$(basename "$scene" .xml): $rest" ;;
    FAIL|REFUSED|SKIP) bad "$(basename "$scene" .xml): $status $rest" ;;
    esac
done < "$out/shots.txt"
echo "peers: side-by-side images of failures (ours | theirs | heat map) in $out"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
