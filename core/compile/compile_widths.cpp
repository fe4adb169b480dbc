// Width inference: Block::inferWidths of every block (a worklist across connections), equality
// across every connection and every Inport/Outport alias, repeated until nothing changes; then
// every executing port must be known.
#include "compile/compile_internal.hpp"
#include "superblock/host/limits.hpp"

#include <algorithm>
#include <deque>
#include <functional>

namespace superblock {

namespace {
std::string widthText(int w) { return w < 0 ? "?" : std::to_string(w); }
}  // namespace

// "block.port" of the executing output behind output slot `out` (through superblock ports and
// their Inport/Outport aliases), or "" when nothing drives it.
std::string Compiler::producerOf(int out) const {
  for (std::size_t hops = 0; out >= 0 && hops <= nodes_.size(); ++hops) {
    const OutSlot& o = out_slots_[static_cast<std::size_t>(out)];
    const Node& n = nodes_[static_cast<std::size_t>(o.node)];
    if (n.role == NodeRole::SuperBlock) {
      out = in_slots_[nodes_[n.port_nodes_out[o.port]].in_base].driver;
    } else if (n.role == NodeRole::InnerInport) {
      int next = -1;
      for (const Node& sb : nodes_)
        for (std::size_t k = 0; k < sb.port_nodes_in.size(); ++k)
          if (&nodes_[sb.port_nodes_in[k]] == &n) next = in_slots_[sb.in_base + k].driver;
      out = next;
    } else {
      return n.path + "." + n.out_names[o.port];
    }
  }
  return "";
}

void Compiler::inferWidths() {
  std::vector<int> in, out;
  auto portWidths = [&](const Node& n) {
    std::string s;
    for (int p = 0; p < n.numIn(); ++p)
      s += (s.empty() ? "" : ", ") + n.in_names[p] + "=" + widthText(in_slots_[n.in_base + p].width);
    s += " -> ";
    for (int p = 0; p < n.numOut(); ++p)
      s += (p ? ", " : "") + n.out_names[p] + "=" + widthText(out_slots_[n.out_base + p].width);
    return s;
  };

  // Consumers of each output slot, so that a width found by a block reaches its neighbours at
  // once: a worklist instead of one hop per round keeps long chains linear (10,000 blocks).
  std::vector<std::vector<int>> consumers(out_slots_.size());
  for (std::size_t i = 0; i < in_slots_.size(); ++i)
    if (in_slots_[i].driver >= 0) consumers[in_slots_[i].driver].push_back(static_cast<int>(i));
  std::vector<char> queued(nodes_.size(), 0);
  std::deque<int> work;
  auto enqueue = [&](int node) {
    if (node < 0 || !nodes_[node].block || queued[node]) return;
    queued[node] = 1;
    work.push_back(node);
  };

  // Propagates until nothing changes (a width error on a conflict).
  const auto settle = [&] {
    for (int round = 0;; ++round) {
      if (round > 100000)
        throw Error(ErrorCode::Internal, {}, "width inference does not settle");
      bool changed = false;
      // Round 0 only collects what every block declares, so that a conflict between two declared
      // widths is reported on the connection, naming both ends; later rounds propagate.
      const bool propagate = round > 0;

      for (std::size_t i = 0; i < nodes_.size(); ++i) enqueue(static_cast<int>(i));
      while (!work.empty()) {
        const int idx = work.front();
        work.pop_front();
        queued[idx] = 0;
        Node& n = nodes_[idx];
        in.resize(n.numIn());
        out.resize(n.numOut());
        for (int p = 0; p < n.numIn(); ++p) in[p] = in_slots_[n.in_base + p].width;
        for (int p = 0; p < n.numOut(); ++p) out[p] = out_slots_[n.out_base + p].width;
        Widths w(in, out);
        try {
          n.block->inferWidths(w);
        } catch (const Error& e) {
          const Location& l = e.where();
          if (l.file.empty() && l.pointer.empty() && l.block_path.empty())
            throw Error(e.code(), n.where,
                        "block type '" + n.src->type + "': " + e.message() + " (widths " +
                            portWidths(n) + ")");
          // A mismatch on an input: name the block and port that produce its signal too.
          if (e.code() == ErrorCode::Width && e.port() >= 0 && e.port() < n.numIn())
            if (const std::string from = producerOf(in_slots_[n.in_base + e.port()].driver); !from.empty())
              throw Error(e.code(), l, e.message() + " ('" + n.in_names[e.port()] + "' is fed by '" + from + "')");
          throw;
        } catch (const std::exception& e) {
          throw Error(ErrorCode::Plugin, n.where,
                      "block type '" + n.src->type + "' (plugin '" +
                          registry_.pluginOf(n.src->type) + "') failed to infer widths: " + e.what());
        }
        // Before any storage of that width exists (a 10-byte width can ask for gigabytes).
        for (int p = 0; p < n.numIn() + n.numOut(); ++p) {
          const bool input = p < n.numIn();
          const int width = input ? in[p] : out[p - n.numIn()];
          if (width > limits::kMaxWidth)
            throw Error(ErrorCode::Width, n.where,
                        "block '" + n.path + "': " + (input ? "input '" : "output '") +
                            (input ? n.in_names[p] : n.out_names[p - n.numIn()]) + "' would have width " +
                            std::to_string(width) + ", above the limit of " + std::to_string(limits::kMaxWidth) +
                            " elements of one signal");
        }
        for (int p = 0; p < n.numIn(); ++p) {
          InSlot& slot = in_slots_[n.in_base + p];
          int& s = slot.width;
          if (s != in[p]) {
            if (s >= 0 || in[p] < 0)
              throw Error(ErrorCode::Plugin, n.where,
                          "block type '" + n.src->type + "' changed the known width of input '" +
                              n.in_names[p] + "'");
            s = in[p];
            changed = true;
            // Backwards to the driver (a mismatch is reported by the connection pass below).
            if (propagate && slot.driver >= 0 && out_slots_[slot.driver].width < 0) {
              out_slots_[slot.driver].width = s;
              enqueue(out_slots_[slot.driver].node);
              for (int c : consumers[slot.driver]) enqueue(in_slots_[c].node);
            }
          }
        }
        for (int p = 0; p < n.numOut(); ++p) {
          int& s = out_slots_[n.out_base + p].width;
          if (s != out[p]) {
            if (s >= 0 || out[p] < 0)
              throw Error(ErrorCode::Plugin, n.where,
                          "block type '" + n.src->type + "' changed the known width of output '" +
                              n.out_names[p] + "'");
            s = out[p];
            changed = true;
            if (propagate)
              for (int c : consumers[n.out_base + p])
                if (in_slots_[c].width < 0) {
                  in_slots_[c].width = s;
                  enqueue(in_slots_[c].node);
                }
          }
        }
      }

      // Aliases first (a superblock port and the Inport/Outport that defines it), so that a
      // conflict shows up on a connection, naming both of its ends.
      auto alias = [&](int& outside, int& inside, const Node& sb, const Node& port, bool input) {
        if (outside == inside) return;
        if (outside >= 0 && inside >= 0)
          throw Error(ErrorCode::Width, port.where,
                      std::string(input ? "input" : "output") + " '" + port.src->id +
                          "' of superblock '" + sb.path + "' has width " + std::to_string(outside) +
                          " outside but its " + (input ? "Inport" : "Outport") + " '" + port.path +
                          "' has width " + std::to_string(inside));
        (outside < 0 ? outside : inside) = std::max(outside, inside);
        changed = true;
      };
      for (Node& n : nodes_) {
        if (n.role != NodeRole::SuperBlock) continue;
        for (int k = 0; k < n.numIn(); ++k) {
          const Node& p = nodes_[n.port_nodes_in[k]];
          alias(in_slots_[n.in_base + k].width, out_slots_[p.out_base].width, n, p, true);
        }
        for (int k = 0; k < n.numOut(); ++k) {
          const Node& p = nodes_[n.port_nodes_out[k]];
          alias(out_slots_[n.out_base + k].width, in_slots_[p.in_base].width, n, p, false);
        }
      }

      // Connections: both ends carry the same signal.
      for (InSlot& s : in_slots_) {
        OutSlot& o = out_slots_[s.driver];
        if (s.width == o.width) continue;
        if (s.width >= 0 && o.width >= 0) {
          const Node& tn = nodes_[s.node];
          Location l = s.conn->where;
          if (l.file.empty()) l.file = levels_[tn.level].diagram->file.string();
          l.block_path = tn.path;
          throw Error(ErrorCode::Width, l,
                      "width mismatch on " + s.conn->where.pointer + ": '" + s.conn->from +
                          "' has width " + std::to_string(o.width) + " but '" + s.conn->to +
                          "' has width " + std::to_string(s.width));
        }
        (s.width < 0 ? s.width : o.width) = std::max(s.width, o.width);
        changed = true;
      }
      if (!changed) break;
    }
  };
  settle();
  guessLoopWidths(settle);

  // The nearest Inport upstream of an input slot, for the hint.
  auto inportUpstream = [&](int in_slot) -> const Node* {
    for (int guard = 0; guard < static_cast<int>(out_slots_.size()) + 1; ++guard) {
      const OutSlot& o = out_slots_[in_slots_[in_slot].driver];
      const Node& n = nodes_[o.node];
      if (n.role == NodeRole::RootInport || n.role == NodeRole::InnerInport) return &n;
      if (n.role != NodeRole::SuperBlock) return nullptr;
      in_slot = nodes_[n.port_nodes_out[o.port]].in_base;
    }
    return nullptr;
  };
  auto unknown = [&](const Node& n, const std::string& port, const Node* inport) {
    const std::string hint =
        inport ? "give Inport '" + inport->path + "' a width or connect it to a block of known width"
               : "connect it to a block of known width or give the block a width parameter";
    throw Error(ErrorCode::Width, n.where,
                "cannot infer the width of '" + n.path + "." + port + "'; " + hint);
  };
  for (int i : exec_) {
    const Node& n = nodes_[i];
    for (int p = 0; p < n.numOut(); ++p)
      if (out_slots_[n.out_base + p].width < 0)
        unknown(n, n.out_names[p], n.role == NodeRole::RootInport ? &n : nullptr);
    for (int p = 0; p < n.numIn(); ++p)
      if (in_slots_[n.in_base + p].width < 0)
        unknown(n, n.in_names[p], inportUpstream(n.in_base + p));
  }

  // Blocks may ask inputWidth()/outputWidth() from now on (feedthrough, state counts); the data
  // pointers are bound by the plan.
  for (int i : exec_) {
    Node& n = nodes_[i];
    for (int p = 0; p < n.numIn(); ++p) n.block->bindInput(p, nullptr, in_slots_[n.in_base + p].width);
    for (int p = 0; p < n.numOut(); ++p)
      n.block->bindOutput(p, nullptr, out_slots_[n.out_base + p].width);
  }
}

// A cycle of signals whose widths are all unknown (a Constant into a Sum fed back through a Gain)
// is consistent with any width: every block on it only ties its width to the others. The block
// where a known signal enters the cycle gives the guess, the widest of its known inputs; the guess
// stands when propagating it contradicts nothing, else the cycle's widths stay unknown (an error).
void Compiler::guessLoopWidths(const std::function<void()>& settle) {
  std::vector<std::vector<int>> consumers(out_slots_.size());
  for (std::size_t i = 0; i < in_slots_.size(); ++i)
    if (in_slots_[i].driver >= 0) consumers[in_slots_[i].driver].push_back(static_cast<int>(i));
  // The output slots an input slot's signal continues as: through a superblock port to its
  // Inport, through an Outport to its superblock's output, through a block to each of its outputs.
  const auto next = [&](int in_slot, std::vector<int>& to) {
    const InSlot& s = in_slots_[in_slot];
    const Node& n = nodes_[s.node];
    if (n.role == NodeRole::SuperBlock) {
      to.push_back(nodes_[n.port_nodes_in[s.port]].out_base);
    } else if (n.role == NodeRole::InnerOutport) {
      const int owner = levels_[n.level].owner;
      if (owner >= 0) to.push_back(nodes_[owner].out_base + n.port_index);
    } else {
      for (int p = 0; p < n.numOut(); ++p) to.push_back(n.out_base + p);
    }
  };
  // Whether output slot `target` is reached from the outputs of `node` along unknown widths.
  std::vector<char> seen(out_slots_.size());
  std::vector<int> work, to;
  const auto onCycle = [&](const Node& n, int target) {
    std::fill(seen.begin(), seen.end(), 0);
    work.clear();
    for (int p = 0; p < n.numOut(); ++p)
      if (out_slots_[n.out_base + p].width < 0) work.push_back(n.out_base + p), seen[n.out_base + p] = 1;
    while (!work.empty()) {
      const int o = work.back();
      work.pop_back();
      if (o == target) return true;
      for (int c : consumers[o]) {
        if (in_slots_[c].width >= 0) continue;
        to.clear();
        next(c, to);
        for (int t : to)
          if (!seen[t] && out_slots_[t].width < 0) seen[t] = 1, work.push_back(t);
      }
    }
    return false;
  };

  std::vector<int> in_saved(in_slots_.size()), out_saved(out_slots_.size());
  for (;;) {
    int slot = -1, guess = -1;
    for (const Node& n : nodes_) {
      if (n.role != NodeRole::Block || slot >= 0) continue;
      int known = -1;
      for (int p = 0; p < n.numIn(); ++p) known = std::max(known, in_slots_[n.in_base + p].width);
      if (known < 0) continue;
      for (int p = 0; p < n.numIn() && slot < 0; ++p) {
        const InSlot& s = in_slots_[n.in_base + p];
        if (s.width < 0 && s.driver >= 0 && onCycle(n, s.driver)) slot = n.in_base + p, guess = known;
      }
    }
    if (slot < 0) return;
    for (std::size_t i = 0; i < in_slots_.size(); ++i) in_saved[i] = in_slots_[i].width;
    for (std::size_t i = 0; i < out_slots_.size(); ++i) out_saved[i] = out_slots_[i].width;
    try {
      in_slots_[slot].width = guess;
      settle();
    } catch (const Error& e) {
      if (e.code() != ErrorCode::Width) throw;
      // The guess contradicts the cycle: its widths are not free after all; report them unknown.
      for (std::size_t i = 0; i < in_slots_.size(); ++i) in_slots_[i].width = in_saved[i];
      for (std::size_t i = 0; i < out_slots_.size(); ++i) out_slots_[i].width = out_saved[i];
      return;
    }
  }
}

}  // namespace superblock
