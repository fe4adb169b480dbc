// Marker interface of a block that keeps dynamic memory outside its declared states x()/xd() (an
// estimator's covariance, running averages), implemented alongside Block:
//   class HagglundBlock final : public superblock::Block, public superblock::InternalState { ... };
// Linearization cannot perturb such memory: it holds it frozen and names the block
// (analysis::LinearModel::frozen). Queried with dynamic_cast before t=0, never in the step loop.
#pragma once

namespace superblock {

class InternalState {
 public:
  virtual ~InternalState();  // defined in libsuperblock: one type_info for engine and plugins
};

}  // namespace superblock
