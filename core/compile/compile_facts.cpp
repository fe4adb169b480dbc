// diagramFacts(): compile()'s passes before ordering, then the algebraic loops; for drawings.
#include "compile/compile_internal.hpp"

namespace superblock {

DiagramFacts Compiler::facts() {
  frontPasses();

  DiagramFacts f;
  for (const Node& n : nodes_) {
    f.ports[n.path] = {n.in_names, n.out_names};
    for (int p = 0; p < n.numOut(); ++p)
      f.output_widths[n.path + "." + n.out_names[p]] = out_slots_[n.out_base + p].width;
    for (int p = 0; p < n.numIn(); ++p)
      f.input_widths[n.path + "." + n.in_names[p]] = in_slots_[n.in_base + p].width;
  }
  for (std::size_t e = 0; e < exec_.size(); ++e) f.rates[nodes_[exec_[e]].path] = rate_[e];
  for (const auto& loop : algebraicLoops()) {
    std::vector<std::string> paths;
    for (int m : loop) paths.push_back(nodes_[exec_[m]].path);
    f.loops.push_back(std::move(paths));
  }
  return f;
}

DiagramFacts diagramFacts(const DiagramNode& root, const Registry& registry) {
  Compiler c(root, registry);
  return c.facts();
}

}  // namespace superblock
