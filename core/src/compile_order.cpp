// Ordering: a graph with one vertex per executing block and an edge producer -> consumer wherever
// the consumer's output depends on that input at the same instant (direct feedthrough). A strongly
// connected component of more than one block, or a self edge, is an algebraic loop; otherwise a
// topological sort gives the order of the output() calls. A sink depends on all its inputs.
#include <algorithm>
#include <iterator>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/graph/topological_sort.hpp>

#include "compile_internal.hpp"

namespace superblock {

void Compiler::sortBlocks() {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  const int count = static_cast<int>(exec_.size());
  Graph g(count);
  std::vector<bool> self(count, false);

  for (int f = 0; f < count; ++f) {
    const Node& n = nodes_[exec_[f]];
    std::vector<int> producers;
    for (int i = 0; i < n.numIn(); ++i) {
      // A sink (no outputs) reads its inputs in output(): it must run after their producers,
      // and it cannot close a loop.
      bool direct = n.numOut() == 0;
      for (int j = 0; j < n.numOut() && !direct; ++j) {
        try {
          direct = n.block->feedthrough(i, j);
        } catch (const std::exception& e) {
          throw Error(ErrorCode::Plugin, n.where,
                      "block type '" + n.src->type + "' failed to report its feedthrough: " +
                          e.what());
        }
      }
      if (!direct) continue;
      const int p = nodes_[out_slots_[in_slots_[n.in_base + i].source].node].flat;
      if (std::find(producers.begin(), producers.end(), p) != producers.end()) continue;
      producers.push_back(p);
      if (p == f) self[f] = true;
      boost::add_edge(p, f, g);
    }
  }

  std::vector<int> component(count);
  const int ncomp = count ? boost::strong_components(
                                g, boost::make_iterator_property_map(
                                       component.begin(), boost::get(boost::vertex_index, g)))
                          : 0;
  std::vector<std::vector<int>> members(ncomp);
  for (int f = 0; f < count; ++f) members[component[f]].push_back(f);  // in flatten order

  std::string loops;
  int first = -1;
  std::vector<bool> reported(ncomp, false);
  for (int f = 0; f < count; ++f) {
    const int c = component[f];
    if (reported[c] || (members[c].size() < 2 && !self[f])) continue;
    reported[c] = true;
    if (first < 0) first = f;
    std::string names;
    for (int m : members[c]) names += (names.empty() ? "" : ", ") + nodes_[exec_[m]].path;
    loops += (loops.empty() ? "" : "; ") + std::string("algebraic loop through: ") + names;
  }
  if (first >= 0)
    throw Error(ErrorCode::AlgebraicLoop, nodes_[exec_[first]].where,
                loops + " (every block on it has direct feedthrough; break it with a delay, an "
                        "integrator or another block whose output does not depend on its input "
                        "at the same instant)");

  std::vector<int> reversed;
  reversed.reserve(count);
  boost::topological_sort(g, std::back_inserter(reversed));
  order_.assign(reversed.rbegin(), reversed.rend());
}

}  // namespace superblock
