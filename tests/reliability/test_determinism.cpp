// Determinism: the same diagram, variables and seed give byte-identical signals.csv across runs,
// and across builds of the same version: the SHA-256 of each signals.csv is recorded in
// signals_sha256.json (one entry per case) and every build type (default, debug, asan) must
// reproduce it. After a deliberate change of numerics, regenerate the file with
//   SUPERBLOCK_UPDATE_HASHES=1 ctest --test-dir build -R Determinism
// and commit it with the change that explains it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <QCryptographicHash>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kHashes = fs::path(SUPERBLOCK_SOURCE_DIR) / "tests/reliability/signals_sha256.json";

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string sha256(const std::string& bytes) {
  return QCryptographicHash::hash(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size())),
                                  QCryptographicHash::Sha256).toHex().toStdString();
}

// Runs case `name` ({"diagram": ..., "args": [...]}) into a fresh folder; returns signals.csv.
std::string runCase(const std::string& name, const nlohmann::json& c, int attempt) {
  const fs::path out = sbtest::scratchDir("determinism_" + name + "_" + std::to_string(attempt));
  std::string args = "run '" + (fs::path(SUPERBLOCK_SOURCE_DIR) / c.at("diagram").get<std::string>()).string() +
                     "' --out '" + out.string() + "'";
  for (const auto& a : c.value("args", nlohmann::json::array())) args += " " + a.get<std::string>();
  const sbtest::Outcome o = sbtest::superblock(args);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  return readBytes(out / "signals.csv");
}

nlohmann::json cases() {
  std::ifstream in(kHashes);
  return nlohmann::json::parse(in);
}

TEST(Determinism, RepeatedRunsAreByteIdentical) {
  const nlohmann::json all = cases();
  for (const auto& [name, c] : all.items()) {
    if (!c.value("repeat", false)) continue;
    const std::string first = runCase(name, c, 1), second = runCase(name, c, 2);
    ASSERT_GT(first.size(), 1000u) << name;
    EXPECT_TRUE(first == second) << name << ": two runs of the same diagram and seed differ";
  }
}

TEST(Determinism, SignalsMatchTheRecordedHashes) {
  nlohmann::json all = cases();
  const bool update = std::getenv("SUPERBLOCK_UPDATE_HASHES") != nullptr;
  for (auto& [name, c] : all.items()) {
    const std::string hash = sha256(runCase(name, c, 0));
    if (update) c["sha256"] = hash;
    else EXPECT_EQ(hash, c.at("sha256").get<std::string>()) << name << " (" << c.at("diagram") << ")";
  }
  if (update) std::ofstream(kHashes) << all.dump(2) << "\n";
}

// A different noise seed must change the noisy run: the hash covers the random streams.
TEST(Determinism, TheNoiseSeedMatters) {
  const nlohmann::json c = cases().at("flagship_noise");
  nlohmann::json other = c;
  other["args"] = {"--set", "noise_seed=2"};
  EXPECT_FALSE(runCase("flagship_noise", c, 3) == runCase("flagship_noise_seed2", other, 3));
}

}  // namespace
