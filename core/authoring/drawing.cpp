// drawDiagram(): the diagram hierarchy as a boost::subgraph (one cluster per drawn superblock)
// with Graphviz attributes on vertices, edges and clusters, written by boost::write_graphviz.
// Widths, rates and loops come from diagramFacts(), the compiler's own passes.
#include "superblock/host/drawing.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/graph/subgraph.hpp>

#include "superblock/host/registry.hpp"
#include "superblock/host/structure.hpp"

namespace superblock {

namespace {

using Attrs = std::map<std::string, std::string>;
using Graph = boost::subgraph<boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS, boost::property<boost::vertex_attribute_t, Attrs>,
    boost::property<boost::edge_index_t, int, boost::property<boost::edge_attribute_t, Attrs>>,
    boost::property<boost::graph_name_t, std::string,
                    boost::property<boost::graph_graph_attribute_t, Attrs,
                                    boost::property<boost::graph_vertex_attribute_t, Attrs,
                                                    boost::property<boost::graph_edge_attribute_t, Attrs>>>>>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

// Fills for discrete rates, in order of increasing period; constant blocks grey, others white.
const char* const kRateColours[] = {"#a6cee3", "#b2df8a", "#fdbf6f", "#cab2d6", "#fb9a99", "#ffff99",
                                    "#8dd3c7", "#bebada"};
constexpr const char* kConstantColour = "#e0e0e0";
constexpr const char* kLoopColour = "red";
constexpr std::size_t kMaxParams = 4;
constexpr std::size_t kMaxText = 28;

// Marks a label that boost::write_graphviz would write unquoted although DOT reads it as a keyword
// ("node", "Graph"): the mark makes boost quote it, dot() removes it afterwards. recordText and
// labelText turn control characters into spaces, so the mark is never a user's.
constexpr char kQuoteMark = '\x01';

bool isDotKeyword(const std::string& s) {
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "node" || lower == "edge" || lower == "graph" || lower == "digraph" || lower == "subgraph" ||
         lower == "strict";
}

// A user's text as a complete DOT label (boost escapes the quotes): backslashes doubled, so that
// "x\\" stays text instead of escaping the closing quote, and a keyword quoted.
std::string labelText(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\') out += '\\';
    out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
  }
  return isDotKeyword(out) ? kQuoteMark + out : out;
}

// Text inside a record field: the record syntax characters escaped.
std::string recordText(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '{' || c == '}' || c == '|' || c == '<' || c == '>' || c == '\\') out += '\\';
    out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
  }
  return out;
}

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string clip(std::string s) {
  if (s.size() > kMaxText) s = s.substr(0, kMaxText - 3) + "...";
  return s;
}

// A parameter value as shown in a block: numbers, short vectors, matrix sizes, strings, file names.
std::string valueText(const ParamValue& v) {
  switch (v.kind) {
    case ParamKind::Scalar:
    case ParamKind::Integer: return shortNumber(v.number(0, 0));
    case ParamKind::Boolean: return v.number(0, 0) != 0.0 ? "true" : "false";
    case ParamKind::Vector: {
      if (v.number.size() > 4) return "[" + std::to_string(v.number.size()) + " values]";
      std::string s = "[";
      for (Eigen::Index i = 0; i < v.number.size(); ++i) s += (i ? ", " : "") + shortNumber(v.number(i));
      return s + "]";
    }
    case ParamKind::Matrix:
      if (v.number.size() == 1) return shortNumber(v.number(0, 0));
      return std::to_string(v.number.rows()) + "x" + std::to_string(v.number.cols()) + " matrix";
    case ParamKind::String: return clip(v.text);
    case ParamKind::Path: return clip(std::filesystem::path(v.text).filename().string());
  }
  return "";
}

std::string rateKey(const SampleTime& t) { return t.toString(); }

// "ts = 0.05 s", "ts = [0.05, 0.01] s": the period (and offset) with six digits, for labels.
std::string rateLabel(const SampleTime& t) {
  char buf[64];
  if (t.offset != 0.0)
    std::snprintf(buf, sizeof buf, "ts = [%.6g, %.6g] s", t.period, t.offset);
  else
    std::snprintf(buf, sizeof buf, "ts = %.6g s", t.period);
  return buf;
}

