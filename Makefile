# pecm: thin wrapper around CMake + Ninja (contract: make run, make test, make deps, make bench).
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
DEBIAN_PACKAGES = libeigen3-dev libboost-dev libboost-filesystem-dev libboost-program-options-dev \
  libsundials-dev libhdf5-dev libgtest-dev libtomlplusplus-dev ninja-build cmake g++ \
  python3-numpy python3-h5py python3-matplotlib libbenchmark-dev clang-format pybind11-dev python3-pybind11 \
  libopenmpi-dev openmpi-bin libtrilinos-zoltan-dev

.PHONY: FORCE deps configure build run test clean format format-check paper convergence bench bench-sod bench-ex4 pecm-terms bench-3d-sedov bench-3d-box bench-micro \
  test-asan test-asan-mpi fuzz deps-clang stress multid multiphysics scene-reference

deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO=sudo; \
	  $$SUDO apt-get update && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y $$missing; \
	else echo "all Debian packages present"; fi

# The flags of the last configure: a build whose CMAKE_FLAGS changed is configured again from a
# fresh cache (a flag left out then takes its default, not the cached value).
$(BUILD)/cmake-flags.txt: FORCE
	@mkdir -p $(BUILD)
	@echo '$(CMAKE_FLAGS)' | cmp -s - $@ || { echo '$(CMAKE_FLAGS)' > $@; rm -f $(BUILD)/CMakeCache.txt; }

$(BUILD)/build.ninja: CMakeLists.txt $(BUILD)/cmake-flags.txt
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/bin/pecm run scenes/paper/ex4.toml --out results

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (any report
# fails its test), with clang at -O1 (GCC takes 3x as long on the method files with the
# sanitizers, 2m54s against 57s for one). CI runs it after `make test` without the tests
# labelled sweep (the 1 mm sweep of the paper scenes, 31 min alone under the sanitizers),
# paraview and long, and without mpi, the runs on several ranks under mpirun, which it leaves
# to the plain build (ASAN_CTEST_FLAGS="-LE 'sweep|paraview|long|mpi'"; tests/CMakeLists.txt)
# but for the part that test-asan-mpi runs.
ASAN_BUILD ?= $(BUILD)-asan
ASAN_CXXFLAGS ?= -O1 -DNDEBUG -gline-tables-only
ASAN_CTEST_FLAGS ?=
test-asan: deps-clang
	CC=clang CXX=clang++ cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Sanitize \
	  -DCMAKE_CXX_FLAGS_SANITIZE="$(ASAN_CXXFLAGS)" -DCMAKE_C_FLAGS_SANITIZE="-O1" \
	  -DPECM_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) --timeout 900 $(ASAN_CTEST_FLAGS)

# A part of the mpi label under the sanitizers, on the build of test-asan: the halo on 1-3
# ranks, a stop by a guard and by a signal, rebalancing, and individual time steps on 1-3 ranks
# (about 2 minutes; the whole label takes hours: ex4 alone 12 minutes). Without leak
# detection: OpenMPI's own allocations at exit are reported as leaks.
ASAN_MPI_TESTS ?= Halo|Unstable|Signal|Rebalanced|sph_gradh_bench
test-asan-mpi:
	ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) --timeout 900 -L mpi \
	  -R '$(ASAN_MPI_TESTS)'

# Fuzzing the scene parser and validator with libFuzzer (clang) for FUZZ_SECONDS; seeds: the
# shipped scenes, the bad-scene corpus and the fuzz regression cases. A crash leaves its input
# in $(FUZZ_BUILD)/crash-*: turn it into a case of tests/data/fuzz_regressions/.
FUZZ_BUILD ?= $(BUILD)-fuzz
FUZZ_SECONDS ?= 300
deps-clang: deps
	@$(MAKE) --no-print-directory deps DEBIAN_PACKAGES="clang libclang-rt-14-dev libomp-dev"
