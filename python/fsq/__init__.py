"""fsq: the continuous SPH integrals near a free surface, exactly, with an error bound.

Γ, ∇Γ, ⟨p⟩, ∇p and div u in the forms full, std, B, S, C, D of Colagrossi, Antuono & Le Touzé
(PRE 79 056701, 2009), computed by quadrature to a tolerance, over numpy arrays:

    import numpy as np, fsq
    r = fsq.evaluate(h=0.05, surface={"type": "flat"}, points=np.array([[0.0, -0.02]]),
                     quantities=["Gamma", "gradp:S"])
    r["Gamma"].value, r["Gamma"].error, r["gradp:S"].value  # shapes (N,), (N,), (N, 2)

evaluate() is the oracle at points; particle_sums() the discrete sums of a particle code;
crosscheck() both at every particle of a snapshot, with the analytic values. Bad input raises
ValueError with the message `fsq eval` prints for it; a point that misses the tolerance raises
AccuracyNotReached (`fsq eval`'s exit code 2) unless strict=False. docs/python.md has the rest.
"""

from dataclasses import dataclass

import numpy as np

from . import _fsq

__version__ = _fsq.__version__
#: the kernels' scene names: gaussian, wendland_c2, wendland_c4, wendland_c6, cubic_spline,
#: quintic_spline, lucy (docs/conventions.md gives each one's W and support)
kernels = _fsq.kernels

from .snapshots import read_snapshot, write_pvd, write_vtp, write_vtu  # noqa: E402
__all__ = ["evaluate", "particle_sums", "crosscheck", "Result", "Column", "AccuracyNotReached",
           "kernels", "read_snapshot", "write_vtu", "write_vtp", "write_pvd", "__version__"]

PARTICLE_QUANTITIES = ("Gamma", "gradGamma", "p", "gradp:std,B,S,C,D", "divu:B,C,D")


class AccuracyNotReached(ArithmeticError):
    """Some estimate missed the tolerance: what `fsq eval` reports with exit code 2.

    result holds the whole batch (result.reached says which points), so that a caller who
    catches it still has every value and bound.
    """

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result

    def __reduce__(self):  # pickled with its batch (multiprocessing, dask)
        return type(self), (str(self), self.result)


@dataclass(frozen=True)
class Column:
    """One quantity at every point: value (N,) or (N, 2), error (N,), a bound on the value's
    error (for a vector, on its largest component)."""
    value: np.ndarray
    error: np.ndarray


class Result:
    """What evaluate() returns: a Column by quantity name (result["gradp:S"]), and per point
    reached (bool: every estimate within the tolerance), worst_relative (the largest error over
    max(|value|, natural scale)) and evaluations (kernel-moment evaluations spent); exact holds the
    fields' exact values where asked ("p" (N,), "gradp" (N, 2), "divu" (N,))."""

    def __init__(self, raw):
        self.columns = {name: Column(v, e) for name, (v, e) in raw["columns"].items()}
        self.exact = raw["exact"]
        self.reached = raw["reached"]
        self.worst_relative = raw["worst_relative"]
        self.evaluations = raw["evaluations"]

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return len(self.reached)

    def __repr__(self):
        return (f"fsq.Result({len(self)} points, {sorted(self.columns)}, "
                f"{int(self.reached.sum())} reached)")


def _real(name, values):
    """values as numpy reads them, refused when complex (numpy would drop the imaginary part)."""
    a = np.asarray(values)
    if np.iscomplexobj(a):
        raise TypeError(f"{name}: complex values (expected real numbers)")
    return a


def _field(name, field):
    """A field as the scene reader takes it: an expression as it is, or a dict {(i, j): c} of
    the coefficients of x^i y^j written in the digits that read back as the same doubles."""
    if isinstance(field, str):
        return field
    if not isinstance(field, dict):
        raise TypeError(f"{name}: expected an expression (str) or a dict {{(i, j): c}}")
    terms = []
    for key, c in sorted(field.items()):
        if not (isinstance(key, tuple) and len(key) == 2 and all(
                isinstance(k, int) and k >= 0 for k in key)):
            raise ValueError(f"{name}: key {key!r} (expected (i, j), the powers of x and y)")
        i, j = key
        terms.append("*".join([f"({float(c)!r})"] + [f"x^{i}"] * (i > 0) + [f"y^{j}"] * (j > 0)))
    return " + ".join(terms) if terms else "0"


def _names(quantities):
    """The quantity names as a list: one name may be given as a string."""
    return [quantities] if isinstance(quantities, str) else list(quantities)


