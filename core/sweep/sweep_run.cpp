// One sweep case: load the diagram with the case's variables and seed, compile, simulate, and
// format its results.csv row. The probe that fixes the columns beforehand.
#include <charconv>
#include <unordered_map>

#include "output/csv_text.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/host/sweep.hpp"

namespace superblock::sweep {

namespace {

using detail::appendField;
using detail::appendNumber;

// A sweep value as --set text: numbers as JSON (shortest round trip), strings as written.
std::string setText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    std::string s;
    appendNumber(s, v.get<double>());
    return s;
  }
  return v.dump();
}

// One CSV field for a JSON scalar: numbers shortest round trip, booleans 1/0, null empty.
void appendValue(std::string& out, const nlohmann::json& v) {
  if (v.is_null()) return;
  if (v.is_boolean()) out += v.get<bool>() ? '1' : '0';
  else if (v.is_number_float()) appendNumber(out, v.get<double>());
  else if (v.is_number()) out += v.dump();
  else if (v.is_string()) appendField(out, v.get<std::string>());
  else appendField(out, v.dump());
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

LoadOptions baseOptions(const SweepSpec& spec) {
  LoadOptions o;
  for (const auto& [name, v] : spec.set) o.set[name] = setText(v);
  o.t_final = spec.t_final;
  o.solver = spec.solver;
  o.step = spec.step, o.rtol = spec.rtol, o.atol = spec.atol;
  return o;
}

// Columns a sweep "final"/"max_abs" name stands for: a column itself, or every column of a log
// entry ("surfaces" -> surfaces[0], surfaces[1]).
std::vector<std::string> columnsOf(const std::string& name, const std::vector<std::string>& columns) {
  std::vector<std::string> out;
  for (std::size_t c = 1; c < columns.size(); ++c)
    if (columns[c] == name) return {name};
  for (std::size_t c = 1; c < columns.size(); ++c)
    if (columns[c].size() > name.size() + 2 && columns[c].compare(0, name.size(), name) == 0 &&
        columns[c][name.size()] == '[')
      out.push_back(columns[c]);
  return out;
}

}  // namespace

std::string caseRowStart(const Case& c, const Layout& layout) {
  std::string row = std::to_string(c.index);
  for (const auto& [name, v] : c.variables) {
    row += ',';
    appendValue(row, v);
  }
  row += ',' + std::to_string(c.seed ? *c.seed : layout.diagram_seed);
  return row;
}

std::vector<std::string> Layout::header() const {
  std::vector<std::string> h = {"case"};
  h.insert(h.end(), variables.begin(), variables.end());
  h.insert(h.end(), {"seed", "status", "error"});
  for (const Metric& m : metrics) {
    if (m.width < 0) h.push_back(m.column);
    else
      for (int i = 0; i < m.width; ++i) h.push_back(m.column + "[" + std::to_string(i) + "]");
  }
  for (const Signal& s : final)
    for (const auto& c : s.columns) h.push_back("final:" + c);
  for (const Signal& s : max_abs)
    for (const auto& c : s.columns) h.push_back("max_abs:" + c);
  return h;
}

std::string Layout::headerLine() const {
  std::string line;
  const auto h = header();
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (i) line += ',';
    appendField(line, h[i]);
  }
  return line + "\n";
}

Layout Layout::probe(const SweepSpec& spec, const Registry& registry) {
  Layout layout;
  const std::string file = spec.file.string();
  // Every variable the sweep names must be a top-level variable of the diagram.
  {
    LoadOptions plain = baseOptions(spec);
    plain.set.clear();
    const DiagramNode d = loadDiagram(spec.diagram, registry, plain);
    std::vector<std::string> names;
    for (const auto& [n, v] : d.variables) names.push_back(n);
    auto check = [&](const std::string& name, const std::string& pointer) {
      if (!d.variables.count(name))
        throw Error(ErrorCode::UnknownVariable, {file, pointer, "", -1.0},
                    "the diagram " + spec.diagram.string() + " has no variable '" + name + "'" +
                        didYouMean(name, names));
    };
    for (const auto& [name, v] : spec.set) check(name, "/set/" + name);
    for (const auto& g : spec.grid) check(g.name, g.pointer);
    for (const auto& r : spec.random) check(r.name, r.pointer);
  }
  for (const auto& g : spec.grid) layout.variables.push_back(g.name);
  for (const auto& r : spec.random) layout.variables.push_back(r.name);

  LoadOptions options = baseOptions(spec);
  const DiagramNode nominal = loadDiagram(spec.diagram, registry, options);
  layout.diagram_hash = jsonHash(nominal.resolved);
  layout.diagram_seed = nominal.simulation ? nominal.simulation->seed : SimulationSpec{}.seed;
  options.t_final = nominal.simulation ? nominal.simulation->step : SimulationSpec{}.step;
  const DiagramNode short_run = loadDiagram(spec.diagram, registry, options);
  std::unique_ptr<Model> model = compile(short_run, registry);
  const RunResult probe = simulate(*model);

  for (std::size_t i = 0; i < spec.metrics.size(); ++i) {
    const std::string& text = spec.metrics[i];
    const Location where{file, spec.metrics_ptr[i], "", -1.0};
    const auto slash = text.rfind('/');
    Metric m{text.substr(0, slash), text.substr(slash + 1), text, -1};
    const int b = model->findBlock(m.block);
    if (b < 0) {
      std::vector<std::string> with;
      for (const auto& mb : model->blocks())
        if (const BlockTypeInfo* info = registry.find(mb.type); info && !info->metrics.empty())
          with.push_back(mb.path);
      std::string list;
      for (const auto& w : with) list += (list.empty() ? "" : ", ") + w;
      throw Error(ErrorCode::UnknownKey, where,
                  "metric '" + text + "': the diagram has no block '" + m.block + "'" +
                      didYouMean(m.block, with) + "; expected \"block/path/metric\" with one of the blocks that report metrics: " + list);
    }
    const ModelBlock& mb = model->blocks()[b];
    const BlockTypeInfo* info = registry.find(mb.type);
    std::vector<std::string> declared;
    if (info)
      for (const MetricSpec& s : info->metrics) declared.push_back(s.name);
    if (std::find(declared.begin(), declared.end(), m.metric) == declared.end()) {
      std::string list;
      for (const auto& d : declared) list += (list.empty() ? "" : ", ") + d;
      throw Error(ErrorCode::UnknownKey, where,
                  "metric '" + text + "': block '" + m.block + "' (" + mb.type + ") has no metric '" +
                      m.metric + "'" + didYouMean(m.metric, declared) + "; expected one of: " +
                      (list.empty() ? std::string("(none)") : list));
    }
    if (probe.metrics.contains(m.block) && probe.metrics[m.block].is_object() &&
        probe.metrics[m.block].contains(m.metric) && probe.metrics[m.block][m.metric].is_array())
      m.width = static_cast<int>(probe.metrics[m.block][m.metric].size());
    layout.metrics.push_back(std::move(m));
  }
  auto signalColumns = [&](const std::vector<std::string>& names, const std::vector<std::string>& ptrs,
                     std::vector<Signal>& out, const char* key) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      Signal s{names[i], columnsOf(names[i], probe.columns)};
      if (s.columns.empty()) {
        std::vector<std::string> cands(probe.columns.begin() + (probe.columns.empty() ? 0 : 1), probe.columns.end());
        throw Error(ErrorCode::UnknownPort, {file, ptrs[i], "", -1.0},
                    std::string(key) + " '" + names[i] + "' is not a logged signal" +
                        didYouMean(names[i], cands) +
                        "; expected a log entry name or a column of signals.csv");
      }
      out.push_back(std::move(s));
    }
  };
  signalColumns(spec.final, spec.final_ptr, layout.final, "final");
  signalColumns(spec.max_abs, spec.max_abs_ptr, layout.max_abs, "max_abs");
  return layout;
}

