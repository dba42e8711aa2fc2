#!/bin/sh
# texture_bytes.sh BUILD: no texture file can make a frame's bytes change
# from one run to the next. Every image of the texture corpus, the fuzz
# regressions and the malformed catalogue, cut short at two points too, is
# drawn on a box twice, with glibc's MALLOC_PERTURB_ filling fresh memory
# with a different byte each time: a decoder that leaves any pixel unwritten
# (stb_image 2.27 with a short uncompressed TGA or binary PNM, before the
# check in src/io/image.c) gives two different frames. Each image must be
# refused both times with the same message, or drawn both times to the same
# bytes. Prints a line per difference and "N passed, N failed".
set -u
build=$1
work=$build/texture-bytes
rm -rf "$work"
mkdir -p "$work"
top=$(pwd)
pass=0
fail=0
n=0
for img in tests/fuzz/corpus/texture/* tests/fuzz/regressions/texture/* \
           tests/malformed/*.png tests/malformed/*.jpg tests/malformed/*.tga \
           tests/malformed/*.ppm tests/malformed/*.pgm tests/malformed/*.bmp textures/*.png; do
    [ -f "$img" ] || continue
    size=$(wc -c < "$img")
    for cut in whole half most; do
        n=$((n + 1))
        case $cut in
        whole) cp "$img" "$work/$n.img" ;;
        half) head -c $((size / 2)) "$img" > "$work/$n.img" ;;
        most) head -c $((size - size / 8 - 1)) "$img" > "$work/$n.img" ;;
        esac
        printf '<world><group><models><model file="%s/scenes/models/box.3d"><texture file="%s.img"/></model></models></group></world>\n' \
            "$top" "$n" > "$work/$n.xml"
        for p in 85 170; do
            MALLOC_PERTURB_=$p "$build/render-frame" "$work/$n.xml" --size 24x16 --threads 0 -q \
                -o "$work/$n-$p.ppm" > "$work/$n-$p.txt" 2>&1
            echo "exit $?" >> "$work/$n-$p.txt"
        done
        if cmp -s "$work/$n-85.txt" "$work/$n-170.txt" &&
            { [ ! -f "$work/$n-85.ppm" ] || cmp -s "$work/$n-85.ppm" "$work/$n-170.ppm"; }; then
            pass=$((pass + 1))
        else
            echo "texture-bytes: FAIL $img ($cut): two runs differ"
            fail=$((fail + 1))
        fi
    done
done
echo "texture-bytes: $pass images (whole and cut short) give the same result on every run"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
