// Finite-difference linearization of a compiled Model (see superblock/analysis/linearize.hpp).
#include "superblock/host/analysis/linearize.hpp"
#include "superblock/host/limits.hpp"
#include "superblock/sdk/internal_state.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "simulate/simulate_internal.hpp"  // makeIntegrator: the same integrators as simulate()

namespace superblock::analysis {

namespace {

// A slice of one of the model's storage vectors.
struct Slice {
  std::vector<double>* store;
  std::size_t offset;
  int width;
};

int totalWidth(const std::vector<Slice>& s) {
  int n = 0;
  for (const Slice& x : s) n += x.width;
  return n;
}

void write(const std::vector<Slice>& slices, const Eigen::VectorXd& v, int from = 0) {
  for (const Slice& s : slices)
    for (int i = 0; i < s.width; ++i) (*s.store)[s.offset + i] = v[from++];
}

Eigen::VectorXd read(const std::vector<Slice>& slices) {
  Eigen::VectorXd v(totalWidth(slices));
  int k = 0;
  for (const Slice& s : slices)
    for (int i = 0; i < s.width; ++i) v[k++] = (*s.store)[s.offset + i];
  return v;
}

void addLabels(std::vector<std::string>& labels, const std::string& name, int width) {
  if (width == 1) {
    labels.push_back(name);
    return;
  }
  for (int i = 0; i < width; ++i) labels.push_back(name + "[" + std::to_string(i) + "]");
}

// Central differences of f about v0, column j with step delta * max(1, |v0_j|).
Eigen::MatrixXd jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                         const Eigen::VectorXd& v0, double delta) {
  Eigen::MatrixXd J;
  for (Eigen::Index j = 0; j < v0.size(); ++j) {
    const double d = delta * std::max(1.0, std::abs(v0[j]));
    Eigen::VectorXd v = v0;
    v[j] = v0[j] + d;
    const Eigen::VectorXd fp = f(v);
    v[j] = v0[j] - d;
    const Eigen::VectorXd fm = f(v);
    if (J.size() == 0) J.resize(fp.size(), v0.size());
    J.col(j) = (fp - fm) / (2.0 * d);
  }
  return J;
}

const BlockNode* findNode(const DiagramNode& d, const std::string& path) {
  for (const BlockNode& b : d.blocks) {
    if (b.path == path) return &b;
    if (b.sub && path.compare(0, b.path.size() + 1, b.path + "/") == 0)
      if (const BlockNode* n = findNode(*b.sub, path)) return n;
  }
  return nullptr;
}

void collectPaths(const DiagramNode& d, std::vector<std::string>& out) {
  for (const BlockNode& b : d.blocks) {
    out.push_back(b.path);
    if (b.sub) collectPaths(*b.sub, out);
  }
}

class Linearizer {
 public:
  Linearizer(const DiagramNode& d, Model& m, const LinearizeOptions& o)
      : diagram_(d), m_(m), opt_(o), h_(m.baseStep()) {
    if (!(o.at >= 0.0) || !std::isfinite(o.at))
      throw Error(ErrorCode::Usage, {}, "--at expects a time >= 0 s");
    // Every perturbation simulates the --at ticks again: bounded, and llround of a huge value is undefined.
    if (o.at / h_ > static_cast<double>(limits::kMaxPeriodTicks))
      throw Error(ErrorCode::Usage, {},
                  "--at " + num(o.at) + " s is " + num(o.at / h_) + " base steps of " + num(h_) +
                      " s, above the limit of " + std::to_string(limits::kMaxPeriodTicks) +
                      " base steps that a linearization simulates per perturbation");
    n0_ = std::llround(o.at / h_);
    if (std::abs(static_cast<double>(n0_) * h_ - o.at) > 1e-9 * h_)
      throw Error(ErrorCode::Usage, {},
                  "--at " + num(o.at) + " s is not a multiple of the base step " + num(h_) + " s");
    if (!(o.delta > 0.0) || o.delta > 0.1)
      throw Error(ErrorCode::Usage, {}, "the finite-difference step must be in (0, 0.1]");
    integrator_ = makeIntegrator(m);
  }

