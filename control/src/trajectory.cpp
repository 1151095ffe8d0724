#include "exoservo/control/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "exoservo/core/error.hpp"

namespace exoservo::control {
namespace {

// Cubic Hermite segment: q(0) = q0, q(T) = q1, q̇(0) = v0, q̇(T) = v1.
template <int N>
Eigen::Matrix<double, N, 6> hermite(const Eigen::Matrix<double, N, 1>& q0, const Eigen::Matrix<double, N, 1>& q1,
                                    const Eigen::Matrix<double, N, 1>& v0, const Eigen::Matrix<double, N, 1>& v1,
                                    double T) {
  Eigen::Matrix<double, N, 6> c = Eigen::Matrix<double, N, 6>::Zero();
  c.col(0) = q0;
  c.col(1) = v0;
  c.col(2) = (3.0 * (q1 - q0) / T - 2.0 * v0 - v1) / T;
  c.col(3) = (2.0 * (q0 - q1) / T + v0 + v1) / (T * T);
  return c;
}

// Minimum-jerk rest-to-rest: q = q0 + Δ (10 s³ − 15 s⁴ + 6 s⁵), s = τ / T.
template <int N>
Eigen::Matrix<double, N, 6> minimum_jerk(const Eigen::Matrix<double, N, 1>& q0, const Eigen::Matrix<double, N, 1>& q1,
                                         double T) {
  Eigen::Matrix<double, N, 6> c = Eigen::Matrix<double, N, 6>::Zero();
  const Eigen::Matrix<double, N, 1> d = q1 - q0;
  c.col(0) = q0;
  c.col(3) = 10.0 * d / std::pow(T, 3);
  c.col(4) = -15.0 * d / std::pow(T, 4);
  c.col(5) = 6.0 * d / std::pow(T, 5);
  return c;
}

// Velocities at the knots of a C² cubic spline with zero end velocities: the tridiagonal system
// h_k v_{k-1} + 2 (h_{k-1} + h_k) v_k + h_{k-1} v_{k+1}
//   = 3 [h_{k-1}/h_k (q_{k+1} − q_k) + h_k/h_{k-1} (q_k − q_{k-1})]   (Thomas algorithm).
// Knots flagged as rests keep zero velocity (they split the spline).
template <int N>
std::vector<Eigen::Matrix<double, N, 1>> spline_velocities(const std::vector<Eigen::Matrix<double, N, 1>>& q,
                                                           const std::vector<double>& h,
                                                           const std::vector<bool>& rest) {
  using Vector = Eigen::Matrix<double, N, 1>;
  const std::size_t n = q.size();
  std::vector<Vector> v(n, Vector::Zero());
  std::size_t begin = 0;
  while (begin + 1 < n) {
    std::size_t end = begin + 1;
    while (end + 1 < n && !rest[end]) {
      ++end;
    }
    // Solve for interior knots begin+1 .. end-1 with v[begin] = v[end] = 0.
    const std::size_t m = end - begin - 1;
    if (m > 0) {
      std::vector<double> diag(m), upper(m), lower(m);
      std::vector<Vector> rhs(m);
      for (std::size_t i = 0; i < m; ++i) {
        const std::size_t k = begin + 1 + i;
        lower[i] = h[k];
        diag[i] = 2.0 * (h[k - 1] + h[k]);
        upper[i] = h[k - 1];
        rhs[i] = 3.0 * (h[k - 1] / h[k] * (q[k + 1] - q[k]) + h[k] / h[k - 1] * (q[k] - q[k - 1]));
      }
      for (std::size_t i = 1; i < m; ++i) {
        const double w = lower[i] / diag[i - 1];
        diag[i] -= w * upper[i - 1];
        rhs[i] -= w * rhs[i - 1];
      }
      v[begin + m] = rhs[m - 1] / diag[m - 1];
      for (std::size_t i = m - 1; i-- > 0;) {
        v[begin + 1 + i] = (rhs[i] - upper[i] * v[begin + 2 + i]) / diag[i];
      }
    }
    begin = end;
  }
  return v;
}

}  // namespace

template <int N>
PolynomialTrajectory<N>::PolynomialTrajectory(const Vector& start, const std::vector<PathPoint<N>>& via,
                                              double max_speed, Profile profile, SpeedNorm norm,
                                              double max_acceleration)
    : norm_(norm) {
  if (via.empty()) {
    throw InputError("trajectory: at least one via point is needed");
  }
  if (!(max_speed > 0.0) || !std::isfinite(max_speed)) {
    throw InputError("trajectory: peak speed must be positive and finite, got " + std::to_string(max_speed));
  }
  if (!(max_acceleration > 0.0)) {
    throw InputError("trajectory: peak acceleration must be positive, got " + std::to_string(max_acceleration));
  }
  if (!start.allFinite()) {
    throw InputError("trajectory: start posture is not finite");
  }
  for (const PathPoint<N>& p : via) {
    if (!p.q.allFinite() || !(p.dwell >= 0.0) || !std::isfinite(p.dwell)) {
      throw InputError("trajectory: a via point is not finite or has a negative dwell");
    }
  }
  // First guess: each move takes the time a rest-to-rest profile needs at max_speed. For the
  // quintic (minimum jerk, q = q0 + Δ (10 s³ − 15 s⁴ + 6 s⁵)) it is exact: peak speed 1.875 Δ/T,
  // peak acceleration 10/√3 Δ/T² at s = (3 − √3)/6; a move whose acceleration that would exceed
  // takes the time that meets it.
  const bool quintic = profile == Profile::kQuintic;
  const double shape = quintic ? 1.875 : 1.5;  // peak / mean speed
  const double acceleration_shape = 10.0 / std::sqrt(3.0);
  std::vector<double> lengths;
  Vector from = start;
  for (const PathPoint<N>& p : via) {
    const double excursion = speed(p.q - from);
    double length = shape * excursion / max_speed;
    if (quintic) {
      length = std::max(length, std::sqrt(acceleration_shape * excursion / max_acceleration));
    }
    lengths.push_back(std::max(length, 1e-3));
    from = p.q;
  }
  build(start, via, lengths, profile);
  // The cubic spline's via velocities make its peak speed differ from the guess: uniform time
  // scaling makes it exact. The quintic's guess is exact already; scaled all the same (by the
  // sampled peak's rounding) where no acceleration bound is set, as it always was, and not where
  // one is, whose moves' lengths it would shorten past the bound.
  const double peak = quintic && std::isfinite(max_acceleration) ? 0.0 : peak_speed();
  if (peak > 0.0) {
    const double scale = peak / max_speed;
    for (double& length : lengths) {
      length *= scale;
    }
    build(start, via, lengths, profile);
  }
}

template <int N>
double PolynomialTrajectory<N>::speed(const Vector& v) const noexcept {
  return norm_ == SpeedNorm::kEuclidean ? v.norm() : v.cwiseAbs().maxCoeff();
}

template <int N>
void PolynomialTrajectory<N>::build(const Vector& start, const std::vector<PathPoint<N>>& via,
                                    const std::vector<double>& lengths, Profile profile) {
  using Coefficients = Eigen::Matrix<double, N, 6>;
  std::vector<Vector> knots{start};
  std::vector<bool> rest{true};
  for (const PathPoint<N>& p : via) {
    knots.push_back(p.q);
    rest.push_back(p.dwell > 0.0);
  }
  rest.back() = true;
  const std::vector<Vector> v = profile == Profile::kCubic ? spline_velocities<N>(knots, lengths, rest)
                                                           : std::vector<Vector>(knots.size(), Vector::Zero());
  segments_.clear();
  double t = 0.0;
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    Segment s;
    s.t0 = t;
    s.length = lengths[k];
    s.coefficients = profile == Profile::kCubic ? hermite<N>(knots[k], knots[k + 1], v[k], v[k + 1], s.length)
                                                : minimum_jerk<N>(knots[k], knots[k + 1], s.length);
    segments_.push_back(s);
    t += s.length;
    const double dwell = via[k].dwell;
    if (dwell > 0.0) {
      Segment hold;
      hold.t0 = t;
      hold.length = dwell;
      hold.rest = true;
      hold.coefficients = Coefficients::Zero();
      hold.coefficients.col(0) = knots[k + 1];
      segments_.push_back(hold);
      t += dwell;
    }
  }
  duration_ = t;
}

