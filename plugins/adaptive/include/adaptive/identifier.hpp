// The ADAPT block's algorithm (Figure 4-70, the thesis' FORTRAN subroutine): perturbation
// conditioning of the delayed input/output samples, the regressor of the vector difference
// equation (3-9)/(3-12)/(C-1), Hagglund's estimator (U-D form), the parameter-estimate filter and
// the scaling of Section 4.4.5. Output: the filtered step-response matrix estimate H = B_1.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "adaptive/data_conditioning.hpp"
#include "adaptive/hagglund_estimator.hpp"
#include "superblock/host/analysis/lti.hpp"

namespace adaptive {

enum class EstimationMode {
  B1,    // identify the m*m elements of B_1 only; the rest of the order-n model is the fixed part
  Full,  // identify [B_1 .. B_N (rows), a_1 .. a_N] of an order-N model (C-1)
};
enum class FixedPart {
  Current,  // fixed part from the plant's current A, B (recomputed when they change)
  Nominal,  // fixed part latched at switch-on
};

struct IdentifierConfig {
  EstimationMode mode = EstimationMode::B1;
  int order = 4;                 // N of (3-9); B1 mode needs N = states
  FixedPart fixed_part = FixedPart::Current;
  double scale_factor = 1.0;     // SF of (4-23)
  double switch_on = 2.0;        // s; before it only the variance estimator runs and H = H0
  double T = 0.01;               // s
  HagglundConfig hagglund;
  ConditioningConfig conditioning;
  Eigen::MatrixXd C;             // outputs x states (outputs = inputs)
  Eigen::MatrixXd H0;            // initial step-response matrix, outputs x inputs
};

class StepResponseIdentifier {
 public:
  // Throws std::invalid_argument naming the field on an inconsistent configuration.
  StepResponseIdentifier(int states, const IdentifierConfig& config);

  int states() const { return n_; }
  int outputs() const { return m_; }
  int order() const { return N_; }
  int parameters() const { return np_; }
  int historyLength() const { return N_ + 1; }  // delayed samples needed in u_del and y_del

  // One sample at time t. u_del = [u(k-1); ...; u(k-L)], y = y(k), y_del = [y(k-1); ...; y(k-L)]
  // with L >= historyLength(); A (states x states) and B (states x inputs) of the current plant.
  void step(double t, const Eigen::Ref<const Eigen::VectorXd>& u_del,
            const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& y_del,
            const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B);

  const Eigen::MatrixXd& H() const { return H_; }          // filtered estimate (H0 before switch-on)
  const Eigen::MatrixXd& rawB1() const { return raw_B1_; }  // unfiltered, unscaled estimate
  bool adapting() const { return adapting_; }
  const HagglundEstimator& estimator() const { return est_; }
  void covarianceDiagonal(Eigen::Ref<Eigen::VectorXd> out) const { est_.covarianceDiagonal(out); }
  std::int64_t plantRejections() const { return plant_rejections_; }  // non-finite A or B refused
  std::int64_t filterHolds() const { return filter_holds_; }          // non-finite H held
  // The regression of the last step (for tests): rows phi_i', targets and fixed parts.
  const Eigen::MatrixXd& regressor() const { return Phi_; }
  const Eigen::VectorXd& target() const { return z_; }
  const Eigen::VectorXd& fixedPart() const { return omega_; }
  // The difference equation the fixed part comes from: a_0..a_n and [B_1 ... B_n].
  const Eigen::VectorXd& fixedDenominator() const { return fixed_a_; }
  const Eigen::MatrixXd& fixedNumerators() const { return fixed_B_; }

 private:
  void refreshPlant(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B);
  void initialTheta();

  const int n_, m_, N_, np_;
  IdentifierConfig cfg_;
  Scaling scale_;
  superblock::lti::DifferenceEquationWorkspace ws_;
  Eigen::MatrixXd A_, B_;           // plant of the last refresh
  bool have_plant_ = false;
  Eigen::VectorXd fixed_a_;         // a_0..a_n of the fixed part
  Eigen::MatrixXd fixed_B_;         // [B_1 ... B_n], m x (m n)
  std::vector<PerturbationFilter> fu_, fy_;  // per lag: u lags 1..N, y lags 0..N
  Eigen::MatrixXd Phi_;
  Eigen::VectorXd z_, omega_, theta_B1_, theta_init_;
  HagglundEstimator est_;
  ParameterFilter pfilter_;
  Eigen::MatrixXd H_, raw_B1_;
  bool adapting_ = false, started_ = false;
  std::int64_t plant_rejections_ = 0, filter_holds_ = 0;
};

}  // namespace adaptive
