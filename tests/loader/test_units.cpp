// Units: the units module (parse, dimensions, factors, comparison) and the loader's checks where a
// value declared in one unit is used where another is declared.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "load/units.hpp"
#include "loader_blocks.hpp"

using namespace superblock;
using namespace loader_test;

namespace {

constexpr double kPi = std::numbers::pi;

units::Unit one(const std::string& text) {
  const units::Units u = units::parse(text, {}, "test");
  EXPECT_EQ(u.unit.size(), 1u) << text;
  return u.unit.at(0);
}

// Exponents in the order of units::Dimension: length, mass, time, current, temperature, amount,
// luminous intensity, angle.
units::Dimension dim(int length, int mass, int time, int angle = 0) { return {length, mass, time, 0, 0, 0, 0, angle}; }

void expectUnit(const std::string& text, double factor, const units::Dimension& d) {
  SCOPED_TRACE(text);
  const units::Unit u = one(text);
  EXPECT_NEAR(u.factor, factor, 1e-12 * factor);
  EXPECT_EQ(u.dimension, d);
}

std::string parseError(const std::string& text) {
  try {
    units::parse(text, {"f.json", "/variables/x/unit", ""}, "variable 'x'");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::ParamValue);
    EXPECT_EQ(e.where().pointer, "/variables/x/unit");
    return e.message();
  }
  ADD_FAILURE() << "\"" << text << "\" parsed";
  return {};
}

units::Comparison compare(const std::string& source, const std::string& target) {
  return units::compare(units::parse(source, {}, "source"), units::parse(target, {}, "target"));
}

std::string checkMessage(const std::string& source, const std::string& target) {
  try {
    units::check(source, "v", target, "'p' of T", {});
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::ParamValue) << e.what();
    return e.message();
  }
  return {};
}

// A diagram with the given variables and blocks (JSON text), as loaded from mem.json.
DiagramNode load(const std::string& variables, const std::string& blocks, const std::string& extra = "",
                 const LoadOptions& options = {}) {
  return loadText(R"({"format": "superblock/1", "variables": )" + variables + R"(, "blocks": [)" + blocks + "]" +
                      extra + "}",
                  options);
}

Error loadError(const std::string& variables, const std::string& blocks, const std::string& extra = "",
                const LoadOptions& options = {}) {
  return errorOf([&] { load(variables, blocks, extra, options); }, ErrorCode::ParamValue);
}

}  // namespace

TEST(Units, FactorsToSiAndDimensions) {
  expectUnit("s", 1.0, dim(0, 0, 1));
  expectUnit("ms", 1e-3, dim(0, 0, 1));
  expectUnit("km", 1e3, dim(1, 0, 0));
  expectUnit("mrad", 1e-3, dim(0, 0, 0, 1));
  expectUnit("m/s^2", 1.0, dim(1, 0, -2));
  expectUnit("kg*m^2", 1.0, dim(2, 1, 0));
  expectUnit("rad^2/s^2", 1.0, dim(0, 0, -2, 2));
  expectUnit("1/s", 1.0, dim(0, 0, -1));
  expectUnit("s^-1", 1.0, dim(0, 0, -1));
  expectUnit("1/s^2", 1.0, dim(0, 0, -2));
  expectUnit("deg", kPi / 180, dim(0, 0, 0, 1));
  expectUnit("deg/s", kPi / 180, dim(0, 0, -1, 1));
  expectUnit("deg^2", kPi * kPi / 32400, dim(0, 0, 0, 2));
  expectUnit("rev", 2 * kPi, dim(0, 0, 0, 1));
  expectUnit("cycle", 2 * kPi, dim(0, 0, 0, 1));
  expectUnit("Hz", 2 * kPi, dim(0, 0, -1, 1));  // cycle/s, not 1/s
  expectUnit("kHz", 2e3 * kPi, dim(0, 0, -1, 1));
  expectUnit("min", 60.0, dim(0, 0, 1));  // a minute, not a milli-inch
  expectUnit("h", 3600.0, dim(0, 0, 1));
  expectUnit("N", 1.0, dim(1, 1, -2));
  expectUnit("kg/(m*s^2)", 1.0, dim(-1, 1, -2));
  expectUnit("(m/s)^2", 1.0, dim(2, 0, -2));
  expectUnit("ft", 0.3048, dim(1, 0, 0));
  expectUnit("kn", 1852.0 / 3600.0, dim(1, 0, -1));
  expectUnit("lbf", 0.45359237 * 9.80665, dim(1, 1, -2));
  expectUnit("slug", 14.593902937206362, dim(0, 1, 0));
  expectUnit("g0", 9.80665, dim(1, 0, -2));
  expectUnit("\xC2\xB5s", 1e-6, dim(0, 0, 1));
  for (const char* label : {"", "-", "1", "samples", " - "}) expectUnit(label, 1.0, dim(0, 0, 0));
  expectUnit("%", 0.01, dim(0, 0, 0));
  expectUnit("%/s", 0.01, dim(0, 0, -1));
}

