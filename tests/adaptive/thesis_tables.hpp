// The AFTI/F-16 longitudinal models of Tables A-2 (Mach 0.9) and A-3 (Mach 0.3), 10,000 ft, as
// printed: derivatives in print order X'th X'u X'a X'q X'de X'df, Z'..., M'..., state
// (theta, u, alpha, q) in (deg, ft/s, deg, deg/s), inputs (elevator, flaperon) in deg.
#pragma once

#include <string>

#include <Eigen/Dense>

namespace adaptive_test {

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

inline Eigen::Matrix2d b1Matrix(const double* b) {
  Eigen::Matrix2d m;
  m << b[0], b[1], b[2], b[3];
  return m;
}

}  // namespace adaptive_test
