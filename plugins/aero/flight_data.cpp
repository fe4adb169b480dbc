#include "flight_data.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "superblock/host/analysis/lti.hpp"

namespace superblock::aero {
namespace {

using Json = nlohmann::json;

class Reader {
 public:
  Reader(std::string file, std::string block_path)
      : file_(std::move(file)), block_(std::move(block_path)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message,
                         ErrorCode code = ErrorCode::ParamValue) const {
    Location where;
    where.file = file_;
    where.pointer = pointer;
    where.block_path = block_;
    throw Error(code, where, "flight data: " + message);
  }

  const Json& member(const Json& obj, const std::string& pointer, const std::string& key) const {
    if (!obj.is_object()) fail(pointer, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(pointer, "missing key \"" + key + "\"", ErrorCode::MissingKey);
    return *it;
  }

  double number(const Json& obj, const std::string& pointer, const std::string& key) const {
    const Json& v = member(obj, pointer, key);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(pointer + "/" + escape(key), "\"" + key + "\" must be a finite number");
    return v.get<double>();
  }

  static std::string escape(const std::string& key) {
    std::string s;
    for (char c : key) {
      if (c == '~') s += "~0";
      else if (c == '/') s += "~1";
      else s += c;
    }
    return s;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_, block_;
};

constexpr const char* kFormat = "superblock-aero-data/1";
const char* kStates[] = {"theta", "u", "alpha", "q"};
const char* kInputs[] = {"de", "df"};
const char* kSurfaces[] = {"elevator", "flaperon"};

FlightCondition readCondition(const Reader& r, const Json& c, const std::string& ptr) {
  FlightCondition fc;
  const Json& name = r.member(c, ptr, "name");
  if (!name.is_string() || name.get<std::string>().empty())
    r.fail(ptr + "/name", "\"name\" must be a non-empty string");
  fc.name = name.get<std::string>();

  const std::string dptr = ptr + "/derivatives";
  const Json& d = r.member(c, ptr, "derivatives");
  fc.A = Eigen::MatrixXd::Zero(4, 4);
  fc.B = Eigen::MatrixXd::Zero(4, 2);
  fc.A(0, 3) = 1.0;  // theta_dot = q
  const char* rows[] = {"X'", "Z'", "M'"};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) fc.A(i + 1, j) = r.number(d, dptr, std::string(rows[i]) + kStates[j]);
    for (int j = 0; j < 2; ++j) fc.B(i + 1, j) = r.number(d, dptr, std::string(rows[i]) + kInputs[j]);
  }
  if (d.size() != 18)
    r.fail(dptr, "expected exactly the 18 derivatives X'theta..M'df, found " + std::to_string(d.size()) +
                     " keys");

  const std::string lptr = ptr + "/limits";
  const Json& lim = r.member(c, ptr, "limits");
  fc.pos_upper.resize(2);
  fc.pos_lower.resize(2);
  fc.rate_limit.resize(2);
  for (int s = 0; s < 2; ++s) {
    const std::string sptr = lptr + "/" + kSurfaces[s];
    const Json& l = r.member(lim, lptr, kSurfaces[s]);
    fc.pos_upper(s) = r.number(l, sptr, "upper");
    fc.pos_lower(s) = r.number(l, sptr, "lower");
    fc.rate_limit(s) = r.number(l, sptr, "rate");
    if (!(fc.pos_lower(s) < 0.0 && fc.pos_upper(s) > 0.0))
      r.fail(sptr, "position limits must bracket the trim position: need lower < 0 < upper");
    if (!(fc.rate_limit(s) > 0.0)) r.fail(sptr + "/rate", "rate limit must be > 0");
  }

