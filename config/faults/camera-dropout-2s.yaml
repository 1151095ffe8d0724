# A case of the fault matrix (exoservo faults; docs/safety.md): reaching: the camera sees nothing for 2 s from t = 8 s.
name: camera-dropout-2s
what: "reaching: the camera sees nothing for 2 s from t = 8 s"
seed: 1017  # the case's place in the matrix: the same figures run alone or with the rest
exercise: reaching
controller: adaptive-tde
subject: s1
camera: ideal
blackouts_s: [[8.0, 10.0]]
