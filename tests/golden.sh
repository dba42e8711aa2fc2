#!/bin/sh
# golden.sh BUILD [--update]: renders every frame listed in golden/golden.txt
# with BUILD/render-frame and compares it with golden/NAME.png, pixel for
# pixel (BUILD/ffcompare --exact). --update writes the golden frames instead.
# FF_RUN, if set, is put before every program run (an emulator, e.g.
# "qemu-aarch64 -L /" for a cross build: make check-aarch64).
# Prints a line per frame and "N passed, N failed".
set -u
build=$1
update=${2:-}
run=${FF_RUN:-}
out=$build/golden-out
mkdir -p "$out"
pass=0
fail=0
while read -r name scene time size opts; do
    case $name in ''|'#'*) continue ;; esac
    if [ "$update" = --update ]; then
        target=golden/$name.png
    else
        target=$out/$name.png
    fi
    # shellcheck disable=SC2086
    if ! $run "$build/render-frame" "scenes/$scene" --time "$time" --size "$size" $opts -q -o "$target"; then
        echo "golden: $name: render-frame failed"
        fail=$((fail + 1))
        continue
    fi
    [ "$update" = --update ] && { echo "golden: wrote $target"; continue; }
    if msg=$($run "$build/ffcompare" --exact "$target" "golden/$name.png"); then
        echo "golden: $name: identical"
        pass=$((pass + 1))
    else
        echo "golden: $name: $msg (see $target)"
        fail=$((fail + 1))
    fi
done < golden/golden.txt
[ "$update" = --update ] && exit 0
# The thread count never changes a byte: every golden frame again with 0, 1, 2,
# 3 and 8 threads (0: all on one thread; N: N drawing behind the caller).
# every_frame LABEL SUFFIX OPTIONS...: every golden frame rendered again with
# OPTIONS must be the golden bytes; one check in all.
every_frame() {
    label=$1 suffix=$2
    shift 2
    same=1
    while read -r name scene time size opts; do
        case $name in ''|'#'*) continue ;; esac
        # shellcheck disable=SC2086
        $run "$build/render-frame" "scenes/$scene" --time "$time" --size "$size" $opts -q \
            "$@" -o "$out/$name-$suffix.png" &&
            $run "$build/ffcompare" -q --exact "$out/$name-$suffix.png" "golden/$name.png" || {
                echo "golden: $name differs $label"
                same=0
            }
    done < golden/golden.txt
    if [ $same -eq 1 ]; then
        echo "golden: every frame identical $label"
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
    fi
}
for threads in 0 1 2 3 8; do every_frame "with --threads $threads" "t$threads" --threads "$threads"; done
# The reference pipeline (src/reference/) draws every golden frame to the
# same bytes as the fast one.
every_frame "drawn by the reference pipeline (--reference)" ref --reference
# Both dialects of the Solar System give the same frame.
if cmp -s golden/solar_t7.5.png golden/solar_scene_t7.5.png; then
    echo "golden: both dialects identical"
    pass=$((pass + 1))
else
    echo "golden: solar_system.xml and solar_system_scene.xml differ at t = 7.5"
    fail=$((fail + 1))
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
