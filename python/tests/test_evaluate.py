"""fsq.evaluate against values known independently of it: the closed forms of the flat surface
(40-digit mpmath values of docs/method.md's chord integral), the interior limits, the README's
value, and the command line's output for the same scene, to the bit."""

import json
import math

import numpy as np
import pytest

import fsq

EPS = np.finfo(float).eps


def test_version_is_the_projects(source_dir):
    text = (source_dir / "CMakeLists.txt").read_text()
    assert f"project(fsq VERSION {fsq.__version__} " in text


@pytest.mark.parametrize("depth, gamma", [(0.5, 0.76044779901991386), (1.0, 0.92162678659835138),
                                          (2.0, 0.99781479366078458)])
def test_flat_gaussian_gamma_is_the_closed_form(depth, gamma):
    # Gamma(d) = 1 - int_d^delta I(eta) d eta, b = 3, h = 1 (tests/unit/oracle's check values);
    # at h = 0.05 the same in units of h: Gamma depends on d / h only
    for h in (1.0, 0.05):
        r = fsq.evaluate(h=h, points=[[0.3, -depth * h]], quantities=["Gamma"])
        assert r["Gamma"].value[0] == pytest.approx(gamma, abs=4 * EPS)
        assert abs(r["Gamma"].value[0] - gamma) <= r["Gamma"].error[0] + 2 * EPS


def test_flat_gaussian_gradient_is_the_chord_integral():
    # dGamma/dd at d = h = 1 is I(1) = 0.20757455336962107; y = -d, so gradGamma_y = -I(1)
    r = fsq.evaluate(h=1.0, points=[[0.0, -1.0]], quantities=["gradGamma"])
    assert r["gradGamma"].value.shape == (1, 2)
    assert r["gradGamma"].value[0, 0] == 0.0
    assert r["gradGamma"].value[0, 1] == pytest.approx(-0.20757455336962107, abs=8 * EPS)


@pytest.mark.parametrize("kernel, b", [("gaussian", 3.0), ("wendland_c2", 3.0),
                                       ("cubic_spline", 3.0)])