template <int N>
PathSample<N> PolynomialTrajectory<N>::sample(double t) const noexcept {
  PathSample<N> out;
  // Segments are few (tens); a linear scan from the back is cheaper than bookkeeping.
  std::size_t k = segments_.size() - 1;
  while (k > 0 && t < segments_[k].t0) {
    --k;
  }
  const Segment& s = segments_[k];
  const double tau = std::clamp(t - s.t0, 0.0, s.length);
  const auto& c = s.coefficients;
  out.q = c.col(0) + tau * (c.col(1) + tau * (c.col(2) + tau * (c.col(3) + tau * (c.col(4) + tau * c.col(5)))));
  out.dq = c.col(1) + tau * (2.0 * c.col(2) + tau * (3.0 * c.col(3) + tau * (4.0 * c.col(4) + tau * 5.0 * c.col(5))));
  out.ddq = 2.0 * c.col(2) + tau * (6.0 * c.col(3) + tau * (12.0 * c.col(4) + tau * 20.0 * c.col(5)));
  if (t < 0.0 || t > duration_) {
    out.dq.setZero();
    out.ddq.setZero();
  }
  return out;
}

template <int N>
double PolynomialTrajectory<N>::peak_speed() const {
  double peak = 0.0;
  for (const Segment& s : segments_) {
    constexpr int kSamples = 400;
    for (int i = 0; i <= kSamples; ++i) {
      peak = std::max(peak, speed(sample(s.t0 + s.length * i / kSamples).dq));
    }
  }
  return peak;
}

template <int N>
std::vector<std::pair<double, double>> PolynomialTrajectory<N>::moves() const {
  std::vector<std::pair<double, double>> out;
  for (const Segment& s : segments_) {
    if (!s.rest) {
      out.emplace_back(s.t0, s.t0 + s.length);
    }
  }
  return out;
}

template class PolynomialTrajectory<3>;
template class PolynomialTrajectory<core::kDof>;

}  // namespace exoservo::control