class Drawer {
 public:
  Drawer(const DiagramNode& root, const Registry& registry, const DrawOptions& options)
      : root_(root), options_(options), facts_(diagramFacts(root, registry)) {
    for (std::size_t i = 0; i < facts_.loops.size(); ++i)
      for (const auto& p : facts_.loops[i]) loop_of_[p] = static_cast<int>(i);
    // Discrete rates of the executing blocks and of collapsed superblocks, shortest period first.
    std::vector<SampleTime> rates;
    for (const auto& [path, t] : facts_.rates)
      if (t.isDiscrete()) rates.push_back(t);
    collectSuperblockRates(root_, 0, rates);
    std::sort(rates.begin(), rates.end(), [](const SampleTime& a, const SampleTime& b) {
      return a.period != b.period ? a.period < b.period : a.offset < b.offset;
    });
    for (const auto& t : rates)
      if (!colour_of_.count(rateKey(t))) {
        colour_of_[rateKey(t)] = kRateColours[colour_of_.size() % std::size(kRateColours)];
        rate_order_.push_back(t);
      }
  }

  std::string dot() {
    Graph g(0);
    boost::get_property(g, boost::graph_name) = "superblock";
    std::string label = labelText(root_.name);
    for (const auto& loop : facts_.loops) {
      std::string names;
      for (const auto& p : loop) names += (names.empty() ? "" : ", ") + p;
      label += "\\nalgebraic loop (red): " + names;
    }
    boost::get_property(g, boost::graph_graph_attribute) = {
        {"rankdir", "LR"}, {"label", label}, {"labelloc", "t"}, {"fontname", "Helvetica"},
        {"compound", "true"}, {"newrank", "true"}};
    boost::get_property(g, boost::graph_vertex_attribute) = {
        {"shape", "record"}, {"fontname", "Helvetica"}, {"fontsize", "10"}, {"style", "filled"},
        {"fillcolor", "white"}};
    boost::get_property(g, boost::graph_edge_attribute) = {{"fontname", "Helvetica"},
                                                          {"fontsize", "9"}};
    level(g, g, root_, "", 0);
    legend(g);
    std::ostringstream out;
    boost::write_graphviz(out, g);
    std::string text = out.str();
    text.erase(std::remove(text.begin(), text.end(), kQuoteMark), text.end());
    return text;
  }

 private:
  bool expanded(const BlockNode& b, int depth) const {
    return b.type == "SuperBlock" && b.sub && (options_.depth < 0 || depth < options_.depth);
  }

  void collectSuperblockRates(const DiagramNode& d, int depth, std::vector<SampleTime>& rates) const {
    for (const auto& b : d.blocks) {
      if (b.type != "SuperBlock" || !b.sub) continue;
      if (expanded(b, depth))
        collectSuperblockRates(*b.sub, depth + 1, rates);
      else if (b.sample_time && b.sample_time->isDiscrete())
        rates.push_back(*b.sample_time);
    }
  }

  std::string fill(const std::string& path, const std::optional<SampleTime>& written) const {
    const auto it = facts_.rates.find(path);
    const SampleTime t = it != facts_.rates.end() ? it->second : written.value_or(SampleTime{});
    if (t.kind == SampleTime::Kind::Constant) return kConstantColour;
    if (t.isDiscrete()) return colour_of_.at(rateKey(t));
    return "white";
  }