def test_on_the_surface_gamma_is_one_half_and_deep_inside_one(kernel, b):
    h = 0.05
    points = np.array([[0.0, 0.0], [0.1, -10 * h], [-0.2, -4 * h]])
    r = fsq.evaluate(kernel=kernel, h=h, b=b, points=points, p="1 + 2*x - 3*y",
                     quantities=["Gamma", "gradGamma", "gradp:std"])
    assert r["Gamma"].value[0] == pytest.approx(0.5, abs=50 * EPS)
    np.testing.assert_allclose(r["Gamma"].value[1:], 1.0, rtol=0, atol=4 * EPS)
    np.testing.assert_allclose(r["gradGamma"].value[1:], 0.0, rtol=0, atol=1e-12)
    # the interior std gradient of a linear p is its gradient
    np.testing.assert_allclose(r["gradp:std"].value[1:], [[2.0, -3.0]] * 2, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(r.exact["gradp"], [[2.0, -3.0]] * 3)


def test_the_readmes_value():
    # docs/cli.md's output of scenes/flat_quadratic.json, every quantity of the scene asked
    args = dict(h=0.05, b=3, points=[[0, -0.02], [0, -0.05]], p="-y*(1 + x + y)",
                u=("x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"))
    r = fsq.evaluate(quantities=["Gamma", "gradGamma", "p", "gradp:std,B,S,C,D,full",
                                 "divu:raw,full,B,S,C,D"], **args)
    assert r["Gamma"].value[0] == 0.7143617240020785
    assert r["gradGamma"].value[0].tolist() == [0.0, -9.622364803283272]
    np.testing.assert_allclose(r.exact["gradp"][0], [0.02, -0.96], rtol=0, atol=4 * EPS)
    # Gamma alone takes another path of moments: another rounding, within its bound
    alone = fsq.evaluate(quantities=["Gamma"], **args)["Gamma"]
    assert abs(alone.value[0] - 0.7143617240020785) <= alone.error[0]
    assert r.reached.dtype == bool and r.reached.all()
    assert r.evaluations.shape == (2,) and (r.evaluations > 0).all()


def cli_columns(point):
    """A point of `fsq eval`'s output as evaluate()'s columns: name -> (value, error)."""
    out = {}
    for name in ("Gamma", "gradGamma", "gradGamma_surface"):
        if name in point:
            out[name] = (point[name]["value"], point[name]["error"])
    if "p" in point:
        out["p"] = (point["p"]["mean"]["value"], point["p"]["mean"]["error"])
    for field in ("gradp", "divu"):
        for form, e in point.get(field, {}).items():
            if form != "exact":
                out[f"{field}:{form}"] = (e["value"], e["error"])
    return out


@pytest.mark.parametrize("scene_file", ["flat_quadratic.json", "drop.json"])
def test_the_same_bits_as_fsq_eval(scene_file, source_dir, fsq_eval):
    # the points as the command line made them (drop.json's is a sweep)
    scene = json.loads((source_dir / "scenes" / scene_file).read_text())
    code, out, err = fsq_eval(scene)
    assert code == 0, err
    k = scene["kernel"]
    r = fsq.evaluate(kernel=k["type"], h=k["h"], b=k.get("b", 3.0), surface=scene["surface"],
                     points=[point["x"] for point in out["points"]], p=scene.get("p", "-y"),
                     u=scene.get("u", ("x", "-y")),
                     quantities=scene.get("quantities", ()),
                     tolerance=scene.get("tolerance", 1e-13))
    for i, point in enumerate(out["points"]):
        expected = cli_columns(point)
        assert sorted(expected) == sorted(r.columns)
        for name, (value, error) in expected.items():
            assert r[name].value[i].tolist() == value, name
            assert r[name].error[i] == error, name


def test_one_and_two_threads_give_the_same_bits():
    a = np.linspace(0.0, 6.0, 40)
    rad = 1.0 - 0.1 * (np.arange(40) % 7) / 7
    points = np.column_stack([0.25 + rad * np.cos(a), -0.5 + rad * np.sin(a)])
    args = dict(h=0.05, surface={"type": "disc", "center": [0.25, -0.5], "radius": 1},
                points=points, quantities=["Gamma", "gradGamma", "gradp:std,B,S", "divu:B,C"])
    one, two = fsq.evaluate(threads=1, **args), fsq.evaluate(threads=2, **args)
    for name in one.columns:
        assert one[name].value.tobytes() == two[name].value.tobytes(), name
        assert one[name].error.tobytes() == two[name].error.tobytes(), name


def test_strided_integer_and_fortran_points_read_as_their_values():
    base = np.array([[0.0, -0.02], [0.1, -0.05]])
    reference = fsq.evaluate(h=0.05, points=base, quantities=["Gamma"])["Gamma"].value
    wide = np.zeros((2, 4))
    wide[:, ::2] = base  # a strided view: columns 0 and 2
    for points in (wide[:, ::2], np.asfortranarray(base), base.tolist()):
        assert fsq.evaluate(h=0.05, points=points, quantities=["Gamma"])["Gamma"].value.tolist() \
            == reference.tolist()
    ints = fsq.evaluate(h=1.0, points=np.array([[0, -1]]), quantities=["Gamma"])["Gamma"]
    assert ints.value[0] == pytest.approx(0.92162678659835138, abs=4 * EPS)


def test_the_default_quantities_are_the_scenes():
    r = fsq.evaluate(h=0.05, points=[[0.0, -0.02]])
    assert {"Gamma", "gradGamma", "gradGamma_surface", "p", "gradp:S", "divu:full"} \
        <= set(r.columns)
    assert r["divu:full"].value.shape == (1,) and r["gradp:C"].value.shape == (1, 2)
    assert math.isfinite(r.worst_relative[0]) and "Gamma" in r and len(r) == 1


def test_a_field_by_its_coefficients_is_the_same_doubles():
    """The coefficients reach the oracle as the same doubles: every column equals the one of the
    same polynomial typed out with those digits, and the exact p is the polynomial's value."""
    p = {(0, 1): -1 / 3, (1, 1): 0.1, (0, 2): -1e-7}
    u = ({(1, 0): 3 * 2.0**-30, (2, 0): 2 / 7}, "-y")
    points = np.array([[0.3, -0.02], [-1.5, -0.11]])
    r = fsq.evaluate(kernel="wendland_c4", h=0.05, points=points, p=p, u=u,
                     quantities=["Gamma", "p", "gradp:B", "divu:B"])
    x, y = points[:, 0], points[:, 1]
    # numpy sums the terms in another order: a few ulps
    assert np.allclose(r.exact["p"], (-1 / 3 + 0.1 * x) * y - 1e-7 * y * y, rtol=1e-15, atol=0)
    typed = fsq.evaluate(kernel="wendland_c4", h=0.05, points=points,
                         p=f"({-1 / 3!r})*y + ({0.1!r})*x*y + ({-1e-7!r})*y^2",
                         u=(f"({3 * 2.0**-30!r})*x + ({2 / 7!r})*x^2", "-y"),
                         quantities=["Gamma", "p", "gradp:B", "divu:B"])
    for name in r.columns:
        assert np.array_equal(r[name].value, typed[name].value), name
    with pytest.raises(ValueError, match=r"key \(1,\)"):
        fsq.evaluate(h=0.05, points=points, p={(1,): 1.0})
