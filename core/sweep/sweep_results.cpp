// results.csv in case order (and resuming it), and the sweep manifest.
#include <cerrno>
#include <cstring>

#include "load/loader_json.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/host/sweep.hpp"
#include "registry/plugins_json.hpp"

namespace superblock::sweep {

void ResultsWriter::Closer::operator()(std::FILE* f) const { std::fclose(f); }

ResultsWriter::ResultsWriter(const std::filesystem::path& file, const std::string& header_line,
                             std::size_t first, bool append)
    : file_(file), next_(first) {
  handle_.reset(std::fopen(file.c_str(), append ? "ab" : "wb"));
  if (!handle_)
    throw Error(ErrorCode::Io, {file.string(), "", "", -1.0},
                "cannot open " + file.string() + " for writing: " + std::strerror(errno));
  if (!append &&
      (std::fwrite(header_line.data(), 1, header_line.size(), handle_.get()) != header_line.size() ||
       std::fflush(handle_.get()) != 0))
    throw Error(ErrorCode::Io, {file.string(), "", "", -1.0}, "cannot write " + file.string());
}

void ResultsWriter::submit(CaseOutcome outcome) {
  std::lock_guard lock(mutex_);
  pending_.emplace(outcome.index, std::move(outcome.row));
  bool wrote = false;
  for (auto it = pending_.begin(); it != pending_.end() && it->first == next_; it = pending_.erase(it)) {
    if (!error_ && std::fwrite(it->second.data(), 1, it->second.size(), handle_.get()) != it->second.size())
      error_ = Error(ErrorCode::Io, {file_.string(), "", "", -1.0},
                     "cannot append to " + file_.string() + ": " + std::strerror(errno));
    ++next_;
    wrote = true;
  }
  if (wrote && !error_ && std::fflush(handle_.get()) != 0)
    error_ = Error(ErrorCode::Io, {file_.string(), "", "", -1.0}, "cannot flush " + file_.string());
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

ResumePoint resumeResults(const std::filesystem::path& file, const Layout& layout) {
  ResumePoint p;
  const std::string shown = file.string();
  const std::string header = layout.headerLine();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return p;
  const auto text = detail::readTextFile(file);
  if (!text) throw Error(ErrorCode::Io, {shown, "", "", -1.0}, "cannot read " + shown + " to resume");
  if (text->size() < header.size() && header.compare(0, text->size(), *text) == 0) {
    std::filesystem::resize_file(file, 0);  // killed while writing the header
    return p;
  }
  if (text->compare(0, header.size(), header) != 0)
    throw Error(ErrorCode::Io, {shown, "", "", -1.0},
                shown + " line 1: its header is not this sweep's; expected " +
                    header.substr(0, header.size() - 1) + " (move the folder away, or run without --resume)");
  p.header = true;
  const std::size_t nfields = layout.header().size();
  const std::size_t status_col = 1 + layout.variables.size() + 1;
  std::size_t pos = header.size();
  for (std::size_t line_no = 2;; ++line_no) {
    const std::size_t nl = text->find('\n', pos);
    if (nl == std::string::npos) break;  // a truncated last line is dropped below
    const auto fields = splitCsvLine(text->substr(pos, nl - pos));
    if (fields.size() != nfields || fields[0] != std::to_string(p.done))
      throw Error(ErrorCode::Io, {shown, "", "", -1.0},
                  shown + " line " + std::to_string(line_no) + ": expected the row of case " +
                      std::to_string(p.done) + " with " + std::to_string(nfields) + " fields, got " +
                      std::to_string(fields.size()) + " fields starting '" + fields[0] + "'");
    if (fields[status_col] != "complete") ++p.failures;
    ++p.done;
    pos = nl + 1;
  }
  if (pos < text->size()) std::filesystem::resize_file(file, pos);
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
