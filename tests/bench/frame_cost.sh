#!/bin/sh
# frame_cost.sh BUILD: what a frame costs a farm (doc/farm.md, "What a frame
# costs"): for three scenes at 1080p and 4K, the milliseconds a frame of a
# 20-frame PNG sequence at --threads 0, and the time of a one-frame run
# (whose difference is the cost a shard pays once); best of three.
set -u
rf=$1/render-frame
work=$1/bench-frame-cost
now() { date +%s.%N; }
printf '%-14s %-10s %10s %14s %14s\n' scene size "ms/frame" "frames/core-h" "one-frame ms"
for sc in solar_system textures lights; do
    for sz in 1920x1080 3840x2160; do
        best20=999999 best1=999999
        for r in 1 2 3; do
            rm -rf "$work"
            t0=$(now)
            "$rf" "scenes/$sc.xml" --size "$sz" --frames 20 --threads 0 -q -o "$work/f-%02d.png" || exit 1
            t1=$(now)
            rm -rf "$work"
            "$rf" "scenes/$sc.xml" --size "$sz" --threads 0 -q -o "$work/one.png" || exit 1
            t2=$(now)
            best20=$(echo "$t0 $t1 $best20" | awk '{ v = ($2 - $1) / 20 * 1000; print (v < $3) ? v : $3 }')
            best1=$(echo "$t1 $t2 $best1" | awk '{ v = ($2 - $1) * 1000; print (v < $3) ? v : $3 }')
        done
        printf '%-14s %-10s %10.1f %14.0f %14.0f\n' "$sc" "$sz" "$best20" \
            "$(echo "$best20" | awk '{ print 3600000 / $1 }')" "$best1"
    done
done
rm -rf "$work"