  Attrs blockAttrs(const BlockNode& b) const {
    const auto& ports = facts_.ports.at(b.path);
    Attrs a;
    if (b.type == "Inport" || b.type == "Outport") {
      a = {{"shape", "cds"}, {"label", labelText(b.id)}, {"tooltip", labelText(b.path + ": " + b.type)}};
      a["fillcolor"] = b.type == "Inport" ? "#f0f0ff" : "#fff0f0";
      return a;
    }
    std::string middle = recordText(b.id) + "\\n" + recordText(b.type);
    if (b.type == "SuperBlock") {
      const std::string file = b.sub && b.sub->pointer.empty()
                                   ? b.sub->file.filename().string() : std::string("inline");
      middle += "\\n" + recordText(file);
      if (!b.enable_states.empty()) middle += "\\n" + recordText("enabled (states " + b.enable_states + ")");
      if (!b.trigger.empty()) middle += "\\n" + recordText("triggered (" + b.trigger + ")");
      a["peripheries"] = "2";
    } else {
      std::size_t shown = 0;
      for (const auto& [name, v] : b.params.all()) {
        if (!v.given) continue;
        if (++shown > kMaxParams) {
          middle += "\\n...";
          break;
        }
        middle += "\\n" + recordText(name + " = " + valueText(v));
      }
    }
    if (b.sample_time && b.sample_time->isDiscrete())
      middle += "\\n" + recordText(rateLabel(*b.sample_time));
    std::string label = "{";
    // The enable and trigger ports of a conditional superblock are drawn as such.
    const auto portText = [&](const std::string& name, char tag) {
      if (tag == 'i' && b.type == "SuperBlock" && name == "enable" && !b.enable_states.empty()) return std::string("[enable]");
      if (tag == 'i' && b.type == "SuperBlock" && name == "trigger" && !b.trigger.empty()) return std::string("[trigger]");
      return name;
    };
    const auto side = [&](const std::vector<std::string>& names, char tag) {
      std::string s = "{";
      for (std::size_t i = 0; i < names.size(); ++i)
        s += (i ? "|<" : "<") + std::string(1, tag) + std::to_string(i) + "> " + recordText(portText(names[i], tag));
      return s + "}|";
    };
    if (!ports.inputs.empty()) label += side(ports.inputs, 'i');
    label += middle;
    if (!ports.outputs.empty()) {
      std::string right = side(ports.outputs, 'o');
      label += "|" + right.substr(0, right.size() - 1);
    }
    a["label"] = label + "}";
    a["tooltip"] = labelText(b.path + ": " + b.type);
    a["fillcolor"] = fill(b.path, b.sample_time);
    if (loop_of_.count(b.path)) {
      a["color"] = kLoopColour;
      a["penwidth"] = "3";
    }
    return a;
  }

  // One diagram level into `sub` (the root graph or a cluster).
  void level(Graph& root, Graph& sub, const DiagramNode& d, const std::string& prefix, int depth) {
    for (const auto& b : d.blocks) {
      if (expanded(b, depth)) {
        Graph& child = sub.create_subgraph();
        std::string id = b.path;
        std::replace(id.begin(), id.end(), '/', '_');
        boost::get_property(child, boost::graph_name) = "cluster_" + id;
        const std::string file = b.sub->pointer.empty() ? b.sub->file.filename().string() : "inline";
        Attrs ga = {{"label", labelText(b.id + ": SuperBlock (" + file + ")")}, {"style", "rounded"},
                    {"fontname", "Helvetica"}};
        if (b.sample_time && b.sample_time->isDiscrete()) {
          ga["label"] += ", " + rateLabel(*b.sample_time);
          ga["color"] = colour_of_.count(rateKey(*b.sample_time)) ? colour_of_.at(rateKey(*b.sample_time))
                                                                   : "black";
          ga["penwidth"] = "3";
        }
        if (!b.enable_states.empty()) ga["label"] += labelText(", enabled (states " + b.enable_states + ")");
        if (!b.trigger.empty()) ga["label"] += labelText(", triggered (" + b.trigger + ")");
        boost::get_property(child, boost::graph_graph_attribute) = ga;
        // The enable and trigger ports: drawn inside the cluster, where the connections end.
        for (const auto& [port, on] : {std::pair{"enable", !b.enable_states.empty()}, std::pair{"trigger", !b.trigger.empty()}}) {
          if (!on) continue;
          const Vertex v = child.local_to_global(boost::add_vertex(child));
          boost::put(boost::get(boost::vertex_attribute, root), v,
                     Attrs{{"shape", port == std::string("enable") ? "invhouse" : "triangle"},
                           {"label", port},
                           {"fillcolor", "#fff8d0"},
                           {"tooltip", b.path + "/" + port + ": " + port + " port"}});
          vertex_of_[b.path + "/" + port] = v;
        }
        level(root, child, *b.sub, b.path + "/", depth + 1);
        expanded_.insert(b.path);
        continue;
      }
      const Vertex v = sub.local_to_global(boost::add_vertex(sub));
      boost::put(boost::get(boost::vertex_attribute, root), v, blockAttrs(b));
      vertex_of_[b.path] = v;
    }
    for (const auto& c : d.connections) connection(root, prefix, c.from, c.to);
  }

