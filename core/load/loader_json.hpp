// Reading diagram JSON for the loader: syntax errors with line and column, duplicate keys, RFC 6901
// pointers, and the checks of an object's keys. Internal to the loader.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/sdk/error.hpp"

namespace superblock::detail {

using Json = nlohmann::ordered_json;  // keeps the file's key order (variables are ordered)

// Parses `text`; `file` names it in errors. A syntax error is Error(Json) whose message contains
// "line L, column C"; a key repeated within one object is Error(Json) at that object's pointer.
Json parseJsonText(const std::string& text, const std::string& file);

// The largest diagram or sweep file read (docs/reliability.md): a JSON text of this size already
// takes about ten times as much memory once parsed.
inline constexpr std::uint64_t kMaxTextFileBytes = std::uint64_t{64} << 20;

// The largest data file a block's file parameter may name (Table, FromFile, ...): read whole
// into memory by the blocks.
inline constexpr std::uint64_t kMaxDataFileBytes = std::uint64_t{1} << 30;

// The whole file, or nullopt when it cannot be opened or read, is not a regular file (a device,
// a FIFO, a folder: never read, as /dev/zero would be forever) or is larger than
// `max_bytes` (kMaxTextFileBytes unless said); `why`, when given, gets the reason ("is a character device, not a regular
// file", "is 70000000 bytes, above the limit of 67108864 bytes", "cannot be opened: Permission denied").
std::optional<std::string> readTextFile(const std::filesystem::path& path, std::string* why = nullptr,
                                        std::uint64_t max_bytes = kMaxTextFileBytes);

// Why `path`, named by a file parameter, may not be read as a data file, "" when it may or does not
// exist (the block reports that): not a regular file, or larger than `max_bytes`.
std::string whyNotDataFile(const std::filesystem::path& path, std::uint64_t max_bytes);

// Line and column (both from 1) of the character at 0-based offset `index` in `text`.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t index);

// `pointer` + "/" + the key escaped per RFC 6901 (~ -> ~0, / -> ~1).
std::string childPointer(const std::string& pointer, const std::string& key);
std::string childPointer(const std::string& pointer, std::size_t index);

// "number", "string", "array", ... for messages.
std::string jsonTypeName(const Json& value);

// `l` at another pointer of its file.
Location withPointer(Location l, std::string pointer);

// UnknownKey for the first key of `obj` not in `allowed`, with a did-you-mean and the list;
// `what` names the object in the message ("" for a diagram).
void checkKeys(const Json& obj, const std::vector<std::string>& allowed, const Location& where,
               const std::string& what);

// obj[key], which must be a string; `what` names obj in the message ("a block").
const std::string& requireString(const Json& obj, const std::string& key, const Location& where,
                                 const std::string& what);

// did-you-mean over a block type's parameters (or a sub-diagram's variables: `noun`); with no
// close match, a lone candidate is still the likely intent, and a short list is worth showing.
std::string suggestion(const std::string& key, const std::vector<std::string>& declared,
                       const std::string& noun = "parameters");

}  // namespace superblock::detail
