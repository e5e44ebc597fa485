"""Layout of the material parameter rows and of the per-particle material state.

Each material is one row of a float64 table (``P_*`` columns); each particle has one state
row (``S_*`` columns) that its material model reads and updates. Tensors are stored
row-major (9 entries). Both layouts are declared once below, as (name, width, meaning); the
column offsets are generated from the declarations, so adding a field cannot overlap another.
Kernels freeze these offsets when they compile: the numba cache is keyed on the package's
sources (see __init__.py), so an edit here recompiles them.
"""

# model codes
ELASTIC, STEEL, CONCRETE = 0, 1, 2
MODEL_CODES = {"elastic": ELASTIC, "steel": STEEL, "concrete": CONCRETE}

CURVE_POINTS = 12  # largest number of points of a steel's flow-stress curve

# parameter columns: the common ones, then each model's own (the models share those columns)
PARAMETERS_COMMON = (
    ("P_E", 1, "Young's modulus, Pa"), ("P_NU", 1, "Poisson ratio"), ("P_RHO", 1, "density, kg/m^3"),
    ("P_LAM", 1, "Lame lambda, Pa"), ("P_G", 1, "shear modulus, Pa"), ("P_K", 1, "bulk modulus, Pa"),
)
PARAMETERS_STEEL = (
    ("P_FY", 1, "yield strength, Pa"), ("P_H", 1, "hardening modulus, Pa"),
    ("P_EPS_F", 1, "fracture strain"), ("P_SRATE", 1, "1: strain-rate effect on the yield strength"),
    ("P_NCURVE", 1, "points of the flow-stress curve (1: f_y, then the slope P_H)"),
    ("P_CURVE_EP", CURVE_POINTS, "equivalent plastic strain of each curve point"),
    ("P_CURVE_S", CURVE_POINTS, "flow stress of each curve point, Pa"),
)
PARAMETERS_CONCRETE = (
    ("P_FC", 1, "compressive strength f'c, Pa"), ("P_FT", 1, "tensile strength f_t, Pa"),
    ("P_ALPHA", 1, "Drucker-Prager alpha"), ("P_KDP", 1, "Drucker-Prager k, Pa"),
    ("P_CAPLAW", 1, "cap hardening law: 0 printed, 1 compaction"),
    ("P_HCAP", 1, "printed: h' = 2.5 f'c; compaction: -I1 at its onset, f'c; Pa"),
    ("P_CAPSCALE", 1, "printed: strain scale c; compaction: 3 H_p, Pa"),
    ("P_GF", 1, "fracture energy, N/m"), ("P_CRATE", 1, "1: compressive DIF"),
    ("P_TRATE", 1, "1: tensile DIF"), ("P_HBAND", 1, "crack band width, m"),
    ("P_SHEAR", 1, "shear retention factor of a crack"),
    ("P_FRICTION", 1, "Coulomb friction coefficient of a closed crack"),
    ("P_ROTATING", 1, "1: rotating crack frame (principal directions), 0: fixed at cracking"),
)

# state columns
STATE = (
    ("S_SEFF", 9, "effective (undamaged) stress, Pa"),
    ("S_EPSP", 9, "plastic strain tensor"),
    ("S_EQPS", 1, "equivalent plastic strain (steel)"),
    ("S_EVP", 1, "volumetric plastic strain trace(eps_p), negative in compaction"),
    ("S_DAMAGE", 3, "damage along the three crack normals"),
    ("S_KAPPA", 3, "largest equivalent strain reached along each crack normal"),
    ("S_FRAME", 9, "crack frame, rows are the crack normals"),
    ("S_CRACKED", 1, "1 once a crack frame is fixed"),
    ("S_RATE", 1, "effective strain rate: largest |principal rate of deformation|, 1/s"),
    ("S_DIF_C", 1, "compressive DIF applied (steel: SDIF)"),
    ("S_DIF_T", 1, "tensile DIF applied"),
    ("S_FAILED", 1, "1 once the steel has fractured"),
    ("S_WP", 1, "plastic work per unit volume, J/m^3"),
    ("S_WD", 1, "damage dissipation per unit volume, J/m^3"),
    ("S_SLIP", 3, "frictional slip strain across the cracks, crack-frame pairs (0, 1), (0, 2), (1, 2)"),
    ("S_WF", 1, "crack-friction work per unit volume (part of S_WP), J/m^3"),
    ("S_UNCONVERGED", 1, "steps whose return of a cracked particle ended off its yield surfaces"),
)


def _offsets(fields, start=0):
    """{name: first column} of consecutive fields, and the column after the last."""
    out = {}
    for name, width, _ in fields:
        out[name] = start
        start += width
    return out, start


_common, _after_common = _offsets(PARAMETERS_COMMON)
_steel, _after_steel = _offsets(PARAMETERS_STEEL, _after_common)
_concrete, _after_concrete = _offsets(PARAMETERS_CONCRETE, _after_common)
_state, NSTATE = _offsets(STATE)
NPARAM = max(_after_steel, _after_concrete)
globals().update(_common, **_steel, **_concrete, **_state)