fuzz: deps-clang
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Sanitize \
	  -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -gline-tables-only" -DCMAKE_C_FLAGS_SANITIZE="-O1" -DPECM_FUZZ=ON -DPECM_WITH_OPENMP=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target pecm_scene_fuzzer
	@mkdir -p $(FUZZ_BUILD)/corpus $(FUZZ_BUILD)/seeds
	@find scenes tests/data/bad_scenes tests/data/fuzz_regressions -name '*.toml' -exec cp {} $(FUZZ_BUILD)/seeds/ \;
	$(FUZZ_BUILD)/bin/pecm_scene_fuzzer -max_total_time=$(FUZZ_SECONDS) -dict=fuzz/scene.dict \
	  -max_len=4096 -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 \
	  -artifact_prefix=$(FUZZ_BUILD)/ $(FUZZ_BUILD)/corpus $(FUZZ_BUILD)/seeds \
	  > $(FUZZ_BUILD)/fuzz.log 2>&1; status=$$?; tail -n 25 $(FUZZ_BUILD)/fuzz.log; exit $$status

clean:
	rm -rf $(BUILD)

# clang-format (the repo's .clang-format) over every C++ file of the repository: format-check
# fails on the first file that differs (CI runs it), format rewrites them.
FORMAT_FILES = $(shell git ls-files '*.cpp' '*.hpp' '*.ipp')
format-check: deps
	clang-format --dry-run --Werror $(FORMAT_FILES)
format: deps
	clang-format -i $(FORMAT_FILES)

# The paper's examples, every method, at the paper's resolution (Table 3: dx = 0.5 mm):
# results/paper/<scene>-compare.{csv,md,png}; the scenes run JOBS at a time.
METHODS ?= sph,rkpm,cspm,msph,pecm,pecm-literal,pecm-consistent,crksph
PAPER_SCENES = ex1 ex2 ex3 ex4 ex4-ideal ex5 ex5-ideal
PAPER_DX ?= 5.0e-4

# PECM term by term (docs/methods.md, "PECM term by term"): each reading, and each factor
# switched off, on Sod's ladder (N = 100 to 3200) and ex4 at 1 and 0.5 mm, one run each, two
# variants at a time; apps/pecm_terms_doc.py writes the tables. PECM_TERM_SETS_V are variant
# V's overrides (of both matters' factors, or of the [pecm] table), PECM_TERM_METHOD_V its
# method if not pecm (the references), PECM_TERM_READING_V the [pecm] reading it starts from
# (literal unless said: the variants are one change to the paper's equations each).
PECM_TERMS_DIR = results/pecm-terms
PECM_TERMS_SOD_DX ?= 0.01 0.005 0.0025 0.00125 0.000625 0.0003125
PECM_TERMS_EX4_DX ?= 0.001 0.0005
pecm_both = --set matter.0.factors.$(1) --set matter.1.factors.$(1)
PECM_TERM_SETS_no-phi = $(call pecm_both,delta=0)
PECM_TERM_SETS_no-heat = $(call pecm_both,g1=0) $(call pecm_both,g2=0)
PECM_TERM_SETS_no-phi-no-heat = $(PECM_TERM_SETS_no-phi) $(PECM_TERM_SETS_no-heat)
PECM_TERM_SETS_no-viscosity = $(call pecm_both,alpha=0) $(call pecm_both,beta=0)
PECM_TERM_SETS_difference = --set 'pecm.pressure="difference"'
PECM_TERM_SETS_difference-no-phi-no-heat = $(PECM_TERM_SETS_difference) $(PECM_TERM_SETS_no-phi-no-heat)
PECM_TERM_SETS_full-gradient = --set 'pecm.gradient="full"'
PECM_TERM_SETS_order-1 = --set pecm.order=1
PECM_TERM_SETS_viscous-work-kernel = --set 'pecm.viscous_work="kernel"'
PECM_TERM_SETS_heat-rkpm = --set 'pecm.heat_gradient="rkpm"'
PECM_TERM_SETS_riemann = --set 'pecm.pair_state="riemann"'
PECM_TERM_SETS_compatible = --set 'pecm.momentum="antisymmetric"' --set 'pecm.energy="compatible"'
PECM_TERM_SETS_compatible-full = $(PECM_TERM_SETS_compatible) $(PECM_TERM_SETS_full-gradient)
PECM_TERM_SETS_compatible-order-1 = $(PECM_TERM_SETS_compatible) $(PECM_TERM_SETS_order-1)
PECM_TERM_SETS_compatible-order-1-full = $(PECM_TERM_SETS_compatible-order-1) $(PECM_TERM_SETS_full-gradient)
PECM_TERM_SETS_compatible-within-no-g1 = $(PECM_TERM_SETS_compatible) \
  --set 'pecm.gradient="full-within"' $(call pecm_both,g1=0)
