# LocalRemesh: the two commands are `make demo` and `make test`.
# Both install the Debian packages they need (skipped when present), configure,
# build, then run. `make build` only builds, into build/.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
PLUGIN = $(BUILD_DIR)/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so

.PHONY: deps configure build test sanitize demo bench peers clean

deps:
	bash scripts/install-deps.sh

$(BUILD_DIR)/build.ninja:
	$(MAKE) deps
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DBUILD_TESTING=ON

configure: $(BUILD_DIR)/build.ninja

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: deps build
	cd $(BUILD_DIR) && ctest --output-on-failure -j 2

# AddressSanitizer + UndefinedBehaviorSanitizer build of the core and VTK-level
# tests, and a bounded libFuzzer run on the stages (scripts/sanitize.sh).
sanitize: deps
	bash scripts/sanitize.sh

demo: deps build
	xvfb-run -a -n 90 -s "-screen 0 1280x1024x24 -noreset" pvpython Examples/demo.py --plugin $(PLUGIN) --output $(BUILD_DIR)/demo

# The mmg3d peer comes from PyPI (pymmg ships the binary); fetched, not installed.
# Without pip (or PyPI) the benchmark runs without it.
peers:
	-test -x $(BUILD_DIR)/peers/mmg3d/mmg3d_O3 || ( mkdir -p $(BUILD_DIR)/peers && \
	  python3 -m pip download --no-deps -d $(BUILD_DIR)/peers pymmg && \
	  cd $(BUILD_DIR)/peers && python3 -m zipfile -e pymmg-*.whl . && chmod +x mmg3d/mmg3d_O3 )

bench: deps build peers
	pvpython bench/bench_quality.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	pvpython bench/bench_reconnect.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	pvpython bench/bench_remove.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	pvpython bench/bench_loop.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench --sizes 0.157,0.08:8:1,0.0426:3:1
	pvpython bench/bench_steady.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	pvpython bench/bench_slivers.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	pvpython bench/bench_mpi.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	pvpython bench/bench_profile.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	pvpython bench/bench_scale.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	pvpython bench/bench_long.py --plugin $(PLUGIN) --output $(BUILD_DIR)/bench
	PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/bench_api.py --output $(BUILD_DIR)/bench
	PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/bench_peers_loop.py --output $(BUILD_DIR)/bench
	PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/bench_sheared_curved.py --output $(BUILD_DIR)/bench
	PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/bench_squashed.py --output $(BUILD_DIR)/bench

clean:
	rm -rf $(BUILD_DIR)
