// signals.mat through libmatio: time, one N x width matrix per log entry, and the column names.
// Built as its own module (libsuperblock_mat.so), loaded by the core the first time a MAT file is
// written: libmatio pulls HDF5 and its network and crypto libraries, whose loading cost every
// start of the CLI ~15 ms when they were linked into libsuperblock.
#include <matio.h>

#include <cctype>
#include <memory>
#include <set>

#include "superblock/host/engine.hpp"
#include "superblock/host/signal_files.hpp"

namespace superblock {

namespace {

struct MatFileCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct MatVarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatVarPtr = std::unique_ptr<matvar_t, MatVarFreer>;

// "name[3]" -> "name"; anything else unchanged.
std::string entryOf(const std::string& column) {
  if (column.empty() || column.back() != ']') return column;
  const auto open = column.rfind('[');
  if (open == std::string::npos || open + 2 > column.size() - 1) return column;
  for (std::size_t i = open + 1; i + 1 < column.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(column[i]))) return column;
  return column.substr(0, open);
}

// A valid MATLAB identifier, unique among `taken`.
std::string matName(const std::string& entry, std::set<std::string>& taken) {
  std::string n;
  for (char c : entry) n += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (n.empty() || !std::isalpha(static_cast<unsigned char>(n[0]))) n = "x" + n;
  if (n.size() > 60) n.resize(60);
  std::string unique = n;
  for (int k = 2; taken.count(unique); ++k) unique = n + "_" + std::to_string(k);
  taken.insert(unique);
  return unique;
}

MatVarPtr charVar(const char* name, const std::string& text) {
  std::size_t dims[2] = {1, text.size()};
  return MatVarPtr(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims,
                                 const_cast<char*>(text.data()), 0));
}

MatVarPtr cellOfText(const char* name, const std::vector<std::string>& texts) {
  std::size_t dims[2] = {1, texts.size()};
  MatVarPtr cell(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  if (!cell) return cell;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    MatVarPtr s = charVar(nullptr, texts[i]);
    if (!s) return nullptr;
    Mat_VarSetCell(cell.get(), static_cast<int>(i), s.release());  // the cell owns it now
  }
  return cell;
}

}  // namespace

namespace {

void writeMat(const std::filesystem::path& file, const RunResult& result) {
  const Location where{file.string(), "", "", -1.0};
  std::unique_ptr<mat_t, MatFileCloser> mat(Mat_CreateVer(file.c_str(), nullptr, MAT_FT_MAT5));
  if (!mat) throw Error(ErrorCode::Io, where, "cannot create the MAT file " + file.string());

  const std::size_t rows = result.rows(), ncol = result.columns.size();
  auto write = [&](MatVarPtr var, const std::string& what) {
    if (!var || Mat_VarWrite(mat.get(), var.get(), MAT_COMPRESSION_NONE) != 0)
      throw Error(ErrorCode::Io, where, "cannot write " + what + " to " + file.string());
  };
  // Consecutive columns of one log entry ("name[0]", "name[1]", ...) form one N x width matrix.
  std::set<std::string> taken = {"time", "columns", "variables"};
  std::vector<std::string> var_of(ncol);
  std::vector<double> buffer;
  for (std::size_t first = 0; first < ncol;) {
    std::size_t last = first + 1;
    const std::string entry = first == 0 ? std::string("time") : entryOf(result.columns[first]);
    if (first > 0)
      while (last < ncol && entryOf(result.columns[last]) == entry && result.columns[last] != entry)
        ++last;
    const std::string name = first == 0 ? "time" : matName(entry, taken);
    buffer.assign(rows * (last - first), 0.0);
    for (std::size_t c = first; c < last; ++c) {
      var_of[c] = name;
      for (std::size_t r = 0; r < rows; ++r) buffer[(c - first) * rows + r] = result.samples[r * ncol + c];
    }
    std::size_t dims[2] = {rows, last - first};
    write(MatVarPtr(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, buffer.data(), 0)),
          "variable '" + name + "'");
    first = last;
  }
  write(cellOfText("columns", result.columns), "the column names");
  write(cellOfText("variables", var_of), "the variable names");
  if (Mat_Close(mat.release()) != 0)
    throw Error(ErrorCode::Io, where, "cannot finish the MAT file " + file.string());
}

}  // namespace

}  // namespace superblock

// The module's one entry point (signal_mat_module.cpp resolves it by this name).
extern "C" void superblock_write_signals_mat(const std::filesystem::path& file,
                                             const superblock::RunResult& result) {
  superblock::writeMat(file, result);
}
