// Issue 23, the holes a hostile user of a shared machine can use (docs/reliability.md, "Trust
// model"), each reproduced through the CLI: outputs written through planted symbolic links and
// into folders others own or can write (item 1), plugins loaded from the working folder when the
// executable's path is unknown (item 2), files that are not files (item 9), DOT labels that end
// in a backslash or are keywords (item 10), and --resume keeping forged rows (item 11).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_helpers.hpp"
#include "superblock/host/output_files.hpp"
#include "superblock/sdk/error.hpp"

namespace fs = std::filesystem;
using sbtest::Outcome;
using sbtest::scratchDir;

namespace {

constexpr uid_t kNobody = 65534;

Outcome sb(const std::string& args) { return sbtest::superblock(args); }

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

bool isLink(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

// "Another user": root hands a file or folder to nobody (uid 65534).
bool canActAsAnotherUser() { return ::geteuid() == 0; }

const char* kDiagram = R"({"format": "superblock/1", "name": "lag",
  "simulation": {"t_final": 0.5, "step": 0.1},
  "blocks": [{"id": "c", "type": "Constant", "params": {"value": 2}},
             {"id": "g", "type": "Gain", "params": {"K": 3}}],
  "connections": [["c.y", "g.u"]], "log": ["g.y"]})";

std::string sweepFile(const std::string& name) {
  return (fs::path(SUPERBLOCK_SOURCE_DIR) / "tests" / "sweep" / "data" / name).string();
}

std::string leftovers(const fs::path& dir) {
  std::string out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".tmp") out += e.path().filename().string() + " ";
  return out;
}

// ------------------------------------------------------------------ 1: outputs

