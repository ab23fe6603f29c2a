"""Aerodynamics, ground effect and thrust against the data tables and geometric identities."""

from __future__ import annotations

import math

import numpy as np
import pytest

from skijump.models import aircraft as ac
from skijump.models.aero import A_CYB, AERO_SPEC, ENGINE_SPEC, GROUND_EFFECT_SPEC, Aerodynamics, Engine
from skijump.models.deck import SPEC as DECK_SPEC
from skijump.models.deck import Deck
from skijump.models.states import CarrierState


@pytest.fixture(scope="module")
def aero() -> Aerodynamics:
    ge = GROUND_EFFECT_SPEC.validate({}, "ge")
    return Aerodynamics(AERO_SPEC.validate({"flaps_down": False, "cd_gear": 0.0}, "aero"), ge, 62.0, 14.7, 4.2)


def test_table_points_reproduced_out_of_ground_effect(aero):
    # data file rows at alpha 10 deg: CL 0.70 (DCS Su-33 Cya 0.070/deg), CD 0.1152, Cm 0.0048 (F-14A CMBAS)
    CL, CD, Cm = aero.coefficients(math.radians(10.0), 0.0, 0.0, 5.0)
    assert (CL, CD, Cm) == pytest.approx((0.70, 0.1152, 0.0048), abs=1e-12)
    # stabilator: -0.0140 /deg at 10 deg; pitch damping -18.0 per c q / 2V
    _, _, Cm2 = aero.coefficients(math.radians(10.0), math.radians(-5.0), 0.01, 5.0)
    assert Cm2 - Cm == pytest.approx(-0.0140 * -5.0 + -18.0 * 0.01, abs=1e-12)


def test_drag_rows_follow_the_f14_suction_rule():
    # independent rebuild of the CD rows: CD0 + r CL tan(alpha), r from the F-14A table (datasheet 1.3)
    cfg = AERO_SPEC.validate({}, "aero")
    f14_cl = {5: 0.581, 10: 1.013, 15: 1.279, 20: 1.603, 25: 1.774, 30: 1.927, 35: 1.930}
    f14_cd = {5: 0.0582, 10: 0.168, 15: 0.346, 20: 0.577, 25: 0.821, 30: 1.113, 35: 1.363}
    for a, cl, cd in zip(cfg.alpha_deg, cfg.cl, cfg.cd, strict=True):
        if a == 0:
            continue
        t = math.tan(math.radians(abs(a)))
        r = (f14_cd[abs(int(a))] - 0.0252) / (f14_cl[abs(int(a))] * t)
        assert cd == pytest.approx(cfg.cd[2] + r * cl * math.copysign(t, a), abs=1e-4)  # rows rounded to 1e-4


def test_pitching_moment_transferred_from_the_table_reference(aero):
    # the force acts at the table's reference d = 0.136 c aft of the c.m. (F-14A AERORP 419 in, CG 403 in):
    # M_cm = M_ref + d F_z; with lift up (F_z < 0) the transfer is nose down
    ge = GROUND_EFFECT_SPEC.validate({}, "ge")
    ref = Aerodynamics(AERO_SPEC.validate({"flaps_down": False, "cd_gear": 0.0, "moment_ref_aft_chords": 0.0},
                                          "aero"), ge, 62.0, 14.7, 4.2)
    args = (55.0, 0.0, 8.0, 0.0, 0.05, 0.0, 1.225, 5.0, math.radians(3.0), 0.0)
    f1, f0 = aero.forces(*args), ref.forces(*args)
    assert f1[:3] == f0[:3]
    d = AERO_SPEC.validate({}, "aero").moment_ref_aft_chords * 4.2
    assert d == pytest.approx(16.0 / (9.82 * 12.0) * 4.2, rel=1e-2)
    assert f1[4] - f0[4] == pytest.approx(d * f1[2], rel=1e-12)
    assert f1[4] < f0[4]


def test_lift_normal_and_drag_along_airspeed(aero):
    u, v, w = 60.0, 3.0, 8.0
    Fx, Fy, Fz, *_, V, alpha, beta, _CL, CD = aero.forces(u, v, w, 0.0, 0.0, 0.0, 1.225, 5.0, 0.0, 0.0)
    qS = 0.5 * 1.225 * V * V * 62.0
    vhat = np.array([u, v, w]) / V
    F = np.array([Fx, Fy, Fz])
    Y = qS * aero.tables.scalars[A_CYB] * beta
    # drag opposes the airspeed; lift and side force (y_B) are normal to it except Y's own projection
    assert F @ vhat == pytest.approx(-qS * CD + Y * vhat[1], rel=1e-12)
    lift_dir = np.array([math.sin(alpha), 0.0, -math.cos(alpha)])
    assert lift_dir @ vhat == pytest.approx(0.0, abs=1e-15)
    assert alpha == pytest.approx(math.atan2(w, u))


def test_ground_effect_tables_and_limits(aero):
    assert aero.ground_effect(0.15) == pytest.approx((1.116, 0.629))  # table row h/b 0.15 (datasheet 6)
    assert aero.ground_effect(0.25) == pytest.approx((0.5 * (1.124 + 1.105), 0.5 * (0.709 + 0.815)))  # linear
    assert aero.ground_effect(1.5) == (1.0, 1.0)
    assert aero.ground_effect(math.nan) == (1.0, 1.0)


def test_ground_effect_vanishes_past_the_lip():
    deck = Deck.from_config(DECK_SPEC.validate({}, "deck"))
    model = ac.Aircraft(ac.SPEC.validate({}, "aircraft"), deck)
    z = np.zeros(3)
    h_cm = DECK_SPEC.validate({}, "deck").cm_height_wl_m  # S above the waterline: z_I(S) = -h_cm
    c = CarrierState(0.0, np.array([0.0, 0.0, -h_cm]), z, z, z, z, z, z, np.eye(3))
    st = ac.stage_at(c)
    y = np.zeros(19)
    y[6] = 1.0
    y[3] = 50.0
    off = ac.Controls(0.0, 0.0, 0.0, False)
    # c.m. 2.5 m above the flat deck mid-deck, then 0.5 m past the lip at the same height above the lip
    y[0], y[2] = deck.ramp_entry_x - 20.0, deck.flat_z - 2.5
    _, out = model.evaluate(y, st, (0, 0, 0), off)
    assert out.h_wing == pytest.approx(2.5)
    y[0], y[2] = deck.lip_x + 0.5, deck.lip_z - 2.5
    _, out = model.evaluate(y, st, (0, 0, 0), off)
    # over the sea: the height is to the mean sea surface, > 1.1 span: factors exactly 1
    assert out.h_wing > 1.1 * model.span
    assert model.aero.ground_effect(out.h_wing / model.span) == (1.0, 1.0)


def test_thrust_table_and_offset_moment():
    cfg = ENGINE_SPEC.validate({}, "engine")
    e = Engine(cfg)
    assert e.thrust(0.0, 1.0) == pytest.approx(208000.0)  # DCS full AB at M0 (datasheet 1.1)
    assert e.thrust(0.2 * 340.29, 1.0) == pytest.approx(211000.0)
    assert e.thrust(0.0, cfg.throttle_mil) == pytest.approx(126000.0)  # military
    Fx, Fz, My = e.force_moment(200e3)
    assert (Fx, Fz) == (200e3, 0.0)
    assert My == pytest.approx(0.257 * 200e3)  # nose-up moment of the thrust line below the c.m.