PECM_TERM_SETS_compatible-within-no-g1-weighted = $(PECM_TERM_SETS_compatible-within-no-g1) \
  --set 'pecm.work_split="energy-weighted"'
PECM_TERM_SETS_compatible-within-no-g1-no-phi-weighted = \
  $(PECM_TERM_SETS_compatible-within-no-g1-weighted) $(PECM_TERM_SETS_no-phi)
PECM_TERM_SETS_per-step = --set 'pecm.corrections="per-step"'
PECM_TERM_READING_default = compatible
PECM_TERM_SETS_default-phi-always = --set 'pecm.adjust_switch="always"'
PECM_TERM_SETS_default-phi-interface = --set 'pecm.adjust_switch="interface"'
PECM_TERM_SETS_default-no-phi = $(PECM_TERM_SETS_no-phi)
PECM_TERM_SETS_default-limited = --set 'pecm.viscosity="limited"'
PECM_TERM_SETS_default-heat-approach = --set 'pecm.heat_switch="approach"'
PECM_TERM_SETS_default-per-step = $(PECM_TERM_SETS_per-step)
$(foreach v,phi-always phi-interface no-phi limited heat-approach per-step,  $(eval PECM_TERM_READING_default-$(v) = compatible))
PECM_TERM_METHOD_sph = sph
PECM_TERM_METHOD_crksph = crksph
PECM_TERMS = literal no-phi no-heat no-phi-no-heat no-viscosity difference \
  difference-no-phi-no-heat full-gradient order-1 viscous-work-kernel heat-rkpm riemann \
  compatible compatible-full compatible-order-1 compatible-order-1-full \
  compatible-within-no-g1 compatible-within-no-g1-weighted \
  compatible-within-no-g1-no-phi-weighted per-step default default-phi-always \
  default-phi-interface default-no-phi default-limited default-heat-approach default-per-step \
  sph crksph

pecm-term-%: PECM_TERM_BASE = --set 'pecm.reading="$(or $(PECM_TERM_READING_$*),literal)"'

pecm-terms: build
	@rm -rf $(PECM_TERMS_DIR)
	@$(MAKE) --no-print-directory -j $(JOBS) $(PECM_TERMS:%=pecm-term-%)
	/usr/bin/python3 apps/pecm_terms_doc.py $(PECM_TERMS_DIR) docs/methods.md

pecm-term-%:
	@mkdir -p $(PECM_TERMS_DIR)/$*
	@for dx in $(PECM_TERMS_SOD_DX); do \
	  $(BUILD)/bin/pecm run scenes/sod.toml --method $(or $(PECM_TERM_METHOD_$*),pecm) --quiet --threads 1 \
	    --set discretization.dx=$$dx $(PECM_TERM_BASE) $(PECM_TERM_SETS_$*) --out $(PECM_TERMS_DIR)/$* \
	    > $(PECM_TERMS_DIR)/$*/sod-$$dx.log 2>&1 || true; done
	@for dx in $(PECM_TERMS_EX4_DX); do \
	  $(BUILD)/bin/pecm run scenes/paper/ex4.toml --method $(or $(PECM_TERM_METHOD_$*),pecm) --quiet --threads 1 \
	    --set discretization.dx=$$dx $(PECM_TERM_BASE) $(PECM_TERM_SETS_$*) --out $(PECM_TERMS_DIR)/$* \
	    > $(PECM_TERMS_DIR)/$*/ex4-$$dx.log 2>&1 || true; done
	@echo "pecm-terms: $* done"

# The scene key reference, generated from the program's key registry (a test compares them).
scene-reference: build
	$(BUILD)/bin/pecm keys --markdown > docs/scene-reference.md.partial
	mv docs/scene-reference.md.partial docs/scene-reference.md

paper: build
	@$(MAKE) --no-print-directory -j $(JOBS) $(PAPER_SCENES:%=paper-%)
	@cat $(PAPER_SCENES:%=results/paper/%-compare.md) > results/paper/paper-compare.md
	@echo "wrote results/paper/ (tables: results/paper/paper-compare.md)"

