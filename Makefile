# The two commands a user needs (see README.md):
#   make demo   set up, build, and run the main job on the bundled robot
#   make test   set up, build, and run the whole test suite
# and for the house rules (.clang-tidy, .clang-format):
#   make lint          clang-tidy on every project .cpp; fails on any finding
#   make format        clang-format -i on the project's own sources
#   make format-check  the same as a dry run: fails if any file would change
BUILD ?= build
JOBS  ?= 2
DEMO_OUT ?= $(BUILD)/demo
# BIPEDGEN_REQUIRE_ALL (cmake/BipedgenRequire.cmake): ON for test and sanitize, where a missing
# optional dependency must fail the configure step instead of dropping its tests.
REQUIRE_ALL ?= OFF
test sanitize: REQUIRE_ALL = ON

.PHONY: demo test bench deps configure build clean sanitize fuzz replay-tables lint format format-check

deps:
	@bash cmake/install_deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DBIPEDGEN_REQUIRE_ALL=$(REQUIRE_ALL) > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

demo: build
	$(BUILD)/generator/bipedgen verify --model generator/models/paper_biped.yaml
	$(BUILD)/runtime/biped gait --params runtime/config/robot.yaml --gait runtime/config/gait.yaml --out $(DEMO_OUT)
	@if $(BUILD)/runtime/biped simulate --help > /dev/null 2>&1; then \
	  $(BUILD)/runtime/biped simulate --params runtime/config/robot.yaml --gait runtime/config/gait.yaml --out $(DEMO_OUT)/mujoco \
	    $$($(BUILD)/runtime/biped simulate --help | grep -q -- --video && echo --video $(DEMO_OUT)/walk.gif); \
	else echo "bipedgen demo: biped was built without MuJoCo: the replay is skipped"; fi
	$(BUILD)/runtime/biped optimize --params runtime/config/robot.yaml --problem runtime/config/optimize.yaml --out $(DEMO_OUT)/brisk
	@if $(BUILD)/runtime/biped simulate --help > /dev/null 2>&1; then \
	  $(BUILD)/runtime/biped simulate --params runtime/config/robot.yaml --plan $(DEMO_OUT)/brisk --out $(DEMO_OUT)/brisk/mujoco; fi
	$(BUILD)/runtime/biped optimize --params runtime/config/robot.yaml --problem runtime/config/optimize.yaml --sweep 0.1:1.2:0.1 --out $(DEMO_OUT)/sweep
	@echo "bipedgen demo: the walk's gait.csv, summary.json and figures (SVG, PNG) are in $(DEMO_OUT)/, the MuJoCo replay in $(DEMO_OUT)/mujoco/, its animation $(DEMO_OUT)/walk.gif;"
	@echo "  the optimised 0.7 m/s walk in $(DEMO_OUT)/brisk/ (its MuJoCo replay in brisk/mujoco/), the speed sweep in $(DEMO_OUT)/sweep/ (sweep_cost.svg)"

# The benchmark is compiled in every test run (it runs only with make bench): a bench that no
# longer builds fails here, not at the next make bench.
test: build
	@cmake --build $(BUILD) -j$(JOBS) --target bipedgen_bench
	ctest --test-dir $(BUILD) --output-on-failure --no-tests=error -j$(JOBS)

bench: build
	@cmake --build $(BUILD) -j$(JOBS) --target bipedgen_bench
	$(BUILD)/bench/bipedgen_bench

# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer in its own folder
# (-O1 and line tables only, -g1: lean, and enough for the reports' stack traces; the benchmark is
# not built). Any finding fails the run (-fno-sanitize-recover). LeakSanitizer prints what it
# suppressed at each process's exit (print_suppressions=1), and check_lsan_suppressions.sh fails the
# run unless that is CLN's start-up block alone (tests/sanitizers/lsan.supp says why it must count).
# The environment reaches the build too: the instrumented generator writes the headers.
SAN_BUILD ?= build-sanitize
SAN_FLAGS = -O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
SAN_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1 \
          LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=1 \
          UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$(CURDIR)/tests/sanitizers/ubsan.supp
