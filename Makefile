# eggshade: the two commands of the contract (`make run`, `make test`) and their parts.
# A thin wrapper over CMake, as neovim's is: the build itself is in CMakeLists.txt.
BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
CMAKE_FLAGS ?=
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

# The browser build (docs/browser.md): Debian's Emscripten needs Debian's node modules on
# NODE_PATH and Debian's python3 (cmake/Web.cmake sets the same for every compile and link).
WEB_DIR ?= build-web
WEB_CMAKE_FLAGS ?=
WEB_PORT ?= 8000
EMSCRIPTEN_ENV = NODE_PATH=/usr/share/nodejs EMSDK_PYTHON=/usr/bin/python3

.PHONY: all deps build run test check-deep bench bench-deps web serve-web bench-web package package-deps clean

all: build

# Installs the Debian packages that the build and the tests need (only the missing ones), and
# fetches Dear ImGui's core sources for the browser build from Debian's source package (once).
deps:
	@tools/install-deps
	@tools/fetch-imgui-sources

build: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DEGGSHADE_WEB_DIR=$(abspath $(WEB_DIR)) $(CMAKE_FLAGS)
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The page and its .js and .wasm in $(WEB_DIR)/ (the CMake tree in $(WEB_DIR)/cmake/).
web: deps
	$(EMSCRIPTEN_ENV) emcmake cmake -S . -B $(WEB_DIR)/cmake -DCMAKE_BUILD_TYPE=Release $(WEB_CMAKE_FLAGS)
	$(EMSCRIPTEN_ENV) cmake --build $(WEB_DIR)/cmake -j $(JOBS)

# Each file as its precompressed .br or .gz copy when the browser takes it (tools/web_server.py).
serve-web: web
	@echo "eggshade in the browser: http://127.0.0.1:$(WEB_PORT)/  (Ctrl+C stops the server)"
	/usr/bin/python3 tools/web_server.py --port $(WEB_PORT) $(WEB_DIR)

# The page's frames in headless Chromium next to `eggshade bench` (a measurement, not a test):
# $(BENCH_OUT)/web-frames.json, and its table in $(BENCH_OUT)/results.md.
bench-web: build web bench-deps
	/usr/bin/python3 tests/web/browser_test.py frame_time --site $(WEB_DIR) --test-pages $(WEB_DIR)/cmake/test-pages \
	  --eggshade $(BUILD_DIR)/eggshade --image-check $(BUILD_DIR)/tests/web/web_image_check \
	  --chromium chromium --work $(BUILD_DIR)/bench-web
	cp $(BUILD_DIR)/bench-web/web-frames.json $(BENCH_OUT)/web-frames.json
	bench/plot.py $(BENCH_OUT)

run: build
	$(BUILD_DIR)/eggshade

# The browser tests need the page: the web build comes first.
test: build web
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# Sanitizer build of the whole suite, then a bounded libFuzzer run (tools/check-deep).
check-deep: deps
	tools/check-deep

# Benchmarks (bench/README.md): runs them, then writes $(BENCH_OUT)/results.md and the plots.
# Not part of `make test`: speed is measured here, never asserted in a test.
BENCH_OUT ?= bench/results
BENCH_FLAGS ?=

bench-deps:
	@tools/install-deps bench-packages.txt

bench: build bench-deps
	bench/run.py --build $(BUILD_DIR) --out $(BENCH_OUT) $(BENCH_FLAGS)
	bench/plot.py $(BENCH_OUT)

# The Debian package (docs/install.md): $(BUILD_DIR)/eggshade_VERSION_ARCH.deb, made by CPack
# from the install tree, then checked by lintian (an error fails). Earlier packages are removed
# first, so that $(BUILD_DIR)/*.deb is the one just made.
package: build package-deps
	rm -f $(BUILD_DIR)/eggshade_*.deb
	cd $(BUILD_DIR) && cpack -G DEB
	lintian --fail-on error --display-info $(BUILD_DIR)/eggshade_*.deb

package-deps:
	@tools/install-deps package-packages.txt

clean:
	rm -rf $(BUILD_DIR) $(WEB_DIR) build-asan build-fuzz
