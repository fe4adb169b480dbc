// The AFTI/F-16 longitudinal models of Tables A-2 (Mach 0.9) and A-3 (Mach 0.3), 10,000 ft, as
// printed: derivatives in print order X'th X'u X'a X'q X'de X'df, Z'..., M'..., state
// (theta, u, alpha, q) in (deg, ft/s, deg, deg/s), inputs (elevator, flaperon) in deg; and their
// difference-equation models (3-9) at T = 0.01 s, as printed. One copy for every test area.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

namespace thesis_tables {

inline const char* const kMach09Derivatives[18] = {
    "-32.1643219", "-.0157924", "44.494278", "-23.7776337", "-.6077153", "19.4285583",
    "-.0008136",   "-.0000361", "-2.0889177", ".9999598",   "-.2098655", "-.3693079",
    ".0002939",    "-.0005463", "5.5969896", "-1.0057726",  "-31.939163", "-9.9644833"};
inline const char* const kMach03Derivatives[18] = {
    "-31.8838959", "-.0122359", "17.7885132", "-45.3607635", "1.6643476",  "-4.29844",
    "-.0127706",   "-.0002911", "-.4893466",  ".9999136",    "-.0770782",  "-.0691358",
    ".0007531",    ".00006",    "1.7894831",  "-.3870971",   "-3.2519884", ".3253066"};

// B_1 as printed in the tables (row-major).
inline const double kMach09B1[4] = {.00206579, .00365134, -.3178785, -.0992575};
inline const double kMach03B1[4] = {.000768645, .00068963, -.03246486, .00324069};

// A printed number and the one tolerance every test compares it with: one unit in its last printed
// digit, taken no finer than its 7th significant digit. The tables come from a single-precision
// computation (about 7 significant digits) whose last printed digit is sometimes rounded, sometimes
// cut off (a4 of Table A-2, printed .9693739519, is .96937395119 to double precision).
struct Printed {
  double value;
  double tol;
};
inline Printed printed(const std::string& text) {
  const double v = std::stod(text);
  const auto dot = text.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(v))));  // of the 1st digit
  const int seventh = 6 - exponent;  // decimal place of the 7th significant digit
  return {v, std::pow(10.0, -std::min(decimals, seventh))};
}

// Tables, "Difference Equation Model Parameters" (3-9), exactly as printed.
struct DifferenceTable {
  const char* name;
  int condition;        // 0 = Mach 0.9 (Table A-2), 1 = Mach 0.3 (Table A-3), as in afti_f16.json
  const char* const* derivatives;  // the 18 printed stability derivatives
  const char* a[4];     // A_i = a_i I
  const char* b[4][4];  // B_i row-major (b11, b12, b21, b22)
};

struct Airframe {
  Eigen::MatrixXd A, B, C;
};

inline Airframe airframe(const double* d) {
  Airframe a;
  a.A.resize(4, 4);
  a.A << 0, 0, 0, 1, d[0], d[1], d[2], d[3], d[6], d[7], d[8], d[9], d[12], d[13], d[14], d[15];
  a.B.resize(4, 2);
  a.B << 0, 0, d[4], d[5], d[10], d[11], d[16], d[17];
  a.C.resize(2, 4);
  a.C << 1, 0, -1, 0, 0, 0, 0, 1;  // flight-path angle theta - alpha (4-2), pitch rate q
  return a;
}

inline Airframe airframe(const char* const* printed) {
  double d[18];
  for (int j = 0; j < 18; ++j) d[j] = std::stod(printed[j]);
  return airframe(d);
}

inline const DifferenceTable kDifferenceTables[2] = {
    {"Table A-2 (Mach 0.9)", 0, kMach09Derivatives,
     {"-3.9697145", "5.90880295", "-3.90846236", ".9693739519"},
     {{".00206579", ".00365134", "-.3178785", "-.0992575"},
      {"-.0062434", "-.0109394", ".94689976", ".29550238"},
      {".00622259", ".01090232", "-.9401651", "-.2932328"},
      {"-.002045", "-.0036142", ".31114387", ".09698786"}}},
    {"Table A-3 (Mach 0.3)", 1, kMach03Derivatives,
     {"-3.99131", "5.97377273", "-3.9736152", ".991152575"},
     {{".000768645", ".00068963", "-.03246486", ".00324069"},
      {"-.00230457", "-.0020662", ".097218426", "-.0097182"},
      {".002301487", ".0020636", "-.09704231", ".0097143"},
      {"-.00076556", "-.0006870", ".032288744", "-.0032368"}}},
};

inline Eigen::Matrix2d b1Matrix(const double* b) {
  Eigen::Matrix2d m;
  m << b[0], b[1], b[2], b[3];
  return m;
}

}  // namespace thesis_tables
