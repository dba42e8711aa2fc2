# ffraster: a software rasteriser that reproduces OpenGL 1.x fixed-function
# rendering. GNU make; no configure step. `make help` lists the targets.

.DEFAULT_GOAL := all
# Keep objects made by chained pattern rules (the fuzz and test builds).
.SECONDARY:
BUILD   ?= build
CC      ?= cc
CXX     ?= c++

# Where `make install` puts things (GNU names; PREFIX is taken too).
PREFIX      ?= /usr/local
prefix      ?= $(PREFIX)
exec_prefix ?= $(prefix)
bindir      ?= $(exec_prefix)/bin
libdir      ?= $(exec_prefix)/lib
includedir  ?= $(prefix)/include
datarootdir ?= $(prefix)/share
mandir      ?= $(datarootdir)/man
man1dir     ?= $(mandir)/man1
pkgconfigdir ?= $(libdir)/pkgconfig
INSTALL     ?= install
STRIP       ?= strip

# The one version (include/ffraster/ff.h), and the shared library's names.
FF_VERSION := $(shell sed -n 's/^\#define FF_VERSION_STRING "\(.*\)"/\1/p' include/ffraster/ff.h)
FF_MAJOR   := $(firstword $(subst ., ,$(FF_VERSION)))
SONAME     := libffraster.so.$(FF_MAJOR)
SHLIB      := libffraster.so.$(FF_VERSION)

# Determinism (doc/pipeline.md §8): no contraction into FMA, no
# fast-math, SSE arithmetic on x86 (the x86-64 default).
CFLAGS  ?= -O2 -g
WARN    := -Wall -Wextra -Wpedantic $(if $(CI),-Werror,)
ALL_CFLAGS = -std=c11 $(CPPFLAGS) $(CFLAGS) $(WARN) -ffp-contract=off -Iinclude/ffraster $(SAN)
LDLIBS  := -lm -lpthread

# Third-party flags come from the deps step (scripts/deps.sh), which installs
# what is missing; make builds $(BUILD)/config.mk first and re-reads it. The
# programs need libxml2 and stb only; the tests' libraries (cmocka, OSMesa,
# GLU: $(BUILD)/config-test-$(MESA).mk) are looked for only by the goals that build
# tests.
NO_DEPS_GOALS := clean distclean help
ifneq ($(filter-out $(NO_DEPS_GOALS),$(or $(MAKECMDGOALS),all)),)
include $(BUILD)/config.mk
endif
TEST_GOALS := test check check-% conformance bench $(BUILD)/tests/% $(BUILD)/conformance \
              $(BUILD)/bench
# The Mesa the conformance program and the benchmark compare with, made
# through OSMesa (Debian 12's Mesa 22) or EGL without a window system (what
# Mesa 25.1 and later need: make MESA=egl); check-egl runs the conformance
# program through EGL here too.
MESA ?= osmesa
ifneq ($(filter $(TEST_GOALS),$(MAKECMDGOALS)),)
include $(BUILD)/config-test-$(MESA).mk
endif

$(BUILD)/config.mk: scripts/deps.sh
	@sh scripts/deps.sh $@

$(BUILD)/config-test-$(MESA).mk: scripts/deps.sh
	@MESA=$(MESA) sh scripts/deps.sh --test $@

.PHONY: docs check-egl all deps install-strip uninstall dist distclean check-models examples test check check-determinism check-aarch64 check-asan check-tsan check-valgrind check-vertex-cache check-portable check-narrow fuzz fuzz-ci fuzz-deps conformance bench demo clean install help textures models golden

PROGRAMS := $(BUILD)/generator $(BUILD)/render-frame $(BUILD)/ffcompare
all: $(PROGRAMS) $(BUILD)/$(SHLIB)

deps: $(BUILD)/config.mk
	@echo "deps: all libraries present (flags in $(BUILD)/config.mk)"

