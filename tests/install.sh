#!/bin/sh
# install.sh BUILD: the library as a packager and a C or C++ programmer see
# it. `make install` into an empty prefix; then, against the installed copy
# only: the example in C and in C++ built with pkg-config (shared, and
# static), run, each frame the same bytes as golden/example-triangle.png;
# the shared library's soname and its exported symbols (the public
# functions, nothing internal); `make uninstall` leaves no file behind.
set -u
name=install
. "$(dirname "$0")/report.sh"
build=$1
if [ -n "${FF_SAN:-}" ]; then
    skipped "a sanitizer build ($FF_SAN): programs linking the installed library would need its runtime; the normal build checks the installation"
    report_end
    exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
if ! make -s BUILD="$build" install prefix="$prefix" > "$tmp/install.log" 2>&1; then
    bad "make install failed: $(tail -n 3 "$tmp/install.log")"
    report_end
    exit 1
fi
ok "make install prefix=... ($(find "$prefix" -type f | wc -l) files)"
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
if ! pkg-config --exists ffraster; then
    bad "pkg-config does not find the installed ffraster.pc"
    report_end
    exit 1
fi
[ "$(pkg-config --modversion ffraster)" = "$("$prefix/bin/render-frame" --version | sed -n 's/.* \([0-9][0-9.]*\)$/\1/p' | head -n 1)" ] \
    && ok "ffraster.pc's version is render-frame --version's" \
    || bad "ffraster.pc says $(pkg-config --modversion ffraster), render-frame --version: $("$prefix/bin/render-frame" --version | head -n 1)"

# The example, four ways: C and C++, shared and static.
cflags=$(pkg-config --cflags ffraster)
libs=$(pkg-config --libs ffraster)
static=$(pkg-config --static --libs ffraster)
cc=${CC:-cc}
cxx=${CXX:-c++}
build_run() {   # NAME COMPILER SOURCE FLAGS...
    what=$1 compiler=$2 source=$3
    shift 3
    # shellcheck disable=SC2086
    if ! $compiler "$source" $cflags "$@" -o "$tmp/$what" 2> "$tmp/$what.err"; then
        bad "$what: does not build: $(head -n 3 "$tmp/$what.err")"
        return
    fi
    if ! LD_LIBRARY_PATH="$prefix/lib" "$tmp/$what" "$tmp/$what.png" > /dev/null; then
        bad "$what: does not run"
        return
    fi
    if "$build/ffcompare" --exact "$tmp/$what.png" golden/example-triangle.png > "$tmp/$what.cmp"; then
        ok "$what: the frame is golden/example-triangle.png, byte for byte in its pixels"
    else
        bad "$what: $(cat "$tmp/$what.cmp")"
    fi
}
# shellcheck disable=SC2086
build_run example-c "$cc -std=c11 -Wall -Wextra -Werror" examples/triangle.c $libs
# shellcheck disable=SC2086
build_run example-c-static "$cc -std=c11 -static-libgcc" examples/triangle.c -Wl,-Bstatic -lffraster -Wl,-Bdynamic $(echo "$static" | sed 's/-lffraster//')
if command -v "$cxx" > /dev/null 2>&1; then
    # shellcheck disable=SC2086
    build_run example-cpp "$cxx -std=c++11 -Wall -Wextra -Werror" examples/triangle.cpp $libs
else
    skipped "no C++ compiler ($cxx): the C++ example is not built"
fi
# The C one linked against the shared library really uses it.
if command -v ldd > /dev/null && LD_LIBRARY_PATH="$prefix/lib" ldd "$tmp/example-c" 2>/dev/null | grep -q "$prefix/lib/libffraster.so"; then
    ok "the example links the installed shared library"
else
    bad "the example does not load $prefix/lib/libffraster.so.*"
fi

# The shared library: its soname, and only public functions exported.
so=$(ls "$prefix"/lib/libffraster.so.*.*.* 2>/dev/null | head -n 1)
soname=$(readelf -d "$so" 2>/dev/null | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
case $soname in
libffraster.so.[0-9]*) ok "soname $soname" ;;
*) bad "no soname in $so" ;;
esac
nm -D --defined-only "$so" | awk '$2 == "T" { print $3 }' | sort > "$tmp/exported"
grep -hoE '\bff_[a-z0-9_]+ *\(' "$prefix"/include/ffraster/*.h | sed 's/ *($//' | sort -u > "$tmp/declared"
extra=$(comm -23 "$tmp/exported" "$tmp/declared")
if [ -z "$extra" ]; then
    ok "$(wc -l < "$tmp/exported") functions exported, each declared in include/ffraster/"
else
    bad "exported but not public: $(echo $extra)"
fi

if make -s BUILD="$build" uninstall prefix="$prefix" > "$tmp/uninstall.log" 2>&1 &&
   [ -z "$(find "$prefix" -type f)" ]; then
    ok "make uninstall removes every file it installed"
else
    bad "left after make uninstall: $(find "$prefix" -type f | head -n 5)"
fi
report_end
