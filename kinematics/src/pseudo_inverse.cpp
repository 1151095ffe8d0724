#include "exoservo/kinematics/pseudo_inverse.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace exoservo::kinematics {

template <int Rows>
void damped_pseudo_inverse(const Eigen::Matrix<double, Rows, core::kDof>& J, const DampingPolicy& policy,
                           PseudoInverse<Rows>& out) noexcept {
  using Square = Eigen::Matrix<double, Rows, Rows>;
  const Square JJt = J * J.transpose();

  // w = √det(J Jᵀ): for a position task's 3×3 from the closed-form determinant, else Π L_ii from
  // the Cholesky factor; a failed factorisation means w = 0.
  double w = 0.0;
  Eigen::LLT<Square> llt;
  if constexpr (Rows <= 4) {
    const double det = JJt.determinant();
    w = det > 0.0 ? std::sqrt(det) : 0.0;
  } else {
    llt.compute(JJt);
    if (llt.info() == Eigen::Success) {
      w = llt.matrixLLT().diagonal().prod();
    }
  }
  out.manipulability = w;

  double lambda = 0.0;
  if (w < policy.manipulability_threshold) {
    // Nakamura & Hanafusa (1986): λ = λ_max (1 − w / w₀), continuous at w = w₀.
    const double ratio = policy.manipulability_threshold > 0.0 ? w / policy.manipulability_threshold : 0.0;
    lambda = policy.max_damping * (1.0 - ratio);
  }
  out.damping = lambda;
  const Square A = JJt + (lambda * lambda) * Square::Identity();
  if constexpr (Rows <= 4) {
    // Eigen's closed-form inverse of the small damped matrix: its Cholesky solves run the blocked
    // triangular-solve kernels even at 3×3, most of this function's time on the 2 kHz tick.
    out.A_inv = A.inverse();
  } else {
    if (lambda > 0.0) {
      llt.compute(A);
    }
    out.A_inv = llt.solve(Square::Identity());
  }
  // J⁺ = Jᵀ (J Jᵀ + λ² I)⁻¹.
  out.J_pinv = J.transpose() * out.A_inv;
}

template void damped_pseudo_inverse<3>(const Eigen::Matrix<double, 3, core::kDof>&, const DampingPolicy&,
                                       PseudoInverse<3>&) noexcept;
template void damped_pseudo_inverse<6>(const Eigen::Matrix<double, 6, core::kDof>&, const DampingPolicy&,
                                       PseudoInverse<6>&) noexcept;

}  // namespace exoservo::kinematics
