"""Bad input raises ValueError with the command line's message (tests/cli/bad_inputs, less
"fsq: "), bad arrays a ValueError or TypeError naming the argument, and a missed tolerance
AccuracyNotReached, as `fsq eval` exits 2 on the same scene. Nothing crashes the interpreter."""

import json
import math
import pickle

import numpy as np
import pytest

import fsq

KEYS = {"kernel", "surface", "points", "p", "u", "quantities", "tolerance", "description"}


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def evaluate_arguments(scene):
    """The catalogue scene as evaluate()'s arguments, or None where Python's types cannot say it
    (h as a string, a point of one coordinate, a sweep: pybind11's TypeError, not the reader's)."""
    if not isinstance(scene, dict) or not set(scene) <= KEYS:
        return None
    k = scene.get("kernel")
    if not isinstance(k, dict) or not set(k) <= {"type", "h", "b"} or not isinstance(
            k.get("type"), str) or not is_number(k.get("h")) or not is_number(k.get("b", 3.0)):
        return None
    if "b" in k and k["type"] != "gaussian":
        return None
    points = scene.get("points")
    if not isinstance(points, list) or not all(
            isinstance(q, list) and len(q) == 2 and all(map(is_number, q)) for q in points):
        return None
    u = scene.get("u", ["x", "-y"])
    q = scene.get("quantities", [])
    if not isinstance(scene.get("p", ""), str) or not is_number(scene.get("tolerance", 1.0)) or \
            not (isinstance(u, list) and len(u) == 2 and all(isinstance(c, str) for c in u)) or \
            not (isinstance(q, list) and all(isinstance(n, str) for n in q)):
        return None
    if "quantities" in scene and not q:
        return None  # [] is the reader's error, () evaluate()'s default
    return dict(kernel=k["type"], h=k["h"], b=k.get("b", 3.0), surface=scene.get("surface"),
                points=np.array(points, dtype=float).reshape(-1, 2), p=scene.get("p", "-y"),
                u=tuple(u), quantities=q, tolerance=scene.get("tolerance", 1e-13))


def strict_json(text):
    """json.loads refusing what the scene reader refuses (a NaN, 1e400, a key twice)."""
    def refuse(what):
        raise ValueError(what)

    def finite(text):
        v = float(text)
        return v if math.isfinite(v) else refuse(text)

    def unique(pairs):
        keys = [k for k, _ in pairs]
        return dict(pairs) if len(set(keys)) == len(keys) else refuse("duplicate key")
    return json.loads(text, parse_constant=refuse, parse_float=finite, object_pairs_hook=unique)


def catalogue(source_dir):
    for path in sorted((source_dir / "tests/cli/bad_inputs").glob("*.json")):
        try:
            scene = strict_json(path.read_bytes().decode("utf-8"))
        except ValueError:
            continue  # not JSON a Python value could come from
        args = evaluate_arguments(scene)
        if args is not None:
            yield path.stem, args, path.with_suffix(".expected").read_text().strip()


def test_bad_input_raises_the_message_fsq_eval_prints(source_dir):
    cases = list(catalogue(source_dir))
    assert len(cases) >= 30, "most of the catalogue is expressible in Python"
    wrong = []
    for name, args, expected in cases:
        try:
            fsq.evaluate(**args)
            wrong.append((name, "no error", expected))
        except ValueError as e:
            if "fsq: " + str(e) != expected:
                wrong.append((name, str(e), expected))
    assert not wrong


def test_a_nan_is_named_where_it_is():
    with pytest.raises(ValueError, match=r"^scene: points\[1\]\[0\]: must be finite$"):
        fsq.evaluate(h=0.05, points=[[0.0, -0.02], [math.nan, -0.1]])
    with pytest.raises(ValueError, match=r"^scene: kernel.h: must be finite$"):
        fsq.evaluate(h=math.nan, points=[[0.0, -0.02]])
    with pytest.raises(ValueError, match=r"^scene: surface.radius: must be finite$"):
        fsq.evaluate(h=0.05, surface={"type": "disc", "center": [0, 0], "radius": math.nan},
                     points=[[0.0, -0.02]])


