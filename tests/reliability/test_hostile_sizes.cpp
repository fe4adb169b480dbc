// Small hostile inputs that asked for unbounded stack, memory or time (issue 23, items 3, 4, 5, 7):
// each is built here, run through the CLI under a time limit (and, outside the sanitizers, an
// address-space limit), and must end in exit 2 with a located message naming the limit
// (core/include/superblock/host/limits.hpp). On main each crashed, ran out of memory, took
// minutes, or was silently accepted.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "cli_helpers.hpp"
#include "superblock/host/limits.hpp"

namespace fs = std::filesystem;
using superblock::limits::kMaxBlocks;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

struct Bounded {
  sbtest::Outcome out;
  double seconds = 0.0;
};

// The CLI with `args`, killed after 60 s; outside ASan (which reserves terabytes of address space)
// limited to 3 GB of address space, so that a regression fails here instead of taking the machine.
Bounded run(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  const std::string limit = kAsan ? "" : "ulimit -v 3145728; ";
  Bounded b;
  b.out = sbtest::shell(limit + "exec timeout -s KILL 60 " + std::string(SUPERBLOCK_CLI) + " " + args);
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return b;
}

// Exit 2 (invalid input), every piece of `expected` in the message, no internal error.
void expectRefused(const Bounded& b, const std::vector<std::string>& expected) {
  EXPECT_EQ(b.out.exit_code, 2) << b.out.output.substr(0, 2000);
  EXPECT_EQ(b.out.output.find("internal error"), std::string::npos) << b.out.output.substr(0, 2000);
  for (const std::string& e : expected) EXPECT_NE(b.out.output.find(e), std::string::npos) << "missing '" << e << "' in:\n" << b.out.output.substr(0, 2000);
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::string diagram(const std::string& variables, const std::string& blocks, const std::string& connections) {
  return R"({"format": "superblock/1", "variables": {)" + variables + R"(}, "blocks": [)" + blocks +
         R"(], "connections": [)" + connections + "]}";
}

// ---- item 3: nesting ----

// 50,000 nested arrays in a variable (100 kB): SIGSEGV in the JSON copy on main.
TEST(HostileSizes, DeeplyNestedArrayIsRefusedByTheParser) {
  const fs::path dir = sbtest::scratchDir("HostileSizes.DeepArray");
  const fs::path file = dir / "deep_array.json";
  std::string value(50000, '[');
  value += "1" + std::string(50000, ']');
  sbtest::writeText(file, diagram(R"("x": )" + value, R"({"id": "c", "type": "Constant", "params": {"value": 1}})", ""));
  for (const char* command : {"check", "fmt"}) {
    SCOPED_TRACE(command);
    const Bounded b = run(std::string(command) + " " + q(file));
    // The pointer of the array at level 257: the root, "variables" and x are levels 1 to 3.
    std::string pointer = "/variables/x";
    for (int level = 4; level <= superblock::limits::kMaxJsonDepth + 1; ++level) pointer += "/0";
    expectRefused(b, {"deep_array.json", pointer + ":", "JSON nested deeper than 256 levels",
                      "is at level 257"});
  }
}

// 4,000 nested inline superblocks: 5 s to parse on main (and 2.2 GB for fmt of 2,000).
TEST(HostileSizes, DeeplyNestedInlineSuperblocksAreRefused) {
  const fs::path file = sbtest::scratchDir("HostileSizes.DeepInline") / "deep_inline.json";
  std::string inner = R"({"format": "superblock/1", "blocks": [{"id": "c", "type": "Constant", "params": {"value": 1}}]})";
  for (int level = 0; level < 4000; ++level)
    inner = R"({"format": "superblock/1", "blocks": [{"id": "s", "type": "SuperBlock", "diagram": )" + inner + "}]}";
  sbtest::writeText(file, inner);
  for (const char* command : {"check", "fmt"}) {
    SCOPED_TRACE(command);
    const Bounded b = run(std::string(command) + " " + q(file));
    expectRefused(b, {"deep_inline.json", "/blocks/0/diagram/blocks/0/diagram/", "JSON nested deeper than 256 levels"});
    EXPECT_LT(b.seconds, 10.0);
  }
}

// 120 files, each a SuperBlock of the next: refused at level 101, not a recursion 120 deep.
TEST(HostileSizes, SuperblocksNestedAcrossFilesStopAtTheLimit) {
  const fs::path dir = sbtest::scratchDir("HostileSizes.DeepFiles");
  const int files = 120;
  for (int i = 0; i < files; ++i) {
    const std::string block = i + 1 < files
                                  ? R"({"id": "s", "type": "SuperBlock", "diagram": "level)" + std::to_string(i + 1) + R"(.json"})"
                                  : R"({"id": "c", "type": "Constant", "params": {"value": 1}})";
    sbtest::writeText(dir / ("level" + std::to_string(i) + ".json"), diagram("", block, ""));
  }
  const Bounded b = run("check " + q(dir / "level0.json"));
  expectRefused(b, {"level100.json", "/blocks/0", "SuperBlock 's' is nested 101 levels deep",
                    "at most 100 levels of SuperBlocks"});
}

// ---- item 4: fan-out ----

// Seven small files, each ten SuperBlocks of the next: 10^7 blocks once flattened; 3.1 GB and
// over a minute on main. Refused when the count passes kMaxBlocks (the first use of f3 holds
// 111,111), each file parsed once.
TEST(HostileSizes, SuperblockFanOutIsCappedAtTheBlockLimit) {
  const fs::path dir = sbtest::scratchDir("HostileSizes.FanOut");
  for (int level = 1; level <= 7; ++level) {
    std::string blocks;
    for (int k = 0; k < 10; ++k) {
      blocks += (k ? ", " : "");
      blocks += level < 7 ? R"({"id": "s)" + std::to_string(k) + R"(", "type": "SuperBlock", "diagram": "f)" +
                                std::to_string(level + 1) + R"(.json"})"
                          : R"({"id": "c)" + std::to_string(k) + R"(", "type": "Constant", "params": {"value": 1}})";
    }
    sbtest::writeText(dir / ("f" + std::to_string(level) + ".json"), diagram("", blocks, ""));
  }
  const Bounded b = run("check " + q(dir / "f1.json"));
  expectRefused(b, {"f7.json", "/blocks/", "block 's0/s0/", "the diagram has more than 100000 blocks"});
  EXPECT_LT(b.seconds, 30.0);
  static_assert(kMaxBlocks == 100'000);
}

