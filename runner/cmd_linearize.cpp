// superblock linearize: the linear model of a whole diagram or of one block, and root-locus sweeps
// (one linearization per point of a grid of --sweep variables).
#include <iostream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "superblock/host/analysis/linearize.hpp"
#include "superblock/host/analysis/report.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"

namespace superblock::cli {

namespace {

struct Sweep {
  std::string var;
  std::vector<std::string> values;  // as written, handed to --set
};

Sweep parseSweep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw Error(ErrorCode::Usage, {}, "--sweep expects VAR=V1,V2,..., got '" + text + "'");
  Sweep s{text.substr(0, eq), {}};
  std::string rest = text.substr(eq + 1);
  std::size_t pos = 0;
  while (true) {
    const auto comma = rest.find(',', pos);
    std::string v = rest.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (v.empty()) throw Error(ErrorCode::Usage, {}, "--sweep '" + text + "' has an empty value");
    s.values.push_back(v);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return s;
}

std::vector<std::string> splitList(const QStringList& values) {
  std::vector<std::string> out;
  for (const QString& v : values)
    for (const QString& p : v.split(',', Qt::SkipEmptyParts)) out.push_back(p.toStdString());
  return out;
}

}  // namespace

void addLinearizeOptions(QCommandLineParser& parser) {
  parser.addOption({"at", "Linearize about the state at time T (simulated to T; default 0).", "T"});
  parser.addOption({"block", "Linearize this block or superblock alone (continuous), from its "
                             "inputs to its outputs.", "PATH"});
  parser.addOption({"inputs", "With --block: keep only these input ports (comma-separated).", "PORTS"});
  parser.addOption({"outputs", "With --block: keep only these output ports (comma-separated).", "PORTS"});
  parser.addOption({"delta", "Relative central-difference step (default 1e-5).", "D"});
  parser.addOption({"json", "Print JSON instead of text tables."});
}

analysis::LinearizeOptions linearizeOptions(const QCommandLineParser& parser) {
  analysis::LinearizeOptions o;
  auto number = [&](const char* name) {
    bool ok = false;
    const double v = parser.value(name).toDouble(&ok);
    if (!ok)
      throw Error(ErrorCode::Usage, {}, std::string("--") + name + " expects a number, got '" +
                                            parser.value(name).toStdString() + "'");
    return v;
  };
  if (parser.isSet("at")) o.at = number("at");
  if (parser.isSet("delta")) o.delta = number("delta");
  if (parser.isSet("block")) o.block = parser.value("block").toStdString();
  o.inputs = splitList(parser.values("inputs"));
  o.outputs = splitList(parser.values("outputs"));
  if (o.block.empty() && (!o.inputs.empty() || !o.outputs.empty()))
    throw Error(ErrorCode::Usage, {}, "--inputs and --outputs apply to --block only");
  return o;
}

int linearizeCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Linearize DIAGRAM: continuous A, B, C, D from the root Inports to the root Outports, or with "
      "discrete blocks the sampled-data map over one frame (the largest discrete period) of all "
      "continuous and discrete states, whose eigenvalues are the closed-loop discrete roots. With "
      "--sweep, one linearization per grid point, printing the roots.");
  parser.addPositionalArgument("DIAGRAM", "Diagram file (format superblock/1).");
  addDiagramOptions(parser);
  addLinearizeOptions(parser);
  parser.addOption({"sweep", "Root-locus sweep of variable VAR over the values (repeatable: a grid).",
                    "VAR=V1,V2,..."});
  addPluginOptions(parser);
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;

  return guarded([&]() -> int {
    const std::string file = diagramArgument(parser, "linearize");
    const analysis::LinearizeOptions opt = linearizeOptions(parser);
    const bool json = parser.isSet("json");
    std::vector<Sweep> sweeps;
    for (const QString& s : parser.values("sweep")) sweeps.push_back(parseSweep(s.toStdString()));
    Registry registry;
    loadAllPlugins(registry, parser);
    const LoadOptions base = diagramOptions(parser);

    if (sweeps.empty()) {
      const DiagramNode diagram = loadDiagram(file, registry, base);
      std::unique_ptr<Model> model = compile(diagram, registry);
      const analysis::LinearModel lm = analysis::linearize(diagram, *model, opt);
      if (json) {
        nlohmann::json j = analysis::toJson(lm);
        j["diagram"] = file;
        j["block"] = opt.block;
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << file << (opt.block.empty() ? "" : ": block " + opt.block) << "\n"
                  << analysis::formatText(lm);
      }
      return kExitOk;
    }

    // The grid, first sweep varying slowest.
    std::vector<std::size_t> idx(sweeps.size(), 0);
    nlohmann::json points = nlohmann::json::array();
    while (true) {
      LoadOptions o = base;
      nlohmann::json point = nlohmann::json::object();
      std::string title;
      for (std::size_t k = 0; k < sweeps.size(); ++k) {
        const std::string& v = sweeps[k].values[idx[k]];
        o.set[sweeps[k].var] = v;
        point[sweeps[k].var] = v;
        title += (title.empty() ? "" : ", ") + sweeps[k].var + " = " + v;
      }
      const DiagramNode diagram = loadDiagram(file, registry, o);
      std::unique_ptr<Model> model = compile(diagram, registry);
      const analysis::LinearModel lm = analysis::linearize(diagram, *model, opt);
      const auto roots = analysis::eigenvaluesByModulus(lm.A);
      if (json) {
        nlohmann::json sets = nlohmann::json::object();
        for (const auto& [k, v] : o.set) sets[k] = v;
        points.push_back({{"point", point},
                          {"set", sets},
                          {"kind", lm.discrete ? "sampled-data" : "continuous"},
                          {"period", lm.discrete ? nlohmann::json(lm.period) : nlohmann::json(nullptr)},
                          {"frozen", lm.frozen},
                          {"eigenvalues", analysis::complexToJson(roots)}});
      } else {
        std::cout << analysis::formatFrozen(lm.frozen) << analysis::formatRoots(title + (lm.discrete ? ": closed-loop discrete roots"
                                                                : ": eigenvalues"),
                                           roots)
                  << "\n";
      }
      // Odometer step: the last sweep varies fastest; done when the first one wraps.
      bool done = true;
      for (std::size_t k = sweeps.size(); k-- > 0;) {
        if (++idx[k] < sweeps[k].values.size()) {
          done = false;
          break;
        }
        idx[k] = 0;
      }
      if (done) break;
    }
    if (json) {
      nlohmann::json vars = nlohmann::json::array();
      for (const Sweep& s : sweeps) vars.push_back(s.var);
      std::cout << nlohmann::json{{"diagram", file}, {"block", opt.block}, {"variables", vars},
                                  {"sweep", points}}
                       .dump(2)
                << "\n";
    }
    return kExitOk;
  });
}

}  // namespace superblock::cli
