// results.csv in case order (and resuming it), and the sweep manifest.
#include <cerrno>
#include <cstring>

#include "load/loader_json.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/host/sweep.hpp"
#include "registry/plugins_json.hpp"

namespace superblock::sweep {

ResultsWriter::ResultsWriter(const std::filesystem::path& file, const std::string& start, std::size_t first)
    : file_(file), next_(first), out_(file) {
  out_.write(start);
  out_.commit();  // in place from the header on: a killed sweep leaves what --resume reads
}

void ResultsWriter::submit(CaseOutcome outcome) {
  std::lock_guard lock(mutex_);
  pending_.emplace(outcome.index, std::move(outcome.row));
  std::string ready;
  for (auto it = pending_.begin(); it != pending_.end() && it->first == next_; it = pending_.erase(it)) {
    ready += it->second;
    ++next_;
  }
  if (ready.empty() || error_) return;
  try {
    out_.write(ready);  // unbuffered: on disk, row by row, as the case order allows
  } catch (const Error& e) {
    error_ = e;
  }
}

std::size_t ResultsWriter::written() const {
  std::lock_guard lock(mutex_);
  return next_;
}

void ResultsWriter::check() const {
  std::lock_guard lock(mutex_);
  if (error_) throw *error_;
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

ResumePoint resumeResults(const std::filesystem::path& file, const Layout& layout, const SweepSpec& spec) {
  ResumePoint p;
  const std::string shown = file.string();
  const std::string header = layout.headerLine();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return p;
  std::string why;
  // This sweep's own output, checked row by row: a data file's limit, not a diagram's.
  auto text = detail::readTextFile(file, &why, detail::kMaxDataFileBytes);
  if (!text) throw Error(ErrorCode::Io, {shown, "", "", -1.0}, "cannot read " + shown + " to resume: " + why);
  if (text->size() < header.size() && header.compare(0, text->size(), *text) == 0)
    return p;  // killed while writing the header
  const auto fail = [&](std::size_t line_no, const std::string& what) {
    throw Error(ErrorCode::Io, {shown, "", "", -1.0},
                shown + " line " + std::to_string(line_no) + ": " + what +
                    " (move the folder away, or run without --resume)");
  };
  if (text->compare(0, header.size(), header) != 0)
    fail(1, "its header is not this sweep's; expected " + header.substr(0, header.size() - 1));
  p.header = true;
  const std::size_t nfields = layout.header().size();
  const std::size_t cases = caseCount(spec);
  const std::size_t status_col = 1 + layout.variables.size() + 1;
  std::size_t pos = header.size();
  for (std::size_t line_no = 2;; ++line_no) {
    const std::size_t nl = text->find('\n', pos);
    if (nl == std::string::npos) break;  // a truncated last line is left out
    if (p.done >= cases)
      fail(line_no, "more rows than the sweep's " + std::to_string(cases) + " cases");
    const auto fields = splitCsvLine(text->substr(pos, nl - pos));
    if (fields.size() != nfields || fields[0] != std::to_string(p.done))
      fail(line_no, "expected the row of case " + std::to_string(p.done) + " with " + std::to_string(nfields) +
                        " fields, got " + std::to_string(fields.size()) + " fields");
    // A row is kept only when it is this case's: its variables and seed as the sweep gives them.
    const auto expected = splitCsvLine(caseRowStart(caseAt(spec, p.done), layout));
    for (std::size_t i = 1; i < expected.size(); ++i)
      if (fields[i] != expected[i])
        fail(line_no, "column '" + layout.header()[i] + "' of case " + std::to_string(p.done) + " is not " +
                          expected[i] + " as the sweep gives it");
    const std::string& status = fields[status_col];
    if (status != "complete" && status != "incomplete" && status != "error")
      fail(line_no, "the status of case " + std::to_string(p.done) + " is not complete, incomplete or error");
    if (status != "complete") ++p.failures;
    ++p.done;
    pos = nl + 1;
  }
  text->resize(pos);
  p.kept = std::move(*text);
  return p;
}

nlohmann::json manifest(const SweepSpec& spec, const Layout& layout, const Registry& registry,
                        const std::vector<std::string>& command_line, unsigned threads, int ranks) {
  nlohmann::json j;
  j["format"] = "superblock-sweep-manifest/1";
  j["sweep"] = {{"file", spec.file.string()}, {"name", spec.name}, {"hash", spec.hash}};
  j["diagram"] = {{"file", spec.diagram.string()}, {"hash", layout.diagram_hash}};
  j["cases"] = caseCount(spec);
  j["base_seed"] = spec.monte_carlo ? nlohmann::json(spec.base_seed) : nlohmann::json(nullptr);
  j["diagram_seed"] = layout.diagram_seed;
  j["columns"] = layout.header();
  j["plugins"] = superblock::detail::pluginsJson(registry);
  j["engine_version"] = kEngineVersion;
  j["command_line"] = command_line;
  j["threads"] = threads;
  j["ranks"] = ranks;
  return j;
}

}  // namespace superblock::sweep
