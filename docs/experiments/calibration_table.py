#!/usr/bin/env python3
"""Every calibrated parameter against the simulation's truth, as a markdown table.

    python3 docs/experiments/calibration_table.py WORKDIR SESSION [ROBOT_FILE]

WORKDIR is calibration_e2e.sh's; the truth is the session's camera placement (its position,
look_at and image_up, as sim::look_at builds it), the intrinsics file with the focal lengths
scaled by uncertainty.camera_scale (board/true_intrinsics.yaml), the true arm the plan's
recording kept (truth/data.csv: d_e, d_w, the tool offset, whose difference from the robot
file's is T_tool_bundle's translation) and zero joint offsets. Plain Python 3."""
import json
import math
import re
import sys


def vec(a, b):
    return [a[i] - b[i] for i in range(3)]


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def unit(a):
    n = norm(a)
    return [x / n for x in a]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def rotation_vector(R):
    """The angle-axis vector of a rotation matrix (rows), as Ceres's RotationMatrixToAngleAxis."""
    angle = math.acos(max(-1.0, min(1.0, (R[0][0] + R[1][1] + R[2][2] - 1.0) / 2.0)))
    if angle < 1e-12:
        return [0.0, 0.0, 0.0]
    k = angle / (2.0 * math.sin(angle))
    return [k * (R[2][1] - R[1][2]), k * (R[0][2] - R[2][0]), k * (R[1][0] - R[0][1])]


def look_at(position, target, up):
    """The camera's axes in the base frame: z toward the target, y down in the image."""
    z = unit(vec(target, position))
    y = unit([-(up[i] - dot(up, z) * z[i]) for i in range(3)])
    x = cross(y, z)
    return [x, y, z], position


def session_camera(path):
    text = open(path).read()
    grab = lambda key: [float(v) for v in re.search(key + r":\s*\[([^\]]*)\]", text).group(1).split(",")]
    return look_at(grab("position_m"), grab("look_at_m"), grab("image_up_m"))


def main():
    work, session = sys.argv[1], sys.argv[2]
    axes, position = session_camera(session)
    cal = open(work + "/calibration.yaml").read()
    T = [float(v) for v in re.search(r"T_base_cam:\s*\[([^\]]*)\]", cal).group(1).split(",")]
    R = [[T[0], T[1], T[2]], [T[4], T[5], T[6]], [T[8], T[9], T[10]]]
    t = [T[3], T[7], T[11]]
    # rotation error: angle of R_true^T R
    Rt = [[axes[c][r] for c in range(3)] for r in range(3)]  # columns are the axes
    trace = sum(Rt[k][i] * R[k][i] for i in range(3) for k in range(3))
    angle = math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1.0) / 2.0))))
    ext = json.load(open(work + "/calibration.json"))
    p = {q["name"]: q for q in ext["parameters"]}
    truth_row = open(work + "/plan-data/truth/data.csv").read().splitlines()[1].split(",")
    d_e, d_w = float(truth_row[15]), float(truth_row[16])
    intr = json.load(open(work + "/camera.json"))["parameters"]
    true_cam = open(work + "/board/true_intrinsics.yaml").read()
    K = [float(v) for v in re.search(r"camera_matrix:.*?data:\s*\[([^\]]*)\]", true_cam, re.S).group(1).split(",")]
    D = [float(v) for v in re.search(r"distortion_coefficients:.*?data:\s*\[([^\]]*)\]", true_cam, re.S).group(1).split(",")]
    truth = {"fx": K[0], "fy": K[4], "cx": K[2], "cy": K[5], "k1": D[0], "k2": D[1], "p1": D[2], "p2": D[3], "k3": D[4]}
    print("| parameter | true | calibrated | σ | error / σ |")
    print("|---|---|---|---|---|")
    for k, v in truth.items():
        q = intr[k]
        print(f"| {k} | {v:.5g} | {q['value']:.5g} | {q['sigma']:.2g} | {(q['value'] - v) / q['sigma']:+.1f} |")
    # T_cam_base, as solved (angle-axis and translation of the base in the camera frame).
    Rcb = [[axes[c][r] for r in range(3)] for c in range(3)]  # transpose of the camera's axes
    tcb = [-dot(Rcb[r], position) for r in range(3)]
    true_cb = rotation_vector(Rcb) + tcb
    names = ["rx", "ry", "rz", "tx", "ty", "tz"]
    for i, n in enumerate(names):
        q = p["T_cam_base." + n]
        scale, unit = (180 / math.pi, "°") if i < 3 else (1e3, "mm")
        print(f"| T_cam_base.{n} ({unit}) | {true_cb[i]*scale:.3f} | {q['value']*scale:.3f} | {q['sigma']*scale:.3f} | "
              f"{(q['value'] - true_cb[i]) / q['sigma']:+.1f} |")
    print(f"| camera position in the base frame | | | | error {norm(vec(t, position))*1e3:.2f} mm, rotation {angle:.3f}° |")
    # T_tool_bundle: the true tool offset against the robot file's (its tool frame is frame 7's
    # orientation), no rotation in the simulated cuff.
    robot = open(sys.argv[3] if len(sys.argv) > 3 else "config/robots/ets-marse.yaml").read()
    tool = re.search(r"tool:\s*\n\s*translation_m:\s*\[([^\]]*)\]\s*\n\s*rpy_deg:\s*\[([^\]]*)\]", robot)
    t_nominal = [float(v) for v in tool.group(1).split(",")]
    assert all(float(v) == 0.0 for v in tool.group(2).split(",")), "the table assumes the tool frame is frame 7's"
    t_true = [float(truth_row[17 + i]) for i in range(3)]
    true_tb = [0.0, 0.0, 0.0] + [t_true[i] - t_nominal[i] for i in range(3)]
    for i, n in enumerate(names):
        q = p["T_tool_bundle." + n]
        scale, unit = (180 / math.pi, "°") if i < 3 else (1e3, "mm")
        print(f"| T_tool_bundle.{n} ({unit}) | {true_tb[i]*scale:.3f} | {q['value']*scale:.3f} | {q['sigma']*scale:.3f} | "
              f"{(q['value'] - true_tb[i]) / q['sigma']:+.1f} |")
    for name, true_value in (("d_e", d_e), ("d_w", d_w)):
        q = p[name]
        print(f"| {name} (mm) | {true_value*1e3:.2f} | {q['value']*1e3:.2f} | {q['sigma']*1e3:.3f} | "
              f"{(q['value'] - true_value) / q['sigma']:+.1f} (error {(q['value'] - true_value)*1e3:+.2f} mm) |")
    for j in range(1, 8):
        q = p[f"joint {j} offset"]
        if not q["determined"]:
            print(f"| joint {j} offset (°) | 0 | held (not determined) | | |")
        else:
            print(f"| joint {j} offset (°) | 0 | {math.degrees(q['value']):+.3f} | {math.degrees(q['sigma']):.3f} | "
                  f"{q['value'] / q['sigma']:+.1f} |")
    print(f"\nresiduals: RMS {ext['rms_px']:.3f} px over {ext['corners']} corners in {ext['dwells']} dwells; "
          f"hold-out {ext['holdout']['rms_px']:.3f} px ({ext['holdout']['dwells']} dwells)")
    for run in ("before", "after"):
        m = json.load(open(f"{work}/{run}/metrics.json"))["cartesian"]
        print(f"reaching {run}: true RMS error {m['rms_error_m']*1e3:.2f} mm (as measured {m['rms_error_measured_m']*1e3:.2f} mm)")


main()
