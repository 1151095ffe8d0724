// What kind of task a session runs: the two enums every layer names (exercise files, laws,
// the tick, the report), in a header of their own so that naming one costs no other include.
#pragma once

namespace exoservo::control {

/// Which reference a law follows: a joint trajectory (seed 000) or a hand path (seed 001).
enum class TaskSpace { kJoint, kCartesian };

/// A Cartesian task's dimension: the 3-D hand position, or the 6-D hand pose.
enum class CartesianTask { kPosition, kPose };

}  // namespace exoservo::control
