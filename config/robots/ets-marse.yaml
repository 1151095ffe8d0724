# ETS-MARSE: 7-DOF upper-limb rehabilitation exoskeleton (right arm).
# Sources: Brahmi et al. 2018 (seed 001) Table 1 (modified DH), Table 2 (workspace), Table 3
# (masses, centres of mass, link lengths); Rahman et al. (seed 000) §II (Maxon EC45/EC90 motors).
# Everything the papers do not give is estimated; docs/model.md says how, value by value.
#
# Conventions: SI units and radians inside exoservo; keys ending in _deg are degrees.
# DH rows follow Craig: T_{i-1,i} = RotX(alpha) TransX(a) RotZ(q_i + theta_offset) TransZ(d).
# d_m may be a number or one of the names under lengths_m.
# Each joint's link is the body joint i moves, with its centre of mass and inertia tensor (about
# the centre of mass, as [xx, yy, zz, xy, xz, yz]) in frame i.

name: ets-marse

lengths_m:
  d_s: 0.145   # base to shoulder centre, along z0 (Table 3, joint 1)
  d_e: 0.250   # shoulder to elbow, upper arm (Table 3, joint 3)
  d_w: 0.267   # elbow to wrist, forearm (Table 3, joint 5)

# Frame 0: z0 is the joint-1 axis and points down: at q = 0 the arm hangs straight along +z0
# (elbow extended, Table 2 elbow 0°), so gravity is +z0.
gravity_mps2: [0.0, 0.0, 9.81]

# Tool frame = centre of the palm: 7.5 cm beyond the wrist centre along the hand axis (+x7, the
# continuation of the forearm when the wrist is straight). Orientation as frame 7.
tool:
  translation_m: [0.075, 0.0, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]

# Armature: motor rotor inertia reflected through the harmonic drive, J_rotor × ratio²
# (docs/model.md, "Reflected rotor inertia").
# Limits: workspace from Table 2. Continuous torque = motor nominal torque × harmonic-drive ratio
# × 0.75 efficiency; velocity = motor nominal speed / ratio (docs/model.md, "Actuator limits").
joints:
  - name: shoulder_horizontal
    motion: shoulder horizontal flexion/extension
    dh: {alpha_deg: 0, a_m: 0, d_m: d_s, theta_offset_deg: 0}
    workspace_deg: [0, 140]
    max_velocity_deg_s: 120
    max_torque_nm: 40
    armature_kgm2: 4.41
    link: {mass_kg: 3.475, com_m: [0, 0, -0.0466],
           inertia_kgm2: [0.009216, 0.009127, 0.006344, 0.0, 0.0, 0.000506]}
  - name: shoulder_vertical
    motion: shoulder vertical flexion/extension
    dh: {alpha_deg: -90, a_m: 0, d_m: 0, theta_offset_deg: 0}
    workspace_deg: [0, 140]
    max_velocity_deg_s: 120
    max_torque_nm: 40
    armature_kgm2: 4.41
    link: {mass_kg: 3.737, com_m: [0, -0.1959, 0],
           inertia_kgm2: [0.022341, 0.007212, 0.022827, 0.002753, 0.0, 0.0]}
  - name: shoulder_rotation
    motion: shoulder internal/external rotation
    dh: {alpha_deg: 90, a_m: 0, d_m: d_e, theta_offset_deg: 0}
    workspace_deg: [-85, 75]
    max_velocity_deg_s: 160
    max_torque_nm: 15
    armature_kgm2: 0.463
    link: {mass_kg: 0, com_m: [0, 0, 0], inertia_kgm2: [0, 0, 0, 0, 0, 0]}
  - name: elbow
    motion: elbow flexion/extension
    dh: {alpha_deg: -90, a_m: 0, d_m: 0, theta_offset_deg: 0}
    workspace_deg: [0, 120]
    max_velocity_deg_s: 160
    max_torque_nm: 15
    armature_kgm2: 0.463
    link: {mass_kg: 2.066, com_m: [0, -0.163, 0],
           inertia_kgm2: [0.013234, 0.002914, 0.013565, 0.001878, 0.0, 0.0]}
  - name: forearm
    motion: forearm pronation/supination
    dh: {alpha_deg: 90, a_m: 0, d_m: d_w, theta_offset_deg: 0}
    workspace_deg: [-85, 85]
    max_velocity_deg_s: 240
    max_torque_nm: 6
    armature_kgm2: 0.0925
    link: {mass_kg: 0, com_m: [0, 0, 0], inertia_kgm2: [0, 0, 0, 0, 0, 0]}
  - name: wrist_deviation
    motion: wrist ulnar/radial deviation
    dh: {alpha_deg: -90, a_m: 0, d_m: 0, theta_offset_deg: -90}
    workspace_deg: [-30, 20]
    max_velocity_deg_s: 240
    max_torque_nm: 4
    armature_kgm2: 0.0379
    link: {mass_kg: 0.779, com_m: [0.121, 0, 0],
           inertia_kgm2: [0.000642, 0.001246, 0.001228, 0.0, 0.000107, 0.0]}
  - name: wrist_flexion
    motion: wrist flexion/extension
    dh: {alpha_deg: -90, a_m: 0, d_m: 0, theta_offset_deg: 0}
    workspace_deg: [-50, 60]
    max_velocity_deg_s: 240
    max_torque_nm: 4
    armature_kgm2: 0.0379
    link: {mass_kg: 0.496, com_m: [0.0622, 0, 0],
           inertia_kgm2: [0.000403, 0.000612, 0.000605, 0.0, 0.000037, 0.0]}