  const std::string tptr = ptr + "/trim";
  const Json& trim = r.member(c, ptr, "trim");
  fc.trim_surfaces.resize(2);
  fc.trim_surfaces(0) = r.number(trim, tptr, "delta_e_T");
  fc.trim_surfaces(1) = r.number(trim, tptr, "delta_f_T");
  return fc;
}

}  // namespace

FlightData readFlightData(const std::string& file, const std::string& block_path) {
  Reader r(file, block_path);
  std::ifstream in(file);
  if (!in) r.fail("", "cannot read flight data file '" + file + "'", ErrorCode::Io);
  std::stringstream ss;
  ss << in.rdbuf();
  Json doc;
  try {
    doc = Json::parse(ss.str());
  } catch (const Json::parse_error& e) {
    std::string what = e.what();  // its "; last read: '...'" would quote the file
    if (const auto last = what.find("; last read: '"); last != std::string::npos) {
      const auto end = what.find("'; ", last + 14);  // "; expected ..." may follow
      what.erase(last, end == std::string::npos ? std::string::npos : end + 1 - last);
    }
    r.fail("", "'" + file + "' is not valid JSON: " + what, ErrorCode::Json);
  }
  const Json& format = r.member(doc, "", "format");
  if (!format.is_string() || format.get<std::string>() != kFormat)
    r.fail("/format", "format " + format.dump() + " is not supported; expected \"" + kFormat + "\"",
           ErrorCode::Format);

  FlightData data;
  data.file = file;
  const Json& C = r.member(doc, "", "C");
  data.C = Eigen::MatrixXd::Zero(2, 4);
  if (!C.is_array() || C.size() != 2) r.fail("/C", "\"C\" must be 2 rows of 4 numbers");
  for (int i = 0; i < 2; ++i) {
    if (!C[i].is_array() || C[i].size() != 4) r.fail("/C/" + std::to_string(i), "expected 4 numbers");
    for (int j = 0; j < 4; ++j) {
      if (!C[i][j].is_number()) r.fail("/C/" + std::to_string(i) + "/" + std::to_string(j), "expected a number");
      data.C(i, j) = C[i][j].get<double>();
    }
  }
  const Json& conds = r.member(doc, "", "conditions");
  if (!conds.is_array() || conds.empty()) r.fail("/conditions", "\"conditions\" must be a non-empty array");
  for (std::size_t k = 0; k < conds.size(); ++k)
    data.conditions.push_back(readCondition(r, conds[k], "/conditions/" + std::to_string(k)));
  return data;
}

const std::vector<std::string>& flightQuantities() {
  static const std::vector<std::string> q = {"A", "B", "H", "pos_upper", "pos_lower", "rate_limit",
                                             "trim_surfaces"};
  return q;
}

namespace {
Eigen::VectorXd rowMajor(const Eigen::MatrixXd& m) {
  Eigen::VectorXd v(m.size());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) v(i * m.cols() + j) = m(i, j);
  return v;
}
}  // namespace

Eigen::MatrixXd quantityTable(const FlightData& data, const std::string& quantity, double T) {
  Eigen::MatrixXd out;
  for (std::size_t k = 0; k < data.conditions.size(); ++k) {
    const FlightCondition& c = data.conditions[k];
    Eigen::VectorXd v;
    if (quantity == "A") v = rowMajor(c.A);
    else if (quantity == "B") v = rowMajor(c.B);
    else if (quantity == "H") v = rowMajor(lti::stepResponseMatrix(c.A, c.B, data.C, T));
    else if (quantity == "pos_upper") v = c.pos_upper;
    else if (quantity == "pos_lower") v = c.pos_lower;
    else if (quantity == "rate_limit") v = c.rate_limit;
    else if (quantity == "trim_surfaces") v = c.trim_surfaces;
    else throw Error(ErrorCode::Internal, {}, "unknown flight quantity '" + quantity + "'");
    if (k == 0) out.resize(static_cast<Eigen::Index>(data.conditions.size()), v.size());
    out.row(static_cast<Eigen::Index>(k)) = v.transpose();
  }
  return out;
}

}  // namespace superblock::aero
