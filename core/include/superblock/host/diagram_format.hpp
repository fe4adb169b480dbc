// Canonical formatting of diagram files (`superblock fmt`): one key order and one layout, so that
// diffs show only real changes. Formatting never changes the JSON value.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace superblock {

// The canonical text of a diagram document (ends with a newline). Known keys come in a fixed
// order (diagram: $schema, format, name, description, doc, extends, variables, simulation, blocks,
// connections, log; block: id, type, sample_time, params, diagram, doc; ...), unknown keys after
// them, alphabetically; variables and params keep their written order. Two-space indentation;
// a value that fits in the line width is written on one line, a matrix one row per line.
std::string formatDiagram(const nlohmann::ordered_json& doc);

// One block object (or any value) in the layout formatDiagram gives a list element, starting at
// column 0: for examples in generated documentation.
std::string formatBlock(const nlohmann::ordered_json& block);

// Parses `text` (syntax errors are Error(Json) naming `file`, line and column) and formats it.
std::string formatDiagramText(const std::string& text, const std::string& file);

}  // namespace superblock