@pytest.mark.parametrize("points, message", [
    (np.zeros((3, 3)), r"points: expected an array of shape \(N, 2\), got shape \(3, 3\)"),
    (np.zeros(2), r"points: expected an array of shape \(N, 2\), got shape \(2,\)"),
    (np.zeros((0, 2)), r"^scene: points: is empty$"),
    (np.zeros((2, 2, 1)), r"got shape \(2, 2, 1\)"),
])
def test_points_of_the_wrong_shape_are_a_value_error(points, message):
    with pytest.raises(ValueError, match=message):
        fsq.evaluate(h=0.05, points=points - 0.5)


def test_the_wrong_types_are_a_type_error():
    with pytest.raises(TypeError):
        fsq.evaluate(h=0.05, points=np.array([["a", "b"]]))
    with pytest.raises(TypeError):
        fsq.evaluate(h="0.05", points=[[0.0, -0.1]])
    with pytest.raises(ValueError, match=r"got shape \(\)"):
        fsq.evaluate(h=0.05, points=None)
    with pytest.raises(TypeError, match="points: complex values"):
        fsq.evaluate(h=0.05, points=np.array([[1j, -0.1]]))
    with pytest.raises(ValueError):  # numpy's: a ragged list is no array
        fsq.evaluate(h=0.05, points=[[0.0, -0.1], [0.0]])
    with pytest.raises(ValueError, match="surface.center: .* has no JSON form"):
        fsq.evaluate(h=0.05, surface={"type": "disc", "center": object()}, points=[[0, -0.1]])


def test_a_surface_that_holds_itself_is_refused_not_recursed_into():
    loop = []
    loop.append(loop)
    with pytest.raises(ValueError, match="nested more than 32 levels deep"):
        fsq.evaluate(h=0.05, surface={"type": "disc", "center": loop}, points=[[0.0, -0.1]])
    with pytest.raises(ValueError, match="nested more than 32 levels deep"):
        fsq.crosscheck(scene={"kernel": loop}, x=[0.0], y=[-0.1], volume=[1e-4], p=[0.0],
                       u=[0.0], v=[0.0])


def test_more_threads_than_openmp_could_make_are_refused():
    with pytest.raises(ValueError, match=r"^threads: at most 1024 \(0: OpenMP's default\), got"):
        fsq.evaluate(h=0.05, points=[[0.0, -0.1]], threads=10**6)


def test_one_quantity_may_be_a_string():
    r = fsq.evaluate(h=0.05, points=np.array([[0.0, -0.1]], dtype=np.float32), quantities="Gamma")
    assert list(r.columns) == ["Gamma"]


def test_a_missed_tolerance_raises_accuracy_not_reached(fsq_eval):
    # tests/cli: 1e-15 is below the round-off floor of the C form's estimate: fsq eval exits 2
    scene = {"kernel": {"type": "gaussian", "h": 0.05}, "points": [[0, -0.05], [0.01, -0.02]],
             "p": "-y*(1 + x + y)", "quantities": ["gradp:C"], "tolerance": 1e-15}
    code, out, err = fsq_eval(scene)
    assert code == 2, err
    args = dict(h=0.05, points=scene["points"], p=scene["p"], quantities=["gradp:C"],
                tolerance=1e-15)
    with pytest.raises(fsq.AccuracyNotReached, match="requested tolerance 1e-15 not reached") as e:
        fsq.evaluate(**args)
    assert isinstance(e.value, ArithmeticError)
    worst = out["summary"]["worst_relative_error_estimate"]
    assert f"worst relative error estimate {worst:.3g}" in str(e.value)
    copy = pickle.loads(pickle.dumps(e.value))  # as multiprocessing would pass it on
    assert str(copy) == str(e.value) and copy.result.reached.tolist() == \
        e.value.result.reached.tolist()
    r = fsq.evaluate(strict=False, **args)
    assert not r.reached.all() and e.value.result["gradp:C"].value.tolist() == \
        r["gradp:C"].value.tolist()
