#include "superblock/sdk/sample_time.hpp"

#include <cstdio>

namespace superblock {

std::string SampleTime::toString() const {
  switch (kind) {
    case Kind::Inherited: return "inherited";
    case Kind::Continuous: return "continuous";
    case Kind::Constant: return "constant";
    case Kind::Discrete: break;
  }
  char buf[64];
  if (offset == 0.0)
    std::snprintf(buf, sizeof buf, "%.17g", period);
  else
    std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", period, offset);
  return buf;
}

const char* toString(SampleTimeRule rule) {
  switch (rule) {
    case SampleTimeRule::Continuous: return "continuous";
    case SampleTimeRule::Discrete: return "discrete";
    case SampleTimeRule::Inherited: return "inherited";
    case SampleTimeRule::Source: return "source";
    case SampleTimeRule::Constant: return "constant";
  }
  return "unknown";
}

}  // namespace superblock
