# The two commands of README.md's quick start:
#   make demo   set-up, Release build, renders the built-in showcase to showcase.png
#   make test   set-up, build, every test through ctest, then the same tests built with
#               AddressSanitizer + UndefinedBehaviorSanitizer (the examples run in the
#               Release build only), then a bounded fuzz run
JOBS ?= $(shell nproc)
FUZZ_SECONDS ?= 10

.PHONY: demo test deps build build-asan fuzz bench clean format

demo: build
	build/bin/rastrum render -o showcase.png
	@echo "wrote showcase.png"

deps:
	@scripts/install-deps.sh

build: deps
	cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
	cmake --build build -j $(JOBS)

build-asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DRASTRUM_SANITIZE=ON -DRASTRUM_BUILD_BENCH=OFF \
	  -DRASTRUM_BUILD_EXAMPLES=OFF -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1"
	cmake --build build-asan -j $(JOBS)

test: build build-asan
	ctest --test-dir build --output-on-failure -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  ctest --test-dir build-asan --output-on-failure -j $(JOBS) -E '^install_consumer$$'
	$(MAKE) fuzz

# libFuzzer needs clang; skipped with a message where it is missing. Each target runs
# FUZZ_SECONDS on a copy of its seed corpus (scripts/fuzz.sh).
fuzz: deps
	scripts/fuzz.sh $(FUZZ_SECONDS) $(JOBS)

bench: build
	build/bin/rastrum_bench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build build-asan build-fuzz showcase.png
