#!/bin/sh
# deps.sh: checks the Debian packages a part of the build needs and, for
# the libraries, writes a makefile fragment with their flags.
#
#   deps.sh OUT            the programs' libraries (libxml2, stb, zlib): OUT
#   deps.sh --test OUT     the tests' libraries (cmocka, OSMesa or EGL as MESA says, GLU): OUT
#   deps.sh --fuzz         clang with libFuzzer (the fuzzers, check-determinism)
#   deps.sh --aarch64      the arm64 cross compiler, the arm64 libraries
#                          (multiarch) and qemu-user (make check-aarch64)
#
# What is missing is installed with apt-get when run as root (a fresh Debian
# machine, CI), saying what it installs; otherwise the script stops and
# prints the command to run. pkg-config is $PKG_CONFIG if set; a cross build
# points it, or PKG_CONFIG_LIBDIR, at the other architecture's .pc files.
set -eu
pkg_config=${PKG_CONFIG:-pkg-config}

# install WHY PACKAGES...: apt-get as root, else the command to run.
install() {
    why=$1
    shift
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "deps: installing, for $why: $*" >&2
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq >&2
        apt-get install -y -qq "$@" >&2
    else
        echo "deps: $why needs Debian packages that are missing; install them with:" >&2
        echo "    sudo apt-get install $*" >&2
        exit 1
    fi
}

case "${1:-}" in
--fuzz)
    if command -v clang >/dev/null 2>&1 &&
        echo 'int LLVMFuzzerTestOneInput(const char *d, long n) { (void)d; return (int)n * 0; }' |
        clang -x c -fsanitize=fuzzer -o /dev/null - >/dev/null 2>&1; then
        exit 0
    fi
    install "the fuzzers and the clang builds" clang libclang-rt-14-dev
    exit 0 ;;
--aarch64)
    have() { command -v aarch64-linux-gnu-gcc >/dev/null 2>&1 && command -v qemu-aarch64 >/dev/null 2>&1 &&
        [ -f /usr/lib/aarch64-linux-gnu/pkgconfig/libxml-2.0.pc ] &&
        [ -f /usr/lib/aarch64-linux-gnu/pkgconfig/stb.pc ] &&
        [ -f /usr/lib/aarch64-linux-gnu/pkgconfig/zlib.pc ] && [ -e /lib/ld-linux-aarch64.so.1 ]; }
    have && exit 0
    if [ "$(id -u)" = 0 ] && ! dpkg --print-foreign-architectures | grep -qx arm64; then
        echo "deps: adding the arm64 architecture to dpkg (multiarch)" >&2
        dpkg --add-architecture arm64
    fi
    install "the aarch64 build" gcc-aarch64-linux-gnu qemu-user libc6:arm64 libxml2-dev:arm64 \
        libstb-dev:arm64 zlib1g-dev:arm64
    have || { echo "deps: the aarch64 tools are still missing after installing" >&2; exit 1; }
    exit 0 ;;
--test)
    out=$2
    # The Mesa to compare with: OSMesa (MESA=osmesa, the default) or EGL
    # without a window system (MESA=egl; Mesa 25.1 and later have no OSMesa).
    case ${MESA:-osmesa} in
    egl) modules="cmocka egl opengl glu"
         packages="pkg-config libcmocka-dev libegl-dev libegl-mesa0 libopengl-dev libglu1-mesa-dev" ;;
    *)   modules="cmocka osmesa glu"
         packages="pkg-config libcmocka-dev libosmesa6-dev libglu1-mesa-dev" ;;
    esac
    why="the tests" ;;
*)
    out=$1
    modules="libxml-2.0 stb zlib"
    packages="pkg-config libxml2-dev libstb-dev zlib1g-dev"
    why="the programs" ;;
esac

missing() {
    command -v "$pkg_config" >/dev/null 2>&1 || { echo "pkg-config"; return; }
    for m in $modules; do "$pkg_config" --exists "$m" || echo "$m"; done
}
if [ -n "$(missing)" ]; then
    echo "deps: missing: $(missing | tr '\n' ' ')" >&2
    # shellcheck disable=SC2086
    install "$why" $packages
    if [ -n "$(missing)" ]; then
        echo "deps: still missing after installing: $(missing | tr '\n' ' ')" >&2
        exit 1
    fi
fi

# The locale tests make a de_DE.UTF-8 locale with localedef from its source;
# the farm test runs GNU parallel.
if [ "${1:-}" = --test ] && ! [ -f /usr/share/i18n/locales/de_DE ]; then
    install "the locale tests" locales
fi
if [ "${1:-}" = --test ] && ! command -v parallel >/dev/null 2>&1; then
    install "the farm test" parallel
fi

mkdir -p "$(dirname "$out")"
{
    echo "# written by scripts/deps.sh; delete to re-check"
    case "${1:-}" in
    --test)
        echo "CMOCKA_CFLAGS := $("$pkg_config" --cflags cmocka)"
        echo "CMOCKA_LIBS := $("$pkg_config" --libs cmocka)"
        case ${MESA:-osmesa} in
        egl)
            echo "MESA_CFLAGS := $("$pkg_config" --cflags egl opengl glu)"
            echo "MESA_LIBS := $("$pkg_config" --libs egl opengl glu)" ;;
        *)
            echo "MESA_CFLAGS := $("$pkg_config" --cflags osmesa glu)"
            echo "MESA_LIBS := $("$pkg_config" --libs osmesa glu)" ;;
        esac ;;
    *)
        # stb's headers are third-party: included as system headers, so that
        # our -Wall -Wextra -Wpedantic -Werror applies to our code only.
        echo "XML_CFLAGS := $("$pkg_config" --cflags libxml-2.0)"
        echo "XML_LIBS := $("$pkg_config" --libs libxml-2.0)"
        echo "STB_CFLAGS := $("$pkg_config" --cflags stb | sed 's/-I/-isystem /g')"
        echo "STB_LIBS := $("$pkg_config" --libs stb)"
        echo "ZLIB_CFLAGS := $("$pkg_config" --cflags zlib)"
        echo "ZLIB_LIBS := $("$pkg_config" --libs zlib)" ;;
    esac
} > "$out.tmp"
mv "$out.tmp" "$out"
