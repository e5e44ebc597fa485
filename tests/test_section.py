"""Fibre section analysis against hand formulas of reinforced-concrete theory."""

import numpy as np

from sphrc.section import BarLayer, Section

B, H, D = 0.15, 0.25, 0.21  # width, depth, effective depth (m)
FC, FT, EC, ES, FY = 42e6, 2.14e6, 30.5e9, 2e11, 418e6
AS = 2 * 387.1e-6  # 2-D22
AS_LIGHT = 2 * 126.7e-6  # 2-D13


def singly_reinforced(eps_cu=0.0035, fibres=2000, area=AS):
    return Section(B, H, FC, FT, EC, [BarLayer(area, D, FY, ES)], eps_cu=eps_cu, fibres=fibres)


def test_cracking_moment_transformed_section():
    # reference: uncracked transformed section, n = Es/Ec: M_cr = f_t I_tr / (h - y_c).
    # Tolerance 1 % (fibre and curvature discretisation).
    n = ES / EC
    A = B * H + (n - 1) * AS
    yc = (B * H * H / 2 + (n - 1) * AS * D) / A
    I = B * H ** 3 / 12 + B * H * (H / 2 - yc) ** 2 + (n - 1) * AS * (D - yc) ** 2
    M_cr = FT * I / (H - yc)
    res = singly_reinforced().capacities()
    assert abs(res["M_cr"] / M_cr - 1) < 0.01


def test_yield_moment_cracked_elastic_section():
    # reference: cracked elastic section (concrete linear in compression, no tension):
    # k = sqrt(2 rho n + (rho n)^2) - rho n, M_y = A_s f_y d (1 - k/3). Tolerance 1 %.
    # (A 2-D13 section: with 2-D22 the concrete would pass f'c before the steel yields.)
    n, rho = ES / EC, AS_LIGHT / (B * D)
    k = np.sqrt(2 * rho * n + (rho * n) ** 2) - rho * n
    M_y = AS_LIGHT * FY * D * (1 - k / 3)
    res = singly_reinforced(area=AS_LIGHT).capacities()
    assert abs(res["M_y"] / M_y - 1) < 0.01
    # the concrete is still elastic at first yield (a precondition of the formula)
    assert FY / ES * k / (1 - k) * EC < FC


def test_plastic_moment_rectangular_block():
    # reference: rigid-plastic section: tension steel at f_y, concrete block at f'c of depth
    # a = A_s f_y / (f'c b): M_p = A_s f_y (d - a/2). With a large crushing strain the fibre
    # section approaches it; tolerance 1 %.
    a = AS * FY / (FC * B)
    M_p = AS * FY * (D - a / 2)
    res = singly_reinforced(eps_cu=0.2).capacities(span=1.4)
    assert abs(res["M_u"] / M_p - 1) < 0.01
    assert abs(res["P_collapse"] / (4 * M_p / 1.4) - 1) < 0.01
