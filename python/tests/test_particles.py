"""fsq.particle_sums against the sums written out in numpy (the Gaussian's formula, every pair),
and fsq.crosscheck against evaluate() and particle_sums() at the same particles."""

import numpy as np
import pytest

import fsq

H, B = 0.05, 3.0


def lattice(dx, width=0.4, depth=0.3):
    """A square lattice (dx i, -dx (j + 1/2)) under the flat surface y = 0."""
    xs = np.arange(-width / 2, width / 2 + dx / 2, dx)
    ys = -dx * (np.arange(int(depth / dx)) + 0.5)
    x, y = (a.ravel() for a in np.meshgrid(xs, ys))
    return x, y, np.full(x.size, dx * dx)


def gaussian_sums(x, y, volume, p, u, v):
    """Gamma, grad Gamma, grad p (std, S) and div u (B) of the Gaussian, pair by pair:
    W = (e^{-r^2/h^2} - e^{-b^2}) / (pi h^2 (1 - (1 + b^2) e^{-b^2})) for r < b h."""
    norm = 1.0 / (np.pi * H * H * (1.0 - (1.0 + B * B) * np.exp(-B * B)))
    dx, dy = x[:, None] - x[None, :], y[:, None] - y[None, :]
    r2 = dx * dx + dy * dy
    inside = r2 < (B * H) ** 2
    w = np.where(inside, norm * (np.exp(-r2 / H**2) - np.exp(-B * B)), 0.0) * volume
    f = np.where(inside, -2.0 / H**2 * norm * np.exp(-r2 / H**2), 0.0) * volume  # W'(r) / r
    gamma = w.sum(axis=1)
    grad_gamma = np.column_stack([(f * dx).sum(axis=1), (f * dy).sum(axis=1)])
    std = np.column_stack([(f * dx * p).sum(axis=1), (f * dy * p).sum(axis=1)])
    du = (u[None, :] - u[:, None]) * dx + (v[None, :] - v[:, None]) * dy
    return gamma, grad_gamma, std, std / gamma[:, None], (f * du).sum(axis=1)


def test_particle_sums_are_the_sums_written_out():
    x, y, volume = lattice(0.02)
    x = x + 0.003 * np.sin(7 * y)  # not a lattice: no symmetry to hide a sign
    p, u, v = -y * (1 + x), x * x + y, x - y * y
    s = fsq.particle_sums(h=H, b=B, x=x, y=y, volume=volume, p=p, u=u, v=v,
                          quantities=["Gamma", "gradGamma", "gradp:std,S", "divu:B"])
    gamma, grad_gamma, std, gradp_s, divu_b = gaussian_sums(x, y, volume, p, u, v)
    np.testing.assert_allclose(s["Gamma"], gamma, rtol=1e-13)
    for name, expected in (("gradGamma", grad_gamma), ("gradp:std", std), ("gradp:S", gradp_s)):
        np.testing.assert_allclose(s[name], expected, rtol=0, atol=1e-12 * np.abs(expected).max())
    np.testing.assert_allclose(s["divu:B"], divu_b, rtol=0, atol=1e-12 * np.abs(divu_b).max())
    assert set(s) == {"Gamma", "gradGamma", "gradp:std", "gradp:S", "divu:B"}


