// Seed 001's stability argument, checked numerically: on a synthetic plant where the dynamics are
// known exactly (ε ≡ 0, so the system is (19) with the ideal control (20)), the camera sees the
// true hand instantly and the kinematics are wrong by up to 10 %, the Lyapunov function (30)
//   V = ½ sᵀs + ½ e_xᵀ (k1 + β k2) e_x + ½ Δγᵀ k_f Δγ
// does not increase under the adaptation law (22) with its first term's sign corrected, and does
// increase with the sign as printed.
#include "exoservo/adaptive/kinematic_adaptation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exoservo/adaptive/filtered_regressor.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "models.hpp"

namespace exoservo::adaptive {
namespace {

using core::Vector7;
using kinematics::Frames;
using kinematics::RobotModel;

struct LyapunovRun {
  double v0 = 0.0;
  double v_end = 0.0;
  double max_increase = 0.0;        ///< largest V(k+1) − V(k)
  double max_gamma_increase = 0.0;  ///< largest increase of ½ Δγᵀ k_f Δγ alone
  double gamma_error_start = 0.0;   ///< ‖Δγ‖, m
  double gamma_error_end = 0.0;
};

enum class Law {
  kCorrected,           ///< the library's (22)
  kPrinted,             ///< (22) with the first term's sign as printed
  kCorrectedFirstTerm,  ///< only the identification term, corrected sign
  kPrintedFirstTerm,    ///< only the identification term, printed sign
};

// One synthetic closed loop under the given adaptation law.
LyapunovRun run_synthetic_loop(Law law) {
  const bool printed_sign = law == Law::kPrinted || law == Law::kPrintedFirstTerm;
  const bool first_term_only = law == Law::kCorrectedFirstTerm || law == Law::kPrintedFirstTerm;
  const RobotModel nominal = testing::shipped_robot();
  Vector5 gamma_true = kinematics::kinematic_parameters(nominal);
  gamma_true[kinematics::kUpperArm] *= 0.92;
  gamma_true[kinematics::kForearm] *= 1.08;
  gamma_true.tail<3>() += Vector3(0.008, -0.006, 0.005);
  const RobotModel truth = kinematics::with_kinematic_parameters(nominal, gamma_true);
  RobotModel estimate = nominal;

  AdaptationGains gains{Vector5::Zero(), 20.0, 70.0, 10.0};  // k1, k2, β of seed 001 §4.1
  // k_f = 100 as shipped: V0 then bounds ‖Δγ‖ to a few centimetres, so the estimated Jacobian
  // stays far from singular (V non-increasing bounds Δγᵀ k_f Δγ by 2 V0, nothing tighter).
  gains.k_f = Vector5::Constant(100.0);
  const double k3 = 18.0;
  const double dt = 1e-4;
  const Vector5 gamma0 = kinematics::kinematic_parameters(nominal);
  const Vector5 wide = Vector5::Constant(1.0);
  KinematicAdaptation adaptation(gains, gamma0, gamma0 - wide, gamma0 + wide);
  Vector5 gamma_hat = gamma0;
  FilteredRegressor filter(5.0, dt);

  Vector7 q;
  q << 0.5, 0.5, 0.1, 1.4, 0.1, -0.1, 0.1;
  Vector7 dq = Vector7::Zero();
  Frames ft;
  Frames fe;
  kinematics::forward_kinematics(truth, q, ft);
  const Vector3 x_start = ft.T_base_tool.translation();
  filter.reset(kinematics::position_regressor(ft), x_start);
  // A smooth reach of 6 cm with a 2 cm initial offset, so e_x, ė_x and Δγ all start non-zero.
  const auto reference = [&](double t, Vector3& x, Vector3& dx, Vector3& ddx) {
    const Vector3 dir(0.6, 0.48, -0.64);
    const double w = 2.0;
    x = x_start + Vector3(0.02, 0.0, 0.0) + 0.06 * dir * std::sin(w * t);
    dx = 0.06 * dir * w * std::cos(w * t);
    ddx = -0.06 * dir * w * w * std::sin(w * t);
  };

  LyapunovRun run;
  double v_previous = 0.0;
  double v_gamma_previous = 0.0;
  Vector7 s = Vector7::Zero();
  bool first = true;
  for (int k = 0; k <= 20000; ++k) {  // 2 s
    const double t = k * dt;
    kinematics::forward_kinematics(truth, q, ft);
    estimate = kinematics::with_kinematic_parameters(nominal, gamma_hat);
    kinematics::forward_kinematics(estimate, q, fe);
    const core::Matrix37 J = kinematics::tool_jacobian(fe).topRows<3>();
    Vector3 xd;
    Vector3 dxd;
    Vector3 ddxd;
    reference(t, xd, dxd, ddxd);
    const Vector3 e = ft.T_base_tool.translation() - xd;  // the camera sees the true hand
    const Eigen::Matrix<double, 7, 3> J_pinv = J.transpose() * (J * J.transpose()).inverse();
    const Vector7 eta_r_dot = J_pinv * (dxd - gains.beta * e);
    if (first) {  // start moving at the required velocity: s(0) = 0
      dq = eta_r_dot;
      first = false;
    }
    const Vector3 e_dot_hat = J * dq - dxd;
    const Vector3 s_x = e_dot_hat + gains.beta * e;
    const Vector5 dgamma = gamma_true - gamma_hat;
    const double v_gamma = 0.5 * dgamma.dot(gains.k_f.cwiseProduct(dgamma));
    const double v = 0.5 * s.squaredNorm() + 0.5 * (gains.k1 + gains.beta * gains.k2) * e.squaredNorm() + v_gamma;
    if (k == 0) {
      run.v0 = v;
      run.gamma_error_start = dgamma.norm();
    } else {
      run.max_increase = std::max(run.max_increase, v - v_previous);
      run.max_gamma_increase = std::max(run.max_gamma_increase, v_gamma - v_gamma_previous);
    }
    v_previous = v;
    v_gamma_previous = v_gamma;
    run.v_end = v;
    run.gamma_error_end = dgamma.norm();

    // The adaptation (22): the library's law, or the printed one written out here.
    const kinematics::Matrix35 Q = kinematics::velocity_regressor(fe, dq);
    filter.update(kinematics::position_regressor(ft), ft.T_base_tool.translation());
    const Vector3 e_term = first_term_only ? Vector3::Zero() : e;
    if (printed_sign) {
      const Vector3 prediction = filter.phi() * gamma_hat - filter.z();
      gamma_hat += dt * (filter.phi().transpose() * (gains.k2 * prediction) +
                         Q.transpose() * ((gains.k1 + gains.beta * gains.k2) * e_term))
                            .cwiseQuotient(gains.k_f);
    } else {
      adaptation.update(filter.phi(), filter.z(), Q, e_term, dt);
      gamma_hat = adaptation.gamma_hat();
    }

    // System (19) under the ideal control (20) with ε ≡ 0: ṡ = −Ĵᵀ (k1 e + k2 ė̂ + k3 ŝ).
    s += dt * (-J.transpose() * (gains.k1 * e + gains.k2 * e_dot_hat + k3 * s_x));
    q += dt * dq;
    kinematics::forward_kinematics(truth, q, ft);
    estimate = kinematics::with_kinematic_parameters(nominal, gamma_hat);
    kinematics::forward_kinematics(estimate, q, fe);
    const core::Matrix37 J_next = kinematics::tool_jacobian(fe).topRows<3>();
    reference(t + dt, xd, dxd, ddxd);
    const Vector3 e_next = ft.T_base_tool.translation() - xd;
    dq = s + J_next.transpose() * (J_next * J_next.transpose()).inverse() * (dxd - gains.beta * e_next);
  }
  return run;
}

TEST(KinematicAdaptation, TheLyapunovFunctionOfEquationThirtyDoesNotIncrease) {
  const LyapunovRun run = run_synthetic_loop(Law::kCorrected);
  // Explicit Euler at 0.1 ms: V may rise by the discretization error only, O(dt²) of V's scale.
  EXPECT_LE(run.max_increase, 1e-6 * run.v0) << "V0 = " << run.v0;
  EXPECT_LT(run.v_end, 0.3 * run.v0);
  EXPECT_LT(run.gamma_error_end, run.gamma_error_start);
}

// The identification term alone (e_x's term off) is a gradient descent on ‖φ Δγ‖² with the sign
// corrected, and an ascent with the sign as printed: this is what the correction is about.
TEST(KinematicAdaptation, TheIdentificationTermDescendsWithTheCorrectedSignAndAscendsAsPrinted) {
  const LyapunovRun corrected = run_synthetic_loop(Law::kCorrectedFirstTerm);
  const LyapunovRun printed = run_synthetic_loop(Law::kPrintedFirstTerm);
  EXPECT_LE(corrected.max_gamma_increase, 0.0);
  EXPECT_LT(corrected.gamma_error_end, corrected.gamma_error_start);
  EXPECT_GT(printed.gamma_error_end, printed.gamma_error_start);
  EXPECT_GT(printed.max_gamma_increase, 0.0);
}

TEST(KinematicAdaptation, TheProjectionKeepsTheEstimateInsideItsBounds) {
  AdaptationGains gains{Vector5::Zero(), 20.0, 70.0, 10.0};  // k1, k2, β of seed 001 §4.1
  gains.k_f = Vector5::Constant(1e-3);                         // violent
  const Vector5 lower = Vector5::Constant(-0.1);
  const Vector5 upper = Vector5::Constant(0.1);
  KinematicAdaptation adaptation(gains, Vector5::Zero(), lower, upper);
  kinematics::Matrix35 phi = kinematics::Matrix35::Constant(0.3);
  for (int k = 0; k < 1000; ++k) {
    adaptation.update(phi, Vector3(5.0, -5.0, 5.0), phi, Vector3(1.0, 1.0, 1.0), 0.0005);
    ASSERT_TRUE((adaptation.gamma_hat().array() >= lower.array()).all());
    ASSERT_TRUE((adaptation.gamma_hat().array() <= upper.array()).all());
  }
  EXPECT_NEAR(adaptation.gamma_hat().cwiseAbs().maxCoeff(), 0.1, 1e-12);  // it did push into a bound
}

}  // namespace
}  // namespace exoservo::adaptive