  LinearModel run() {
    LinearModel lm = dispatch();
    for (const ModelBlock& b : m_.blocks()) {
      const bool inside = opt_.block.empty() || b.path == opt_.block ||
                          b.path.compare(0, opt_.block.size() + 1, opt_.block + "/") == 0;
      if (inside && dynamic_cast<const InternalState*>(b.block.get())) lm.frozen.push_back(b.path);
    }
    return lm;
  }

 private:
  static std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
  }

  LinearModel dispatch() {
    if (!opt_.block.empty()) return block();
    for (const ModelBlock& b : m_.blocks())
      if (b.sample_time.isDiscrete()) return sampled();
    return continuous();
  }

  StepContext major(std::int64_t n) const { return {static_cast<double>(n) * h_, true, n}; }

  // initialize(), then the step loop up to (not including) the outputs of tick n.
  void prepare(std::int64_t n) {
    m_.initialize();
    for (std::int64_t k = 0; k < n; ++k) step(k);
  }
  void step(std::int64_t k) {
    const StepContext ctx = major(k);
    m_.outputs(ctx);
    m_.updates(ctx);
    advance(ctx.t, k);
  }
  // Over one base step. A variable-step solver's own steps inside it are not major steps here:
  // the operating point is reached by the grid's major steps only.
  void advance(double t, std::int64_t k) {
    if (m_.continuousStates().empty()) return;
    integrator_->restart(t);
    const double t1 = static_cast<double>(k + 1) * h_;
    for (double at = t; at < t1;) at = integrator_->step(at, t1, k);
  }

  Slice signalSlice(int signal) {
    const ModelSignal& s = m_.signal(signal);
    return {&m_.signalBuffer(), s.offset, s.width};
  }

  void rootPorts(std::vector<Slice>& u, std::vector<Slice>& y, LinearModel& lm) {
    for (int i : m_.rootInports()) {
      const ModelBlock& b = m_.blocks()[i];
      u.push_back(signalSlice(b.outputs[0]));
      addLabels(lm.inputs, b.path, u.back().width);
    }
    for (int i : m_.rootOutports()) {
      const ModelBlock& b = m_.blocks()[i];
      y.push_back(signalSlice(b.inputs[0]));
      addLabels(lm.outputs, b.path, y.back().width);
    }
  }

  std::vector<Slice> continuousStates(LinearModel& lm, const std::vector<int>& which) {
    std::vector<Slice> x;
    for (int i : which) {
      const ModelBlock& b = m_.blocks()[i];
      if (b.nx == 0) continue;
      x.push_back({&m_.continuousStates(), static_cast<std::size_t>(b.x_offset), b.nx});
      addLabels(lm.states, b.path + ".x", b.nx);
    }
    return x;
  }

