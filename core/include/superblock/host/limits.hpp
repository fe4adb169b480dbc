// Sizes a small input could make large, each with a fixed bound checked before the work it guards
// (a located error when exceeded). docs/reliability.md, "Limits", lists them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace superblock::limits {

// Arrays and objects nested in one JSON file (diagram, sweep, --set value): deeper input ends in a
// stack overflow when nlohmann copies or compares it.
inline constexpr int kMaxJsonDepth = 256;

// SuperBlocks inside SuperBlocks (inline or by file): the loader and the compiler recurse per level.
inline constexpr int kMaxSuperblockDepth = 100;

// Blocks of one diagram with every SuperBlock's sub-diagram counted each time it is used (what
// compile() flattens), SuperBlocks included: ten times the largest diagram of the tests and
// benchmarks. A load refused at this count took 3 s and 250 MB (at 10^6: 56 s).
inline constexpr std::size_t kMaxBlocks = 100'000;

// Inputs or outputs of one block (a Mux's "inputs", a Sum's signs).
inline constexpr int kMaxPorts = 100'000;

// Width of one signal (an Inport's width, a vector parameter's length, what a block infers).
inline constexpr long kMaxWidth = 1'000'000;

// Base steps in one run (t_final / step), in one discrete sample period or offset, and in the frame
// a linearization simulates per perturbation (--at plus the largest discrete period).
inline constexpr double kMaxSteps = 1e12;
inline constexpr std::int64_t kMaxPeriodTicks = 10'000'000;

// Cases of one sweep (grid points times Monte Carlo runs): their product must not wrap.
inline constexpr std::size_t kMaxSweepCases = 1'000'000'000;

// Accelerator mode: a port wider than this is copied in a loop rather than one statement per
// element (one statement per element took 32 s and 1 GB to compile at width 5,000).
inline constexpr int kAcceleratorUnrollWidth = 16;

}  // namespace superblock::limits
