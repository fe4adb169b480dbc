// Helpers shared by the standard blocks: parameter broadcasting and width checks with messages
// that name the port and the reason. Everything here runs before t=0.
#pragma once

#include <initializer_list>
#include <string>

#include <Eigen/Dense>

#include "superblock/sdk/block.hpp"
#include "superblock/host/block_type.hpp"
#include "superblock/sdk/params.hpp"

namespace superblock::stdblocks {

// "3x2"
std::string shape(const Eigen::MatrixXd& m);
// "1, 2, 3" (for messages)
std::string join(const Eigen::VectorXd& v);
std::string num(double v);

// Common length of parameters that are each a scalar (broadcast) or one value per element.
// Returns -1 when every one is a scalar. Two per-element lengths that differ are a ParamValue error.
int commonLength(const Params& p, std::initializer_list<const char*> names);

// v as an n-vector: a scalar is repeated, otherwise its length must already be n.
Eigen::VectorXd broadcast(const Eigen::VectorXd& v, int n);

// Width errors located at the block. `port` is the port name, `reason` says why the width is needed.
[[noreturn]] void widthError(const Location& where, const std::string& message);
// Checks a known input width against the one the block needs; sets an unknown one only when `set`.
void requireIn(Widths& w, int i, int width, const Location& where, const std::string& port,
               const std::string& reason, bool set = true);
void requireOut(Widths& w, int j, int width, const Location& where, const std::string& port,
                const std::string& reason);

// Elementwise blocks (y has the width of u): propagate a known width either way. `n` is the width
// fixed by parameters, or -1.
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

// Shortcut for a ParamSpec.
ParamSpec param(std::string name, ParamKind kind, nlohmann::json default_value, std::string unit,
                std::string doc, std::vector<std::string> choices = {});

}  // namespace superblock::stdblocks