TEST(Units, ACommaSeparatesOneUnitPerElement) {
  const units::Units u = units::parse("s, s, -, -", {}, "test");
  ASSERT_EQ(u.unit.size(), 4u);
  EXPECT_EQ(u.text, (std::vector<std::string>{"s", "s", "-", "-"}));
  EXPECT_EQ(u.unit[1].dimension, dim(0, 0, 1));
  EXPECT_EQ(u.unit[2].dimension, dim(0, 0, 0));
  const units::Units v = units::parse("deg, deg/s", {}, "test");
  ASSERT_EQ(v.unit.size(), 2u);
  EXPECT_EQ(v.text[1], "deg/s");
  EXPECT_EQ(v.unit[1].dimension, dim(0, 0, -1, 1));
}

TEST(Units, WhatIsNotAUnitIsALocatedErrorNamingTheUnitsNearIt) {
  EXPECT_EQ(parseError("deg/sec"), "unit \"deg/sec\" of variable 'x': unknown unit 'sec'; did you mean 's'?");
  EXPECT_EQ(parseError("hz"), "unit \"hz\" of variable 'x': unknown unit 'hz'; did you mean 'Hz'?");
  const std::string far = parseError("furlong");
  EXPECT_NE(far.find("unknown unit 'furlong' (known units: m, g, s, A, K, mol, cd, rad, deg, rev, cycle"),
            std::string::npos) << far;
  EXPECT_NE(far.find("SI prefixes n, u, "), std::string::npos) << far;
  EXPECT_EQ(parseError("m//s"), "unit \"m//s\" of variable 'x': expected a unit after '/'");
  EXPECT_EQ(parseError("s^"), "unit \"s^\" of variable 'x': expected an integer power (at most 99) after '^'");
  EXPECT_EQ(parseError("s^1.5"), "unit \"s^1.5\" of variable 'x': expected an integer power (at most 99) after '^'");
  EXPECT_EQ(parseError("(m/s"), "unit \"(m/s\" of variable 'x': missing ')'");
  EXPECT_EQ(parseError("2*m"), "unit \"2*m\" of variable 'x': a number other than 1 is not a unit");
  EXPECT_EQ(parseError("kg m"), "unit \"kg m\" of variable 'x': expected '*' or '/' before 'm'");
  EXPECT_EQ(parseError("deg, , s"), "unit \"deg, , s\" of variable 'x': an empty element in a list of units");
  EXPECT_EQ(parseError("mdeg"), "unit \"mdeg\" of variable 'x': unknown unit 'mdeg'; did you mean 'deg'?");
}

TEST(Units, DimensionsInWords) {
  EXPECT_EQ(units::dimensionText(one("rad/s").dimension), "angle/time");
  EXPECT_EQ(units::dimensionText(one("ms").dimension), "time");
  EXPECT_EQ(units::dimensionText(one("1/s").dimension), "1/time");
  EXPECT_EQ(units::dimensionText(one("rad^2/s^2").dimension), "angle^2/time^2");
  EXPECT_EQ(units::dimensionText(one("N").dimension), "length*mass/time^2");
  EXPECT_EQ(units::dimensionText(one("Pa").dimension), "mass/(length*time^2)");
  EXPECT_EQ(units::dimensionText(one("%").dimension), "dimensionless");
}

