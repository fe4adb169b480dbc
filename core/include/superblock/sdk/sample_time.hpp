// Sample times: how often a block runs.
#pragma once

#include <string>

namespace superblock {

struct SampleTime {
  enum class Kind {
    Inherited,   // resolved from the inputs before t=0 (never seen by a running block)
    Continuous,  // output at every major and minor step, derivatives at every solver stage
    Discrete,    // output and update at hits t = offset + k*period, outputs held in between
    Constant,    // output once at t=0
  };
  Kind kind = Kind::Inherited;
  double period = 0.0;
  double offset = 0.0;

  static SampleTime inherited() { return {}; }
  static SampleTime continuous() { return {Kind::Continuous, 0.0, 0.0}; }
  static SampleTime constant() { return {Kind::Constant, 0.0, 0.0}; }
  static SampleTime discrete(double period, double offset = 0.0) {
    return {Kind::Discrete, period, offset};
  }

  bool isDiscrete() const { return kind == Kind::Discrete; }
  bool isContinuous() const { return kind == Kind::Continuous; }
  bool operator==(const SampleTime& o) const {
    return kind == o.kind && period == o.period && offset == o.offset;
  }
  std::string toString() const;  // "continuous", "constant", "inherited", "0.01", "[0.01, 0.005]"
};

// What a block type does with its sample time.
enum class SampleTimeRule {
  Continuous,  // always continuous (has continuous states or is a continuous source)
  Discrete,    // needs a discrete sample time (own, enclosing superblock's, or the base step)
  Inherited,   // takes the rate of its inputs; a given sample_time makes it discrete
  Source,      // continuous time function unless a sample_time is given
  Constant,    // never changes during the run
};

const char* toString(SampleTimeRule rule);

}  // namespace superblock
