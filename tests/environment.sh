#!/bin/sh
# environment.sh BUILD: a frame's bytes depend on nothing but its inputs
# (doc/matching.md): not the locale, the time zone, the clock, the folder it
# is run from or the rest of the environment; and a PNG carries no time
# stamp, text or path, only its header, image data and end.
# Prints a line per check and "N passed, N failed".
set -u
build=$1
work=$build/environment
rm -rf "$work"
mkdir -p "$work/elsewhere"
top=$(pwd)
name=environment
. tests/report.sh

render() { # OUT [env assignments...]: lights.xml and the Solar System at t = 7.5
    out=$1
    shift
    (cd "$work/elsewhere" &&
        env "$@" "$top/$build/render-frame" "$top/scenes/lights.xml" --size 160x100 -q -o "$out-lights.png" &&
        env "$@" "$top/$build/render-frame" "$top/scenes/solar_system.xml" --time 7.5 --size 240x135 -q \
            -o "$out-solar.png" &&
        env "$@" "$top/$build/render-frame" "$top/scenes/solar_system.xml" --time 7.5 --size 240x135 -q \
            -o "$out-solar.ppm")
}

render "$top/$work/plain" || bad "render-frame failed"
sleep 1     # another second on the clock
if [ -d "$build/locale/de_DE.utf8" ]; then
    render "$top/$work/other" -i PATH=/usr/bin:/bin LOCPATH="$top/$build/locale" LC_ALL=de_DE.UTF-8 \
        LANG=de_DE.UTF-8 TZ=Pacific/Chatham HOME=/nonexistent TMPDIR=/nonexistent || bad "render-frame failed"
    what="another locale (de_DE.UTF-8), time zone, clock second, folder and environment"
else
    echo "environment: the de_DE.UTF-8 locale is missing (build/locale): the locale is not varied"
    render "$top/$work/other" -i PATH=/usr/bin:/bin TZ=Pacific/Chatham HOME=/nonexistent || bad "render-frame failed"
    what="another time zone, clock second, folder and environment"
fi
for f in lights.png solar.png solar.ppm; do
    if cmp -s "$work/plain-$f" "$work/other-$f"; then ok "$f: the same bytes with $what"
    else bad "$f differs with $what"; fi
done

# The chunks of each PNG, in order: IHDR, then IDAT (one or more), then IEND.
chunks() {
    od -An -v -tu1 "$1" | tr -s ' \n' '\n\n' | grep -v '^$' | awk '
        { b[n++] = $1 }
        END {
            p = 8
            while (p + 8 <= n) {
                len = ((b[p] * 256 + b[p + 1]) * 256 + b[p + 2]) * 256 + b[p + 3]
                printf "%c%c%c%c\n", b[p + 4], b[p + 5], b[p + 6], b[p + 7]
                p += 12 + len
            }
        }' | uniq
}
for f in "$work/plain-lights.png" "$work/plain-solar.png" golden/*.png; do
    got=$(chunks "$f" | tr '\n' ' ')
    [ "$got" = "IHDR IDAT IEND " ] || bad "$f has the chunks $got"
done
ok "every PNG has only IHDR, IDAT and IEND chunks: no time, text or path"
report_end
