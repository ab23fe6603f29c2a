"""Flight deck and ski-jump ramp geometry, in the carrier frame S.

Geometry (S: origin at the carrier's centre of motion, x to the bow, z down; the deck is uniform
across y, so everything lives in the S x-z plane). With ``h(x)`` the height of the deck surface above
the flat deck and ``z_f = -(deck_height_wl - cm_height_wl)`` the flat deck's z_S::

    z_S(x)     = z_f - h(x)                     stern_x <= x <= lip_x   (nan outside)
    h(x)       = 0                              x <= ramp_entry_x       (flat deck)
    h(x)       = p(x - ramp_entry_x)            ramp_entry_x <= x <= lip_x
    theta_d(x) = atan(dh/dx)                    local deck angle (the paper's theta_di), bow-up > 0

Ramp profiles ``p(u)``, u the horizontal distance from the ramp entry, L its horizontal length,
theta_e the exit angle (pluggable through :data:`PROFILES` / :func:`register_profile`):

- ``circular`` (default): an arc of radius R tangent to the flat deck,
  R = L/sin(theta_e) (horizontal length given) or R = L_arc/theta_e (arc length given),
  p(u) = R - sqrt(R^2 - u^2), lip height R (1 - cos theta_e)  (datasheet section 3, EST).
- ``cubic``: curvature growing linearly from zero at the entry (Harrier-type "optimised" ramp, no
  curvature jump at the entry): p(u) = tan(theta_e) u^3 / (3 L^2).

Tyre contact (a disc of radius r with its axle at (x_a, z_a) in S): the contact point is the point of
the deck profile nearest the axle (on the curved ramp it lies ahead of, not straight below, the axle:
the contact normal passes through the axle). For the circular arc this is the closed-form circle-circle
solution (contact on the line from the arc's centre through the axle); for other profiles a Newton
solution of (x - x_a) + (z_S(x) - z_a) z_S'(x) = 0. The profile ends are edges: past the lip
(x_a > lip_x) the tyre touches the lip edge and pivots about it until clear; likewise the stern edge
(round-down). Penetration = r - (signed distance from the contact point to the axle along the normal).

Units: m, rad. Reference: Wang, Wang & Qu (2013) eqs. (1)-(3) (theta_di, r_i); numbers in
``data/deck_kuznetsov.yaml`` with sources (physics datasheet section 3).
Hot path (``surface_z``, ``slope``, ``tyre_contact``): scalar floats and :mod:`math` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from skijump.errors import ConfigError
from skijump.params import Choice, Number, Section

# ---------------------------------------------------------------------------------------------
# Ramp profiles: height p(u) above the flat deck at horizontal distance u from the ramp entry.


class RampProfile:
    """A ramp profile on u in [0, length]; p(0) = p'(0) = 0 (tangent to the flat deck).

    Subclasses give ``height(u)``, ``dheight(u)`` (dp/du) and ``ddheight(u)``; ``foot(ua, ha)``
    returns the u of the profile point nearest (ua, ha) (up-positive height coordinates), which the
    base class finds by Newton's method and subclasses may solve in closed form.
    """

    length: float  # horizontal length L, m
    exit_angle: float  # theta_e, rad
    lip_height: float  # p(L), m

    def height(self, u: float) -> float:  # pragma: no cover - abstract
        raise NotImplementedError

    def dheight(self, u: float) -> float:  # pragma: no cover - abstract
        raise NotImplementedError

    def ddheight(self, u: float) -> float:  # pragma: no cover - abstract
        raise NotImplementedError

    def foot(self, ua: float, ha: float) -> float:
        """u in [0, L] of the nearest profile point to (ua, ha): Newton on the normality condition."""
        u = min(max(ua, 0.0), self.length)
        for _ in range(20):
            p = self.height(u)
            dp = self.dheight(u)
            g = (u - ua) + (p - ha) * dp
            dg = 1.0 + dp * dp + (p - ha) * self.ddheight(u)
            if dg <= 0.0:  # beyond the centre of curvature: fall back to a gradient step
                dg = 1.0 + dp * dp
            step = g / dg
            u_new = min(max(u - step, 0.0), self.length)
            if abs(u_new - u) < 1e-12:
                return u_new
            u = u_new
        return u


class CircularRamp(RampProfile):
    """Circular arc of radius R tangent to the flat deck at the entry."""

    def __init__(self, length: float, exit_angle: float, measure: str) -> None:
        if measure == "arc":
            self.radius = length / exit_angle
        else:
            self.radius = length / math.sin(exit_angle)
        self.exit_angle = exit_angle
        self.length = self.radius * math.sin(exit_angle)
        self.lip_height = self.radius * (1.0 - math.cos(exit_angle))

    def height(self, u: float) -> float:
        R = self.radius
        return R - math.sqrt(R * R - u * u)

    def dheight(self, u: float) -> float:
        R = self.radius
        return u / math.sqrt(R * R - u * u)

    def ddheight(self, u: float) -> float:
        R = self.radius
        s = R * R - u * u
        return R * R / (s * math.sqrt(s))

    def foot(self, ua: float, ha: float) -> float:
        # Closed form: the nearest point lies on the ray from the centre (0, R) through the axle.
        R = self.radius
        phi = math.atan2(ua, R - ha)  # angle from the downward vertical through the centre
        if phi <= 0.0:
            return 0.0
        if phi >= self.exit_angle:
            return self.length
        return R * math.sin(phi)


class CubicRamp(RampProfile):
    """Curvature rising linearly from 0 at the entry: p(u) = tan(theta_e) u^3 / (3 L^2)."""

    def __init__(self, length: float, exit_angle: float, measure: str) -> None:
        if measure == "arc":
            raise ConfigError("deck.ramp_length_measure", "'arc' is only implemented for the 'circular' profile")
        self.length = length
        self.exit_angle = exit_angle
        self._c = math.tan(exit_angle) / (3.0 * length * length)
        self.lip_height = self._c * length**3

    def height(self, u: float) -> float:
        return self._c * u * u * u

    def dheight(self, u: float) -> float:
        return 3.0 * self._c * u * u

    def ddheight(self, u: float) -> float:
        return 6.0 * self._c * u


PROFILES: dict[str, type[RampProfile]] = {"circular": CircularRamp, "cubic": CubicRamp}
"""Ramp profile registry: name -> class(length, exit_angle, measure)."""


def register_profile(name: str, cls: type[RampProfile]) -> None:
    """Plug in another ramp profile (before building the SPEC-validated config that names it)."""
    PROFILES[name] = cls


# ---------------------------------------------------------------------------------------------

POSITIONS = Section(
    "named takeoff positions: run length (m, along x_S) from the main-wheel axles at the holdback to the lip",
    {
        "short": Number("m", 10.0, 400.0, doc="forward positions (DCS RunWays, +-6..7 deg off the axis)"),
        "short_j15": Number("m", 10.0, 400.0, doc="J-15 short position as quoted in the press"),
        "long": Number("m", 10.0, 400.0, doc="aft position (DCS RunWays)"),
        "long_max": Number("m", 10.0, 400.0, doc="farthest aft position (DCS RunWays)"),
        "paper": Number("m", 10.0, 400.0, doc="run implied by the paper's timeline (constant-acceleration fit)"),
    },
)

SPEC = Section(
    "flight deck and ski-jump ramp geometry (carrier frame S)",
    {
        "exit_angle_deg": Number("deg", 0.5, 30.0, doc="ramp exit angle theta_e"),
        "ramp_length_m": Number("m", 1.0, 150.0, doc="ramp length, measured as ramp_length_measure says"),
        "ramp_length_measure": Choice(("horizontal", "arc"), default="horizontal",
                                      doc="ramp_length_m is the horizontal projection or the arc length"),
        "profile": Choice(tuple(PROFILES), default="circular", doc="ramp profile"),
        "deck_height_wl_m": Number("m", 1.0, 40.0, doc="flat deck height above the waterline"),
        "cm_height_wl_m": Number("m", -20.0, 30.0, doc="carrier centre of motion S above the waterline"),
        "lip_x_m": Number("m", 1.0, 300.0, doc="x_S of the ramp lip (ahead of the centre of motion)"),
        "deck_length_m": Number("m", 50.0, 400.0, doc="flight deck length, stern edge to lip, along x_S"),
        "positions": POSITIONS,
    },
    data_file="deck_kuznetsov.yaml",
)


@dataclass(frozen=True, slots=True)
class TyreContact:
    """Contact of a tyre with the deck, in the S x-z plane (z down)."""

    penetration: float  # m, > 0 pressed into the deck, <= 0 clear
    contact_x: float  # x_S of the contact point, m
    contact_z: float  # z_S of the contact point, m
    normal: tuple[float, float]  # unit (x, z), out of the deck (upward: z < 0), through the axle
    tangent: tuple[float, float]  # unit (x, z) along the deck toward the bow
    theta: float  # local deck angle at the contact point (bow-up > 0), rad; edges: of the tangent
    on_deck: bool  # axle over the deck (stern_x <= axle_x <= lip_x); False once past the lip/stern


_new_contact = object.__new__
_set = object.__setattr__


def _make_contact(pen: float, cx: float, cz: float, nx: float, nz: float, on: bool) -> TyreContact:
    c = _new_contact(TyreContact)
    _set(c, "penetration", pen)
    _set(c, "contact_x", cx)
    _set(c, "contact_z", cz)
    _set(c, "normal", (nx, nz))
    _set(c, "tangent", (-nz, nx))
    _set(c, "theta", math.atan2(-nx, -nz))
    _set(c, "on_deck", on)
    return c


class Deck:
    """Flat flight deck with a ski-jump ramp at the bow (geometry in S, see module docstring)."""

    def __init__(
        self,
        profile: RampProfile,
        flat_z: float,
        lip_x: float,
        deck_length: float,
        positions: dict[str, float],
    ) -> None:
        if deck_length <= profile.length:
            raise ConfigError("deck.deck_length_m", f"{deck_length:g} m must exceed the ramp's horizontal length "
                              f"{profile.length:g} m")
        self.profile = profile
        self.flat_z = flat_z  # z_S of the flat deck, m
        self.lip_x = lip_x
        self.ramp_entry_x = lip_x - profile.length
        self.stern_x = lip_x - deck_length
        self.lip_z = flat_z - profile.lip_height
        self.exit_angle = profile.exit_angle
        self.positions = dict(positions)
        for name, run in self.positions.items():
            if run > deck_length:
                raise ConfigError(f"deck.positions.{name}", f"run {run:g} m is longer than the deck {deck_length:g} m")

    @classmethod
    def from_config(cls, cfg) -> Deck:
        theta = math.radians(cfg.exit_angle_deg)
        profile = PROFILES[cfg.profile](cfg.ramp_length_m, theta, cfg.ramp_length_measure)
        flat_z = -(cfg.deck_height_wl_m - cfg.cm_height_wl_m)
        return cls(profile, flat_z, cfg.lip_x_m, cfg.deck_length_m, dict(cfg.positions))

    # -- surface -------------------------------------------------------------------------------

    def surface_z(self, x: float) -> float:
        """z_S (down positive) of the deck surface at x_S, m; nan outside [stern_x, lip_x]."""
        if x < self.stern_x or x > self.lip_x:
            return math.nan
        u = x - self.ramp_entry_x
        if u <= 0.0:
            return self.flat_z
        return self.flat_z - self.profile.height(u)

    def slope(self, x: float) -> float:
        """Local deck angle theta_d at x_S (rad, bow-up positive); nan outside [stern_x, lip_x]."""
        if x < self.stern_x or x > self.lip_x:
            return math.nan
        u = x - self.ramp_entry_x
        if u <= 0.0:
            return 0.0
        return math.atan(self.profile.dheight(u))

    def height_above_deck(self, x: float, z: float) -> float:
        """Vertical height (m) of a point (x_S, z_S) above the deck surface below it; nan off the deck."""
        return self.surface_z(x) - z

    def start_x(self, position: str) -> float:
        """x_S of the main-wheel axles at the named takeoff position (run = lip_x - start_x)."""
        try:
            return self.lip_x - self.positions[position]
        except KeyError:
            raise ConfigError("deck.positions", f"unknown takeoff position {position!r}; "
                              f"known: {', '.join(sorted(self.positions))}") from None

    # -- tyre contact --------------------------------------------------------------------------

    def tyre_contact(self, axle_x: float, axle_z: float, radius: float) -> TyreContact:
        """Contact of a tyre of ``radius`` (m) whose axle is at (axle_x, axle_z) in S (m)."""
        on = self.stern_x <= axle_x <= self.lip_x
        ha = self.flat_z - axle_z  # axle height above the flat deck (up positive)
        ua = axle_x - self.ramp_entry_x
        if ua <= 0.0:
            # flat part (the ramp's nearest point is then its entry, which is also flat-deck)
            if axle_x >= self.stern_x:
                return _make_contact(radius - ha, axle_x, self.flat_z, 0.0, -1.0, on)
            return self._edge(axle_x, axle_z, self.stern_x, self.flat_z, radius, on)
        prof = self.profile
        u = prof.foot(ua, ha)
        p = prof.height(u)
        if u >= prof.length:  # nearest point is the lip: edge contact (same normal on the lip's normal line)
            return self._edge(axle_x, axle_z, self.lip_x, self.lip_z, radius, on)
        dp = prof.dheight(u)
        inv = 1.0 / math.sqrt(1.0 + dp * dp)
        nx, nz = -dp * inv, -inv  # up normal in (x, z-down)
        cx = self.ramp_entry_x + u
        cz = self.flat_z - p
        dist = (axle_x - cx) * nx + (axle_z - cz) * nz
        return _make_contact(radius - dist, cx, cz, nx, nz, on)

    @staticmethod
    def _edge(ax: float, az: float, ex: float, ez: float, radius: float, on: bool) -> TyreContact:
        """Contact with a deck edge (lip or stern) treated as a point: normal from the edge to the axle."""
        dx, dz = ax - ex, az - ez
        d = math.hypot(dx, dz)
        if d == 0.0:
            return _make_contact(radius, ex, ez, 0.0, -1.0, on)
        return _make_contact(radius - d, ex, ez, dx / d, dz / d, on)
