#include "kdl_reference.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <stdexcept>

namespace exoservo::testing {
namespace {

KDL::Chain build_chain(const kinematics::RobotModel& model) {
  KDL::Chain chain;
  for (const kinematics::Joint& j : model.joints) {
    // Modified DH: RotX(α) TransX(a) is fixed in the previous link; the joint turns about the new
    // z; TransZ(d) ends at frame i, where KDL expects the segment's inertia (the tip frame).
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                                  KDL::Frame(KDL::Rotation::RotX(j.dh.alpha), KDL::Vector(j.dh.a, 0.0, 0.0))));
    const auto& I = j.link.inertia;
    const KDL::RigidBodyInertia inertia(j.link.mass, KDL::Vector(j.link.com.x(), j.link.com.y(), j.link.com.z()),
                                        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    // KDL's Segment stores f_tip relative to the joint at zero (joint.pose(0)⁻¹ · f_tip), which
    // would cancel the offset; handing it RotZ(offset) · TransZ(d) keeps RotZ(q + offset) TransZ(d).
    // KDL::Joint's `inertia` argument is the rotor inertia: ChainDynParam adds it to M's diagonal.
    const KDL::Joint joint(KDL::Joint::RotZ, 1.0, j.dh.theta_offset, j.armature);
    chain.addSegment(KDL::Segment(joint, joint.pose(0.0) * KDL::Frame(KDL::Vector(0.0, 0.0, j.dh.d)), inertia));
  }
  const auto& R = model.T_link7_tool.linear();
  const auto& t = model.T_link7_tool.translation();
  chain.addSegment(KDL::Segment(
      KDL::Joint(KDL::Joint::Fixed),
      KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                 KDL::Vector(t.x(), t.y(), t.z()))));
  return chain;
}

void check(int status, const char* what) {
  if (status < 0) {
    throw std::runtime_error(std::string("KDL ") + what + " failed with status " + std::to_string(status));
  }
}

}  // namespace

struct KdlReference::Impl {
  explicit Impl(const kinematics::RobotModel& model)
      : chain(build_chain(model)),
        fk(chain),
        jac(chain),
        jac_dot(chain),
        dyn(chain, KDL::Vector(model.gravity.x(), model.gravity.y(), model.gravity.z())),
        q(chain.getNrOfJoints()),
        qv(chain.getNrOfJoints()),
        J(chain.getNrOfJoints()),
        J_dot(chain.getNrOfJoints()),
        M(chain.getNrOfJoints()),
        c(chain.getNrOfJoints()),
        g(chain.getNrOfJoints()) {}
  void set(const core::Vector7& q_in) {
    q.data = q_in;
    qv.q.data = q_in;
  }
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac;
  KDL::ChainJntToJacDotSolver jac_dot;
  KDL::ChainDynParam dyn;
  KDL::JntArray q;
  KDL::JntArrayVel qv;
  KDL::Jacobian J;
  KDL::Jacobian J_dot;
  KDL::JntSpaceInertiaMatrix M;
  KDL::JntArray c;
  KDL::JntArray g;
  KDL::Frame pose;
};

KdlReference::KdlReference(const kinematics::RobotModel& model) : impl_(std::make_unique<Impl>(model)) {}
KdlReference::~KdlReference() = default;

core::Isometry3 KdlReference::tool_pose(const core::Vector7& q) {
  impl_->set(q);
  check(impl_->fk.JntToCart(impl_->q, impl_->pose), "forward kinematics");
  core::Isometry3 T = core::Isometry3::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      T.linear()(r, c) = impl_->pose.M(r, c);
    }
    T.translation()[r] = impl_->pose.p[r];
  }
  return T;
}

core::Matrix67 KdlReference::jacobian(const core::Vector7& q) {
  impl_->set(q);
  check(impl_->jac.JntToJac(impl_->q, impl_->J), "Jacobian");
  return impl_->J.data;
}

core::Matrix67 KdlReference::jacobian_derivative(const core::Vector7& q, const core::Vector7& dq) {
  impl_->set(q);
  impl_->qv.qdot.data = dq;
  check(impl_->jac_dot.JntToJacDot(impl_->qv, impl_->J_dot), "Jacobian derivative");
  return impl_->J_dot.data;
}

core::Matrix7 KdlReference::mass_matrix(const core::Vector7& q) {
  impl_->set(q);
  check(impl_->dyn.JntToMass(impl_->q, impl_->M), "mass matrix");
  return impl_->M.data;
}

core::Vector7 KdlReference::coriolis(const core::Vector7& q, const core::Vector7& dq) {
  impl_->set(q);
  impl_->qv.qdot.data = dq;
  check(impl_->dyn.JntToCoriolis(impl_->q, impl_->qv.qdot, impl_->c), "Coriolis");
  return impl_->c.data;
}

core::Vector7 KdlReference::gravity(const core::Vector7& q) {
  impl_->set(q);
  check(impl_->dyn.JntToGravity(impl_->q, impl_->g), "gravity");
  return impl_->g.data;
}

void KdlReference::evaluate(const core::Vector7& q, const core::Vector7& dq, KdlQuantities& out) {
  impl_->set(q);
  impl_->qv.qdot.data = dq;
  check(impl_->fk.JntToCart(impl_->q, impl_->pose), "forward kinematics");
  check(impl_->dyn.JntToMass(impl_->q, impl_->M), "mass matrix");
  check(impl_->dyn.JntToCoriolis(impl_->q, impl_->qv.qdot, impl_->c), "Coriolis");
  check(impl_->dyn.JntToGravity(impl_->q, impl_->g), "gravity");
  check(impl_->jac.JntToJac(impl_->q, impl_->J), "Jacobian");
  check(impl_->jac_dot.JntToJacDot(impl_->qv, impl_->J_dot), "Jacobian derivative");
  out.M = impl_->M.data;
  out.coriolis = impl_->c.data;
  out.gravity = impl_->g.data;
  out.J = impl_->J.data;
  out.J_dot = impl_->J_dot.data;
}

}  // namespace exoservo::testing
