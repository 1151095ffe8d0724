#include "exoservo/kinematics/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "exoservo/kinematics/jacobian.hpp"
#include "models.hpp"
#include "random_state.hpp"

namespace exoservo::kinematics {
namespace {

using testing::RandomState;

class Dynamics : public ::testing::TestWithParam<bool> {
 protected:
  // Both the bare exoskeleton and one wearing a subject (more mass, full inertia on links 3, 5, 7).
  RobotModel model_ = GetParam() ? testing::robot_with_subject() : testing::shipped_robot();
  RandomState rnd_{7};

  Frames frames_at(const Vector7& q) const {
    Frames f;
    forward_kinematics(model_, q, f);
    return f;
  }
};

TEST_P(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  for (int trial = 0; trial < 50; ++trial) {
    const Matrix7 M = mass_matrix(model_, frames_at(rnd_.configuration(model_)));
    EXPECT_EQ((M - M.transpose()).norm(), 0.0);
    const Eigen::SelfAdjointEigenSolver<Matrix7> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(Dynamics, NewtonEulerEqualsMassMatrixTimesAccelerationPlusCoriolisPlusGravity) {
  for (int trial = 0; trial < 50; ++trial) {
    const Frames f = frames_at(rnd_.configuration(model_));
    const Vector7 dq = rnd_.vector(2.0);
    const Vector7 ddq = rnd_.vector(10.0);
    const Vector7 tau = inverse_dynamics(model_, f, dq, ddq);
    const Vector7 expected = mass_matrix(model_, f) * ddq + coriolis_torque(model_, f, dq) + gravity_torque(model_, f);
    EXPECT_LT((tau - expected).norm(), 1e-12 * (1.0 + tau.norm()));
  }
}

TEST_P(Dynamics, CoriolisMatrixTimesVelocityIsTheCoriolisTorque) {
  for (int trial = 0; trial < 20; ++trial) {
    const Frames f = frames_at(rnd_.configuration(model_));
    const Vector7 dq = rnd_.vector(2.0);
    EXPECT_LT((coriolis_matrix(model_, f, dq) * dq - coriolis_torque(model_, f, dq)).norm(), 1e-12);
  }
}

TEST_P(Dynamics, MassMatrixDerivativeMinusTwiceCoriolisIsSkewSymmetric) {
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector7 q = rnd_.configuration(model_);
    const Vector7 dq = rnd_.vector(2.0);
    const Matrix7 M_dot =
        (mass_matrix(model_, frames_at(q + h * dq)) - mass_matrix(model_, frames_at(q - h * dq))) / (2 * h);
    const Matrix7 N = M_dot - 2.0 * coriolis_matrix(model_, frames_at(q), dq);
    EXPECT_LT((N + N.transpose()).norm(), 1e-8);
    // A fixture that could not fail: make sure N is not trivially zero.
    EXPECT_GT(N.norm(), 1e-4);
  }
}

TEST_P(Dynamics, GravityIsTheGradientOfPotentialEnergy) {
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector7 q = rnd_.configuration(model_);
    const Vector7 G = gravity_torque(model_, frames_at(q));
    for (int j = 0; j < kDof; ++j) {
      const Vector7 e = Vector7::Unit(j) * h;
      const double dU =
          (potential_energy(model_, frames_at(q + e)) - potential_energy(model_, frames_at(q - e))) / (2 * h);
      EXPECT_NEAR(G[j], dU, 1e-7) << "joint " << j + 1;
    }
  }
}

TEST_P(Dynamics, ForwardDynamicsInvertsInverseDynamics) {
  for (int trial = 0; trial < 20; ++trial) {
    const Frames f = frames_at(rnd_.configuration(model_));
    const Vector7 dq = rnd_.vector(2.0);
    const Vector7 ddq = rnd_.vector(10.0);
    EXPECT_LT((forward_dynamics(model_, f, dq, inverse_dynamics(model_, f, dq, ddq)) - ddq).norm(), 1e-9);
  }
}

TEST_P(Dynamics, KineticEnergyMatchesTheSumOverBodies) {
  // ½ Σ (m |v_c|² + ωᵀ I ω) from point Jacobians, independent of the mass matrix algorithm.
  for (int trial = 0; trial < 20; ++trial) {
    const Frames f = frames_at(rnd_.configuration(model_));
    const Vector7 dq = rnd_.vector(2.0);
    double energy = 0.0;
    for (int link = 1; link <= kDof; ++link) {
      const RigidBody& b = model_.joints[static_cast<std::size_t>(link - 1)].link;
      const Eigen::Matrix<double, 6, 1> twist = point_jacobian(f, link, b.com) * dq;
      const Matrix3 R = f.R_base[static_cast<std::size_t>(link - 1)];
      const Vector3 w = twist.tail<3>();
      energy += 0.5 * (b.mass * twist.head<3>().squaredNorm() + w.dot(R * b.inertia * R.transpose() * w));
      const double rate = dq[link - 1];  // the rotor's share: ½ J_armature q̇²
      energy += 0.5 * model_.joints[static_cast<std::size_t>(link - 1)].armature * rate * rate;
    }
    EXPECT_NEAR(kinetic_energy(model_, f, dq), energy, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Dynamics, ::testing::Values(false, true),
                         [](const auto& param_info) { return param_info.param ? "WithSubject" : "BareExoskeleton"; });

TEST(DynamicsVariants, DiagonalInertiaChangesTheMassMatrixButNotGravity) {
  const RobotModel full = testing::shipped_robot();
  const RobotModel diagonal = with_diagonal_inertias(full);
  RandomState rnd(8);
  Frames f;
  forward_kinematics(full, rnd.configuration(full), f);
  EXPECT_GT((mass_matrix(full, f) - mass_matrix(diagonal, f)).norm(), 1e-5);
  EXPECT_EQ(gravity_torque(full, f), gravity_torque(diagonal, f));
}

TEST(DynamicsVariants, AttachedPointMassAddsItsWeightThroughTheJacobianTranspose) {
  const RobotModel model = testing::shipped_robot();
  RigidBody object;  // a 1 kg object held 10 cm beyond the wrist
  object.mass = 1.0;
  object.com = Vector3(0.1, 0.0, 0.0);
  const RobotModel holding = with_attached_body(model, 7, object);
  RandomState rnd(9);
  for (int trial = 0; trial < 20; ++trial) {
    Frames f;
    forward_kinematics(model, rnd.configuration(model), f);
    const Matrix67 J = point_jacobian(f, 7, object.com);
    const Vector7 expected = gravity_torque(model, f) - J.topRows<3>().transpose() * (object.mass * model.gravity);
    EXPECT_LT((gravity_torque(holding, f) - expected).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace exoservo::kinematics
