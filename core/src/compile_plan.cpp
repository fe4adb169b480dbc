// The plan: the executing blocks in Model order, one contiguous buffer for all output signals and
// one each for X, dX and Xd, every Block bound to its slices once, and the index lists the step
// loop walks (so it never tests a block's kind by name).
#include "compile_internal.hpp"

namespace superblock {

namespace {

std::uint64_t fnv1a64(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

void Compiler::allocate() {
  Model& m = *model_;
  const int count = static_cast<int>(exec_.size());
  m.blocks_.clear();
  m.blocks_.reserve(count);

  std::size_t nsig = 0;
  int nx = 0, nxd = 0;
  for (int f = 0; f < count; ++f) {
    Node& n = nodes_[exec_[f]];
    ModelBlock mb;
    mb.path = n.path;
    mb.type = n.src->type;
    mb.plugin = registry_.pluginOf(mb.type);
    mb.where = n.where;
    mb.rule = n.info->sample_time;
    mb.sample_time = rate_[f];
    mb.period_ticks = period_ticks_[f];
    mb.offset_ticks = offset_ticks_[f];
    mb.seed = splitmix64(m.sim_.seed ^ fnv1a64(n.path));

    for (int p = 0; p < n.numOut(); ++p) {
      OutSlot& o = out_slots_[n.out_base + p];
      o.signal = static_cast<int>(m.signal_list_.size());
      m.signal_list_.push_back({n.path + "." + n.out_names[p], f, p, nsig, o.width});
      mb.outputs.push_back(o.signal);
      nsig += static_cast<std::size_t>(o.width);
    }
    const int bx = n.block->continuousStates();
    const int bxd = n.block->discreteStates();
    if (bx < 0 || bxd < 0)
      throw Error(ErrorCode::Plugin, n.where,
                  "block type '" + mb.type + "' reports a negative number of states");
    mb.x_offset = nx;
    mb.nx = bx;
    mb.xd_offset = nxd;
    mb.nxd = bxd;
    nx += bx;
    nxd += bxd;
    if (n.role == NodeRole::RootInport) m.root_inports_.push_back(f);
    if (n.role == NodeRole::RootOutport) m.root_outports_.push_back(f);
    mb.block = std::move(n.block);
    m.block_index_[mb.path] = f;
    m.blocks_.push_back(std::move(mb));
  }
  for (int f = 0; f < count; ++f) {
    const Node& n = nodes_[exec_[f]];
    for (int p = 0; p < n.numIn(); ++p)
      m.blocks_[f].inputs.push_back(out_slots_[in_slots_[n.in_base + p].source].signal);
  }

  // Storage: sized once, never resized afterwards (the blocks hold pointers into it).
  m.signals_.assign(nsig, 0.0);
  m.x_.assign(nx, 0.0);
  m.dx_.assign(nx, 0.0);
  m.xd_.assign(nxd, 0.0);
  for (ModelBlock& mb : m.blocks_) {
    for (int j = 0; j < static_cast<int>(mb.outputs.size()); ++j) {
      const ModelSignal& s = m.signal_list_[mb.outputs[j]];
      mb.block->bindOutput(j, m.signals_.data() + s.offset, s.width);
    }
    for (int i = 0; i < static_cast<int>(mb.inputs.size()); ++i) {
      const ModelSignal& s = m.signal_list_[mb.inputs[i]];
      mb.block->bindInput(i, m.signals_.data() + s.offset, s.width);
    }
    mb.block->bindStates(mb.nx ? m.x_.data() + mb.x_offset : nullptr,
                         mb.nx ? m.dx_.data() + mb.x_offset : nullptr,
                         mb.nxd ? m.xd_.data() + mb.xd_offset : nullptr);
  }

  // Index lists for the step loop.
  m.order_ = order_;
  m.major_list_ = order_;
  for (int f : order_) {
    const ModelBlock& mb = m.blocks_[f];
    if (mb.sample_time.isContinuous()) m.minor_list_.push_back(f);
    if (mb.sample_time.isContinuous() || mb.sample_time.isDiscrete()) m.update_list_.push_back(f);
    if (mb.nx > 0) m.deriv_list_.push_back(f);
  }

  // Every named port, resolved to the signal behind it.
  for (const Node& n : nodes_) {
    for (int p = 0; p < n.numOut(); ++p)
      m.signal_index_.emplace(n.path + "." + n.out_names[p],
                              out_slots_[out_slots_[n.out_base + p].source].signal);
    for (int p = 0; p < n.numIn(); ++p)
      m.signal_index_.emplace(n.path + "." + n.in_names[p],
                              out_slots_[in_slots_[n.in_base + p].source].signal);
  }
}

}  // namespace superblock