paper-%:
	@mkdir -p results/paper
	$(BUILD)/bin/pecm compare scenes/paper/$*.toml --methods $(METHODS) \
	  --set discretization.dx=$(PAPER_DX) --out results/paper > results/paper/$*-compare.log 2>&1
	@echo "  $*: done (results/paper/$*-compare.log)"

# Observed L1 order of rho: ex4 at dx = 2, 1, 0.5, 0.25 mm and Sod at N = 100 ... 1600, every
# method: results/convergence/<scene>-<resolution>/ and results/convergence/convergence.{md,png}.
EX4_DX = 2.0e-3 1.0e-3 5.0e-4 2.5e-4
SOD_DX = 1.0e-2 5.0e-3 2.5e-3 1.25e-3 6.25e-4

convergence: build
	@$(MAKE) --no-print-directory -j $(JOBS) $(EX4_DX:%=conv-ex4-%) $(SOD_DX:%=conv-sod-%)
	/usr/bin/python3 apps/plot_convergence.py results/convergence

conv-ex4-%:
	@mkdir -p results/convergence/ex4-$*
	$(BUILD)/bin/pecm compare scenes/paper/ex4.toml --methods $(METHODS) --set discretization.dx=$* \
	  --out results/convergence/ex4-$* > results/convergence/ex4-$*/compare.log 2>&1

conv-sod-%:
	@mkdir -p results/convergence/sod-$*
	$(BUILD)/bin/pecm compare scenes/sod.toml --methods $(METHODS) --set discretization.dx=$* \
	  --out results/convergence/sod-$* > results/convergence/sod-$*/compare.log 2>&1

# The stability map (docs/stability.md): every method x the five paper scenes x particle layout
# (lattice jitter 0, 5 %, 20 % of dx) x CFL (0.25, 0.5, 0.9) x dx (2, 1, 0.5 mm), each run
# classified stable / stopped / failed (results/stress/stress.{csv,md}; fails if any failed);
# then ex4 to 10 t_end between reflecting walls, every method, with its energy drift
# (results/stress/long/ex4-compare.md).
STRESS_METHODS ?= $(METHODS)
STRESS_SCENES ?= scenes/paper/ex1.toml,scenes/paper/ex2.toml,scenes/paper/ex3.toml,scenes/paper/ex4.toml,scenes/paper/ex5.toml
STRESS_JITTER ?= 0,0.05,0.2
STRESS_CFL ?= 0.25,0.5,0.9
STRESS_DX ?= 2e-3,1e-3,5e-4

stress: build
	$(BUILD)/bin/pecm stress --methods $(STRESS_METHODS) --scenes $(STRESS_SCENES) \
	  --axis discretization.jitter=$(STRESS_JITTER) --axis integrator.cfl=$(STRESS_CFL) \
	  --axis discretization.dx=$(STRESS_DX) --jobs $(JOBS) --out results/stress
	$(BUILD)/bin/pecm compare scenes/paper/ex4.toml --methods $(STRESS_METHODS) --set run.t_end=5e-4 \
	  --set 'boundary.x="wall"' --set discretization.dx=1e-3 --set output.every=5e-5 \
	  --out results/stress/long

# Work-precision benchmarks (docs/benchmarks.md), one thread per run, two runs at a time:
#  - sod-1d (scenes/bench/sod-1d.toml): SSP-RK3 ladders of N_left, sph median of BENCH_REPEAT,
#    crksph (the scene's limited Q, and plain Q as crksph/plain-Q) one run per rung; sph-gradh
#    and gsph at eta 1 with the leapfrog (to 12800) and SSP-RK3 (to 3200); cspm, rkpm and msph
#    up to N_left = 3200; the adaptive integrators at N_left = 800;
#  - ex4 (sph, pecm): a ladder of dx down to 0.125 mm; ex4 with each optional part switched off
#    (results/bench/optional/); peak memory at N = 1e6 in 1D and 3D (results/bench/memory/).
# Tables and figures: results/bench/**/<scene>-bench.{csv,md,png}, and the tables and figures of
# docs/benchmarks.md (apps/bench_doc.py fills its <!-- bench:NAME --> blocks).
BENCH_REPEAT ?= 3
BENCH_SOD_LADDER ?= 400,800,1600,3200,6400,12800
BENCH_SOD_PLAIN_LADDER ?= 400,800,1600,3200,6400
BENCH_SOD_CORRECTED_LADDER ?= 400,800,1600,3200
BENCH_EX4_METHODS ?= sph,pecm,gsph
BENCH_EX4_LADDER ?= 2e-3,1e-3,5e-4,2.5e-4,1.25e-4
PECM_BENCH = OMP_NUM_THREADS=1 $(BUILD)/bin/pecm bench
EX4_OFF = ex4:
EX4_OFF_HEAT = heat-flux-off:matter.metal.factors.g1=0;matter.metal.factors.g2=0;matter.products.factors.g1=0;matter.products.factors.g2=0
EX4_OFF_ADJUST = velocity-adjustment-off:matter.metal.factors.delta=0;matter.products.factors.delta=0
EX4_OFF_ORDER = order-1-correction:pecm.order=1
EX4_OFF_OUTPUT = output-off:output.every=1.0

