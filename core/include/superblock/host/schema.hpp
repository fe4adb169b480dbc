// The JSON Schema (draft 2020-12) of the superblock/1 diagram format, generated from the block
// types of a registry, so an editor validates and completes diagrams as they are typed.
#pragma once

#include <nlohmann/json.hpp>

#include "superblock/host/registry.hpp"

namespace superblock {

// The schema: the core format (top-level keys, variables, simulation, connections, log) and one
// parameter object per registered block type, selected by the block's "type" (if/then on a
// const). Numeric parameters accept numbers, expression strings and arrays (matrices as arrays of
// rows); a parameter object admits exactly the type's parameters (and "sample_time").
nlohmann::json diagramSchema(const Registry& registry);

}  // namespace superblock
