// Test-only block types and helpers for the loader tests.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "superblock/host/diagram.hpp"
#include "superblock/host/registry.hpp"

namespace loader_test {

// A registry with the core types plus fakes:
//   Gain  {K: Scalar, required}
//   Step  {time: Scalar = 1 (s), before: Scalar = 0, after: Scalar = 1}
//   TF    {num: Vector, required; den: Vector, required}
//   SS    {A: Matrix, required; x0: Vector = [0]}
//   Table {file: Path, required; method: String = "linear", choices linear|nearest|cubic}
//   Kinds {s: Scalar = 1.5, n: Integer = 3, b: Boolean = false, v: Vector = [1, 2],
//          m: Matrix = [[1, 0], [0, 1]], str: String = "abc", p: Path = "default.csv"}
//   Sink  {}
//   Sine  {frequency: Scalar = 1 (rad/s), phase: Scalar = 0 (rad)}
//   Limit {angle: Scalar = 0 (deg)}
//   Schedule {rows: Matrix = [[0, 0, 0, 1]] (s, s, -, -)}
superblock::Registry& testRegistry();

// Loads a diagram written inline (JSON text), as if it were the file `file`.
superblock::DiagramNode loadText(const std::string& json, const superblock::LoadOptions& options = {},
                                 const std::string& file = "mem.json");

// Runs `f`, which must throw superblock::Error with `code`; returns the error for more checks.
superblock::Error expectError(const std::function<void()>& f, superblock::ErrorCode code);

std::filesystem::path dataDir();

// A fresh empty directory under the system temp directory, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  void write(const std::string& relative, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

const superblock::BlockNode& blockById(const superblock::DiagramNode& d, const std::string& id);

}  // namespace loader_test