TEST(Units, ConversionFactorsInWords) {
  EXPECT_EQ(units::factorText(1e-3), "1e-3");
  EXPECT_EQ(units::factorText(1e3), "1e3");
  EXPECT_EQ(units::factorText(100.0), "100");
  EXPECT_EQ(units::factorText(0.01), "0.01");
  EXPECT_EQ(units::factorText(60.0), "60");
  EXPECT_EQ(units::factorText(0.3048), "0.3048");
  EXPECT_EQ(units::factorText(2 * kPi), "2*pi");
  EXPECT_EQ(units::factorText(180 / kPi), "180/pi");
  EXPECT_EQ(units::factorText(kPi / 180), "pi/180");
  EXPECT_EQ(units::factorText(1 / (2 * kPi)), "1/(2*pi)");
  EXPECT_EQ(units::factorText(1.0 / 360), "1/360");
  EXPECT_EQ(units::factorText(std::sqrt(2.0)), "1.41421356237");
}

TEST(Units, ComparisonGivesSameConversionOrMismatch) {
  using R = units::Comparison::Result;
  EXPECT_EQ(compare("Hz", "cycle/s").result, R::Same);
  EXPECT_EQ(compare("1/s", "s^-1").result, R::Same);
  EXPECT_EQ(compare("kg*m/s^2", "N").result, R::Same);
  EXPECT_EQ(compare("kn", "nmi/h").result, R::Same);

  const units::Comparison ms = compare("ms", "s");
  EXPECT_EQ(ms.result, R::Convert);
  EXPECT_DOUBLE_EQ(ms.factor, 1e-3);
  EXPECT_DOUBLE_EQ(compare("Hz", "rad/s").factor, 2 * kPi);  // a conversion, not a match
  EXPECT_DOUBLE_EQ(compare("rad", "deg").factor, 180 / kPi);
  EXPECT_DOUBLE_EQ(compare("deg/s", "Hz").factor, 1.0 / 360);
  EXPECT_EQ(compare("s", "rad/s").result, R::Mismatch);
  EXPECT_EQ(compare("Hz", "1/s").result, R::Mismatch);
  EXPECT_EQ(compare("samples", "s").result, R::Mismatch);

  // Per element; a single unit stands for every element.
  const units::Comparison el = compare("deg, deg/s", "deg, rad/s");
  EXPECT_EQ(el.result, R::Convert);
  EXPECT_EQ(el.element, 1u);
  EXPECT_DOUBLE_EQ(el.factor, kPi / 180);
  EXPECT_EQ(compare("s", "s, s").result, R::Same);
  const units::Comparison broad = compare("s", "s, -");
  EXPECT_EQ(broad.result, R::Mismatch);
  EXPECT_EQ(broad.element, 1u);
  // A mismatch anywhere outweighs a conversion before it.
  const units::Comparison both = compare("ms, s", "s, rad");
  EXPECT_EQ(both.result, R::Mismatch);
  EXPECT_EQ(both.element, 1u);
  EXPECT_EQ(compare("s, s", "s, s, -").result, R::Count);
}

TEST(Units, CheckNamesBothUnitsAndTheConversionOrBothDimensions) {
  EXPECT_EQ(checkMessage("ms", "s"), "v is in ms but 'p' of T is in s: multiply by 1e-3, or declare v in s");
  EXPECT_EQ(checkMessage("Hz", "rad/s"),
            "v is in Hz but 'p' of T is in rad/s: multiply by 2*pi, or declare v in rad/s");
  EXPECT_EQ(checkMessage("s", "rad/s"),
            "v is in s (time) but 'p' of T is in rad/s (angle/time): the dimensions differ");
  EXPECT_EQ(checkMessage("deg, deg/s", "deg, rad/s"),
            "v is in deg, deg/s but 'p' of T is in deg, rad/s: element 1 is in deg/s where rad/s is expected: "
            "multiply it by pi/180, or declare v in deg, rad/s");
  EXPECT_EQ(checkMessage("s, -", "s, s"),
            "v is in s, - but 'p' of T is in s, s: element 1 is in - (dimensionless) where s (time) is expected");
  EXPECT_EQ(checkMessage("s, s", "s, s, -"),
            "v is in s, s (2 units) but 'p' of T is in s, s, - (3 units): give one unit for all elements, or one "
            "per element");
  EXPECT_EQ(checkMessage("rad/s", "rad/s"), "");
  EXPECT_EQ(checkMessage("", "s"), "");  // a side that declares no unit is not checked
  EXPECT_EQ(checkMessage("ms", ""), "");
  // A unit a block type declares that does not parse is the plugin's error.
  Error e = errorOf([] { units::check("s", "v", "sec", "'p' of T", {}); }, ErrorCode::Plugin);
  EXPECT_EQ(e.message(), "unit \"sec\" of 'p' of T (as its block type declares it): unknown unit 'sec'; did you "
                         "mean 's'?");
}

