// writeRun(): signals.csv and run.json read back; jsonHash; determinism; per-block seeds.
#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_blocks.hpp"

using namespace sbtest;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path freshDir(const std::string& name) {
  fs::path d = fs::path(SUPERBLOCK_BINARY_DIR) / "test-output" / "engine" / name;
  fs::remove_all(d);
  return d;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

DiagramBuilder noisy() {
  DiagramBuilder b("noisy");
  b.block("n1", "Noise")
      .block("n2", "Noise")
      .block("x", "Integrator", {{"x0", {1.0}}})
      .block("neg", "Gain", {{"K", {-1.0}}})
      .connect("x.y", "neg.u")
      .connect("neg.y", "x.u")
      .log("n1.y", "a", "noise")
      .log("n2.y", "b", "noise")
      .log("x.y", "x")
      .simulation(0.5, 0.01);
  b.sim().seed = 42;
  return b;
}

TEST(JsonHash, IsSha256OfSortedDump) {
  // sha256 of the bytes {"a":2,"b":[1,"x"]}
  const nlohmann::json doc = nlohmann::json::parse(R"({"b": [1, "x"], "a": 2})");
  EXPECT_EQ(jsonHash(doc), "ff0dbc276228342a8b965009d571339643da1a81e0e29d3182d517184abe2834");
  EXPECT_NE(jsonHash(doc), jsonHash(nlohmann::json::parse(R"({"b": [1, "x"], "a": 3})")));
}

TEST(RunOutput, FilesReadBack) {
  DiagramBuilder b = noisy();
  DiagramNode d = b.build();
  d.resolved["blocks"] = nlohmann::json::array({{{"id", "n1"}}});
  Variable v;
  v.number = Eigen::MatrixXd::Constant(1, 1, 2.5);
  d.variables["K"] = v;
  v.unit = "rad/s";
  d.variables["w"] = v;
  auto m = compile(d, testRegistry());
  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete);
  const fs::path dir = freshDir("files");
  writeRun(dir, d, *m, r, testRegistry(), {"superblock", "run", "test.json"});

  // signals.csv: header, then rows that parse back to exactly the samples.
  const std::vector<std::string> lines = split(slurp(dir / "signals.csv"), '\n');
  ASSERT_EQ(lines.size(), r.rows() + 2);  // header, rows, and the empty string after the last \n
  EXPECT_EQ(lines[0], "time,a,b,x");
  EXPECT_EQ(lines.back(), "");
  for (std::size_t row = 0; row < r.rows(); ++row) {
    const auto fields = split(lines[row + 1], ',');
    ASSERT_EQ(fields.size(), 4u);
    for (std::size_t c = 0; c < 4; ++c) {
      double v = 0;
      std::from_chars(fields[c].data(), fields[c].data() + fields[c].size(), v);
      EXPECT_EQ(v, r.samples[row * 4 + c]) << row << "," << c;
    }
  }
  EXPECT_EQ(lines[1].substr(0, 2), "0,");
  EXPECT_EQ(split(lines[2], ',')[0], "0.01");  // shortest round-trip text

  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(j["format"], "superblock-run/1");
  EXPECT_EQ(j["status"], "complete");
  EXPECT_TRUE(j["error"].is_null());
  EXPECT_EQ(j["diagram"]["file"], "test.json");
  EXPECT_EQ(j["diagram"]["name"], "noisy");
  EXPECT_EQ(j["diagram"]["hash"], jsonHash(d.resolved));
  EXPECT_EQ(j["diagram"]["hash"].get<std::string>().size(), 64u);
  EXPECT_EQ(j["resolved"], d.resolved);
  EXPECT_EQ(j["variables"]["K"], 2.5);
  EXPECT_EQ(j["variables"]["w"], 2.5);
  EXPECT_EQ(j["units"], nlohmann::json({{"w", "rad/s"}}));  // only the variables that declare one
  EXPECT_EQ(j["seed"], 42);
  EXPECT_EQ(j["solver"]["name"], "rk4");
  EXPECT_EQ(j["solver"]["step"], 0.01);
  EXPECT_EQ(j["solver"]["rtol"], 1e-6);
  EXPECT_EQ(j["solver"]["atol"], 1e-9);
  EXPECT_EQ(j["solver"]["log_interval"], 0.01);
  EXPECT_EQ(j["t_final"], 0.5);
  EXPECT_NEAR(j["t_end"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(j["rows"], 51);
  EXPECT_TRUE(j["plugins"].is_array());
  EXPECT_EQ(j["engine_version"], kEngineVersion);
  EXPECT_EQ(j["command_line"], nlohmann::json({"superblock", "run", "test.json"}));
  EXPECT_TRUE(j["metrics"].is_object());
  EXPECT_GE(j["wall_time_s"].get<double>(), 0.0);
  EXPECT_EQ(j.dump(2) + "\n", slurp(dir / "run.json"));  // pretty, 2 spaces

  // With the loader's resolved variables present, those are written as they are; the units of
  // those written {"value", "unit"} apart.
  d.resolved["variables"] = {{"K", nlohmann::json::array({nlohmann::json::array({1, 2})})},
                             {"T", {{"value", 0.01}, {"unit", "s"}}}};
  writeRun(dir, d, *m, r, testRegistry());
  const nlohmann::json j2 = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(j2["variables"]["K"], nlohmann::json::parse("[[1, 2]]"));
  EXPECT_EQ(j2["variables"]["T"], 0.01);
  EXPECT_EQ(j2["units"], nlohmann::json({{"T", "s"}}));
  EXPECT_EQ(j2["resolved"]["variables"]["T"]["unit"], "s");
  EXPECT_EQ(j2["diagram"]["hash"], jsonHash(d.resolved));
  EXPECT_NE(j2["diagram"]["hash"], j["diagram"]["hash"]);
}

TEST(RunOutput, IncompleteRunRecordsTheError) {
  DiagramBuilder b;
  b.block("bad", "Poison", {{"at", {0.3}}}).log("bad.y", "v").simulation(1.0, 0.1);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  RunResult r = simulate(*m);
  const fs::path dir = freshDir("incomplete");
  writeRun(dir, d, *m, r, testRegistry());
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(j["status"], "incomplete");
  EXPECT_EQ(j["error"]["code"], "numerical");
  EXPECT_EQ(j["error"]["block_path"], "bad");
  EXPECT_NEAR(j["error"]["time"].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(j["rows"], 3);
  EXPECT_EQ(split(slurp(dir / "signals.csv"), '\n').size(), 5u);  // header + 3 rows + ""
}

TEST(RunOutput, TwoRunsAreByteIdentical) {
  std::string csv[2];
  for (int k = 0; k < 2; ++k) {
    DiagramNode d = noisy().build();
    auto m = compile(d, testRegistry());
    RunResult r = simulate(*m);
    const fs::path dir = freshDir("det" + std::to_string(k));
    writeRun(dir, d, *m, r, testRegistry());
    csv[k] = slurp(dir / "signals.csv");
  }
  EXPECT_FALSE(csv[0].empty());
  EXPECT_EQ(csv[0], csv[1]);
}

TEST(RunOutput, SeedsArePerBlockAndFromThePath) {
  DiagramNode d = noisy().build();
  auto m = compile(d, testRegistry());
  auto fnv = [](const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    return h;
  };
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  EXPECT_EQ(m->blocks()[m->findBlock("n1")].seed, mix(42 ^ fnv("n1")));
  EXPECT_EQ(m->blocks()[m->findBlock("n2")].seed, mix(42 ^ fnv("n2")));
  RunResult r = simulate(*m);
  EXPECT_NE(column(r, "a"), column(r, "b"));  // independent streams
  EXPECT_EQ(r.groups, (std::vector<std::string>{"", "noise", "noise", ""}));
}

TEST(RunOutput, UnwritableFolderIsIoError) {
  DiagramNode d = noisy().build();
  auto m = compile(d, testRegistry());
  RunResult r = simulate(*m);
  const fs::path file = freshDir("blocker");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "x";
  try {
    writeRun(file / "sub", d, *m, r, testRegistry());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
  }
}

}  // namespace
