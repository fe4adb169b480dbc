#include "superblock/sdk/block.hpp"
#include "superblock/sdk/codegen.hpp"
#include "superblock/sdk/internal_state.hpp"
#include "superblock/sdk/step_hints.hpp"

namespace superblock {

void Widths::setIn(int i, int width) {
  int& w = in_.at(i);
  if (w == width) return;
  if (w >= 0)
    throw Error(ErrorCode::Width, {},
                "input " + std::to_string(i) + " has width " + std::to_string(w) +
                    " but width " + std::to_string(width) + " is required");
  w = width;
  changed_ = true;
}

void Widths::setOut(int j, int width) {
  int& w = out_.at(j);
  if (w == width) return;
  if (w >= 0)
    throw Error(ErrorCode::Width, {},
                "output " + std::to_string(j) + " has width " + std::to_string(w) +
                    " but width " + std::to_string(width) + " is required");
  w = width;
  changed_ = true;
}

void Block::inferWidths(Widths& w) {
  for (int i = 0; i < static_cast<int>(inputs_.size()); ++i)
    if (inputs_[i].width >= 0) w.setIn(i, inputs_[i].width);
  for (int j = 0; j < static_cast<int>(outputs_.size()); ++j)
    if (outputs_[j].width >= 0) w.setOut(j, outputs_[j].width);
}

bool Block::feedthrough(int, int) const { return true; }

int Block::addInput(std::string name, int width, std::string doc) {
  inputs_.push_back({std::move(name), width, std::move(doc)});
  in_ptr_.push_back(nullptr);
  in_width_.push_back(width);
  return static_cast<int>(inputs_.size()) - 1;
}

int Block::addOutput(std::string name, int width, std::string doc) {
  outputs_.push_back({std::move(name), width, std::move(doc)});
  out_ptr_.push_back(nullptr);
  out_width_.push_back(width);
  return static_cast<int>(outputs_.size()) - 1;
}

void Block::bindInput(int i, const double* data, int width) {
  in_ptr_.at(i) = data;
  in_width_.at(i) = width;
}

void Block::bindOutput(int j, double* data, int width) {
  out_ptr_.at(j) = data;
  out_width_.at(j) = width;
}

void Block::bindStates(double* x, double* dx, double* xd) {
  x_ = x;
  dx_ = dx;
  xd_ = xd;
}

}  // namespace superblock

namespace superblock {
InternalState::~InternalState() = default;
StepHints::~StepHints() = default;
CodeWriter::~CodeWriter() = default;
GeneratesCode::~GeneratesCode() = default;
}  // namespace superblock
