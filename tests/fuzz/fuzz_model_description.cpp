// libFuzzer target: the FMU model description reader (parseModelDescription, core/fmi). The bytes
// are a modelDescription.xml; the seeds are the test FMUs' (tests/fmi/fmus/*.xml.in) and, when
// present, the Reference FMUs' FMI2.xml/FMI3.xml. superblock::Error is the expected outcome of a
// malformed or invalid description; anything else (another exception, a crash, a sanitizer report,
// a hang, memory beyond -rss_limit_mb) is a finding. What is accepted is walked the way the FMU
// block and `fmu info` use it, so that every index it holds is checked in range.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "superblock/fmi/model_description.hpp"
#include "superblock/sdk/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace superblock::fmi;
  ModelDescription md;
  try {
    md = parseModelDescription(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.fmu: modelDescription.xml");
  } catch (const superblock::Error&) {
    return 0;  // rejected, with a located message
  }
  const std::size_t n = md.variables.size();
  std::size_t elements = 0;
  for (const Variable& v : md.variables) {
    elements += v.size();
    if (!v.dimensions.empty() && !v.start.empty() && v.start.size() != v.size()) std::abort();
    if (v.derivative_of && *v.derivative_of >= n) std::abort();
    if (portName(v.name).size() != v.name.size()) std::abort();
    if (md.find(v.name) < 0) std::abort();
  }
  for (const auto* list : {&md.outputs, &md.continuous_state_derivatives, &md.initial_unknowns, &md.event_indicators})
    for (const Unknown& u : *list) {
      if (u.variable >= n) std::abort();
      if (u.dependencies)
        for (std::size_t d : *u.dependencies)
          if (d >= n) std::abort();
    }
  if (!md.model_exchange.present && !md.co_simulation.present && !md.scheduled_execution.present) std::abort();
  return elements == 0 ? 0 : 0;
}
