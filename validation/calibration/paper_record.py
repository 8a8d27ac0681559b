"""The readings of record: PRIOR (the case files' inputs before the calibration, chosen on general
grounds) and CALIBRATED (the result of `paper_fit`, rounded to the digits the case files carry).

The built-in case files carry CALIBRATED (the `paper-calibration` study checks that they do);
PRIOR stays available as the variant case files `*_prior.toml` (`[case] extends`), so every
comparison can be re-run on either reading.
"""

from __future__ import annotations

from tpjb.nonlinear.bearing import ModelOptions
from tpjb.reference.units import INCH, LB
from tpjb.validation.calibration.compressor_fit import FITTED, RECONSTRUCTED
from tpjb.validation.calibration.paper_readings import Reading

PRIOR = Reading(
    name="prior (general grounds)", layout=RECONSTRUCTED,
    compressor_pivot=("ball_socket", 0.5 * INCH, 0.51 * INCH), viscosity="measured",
    model=ModelOptions(), damping_1987="none",
    table1_pivot=("ball_socket", 0.5 * INCH, 0.51 * INCH), table1_journal_mass=1000.0 * LB)

# paper_fit stage 1 (positions rounded to 0.01 in, the masses re-closed on the statics and rounded
# to 0.01 lbm; sphere radius to 0.01 in); stage 2 and 3 choices below.
CALIBRATED = PRIOR.with_(
    name="calibrated",
    layout=FITTED,
    compressor_pivot=("sphere", 1.0 * INCH, None), damping_1987="bearing model",
    damping_1987_values={"coupling_end": 422.0, "impeller_end": 1500.1},
    table1_pivot=("rigid", 0.0, None))

# The fitted inputs in words (keys: paper_readings.FREE_INPUTS names), for the study's table.
CALIBRATED_TEXT = {
    "compressor pivot": "sphere on flat (Eq. 4), R1 1.0 in impeller end / 0.8 in coupling end (stage 1)",
    "oil viscosity reading": "measured at 150 F, 31.8 cSt (stage 2: the VG 32 grade reading moves the "
                             "peak to 6930 rpm, J 317)",
    "film equation": "parabolic (stage 2: literal gives J 5.37 vs 5.25, not preferred)",
    "cavitation": "bounded, p >= 0 (stage 2)",
    "pad inertia": "contact (stage 2)",
    "impeller overhang a_i": "17.5 in (stage 1; at the upper end of its range)",
    "coupling overhang a_c": "11.24 in, coupling 49.3 lbm (stage 1; masses from the statics)",
    "2.8 in part of the body": "12.52 in at position 0.33 (stage 1)",
    "1987 response damping": "bearing model: 1500.1 / 422.0 lbf s/in (impeller / coupling end)",
    "Table-1 pivot": "rigid (stage 3: every Hertz pivot up to R_eff 2000 in unloads the top pads)",
    "Table-1 journal mass": "1000 lbm (stage 3: C6 moves by under 0.5 points over 1-1000 lbm; prior kept)",
}
PRIOR_TEXT = {
    "compressor pivot": "ball in socket R1 0.5 / 0.4 in, R2/R1 1.02 (R_eff 25.5 / 20.4 in)",
    "oil viscosity reading": "measured at 150 F, 31.8 cSt",
    "film equation": "parabolic", "cavitation": "bounded, p >= 0", "pad inertia": "contact",
    "impeller overhang a_i": "15.0 in (C1/C2 fit bound)",
    "coupling overhang a_c": "12.0 in, coupling 27.97 lbm",
    "2.8 in part of the body": "13.03 in at position 0 (next to the coupling journal)",
    "1987 response damping": "none",
    "Table-1 pivot": "ball in socket R1 0.5 in, R2/R1 1.02", "Table-1 journal mass": "1000 lbm",
}
# Records of the fit (`paper_fit --stage 2 / 3` output, rounded), reported by the full study.
STAGE2_RECORD: list = []
STAGE3_RECORD: list = []

# ---- writing the case files -------------------------------------------------------------------------
CALIBRATED_WHY = ("paper_fit stage 1: fitted to the 1987 critical shifts and dynamic-load changes and "
                  "the first-mode peaks of the original and reduced machines, C2-C5")
PRIOR_WHY = "prior reading (general grounds, before the paper calibration)"


def calibrated_provenance():
    """Provenance of the built-in compressor cases: layout calibrated, 1987 damping from the
    calibrated bearing model at 6300 rpm (`paper_items.bearing_model_damping`, recorded in
    CALIBRATED.damping_1987_values)."""
    from tpjb.validation.calibration.compressor_fit import Provenance

    return Provenance(label="calibrated", why=CALIBRATED_WHY,
                      damping_1987=dict(CALIBRATED.damping_1987_values),
                      damping_why=("calibrated: the 1987 study gives bearing stiffnesses only; its "
                                   "6300 rpm response is read with each bearing's synchronous direct "
                                   "damping (C_xx + C_yy)/2 of the calibrated bearing model at 6300 rpm "
                                   "(paper_items.bearing_model_damping), no new free number (C3)"))


def prior_provenance():
    from tpjb.validation.calibration.compressor_fit import Provenance

    return Provenance(suffix="_prior", bearing_suffix="_prior", why=PRIOR_WHY)


def write(folder) -> list:
    """Write the built-in compressor machine cases (CALIBRATED) and their prior variants
    (`*_prior`, extending them back to PRIOR) into `folder`. The bearing cases are edited by hand
    (their pivot and its source); `paper-calibration` checks that every file matches the record."""
    from tpjb.validation.calibration.compressor_fit import write_cases

    cal = calibrated_provenance()
    paths = write_cases(folder, CALIBRATED.layout, cal)
    paths += write_cases(folder, PRIOR.layout, prior_provenance(), base=(CALIBRATED.layout, cal))
    return paths


if __name__ == "__main__":
    import sys

    if len(sys.argv) != 3 or sys.argv[1] != "--write":
        print("usage: python -m tpjb.validation.calibration.paper_record --write DIR", file=sys.stderr)
        raise SystemExit(2)
    for p in write(sys.argv[2]):
        print(f"wrote {p}")