  // The drawn end of "block.port" at a level: the Inport/Outport inside an expanded superblock,
  // else the block with the record port of that name.
  std::pair<Vertex, std::string> end(const std::string& prefix, const std::string& endpoint,
                                     bool input) const {
    const auto dot = endpoint.find('.');
    const std::string path = prefix + endpoint.substr(0, dot);
    const std::string port = endpoint.substr(dot + 1);
    if (expanded_.count(path)) return {vertex_of_.at(path + "/" + port), ""};
    const auto& ports = facts_.ports.at(path);
    const auto& names = input ? ports.inputs : ports.outputs;
    const auto it = std::find(names.begin(), names.end(), port);
    return {vertex_of_.at(path), it == names.end() ? "" : std::string(1, input ? 'i' : 'o') +
                                            std::to_string(it - names.begin())};
  }

  void connection(Graph& root, const std::string& prefix, const std::string& from, const std::string& to) {
    auto [u, tail] = end(prefix, from, false);
    auto [v, head] = end(prefix, to, true);
    const auto& vattr = boost::get(boost::vertex_attribute, root);
    if (boost::get(vattr, u).count("shape")) tail.clear();  // Inport/Outport: no record ports
    if (boost::get(vattr, v).count("shape")) head.clear();
    Attrs a;
    const auto w = facts_.output_widths.find(prefix + from);
    if (w != facts_.output_widths.end() && w->second > 0) a["label"] = std::to_string(w->second);
    if (!tail.empty()) a["tailport"] = tail + ":e";
    if (!head.empty()) a["headport"] = head + ":w";
    const std::string from_block = prefix + from.substr(0, from.find('.'));
    const std::string to_block = prefix + to.substr(0, to.find('.'));
    const auto lf = loop_of_.find(from_block), lt = loop_of_.find(to_block);
    if (lf != loop_of_.end() && lt != loop_of_.end() && lf->second == lt->second) {
      a["color"] = kLoopColour;
      a["fontcolor"] = kLoopColour;
      a["penwidth"] = "2.5";
    }
    const auto e = boost::add_edge(u, v, root).first;
    boost::put(boost::get(boost::edge_attribute, root), e, a);
  }

  void legend(Graph& g) {
    if (rate_order_.empty()) return;
    Graph& child = g.create_subgraph();
    boost::get_property(child, boost::graph_name) = "cluster_legend";
    boost::get_property(child, boost::graph_graph_attribute) = {
        {"label", "discrete rates"}, {"style", "dashed"}, {"fontname", "Helvetica"}};
    for (const auto& t : rate_order_) {
      const Vertex v = child.local_to_global(boost::add_vertex(child));
      boost::put(boost::get(boost::vertex_attribute, g), v,
                 Attrs{{"shape", "box"}, {"label", rateLabel(t)},
                       {"fillcolor", colour_of_.at(rateKey(t))}});
    }
  }

  const DiagramNode& root_;
  const DrawOptions& options_;
  DiagramFacts facts_;
  std::map<std::string, int> loop_of_;
  std::map<std::string, std::string> colour_of_;
  std::vector<SampleTime> rate_order_;
  std::map<std::string, Vertex> vertex_of_;
  std::set<std::string> expanded_;
};

}  // namespace

std::string drawDiagram(const DiagramNode& root, const Registry& registry, const DrawOptions& options) {
  return Drawer(root, registry, options).dot();
}

}  // namespace superblock
