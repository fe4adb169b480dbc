// Width inference: the view a block's inferWidths() works on, and the helpers every block needs to
// relate its widths with messages that name the port and the reason. Everything here runs before
// t=0.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "superblock/sdk/error.hpp"

namespace superblock {

// Width inference view handed to Block::inferWidths. -1 means not yet known.
class Widths {
 public:
  Widths(std::vector<int>& in, std::vector<int>& out) : in_(in), out_(out) {}
  int numInputs() const { return static_cast<int>(in_.size()); }
  int numOutputs() const { return static_cast<int>(out_.size()); }
  int in(int i) const { return in_.at(i); }
  int out(int j) const { return out_.at(j); }
  // Set a width; setting a different width than a known one throws Error(Width).
  void setIn(int i, int width);
  void setOut(int j, int width);
  bool changed() const { return changed_; }
  void resetChanged() { changed_ = false; }

 private:
  std::vector<int>& in_;
  std::vector<int>& out_;
  bool changed_ = false;
};

// A width error located at the block. `input` is the input port the message is about, or -1:
// the compiler then names the block and port that produce that input's signal.
[[noreturn]] void widthError(const Location& where, const std::string& message, int input = -1);
// Checks a known input width against the one the block needs; sets an unknown one only when `set`.
// `port` is the port name, `reason` says why the width is needed ("B is 2x3").
void requireIn(Widths& w, int i, int width, const Location& where, const std::string& port,
               const std::string& reason, bool set = true);
void requireOut(Widths& w, int j, int width, const Location& where, const std::string& port,
                const std::string& reason);
// Input `in` and output `out` have one width (elementwise blocks); `n` is a width fixed by
// parameters, or -1.
void sameWidth(Widths& w, int in, int out, int n, const Location& where, const std::string& in_port,
               const std::string& out_port, const std::string& reason, bool set_in = true);

// Counts inference rounds. Blocks whose parameters fix an input width leave that input alone in
// the first round: the widths of fixed-width sources reach it by the second round, so a mismatch
// is reported by the block with its reason ("K is 2x3") rather than as a bare connection mismatch.
class InferRounds {
 public:
  bool settled() { return ++calls_ > 1; }

 private:
  int calls_ = 0;
};

// For messages: "3x2", "1.5", "1, 2, 3".
std::string shape(const Eigen::MatrixXd& m);
std::string num(double v);
std::string join(const Eigen::VectorXd& v);

}  // namespace superblock