bench: build
	@mkdir -p results/bench
	@$(MAKE) --no-print-directory -j 2 bench-sod bench-ex4
	@$(MAKE) --no-print-directory -j 2 bench-3d-sedov bench-3d-box
	@lscpu | grep -E "Model name|^CPU\(s\)|Thread" > results/bench/machine.txt
	/usr/bin/python3 apps/bench_doc.py results/bench docs/benchmarks.md docs/figures
	@echo "wrote results/bench/ (tables: results/bench/*-bench.md, optional/, memory/) and docs/benchmarks.md's tables"

bench-sod:
	$(PECM_BENCH) scenes/bench/sod-1d.toml --methods sph --integrators ssprk3-cfl \
	  --ladder discretization.n_left=$(BENCH_SOD_LADDER) --repeat $(BENCH_REPEAT) --out results/bench
	$(PECM_BENCH) scenes/bench/sod-1d.toml --methods crksph --integrators ssprk3-cfl \
	  --ladder discretization.n_left=$(BENCH_SOD_LADDER) --repeat 1 --append --out results/bench
	$(PECM_BENCH) scenes/bench/sod-1d.toml --methods crksph --integrators ssprk3-cfl --tag plain-Q \
	  --set crksph.reconstruction='"none"' --ladder discretization.n_left=$(BENCH_SOD_PLAIN_LADDER) \
	  --repeat 1 --append --out results/bench
	$(PECM_BENCH) scenes/bench/sod-1d.toml --methods sph-gradh,gsph --integrators ssprk3-cfl --tag eta-1 \
	  --set discretization.h_over_dx=1.0 --set integrator.cfl=1.0 \
	  --ladder discretization.n_left=$(BENCH_SOD_CORRECTED_LADDER) --repeat 1 --append --out results/bench
	$(PECM_BENCH) scenes/bench/sod-1d.toml --methods sph-gradh --integrators leapfrog --tag eta-1 \
	  --set discretization.h_over_dx=1.0 --set integrator.cfl=0.9 --set discretization.skin=0.5 \
	  --ladder discretization.n_left=$(BENCH_SOD_LADDER) --repeat 1 --append --out results/bench
	$(PECM_BENCH) scenes/bench/sod-1d.toml --methods gsph --integrators leapfrog --tag eta-1 \
	  --set discretization.h_over_dx=1.0 --set integrator.cfl=0.8 --set discretization.skin=0.5 \
	  --ladder discretization.n_left=$(BENCH_SOD_LADDER) --repeat 1 --append --out results/bench
	$(PECM_BENCH) scenes/bench/sod-1d.toml --methods cspm,rkpm,msph --integrators ssprk3-cfl \
	  --ladder discretization.n_left=$(BENCH_SOD_CORRECTED_LADDER) --repeat 1 --append --out results/bench
	$(PECM_BENCH) scenes/bench/sod-1d.toml --methods sph,crksph \
	  --integrators heun-euler-adaptive,bogacki-shampine-adaptive --ladder discretization.n_left=800 \
	  --repeat 1 --append --out results/bench