// ---- item 5: widths ----

std::string inportDiagram(const std::string& width) {
  return diagram("", R"({"id": "u", "type": "Inport", "params": {"width": )" + width + R"(}}, {"id": "y", "type": "Outport"})",
                 R"(["u.y", "y.u"])");
}

TEST(HostileSizes, WidthsAboveTheLimitAreRefused) {
  const fs::path dir = sbtest::scratchDir("HostileSizes.Widths");
  // 1e7: 2.9 GB on main; 1e8: "internal error: std::bad_alloc"; 2^32 + 1: silently width 1.
  for (const char* width : {"10000000", "100000000", "1000001"}) {
    SCOPED_TRACE(width);
    const fs::path file = dir / "wide.json";
    sbtest::writeText(file, inportDiagram(width));
    expectRefused(run("check " + q(file)), {"wide.json", "/blocks/0/params/width",
                                            "width " + std::string(width) + " is above the limit of 1000000"});
  }
  const fs::path file = dir / "not_int.json";
  sbtest::writeText(file, inportDiagram("4294967297"));
  expectRefused(run("check " + q(file)), {"not_int.json", "/blocks/0/params/width", "4294967297"});
  // The limit itself is a width that works.
  sbtest::writeText(dir / "at_limit.json", inportDiagram("1000000"));
  const Bounded ok = run("check " + q(dir / "at_limit.json"));
  EXPECT_EQ(ok.out.exit_code, 0) << ok.out.output;
}

