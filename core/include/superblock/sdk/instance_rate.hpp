// Optional interface of a block whose sample time depends on the instance (an FMU block: model
// exchange is continuous, co-simulation runs at its communication step), implemented alongside
// Block. compile() asks it once, after creation and before widths, for every block that
// implements it:
//   class FmuBlock final : public superblock::Block, public superblock::ChoosesSampleTime { ... };
#pragma once

#include <optional>

#include "superblock/sdk/sample_time.hpp"

namespace superblock {

class ChoosesSampleTime {
 public:
  virtual ~ChoosesSampleTime();  // defined in libsuperblock: one type_info for engine and plugins
  // given: the block's own sample_time, else its enclosing superblock's (nullopt: none written).
  // base_step: the simulation's base step (s). Returns the rate to use, or nullopt for what the
  // type's SampleTimeRule gives. A returned rate is checked like a written one (on the grid).
  virtual std::optional<SampleTime> chooseSampleTime(const std::optional<SampleTime>& given, double base_step) const = 0;
};

}  // namespace superblock