sanitize: deps
	@cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_FLAGS_SANITIZE="$(SAN_FLAGS)" -DBIPEDGEN_REQUIRE_ALL=$(REQUIRE_ALL) \
	  -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS_SANITIZE="-fsanitize=address,undefined" \
	  > $(SAN_BUILD).configure.log 2>&1 || { cat $(SAN_BUILD).configure.log; exit 1; }
	@$(SAN_ENV) cmake --build $(SAN_BUILD) -j$(JOBS)
	$(SAN_ENV) ctest --test-dir $(SAN_BUILD) --output-on-failure --no-tests=error -j$(JOBS) -E consumer_project
	@bash tests/sanitizers/check_lsan_suppressions.sh $(SAN_BUILD)/Testing/Temporary/LastTest.log

# libFuzzer (clang) on every parser of outside input, FUZZ_SECONDS each; the committed headers
# (no generation at build time). Reports executions and coverage per target.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_FLAGS = -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
fuzz: deps
	@cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_CXX_FLAGS_FUZZ="$(FUZZ_FLAGS)" \
	  -DBIPEDGEN_FUZZ=ON -DBIPEDGEN_REGENERATE=OFF > $(FUZZ_BUILD).configure.log 2>&1 || { cat $(FUZZ_BUILD).configure.log; exit 1; }
	@cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzz_all
	@bash tests/fuzz/run_fuzzers.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

# The MuJoCo replay tables of docs/mujoco.md, from runs of biped simulate (a few minutes).
replay-tables: build
	/usr/bin/python3 runtime/scripts/replay_tables.py $(BUILD)/runtime/biped runtime/config/robot.yaml runtime/config/gait.yaml \
	  | tee $(BUILD)/replay_tables.md

# The project's own sources: not generated/ (emitted headers), not the build trees.
SOURCE_DIRS := common generator/include generator/src runtime/include runtime/src tests bench python/src
FORMAT_FILES = $(shell find $(SOURCE_DIRS) -name '*.cpp' -o -name '*.hpp' | sort)
# The .cpp files clang-tidy checks through $(BUILD)/compile_commands.json (a regex on
# the absolute path; narrow it for a quick look: make lint LINT_FILES=runtime/src/io/)
LINT_FILES ?= (common|generator/src|runtime/src|tests|bench|python/src)/
# The consumer project is built only by its ctest, against the installed package:
# it is checked on its own, against the committed headers.
CONSUMER_FLAGS = -std=c++20 -I$(CURDIR)/generated $(shell pkg-config --cflags-only-I eigen3 | sed 's/-I/-isystem /g')

# The generated model headers must exist before the sources that include them can be
# parsed (bipedgen_lint_prerequisites, CMakeLists.txt); nothing else is compiled.
lint: configure
	@cmake --build $(BUILD) -j$(JOBS) --target bipedgen_lint_prerequisites
	run-clang-tidy -quiet -j$(JOBS) -p $(BUILD) '$(CURDIR)/$(LINT_FILES)'
	@if echo '$(CURDIR)/tests/consumer/main.cpp' | grep -Eq '$(LINT_FILES)'; then \
	  echo "clang-tidy tests/consumer/*.cpp (against generated/)"; \
	  clang-tidy -quiet tests/consumer/*.cpp -- $(CONSUMER_FLAGS); fi

format: deps
	clang-format -i $(FORMAT_FILES)

format-check: deps
	clang-format --dry-run --Werror $(FORMAT_FILES)

clean:
	rm -rf $(BUILD) $(BUILD).configure.log $(SAN_BUILD) $(SAN_BUILD).configure.log $(FUZZ_BUILD) $(FUZZ_BUILD).configure.log
