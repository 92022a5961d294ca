# The two commands of README.md's quick start:
#   make demo   set-up, Release build, renders the built-in showcase to showcase.png
#   make test   set-up, build, every test through ctest, then the same tests built with
#               AddressSanitizer + UndefinedBehaviorSanitizer, then a bounded fuzz run
JOBS ?= $(shell nproc)
FUZZ_SECONDS ?= 30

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
	  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g"
	cmake --build build-asan -j $(JOBS)

test: build build-asan
	ctest --test-dir build --output-on-failure -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir build-asan --output-on-failure -j $(JOBS) -E '^install_consumer$$'
	$(MAKE) fuzz

# libFuzzer needs clang; skipped with a message where it is missing.
fuzz: deps
	@if command -v clang++ >/dev/null; then \
	  CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug -DRASTRUM_FUZZ=ON \
	    -DRASTRUM_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" && \
	  cmake --build build-fuzz -j $(JOBS) --target rastrum_fuzz_scene && \
	  rm -rf build-fuzz/corpus && mkdir -p build-fuzz/corpus && \
	  cp tests/fuzz/corpus/* build-fuzz/corpus/ && \
	  build-fuzz/bin/rastrum_fuzz_scene -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 \
	    -dict=tests/fuzz/scene.dict \
	    -max_len=4096 build-fuzz/corpus 2>build-fuzz/fuzz.log || { tail -50 build-fuzz/fuzz.log; exit 1; }; \
	  tail -2 build-fuzz/fuzz.log; \
	else echo "fuzz: clang++ not found, skipped"; fi

bench: build
	build/bin/rastrum_bench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build build-asan build-fuzz showcase.png
