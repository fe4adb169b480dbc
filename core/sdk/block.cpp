#include "superblock/sdk/block.hpp"
#include "superblock/host/limits.hpp"

#include "superblock/sdk/codegen.hpp"
#include "superblock/sdk/declare.hpp"
#include "superblock/sdk/instance_rate.hpp"
#include "superblock/sdk/internal_state.hpp"
#include "superblock/sdk/process_bound.hpp"
#include "superblock/sdk/step_hints.hpp"

namespace superblock {

namespace {

// The width a declared port has by itself (fixed or computed by the instance), or -1.
int declaredWidth(const detail::PortRule& r, const Block& b, int fixed_spec) {
  if (fixed_spec >= 0) return fixed_spec;
  if (r.fixed >= 0) return r.fixed;
  return r.width ? r.width(b) : -1;
}

std::string widthReason(const detail::PortRule& r, const std::string& port, int n) {
  if (!r.width_doc.empty()) return "the width of '" + port + "' is " + r.width_doc + " (" + std::to_string(n) + ")";
  return n == 1 ? "'" + port + "' is a scalar" : "'" + port + "' has width " + std::to_string(n);
}

}  // namespace

void Block::inferWidths(Widths& w) {
  const bool settled = ++rounds_ > 1;
  if (!rules_) {
    for (int i = 0; i < static_cast<int>(inputs_.size()); ++i)
      if (inputs_[i].width >= 0) w.setIn(i, inputs_[i].width);
    for (int j = 0; j < static_cast<int>(outputs_.size()); ++j)
      if (outputs_[j].width >= 0) w.setOut(j, outputs_[j].width);
    return;
  }
  auto find = [](const std::vector<PortSpec>& ports, const std::string& name) {
    for (int k = 0; k < static_cast<int>(ports.size()); ++k)
      if (ports[k].name == name) return k;
    return -1;
  };
  for (int i = 0; i < static_cast<int>(inputs_.size()); ++i) {
    const detail::PortRule& r = *in_rules_[i];
    const std::string& name = inputs_[i].name;
    if (const int n = declaredWidth(r, *this, inputs_[i].width); n >= 0)
      requireIn(w, i, n, where_, name, widthReason(r, name, n), settled);
    if (r.same_as.empty()) continue;
    if (const int j = find(outputs_, r.same_as); j >= 0)
      sameWidth(w, i, j, -1, where_, name, r.same_as, "");
    else if (const int k = find(inputs_, r.same_as); k >= 0 && w.in(k) >= 0)
      requireIn(w, i, w.in(k), where_, name, "'" + name + "' and '" + r.same_as + "' have one width");
  }
  for (int j = 0; j < static_cast<int>(outputs_.size()); ++j) {
    const detail::PortRule& r = *out_rules_[j];
    const std::string& name = outputs_[j].name;
    if (const int n = declaredWidth(r, *this, outputs_[j].width); n >= 0) requireOut(w, j, n, where_, name, widthReason(r, name, n));
    if (r.same_as.empty()) continue;
    if (const int i = find(inputs_, r.same_as); i >= 0)
      sameWidth(w, i, j, -1, where_, r.same_as, name, "");
    else if (const int k = find(outputs_, r.same_as); k >= 0 && w.out(k) >= 0)
      requireOut(w, j, w.out(k), where_, name, "'" + name + "' and '" + r.same_as + "' have one width");
  }
}

bool Block::feedthrough(int input, int output) const {
  if (!rules_ || !rules_->feed_declared) return true;
  const std::string& in = in_rules_.at(input)->name;
  const std::string& out = out_rules_.at(output)->name;
  for (const detail::FeedRule& f : rules_->feeds)
    if ((f.output.empty() || f.output == out) && (f.input.empty() || f.input == in) && (!f.when || f.when(*this)))
      return true;
  return false;
}

int Block::continuousStates() const { return rules_ && rules_->continuous.count ? rules_->continuous.count(*this) : 0; }
int Block::zeroCrossings() const {
  return rules_ && rules_->zero_crossings.count ? rules_->zero_crossings.count(*this) : 0;
}
bool Block::timeEvents() const { return rules_ && !rules_->time_events.empty(); }
bool Block::carriesStates(int output) const { return rules_ && out_rules_.at(output)->states; }

const char* eventKindName(EventKind k) {
  switch (k) {
    case EventKind::ZeroCrossing: return "zero_crossing";
    case EventKind::Reset: return "reset";
    case EventKind::Enable: return "enable";
    case EventKind::Disable: return "disable";
    case EventKind::Trigger: return "trigger";
    case EventKind::TimeEvent: return "time_event";
    case EventKind::Stop: return "stop";
  }
  return "event";
}

int Block::discreteStates() const { return rules_ && rules_->discrete.count ? rules_->discrete.count(*this) : 0; }

nlohmann::json Block::metrics() const {
  if (!rules_) return nullptr;
  nlohmann::json out = nlohmann::json::object();
  for (const detail::MetricRule& m : rules_->metrics)
    if (!m.when || m.when(*this)) out[m.name] = m.value(*this);
  return out.empty() ? nlohmann::json(nullptr) : out;
}

void Block::bindInput(int i, const double* data, int width) {
  in_ptr_.at(i) = data;
  in_width_.at(i) = width;
}

void Block::bindOutput(int j, double* data, int width) {
  out_ptr_.at(j) = data;
  out_width_.at(j) = width;
}

void Block::bindStates(double* x, double* dx, int nx, double* xd, int nxd) {
  x_ = x;
  dx_ = dx;
  xd_ = xd;
  nx_ = nx;
  nxd_ = nxd;
}

namespace detail {

void declarationError(const std::string& type, const std::string& message) {
  throw Error(ErrorCode::Plugin, {}, "the declaration of block type '" + type + "': " + message);
}

void checkLimits(const Params& params, const ParamSpec& spec) {
  if (!spec.min && !spec.max) return;
  const ParamValue& v = params.value(spec.name);
  const Eigen::MatrixXd& m = v.number;
  for (Eigen::Index k = 0; k < m.size(); ++k) {
    const double x = m(k / m.cols(), k % m.cols());
    const std::string at = m.size() > 1 ? "[" + std::to_string(k) + "]" : "";
    auto bad = [&](const char* op, double bound) {
      params.fail(spec.name, spec.name + at + " = " + num(x) + "; expected " + op + " " + num(bound) +
                                 (spec.unit.empty() ? "" : " " + spec.unit));
    };
    if (spec.min && !(spec.min_exclusive ? x > *spec.min : x >= *spec.min)) bad(spec.min_exclusive ? ">" : ">=", *spec.min);
    if (spec.max && !(spec.max_exclusive ? x < *spec.max : x <= *spec.max)) bad(spec.max_exclusive ? "<" : "<=", *spec.max);
  }
}

void configure(Block& b, const std::shared_ptr<const TypeRules>& rules, const Params& params) {
  b.rules_ = rules;
  b.where_ = params.blockLocation();
  for (const ParamRule& r : rules->params) {
    r.read(b, params);
    checkLimits(params, r.spec);
  }
}

void makePorts(Block& b) {
  auto make = [&b](const std::vector<PortRule>& rules, std::vector<PortSpec>& ports, std::vector<const PortRule*>& of,
                   std::vector<const double*>* in_ptr, std::vector<double*>* out_ptr, std::vector<int>& widths) {
    auto add = [&](const PortRule& r, PortSpec spec) {
      if (spec.width < 0) spec.width = r.fixed;
      if (spec.doc.empty()) spec.doc = r.doc;
      widths.push_back(spec.width);
      ports.push_back(std::move(spec));
      of.push_back(&r);
      if (in_ptr) in_ptr->push_back(nullptr);
      if (out_ptr) out_ptr->push_back(nullptr);
    };
    for (const PortRule& r : rules) {
      if (r.when && !r.when(b)) continue;
      if (r.from) {
        std::vector<PortSpec> named = r.from(b);
        if (named.size() > static_cast<std::size_t>(limits::kMaxPorts))
          throw Error(ErrorCode::ParamValue, b.where_,
                      "block '" + b.where_.block_path + "' would have " + std::to_string(named.size()) +
                          " ports " + r.name + ", above the limit of " + std::to_string(limits::kMaxPorts) +
                          " ports of one block");
        for (PortSpec& s : named) add(r, std::move(s));
      } else if (r.count) {
        const int n = r.count(b);
        if (n > limits::kMaxPorts)
          throw Error(ErrorCode::ParamValue, b.where_,
                      "block '" + b.where_.block_path + "' would have " + std::to_string(n) + " ports " + r.name +
                          "1.." + r.name + std::to_string(n) + ", above the limit of " +
                          std::to_string(limits::kMaxPorts) + " ports of one block");
        for (int k = 1; k <= n; ++k) add(r, {r.name + std::to_string(k), -1, r.doc});
      } else {
        add(r, {r.name, -1, r.doc});
      }
    }
  };
  make(b.rules_->inputs, b.inputs_, b.in_rules_, &b.in_ptr_, nullptr, b.in_width_);
  make(b.rules_->outputs, b.outputs_, b.out_rules_, nullptr, &b.out_ptr_, b.out_width_);
}

}  // namespace detail

InternalState::~InternalState() = default;
StepHints::~StepHints() = default;
CodeWriter::~CodeWriter() = default;
GeneratesCode::~GeneratesCode() = default;
ReadsWriteStamps::~ReadsWriteStamps() = default;
ChoosesSampleTime::~ChoosesSampleTime() = default;
OncePerProcess::~OncePerProcess() = default;

}  // namespace superblock
