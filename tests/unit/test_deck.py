"""Deck and ski-jump ramp geometry against closed forms and brute-force geometry."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from skijump.errors import ConfigError
from skijump.models.deck import SPEC, Deck


def make(**over) -> Deck:
    return Deck.from_config(SPEC.validate(over, "deck"))


@pytest.fixture(scope="module")
def deck() -> Deck:
    return make()


# Datasheet section 3 table (values printed to 0.1 m in R and 0.01 m in h, so compare to half a unit
# of the last printed digit).
@pytest.mark.parametrize(
    "angle, measure, R, h",
    [(12.0, "horizontal", 264.5, 5.78), (12.0, "arc", 262.6, 5.74), (14.0, "horizontal", 227.3, 6.75),
     (14.0, "arc", 225.1, 6.69)],
)
def test_lip_height_and_radius_match_datasheet_table(angle, measure, R, h):
    d = make(exit_angle_deg=angle, ramp_length_measure=measure)
    assert d.profile.radius == pytest.approx(R, abs=0.05)
    assert d.flat_z - d.surface_z(d.lip_x) == pytest.approx(h, abs=0.005)
    assert d.slope(d.lip_x) == pytest.approx(math.radians(angle), abs=1e-9)  # exact closed form


def test_arc_length_measure_gives_arc_length(deck):
    d = make(ramp_length_measure="arc")
    xs = np.linspace(d.ramp_entry_x, d.lip_x, 20001)
    zs = np.array([d.surface_z(x) for x in xs])
    # polyline length converges as O(dx^2): 20000 segments on a 55 m arc of R 263 m -> error << 1 mm
    assert np.sum(np.hypot(np.diff(xs), np.diff(zs))) == pytest.approx(55.0, abs=1e-3)


@pytest.mark.parametrize("profile", ["circular", "cubic"])
def test_height_and_slope_continuous_at_ramp_entry(profile):
    d = make(profile=profile)
    e, eps = d.ramp_entry_x, 1e-6
    # tangent at the entry: height changes by O(eps^2) and slope by O(eps/R) across it
    assert abs(d.surface_z(e + eps) - d.surface_z(e - eps)) < 1e-9
    assert abs(d.slope(e + eps) - d.slope(e - eps)) < 1e-6
    assert d.surface_z(e - 1.0) == d.flat_z


@pytest.mark.parametrize("profile", ["circular", "cubic"])
def test_slope_is_derivative_of_height(profile):
    d = make(profile=profile)
    h = 1e-4
    for x in np.linspace(d.ramp_entry_x + 1.0, d.lip_x - 1.0, 9):
        num = -(d.surface_z(x + h) - d.surface_z(x - h)) / (2 * h)  # z down, slope bow-up
        # central difference error ~ h^2 p''' ~ 1e-8 * 1e-5, far below 1e-8
        assert math.tan(d.slope(x)) == pytest.approx(num, abs=1e-8)


def test_cubic_profile_exit_angle_and_zero_entry_curvature():
    d = make(profile="cubic")
    assert d.slope(d.lip_x) == pytest.approx(math.radians(12.0), abs=1e-12)
    assert d.flat_z - d.surface_z(d.lip_x) == pytest.approx(math.tan(math.radians(12.0)) * 55.0 / 3.0, rel=1e-12)


def test_outside_deck_is_nan(deck):
    assert math.isnan(deck.surface_z(deck.lip_x + 0.01))
    assert math.isnan(deck.slope(deck.stern_x - 0.01))
    assert deck.lip_x - deck.stern_x == pytest.approx(300.0)


def test_start_positions(deck):
    assert deck.lip_x - deck.start_x("short") == pytest.approx(102.4)
    assert deck.lip_x - deck.start_x("long") == pytest.approx(189.9)
    with pytest.raises(ConfigError, match="unknown takeoff position"):
        deck.start_x("middle")


def test_flat_deck_height_from_waterline(deck):
    assert deck.surface_z(0.0) == pytest.approx(-(16.26 - 2.4))


def test_config_errors_name_field_and_range():
    with pytest.raises(ConfigError, match=r"deck.exit_angle_deg.*\[0.5, 30\]"):
        SPEC.validate({"exit_angle_deg": 45.0}, "deck")
    with pytest.raises(ConfigError, match="deck.profile"):
        SPEC.validate({"profile": "parabolic"}, "deck")


# ---------------------------------------------------------------------------------------------
# Tyre contact


def test_flat_contact_is_straight_below(deck):
    c = deck.tyre_contact(0.0, deck.flat_z - 0.45, 0.5)
    assert c.penetration == pytest.approx(0.05, abs=1e-12)
    assert (c.contact_x, c.contact_z) == (0.0, deck.flat_z)
    assert c.normal == (0.0, -1.0) and c.tangent == (1.0, 0.0) and c.theta == 0.0 and c.on_deck


def test_arc_contact_matches_circle_circle_solution(deck):
    """Closed form: arc centre C, radius R; axle A inside; contact on the ray C->A at distance R."""
    R = deck.profile.radius
    cx, cz = deck.ramp_entry_x, deck.flat_z - R  # centre above the entry (z down)
    r = 0.486
    for u, sink in [(10.0, 0.02), (30.0, -0.1), (50.0, 0.08)]:
        # put the axle on the normal of the point at u, at r - sink above it
        phi = math.asin(u / R)
        px, pz = cx + R * math.sin(phi), cz + R * math.cos(phi)
        ax, az = px - (r - sink) * math.sin(phi), pz - (r - sink) * math.cos(phi)
        c = deck.tyre_contact(ax, az, r)
        dAC = math.hypot(ax - cx, az - cz)
        assert c.penetration == pytest.approx(r - (R - dAC), abs=1e-9)
        assert c.contact_x == pytest.approx(cx + R * (ax - cx) / dAC, abs=1e-9)
        assert c.contact_z == pytest.approx(cz + R * (az - cz) / dAC, abs=1e-9)
        assert c.theta == pytest.approx(phi, abs=1e-12)
        assert c.contact_x > ax  # on the concave ramp the contact lies ahead of the axle
        assert c.normal[0] * c.tangent[0] + c.normal[1] * c.tangent[1] == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("profile", ["circular", "cubic"])
def test_contact_is_nearest_surface_point_brute_force(profile):
    """Independent check: minimum distance from the axle to a dense sampling of surface_z."""
    d = make(profile=profile)
    xs = np.linspace(d.stern_x, d.lip_x, 600001)  # 0.5 mm spacing
    zs = np.array([d.surface_z(x) for x in xs])
    rng = np.random.default_rng(1)
    r = 0.5
    for _ in range(25):
        ax = rng.uniform(d.ramp_entry_x - 3.0, d.lip_x + 0.4)
        k = np.searchsorted(xs, min(ax, d.lip_x))
        az = zs[min(k, len(zs) - 1)] - rng.uniform(0.3, 0.7)
        dist = np.hypot(xs - ax, zs - az)
        i = int(np.argmin(dist))
        c = d.tyre_contact(ax, az, r)
        # sampling at 0.5 mm puts the discrete minimum within 0.25 mm of the true foot point; the
        # distance error is second order (< 1e-6 m)
        assert c.penetration == pytest.approx(r - dist[i], abs=1e-6)
        assert c.contact_x == pytest.approx(xs[i], abs=5e-4)


def test_past_the_lip_tyre_pivots_about_the_edge(deck):
    r = 0.486
    lx, lz = deck.lip_x, deck.lip_z
    for ang in (0.2, 0.6, 1.0):  # axle ahead of the lip, at distance 0.45 m from the edge
        ax, az = lx + 0.45 * math.sin(ang), lz - 0.45 * math.cos(ang)
        c = deck.tyre_contact(ax, az, r)
        assert (c.contact_x, c.contact_z) == (lx, lz)
        assert c.penetration == pytest.approx(r - 0.45, abs=1e-12)
        assert c.normal == pytest.approx((math.sin(ang), -math.cos(ang)), abs=1e-12)
        assert not c.on_deck
    far = deck.tyre_contact(lx + 2.0, lz, r)
    assert far.penetration < 0.0


def test_contact_continuous_across_lip_normal(deck):
    # along a path at constant height r above the lip, penetration and normal change continuously
    r = 0.486
    xs = np.linspace(deck.lip_x - 0.3, deck.lip_x + 0.3, 601)
    prev = None
    for x in xs:
        c = deck.tyre_contact(x, deck.lip_z - r * math.cos(deck.exit_angle), r)
        if prev is not None:
            # 1 mm steps: changes bounded by the step over the tyre radius (plus the ramp curvature)
            assert abs(c.penetration - prev.penetration) < 2e-3
            assert abs(c.normal[0] - prev.normal[0]) < 1e-3 / r * 2
        prev = c


def test_tyre_contact_is_fast(deck):
    n = 20000
    t0 = time.perf_counter()
    for i in range(n):
        deck.tyre_contact(130.0 + i * 1e-3, -14.0, 0.486)
    per_call = (time.perf_counter() - t0) / n
    # target < 3 us per call on the development machine; allow 3x for slower CI machines
    assert per_call < 9e-6
