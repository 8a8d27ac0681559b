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
    compressor_pivot=("sphere", 1.0 * INCH, None), damping_1987="bearing model")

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
