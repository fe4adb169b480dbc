// The (A, B, C, D, x0) of a linear system, read and checked once; shared by StateSpace,
// TransferFunction (after conversion) and DiscreteStateSpace.
#pragma once

#include <memory>
#include <string>

#include "superblock/sdk.hpp"

namespace superblock::stdblocks {

struct StateSpaceModel {
  Eigen::MatrixXd A, B, C, D;
  Eigen::VectorXd x0;
  bool hasFeedthrough() const { return (D.array() != 0.0).any(); }
};

// Reads A, B, C, D, x0 and checks their shapes against each other (A n x n, B n x m, C p x n,
// D p x m or a scalar 0, x0 n or a scalar 0). Errors name both matrices.
StateSpaceModel readStateSpace(const Params& p);

// The continuous block dx/dt = A x + B u, y = C x + D u (state_space.cpp); `where` locates its
// width errors.
std::unique_ptr<Block> makeContinuousStateSpace(StateSpaceModel m, const Location& where);

}  // namespace superblock::stdblocks
