"""lambda_min{P1} of the paper's (38), as `robofmu tune` and `tune --practical` report it, against
numpy's eigvalsh of P1 built from the same reported kp, alpha and the region's lambda_min{M},
lambda_max{M}: the paper's lower bound has lambda_max{M} off the diagonal (the cross term
alpha xi' M v~ is bounded by lambda_max{M} |xi| |v~|), and it is positive exactly when (39) holds."""

import json
import subprocess

import numpy as np

from robofmu_scripts import ROBOTS_DIR

CICESE = ["--robot", str(ROBOTS_DIR / "cicese_2dof.urdf"), "--task", "planar-xz", "--json"]
CIRCLE = ["--trajectory", "shape=circle;x0=-0.56,-0.28;radius=0.05;period=4;axes=1,2", "--tube", "0.05",
          "--q0=0.3,1.6"]


def tune(robofmu, *args):
    result = subprocess.run([str(robofmu), "tune", *CICESE, *args], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def lambda_min_p1(alpha, kp, lmin, lmax):
    p1 = np.array([
        [0.5, 0.0, 0.0],
        [0.0, alpha * kp + 0.5 * alpha**2 * lmin, -0.5 * alpha * lmax],
        [0.0, -0.5 * alpha * lmax, 0.5 * lmin],
    ])
    return np.linalg.eigvalsh(p1).min()


def test_the_paper_design_reports_lambda_min_of_p1(robofmu):
    d = tune(robofmu, *CIRCLE, "--z0", "0.005", "--search")
    expected = lambda_min_p1(d["alpha"], d["kp"], d["lambda_min_M"], d["lambda_max_M"])
    assert np.isclose(d["lambda1_paper"], expected, rtol=1e-12, atol=0)
    alpha_39 = 2 * d["kp"] * d["lambda_min_M"] / (d["lambda_max_M"] ** 2 - d["lambda_min_M"] ** 2)
    assert (d["lambda1_paper"] > 0) == (d["alpha"] < alpha_39)


def test_the_practical_conditions_report_lambda_min_of_p1(robofmu):
    c = tune(robofmu, "--trajectory", "default", "--tube", "0.02", "--practical", "--no-run")["conditions"]
    alpha = c["ki"] / c["kp_min"]
    expected = lambda_min_p1(alpha, c["kp_min"], c["lambda_min_M"], c["lambda_max_M"])
    assert np.isclose(c["39"]["lambda1_paper"], expected, rtol=1e-12, atol=0)
    alpha_39 = 2 * c["kp_min"] * c["lambda_min_M"] / (c["lambda_max_M"] ** 2 - c["lambda_min_M"] ** 2)
    assert c["39"]["holds"] == (alpha < alpha_39)
