// Diagrams as pictures (`superblock draw`): Graphviz DOT written by Boost.Graph's write_graphviz,
// superblocks as clusters (boost::subgraph), for Graphviz `dot` to lay out.
#pragma once

#include <string>

#include "superblock/host/diagram.hpp"

namespace superblock {

class Registry;

struct DrawOptions {
  // Superblocks are drawn as clusters of their contents down to this many levels below the top,
  // deeper ones as a single block; < 0: every level.
  int depth = -1;
};

// DOT text of the diagram: each block a record with its input ports on the left, its id, type and
// given parameters in the middle and its output ports on the right; each connection an edge
// labelled with the signal width; discrete blocks filled with one colour per rate (a legend
// cluster lists them); blocks and connections on an algebraic loop in red.
std::string drawDiagram(const DiagramNode& root, const Registry& registry, const DrawOptions& options = {});

}  // namespace superblock