def evaluate(*, h, surface=None, points, kernel="gaussian", b=3.0, p="-y", u=("x", "-y"),
             quantities=(), tolerance=1e-13, threads=0, strict=True):
    """The continuous integrals at points, as `fsq eval` computes a scene's.

    h, kernel (a name of fsq.kernels), b (the Gaussian's support b h):
        the kernel, as a scene's "kernel".
    surface: a dict as a scene's "surface" (docs/scenes.md), e.g. {"type": "flat"},
        {"type": "disc", "center": [0, 0], "radius": 1, "fluid": "inside"}; default flat.
    points: array-like of shape (N, 2), each point in the fluid or on its surface.
    p, u: the pressure and the velocity, polynomials as expressions in x and y, or each a dict
        {(i, j): c} of the coefficients of x^i y^j (the same doubles reach the oracle).
    quantities: names as a scene's, e.g. ["Gamma", "gradGamma", "gradp:S,C", "divu:B"]; empty:
        every quantity the surface computes by default.
    tolerance: on every estimate relative to its natural scale (1e-15 at least).
    threads: OpenMP threads for the batch (0: OpenMP's default, at most 1024); the result is the
        same bits for any number. The GIL is released while the batch runs.
    strict: raise AccuracyNotReached when a point misses the tolerance; False: return, and
        result.reached says which points did.

    Returns a Result. Raises ValueError for bad input, with `fsq eval`'s message.
    """
    surface = {"type": "flat"} if surface is None else surface
    p, u = _field("p", p), tuple(_field(f"u[{k}]", f) for k, f in enumerate(u))
    result = Result(_fsq.evaluate(kernel, h, b, surface, p, u, _names(quantities),
                                  tolerance, _real("points", points), threads))
    missed = np.flatnonzero(~result.reached)
    if strict and missed.size:
        worst = int(missed[np.argmax(result.worst_relative[missed])])
        raise AccuracyNotReached(
            f"requested tolerance {tolerance:g} not reached at {missed.size} of {len(result)} "
            f"points: worst relative error estimate {result.worst_relative[worst]:.3g} "
            f"(point {worst})",
            result)
    return result


def particle_sums(*, h, x, y, volume, p=None, u=None, v=None, kernel="gaussian", b=3.0,
                  quantities=PARTICLE_QUANTITIES):
    """The particle-summation values at every particle: the discrete counterparts of evaluate()'s
    integrals, with the pair coefficients of the solver (docs/crosscheck.md).

    x, y, volume, p, u, v: 1-D arrays, one value a particle (p, u, v default to zeros); the sums
        run over every particle within the support, the particle itself included.
    quantities: "Gamma", "gradGamma" (its volume sum), "p" (the smoothed ⟨p⟩),
        "gradp:<std,B,S,C,D>", "divu:<B,C,D>" (full and the surface parts are no particle sums).

    Returns a dict by name ("Gamma", "gradp:S", "divu:B", ...) of arrays (N,) or (N, 2).
    Raises ValueError for bad input (a kernel or quantity as the scene reader says it; an array
    of another length, a NaN or a volume not positive, named with its index).
    """
    zeros = np.zeros(np.shape(x))
    fields = {"x": x, "y": y, "volume": volume, "p": zeros if p is None else p,
              "u": zeros if u is None else u, "v": zeros if v is None else v}
    return _fsq.particle_sums(kernel, h, b, *(_real(k, a) for k, a in fields.items()),
                              _names(quantities))


def crosscheck(*, scene, x, y, volume, p, u, v, code=None):
    """The oracle against particles, as `fsq crosscheck`: at every particle, each form's
    continuous value and its error bound, its particle-sum value and the analytic (exact) value.

    scene: a scene as a dict or JSON text (docs/scenes.md) whose points may be left out: the
        particles are the points; every particle must be in its fluid.
    x, y, volume, p, u, v: 1-D arrays, one value a particle.
    code: optional, the code's own values by column: "gradp_x", "gradp_y", "divu", "gamma".

    Returns a dict: "columns" by name (Gamma, gradGamma_x, gradp_S_x, divu_B, ...), each a dict
    of arrays continuous, continuous_error, particle, exact (and code when given); "depth" (the
    distance of each particle to the surface); "h", "delta" (the support), "notes",
    "converged" (every oracle value within its tolerance).
    Raises ValueError for bad input (the scene's and the snapshot's messages).
    """
    fields = {"x": x, "y": y, "volume": volume, "p": p, "u": u, "v": v}
    code = {k: _real(f'code["{k}"]', a) for k, a in (code or {}).items()}
    return _fsq.crosscheck(scene, *(_real(k, a) for k, a in fields.items()), code)
