#pragma once
// A fixture of the layer check (tests/CMakeLists.txt, Layers.UpwardIncludeIsRefused): the core
// layer including the run layer above it.
#include "framework/run/Simulation.hpp"
