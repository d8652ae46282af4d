"""Every kernel from Python: the names, and the flat surface against the float128 files of the
kernels that have one (reference_data/flat_<kernel>_h1.csv, tools/reference: their own kernel
formulas, 113-bit quadrature, no code shared with lib/)."""

import csv

import numpy as np
import pytest

import fsq


def test_the_kernels_are_the_scene_names():
    assert fsq.kernels == ("gaussian", "wendland_c2", "wendland_c4", "wendland_c6",
                           "cubic_spline", "quintic_spline", "lucy")


def reference_rows(path, quantity, fields):
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return [r for r in rows if r["quantity"] == quantity and r["fields"] == fields]


@pytest.mark.parametrize("kernel", ["wendland_c4", "wendland_c6", "lucy", "quintic_spline"])
def test_gamma_and_the_b_form_match_the_float128_file(kernel, source_dir):
    path = source_dir / "reference_data" / f"flat_{kernel}_h1.csv"
    if not path.exists():
        pytest.skip(f"{path.name} not generated")
    gamma = reference_rows(path, "Gamma", "none")
    grad_b = [r for r in reference_rows(path, "gradp_B", "linear") if r["component"] == "y"]
    assert len(gamma) == 13 and len(grad_b) == 13
    points = np.array([[float(r["x"]), float(r["y"])] for r in gamma])
    r = fsq.evaluate(kernel=kernel, h=1.0, points=points, p="-y", u=("x", "-y"),
                     quantities=["Gamma", "gradp:B"])
    # 1e-13 of the value (Gamma <= 1; grad p B ~ 1): the tolerance fsq was asked for, and the
    # files' own errors are below 1e-16 (the C++ suite holds every form of every file)
    for i, row in enumerate(gamma):
        assert abs(r["Gamma"].value[i] - float(row["value"])) <= 1e-13
        assert abs(r["gradp:B"].value[i, 1] - float(grad_b[i]["value"])) <= 1e-13
    assert r.reached.all()


def test_the_support_is_in_the_cli_summary(fsq_eval):
    for kernel, support in [("quintic_spline", 3.0), ("lucy", 1.0), ("wendland_c6", 2.0)]:
        code, out, _ = fsq_eval({"kernel": {"type": kernel, "h": 0.5}, "points": [[0, -0.1]],
                                 "quantities": ["Gamma"]})
        assert code == 0
        assert out["summary"]["kernel"] == {"type": kernel, "h": 0.5, "support": 0.5 * support}