TEST(LoaderUnits, MillisecondsIntoSecondsFailsWithTheConversion) {
  Error e = loadError(R"({"t_ms": {"value": 500, "unit": "ms"}})",
                      R"({"id": "cmd", "type": "Step", "params": {"time": "t_ms"}})");
  EXPECT_EQ(e.where().file, "mem.json");
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/time");
  EXPECT_EQ(e.where().block_path, "cmd");
  EXPECT_EQ(e.message(), "t_ms is in ms but 'time' of Step is in s: multiply by 1e-3, or declare t_ms in s");
}

TEST(LoaderUnits, HertzIntoRadiansPerSecondFailsNamingTwoPi) {
  Error e = loadError(R"({"f": {"value": 2, "unit": "Hz"}})",
                      R"({"id": "w", "type": "Sine", "params": {"frequency": " f "}})");
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/frequency");
  EXPECT_EQ(e.message(), "f is in Hz but 'frequency' of Sine is in rad/s: multiply by 2*pi, or declare f in rad/s");
}

TEST(LoaderUnits, DegreesAndRadiansConvertBothWays) {
  Error deg = loadError(R"({"phi": {"value": 30, "unit": "deg"}})",
                        R"({"id": "w", "type": "Sine", "params": {"phase": "phi"}})");
  EXPECT_EQ(deg.message(), "phi is in deg but 'phase' of Sine is in rad: multiply by pi/180, or declare phi in rad");
  Error rad = loadError(R"({"a": {"value": 0.5, "unit": "rad"}})",
                        R"({"id": "l", "type": "Limit", "params": {"angle": "a"}})");
  EXPECT_EQ(rad.message(), "a is in rad but 'angle' of Limit is in deg: multiply by 180/pi, or declare a in deg");
}

TEST(LoaderUnits, TimeIntoAngleOverTimeFailsNamingBothDimensions) {
  Error e = loadError(R"({"t": {"value": 2, "unit": "s"}})",
                      R"({"id": "w", "type": "Sine", "params": {"frequency": "t"}})");
  EXPECT_EQ(e.message(),
            "t is in s (time) but 'frequency' of Sine is in rad/s (angle/time): the dimensions differ");
}

TEST(LoaderUnits, AgreeingMissingOrInferredUnitsPass) {
  // The same unit, and another spelling of it.
  DiagramNode same = load(R"({"t": {"value": 0.5, "unit": "s"}, "w": {"value": 3, "unit": "cycle/s"}})",
                          R"({"id": "cmd", "type": "Step", "params": {"time": "t"}},
                             {"id": "f", "type": "Sine", "params": {"frequency": "2*pi*w"}})");
  EXPECT_DOUBLE_EQ(blockById(same, "cmd").params.scalar("time"), 0.5);
  EXPECT_EQ(same.variables.at("t").unit, "s");
  DiagramNode hz = load(R"({"w": {"value": 3, "unit": "Hz"}})",
                        R"({"id": "f", "type": "Schedule", "params": {"rows": [["w", 0, 0, 1]]}})");
  EXPECT_EQ(hz.variables.at("w").unit, "Hz");
  // A variable without a unit, or with an empty one.
  DiagramNode none = load(R"({"t": 0.25, "u": {"value": 0.5, "unit": ""}})",
                          R"({"id": "a", "type": "Step", "params": {"time": "t"}},
                             {"id": "b", "type": "Step", "params": {"time": "u"}})");
  EXPECT_DOUBLE_EQ(blockById(none, "a").params.scalar("time"), 0.25);
  // A compound expression is not inferred: the author converted, or chose not to.
  DiagramNode compound = load(R"({"t_ms": {"value": 500, "unit": "ms"}})",
                              R"({"id": "cmd", "type": "Step", "params": {"time": "1e-3*t_ms"}})");
  EXPECT_DOUBLE_EQ(blockById(compound, "cmd").params.scalar("time"), 0.5);
  // A parameter that declares no unit takes any.
  DiagramNode open = load(R"({"t_ms": {"value": 500, "unit": "ms"}})",
                          R"({"id": "g", "type": "Gain", "params": {"K": "t_ms"}})");
  EXPECT_DOUBLE_EQ(open.blocks[0].params.scalar("K"), 500.0);
}

