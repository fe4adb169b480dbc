// Wiring: each connection "a.b" -> "c.d" of a level names an output and an input of blocks of that
// level. One output may feed many inputs; every input must be fed exactly once.
#include "compile/compile_internal.hpp"

namespace superblock {

std::string Compiler::slotName(int node, bool input, int port) const {
  const Node& n = nodes_[node];
  return n.src->id + "." + (input ? n.in_names[port] : n.out_names[port]);
}

namespace {
std::string list(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

void Compiler::wire() {
  for (const Level& lv : levels_) {
    const DiagramNode& d = *lv.diagram;
    const std::string container = lv.owner < 0 ? std::string() : nodes_[lv.owner].path;
    const std::string in_what =
        lv.owner < 0 ? "the diagram" : "superblock '" + container + "'";

    for (const DiagramNode::Connection& c : d.connections) {
      Location cw = c.where;
      if (cw.file.empty()) cw.file = d.file.string();
      cw.block_path = container;

      // Resolves one end; returns {node, port}.
      auto end = [&](const std::string& text, bool want_input) -> std::pair<int, int> {
        const char* role = want_input ? "to" : "from";
        cw.block_path = container;
        std::string id, port;
        if (!splitEndpoint(text, id, port))
          throw Error(ErrorCode::Connection, cw,
                      std::string("connection ") + role + " '" + text +
                          "' must be written 'block.port'");
        auto it = lv.ids.find(id);
        if (it == lv.ids.end())
          throw Error(ErrorCode::UnknownPort, cw,
                      std::string("connection ") + role + " '" + text + "': no block '" + id +
                          "' in " + in_what + didYouMean(id, lv.id_list));
        const int ni = it->second;
        const Node& n = nodes_[ni];
        cw.block_path = n.path;
        const auto& same = want_input ? n.in_names : n.out_names;
        const auto& other = want_input ? n.out_names : n.in_names;
        for (int p = 0; p < static_cast<int>(same.size()); ++p)
          if (same[p] == port) return {ni, p};
        for (const auto& o : other)
          if (o == port)
            throw Error(ErrorCode::Connection, cw,
                        std::string("connection ") + role + " '" + text + "': '" + port +
                            "' is an " + (want_input ? "output" : "input") + " of '" + id +
                            "'; a connection goes from an output to an input (are 'from' and "
                            "'to' swapped?)");
        std::vector<std::string> all = same;
        all.insert(all.end(), other.begin(), other.end());
        throw Error(ErrorCode::UnknownPort, cw,
                    std::string("connection ") + role + " '" + text + "': block '" + id +
                        "' (" + n.src->type + ") has no " + (want_input ? "input" : "output") +
                        " '" + port + "'" + didYouMean(port, all) + " (" +
                        (want_input ? "inputs: " : "outputs: ") + list(same) + ")");
      };

      const auto [fn, fp] = end(c.from, false);
      const auto [tn, tp] = end(c.to, true);
      InSlot& s = in_slots_[nodes_[tn].in_base + tp];
      if (s.driver >= 0) {
        Location l = c.where;
        if (l.file.empty()) l.file = d.file.string();
        l.block_path = nodes_[tn].path;
        throw Error(ErrorCode::Connection, l,
                    "input '" + slotName(tn, true, tp) + "' is fed twice: by " +
                        s.conn->where.pointer + " and " + c.where.pointer);
      }
      s.driver = nodes_[fn].out_base + fp;
      s.conn = &c;
    }
  }

  for (const InSlot& s : in_slots_)
    if (s.driver < 0) {
      const Node& n = nodes_[s.node];
      std::string hint;
      if (n.role == NodeRole::InnerOutport)
        hint = " (it defines output '" + n.src->id + "' of superblock '" +
               nodes_[levels_[n.level].owner].path + "')";
      throw Error(ErrorCode::Connection, n.where,
                  "input '" + slotName(s.node, true, s.port) + "' is not connected" + hint);
    }
}

}  // namespace superblock
