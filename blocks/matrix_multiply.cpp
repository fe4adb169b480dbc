// MatrixMultiply: y = A x, A = u1 (rows x n, row-major), x = u2 (n).
#include "kernels/math_functions.hpp"
#include "law_block.hpp"
#include "superblock/host/limits.hpp"

namespace superblock::stdblocks {
namespace {

class MatrixMultiply final : public LawBlock<MatrixMultiply>, public Memoryless {
 public:
  static auto declare() {
    return Declaration<MatrixMultiply>(
               "MatrixMultiply", "math",
               "Product of a matrix signal and a vector signal: u1 is a rows x n matrix in row-major order "
               "(width rows * n: u1[r * n + c] is element (r, c)), u2 an n-vector, y = u1 u2 (width rows). A "
               "gain that is a signal.")
        .param("rows", &MatrixMultiply::rows_, required, "rows of the matrix u1").atLeast(1)
        .input("u1", "the matrix, row-major (width rows * n)")
        .input("u2", "the vector (width n)")
        .output("y", "u1 u2").width("rows", [](const MatrixMultiply& b) { return static_cast<int>(b.rows_); })
        .feedthrough(Feedthrough::All)
        .example(R"({"id": "gain_schedule", "params": {"rows": 2}})");
  }

  void setup(const Params& p) {
    if (rows_ > limits::kMaxWidth)
      p.fail("rows", "rows is " + std::to_string(rows_) + ", above the limit of " + std::to_string(limits::kMaxWidth) +
                         " elements of one signal");
  }

  void inferWidths(Widths& w) override {
    const int rows = static_cast<int>(rows_);  // <= limits::kMaxWidth (setup)
    requireOut(w, 0, rows, where(), "y", "rows is " + std::to_string(rows));
    if (w.in(0) >= 0 && w.in(0) % rows != 0)
      widthError(where(), "input 'u1' has width " + std::to_string(w.in(0)) + ", not a multiple of rows = " +
                              std::to_string(rows) + "; u1 is a rows x n matrix in row-major order", 0);
    if (w.in(0) >= 0)
      requireIn(w, 1, w.in(0) / rows, where(), "u2",
                "u1 has width " + std::to_string(w.in(0)) + " = " + std::to_string(rows) + " rows x " +
                    std::to_string(w.in(0) / rows) + " columns");
    else if (w.in(1) >= 0) {
      if (static_cast<long>(rows) * w.in(1) > limits::kMaxWidth)
        widthError(where(), "u1 would have width " + std::to_string(rows) + " x " + std::to_string(w.in(1)) +
                                ", above the limit of " + std::to_string(limits::kMaxWidth) + " elements of one signal",
                   0);
      requireIn(w, 0, rows * w.in(1), where(), "u1",
                "u2 has width " + std::to_string(w.in(1)) + " and rows is " + std::to_string(rows));
    }
  }

  void initialize(const InitContext&) override { n_ = inputWidth(1); }

  template <class L>
  void outputLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbstd::matrixMultiply), l.inputs(0), l.inputs(1), l.outputs(0), l.constant(rows_),
           l.constant(n_));
  }

 private:
  long rows_ = 1;
  int n_ = 0;
};
SUPERBLOCK_BLOCK(MatrixMultiply);

}  // namespace
}  // namespace superblock::stdblocks