// Block parameters that make widths: no narrowing of the user's number, no int overflow of a sum.
TEST(HostileSizes, WidthParametersAreNotNarrowed) {
  const fs::path dir = sbtest::scratchDir("HostileSizes.WidthParams");
  struct Case {
    std::string name, blocks, connections;
    std::vector<std::string> expected;
  };
  std::string many;  // 2,200 widths of 10^6: 2.2e9 elements, more than an int holds
  for (int i = 0; i < 2200; ++i) many += (i ? ", " : "") + std::string("1000000");
  const std::vector<Case> cases = {
      {"mux_not_int", R"({"id": "m", "type": "Mux", "params": {"widths": [4294967297]}}, {"id": "t", "type": "Terminator"})",
       R"(["m.y", "t.u"])", {"/blocks/0/params/widths", "widths[0] is 4294967297, above the limit of 1000000"}},
      {"demux_sum", R"({"id": "k", "type": "Constant", "params": {"value": 1}}, {"id": "d", "type": "Demux", "params": {"widths": [)" + many + R"(]}})",
       R"(["k.y", "d.u"])", {"block 'd'", "the widths of y1..yn add up to 2200000000, above the limit of 1000000"}},
      {"matrix_rows", R"({"id": "k", "type": "Constant", "params": {"value": 1}}, {"id": "mm", "type": "MatrixMultiply", "params": {"rows": 4294967297}}, {"id": "t", "type": "Terminator"})",
       R"(["k.y", "mm.u1"], ["k.y", "mm.u2"], ["mm.y", "t.u"])", {"/blocks/1/params/rows", "rows is 4294967297, above the limit of 1000000"}},
      {"merge_inputs", R"({"id": "m", "type": "Merge", "params": {"inputs": 1000000000}}, {"id": "t", "type": "Terminator"})",
       R"(["m.y", "t.u"])", {"/blocks/0/params/inputs", "inputs is 1000000000, above the limit of 100000"}},
      {"switch_inputs", R"({"id": "m", "type": "MultiportSwitch", "params": {"inputs": 1000000000}}, {"id": "t", "type": "Terminator"})",
       R"(["m.y", "t.u"])", {"block 'm'", "1000000000 ports u1..u1000000000, above the limit of 100000"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path file = dir / (c.name + ".json");
    sbtest::writeText(file, diagram("", c.blocks, c.connections));
    std::vector<std::string> expected = c.expected;
    expected.push_back(c.name + ".json");
    expectRefused(run("check " + q(file)), expected);
  }
}

// ---- item 7: periods and the linearization frame ----

std::string delayDiagram(const std::string& sample_time) {
  return R"({"format": "superblock/1", "simulation": {"t_final": 1, "step": 0.001}, "blocks": [)"
         R"({"id": "u", "type": "Inport", "params": {"width": 1}}, )"
         R"({"id": "z", "type": "UnitDelay", "sample_time": )" + sample_time + R"(}, )"
         R"({"id": "y", "type": "Outport"}], "connections": [["u.y", "z.u"], ["z.y", "y.u"]]})";
}

TEST(HostileSizes, PeriodRatioIsCapped) {
  const fs::path dir = sbtest::scratchDir("HostileSizes.Periods");
  // 1e12 ticks per perturbation for linearize on main (killed at 20 s); 1e20 s: 1e23 ticks, an
  // undefined int64 conversion.
  for (const char* st : {"1e9", "1e20"}) {
    SCOPED_TRACE(st);
    const fs::path file = dir / "slow_delay.json";
    sbtest::writeText(file, delayDiagram(st));
    for (const char* command : {"check", "linearize"}) {
      SCOPED_TRACE(command);
      const Bounded b = run(std::string(command) + " " + q(file));
      expectRefused(b, {"slow_delay.json", "/blocks/1/sample_time", "above the limit of 10000000 base steps"});
      EXPECT_LT(b.seconds, 10.0);
    }
  }
  // 10^7 base steps is the limit: a period of 10^4 s at a step of 1 ms is accepted.
  sbtest::writeText(dir / "at_limit.json", delayDiagram("1e4"));
  const Bounded ok = run("check " + q(dir / "at_limit.json"));
  EXPECT_EQ(ok.out.exit_code, 0) << ok.out.output;
}

TEST(HostileSizes, LinearizationOperatingPointIsCapped) {
  const fs::path file = sbtest::scratchDir("HostileSizes.LinearizeAt") / "delay.json";
  sbtest::writeText(file, delayDiagram("0.01"));
  // --at 1e9 s is 1e12 base steps, simulated again for every perturbation.
  const Bounded b = run("linearize " + q(file) + " --at 1e9");
  EXPECT_EQ(b.out.exit_code, 2) << b.out.output;
  EXPECT_NE(b.out.output.find("--at 1000000000 s is 1e+12 base steps"), std::string::npos) << b.out.output;
  EXPECT_NE(b.out.output.find("above the limit of 10000000"), std::string::npos) << b.out.output;
  EXPECT_LT(b.seconds, 10.0);
}

}  // namespace