TEST(SharedMachine, AnOutputFileReplacesItsTargetOnlyOnCommit) {
  using superblock::output::OutputFile;
  const fs::path dir = scratchDir("shared_output_file");
  write(dir / "victim", "keep\n");
  fs::create_symlink(dir / "victim", dir / "out.txt");
  {
    OutputFile out(dir / "out.txt");
    out.write("half");
    EXPECT_EQ(out.path().parent_path(), dir);
    EXPECT_EQ(out.path().extension(), ".tmp");
  }  // destroyed before commit(): the target as it was, no temporary file left
  EXPECT_TRUE(isLink(dir / "out.txt"));
  EXPECT_EQ(leftovers(dir), "");
  {
    OutputFile out(dir / "out.txt");
    out.write("first ");
    out.commit();
    out.write("second\n");  // after commit() the file in place grows (results.csv)
  }
  EXPECT_FALSE(isLink(dir / "out.txt"));
  EXPECT_EQ(readFile(dir / "out.txt"), "first second\n");
  EXPECT_EQ(readFile(dir / "victim"), "keep\n");
  // A file rewritten in place keeps its mode.
  fs::permissions(dir / "out.txt", fs::perms::owner_read | fs::perms::owner_write);
  superblock::output::writeFileReplacing(dir / "out.txt", "again\n");
  EXPECT_EQ(readFile(dir / "out.txt"), "again\n");
  EXPECT_EQ(fs::status(dir / "out.txt").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  // A folder that cannot be written: Error(Io) naming the target.
  try {
    OutputFile out(dir / "no_such_folder" / "x.txt");
    ADD_FAILURE() << "no error";
  } catch (const superblock::Error& e) {
    EXPECT_EQ(e.code(), superblock::ErrorCode::Io);
    EXPECT_NE(e.message().find("no_such_folder/x.txt"), std::string::npos) << e.message();
  }
}

TEST(SharedMachine, RunReplacesPlantedLinksInsteadOfWritingThroughThem) {
  const fs::path dir = scratchDir("shared_run_links");
  write(dir / "d.json", kDiagram);
  write(dir / "victim_a", "keep a\n");
  write(dir / "victim_b", "keep b\n");
  fs::create_directories(dir / "out");
  fs::create_symlink(dir / "victim_a", dir / "out" / "signals.csv");
  fs::create_symlink(dir / "victim_b", dir / "out" / "run.json");
  const Outcome o = sb("run " + (dir / "d.json").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(readFile(dir / "victim_a"), "keep a\n");
  EXPECT_EQ(readFile(dir / "victim_b"), "keep b\n");
  EXPECT_FALSE(isLink(dir / "out" / "signals.csv"));
  EXPECT_FALSE(isLink(dir / "out" / "run.json"));
  // 0.5 s at 0.1: six rows of g.y = 3 * 2.
  const sbtest::Csv csv = sbtest::readCsv(dir / "out" / "signals.csv");
  ASSERT_EQ(csv.rows.size(), 6u);
  EXPECT_EQ(csv.rows.back().at(1), 6.0);
  EXPECT_EQ(sbtest::readJson(dir / "out" / "run.json")["rows"], 6);
  EXPECT_EQ(leftovers(dir / "out"), "");

  // The MAT file goes the same way (libmatio opens the new temporary file by name).
  fs::create_symlink(dir / "victim_a", dir / "out" / "signals.mat");
  const Outcome m = sb("run " + (dir / "d.json").string() + " --format mat --out " + (dir / "out").string());
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(readFile(dir / "victim_a"), "keep a\n");
  EXPECT_FALSE(isLink(dir / "out" / "signals.mat"));
  EXPECT_EQ(readFile(dir / "out" / "signals.mat").substr(0, 6), "MATLAB");
  EXPECT_EQ(leftovers(dir / "out"), "");
}

TEST(SharedMachine, SweepReplacesPlantedLinks) {
  const fs::path dir = scratchDir("shared_sweep_links");
  write(dir / "victim", "keep\n");
  fs::create_directories(dir / "out");
  fs::create_symlink(dir / "victim", dir / "out" / "results.csv");
  fs::create_symlink(dir / "victim", dir / "out" / "manifest.json");
  const Outcome o = sb("sweep " + sweepFile("grid_only.json") + " --quiet --out " + (dir / "out").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(readFile(dir / "victim"), "keep\n");
  EXPECT_FALSE(isLink(dir / "out" / "results.csv"));
  EXPECT_FALSE(isLink(dir / "out" / "manifest.json"));
  const std::string results = readFile(dir / "out" / "results.csv");
  EXPECT_EQ(std::count(results.begin(), results.end(), '\n'), 4) << results;  // header + 3 cases
  EXPECT_EQ(sbtest::readJson(dir / "out" / "manifest.json")["cases"], 3);
  EXPECT_EQ(leftovers(dir / "out"), "");
}

TEST(SharedMachine, DrawSchemaAndFmtReplacePlantedLinks) {
  const fs::path dir = scratchDir("shared_text_links");
  write(dir / "d.json", kDiagram);
  write(dir / "victim", "keep\n");
  fs::create_symlink(dir / "victim", dir / "drawn.dot");
  fs::create_symlink(dir / "victim", dir / "schema.json");
  ASSERT_EQ(sb("draw " + (dir / "d.json").string() + " --out " + (dir / "drawn.dot").string()).exit_code, 0);
  ASSERT_EQ(sb("schema --out " + (dir / "schema.json").string()).exit_code, 0);
  EXPECT_EQ(readFile(dir / "victim"), "keep\n");
  EXPECT_EQ(readFile(dir / "drawn.dot").substr(0, 7), "digraph");
  EXPECT_TRUE(sbtest::readJson(dir / "schema.json").is_object());
  // fmt --in-place of a linked diagram: the link becomes the formatted file, its target stays.
  write(dir / "victim.json", kDiagram);
  fs::create_symlink(dir / "victim.json", dir / "linked.json");
  const Outcome f = sb("fmt --in-place " + (dir / "linked.json").string());
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_EQ(readFile(dir / "victim.json"), kDiagram);
  EXPECT_FALSE(isLink(dir / "linked.json"));
  EXPECT_NE(readFile(dir / "linked.json"), kDiagram);
  EXPECT_EQ(leftovers(dir), "");
}

TEST(SharedMachine, AnOutputFolderOthersCanWriteIsRefused) {
  const fs::path dir = scratchDir("shared_writable");
  write(dir / "d.json", kDiagram);
  fs::create_directories(dir / "open");
  fs::permissions(dir / "open", fs::perms::all);
  for (const std::string command : {"run " + (dir / "d.json").string(), "sweep " + sweepFile("grid_only.json") + " --quiet"}) {
    const Outcome o = sb(command + " --out " + (dir / "open").string());
    EXPECT_EQ(o.exit_code, 2) << o.output;
    EXPECT_NE(o.output.find((dir / "open").string()), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("can be written by its group or others (mode 0777)"), std::string::npos) << o.output;
  }
  EXPECT_TRUE(fs::is_empty(dir / "open"));
}

TEST(SharedMachine, AnOutputFolderOfAnotherUserIsRefused) {
  if (!canActAsAnotherUser()) GTEST_SKIP() << "needs root, to hand a folder to uid 65534";
  const fs::path dir = scratchDir("shared_other_owner");
  write(dir / "d.json", kDiagram);
  fs::create_directories(dir / "theirs");
  ASSERT_EQ(::chown((dir / "theirs").c_str(), kNobody, kNobody), 0);
  for (const std::string command : {"run " + (dir / "d.json").string(), "sweep " + sweepFile("grid_only.json") + " --quiet"}) {
    const Outcome o = sb(command + " --out " + (dir / "theirs").string());
    EXPECT_EQ(o.exit_code, 2) << o.output;
    EXPECT_NE(o.output.find("is owned by uid 65534, not by this user (uid 0)"), std::string::npos) << o.output;
  }
  EXPECT_TRUE(fs::is_empty(dir / "theirs"));
  // Another user's link to this user's own folder: refused too (it would choose where outputs go).
  fs::create_directories(dir / "mine");
  fs::create_symlink(dir / "mine", dir / "link");
  ASSERT_EQ(::lchown((dir / "link").c_str(), kNobody, kNobody), 0);
  const Outcome l = sb("run " + (dir / "d.json").string() + " --out " + (dir / "link").string());
  EXPECT_EQ(l.exit_code, 2) << l.output;
  EXPECT_NE(l.output.find("is a symbolic link owned by uid 65534"), std::string::npos) << l.output;
  EXPECT_TRUE(fs::is_empty(dir / "mine"));
  // This user's own link is followed.
  fs::create_symlink(dir / "mine", dir / "own_link");
  const Outcome ok = sb("run " + (dir / "d.json").string() + " --out " + (dir / "own_link").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(dir / "mine" / "signals.csv"));
}

// ------------------------------------------------------------------ 2: plugins

TEST(SharedMachine, NoPluginsFromTheWorkingFolderWhenTheExecutablePathIsUnknown) {
  // A plugin planted at $PWD/../lib/superblock/plugins, and superblock run where /proc/self/exe
  // cannot be read (a private mount namespace with an empty /proc).
  const fs::path dir = scratchDir("shared_plugins_pwd");
  fs::create_directories(dir / "bin");
  fs::create_directories(dir / "lib" / "superblock" / "plugins");
  fs::copy_file(fs::path(SUPERBLOCK_PLUGIN_DIR) / "libsuperblock_std.so",
                dir / "lib" / "superblock" / "plugins" / "libsuperblock_std.so");
  const fs::path log = dir / "blocks.txt";
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizers read their options and LeakSanitizer its threads from /proc, hidden here.
  GTEST_SKIP() << "under AddressSanitizer: LeakSanitizer cannot run without /proc (the default build runs this test)";
#endif
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (::unshare(CLONE_NEWNS) != 0 || ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("none", "/proc", "tmpfs", 0, nullptr) != 0)
      ::_exit(77);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::chdir((dir / "bin").c_str()) != 0) ::_exit(78);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execl(SUPERBLOCK_CLI, SUPERBLOCK_CLI, "blocks", static_cast<char*>(nullptr));
    ::_exit(79);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "no private mount namespace here (needs CAP_SYS_ADMIN)";
  ASSERT_EQ(WEXITSTATUS(status), 0) << readFile(log);
  const std::string out = readFile(log);
  EXPECT_NE(out.find("SuperBlock"), std::string::npos) << out;  // the core's own types
  EXPECT_EQ(out.find("Gain"), std::string::npos) << "the planted plugin was loaded:\n" << out;
  EXPECT_NE(out.find("no default plugins are loaded"), std::string::npos) << out;
}

// ------------------------------------------------------------------ 9: files that are not files

std::string tableDiagram(const fs::path& file) {
  return R"({"format": "superblock/1", "simulation": {"t_final": 1, "step": 0.5},
    "blocks": [{"id": "t", "type": "Table", "params": {"file": ")" + file.string() + R"("}}],
    "connections": [], "log": ["t.y"]})";
}

