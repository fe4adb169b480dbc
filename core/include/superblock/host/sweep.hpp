// Batch runs: a sweep file (format superblock-sweep/1, docs/sweeps.md) names a diagram, a
// cartesian grid of variables and/or a Monte Carlo part, and what to collect from each run. This
// header expands a sweep into numbered cases and runs one case into one row of results.csv; the
// thread pool, the MPI ranks and the progress display live in the runner (superblock sweep).
//
// Reproducible by construction: case k's variables and run seed are functions of the sweep file
// and k alone, and its row is formatted from its own run only, so results.csv does not depend on
// the number of threads or ranks or on the order in which cases finish.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/sdk/error.hpp"
#include "superblock/host/output_files.hpp"
#include "superblock/host/signal_files.hpp"

namespace superblock {

class Registry;

namespace sweep {

inline constexpr const char* kFormat = "superblock-sweep/1";

// A variable drawn per Monte Carlo run.
struct Draw {
  enum class Kind { Uniform, Normal } kind = Kind::Uniform;
  double a = 0.0, b = 0.0;  // uniform: [a, b]; normal: mean a, standard deviation b
};

struct SweepVariable {
  std::string name;
  std::vector<nlohmann::json> values;  // grid: numbers or strings, as written
  Draw draw;                           // monte_carlo
  std::string pointer;                 // where it is written in the sweep file
};

struct SweepSpec {
  std::filesystem::path file;     // the sweep file as given
  std::string name, description;
  std::filesystem::path diagram;  // resolved against the sweep file's folder
  std::vector<std::pair<std::string, nlohmann::json>> set;  // the same for every case
  std::optional<double> t_final;
  std::vector<SweepVariable> grid;  // first written varies slowest
  bool monte_carlo = false;
  std::size_t runs = 1;             // Monte Carlo runs per grid point (1 without monte_carlo)
  std::uint64_t base_seed = 0;
  std::vector<SweepVariable> random;
  std::vector<std::string> metrics;  // "block/path/metric"
  std::vector<std::string> final;    // log entry or column names: value at the last row
  std::vector<std::string> max_abs;  // log entry or column names: max |value| over the run
  std::vector<std::string> metrics_ptr, final_ptr, max_abs_ptr;  // their pointers
  bool case_signals = false;         // "signals": write cases/<k>/signals.* and run.json
  std::string hash;                  // SHA-256 of the sweep document
  // Not from the file (the command line's --accelerate): every case runs in accelerator mode,
  // with its numbers in tables (AccelerateOptions::inline_numbers off), so that the cases of one
  // structure share one compiled library. The results are the same, bit for bit.
  bool accelerate = false;
  // Not from the file either (--solver, --step, --rtol, --atol): every case's solver settings.
  std::optional<std::string> solver;
  std::optional<double> step, rtol, atol;
};

// Reads and checks a sweep file. Every bad field is Error naming the file, the JSON pointer and
// what was expected. The diagram is not opened here (see Layout::probe).
SweepSpec loadSweep(const std::filesystem::path& file);

std::size_t caseCount(const SweepSpec& spec);

// Run seed of case k: the (k+1)-th output of a SplitMix64 generator seeded with base_seed, i.e.
// splitmix64(base_seed + k * 0x9e3779b97f4a7c15) (splitmix64() adds one more increment itself).
std::uint64_t caseSeed(std::uint64_t base_seed, std::size_t k);

// The uniform draws of case k's Monte Carlo variables come from the SplitMix64 generator seeded
// with caseSeed(...) ^ fnv1a64("monte_carlo"); u = (next >> 11) * 2^-53 in [0, 1).
// uniform [a, b]: a + (b - a) u; normal (mu, sd): Box-Muller on two draws u1, u2,
// mu + sd sqrt(-2 ln(1 - u1)) cos(2 pi u2). Variables draw in the order written.
struct Case {
  std::size_t index = 0;
  std::vector<std::pair<std::string, nlohmann::json>> variables;  // grid, then Monte Carlo
  std::optional<std::uint64_t> seed;  // set with monte_carlo; else the diagram's own seed
};
Case caseAt(const SweepSpec& spec, std::size_t k);

// The columns of results.csv, fixed before any case runs by a probe: the diagram with the sweep's
// fixed "set" overrides, loaded, compiled and simulated for one base step. Unknown variables,
// metrics and signals are Errors at their pointer in the sweep file.
struct Layout {
  struct Metric {
    std::string block, metric, column;  // column: "block/metric" (+ "[i]" per element)
    int width = -1;                     // -1: a scalar
  };
  struct Signal {
    std::string name;                    // as written in the sweep file
    std::vector<std::string> columns;    // signals.csv columns it stands for
  };
  std::vector<std::string> variables;
  std::vector<Metric> metrics;
  std::vector<Signal> final, max_abs;
  std::string diagram_hash;              // jsonHash of the probe's resolved diagram
  std::uint64_t diagram_seed = 0;
  std::vector<std::string> header() const;
  std::string headerLine() const;        // with the trailing newline

