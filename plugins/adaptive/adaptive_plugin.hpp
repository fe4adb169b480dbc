// The adaptive plugin: CTRL (PorterPI), ADAPT (Hagglund) and P-INDX (PerformanceIndex) blocks,
// thin wrappers around the kernels in include/adaptive/.
#pragma once

#include <QObject>
#include <string>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "superblock/sdk/params.hpp"
#include "superblock/sdk/plugin.hpp"

namespace adaptive_blocks {

class AdaptivePlugin : public QObject, public superblock::BlockPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID SUPERBLOCK_PLUGIN_IID FILE "adaptive_plugin.json")
  Q_INTERFACES(superblock::BlockPlugin)

 public:
  void registerBlocks(superblock::Registry& registry) override;
};

void registerPorterPI(superblock::Registry& registry);
void registerHagglund(superblock::Registry& registry);
void registerPerformanceIndex(superblock::Registry& registry);

// Kernels report bad configuration as std::invalid_argument("<field>: <reason>"); this turns it
// into superblock::Error at that parameter (or at the block when no parameter has that name).
[[noreturn]] void rethrowAsParamError(const superblock::Params& p, const std::exception& e);

template <class F>
auto withParamErrors(const superblock::Params& p, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    rethrowAsParamError(p, e);
  }
}

// Row-major JSON array of arrays.
nlohmann::json matrixJson(const Eigen::MatrixXd& m);
nlohmann::json vectorJson(const Eigen::VectorXd& v);

// The Mach 0.9 step-response matrix of Table A-2, row-major: the default H0.
inline const char* const kTableA2B1Doc = "Table A-2 (Mach 0.9, 10,000 ft) B1 = H(T), row-major h11 h12 h21 h22";
nlohmann::json tableA2B1();

}  // namespace adaptive_blocks