TEST(SharedMachine, AFifoIsRefusedNotWaitedOn) {
  const fs::path dir = scratchDir("shared_fifo");
  ASSERT_EQ(::mkfifo((dir / "pipe.csv").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir / "pipe.json").c_str(), 0600), 0);
  write(dir / "table.json", tableDiagram(dir / "pipe.csv"));
  write(dir / "sub.json", R"({"format": "superblock/1", "simulation": {"t_final": 1, "step": 0.5},
    "blocks": [{"id": "s", "type": "SuperBlock", "diagram": "pipe.json"}], "connections": []})");
  // Bounded: a reader waiting for a writer would be killed after 20 s (exit 124).
  const Outcome t = sbtest::shell("timeout 20 " + std::string(SUPERBLOCK_CLI) + " check " + (dir / "table.json").string());
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_NE(t.output.find("/blocks/0/params/file"), std::string::npos) << t.output;
  EXPECT_NE(t.output.find("is a FIFO, not a regular file"), std::string::npos) << t.output;
  const Outcome s = sbtest::shell("timeout 20 " + std::string(SUPERBLOCK_CLI) + " check " + (dir / "sub.json").string());
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("/blocks/0/diagram"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("is a FIFO, not a regular file"), std::string::npos) << s.output;
}

TEST(SharedMachine, FilesAboveTheSizeLimitsAreRefusedUnread) {
  // Sparse files: their size costs no disk, and nothing of them is read.
  const fs::path dir = scratchDir("shared_big");
  for (const auto& [name, size] : {std::pair{"big.csv", (std::uintmax_t{1} << 30) + 1},
                                  std::pair{"big.json", (std::uintmax_t{64} << 20) + 1}}) {
    write(dir / name, "");
    fs::resize_file(dir / name, size);
  }
  write(dir / "table.json", tableDiagram(dir / "big.csv"));
  const Outcome t = sb("check " + (dir / "table.json").string());
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_NE(t.output.find("is 1073741825 bytes, above the limit of 1073741824 bytes"), std::string::npos) << t.output;
  const Outcome d = sb("check " + (dir / "big.json").string());
  EXPECT_EQ(d.exit_code, 2) << d.output;
  EXPECT_NE(d.output.find("is 67108865 bytes, above the limit of 67108864 bytes"), std::string::npos) << d.output;
}