  static Layout probe(const SweepSpec& spec, const Registry& registry);
};

struct CaseOutcome {
  std::size_t index = 0;
  std::string row;      // one results.csv line, with its newline
  bool failed = false;  // status is not "complete"
};

// Loads, compiles and simulates case k; never throws: every failure becomes the case's row, with
// status "error" (it did not load or compile) or "incomplete" (the run stopped early; what it
// computed is kept). Writes OUT/cases/<k>/ when spec.signals. Safe to call from many threads
// with one Registry.
CaseOutcome runCase(const SweepSpec& spec, const Layout& layout, const Registry& registry,
                    std::size_t k, const std::filesystem::path& out, SignalFormat format);

// The first fields of case k's results.csv row, as runCase() writes them: "k,<variables>,<seed>"
// (no trailing comma, no newline). --resume checks each kept row against it.
std::string caseRowStart(const Case& c, const Layout& layout);

// The case folder name: k zero-padded to the width of the largest index.
std::string caseFolder(std::size_t k, std::size_t count);

// results.csv written in case order: rows submitted in any order are held back until every
// earlier case is written, then appended at once. Thread-safe.
class ResultsWriter {
 public:
  // Writes a new file (output_files.hpp) holding `start` (the header line, or on --resume the
  // header and the `first` rows kept) and puts it in place, then appends the rows from `first` on.
  ResultsWriter(const std::filesystem::path& file, const std::string& start, std::size_t first);
  void submit(CaseOutcome outcome);
  std::size_t written() const;
  // Throws Error(Io) when a write failed.
  void check() const;

 private:
  mutable std::mutex mutex_;
  std::filesystem::path file_;
  std::size_t next_;
  std::map<std::size_t, std::string> pending_;
  std::optional<Error> error_;
  output::OutputFile out_;
};

// What an existing results.csv already holds: the number of complete rows (cases 0..done-1) and
// how many of them failed. A truncated last line (no newline) is left out of `kept`. Error naming
// the file and line: a header that differs from this sweep's, a row out of sequence or with
// another field count, a row whose variables or seed are not its case's (caseRowStart), a status
// that is not complete/incomplete/error, more rows than the sweep has cases.
struct ResumePoint {
  std::size_t done = 0;
  std::size_t failures = 0;
  bool header = false;  // false: the file is missing, empty or holds part of the header only
  std::string kept;     // with header: the header line and the `done` rows, to start the new file
};
ResumePoint resumeResults(const std::filesystem::path& file, const Layout& layout, const SweepSpec& spec);

// The sweep's manifest.json.
nlohmann::json manifest(const SweepSpec& spec, const Layout& layout, const Registry& registry,
                        const std::vector<std::string>& command_line, unsigned threads, int ranks);

// Splits one CSV line (no newline) into fields, undoing RFC 4180 quoting.
std::vector<std::string> splitCsvLine(const std::string& line);

}  // namespace sweep
}  // namespace superblock
