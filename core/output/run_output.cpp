// Run output: DIR/signals.csv (header, then one row per logged step, numbers as the shortest
// round-trip text, so equal runs give byte-identical files) and DIR/run.json (what ran, how, and
// how it ended).
#include <system_error>

#include <QByteArray>
#include <QCryptographicHash>

#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/output_files.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/host/signal_files.hpp"

#include "output/csv_text.hpp"
#include "registry/plugins_json.hpp"

namespace superblock {

std::string jsonHash(const nlohmann::json& doc) {
  const std::string text = doc.dump();  // object keys sorted: canonical
  const QByteArray digest = QCryptographicHash::hash(
      QByteArray(text.data(), static_cast<qsizetype>(text.size())), QCryptographicHash::Sha256);
  return digest.toHex().toStdString();
}

namespace {

using detail::appendField;
using detail::appendNumber;

nlohmann::json variableJson(const Variable& v) {
  if (v.is_string) return v.text;
  const Eigen::MatrixXd& m = v.number;
  if (m.rows() == 1 && m.cols() == 1) return m(0, 0);
  if (m.cols() == 1) {
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(m(i, 0));
    return a;
  }
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

void writeRun(const std::filesystem::path& dir, const DiagramNode& diagram, const Model& model,
              const RunResult& result, const Registry& registry,
              const std::vector<std::string>& command_line) {
  writeRun(dir, diagram, model, result, registry, command_line, SignalFormat::Csv);
}

void writeRun(const std::filesystem::path& dir, const DiagramNode& diagram, const Model& model,
              const RunResult& result, const Registry& registry,
              const std::vector<std::string>& command_line, SignalFormat format) {
  output::makeOutputFolder(dir);

  if (format == SignalFormat::Mat) {
    // libmatio opens by name: it is given the new temporary file, renamed into place after.
    output::OutputFile out(dir / signalFileName(format));
    out.close();
    writeSignalsMat(out.path(), result);
    out.commit();
  } else {
    // signals.csv, written in chunks through one reused buffer: a long run's file is not held
    // in memory twice (samples and text), and no page of it is touched more than once.
    output::OutputFile out(dir / "signals.csv");
    constexpr std::size_t kChunk = 1 << 18;
    std::string csv;
    csv.reserve(kChunk + 4096);
    const auto flush = [&] {
      out.write(csv);
      csv.clear();
    };
    const std::size_t ncol = result.columns.size();
    for (std::size_t c = 0; c < ncol; ++c) {
      if (c) csv += ',';
      appendField(csv, result.columns[c]);
    }
    csv += '\n';
    for (std::size_t row = 0; row < result.rows(); ++row) {
      const double* v = result.samples.data() + row * ncol;
      for (std::size_t c = 0; c < ncol; ++c) {
        if (c) csv += ',';
        appendNumber(csv, v[c]);
      }
      csv += '\n';
      if (csv.size() >= kChunk) flush();
    }
    flush();
    out.close();
    out.commit();
  }

  // run.json
  const SimulationSpec& sim = model.simulation();
  nlohmann::json j;
  j["format"] = "superblock-run/1";
  j["status"] = result.stopped ? "stopped" : result.complete ? "complete" : "incomplete";
  if (result.stopped) j["stopped"] = {{"block_path", result.stop_block}, {"time", result.t_end}};
  if (result.error) {
    const Error& e = *result.error;
    j["error"] = {{"code", toString(e.code())},
                  {"message", e.message()},
                  {"block_path", e.where().block_path},
                  {"time", e.where().time >= 0.0 ? nlohmann::json(e.where().time) : nlohmann::json()}};
  } else {
    j["error"] = nullptr;
  }
  j["diagram"] = {{"file", diagram.file.string()},
                  {"name", diagram.name},
                  {"hash", jsonHash(diagram.resolved)}};
  j["resolved"] = diagram.resolved;
  // The top-level variables as the loader resolved them (it keeps their written shape), and the
  // declared units apart, so that "variables" holds plain values. The resolved diagram writes a
  // variable with a unit as {"value", "unit"}.
  nlohmann::json vars = nlohmann::json::object(), units = nlohmann::json::object();
  if (diagram.resolved.is_object() && diagram.resolved.contains("variables")) {
    for (const auto& [name, v] : diagram.resolved["variables"].items()) {
      const bool with_unit = v.is_object() && v.contains("unit");
      vars[name] = with_unit ? v["value"] : v;
      if (with_unit) units[name] = v["unit"];
    }
  } else {
    for (const auto& [name, v] : diagram.variables) {
      vars[name] = variableJson(v);
      if (!v.unit.empty()) units[name] = v.unit;
    }
  }
  j["variables"] = std::move(vars);
  j["units"] = std::move(units);
  j["seed"] = sim.seed;
  j["solver"] = {{"name", sim.solver},
                 {"step", sim.step},
                 {"rtol", sim.rtol},
                 {"atol", sim.atol},
                 {"max_step", sim.max_step},
                 {"zero_crossing", sim.zero_crossing},
                 {"log_interval", sim.log_interval > 0.0 ? sim.log_interval : sim.step}};
  j["t_final"] = sim.t_final;
  j["t_end"] = result.t_end;
  j["rows"] = result.rows();
  j["columns"] = result.columns;
  j["groups"] = result.groups;  // per column, its log entry's "group" (for reports)
  j["signals_file"] = signalFileName(format);
  j["wall_time_s"] = result.wall_time_s;
  j["plugins"] = detail::pluginsJson(registry);
  j["engine_version"] = kEngineVersion;
  j["command_line"] = command_line;
  j["metrics"] = result.metrics;
  nlohmann::json events = nlohmann::json::array();
  for (const RunEvent& e : result.events)
    events.push_back({{"t", e.t}, {"block", e.block >= 0 ? model.eventSourcePath(e.block) : std::string()}, {"kind", eventKindName(e.kind)}});
  j["events"] = std::move(events);
  j["event_count"] = result.event_count;
  j["solver"]["work"] = result.solver;
  output::writeFileReplacing(dir / "run.json", j.dump(2) + "\n");
}

}  // namespace superblock
