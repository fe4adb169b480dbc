// Shared by the benchmark programs: the build's plugins, the flagship diagram, generated chains.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/registry.hpp"

namespace superblock_bench {

// The plugins of this build (std, aero, adaptive), loaded once: the test kit's registry.
const superblock::Registry& registry();

std::filesystem::path sourceDir();
std::filesystem::path thesisDir();  // <source>/diagrams/thesis
std::filesystem::path flagshipPath();  // diagrams/thesis/scenarios/adaptive_parameter_change.json

// Load and compile a diagram file.
std::unique_ptr<superblock::Model> loadAndCompile(const std::filesystem::path& file);

// A chain of `blocks` blocks, mixed continuous and discrete: a Sine source, then repeating
// TransferFunction 1/(s+1) (continuous, 1 state), Gain, UnitDelay at T = 0.01 s (discrete),
// Saturation; rk4 at h = 0.001 s to t_final; the last block logged every step.
nlohmann::json chainDiagram(int blocks, double t_final);

// The chain written to a file in the temporary folder (for load-and-compile timing).
std::filesystem::path writeChain(int blocks, double t_final);

}  // namespace superblock_bench
