# The two commands of the README: `make run` and `make test`. Each installs what is
# missing (Debian 12, as root or through sudo), then builds incrementally.
BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS ?= $(shell nproc)
ARGS ?= --sim warehouse

.PHONY: all deps deps-run compile build run test bench clean

all: build

# `make run` needs no browser; `make test` also installs Chromium and playwright-core.
deps:
	@bash scripts/install-deps.sh

deps-run:
	@RICHMAP_BROWSER_TESTS=0 bash scripts/install-deps.sh

$(BUILD_DIR)/build.ninja:
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

compile: $(BUILD_DIR)/build.ninja
	cmake --build $(BUILD_DIR) -j $(JOBS)

build: deps
	@$(MAKE) --no-print-directory compile

run: deps-run
	@$(MAKE) --no-print-directory compile
	$(BUILD_DIR)/richmap serve $(ARGS)

test: deps
	@$(MAKE) --no-print-directory compile
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 600

bench: build
	$(BUILD_DIR)/bench/simulator_bench
	$(BUILD_DIR)/bench/carmen_bench
	$(BUILD_DIR)/bench/slam_memory_bench 30 1
	$(BUILD_DIR)/bench/landing_bench warehouse 300

clean:
	rm -rf $(BUILD_DIR)
