#include "exoservo/kinematics/robot_model.hpp"

#include <gtest/gtest.h>

#include "exoservo/core/error.hpp"
#include "models.hpp"

namespace exoservo::kinematics {
namespace {

TEST(RigidBody, CombiningTwoPointMassesGivesTheTextbookDumbbell) {
  RigidBody a;
  a.mass = 1.0;
  a.com = Vector3(-0.5, 0, 0);
  RigidBody b = a;
  b.com = Vector3(0.5, 0, 0);
  const RigidBody c = combine(a, b);
  EXPECT_DOUBLE_EQ(c.mass, 2.0);
  EXPECT_EQ(c.com, Vector3::Zero());
  // Two 1 kg masses 1 m apart: 0.5 kg·m² about any axis through the centre, perpendicular to them.
  EXPECT_DOUBLE_EQ(c.inertia(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(c.inertia(1, 1), 0.5);
  EXPECT_DOUBLE_EQ(c.inertia(2, 2), 0.5);
}

TEST(RigidBody, CylinderInertiaFollowsTheFormula) {
  const Matrix3 I = solid_cylinder_inertia(2.0, 0.1, 0.3, 2);
  EXPECT_DOUBLE_EQ(I(2, 2), 0.5 * 2.0 * 0.01);
  EXPECT_DOUBLE_EQ(I(0, 0), 2.0 * (3 * 0.01 + 0.09) / 12.0);
  EXPECT_DOUBLE_EQ(I(0, 0), I(1, 1));
}

TEST(RobotModel, AttachingToALinkOutsideOneToSevenThrows) {
  const RobotModel model = testing::shipped_robot();
  EXPECT_THROW(with_attached_body(model, 0, RigidBody{}), InputError);
  EXPECT_THROW(with_attached_body(model, 8, RigidBody{}), InputError);
  RigidBody negative;
  negative.mass = -1.0;
  EXPECT_THROW(with_attached_body(model, 3, negative), InputError);
}

TEST(RobotModel, DiagonalVariantKeepsOnlyTheDiagonal) {
  const RobotModel model = with_diagonal_inertias(testing::shipped_robot());
  for (const Joint& j : model.joints) {
    EXPECT_EQ(Matrix3(j.link.inertia.diagonal().asDiagonal()), j.link.inertia);
  }
  // ... and the shipped model does have products of inertia to drop.
  EXPECT_NE(testing::shipped_robot().joints[1].link.inertia(0, 1), 0.0);
}

TEST(RobotModel, WorkspaceCheckIsInclusiveAndRejectsNaN) {
  const RobotModel model = testing::shipped_robot();
  Vector7 q;
  for (int i = 0; i < kDof; ++i) {
    q[i] = model.joints[static_cast<std::size_t>(i)].limits.upper;
  }
  EXPECT_TRUE(within_workspace(model, q));
  q[3] += 1e-9;
  EXPECT_FALSE(within_workspace(model, q));
  q[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(within_workspace(model, q));
}

TEST(RobotModel, ValidateRejectsANonPhysicalInertia) {
  RobotModel model = testing::shipped_robot();
  model.joints[1].link.inertia(0, 0) = 1.0;  // larger than the other two moments together
  EXPECT_THROW(validate(model), InputError);
  model = testing::shipped_robot();
  model.joints[1].limits.upper = model.joints[1].limits.lower;
  EXPECT_THROW(validate(model), InputError);
}

}  // namespace
}  // namespace exoservo::kinematics
