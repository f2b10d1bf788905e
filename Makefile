# The two commands a user needs (see README.md):
#   make demo   set up, build, and run the main job on the bundled robot
#   make test   set up, build, and run the whole test suite
BUILD ?= build
JOBS  ?= 2
DEMO_OUT ?= $(BUILD)/demo

.PHONY: demo test bench deps configure build clean

deps:
	@bash cmake/install_deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

demo: build
	$(BUILD)/generator/bipedgen verify --model generator/models/paper_biped.yaml
	$(BUILD)/runtime/biped gait --params runtime/config/robot.yaml --gait runtime/config/gait.yaml --out $(DEMO_OUT)
	@if $(BUILD)/runtime/biped simulate --help > /dev/null 2>&1; then \
	  $(BUILD)/runtime/biped simulate --params runtime/config/robot.yaml --gait runtime/config/gait.yaml --out $(DEMO_OUT)/mujoco; \
	else echo "bipedgen demo: biped was built without MuJoCo: the replay is skipped"; fi
	@echo "bipedgen demo: the walk's gait.csv, summary.json and figures (SVG, PNG) are in $(DEMO_OUT)/, the MuJoCo replay in $(DEMO_OUT)/mujoco/"

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

bench: build
	@cmake --build $(BUILD) -j$(JOBS) --target bipedgen_bench
	$(BUILD)/bench/bipedgen_bench

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