  std::vector<int> allBlocks() const {
    std::vector<int> v(m_.blocks().size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<int>(i);
    return v;
  }

  // Splits a Jacobian of [f; g] by [x, u] into the four matrices.
  static void split(const Eigen::MatrixXd& J, int nx, int nu, int nf, LinearModel& lm) {
    const int ny = static_cast<int>(J.rows()) - nf;
    lm.A = J.block(0, 0, nf, nx);
    lm.B = J.block(0, nx, nf, nu);
    lm.C = J.block(nf, 0, ny, nx);
    lm.D = J.block(nf, nx, ny, nu);
  }

  LinearModel continuous() {
    LinearModel lm;
    lm.at = opt_.at;
    std::vector<Slice> u, y;
    rootPorts(u, y, lm);
    std::vector<Slice> x = continuousStates(lm, allBlocks());
    continuousJacobian(x, u, y, lm, [&](const StepContext& stage) {
      m_.outputs(stage);
      m_.derivatives(stage);
    });
    return lm;
  }

  // A, B, C, D = d(dx, y)/d(x, u) by central differences about the point at opt_.at, with
  // `evaluate` running the outputs and derivatives of the blocks concerned at a solver stage.
  template <class Evaluate>
  void continuousJacobian(const std::vector<Slice>& x, const std::vector<Slice>& u,
                          const std::vector<Slice>& y, LinearModel& lm, Evaluate evaluate) {
    const int nx = totalWidth(x), nu = totalWidth(u);
    prepare(n0_);
    m_.outputs(major(n0_));
    const StepContext stage{opt_.at, false, n0_};
    std::vector<Slice> dx = x;
    for (Slice& s : dx) s.store = &m_.stateDerivatives();
    auto f = [&](const Eigen::VectorXd& v) {
      write(x, v, 0);
      write(u, v, nx);
      evaluate(stage);
      Eigen::VectorXd r(nx + totalWidth(y));
      r << read(dx), read(y);
      return r;
    };
    Eigen::VectorXd v0(nx + nu);
    v0 << read(x), read(u);
    split(jacobian(f, v0, opt_.delta), nx, nu, nx, lm);
    f(v0);
  }

  LinearModel sampled() {
    LinearModel lm;
    lm.discrete = true;
    lm.at = opt_.at;
    std::int64_t frame = 0;
    for (const ModelBlock& b : m_.blocks())
      if (b.sample_time.isDiscrete()) frame = std::max(frame, b.period_ticks);
    if (frame > limits::kMaxPeriodTicks)  // compile() refuses such periods; a guard for other models
      throw Error(ErrorCode::SampleTime, {},
                  "the linearization frame is " + std::to_string(frame) + " base steps, above the limit of " +
                      std::to_string(limits::kMaxPeriodTicks));
    for (const ModelBlock& b : m_.blocks()) {
      if (!b.sample_time.isDiscrete()) continue;
      if (frame % b.period_ticks != 0)
        throw Error(ErrorCode::SampleTime, b.where,
                    "the sample period " + num(b.sample_time.period) + " s does not divide the frame " +
                        num(frame * h_) + " s (the largest discrete period): no sampled-data map "
                        "over a common frame");
      if (n0_ < b.offset_ticks || (n0_ - b.offset_ticks) % b.period_ticks != 0)
        throw Error(ErrorCode::SampleTime, b.where,
                    "the block does not run at t = " + num(opt_.at) +
                        " s; linearize at a time where every discrete block has a sample hit");
    }
    lm.period = static_cast<double>(frame) * h_;
    std::vector<Slice> u, y;
    rootPorts(u, y, lm);
    std::vector<Slice> z = continuousStates(lm, allBlocks());
    for (const ModelBlock& b : m_.blocks()) {
      if (b.nxd == 0) continue;
      z.push_back({&m_.discreteStates(), static_cast<std::size_t>(b.xd_offset), b.nxd});
      addLabels(lm.states, b.path + ".xd", b.nxd);
    }
    const int nz = totalWidth(z), nu = totalWidth(u);
    auto f = [&](const Eigen::VectorXd& v) {
      prepare(n0_);
      write(z, v, 0);
      write(u, v, nz);
      Eigen::VectorXd r(nz + totalWidth(y));
      for (std::int64_t k = n0_; k < n0_ + frame; ++k) {
        if (k == n0_) {
          m_.outputs(major(k));
          r.tail(totalWidth(y)) = read(y);
          m_.updates(major(k));
          advance(major(k).t, k);
        } else {
          step(k);
        }
      }
      r.head(nz) = read(z);
      return r;
    };
    prepare(n0_);
    Eigen::VectorXd v0(nz + nu);
    v0 << read(z), read(u);
    split(jacobian(f, v0, opt_.delta), nz, nu, nz, lm);
    return lm;
  }

  LinearModel block() {
    const std::string& path = opt_.block;
    std::vector<int> inner;
    for (int i : m_.order()) {
      const std::string& p = m_.blocks()[i].path;
      if (p == path || p.compare(0, path.size() + 1, path + "/") == 0) inner.push_back(i);
    }
    const BlockNode* node = findNode(diagram_, path);
    if (inner.empty() || !node) {
      std::vector<std::string> paths;
      collectPaths(diagram_, paths);
      throw Error(ErrorCode::Usage, {},
                  "--block '" + path + "': no such block in the diagram" + didYouMean(path, paths));
    }
    for (int i : inner) {
      const ModelBlock& b = m_.blocks()[i];
      if (b.sample_time.isDiscrete())
        throw Error(ErrorCode::Usage, b.where,
                    "--block '" + path + "' contains the discrete block '" + b.path +
                        "': --block gives continuous models only; linearize the whole diagram for "
                        "the sampled-data map");
    }
    LinearModel lm;
    lm.at = opt_.at;
    // Ports: a leaf block's own, or the superblock's Inport/Outport ids in the order written.
    std::vector<std::pair<std::string, int>> ins, outs;
    if (node->sub) {
      for (const BlockNode& b : node->sub->blocks) {
        if (b.type != "Inport" && b.type != "Outport") continue;
        const int s = m_.findSignal(path + "." + b.id);
        if (s < 0)
          throw Error(ErrorCode::Internal, node->where, "superblock port '" + b.id + "' has no signal");
        (b.type == "Inport" ? ins : outs).push_back({b.id, s});
      }
    } else {
      const ModelBlock& b = m_.blocks()[inner.front()];
      for (std::size_t i = 0; i < b.inputs.size(); ++i)
        ins.push_back({b.block->inputs()[i].name, b.inputs[i]});
      for (std::size_t j = 0; j < b.outputs.size(); ++j)
        outs.push_back({b.block->outputs()[j].name, b.outputs[j]});
    }
    std::vector<Slice> u = selectPorts(ins, opt_.inputs, "input", lm.inputs);
    std::vector<Slice> y = selectPorts(outs, opt_.outputs, "output", lm.outputs);
    std::vector<Slice> x = continuousStates(lm, inner);
    continuousJacobian(x, u, y, lm, [&](const StepContext& stage) {
      for (int i : inner) {
        ModelBlock& b = m_.block(i);
        if (!b.sample_time.isContinuous()) continue;
        try {
          b.block->output(stage);
        } catch (const Error&) {
          throw;
        } catch (const std::exception& e) {
          throw Error(ErrorCode::BlockFailure, b.where, e.what());
        }
      }
      for (int i : inner)
        if (m_.blocks()[i].nx > 0) m_.block(i).block->derivatives(stage);
    });
    return lm;
  }

  std::vector<Slice> selectPorts(const std::vector<std::pair<std::string, int>>& ports,
                                 const std::vector<std::string>& wanted, const char* what,
                                 std::vector<std::string>& labels) {
    std::vector<Slice> out;
    std::vector<std::string> names;
    for (const auto& p : ports) names.push_back(p.first);
    for (const std::string& w : wanted)
      if (std::find(names.begin(), names.end(), w) == names.end()) {
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
        throw Error(ErrorCode::Usage, {},
                    "--block '" + opt_.block + "' has no " + what + " port '" + w + "' (ports: " +
                        list + ")" + didYouMean(w, names));
      }
    for (const auto& p : ports) {
      if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), p.first) == wanted.end())
        continue;
      out.push_back(signalSlice(p.second));
      addLabels(labels, opt_.block + "." + p.first, out.back().width);
    }
    return out;
  }

  const DiagramNode& diagram_;
  Model& m_;
  LinearizeOptions opt_;
  double h_;
  std::int64_t n0_ = 0;
  std::unique_ptr<Integrator> integrator_;
};

}  // namespace

