// What the compiler knows about a diagram before ordering it: signal widths, resolved sample
// times and algebraic loops, without failing on a loop. Used by `superblock draw`.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "superblock/host/diagram.hpp"
#include "superblock/sdk/sample_time.hpp"

namespace superblock {

class Registry;

struct DiagramFacts {
  // Port widths of every block of every level (superblocks and Inport/Outport included), keyed
  // "path.port": "ctrl/law.u", "ctrl.u".
  std::map<std::string, int> output_widths;
  std::map<std::string, int> input_widths;
  // Port names of every block of every level, in port order.
  struct Ports {
    std::vector<std::string> inputs, outputs;
  };
  std::map<std::string, Ports> ports;
  // Resolved sample time of every executing block, by path.
  std::map<std::string, SampleTime> rates;
  // Each algebraic loop: the paths of the executing blocks on it, in flatten order. compile()
  // refuses a diagram with any.
  std::vector<std::vector<std::string>> loops;
};

// Runs compile()'s passes up to (not including) the ordering, then finds the algebraic loops with
// the same feedthrough graph compile() uses. Throws Error for everything else compile() rejects
// before ordering (unknown ports, widths, sample times).
DiagramFacts diagramFacts(const DiagramNode& root, const Registry& registry);

}  // namespace superblock
