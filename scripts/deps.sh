#!/bin/sh
# deps.sh OUT: checks the libraries the build needs and writes OUT, a makefile
# fragment with their compiler and linker flags.
#
# Missing libraries are installed with apt-get when run as root (a fresh
# Debian machine, CI); otherwise the script stops and prints the command.
set -eu
# deps.sh --fuzz: the same for the fuzzers' toolchain (clang and libFuzzer).
if [ "${1:-}" = --fuzz ]; then
    fuzz_packages="clang libclang-rt-14-dev"
    if command -v clang >/dev/null 2>&1 &&
        echo 'int LLVMFuzzerTestOneInput(const char *d, long n) { (void)d; return (int)n * 0; }' |
        clang -x c -fsanitize=fuzzer -o /dev/null - >/dev/null 2>&1; then
        exit 0
    fi
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "deps: installing $fuzz_packages" >&2
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq >&2
        apt-get install -y -qq $fuzz_packages >&2
        exit 0
    fi
    echo "deps: the fuzzers need clang with libFuzzer:" >&2
    echo "    sudo apt-get install $fuzz_packages" >&2
    exit 1
fi
out=$1
modules="libxml-2.0 stb cmocka osmesa glu"
packages="pkg-config libxml2-dev libstb-dev libcmocka-dev libosmesa6-dev libglu1-mesa-dev"

missing() {
    command -v pkg-config >/dev/null 2>&1 || { echo "pkg-config"; return; }
    for m in $modules; do pkg-config --exists "$m" || echo "$m"; done
}

if [ -n "$(missing)" ]; then
    echo "deps: missing: $(missing | tr '\n' ' ')" >&2
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "deps: installing $packages" >&2
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq >&2
        apt-get install -y -qq $packages >&2
    else
        echo "deps: install them with:" >&2
        echo "    sudo apt-get install $packages" >&2
        exit 1
    fi
    if [ -n "$(missing)" ]; then
        echo "deps: still missing after installing: $(missing | tr '\n' ' ')" >&2
        exit 1
    fi
fi

mkdir -p "$(dirname "$out")"
# stb's headers are third-party: include them as system headers so that our
# -Wall -Wextra -Wpedantic -Werror applies to our code only.
stb_cflags=$(pkg-config --cflags stb | sed 's/-I/-isystem /g')
{
    echo "# written by scripts/deps.sh; delete to re-check"
    echo "XML_CFLAGS := $(pkg-config --cflags libxml-2.0)"
    echo "XML_LIBS := $(pkg-config --libs libxml-2.0)"
    echo "STB_CFLAGS := $stb_cflags"
    echo "STB_LIBS := $(pkg-config --libs stb)"
    echo "CMOCKA_CFLAGS := $(pkg-config --cflags cmocka)"
    echo "CMOCKA_LIBS := $(pkg-config --libs cmocka)"
    echo "OSMESA_CFLAGS := $(pkg-config --cflags osmesa)"
    echo "OSMESA_LIBS := $(pkg-config --libs osmesa glu)"
    echo "OSMESA_VERSION := $(pkg-config --modversion osmesa)"
} > "$out.tmp"
mv "$out.tmp" "$out"
