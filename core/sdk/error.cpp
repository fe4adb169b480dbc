#include "superblock/sdk/error.hpp"

#include <algorithm>
#include <cstdio>

namespace superblock {

const char* toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::Json: return "json";
    case ErrorCode::Format: return "format";
    case ErrorCode::MissingKey: return "missing-key";
    case ErrorCode::UnknownKey: return "unknown-key";
    case ErrorCode::ParamKind: return "param-kind";
    case ErrorCode::ParamValue: return "param-value";
    case ErrorCode::Expression: return "expression";
    case ErrorCode::UnknownVariable: return "unknown-variable";
    case ErrorCode::UnknownBlockType: return "unknown-block-type";
    case ErrorCode::UnknownPort: return "unknown-port";
    case ErrorCode::Connection: return "connection";
    case ErrorCode::Width: return "width";
    case ErrorCode::SampleTime: return "sample-time";
    case ErrorCode::AlgebraicLoop: return "algebraic-loop";
    case ErrorCode::Include: return "include";
    case ErrorCode::Io: return "io";
    case ErrorCode::Plugin: return "plugin";
    case ErrorCode::Usage: return "usage";
    case ErrorCode::Numerical: return "numerical";
    case ErrorCode::BlockFailure: return "block-failure";
    case ErrorCode::Accelerator: return "accelerator";
    case ErrorCode::Fmu: return "fmu";
    case ErrorCode::Internal: return "internal";
  }
  return "unknown";
}

std::string formatError(const Location& where, const std::string& message) {
  std::string s;
  auto part = [&s](const std::string& p) {
    if (p.empty()) return;
    s += p;
    s += ": ";
  };
  part(where.file);
  part(where.pointer);
  if (!where.block_path.empty()) part("block '" + where.block_path + "'");
  if (where.time >= 0.0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "at t=%.6g s", where.time);
    part(buf);
  }
  return s + message;
}

Error::Error(ErrorCode code, Location where, std::string message)
    : std::runtime_error(formatError(where, message)),
      code_(code),
      where_(std::move(where)),
      message_(std::move(message)) {}

int Error::exitCode() const noexcept {
  return (code_ == ErrorCode::Numerical || code_ == ErrorCode::BlockFailure ||
          code_ == ErrorCode::Internal)
             ? 1
             : 2;
}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
  // Case-insensitive optimal string alignment (Levenshtein plus the swap of two neighbours, the
  // commonest typo: "Gian" is 1 from "Gain", not 2 as from "Bias"), three rows.
  const auto same = [&](std::size_t i, std::size_t j) {
    return std::tolower(static_cast<unsigned char>(a[i])) == std::tolower(static_cast<unsigned char>(b[j]));
  };
  std::vector<std::size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same(i - 1, j - 1) ? 0 : 1)});
      if (i > 1 && j > 1 && same(i - 1, j - 2) && same(i - 2, j - 1)) cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::size_t best = limit + 1;
  const std::string* pick = nullptr;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best) {
      best = d;
      pick = &c;
    }
  }
  return pick ? "; did you mean '" + *pick + "'?" : std::string();
}

}  // namespace superblock
