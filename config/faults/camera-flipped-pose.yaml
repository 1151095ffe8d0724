# A case of the fault matrix (exoservo faults; docs/safety.md): reach-to-shelf (6-D): the hand's pose the planar ambiguity's other solution for 0.5 s from t = 6 s.
name: camera-flipped-pose
what: "reach-to-shelf (6-D): the hand's pose the planar ambiguity's other solution for 0.5 s from t = 6 s"
seed: 1020  # the case's place in the matrix: the same figures run alone or with the rest
exercise: reach-to-shelf
controller: adaptive-tde
subject: s1
camera: ideal
camera_faults: {flips_s: [[6.0, 6.5]]}