LinearModel linearize(const DiagramNode& diagram, Model& model, const LinearizeOptions& options) {
  Linearizer lin(diagram, model, options);
  try {
    return lin.run();
  } catch (const Error& e) {
    const Location& l = e.where();
    const int b = model.currentBlock();
    if (l.file.empty() && l.pointer.empty() && l.block_path.empty() && b >= 0 &&
        e.code() != ErrorCode::Usage)
      throw Error(e.code(), model.blocks()[b].where, e.message());
    throw;
  } catch (const std::exception& e) {
    const int b = model.currentBlock();
    throw Error(ErrorCode::BlockFailure, b >= 0 ? model.blocks()[b].where : Location{},
                std::string("while linearizing: ") + e.what());
  }
}

std::vector<std::complex<double>> eigenvaluesByModulus(const Eigen::MatrixXd& A) {
  std::vector<std::complex<double>> v;
  if (A.size() == 0) return v;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  if (es.info() != Eigen::Success)
    throw Error(ErrorCode::Numerical, {}, "the eigenvalue iteration did not converge");
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) v.push_back(es.eigenvalues()[i]);
  sortByModulus(v);
  return v;
}

void sortByModulus(std::vector<std::complex<double>>& v) {
  // Conjugates differ in modulus by rounding only: compare moduli with a tolerance, then imag.
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    const double ma = std::abs(a), mb = std::abs(b);
    if (std::abs(ma - mb) > 1e-12 * std::max(1.0, std::max(ma, mb))) return ma < mb;
    if (a.real() != b.real()) return a.real() < b.real();
    return a.imag() < b.imag();
  });
}

}  // namespace superblock::analysis
