#!/bin/sh
# sequence.sh BUILD [FRAMES] [ROUNDS]: a 1920x1080 Solar System sequence
# written to files in each output format, at 1 thread and at one per core,
# the formats taking turns round after round; the median time of each, its
# ratio to PPM at the same threads, and the size of a frame. Run by make
# bench. The target (doc/farm.md): PNG at most 1.3 times PPM.
set -u
build=$1
frames=${2:-20}
rounds=${3:-5}
work=$build/bench-sequence
rf=$build/render-frame
formats="ppm png png6 jpg bmp tga"
now() { date +%s.%N; }
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "sequence: $frames frames of scenes/solar_system.xml at 1920x1080, $rounds rounds, medians"
printf '%-8s %-5s %9s %9s %10s\n' threads fmt "s/seq" "/ppm" "KB/frame"
for threads in 1 $(nproc); do
    rm -rf "$work"
    mkdir -p "$work"
    r=1
    while [ $r -le "$rounds" ]; do
        for f in $formats; do
            ext=$f opt=""
            [ "$f" = png6 ] && { ext=png; opt="--png-level 6"; }
            rm -rf "$work/$f"
            t0=$(now)
            # shellcheck disable=SC2086
            "$rf" scenes/solar_system.xml --size 1920x1080 --frames "$frames" --threads "$threads" -q $opt \
                -o "$work/$f/f-%03d.$ext" || exit 1
            t1=$(now)
            echo "$t0 $t1" | awk '{ print $2 - $1 }' >> "$work/$f.times"
        done
        r=$((r + 1))
    done
    ppm=$(median < "$work/ppm.times")
    for f in $formats; do
        m=$(median < "$work/$f.times")
        kb=$(du -k -c "$work/$f"/* | tail -n 1 | awk -v n="$frames" '{ printf "%.0f", $1 / n }')
        printf '%-8s %-5s %9.3f %9.2f %10s\n' "$threads" "$f" "$m" "$(echo "$m $ppm" | awk '{ print $1 / $2 }')" "$kb"
    done
done