TEST(LoaderUnits, AUnitPerElementIsComparedElementByElement) {
  DiagramNode ok = load(R"({"rows": {"value": [[1, 2, 0, 1]], "unit": "s, s, -, -"}})",
                        R"({"id": "s", "type": "Schedule", "params": {"rows": "rows"}})");
  EXPECT_EQ(ok.blocks[0].params.matrix("rows").cols(), 4);
  Error e = loadError(R"({"rows": {"value": [[1, 2000, 0, 1]], "unit": "s, ms, -, -"}})",
                      R"({"id": "s", "type": "Schedule", "params": {"rows": "rows"}})");
  EXPECT_EQ(e.message(), "rows is in s, ms, -, - but 'rows' of Schedule is in s, s, -, -: element 1 is in ms where "
                         "s is expected: multiply it by 1e-3, or declare rows in s, s, -, -");
}

TEST(LoaderUnits, ASuperblockParamCarriesItsUnitIntoTheSubDiagram) {
  const std::string sub = R"({"id": "sub", "type": "SuperBlock", "params": {"t": "t_ms"},
      "diagram": {"format": "superblock/1", "variables": {"t": {"value": 1, "unit": "s"}},
                  "blocks": [{"id": "cmd", "type": "Step", "params": {"time": "t"}}]}})";
  Error e = loadError(R"({"t_ms": {"value": 500, "unit": "ms"}})", sub);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/t");
  EXPECT_EQ(e.where().block_path, "sub");
  EXPECT_EQ(e.message(), "t_ms is in ms but 't' of SuperBlock 'sub' is in s: multiply by 1e-3, or declare t_ms in s");
  // In agreeing units the sub-diagram's variable keeps its declared unit, and so does its resolved form.
  DiagramNode d = load(R"({"t_ms": {"value": 0.5, "unit": "s"}})", sub);
  EXPECT_EQ(d.blocks[0].sub->variables.at("t").unit, "s");
  EXPECT_EQ(d.resolved["blocks"][0]["diagram"]["variables"]["t"],
            nlohmann::json::parse(R"({"value": 0.5, "unit": "s"})"));
  EXPECT_EQ(d.resolved["blocks"][0]["params"]["t"], 0.5);
}

TEST(LoaderUnits, AVariableDefinedAsAnotherIsChecked) {
  Error e = loadError(R"({"t_ms": {"value": 500, "unit": "ms"}, "t": {"expr": "t_ms", "unit": "s"}})",
                      R"({"id": "g", "type": "Sink"})");
  EXPECT_EQ(e.where().pointer, "/variables/t/expr");
  EXPECT_EQ(e.message(), "t_ms is in ms but variable 't' is in s: multiply by 1e-3, or declare t_ms in s");
  // --set t=t_ms is the same definition, from the command line.
  LoadOptions set;
  set.set["t"] = "t_ms";
  Error s = loadError(R"({"t_ms": {"value": 500, "unit": "ms"}, "t": {"value": 1, "unit": "s"}})",
                      R"({"id": "g", "type": "Sink"})", "", set);
  EXPECT_EQ(s.message(),
            "--set t=t_ms: t_ms is in ms but variable 't' is in s: multiply by 1e-3, or declare t_ms in s");
}

TEST(LoaderUnits, SampleTimesAndSimulationTimesAreInSeconds) {
  Error st = loadError(R"({"T_ms": {"value": 10, "unit": "ms"}})",
                       R"({"id": "cmd", "type": "Step", "sample_time": "T_ms"})",
                       R"(, "simulation": {"step": 0.01})");
  EXPECT_EQ(st.where().pointer, "/blocks/0/sample_time");
  EXPECT_EQ(st.message(), "T_ms is in ms but sample_time is in s: multiply by 1e-3, or declare T_ms in s");
  Error step = loadError(R"({"h": {"value": 1, "unit": "ms"}})", R"({"id": "g", "type": "Sink"})",
                         R"(, "simulation": {"step": "h"})");
  EXPECT_EQ(step.where().pointer, "/simulation/step");
  EXPECT_EQ(step.message(), "h is in ms but simulation.step is in s: multiply by 1e-3, or declare h in s");
  DiagramNode ok = load(R"({"T": {"value": 0.01, "unit": "s"}})",
                        R"({"id": "cmd", "type": "Step", "sample_time": "T"})",
                        R"(, "simulation": {"step": "T", "t_final": 1})");
  EXPECT_DOUBLE_EQ(ok.simulation->step, 0.01);
}

