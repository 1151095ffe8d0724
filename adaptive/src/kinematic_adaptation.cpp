#include "exoservo/adaptive/kinematic_adaptation.hpp"

#include "exoservo/core/error.hpp"

namespace exoservo::adaptive {

KinematicAdaptation::KinematicAdaptation(AdaptationGains gains, Vector5 gamma0, Vector5 lower, Vector5 upper)
    : gains_(gains), lower_(lower), upper_(upper) {
  if (!(gains_.k_f.array() > 0.0).all()) {
    throw InputError("kinematic adaptation: k_f must be positive");
  }
  if (!(lower_.array() <= upper_.array()).all()) {
    throw InputError("kinematic adaptation: each lower bound must not exceed its upper bound");
  }
  reset(gamma0);
}

void KinematicAdaptation::update(const Matrix35& phi, const Vector3& z, const Matrix35& Q, const Vector3& e_x,
                                 double dt) noexcept {
  const Vector3 prediction = phi * gamma_hat_ - z;
  prediction_error_ = prediction.norm();
  // Eq. (22), first term's sign corrected (see the header).
  const Vector5 rate =
      (Q.transpose() * ((gains_.k1 + gains_.beta * gains_.k2) * e_x) - phi.transpose() * (gains_.k2 * prediction))
          .cwiseQuotient(gains_.k_f);
  gamma_hat_ = (gamma_hat_ + dt * rate).cwiseMax(lower_).cwiseMin(upper_);
}

}  // namespace exoservo::adaptive