# ---- the library -----------------------------------------------------------
LIB_SRC := src/version.c $(wildcard src/math/*.c src/pipeline/*.c src/reference/*.c src/scene/*.c src/shapes/*.c src/io/*.c)
LIB_OBJ := $(LIB_SRC:%.c=$(BUILD)/%.o)
LIB     := $(BUILD)/libffraster.a
LIB_LIBS = $(XML_LIBS) $(STB_LIBS) $(ZLIB_LIBS) $(LDLIBS)

$(BUILD)/%.o: %.c | $(BUILD)/config.mk
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(XML_CFLAGS) $(STB_CFLAGS) $(ZLIB_CFLAGS) -MMD -MP -c $< -o $@

# The stages that run per vertex, triangle and block gain 6 to 9 % on the
# many and dense benchmarks at -O3 (more inlining and unrolling; the same
# arithmetic, so the same bytes: make check-determinism). Not texture.c: at
# -O3 its four-pixel filter takes the texel numbers out of the registers
# again, 2 % slower on fill. Only with the default CFLAGS: a level the user
# chose is never overridden.
HOT_OBJ := $(BUILD)/src/io/png.o $(addprefix $(BUILD)/src/pipeline/,vertex_cache.o batch.o draw.o \
             fragment_avx2.o \
             readback.o raster.o fragment.o setup.o light.o \
             vertex.o clip.o bin.o)
ifeq ($(origin CFLAGS),file)
$(HOT_OBJ): ALL_CFLAGS += -O3
endif

$(LIB): $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

# The shared library: the same sources compiled position-independent (in
# $(BUILD)/pic/), exporting only the public functions, the ones declared in
# include/ffraster/ (the version script is made from those headers), with
# the soname $(SONAME).
PIC_OBJ := $(LIB_SRC:%.c=$(BUILD)/pic/%.o)
$(BUILD)/pic/%.o: %.c | $(BUILD)/config.mk
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -fPIC $(XML_CFLAGS) $(STB_CFLAGS) $(ZLIB_CFLAGS) -MMD -MP -c $< -o $@
ifeq ($(origin CFLAGS),file)
$(HOT_OBJ:$(BUILD)/%=$(BUILD)/pic/%): ALL_CFLAGS += -O3
endif

PUBLIC_HEADERS := $(wildcard include/ffraster/*.h)
$(BUILD)/ffraster.map: $(PUBLIC_HEADERS)
	@mkdir -p $(dir $@)
	@{ echo "/* the public functions of include/ffraster/ (made by make) */"; \
	   echo "{ global:"; \
	   grep -hoE '\bff_[a-z0-9_]+ *\(' $(PUBLIC_HEADERS) | sed 's/ *($$/;/' | sort -u; \
	   echo "local: *; };"; } > $@

$(BUILD)/$(SHLIB): $(PIC_OBJ) $(BUILD)/ffraster.map
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -shared -Wl,-soname,$(SONAME) \
	    -Wl,--version-script,$(BUILD)/ffraster.map -o $@ $(PIC_OBJ) $(LIB_LIBS)
	ln -sf $(SHLIB) $(BUILD)/$(SONAME)
	ln -sf $(SONAME) $(BUILD)/libffraster.so

# pkg-config's description of the installed library.
.PHONY: $(BUILD)/ffraster.pc
$(BUILD)/ffraster.pc:
	@printf '%s\n' 'prefix=$(prefix)' 'exec_prefix=$(exec_prefix)' 'libdir=$(libdir)' \
	    'includedir=$(includedir)' '' 'Name: ffraster' \
	    'Description: a software rasteriser that reproduces OpenGL 1.x fixed-function rendering' \
	    'Version: $(FF_VERSION)' 'Requires.private: libxml-2.0 stb zlib' \
	    'Libs: -L$${libdir} -lffraster' 'Libs.private: -lm -lpthread' \
	    'Cflags: -I$${includedir}' > $@

# ---- programs --------------------------------------------------------------
$(BUILD)/generator: $(BUILD)/src/cli/generator.o $(BUILD)/src/cli/interrupt.o $(LIB)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ $(LIB_LIBS) -o $@

$(BUILD)/render-frame: $(BUILD)/src/cli/render_frame.o $(BUILD)/src/cli/frames.o $(BUILD)/src/cli/writer.o \
                       $(BUILD)/src/cli/interrupt.o $(LIB)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ $(LIB_LIBS) -o $@

$(BUILD)/ffcompare: $(BUILD)/src/cli/ffcompare.o $(LIB)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ $(LIB_LIBS) -o $@

$(BUILD)/texgen: $(BUILD)/src/tools/texgen.o $(LIB)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ $(LIB_LIBS) -o $@

# The textures in textures/ are made by texgen (and committed); `make
# textures` makes them again, and the test checks they come out the same.
textures: $(BUILD)/texgen
	$(BUILD)/texgen textures

# ---- the shipped scenes' models, made by the generator ---------------------
# scenes/models/ is committed (a build writes nothing outside the build
# folder, and a cross build need not run what it builds); `make models`
# makes it again with these commands, and `make test` checks that this
# build's generator makes every one byte for byte (check-models).
MODEL_sphere   := sphere 1 32 16
MODEL_ring     := ring 1.35 2.3 72
MODEL_teapot   := patch scenes/teapot.patch 6
MODEL_plane    := plane 8 32
MODEL_box      := box 1 3
MODEL_cone     := cone 0.5 1.2 24 6
MODEL_torus    := torus 0.6 0.22 40 16
MODEL_cylinder := cylinder 0.25 1 24 4
SCENE_MODELS := $(patsubst MODEL_%,scenes/models/%.3d,$(filter MODEL_%,$(.VARIABLES)))

models: $(BUILD)/generator
	@mkdir -p scenes/models
	$(foreach m,$(MODEL_NAMES),$(BUILD)/generator $(MODEL_$(m)) scenes/models/$(m).3d &&) true

check-models: $(BUILD)/generator
	@$(call same_models,$(BUILD),)

# ---- tests -----------------------------------------------------------------
TEST_SRC  := $(wildcard tests/test_*.c)
TEST_BIN  := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
TEST_HELP := $(BUILD)/tests/testutil.o

$(BUILD)/tests/%.o: tests/%.c | $(BUILD)/config.mk $(BUILD)/config-test-$(MESA).mk
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -Isrc $(CMOCKA_CFLAGS) $(STB_CFLAGS) $(ZLIB_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/tests/test_%: $(BUILD)/tests/test_%.o $(TEST_HELP) $(LIB)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ $(CMOCKA_LIBS) $(LIB_LIBS) -o $@

# The conformance program: our pipeline against Mesa (mesa_backend.h).
MESA_SRC := tests/conformance/mesa_gl.c tests/conformance/$(MESA)_backend.c
CONF_SRC := tests/conformance/cases.c tests/conformance/conformance.c $(MESA_SRC)
CONF_OBJ := $(CONF_SRC:%.c=$(BUILD)/%.o)
CONFORMANCE := $(BUILD)/conformance

$(BUILD)/tests/conformance/%.o: tests/conformance/%.c | $(BUILD)/config.mk $(BUILD)/config-test-$(MESA).mk
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -Isrc $(MESA_CFLAGS) $(STB_CFLAGS) -MMD -MP -c $< -o $@

$(CONFORMANCE): $(CONF_OBJ) $(LIB)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ $(MESA_LIBS) $(LIB_LIBS) -o $@

conformance: $(CONFORMANCE)
	./$(CONFORMANCE) --out $(BUILD)/conformance-out

# The conformance program built with MESA=egl in a folder of its own, and
# run as make test runs it.
check-egl:
	$(MAKE) -s BUILD=$(BUILD)/egl MESA=egl $(BUILD)/egl/conformance
	ASAN_OPTIONS=detect_leaks=0 ./$(BUILD)/egl/conformance --quiet --out $(BUILD)/egl/conformance-out \
	    --scenes tests/conformance_scenes.txt --peers $(FF_SHARED)/peers --search $(BUILD)/peers-assets/a/b

# The benchmark: ours against Mesa llvmpipe and softpipe (not part of test).
BENCH_OBJ := $(BUILD)/tests/bench/bench.o $(MESA_SRC:%.c=$(BUILD)/%.o)
$(BUILD)/tests/bench/%.o: tests/bench/%.c | $(BUILD)/config.mk $(BUILD)/config-test-$(MESA).mk
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -Isrc $(MESA_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/bench: $(BENCH_OBJ) $(LIB)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ $(MESA_LIBS) $(LIB_LIBS) -o $@

bench: $(BUILD)/bench $(BUILD)/render-frame
	@echo "bench: 1 thread"
	./$(BUILD)/bench --threads 1
	@echo "bench: $$(nproc) threads"
	./$(BUILD)/bench --threads $$(nproc)
	@echo "bench: frame sequences to files, by format (tests/bench/sequence.sh)"
	sh tests/bench/sequence.sh $(BUILD)

# A locale whose decimal separator is a comma, for test_locale and
# tests/environment.sh (localedef from Debian's locales package, which the
# test deps install); without it those tests say so and skip. The folder
# has the name glibc looks for under LOCPATH: the codeset normalised, utf8.
MAKE_LOCALE = [ -d $(BUILD)/locale/de_DE.utf8 ] || { mkdir -p $(BUILD)/locale && \
    localedef -i de_DE -f UTF-8 $(BUILD)/locale/de_DE.utf8 2>/dev/null || \
    echo "test: cannot make the de_DE.UTF-8 locale (localedef); the locale tests skip"; }

# Tests find the peers' files through FF_SHARED (default ../shared).
FF_SHARED ?= $(abspath ../shared)
export FF_SHARED

test check: $(TEST_BIN) $(BUILD)/generator $(BUILD)/render-frame $(CONFORMANCE) $(BUILD)/ffcompare
	@failed=0; $(MAKE_LOCALE); for t in $(TEST_BIN); do \
	    echo "== $$t"; \
	    LOCPATH=$(BUILD)/locale FF_BUILD=$(BUILD) ./$$t || failed=$$((failed + 1)); \
	done; \
	echo "== the environment (tests/environment.sh)"; \
	sh tests/environment.sh $(BUILD) || failed=$$((failed + 1)); \
	echo "== the assignment's files (../shared/peers)"; \
	sh tests/peers.sh $(BUILD) $(FF_SHARED) > $(BUILD)/peers.log 2>&1 || { cat $(BUILD)/peers.log; failed=$$((failed + 1)); }; \
	grep -E 'FAIL|passed|skipped' $(BUILD)/peers.log; \
	echo "== malformed inputs (tests/malformed)"; \
	sh tests/malformed.sh $(BUILD) || failed=$$((failed + 1)); \
	echo "== every texture, whole and cut short, twice (tests/texture_bytes.sh)"; \
	sh tests/texture_bytes.sh $(BUILD) > $(BUILD)/texture-bytes.log 2>&1 || { cat $(BUILD)/texture-bytes.log; failed=$$((failed + 1)); }; \
	tail -n 2 $(BUILD)/texture-bytes.log; \
	echo "== golden frames"; \
	sh tests/golden.sh $(BUILD) || failed=$$((failed + 1)); \
	echo "== the installed library: examples in C and C++, symbols (tests/install.sh)"; \
	FF_SAN="$(SAN)" sh tests/install.sh $(BUILD) || failed=$$((failed + 1)); \
	echo "== the shipped models, made again by this build's generator"; \
	$(MAKE) -s check-models || failed=$$((failed + 1)); \
	echo "== doc/'s figures and examples, made again by the tools (scripts/docs.sh --check)"; \
	sh scripts/docs.sh $(BUILD) --check || failed=$$((failed + 1)); \
	echo "== citations: every doc/ page and section the sources cite exists (tests/citations.sh)"; \
	sh tests/citations.sh || failed=$$((failed + 1)); \
	echo "== the pipeline's structure: no circles (tests/structure.sh)"; \
	sh tests/structure.sh $(BUILD) || failed=$$((failed + 1)); \
	echo "== options: --help, man pages and README agree (tests/options.sh)"; \
	sh tests/options.sh $(BUILD) || failed=$$((failed + 1)); \
	echo "== frame sequences and shards (tests/frames.sh)"; \
	sh tests/frames.sh $(BUILD) || failed=$$((failed + 1)); \
	echo "== farm recipes (tests/farm.sh)"; \
	sh tests/farm.sh $(BUILD) || failed=$$((failed + 1)); \
	echo "== grading (scripts/ffgrade, ffcompare)"; \
	sh tests/grade.sh $(BUILD) || failed=$$((failed + 1)); \
	$(MAKE) -s check-vertex-cache || failed=$$((failed + 1)); \
	$(MAKE) -s check-portable || failed=$$((failed + 1)); \
	$(MAKE) -s check-narrow || failed=$$((failed + 1)); \
	echo "== $(CONFORMANCE) (against Mesa llvmpipe)"; \
	ASAN_OPTIONS=detect_leaks=0 ./$(CONFORMANCE) --quiet --out $(BUILD)/conformance-out \
	    --scenes tests/conformance_scenes.txt --peers $(FF_SHARED)/peers --search $(BUILD)/peers-assets/a/b \
	    || failed=$$((failed + 1)); \
	if [ $$failed -ne 0 ]; then echo "test: $$failed test program(s) failed"; exit 1; fi; \
	echo "test: all test programs passed"

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer,
# in a build folder of its own.
check-asan:
	$(MAKE) BUILD=$(BUILD)/asan SAN="-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all" CFLAGS="-O1 -g" test

# The golden frames again from a renderer whose vertex cache has 2 slots:
# the rare path where vertices of one triangle share a slot is then taken
# all the time, and no draw call is indexed (draw_index.c); neither must
# change a byte.
check-vertex-cache:
	$(MAKE) -s BUILD=$(BUILD)/cache2 CFLAGS="$(CFLAGS) -DFF_VERTEX_CACHE_SIZE=2" \
	    $(BUILD)/cache2/render-frame $(BUILD)/cache2/ffcompare
	sh tests/golden.sh $(BUILD)/cache2

# The golden frames again from a renderer built with __SSE2__ undefined:
# every SSE2 path (vec4.h, filter.h, the four-pixel filter, the coverage
# test) gives way to the portable code beside it, which other machines run,
# and must give the same bytes.
check-portable:
	$(MAKE) -s BUILD=$(BUILD)/portable CFLAGS="$(CFLAGS) -U__SSE2__" \
	    $(BUILD)/portable/render-frame $(BUILD)/portable/ffcompare
	sh tests/golden.sh $(BUILD)/portable

# The golden frames again with the fragment stage one quad at a time
# (FF_SIMD=sse2): on a processor with AVX2, test draws two at a time
# (texture.h, FF_WIDE), and both must give the same bytes.
check-narrow: $(BUILD)/render-frame $(BUILD)/ffcompare
	FF_SIMD=sse2 sh tests/golden.sh $(BUILD)

# ---- the same bytes everywhere (doc/matching.md) ---------------------------
# Every program build of the matrix, in a build folder of its own, must give
# the golden frames' bytes and, run as the generator, the shipped scenes'
# models byte for byte (scenes/models, made by this build's generator).
MODEL_NAMES := $(patsubst MODEL_%,%,$(filter MODEL_%,$(.VARIABLES)))
# same_models DIR RUN: DIR/generator (run through RUN) makes every model
# again in DIR/models; each must equal scenes/models' copy.
same_models = mkdir -p $(1)/models && \
    $(foreach m,$(MODEL_NAMES),$(2) $(1)/generator $(MODEL_$(m)) $(1)/models/$(m).3d && \
        cmp -s $(1)/models/$(m).3d scenes/models/$(m).3d || { echo "$(1): $(m).3d differs"; exit 1; } &&) \
    echo "$(1): every model identical"

# gcc and clang, each at -O0, -O2 and -O3, the level used throughout (the
# default build, -O2 with the hot files at -O3, is the one make test checks).
DET_BUILDS := gcc-O0 gcc-O2 gcc-O3 clang-O0 clang-O2 clang-O3
check-determinism: fuzz-deps
	@for b in $(DET_BUILDS); do \
	    cc=$${b%-*}; opt=$${b#*-}; dir=$(BUILD)/det-$$b; \
	    echo "== $$cc -$$opt ($$dir)"; \
	    $(MAKE) -s BUILD=$$dir CC=$$cc CFLAGS="-$$opt -g" \
	        $$dir/render-frame $$dir/ffcompare $$dir/generator > $$dir.log 2>&1 || { cat $$dir.log; exit 1; }; \
	    sh tests/golden.sh $$dir > $$dir-golden.log 2>&1 || { cat $$dir-golden.log; exit 1; }; \
	    tail -n 1 $$dir-golden.log; \
	    $(call same_models,$$dir,) || exit 1; \
	done; echo "check-determinism: $(words $(DET_BUILDS)) builds, the same bytes"

# The same on aarch64: Debian's cross compiler, the arm64 libraries through
# multiarch, and the programs run under qemu-user with the arm64 dynamic
# loader and libraries installed on this machine (-L /). Not with -L
# /usr/aarch64-linux-gnu: that takes the cross toolchain's loader, of
# another glibc build than the multiarch libc.so.6 it then loads, and the
# first pthread_create never returns (doc/matching.md shows it).
A64_CC  ?= aarch64-linux-gnu-gcc
A64_AR  ?= aarch64-linux-gnu-ar
A64_RUN ?= qemu-aarch64 -L /
A64_PKG := PKG_CONFIG_LIBDIR=/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig
check-aarch64:
	@sh scripts/deps.sh --aarch64
	@dir=$(BUILD)/aarch64; \
	$(A64_PKG) $(MAKE) -s BUILD=$$dir CC=$(A64_CC) AR=$(A64_AR) \
	    $$dir/render-frame $$dir/ffcompare $$dir/generator > $$dir.log 2>&1 || { cat $$dir.log; exit 1; }; \
	echo "== aarch64 under $(A64_RUN)"; \
	FF_RUN="$(A64_RUN)" sh tests/golden.sh $$dir > $$dir-golden.log 2>&1 || { cat $$dir-golden.log; exit 1; }; \
	tail -n 1 $$dir-golden.log; \
	$(call same_models,$$dir,$(A64_RUN)) || exit 1; \
	echo "check-aarch64: the same bytes as x86-64"

# Writes golden/*.png again from golden/golden.txt (after a deliberate change).
golden: $(BUILD)/render-frame $(BUILD)/ffcompare
	sh tests/golden.sh $(BUILD) --update

# The threaded paths under ThreadSanitizer: scenes rendered on 1 and 3
# threads (drawing behind the caller), and the unit tests that draw on
# several threads (flushes drawn while the next is binned, in order).
TSAN_TESTS := test_raster test_draw_index test_workers
check-tsan:
	$(MAKE) BUILD=$(BUILD)/tsan SAN="-fsanitize=thread" CFLAGS="-O1 -g" $(BUILD)/tsan/render-frame \
	    $(TSAN_TESTS:%=$(BUILD)/tsan/tests/%)
	for t in $(TSAN_TESTS); do \
	    TSAN_OPTIONS=halt_on_error=1 FF_BUILD=$(BUILD) $(BUILD)/tsan/tests/$$t > $(BUILD)/tsan/$$t.log 2>&1 || \
	        { cat $(BUILD)/tsan/$$t.log; exit 1; }; \
	done
	for s in textures solar_system lights; do for n in 1 3; do \
	    TSAN_OPTIONS=halt_on_error=1 $(BUILD)/tsan/render-frame scenes/$$s.xml --threads $$n --size 640x360 -q -o $(BUILD)/tsan/$$s-$$n.png || exit 1; \
	done; done
	@# A sequence: the frames encoded on the writer's threads while the next renders.
	TSAN_OPTIONS=halt_on_error=1 $(BUILD)/tsan/render-frame scenes/animation.xml --threads 2 --size 320x180 --frames 6 \
	    -q -o $(BUILD)/tsan/seq/f-%d.png --manifest $(BUILD)/tsan/seq/manifest.tsv
	@echo "check-tsan: no data race reported"

# valgrind's memcheck over the unit tests and render-frame, on scenes and on
# every malformed input: no invalid access and no leak, normal or error path.
VALGRIND := valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect
VG_TESTS := $(filter-out %_cli,$(TEST_BIN))
check-valgrind: $(TEST_BIN) $(BUILD)/render-frame
	@for t in $(VG_TESTS); do \
	    FF_BUILD=$(BUILD) $(VALGRIND) ./$$t > $(BUILD)/valgrind.log 2>&1 || { cat $(BUILD)/valgrind.log; echo "valgrind: $$t"; exit 1; }; \
	done
	@for s in solar_system lights hierarchy animation; do \
	    $(VALGRIND) ./$(BUILD)/render-frame scenes/$$s.xml --size 96x64 --threads 2 --frames 2 -q -o $(BUILD)/vg-%d.png \
	        || { echo "valgrind: render-frame $$s"; exit 1; }; \
	done
	@for f in tests/malformed/*.xml; do \
	    strict=; case $$f in */strict_*) strict=--strict ;; esac; \
	    $(VALGRIND) ./$(BUILD)/render-frame $$f $$strict --size 8x8 -q -o $(BUILD)/vg.png 2>/dev/null; \
	    [ $$? -eq 1 ] || { echo "valgrind: render-frame $$f"; exit 1; }; \
	done
	@echo "check-valgrind: no memory error and no leak"

# ---- fuzzing (clang's libFuzzer, with ASan and UBSan) --------------------------
# `make fuzz` builds build/fuzz/fuzz_{mesh3d,patch,scene,texture}; `make
# fuzz-ci` replays every seed corpus and then runs each target for
# FUZZ_SECONDS (new inputs go to build/fuzz/work/, the seeds stay as they are).
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
# A fixed seed makes the CI run repeatable (FUZZ_SEED=0: a random one).
FUZZ_SEED    ?= 1
FUZZ_DIR     := $(BUILD)/fuzz
FUZZ_FLAGS    = -std=c11 -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined \
                -ffp-contract=off -Iinclude/ffraster $(XML_CFLAGS) $(STB_CFLAGS) $(ZLIB_CFLAGS)
FUZZ_TARGETS := mesh3d patch scene texture
FUZZ_LIB_OBJ := $(LIB_SRC:%.c=$(FUZZ_DIR)/obj/%.o)

$(FUZZ_DIR)/obj/%.o: %.c | $(BUILD)/config.mk
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) -MMD -MP -fsanitize=fuzzer-no-link -c $< -o $@

# stb_image itself, instrumented (tests/fuzz/stb_image_impl.c), ahead of libstb.
# Without UBSan's pointer-overflow and nonnull-attribute checks: stb_image
# 2.27 computes NULL + 0 and calls memcpy(NULL, p, 0) when a PNG's first IDAT
# chunk is empty (stbi__parse_png_file), which they report; harmless, and in
# Debian's code, not ours
# (tests/fuzz/regressions/texture/empty-idat.png keeps the input). Without
# the shift check either: on corrupt entropy-coded data stb 2.27's JPEG bit
# reader lets its bit count go negative and shifts by more than 31
# (stbi__grow_buffer_unsafe; guarded in stb 2.28). That gives wrong bits,
# which no header check of ours can foresee, and no memory access: ASan still
# watches every access stb makes
# (tests/fuzz/regressions/texture/jpeg-bit-count-shift.jpg). Nor the signed
# overflow check: stb 2.27 multiplies a corrupt JPEG's accumulated DC value by
# its quantiser in int (stbi__jpeg_decode_block; range-checked in 2.28); the
# product only becomes a (wrong) coefficient, clamped by the IDCT, never an
# index (tests/fuzz/regressions/texture/jpeg-dequant-overflow.jpg). These
# exemptions apply to stb's copy alone: our own code keeps every check.
$(FUZZ_DIR)/obj/stb_image_impl.o: tests/fuzz/stb_image_impl.c Makefile | fuzz-deps
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) -fno-sanitize=pointer-overflow,nonnull-attribute,shift,signed-integer-overflow -w -fsanitize=fuzzer-no-link -c $< -o $@

$(FUZZ_DIR)/fuzz_%: tests/fuzz/fuzz_%.c $(FUZZ_LIB_OBJ) $(FUZZ_DIR)/obj/stb_image_impl.o
	$(FUZZ_CC) $(FUZZ_FLAGS) -fsanitize=fuzzer $^ $(LIB_LIBS) -o $@

fuzz-deps:
	@sh scripts/deps.sh --fuzz

$(FUZZ_LIB_OBJ): | fuzz-deps

fuzz: fuzz-deps $(FUZZ_TARGETS:%=$(FUZZ_DIR)/fuzz_%)

fuzz-ci: fuzz
	@mkdir -p $(FUZZ_DIR)/log; for t in $(FUZZ_TARGETS); do \
	    dict=""; [ $$t = scene ] && dict=-dict=tests/fuzz/scene.dict; \
	    seeds=tests/fuzz/corpus/$$t; \
	    [ -d tests/fuzz/regressions/$$t ] && seeds="$$seeds tests/fuzz/regressions/$$t"; \
	    log=$(FUZZ_DIR)/log/$$t.log; \
	    echo "fuzz: $$t: replaying $$seeds"; \
	    ./$(FUZZ_DIR)/fuzz_$$t -runs=0 $$dict $$seeds > $$log 2>&1 || \
	        { tail -n 30 $$log; echo "fuzz: $$t: FAILED replaying (log: $$log)"; exit 1; }; \
	    mkdir -p $(FUZZ_DIR)/work/$$t; \
	    echo "fuzz: $$t: $(FUZZ_SECONDS) s"; \
	    ./$(FUZZ_DIR)/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -seed=$(FUZZ_SEED) -rss_limit_mb=2048 -timeout=10 \
	        -artifact_prefix=$(FUZZ_DIR)/ $$dict $(FUZZ_DIR)/work/$$t $$seeds > $$log 2>&1 || \
	        { tail -n 30 $$log; echo "fuzz: $$t: FAILED (log: $$log; input in $(FUZZ_DIR)/)"; exit 1; }; \
	    grep -E '^#[0-9]+[[:space:]]+DONE' $$log | tail -n 1; \
	done; echo "fuzz: no crash, leak or timeout"

# ---- demo ------------------------------------------------------------------
DEMO_MODELS := plane_2_3 box_2_3 sphere_1_10_10 cone_1_2_4_3 torus_1_0.3_24_12 teapot_10
demo: $(BUILD)/generator $(BUILD)/render-frame
	@mkdir -p $(BUILD)/demo
	$(BUILD)/generator plane 2 3 $(BUILD)/demo/plane_2_3.3d
	$(BUILD)/generator box 2 3 $(BUILD)/demo/box_2_3.3d
	$(BUILD)/generator sphere 1 10 10 $(BUILD)/demo/sphere_1_10_10.3d
	$(BUILD)/generator cone 1 2 4 3 $(BUILD)/demo/cone_1_2_4_3.3d
	$(BUILD)/generator cylinder 1 2 16 4 $(BUILD)/demo/cylinder_1_2_16_4.3d
	$(BUILD)/generator torus 1 0.3 24 12 $(BUILD)/demo/torus_1_0.3_24_12.3d
	$(BUILD)/generator ring 1.2 2 64 $(BUILD)/demo/ring_1.2_2_64.3d
	$(BUILD)/generator patch scenes/teapot.patch 10 $(BUILD)/demo/teapot_10.3d
	$(BUILD)/render-frame scenes/solar_system.xml --time 20 -o $(BUILD)/demo/solar_system.png
	@echo "demo: the Solar System at t = 20 s is in $(BUILD)/demo/solar_system.png"
	@echo "demo: (and every primitive, as .3d models, in $(BUILD)/demo/)"

# ---- the documents' figures and examples, made by the tools -----------------
docs: $(BUILD)/render-frame $(BUILD)/ffcompare
	sh scripts/docs.sh $(BUILD)

# ---- examples: the public API from C and C++ (make test builds them against
# the installed copy, tests/install.sh) ---------------------------------------
examples: $(BUILD)/examples/triangle $(BUILD)/examples/triangle-cpp
$(BUILD)/examples/triangle: examples/triangle.c $(LIB)
	@mkdir -p $(dir $@)
	$(CC) -std=c11 $(CPPFLAGS) $(CFLAGS) $(WARN) -Iinclude $(LDFLAGS) $< $(LIB) $(LIB_LIBS) -o $@
$(BUILD)/examples/triangle-cpp: examples/triangle.cpp $(LIB)
	@mkdir -p $(dir $@)
	$(CXX) -std=c++11 $(CPPFLAGS) $(CXXFLAGS) $(WARN) -Iinclude $(LDFLAGS) $< $(LIB) $(LIB_LIBS) -o $@

# ---- install, uninstall, dist, clean ----------------------------------------
MANS := doc/render-frame.1 doc/generator.1 doc/ffcompare.1 doc/ffgrade.1
INSTALLED_BIN := $(notdir $(PROGRAMS)) ffgrade

install: all $(BUILD)/ffraster.pc
	$(INSTALL) -d $(DESTDIR)$(bindir) $(DESTDIR)$(libdir) $(DESTDIR)$(pkgconfigdir) \
	    $(DESTDIR)$(includedir)/ffraster $(DESTDIR)$(man1dir)
	$(INSTALL) -m 755 $(PROGRAMS) scripts/ffgrade $(DESTDIR)$(bindir)/
	$(INSTALL) -m 644 $(LIB) $(DESTDIR)$(libdir)/
	$(INSTALL) -m 755 $(BUILD)/$(SHLIB) $(DESTDIR)$(libdir)/
	ln -sf $(SHLIB) $(DESTDIR)$(libdir)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(libdir)/libffraster.so
	$(INSTALL) -m 644 $(PUBLIC_HEADERS) $(DESTDIR)$(includedir)/ffraster/
	$(INSTALL) -m 644 $(BUILD)/ffraster.pc $(DESTDIR)$(pkgconfigdir)/
	$(INSTALL) -m 644 $(MANS) $(DESTDIR)$(man1dir)/

install-strip: install
	$(STRIP) $(addprefix $(DESTDIR)$(bindir)/,$(notdir $(PROGRAMS)))
	$(STRIP) --strip-unneeded $(DESTDIR)$(libdir)/$(SHLIB)

uninstall:
	rm -f $(addprefix $(DESTDIR)$(bindir)/,$(INSTALLED_BIN))
	rm -f $(DESTDIR)$(libdir)/libffraster.a $(DESTDIR)$(libdir)/$(SHLIB) \
	    $(DESTDIR)$(libdir)/$(SONAME) $(DESTDIR)$(libdir)/libffraster.so
	rm -f $(addprefix $(DESTDIR)$(includedir)/ffraster/,$(notdir $(PUBLIC_HEADERS)))
	-rmdir $(DESTDIR)$(includedir)/ffraster 2>/dev/null
	rm -f $(DESTDIR)$(pkgconfigdir)/ffraster.pc $(addprefix $(DESTDIR)$(man1dir)/,$(notdir $(MANS)))

# A source tarball of the files under version control (or, outside a git
# checkout, of the tree without its build folder): it builds and passes
# `make check` on its own.
DIST := ffraster-$(FF_VERSION)
dist:
	@mkdir -p $(BUILD)
	@rm -rf $(BUILD)/$(DIST) $(BUILD)/$(DIST).tar.gz
	@if [ -d .git ]; then git ls-files; else find . -type f ! -path './$(BUILD)/*' ! -path './.git/*' | sed 's|^\./||'; fi \
	    | while read -r f; do [ -e "$$f" ] && echo "$$f"; done > $(BUILD)/dist-files
	@tar -cf - -T $(BUILD)/dist-files | (mkdir -p $(BUILD)/$(DIST) && cd $(BUILD)/$(DIST) && tar -xf -)
	tar -C $(BUILD) -czf $(BUILD)/$(DIST).tar.gz $(DIST)
	@rm -rf $(BUILD)/$(DIST) $(BUILD)/dist-files
	@echo "dist: $(BUILD)/$(DIST).tar.gz"

clean:
	rm -rf $(BUILD)

# Nothing is made outside the build folder, so this is clean.
distclean: clean

help:
	@echo "make            build build/generator, build/render-frame and the scenes' models"
	@echo "make demo       render the Solar System to build/demo/solar_system.png"
	@echo "make golden     write golden/*.png again (look at each before committing)"
	@echo "make textures   make textures/*.png again with build/texgen"
	@echo "make conformance  compare with Mesa, writing images to build/conformance-out"
	@echo "make bench      time per frame, ours against Mesa llvmpipe and softpipe"
	@echo "make test       run every test (unit tests, conformance against Mesa); make check is the same"
	@echo "make check-determinism  golden frames and models from gcc and clang at -O0, -O2, -O3"
	@echo "make check-aarch64       golden frames and models from an aarch64 build under qemu-user"
	@echo "make check-asan the test suite under ASan and UBSan"
	@echo "make check-tsan rendering on 1 and 3 threads, and the threaded unit tests, under ThreadSanitizer"
	@echo "make check-valgrind  unit tests and render-frame under valgrind memcheck"
	@echo "make check-vertex-cache  golden frames from a build with a 2-slot vertex cache (in test)"
	@echo "make check-portable      golden frames from a build with __SSE2__ undefined (in test)"
	@echo "make check-narrow        golden frames one quad at a time, FF_SIMD=sse2 (in test)"
	@echo "make fuzz       build the libFuzzer targets (clang); fuzz-ci: replay and 60 s each"
	@echo "make deps       check (and as root install) the Debian packages needed"
	@echo "make install    programs, libraries, headers, ffraster.pc, man pages; prefix=/usr/local,"
	@echo "                bindir, libdir, includedir, mandir, DESTDIR as GNU; install-strip; uninstall"
	@echo "make dist       $(BUILD)/ffraster-VERSION.tar.gz, which builds and passes make check alone"
	@echo "make models     make scenes/models/*.3d again with build/generator (check-models: compare)"
	@echo "make docs       make doc/'s figures and examples again with the tools (make test checks them)"
	@echo "make clean      remove $(BUILD) (distclean: the same)"

-include $(LIB_OBJ:.o=.d) $(PIC_OBJ:.o=.d) $(TEST_BIN:=.d) $(CONF_OBJ:.o=.d) $(FUZZ_LIB_OBJ:.o=.d) \
         $(BENCH_OBJ:.o=.d) $(wildcard $(BUILD)/src/cli/*.d $(BUILD)/tests/*.d)
