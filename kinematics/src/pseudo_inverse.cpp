#include "exoservo/kinematics/pseudo_inverse.hpp"

#include <Eigen/Cholesky>

namespace exoservo::kinematics {

template <int Rows>
void damped_pseudo_inverse(const Eigen::Matrix<double, Rows, core::kDof>& J, const DampingPolicy& policy,
                           PseudoInverse<Rows>& out) noexcept {
  using Square = Eigen::Matrix<double, Rows, Rows>;
  const Square JJt = J * J.transpose();

  // w = √det(J Jᵀ) = Π L_ii from the Cholesky factor; a failed factorisation means w = 0.
  Eigen::LLT<Square> llt(JJt);
  double w = 0.0;
  if (llt.info() == Eigen::Success) {
    w = llt.matrixLLT().diagonal().prod();
  }
  out.manipulability = w;

  double lambda = 0.0;
  if (w < policy.manipulability_threshold) {
    // Nakamura & Hanafusa (1986): λ = λ_max (1 − w / w₀), continuous at w = w₀.
    const double ratio = policy.manipulability_threshold > 0.0 ? w / policy.manipulability_threshold : 0.0;
    lambda = policy.max_damping * (1.0 - ratio);
    llt.compute(JJt + (lambda * lambda) * Square::Identity());
  }
  out.damping = lambda;
  // J⁺ = Jᵀ (J Jᵀ + λ² I)⁻¹  ⇔  J⁺ᵀ = (J Jᵀ + λ² I)⁻¹ J, the matrix being symmetric.
  out.J_pinv = llt.solve(J).transpose();
}

template void damped_pseudo_inverse<3>(const Eigen::Matrix<double, 3, core::kDof>&, const DampingPolicy&,
                                       PseudoInverse<3>&) noexcept;
template void damped_pseudo_inverse<6>(const Eigen::Matrix<double, 6, core::kDof>&, const DampingPolicy&,
                                       PseudoInverse<6>&) noexcept;

}  // namespace exoservo::kinematics
