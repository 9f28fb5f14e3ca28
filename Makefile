# pecm: thin wrapper around CMake + Ninja (contract: make run, make test, make deps, make bench).
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
DEBIAN_PACKAGES = libeigen3-dev libboost-dev libboost-filesystem-dev libboost-program-options-dev \
  libsundials-dev libhdf5-dev libgtest-dev libtomlplusplus-dev ninja-build cmake g++ \
  python3-numpy python3-h5py python3-matplotlib

.PHONY: deps configure build run test clean

deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO=sudo; \
	  $$SUDO apt-get update && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y $$missing; \
	else echo "all Debian packages present"; fi

$(BUILD)/build.ninja: CMakeLists.txt
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/bin/pecm run scenes/paper/ex4.toml --out results

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD)