def test_particle_sums_reject_what_is_no_particle_sum():
    x, y, volume = lattice(0.05)
    with pytest.raises(ValueError, match="gradp:full is not a particle sum"):
        fsq.particle_sums(h=H, x=x, y=y, volume=volume, quantities=["gradp:full"])
    with pytest.raises(ValueError, match=r"^scene: kernel.h: must be positive$"):
        fsq.particle_sums(h=-1.0, x=x, y=y, volume=volume)
    with pytest.raises(ValueError, match=r"^volume\[3\]: must be positive$"):
        fsq.particle_sums(h=H, x=x, y=y, volume=np.where(np.arange(x.size) == 3, 0.0, volume))
    with pytest.raises(ValueError, match=r"^y\[0\]: must be finite$"):
        fsq.particle_sums(h=H, x=x, y=np.where(np.arange(x.size) == 0, np.nan, y), volume=volume)
    with pytest.raises(ValueError, match=r"^volume: has 2 values, x has"):
        fsq.particle_sums(h=H, x=x, y=y, volume=volume[:2])
    with pytest.raises(ValueError, match=r"^x: expected a 1-D array, got shape \(2, 3\)$"):
        fsq.particle_sums(h=H, x=np.zeros((2, 3)), y=y, volume=volume)
    with pytest.raises(ValueError, match="^x: has no particles$"):
        fsq.particle_sums(h=H, x=[], y=[], volume=[])


def test_crosscheck_is_evaluate_and_particle_sums_at_the_particles():
    x, y, volume = lattice(0.025, width=0.3, depth=0.2)
    p, u, v = -y, x, -y
    scene = {"kernel": {"type": "gaussian", "h": H, "b": B}, "surface": {"type": "flat"},
             "p": "-y", "u": ["x", "-y"], "quantities": ["Gamma", "gradp:std,S"]}
    c = fsq.crosscheck(scene=scene, x=x, y=y, volume=volume, p=p, u=u, v=v,
                       code={"gamma": np.ones(x.size)})
    assert c["converged"] and c["h"] == H and c["delta"] == pytest.approx(B * H)
    np.testing.assert_allclose(c["depth"], -y, rtol=0, atol=1e-15)
    cols = c["columns"]
    assert set(cols) == {"Gamma", "gradp_std_x", "gradp_std_y", "gradp_S_x", "gradp_S_y"}
    continuous = fsq.evaluate(h=H, b=B, points=np.column_stack([x, y]), p="-y",
                              quantities=["Gamma", "gradp:std,S"])
    sums = fsq.particle_sums(h=H, b=B, x=x, y=y, volume=volume, p=p, u=u, v=v,
                             quantities=["Gamma", "gradp:std,S"])
    for name, column, k in (("Gamma", "Gamma", None), ("gradp_std_y", "gradp:std", 1),
                            ("gradp_S_x", "gradp:S", 0)):
        value = continuous[column].value if k is None else continuous[column].value[:, k]
        bound = cols[name]["continuous_error"] + continuous[column].error
        assert (np.abs(cols[name]["continuous"] - value) <= bound).all(), name
        particle = sums[column] if k is None else sums[column][:, k]
        assert cols[name]["particle"].tolist() == particle.tolist(), name
    np.testing.assert_array_equal(cols["gradp_std_y"]["exact"], -1.0)  # grad(-y)
    np.testing.assert_array_equal(cols["Gamma"]["code"], 1.0)
    assert "code" not in cols["gradp_S_x"]
    # the same scene as JSON text
    text = fsq.crosscheck(scene=__import__("json").dumps(scene), x=x, y=y, volume=volume, p=p,
                          u=u, v=v)
    assert text["columns"]["Gamma"]["continuous"].tolist() == cols["Gamma"]["continuous"].tolist()


def test_crosscheck_names_a_particle_outside_the_fluid():
    x, y, volume = lattice(0.05)
    y[4] = 0.01
    scene = {"kernel": {"type": "gaussian", "h": H}}
    with pytest.raises(ValueError, match=r"^particles:5: particle 5 at \(.*\) is outside the "):
        fsq.crosscheck(scene=scene, x=x, y=y, volume=volume, p=-y, u=x, v=-y)
    with pytest.raises(ValueError, match=r"^scene: malformed JSON"):
        fsq.crosscheck(scene="{", x=x, y=y, volume=volume, p=-y, u=x, v=-y)
    with pytest.raises(ValueError, match="code: unknown column"):
        fsq.crosscheck(scene=scene, x=x, y=-np.abs(y), volume=volume, p=-y, u=x, v=-y,
                       code={"pressure": y})
