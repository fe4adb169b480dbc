// The fuzz_sweep harness in the normal build (libFuzzer needs clang): every seed of scripts/fuzz.sh
// and the hostile inputs of issue 23 go through LLVMFuzzerTestOneInput, where anything but a
// superblock::Error escaping (another exception, a crash, a sanitizer report) fails the test.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

int feed(const std::string& input) {
  return LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzSweepReplay, SeedsRunThroughTheHarness) {
  const fs::path src = SUPERBLOCK_SOURCE_DIR;
  std::vector<fs::path> seeds = {src / "tests" / "fuzz" / "seeds" / "sweep_grid_mc_resume.txt"};
  for (const fs::path& dir : {src / "tests" / "sweep" / "data", src / "tests" / "data" / "invalid"})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json" && readFile(e.path()).find("superblock-sweep/1") != std::string::npos)
        seeds.push_back(e.path());
  EXPECT_GE(seeds.size(), 20u);
  for (const fs::path& s : seeds) EXPECT_EQ(feed(readFile(s)), 0) << s;
}

TEST(FuzzSweepReplay, HostileSweepsAndResultsAreErrors) {
  const std::string grid_mc = readFile(fs::path(SUPERBLOCK_SOURCE_DIR) / "tests" / "sweep" / "data" / "grid_mc.json");
  const std::string seed = readFile(fs::path(SUPERBLOCK_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "sweep_grid_mc_resume.txt");
  const std::string header = seed.substr(seed.find("\n#results.csv\n") + 14, seed.find('\n', seed.find("case,")) + 1 - (seed.find("\n#results.csv\n") + 14));
  ASSERT_EQ(header.rfind("case,a,sd,seed,status", 0), 0u) << header;
  const std::vector<std::string> inputs = {
      std::string(100000, '[') + std::string(100000, ']'),  // nesting (issue 23 item 3)
      R"({"format": "superblock-sweep/1", "diagram": "x.json", "grid": {"a": [1, 2, 3, 4]},
          "monte_carlo": {"runs": 9223372036854775808, "base_seed": 1}})",  // a case count that wraps
      grid_mc + "\n#results.csv\n" + header + "0,1\n",                      // a row of two fields
      grid_mc + "\n#results.csv\n" + header + "7,-1,0.1,1,complete,,1,1,1,1,1,1,1\n",  // out of sequence
      grid_mc + "\n#results.csv\n" + header.substr(0, 10),                  // a truncated header
      grid_mc + "\n#results.csv\n" + std::string(5000, '"'),                // quoting without end
  };
  for (const std::string& input : inputs) EXPECT_EQ(feed(input), 0) << input.substr(0, 200);
}

}  // namespace