CaseOutcome runCase(const SweepSpec& spec, const Layout& layout, const Registry& registry,
                    std::size_t k, const std::filesystem::path& out, SignalFormat format) {
  const Case c = caseAt(spec, k);
  std::string status = "complete", error;
  std::string values;  // the metric and signal fields, each preceded by ','
  auto blanks = [&] {
    values.clear();
    const std::size_t n = layout.header().size() - 4 - layout.variables.size();
    for (std::size_t i = 0; i < n; ++i) values += ',';
  };
  try {
    LoadOptions options = baseOptions(spec);
    for (const auto& [name, v] : c.variables) options.set[name] = setText(v);
    if (c.seed) options.seed = *c.seed;
    const DiagramNode diagram = loadDiagram(spec.diagram, registry, options);
    std::unique_ptr<Model> model = compile(diagram, registry);
    if (spec.accelerate) {
      AccelerateOptions shared;
      shared.inline_numbers = false;
      accelerate(*model, shared);
    }
    const RunResult result = simulate(*model);
    if (!result.complete) {
      status = "incomplete";
      error = result.error ? result.error->what() : "the run stopped early";
    }
    std::string shape_error;
    for (const Layout::Metric& m : layout.metrics) {
      nlohmann::json v;
      if (result.metrics.contains(m.block) && result.metrics[m.block].is_object() &&
          result.metrics[m.block].contains(m.metric))
        v = result.metrics[m.block][m.metric];
      const bool array = v.is_array();
      if (!v.is_null() && (array != (m.width >= 0) || (array && static_cast<int>(v.size()) != m.width)))
        shape_error = "metric '" + m.column + "' is " + v.dump() + " but results.csv has " +
                      (m.width < 0 ? std::string("one scalar column") : std::to_string(m.width) + " columns") +
                      " for it (from the diagram with the sweep's fixed variables)";
      const int n = m.width < 0 ? 1 : m.width;
      for (int i = 0; i < n; ++i) {
        values += ',';
        if (shape_error.empty() && !v.is_null()) appendValue(values, m.width < 0 ? v : v[i]);
      }
    }
    std::unordered_map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < result.columns.size(); ++i) col.emplace(result.columns[i], i);
    const std::size_t rows = result.rows(), ncol = result.columns.size();
    auto signal = [&](const std::vector<Layout::Signal>& list, bool final) {
      for (const Layout::Signal& s : list)
        for (const std::string& name : s.columns) {
          values += ',';
          const auto it = col.find(name);
          if (it == col.end()) {
            shape_error = "signal column '" + name + "' is not in this case's log";
            continue;
          }
          if (rows == 0) continue;
          double x = 0.0;
          if (final) {
            x = result.samples[(rows - 1) * ncol + it->second];
          } else {
            for (std::size_t r = 0; r < rows; ++r) x = std::max(x, std::abs(result.samples[r * ncol + it->second]));
          }
          appendNumber(values, x);
        }
    };
    signal(layout.final, true);
    signal(layout.max_abs, false);
    if (!shape_error.empty()) {
      status = "error";
      error = shape_error;
      blanks();
    }
    if (spec.case_signals)
      writeRun(out / "cases" / caseFolder(k, caseCount(spec)), diagram, *model, result, registry,
               {}, format);
  } catch (const std::exception& e) {
    status = "error";
    error = e.what();
    blanks();
  }

  std::string row = caseRowStart(c, layout);
  row += ',' + status + ',';
  appendField(row, oneLine(error));
  row += values;
  row += '\n';
  return {k, std::move(row), status != "complete"};
}

}  // namespace superblock::sweep