bench-ex4:
	$(PECM_BENCH) scenes/paper/ex4.toml --methods $(BENCH_EX4_METHODS) --integrators ssprk3-cfl \
	  --ladder discretization.dx=$(BENCH_EX4_LADDER) --repeat 1 --set output.every=5e-5 --out results/bench
	@mkdir -p results/bench/optional results/bench/memory
	$(PECM_BENCH) scenes/paper/ex4.toml --methods pecm --repeat $(BENCH_REPEAT) --out results/bench/optional \
	  --variant "$(EX4_OFF)" --variant "$(EX4_OFF_HEAT)" --variant "$(EX4_OFF_ADJUST)" \
	  --variant "$(EX4_OFF_ORDER)" --variant "$(EX4_OFF_OUTPUT)"
	$(PECM_BENCH) scenes/bench/ex4-metal-only.toml --methods pecm --repeat $(BENCH_REPEAT) --out results/bench/optional \
	  --variant "one-matter:"
	$(PECM_BENCH) scenes/bench/memory-1d.toml --methods sph,crksph,pecm --repeat 1 --out results/bench/memory
	$(PECM_BENCH) scenes/bench/memory-3d.toml --methods sph --repeat 1 --out results/bench/memory

# 3D (issue 24): Sedov's octant (scenes/bench/sedov-3d.toml) at dx = 0.1 to 0.025 and the full
# box at 0.05, on individual time steps and on the global leapfrog; Noh's octant
# (scenes/3d/noh.toml, sph-gradh at eta 1) at dx = 0.08 and 0.04 on both.
SEDOV3D_VARIANTS = --variant "dx-0.1:discretization.dx=0.1;matter.0.hot_spot.radius=0.1" \
  --variant "dx-0.05:discretization.dx=0.05" --variant "dx-0.04:discretization.dx=0.04" \
  --variant "dx-0.025:discretization.dx=0.025"
bench-3d-sedov:
	$(PECM_BENCH) scenes/bench/sedov-3d.toml --methods sph-gradh --integrators leapfrog-bins,leapfrog \
	  $(SEDOV3D_VARIANTS) --repeat 1 --out results/bench

bench-3d-box:
	$(PECM_BENCH) scenes/bench/sedov-3d-box.toml --methods sph-gradh --integrators leapfrog-bins,leapfrog \
	  --repeat 1 --out results/bench
	@mkdir -p results/bench/3d
	$(PECM_BENCH) scenes/3d/noh.toml --methods sph-gradh --integrators leapfrog-bins,leapfrog \
	  --set discretization.h_over_dx=1.0 --ladder discretization.dx=0.08,0.04 --repeat 1 \
	  --out results/bench/3d

# Microbenchmarks (Google Benchmark): neighbour build and one right-hand side per method and
# dimension, time per particle and per listed pair.
bench-micro: deps
	cmake -S . -B $(BUILD)-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DPECM_BUILD_BENCH=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD)-bench -j $(JOBS) --target pecm_micro
	$(BUILD)-bench/bin/pecm_micro --benchmark_min_time=0.2 | tee results/bench-micro.txt

# The 2D/3D tables and figures of docs/multid.md: every method on planar Sod, Noh, Sedov and the
# detonation-driven plate, and the OpenMP speed-up on 100k particles (apps/multid_doc.py;
# under 20 min on two cores).
multid: build
	/usr/bin/python3 apps/multid_doc.py $(BUILD)/bin/pecm results/multid docs/multid.md docs/figures

# The coupled scenes of docs/multiphysics.md with every method (pecm compare), their tables
# (results/multiphysics/*-compare.md, *-table.md) and figures (docs/figures/*.png); 30 s.
MULTIPHYSICS_SCENES = explosive-plate beam-ablation
multiphysics: build
	@mkdir -p results/multiphysics
	@for s in $(MULTIPHYSICS_SCENES); do \
	  $(BUILD)/bin/pecm compare scenes/multiphysics/$$s.toml --methods sph,rkpm,cspm,msph,pecm,crksph \
	    --out results/multiphysics > results/multiphysics/$$s-compare.log 2>&1; \
	  /usr/bin/python3 apps/plot_multiphysics.py results/multiphysics $$s > results/multiphysics/$$s-table.md; \
	  cp results/multiphysics/$$s.png docs/figures/$$s.png; \
	done
	@echo "wrote results/multiphysics/ and the figures of docs/figures/ ($(MULTIPHYSICS_SCENES))"
