// The log plan: each log entry names a port of its level ("plant.y"), possibly descending into
// superblocks ("ctrl.k1.y") or naming a superblock port ("ac.gamma"). Each entry becomes one
// column per element of the signal; names inside sub-diagrams get the superblock path prefix.
#include <set>

#include "compile/compile_internal.hpp"

namespace superblock {

namespace {
std::vector<std::string> splitDots(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto dot = s.find('.', start);
    parts.push_back(s.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}
}  // namespace

void Compiler::planLogs() {
  Model& m = *model_;
  std::map<std::string, std::string> taken = {{"time", "(the time column)"}};

  for (const Level& lv : levels_) {
    const DiagramNode& d = *lv.diagram;
    for (const DiagramNode::Log& log : d.logs) {
      Location where = log.where;
      if (where.file.empty()) where.file = d.file.string();
      where.block_path = lv.owner < 0 ? std::string() : nodes_[lv.owner].path;
      const std::vector<std::string> parts = splitDots(log.signal);
      bool wellFormed = parts.size() >= 2;
      for (const auto& p : parts) wellFormed = wellFormed && !p.empty();
      if (!wellFormed)
        throw Error(ErrorCode::UnknownPort, where,
                    "log signal '" + log.signal + "' must be written 'block.port' (or "
                    "'superblock.block.port')");

      // The last part is the port, the one before it the block; any earlier part is a
      // SuperBlock to descend into.
      int level = static_cast<int>(&lv - levels_.data());
      int node = -1;
      for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
        const Level& here = levels_[level];
        auto it = here.ids.find(parts[k]);
        if (it == here.ids.end()) {
          const std::string scope =
              here.owner < 0 ? "the diagram" : "superblock '" + nodes_[here.owner].path + "'";
          throw Error(ErrorCode::UnknownPort, where,
                      "log signal '" + log.signal + "': no block '" + parts[k] + "' in " + scope +
                          didYouMean(parts[k], here.id_list));
        }
        node = it->second;
        if (k + 2 < parts.size()) {
          if (nodes_[node].role != NodeRole::SuperBlock)
            throw Error(ErrorCode::UnknownPort, where,
                        "log signal '" + log.signal + "': '" + nodes_[node].path +
                            "' is not a SuperBlock, so it has no block '" + parts[k + 1] + "'");
          level = nodes_[node].sub_level;
        }
      }
      const Node& n = nodes_[node];
      const std::string& port = parts.back();
      int source = -1;
      for (int p = 0; p < n.numOut() && source < 0; ++p)
        if (n.out_names[p] == port) source = out_slots_[n.out_base + p].source;
      for (int p = 0; p < n.numIn() && source < 0; ++p)
        if (n.in_names[p] == port) source = in_slots_[n.in_base + p].source;
      if (source < 0) {
        std::vector<std::string> all = n.out_names;
        all.insert(all.end(), n.in_names.begin(), n.in_names.end());
        throw Error(ErrorCode::UnknownPort, where,
                    "log signal '" + log.signal + "': block '" + n.path + "' (" + n.src->type +
                        ") has no port '" + port + "'" + didYouMean(port, all));
      }

      const int sig = out_slots_[source].signal;
      const ModelSignal& s = m.signal_list_[sig];
      const std::string base = lv.prefix + (log.name.empty() ? log.signal : log.name);
      for (int e = 0; e < s.width; ++e) {
        const std::string col = s.width == 1 ? base : base + "[" + std::to_string(e) + "]";
        auto [it, fresh] = taken.emplace(col, where.pointer);
        if (!fresh)
          throw Error(ErrorCode::ParamValue, where,
                      "log column '" + col + "' is already used by " + it->second +
                          "; give this log another name");
        m.log_columns_.push_back({col, log.group, log.signal, sig, s.offset + e});
      }
    }
  }
}

}  // namespace superblock