TEST(LoaderUnits, AnExtendingFileMustKeepTheUnitsOfTheBase) {
  TempDir dir;
  dir.write("base.json", R"({"format": "superblock/1", "variables": {"T": {"value": 0.01, "unit": "s"}},
                             "blocks": [{"id": "g", "type": "Sink"}]})");
  dir.write("fast.json", R"({"format": "superblock/1", "extends": "base.json",
                             "variables": {"T": {"value": 5, "unit": "ms"}}})");
  dir.write("same.json", R"({"format": "superblock/1", "extends": "base.json",
                             "variables": {"T": {"value": 0.005, "unit": "s"}}})");
  Error e = errorOf([&] { loadDiagram(dir.path() / "fast.json", testRegistry()); }, ErrorCode::ParamValue);
  EXPECT_EQ(e.where().file, (dir.path() / "fast.json").string());
  EXPECT_EQ(e.where().pointer, "/variables/T/unit");
  EXPECT_EQ(e.message(), "variable 'T' is in ms but variable 'T' of " + (dir.path() / "base.json").string() +
                             " is in s: multiply by 1e-3, or declare variable 'T' in s");
  DiagramNode d = loadDiagram(dir.path() / "same.json", testRegistry());
  EXPECT_DOUBLE_EQ(d.variables.at("T").number(0, 0), 0.005);
  EXPECT_EQ(d.variables.at("T").unit, "s");
}

TEST(LoaderUnits, AnUnknownUnitIsALocatedError) {
  Error e = loadError(R"({"T": {"value": 0.01, "unit": "sec"}})", R"({"id": "g", "type": "Sink"})");
  EXPECT_EQ(e.where().file, "mem.json");
  EXPECT_EQ(e.where().pointer, "/variables/T/unit");
  EXPECT_EQ(e.message(), "unit \"sec\" of variable 'T': unknown unit 'sec'; did you mean 's'?");
}

TEST(LoaderUnits, TheResolvedDiagramKeepsEachVariablesUnit) {
  DiagramNode d = load(R"({"T": {"value": 0.01, "unit": "s", "doc": "period"}, "k": 2,
                           "x0": {"value": [0, 1], "unit": "deg, deg/s"}})",
                       R"({"id": "g", "type": "Gain", "params": {"K": "k"}})");
  EXPECT_EQ(d.resolved["variables"]["T"], nlohmann::json::parse(R"({"value": 0.01, "unit": "s"})"));
  EXPECT_EQ(d.resolved["variables"]["x0"], nlohmann::json::parse(R"({"value": [0, 1], "unit": "deg, deg/s"})"));
  EXPECT_EQ(d.resolved["variables"]["k"], 2.0);
  // It loads again as the same document, units checked again.
  DiagramNode again = loadDiagram(d.resolved, "resolved.json", testRegistry());
  EXPECT_EQ(again.resolved, d.resolved);
  EXPECT_EQ(again.variables.at("x0").unit, "deg, deg/s");
}

// The shipped block types and diagrams (std, aero, adaptive).

TEST(ShippedUnits, EveryUnitABlockTypeDeclaresParses) {
  const Registry& registry = superblock::testing::registry();
  std::size_t with_unit = 0;
  for (const auto& type : registry.types())
    for (const auto& p : registry.find(type)->params) {
      if (p.unit.empty()) continue;
      ++with_unit;
      EXPECT_NO_THROW(units::parse(p.unit, {}, "'" + p.name + "' of " + type)) << type << "." << p.name;
    }
  EXPECT_GE(with_unit, 13u);  // 13 when written: a check that found none would pass vacuously
}

TEST(ShippedUnits, EveryShippedDiagramLoadsWithItsUnitsChecked) {
  const std::filesystem::path root = std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams";
  std::size_t loaded = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".json" || e.path().filename() == "example_plugin_lag.json") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    const auto doc = nlohmann::json::parse(text.str(), nullptr, false);
    if (!doc.is_object() || doc.value("format", "") != "superblock/1") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(loadDiagram(e.path(), superblock::testing::registry()));
    ++loaded;
  }
  EXPECT_GE(loaded, 25u);
}
