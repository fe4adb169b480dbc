// --format mat: signals.mat read back with libmatio equals signals.csv, value for value.
#include <gtest/gtest.h>

#include <matio.h>

#include <memory>

#include "sweep_helpers.hpp"

namespace fs = std::filesystem;
using namespace sbtest;

namespace {

struct MatFile {
  explicit MatFile(const fs::path& p) : mat(Mat_Open(p.c_str(), MAT_ACC_RDONLY)) {}
  ~MatFile() {
    if (mat) Mat_Close(mat);
  }
  mat_t* mat;
};
struct VarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

Var read(const MatFile& f, const char* name) { return Var(Mat_VarRead(f.mat, name)); }

std::vector<std::string> cellTexts(const matvar_t* cell) {
  std::vector<std::string> out;
  const std::size_t n = cell->dims[0] * cell->dims[1];
  for (std::size_t i = 0; i < n; ++i) {
    const matvar_t* s = Mat_VarGetCell(const_cast<matvar_t*>(cell), static_cast<int>(i));
    out.emplace_back(static_cast<const char*>(s->data), s->dims[1]);
  }
  return out;
}

}  // namespace

TEST(MatOutput, SignalsMatHoldsTheCsvColumnsExactly) {
  const fs::path csv_dir = scratchDir("mat_csv"), mat_dir = scratchDir("mat_mat");
  const std::string diagram = sweepData("noisy_lag.json");
  ASSERT_EQ(sbtest::superblock("run " + diagram + " --quiet --out " + csv_dir.string()).exit_code, 0);
  const Outcome o = sbtest::superblock("run " + diagram + " --quiet --format mat --out " + mat_dir.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_FALSE(fs::exists(mat_dir / "signals.csv"));
  EXPECT_EQ(readJson(mat_dir / "run.json")["signals_file"], "signals.mat");
  const Csv csv = readCsv(csv_dir / "signals.csv");
  ASSERT_EQ(csv.rows.size(), 101u);

  MatFile f(mat_dir / "signals.mat");
  ASSERT_NE(f.mat, nullptr);
  const Var columns = read(f, "columns"), variables = read(f, "variables");
  ASSERT_TRUE(columns && variables);
  ASSERT_EQ(columns->class_type, MAT_C_CELL);
  EXPECT_EQ(cellTexts(columns.get()), csv.header);
  EXPECT_EQ(cellTexts(variables.get()),
            (std::vector<std::string>{"time", "x", "x", "w", "w", "ax", "ax"}));
  // Each variable: rows x width doubles, column-major; column j of "x" is CSV column x[j].
  std::size_t csv_col = 0;
  for (const char* name : {"time", "x", "w", "ax"}) {
    const Var v = read(f, name);
    ASSERT_TRUE(v) << name;
    ASSERT_EQ(v->class_type, MAT_C_DOUBLE) << name;
    ASSERT_EQ(v->dims[0], csv.rows.size()) << name;
    const std::size_t width = v->dims[1];
    EXPECT_EQ(width, std::string(name) == "time" ? 1u : 2u) << name;
    const double* d = static_cast<const double*>(v->data);
    for (std::size_t j = 0; j < width; ++j, ++csv_col)
      for (std::size_t r = 0; r < csv.rows.size(); ++r)
        ASSERT_EQ(d[j * v->dims[0] + r], csv.rows[r][csv_col]) << name << " row " << r << " col " << j;
  }
  EXPECT_EQ(csv_col, csv.header.size());
}

TEST(MatOutput, SweepCaseSignalsAreMatFilesWithFormatMat) {
  const fs::path dir = scratchDir("mat_sweep");
  const Outcome o = sweep(sweepData("grid_mc.json"), dir, "--threads 2 --format mat");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const fs::path c = dir / "cases" / "00";
  EXPECT_FALSE(fs::exists(c / "signals.csv"));
  MatFile f(c / "signals.mat");
  ASSERT_NE(f.mat, nullptr);
  const Var x = read(f, "x");
  ASSERT_TRUE(x);
  EXPECT_EQ(x->dims[0], 101u);
  // Its last row is the case's final:x[0] in results.csv.
  const Table t = readTable(dir / "results.csv");
  EXPECT_EQ(static_cast<const double*>(x->data)[100], std::stod(t.at(0, "final:x[0]")));
}

TEST(MatOutput, AnUnknownFormatIsAUsageError) {
  const Outcome o = sbtest::superblock("run " + sweepData("noisy_lag.json") + " --format xls --out " +
                               scratchDir("mat_bad").string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("--format expects csv or mat, got 'xls'"), std::string::npos) << o.output;
}
