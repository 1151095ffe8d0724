// Damped right pseudo-inverse J⁺ = Jᵀ (J Jᵀ + λ² I)⁻¹ (eq. (15) of Brahmi et al. 2018 with λ = 0),
// with the damping switched on near singularities so J⁺ stays bounded (Nakamura & Hanafusa 1986,
// variable damping driven by the manipulability w = √det(J Jᵀ), Yoshikawa 1985).
// Written by hand instead of Eigen's SVD-based pseudo-inverse: a fixed-size Cholesky of J Jᵀ is
// about ten times cheaper and allocation-free, which the 2 kHz tick needs. Tested against
// Eigen's CompleteOrthogonalDecomposition away from singularities.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::kinematics {

struct DampingPolicy {
  /// Below this manipulability, damping grows smoothly from 0 to max_damping at w = 0.
  /// Units follow J (m³ for a position Jacobian of a 7-DOF arm's 3 rows).
  double manipulability_threshold = 1e-3;
  double max_damping = 0.02;  ///< λ_max, units of J's singular values
};

template <int Rows>
struct PseudoInverse {
  Eigen::Matrix<double, core::kDof, Rows> J_pinv;  ///< Jᵀ (J Jᵀ + λ² I)⁻¹
  Eigen::Matrix<double, Rows, Rows> A_inv;         ///< (J Jᵀ + λ² I)⁻¹, for J̇⁺ (seed 001 eq. 16)
  double manipulability = 0.0;  ///< √det(J Jᵀ), undamped
  double damping = 0.0;         ///< λ used
};

/// Real-time safe (noexcept, no allocation). Rows is 3 (position task) or 6 (pose task).
template <int Rows>
void damped_pseudo_inverse(const Eigen::Matrix<double, Rows, core::kDof>& J, const DampingPolicy& policy,
                           PseudoInverse<Rows>& out) noexcept;

extern template void damped_pseudo_inverse<3>(const Eigen::Matrix<double, 3, core::kDof>&, const DampingPolicy&,
                                              PseudoInverse<3>&) noexcept;
extern template void damped_pseudo_inverse<6>(const Eigen::Matrix<double, 6, core::kDof>&, const DampingPolicy&,
                                              PseudoInverse<6>&) noexcept;

}  // namespace exoservo::kinematics
