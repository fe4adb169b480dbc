// Reading diagram JSON for the loader: syntax errors with line and column, duplicate keys, and
// RFC 6901 pointers. Internal to the loader.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "superblock/sdk/error.hpp"

namespace superblock::detail {

using Json = nlohmann::ordered_json;  // keeps the file's key order (variables are ordered)

// Parses `text`; `file` names it in errors. A syntax error is Error(Json) whose message contains
// "line L, column C"; a key repeated within one object is Error(Json) at that object's pointer.
Json parseJsonText(const std::string& text, const std::string& file);

// The whole file, or nullopt when it cannot be opened or read.
std::optional<std::string> readTextFile(const std::filesystem::path& path);

// Line and column (both from 1) of the character at 0-based offset `index` in `text`.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t index);

// `pointer` + "/" + the key escaped per RFC 6901 (~ -> ~0, / -> ~1).
std::string childPointer(const std::string& pointer, const std::string& key);
std::string childPointer(const std::string& pointer, std::size_t index);

// "number", "string", "array", ... for messages.
std::string jsonTypeName(const Json& value);

}  // namespace superblock::detail
