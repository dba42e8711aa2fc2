#!/bin/sh
# frames.sh BUILD: frame sequences at farm scale (doc/farm.md).
#
# One range of frames rendered whole, in 3 interleaved shards, and in 7
# contiguous shards with one of them killed part-way and run again with
# --skip-existing: every frame file the same bytes, and the manifests (the
# lines of the shards together, in frame order, without the milliseconds)
# the same. Then the names: %04d and #### alike, a one-frame run with a
# pattern, --frame N, chunks of one animation by --start/--end that never
# write over each other, and the time of frame N.
# Prints a line per check and "N passed, N failed".
set -u
build=$1
rf=$build/render-frame
work=$build/frames-test
rm -rf "$work"
mkdir -p "$work"
name=frames
. tests/report.sh
scene=scenes/solar_system.xml
args="--size 96x54 --threads 1 -q"
N=120
last=$((N - 1))

# The manifest's lines without the milliseconds and with the file's own
# name only, in frame order.
strip() { sort -n "$@" | awk -F'\t' '{ n = split($3, p, "/"); print $1 "\t" $2 "\t" p[n] "\t" $4 }'; }

# shellcheck disable=SC2086
"$rf" $scene $args --start 0 --end $last -o "$work/whole/f-%04d.png" --manifest "$work/whole.txt" ||
    bad "the whole range"
strip "$work/whole.txt" > "$work/whole.ref"
[ "$(wc -l < "$work/whole.ref")" -eq $N ] && ok "the whole range: $N frames, $N manifest lines" ||
    bad "the whole manifest has $(wc -l < "$work/whole.ref") lines"

same_as_whole() { # DIR MANIFEST... : the frames and the manifests against the whole run
    dir=$1
    shift
    differ=0
    for f in "$work"/whole/f-*.png; do cmp -s "$f" "$dir/$(basename "$f")" || differ=$((differ + 1)); done
    [ "$(ls "$dir" | wc -l)" -eq $N ] || differ=$((differ + 1))
    strip "$@" > "$dir.ref"
    cmp -s "$dir.ref" "$work/whole.ref" || differ=$((differ + 1))
    return $differ
}

# 3 interleaved shards, as three tasks of a scheduler would run them.
for k in 1 2 3; do
    # shellcheck disable=SC2086
    "$rf" $scene $args --start 0 --end $last --shard $k/3 -o "$work/three/f-####.png" \
        --manifest "$work/three-$k.txt" || bad "shard $k/3"
done
same_as_whole "$work/three" "$work"/three-*.txt && ok "3 interleaved shards: the same $N files and manifest" ||
    bad "3 shards differ from the whole run"

# 7 contiguous shards; the 4th killed part-way, then run again.
for k in 1 2 3 5 6 7; do
    # shellcheck disable=SC2086
    "$rf" $scene $args --start 0 --end $last --shard $k/7 --contiguous -o "$work/seven/f-%04d.png" \
        --manifest "$work/seven-$k.txt" || bad "shard $k/7"
done
# The 4th as a farm task that is killed while it renders (SIGTERM, as a
# scheduler sends at a time limit), part-way through its frames.
# shellcheck disable=SC2086
"$rf" $scene $args --start 0 --end $last --shard 4/7 --contiguous -o "$work/seven/f-%04d.png" \
    --manifest "$work/seven-4.txt" > /dev/null 2>&1 &
pid=$!
# Its frames are 51 to 67: killed once the second of them is there.
i=0
while [ ! -f "$work/seven/f-0052.png" ] && kill -0 $pid 2>/dev/null && [ $i -lt 2000 ]; do
    sleep 0.005
    i=$((i + 1))
done
kill -TERM $pid 2>/dev/null
wait $pid
killed=$?
have=$(ls "$work/seven" | wc -l)
# shellcheck disable=SC2086
"$rf" $scene $args --start 0 --end $last --shard 4/7 --contiguous -o "$work/seven/f-%04d.png" \
    --manifest "$work/seven-4.txt" --skip-existing -v 2> "$work/resume.txt" || bad "resuming shard 4/7"
no_temp=$(ls -A "$work/seven" | grep -c tmp)
if same_as_whole "$work/seven" "$work"/seven-?.txt && [ "$no_temp" -eq 0 ]; then
    ok "7 contiguous shards, the 4th killed (exit $killed, $have files there) and resumed: the same files and manifest"
else
    bad "7 shards with a resumed one differ from the whole run"
fi

# ---- names and numbers ------------------------------------------------------------
# shellcheck disable=SC2086
"$rf" $scene $args --start 7 --end 9 -o "$work/names/a-%04d.png" &&
    "$rf" $scene $args --start 7 --end 9 -o "$work/names/b-####.png" &&
    cmp -s "$work/names/a-0008.png" "$work/names/b-0008.png" && ok "%04d and #### name the same frames" ||
    bad "%04d and ####"
# shellcheck disable=SC2086
"$rf" $scene $args --frames 1 -o "$work/names/one-%04d.png" && [ -f "$work/names/one-0000.png" ] &&
    ok "a one-frame run with a pattern writes one-0000.png" || bad "one-frame pattern"
# shellcheck disable=SC2086
"$rf" $scene $args --frame 8 -o "$work/names/c-%04d.png" && cmp -s "$work/names/c-0008.png" "$work/names/a-0008.png" &&
    ok "--frame 8 is frame 8 of the sequence" || bad "--frame"
# shellcheck disable=SC2086
"$rf" $scene $args --time 0.32 -o "$work/names/t.png" && cmp -s "$work/names/t.png" "$work/names/a-0008.png" &&
    ok "frame 8 is the frame at 8 / 25 s" || bad "the time of frame 8"
# Three chunks of 50 frames of one animation, run at once: 150 files.
# shellcheck disable=SC2086
for c in 0 1 2; do "$rf" $scene $args --start $((c * 50)) --end $((c * 50 + 49)) -o "$work/chunks/f-%04d.png" & done
wait
[ "$(ls "$work/chunks" | wc -l)" -eq 150 ] && ok "three chunks at once: 150 files" || bad "chunks: $(ls "$work/chunks" | wc -l) files"
# --time T --frames N starts at frame T * fps.
# shellcheck disable=SC2086
"$rf" $scene $args --time 2 --frames 2 -o "$work/chunks2/f-%04d.png" && [ -f "$work/chunks2/f-0050.png" ] &&
    cmp -s "$work/chunks2/f-0050.png" "$work/chunks/f-0050.png" && ok "--time 2 --frames 2 writes frames 50 and 51" ||
    bad "--time with --frames"
status=0
# shellcheck disable=SC2086
"$rf" $scene $args --time 0.01 --frames 2 -o "$work/x-%d.png" 2> "$work/err.txt" || status=$?
[ $status -eq 2 ] && grep -q "is not the time of a frame at 25 fps" "$work/err.txt" &&
    ok "--time off the frame grid with --frames is refused" || bad "--time off the grid: $status"
status=0
"$rf" $scene $args -o "$work/x-%2147483648d.png" 2> "$work/err.txt" || status=$?
[ $status -eq 2 ] && grep -q "is over 32" "$work/err.txt" && [ ! -e "$work/x-" ] &&
    ok "a field width of 2147483648 is refused before rendering" || bad "huge field width: $status"
report_end