TEST(SharedMachine, ATableErrorQuotesNoLineOfTheFile) {
  const fs::path dir = scratchDir("shared_quote");
  write(dir / "secret.txt", "user:x:1000:1000::/home/user:/bin/sh\nroot:SECRET-HASH-VALUE:0:0\n");
  write(dir / "table.json", tableDiagram(dir / "secret.txt"));
  const Outcome o = sb("check " + (dir / "table.json").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("secret.txt': line 2: field 1 is not a number"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("SECRET"), std::string::npos) << o.output;
  // A sub-diagram that is not JSON: located by line and column, its text not quoted.
  write(dir / "sub.json", R"({"format": "superblock/1", "simulation": {"t_final": 1, "step": 0.5},
    "blocks": [{"id": "s", "type": "SuperBlock", "diagram": "secret.txt"}], "connections": []})");
  const Outcome s = sb("check " + (dir / "sub.json").string());
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("line 1, column 1"), std::string::npos) << s.output;
  EXPECT_EQ(s.output.find("user:"), std::string::npos) << s.output;
}

// ------------------------------------------------------------------ 10: DOT

TEST(SharedMachine, DotLabelsAreEscapedCompletely) {
  const fs::path dir = scratchDir("shared_dot");
  // A name ending in a backslash, with a quote; block ids that are DOT keywords.
  write(dir / "d.json", R"({"format": "superblock/1", "name": "x\"y\\",
    "simulation": {"t_final": 1, "step": 0.5},
    "blocks": [{"id": "node", "type": "Inport", "params": {"width": 1}}, {"id": "Graph", "type": "Outport"},
               {"id": "s", "type": "SuperBlock", "diagram": {"format": "superblock/1", "blocks": [
                  {"id": "node", "type": "Inport"}, {"id": "edge", "type": "Outport"}],
                  "connections": [["node.y", "edge.u"]]}}],
    "connections": [["node.y", "s.node"], ["s.edge", "Graph.u"]]})");
  const Outcome o = sb("draw " + (dir / "d.json").string() + " --out " + (dir / "d.dot").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string dot = readFile(dir / "d.dot");
  EXPECT_NE(dot.find(R"(label="x\"y\\")"), std::string::npos) << dot;
  EXPECT_NE(dot.find(R"(label="node")"), std::string::npos) << dot;
  EXPECT_NE(dot.find(R"(label="Graph")"), std::string::npos) << dot;
  EXPECT_EQ(dot.find("label=node"), std::string::npos) << dot;
  if (sbtest::shell("command -v dot").exit_code != 0) GTEST_SKIP() << "Graphviz dot not installed: DOT text checked only";
  const Outcome svg = sbtest::shell("dot -Tsvg " + (dir / "d.dot").string() + " -o " + (dir / "d.svg").string());
  EXPECT_EQ(svg.exit_code, 0) << svg.output;
  // The title as Graphviz read it: the backslash and the quote are text.
  EXPECT_NE(readFile(dir / "d.svg").find("x&quot;y\\"), std::string::npos);
}

// ------------------------------------------------------------------ 11: --resume

struct Resumed {
  fs::path dir;
  std::string results;
};

Resumed finishedSweep(const std::string& name) {
  Resumed r{scratchDir(name), ""};
  const Outcome o = sb("sweep " + sweepFile("grid_only.json") + " --quiet --out " + r.dir.string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  r.results = readFile(r.dir / "results.csv");
  return r;
}

Outcome resume(const Resumed& r) {
  return sb("sweep " + sweepFile("grid_only.json") + " --quiet --resume --out " + r.dir.string());
}

TEST(SharedMachine, ResumeRefusesForgedRows) {
  // grid_only: a in [-1, -2, -3], the diagram's seed 5. Case 1's row says a = -7 instead.
  Resumed r = finishedSweep("shared_resume_forged");
  std::string forged = r.results;
  const std::size_t at = forged.find("\n1,-2,");
  ASSERT_NE(at, std::string::npos) << forged;
  forged.replace(at, 6, "\n1,-7,");
  write(r.dir / "results.csv", forged);
  Outcome o = resume(r);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("results.csv line 3: column 'a' of case 1 is not -2 as the sweep gives it"), std::string::npos)
      << o.output;
  // The seed.
  forged = r.results;
  forged.replace(forged.find("\n1,-2,5,"), 8, "\n1,-2,6,");
  write(r.dir / "results.csv", forged);
  o = resume(r);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("column 'seed' of case 1 is not 5"), std::string::npos) << o.output;
  // A status that no run writes.
  forged = r.results;
  forged.replace(forged.find("\n1,-2,5,complete,"), 17, "\n1,-2,5,finished,");
  write(r.dir / "results.csv", forged);
  o = resume(r);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("the status of case 1 is not complete, incomplete or error"), std::string::npos) << o.output;
  // The untouched file resumes to itself.
  write(r.dir / "results.csv", r.results);
  o = resume(r);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(readFile(r.dir / "results.csv"), r.results);
}

TEST(SharedMachine, ResumeRefusesMoreRowsThanCases) {
  Resumed r = finishedSweep("shared_resume_extra");
  const std::size_t last = r.results.rfind("\n2,");
  ASSERT_NE(last, std::string::npos);
  std::string extra = r.results.substr(last + 1);
  extra.replace(0, 1, "3");
  write(r.dir / "results.csv", r.results + extra);
  const Outcome o = resume(r);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("results.csv line 5: more rows than the sweep's 3 cases"), std::string::npos) << o.output;
}

TEST(SharedMachine, ResumeRequiresTheManifest) {
  Resumed r = finishedSweep("shared_resume_manifest");
  fs::remove(r.dir / "manifest.json");
  const Outcome o = resume(r);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("manifest.json is missing"), std::string::npos) << o.output;
  EXPECT_EQ(readFile(r.dir / "results.csv"), r.results) << "left as it was";
}

}  // namespace
