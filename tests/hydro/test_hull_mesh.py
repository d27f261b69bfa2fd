"""The hull's drawing mesh: closed, wound outwards, and enclosing the hull's volume up to the deck."""

from collections import Counter

import numpy as np
import pytest

from seakeep.errors import InputError
from seakeep.hydro import Hull


def _volume(v, t):
    return np.einsum("ij,ij->i", v[t[:, 0]], np.cross(v[t[:, 1]], v[t[:, 2]])).sum() / 6.0


@pytest.mark.parametrize(
    "hull",
    [
        Hull.prismatic(section="rectangle", beam=2.0, draft=1.0, length=10.0, freeboard=0.5),
        Hull.default(scale=20.0),
        Hull.wigley(length=10.0, beam=1.0, draft=0.6),
    ],
)
def test_mesh_is_closed_and_wound_outwards(hull):
    v, t = hull.mesh(n_points=12)
    edges = Counter(map(tuple, np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])))
    assert max(edges.values()) == 1 and all((b, a) in edges for a, b in edges)  # every edge met once each way
    assert _volume(v, t) > 0  # outward normals: the divergence theorem gives +volume
    assert np.allclose(v[:, 1].min(), -v[:, 1].max())  # port and starboard


def test_mesh_volume_of_a_box_is_exact():
    """Rectangle 2 m × 1 m draft + 0.5 m freeboard, 10 m long: with six points on the half
    contour (2.5 m of arc) both corners are vertices, and the mesh encloses 10 × 2 × 1.5 m³."""
    v, t = Hull.prismatic(section="rectangle", beam=2.0, draft=1.0, length=10.0, freeboard=0.5).mesh(
        n_points=6
    )
    assert _volume(v, t) == pytest.approx(30.0, rel=1e-12)
    with pytest.raises(InputError, match="n_points"):
        Hull.default().mesh(n_points=1)
