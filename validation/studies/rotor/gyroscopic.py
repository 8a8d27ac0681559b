"""Study `rotor-gyroscopic`: overhung disk on a (nearly) massless cantilever, forward and backward
whirl frequencies vs spin speed against the closed form of `tpjb.reference.analytic_rotor`.

Model: a steel shaft L = 0.4 m, D = 0.05 m (4 Timoshenko elements, density 1e-3 kg/m^3 so the
shaft mass is ~1e-6 of the disk's: "massless"), clamped at station 0 (its four DOFs removed), with
a disk m = 20 kg, I_d = 0.2 kg m^2, I_p = 0.35 kg m^2 (I_p > I_d: a strongly gyroscopic, wheel-like
disk) at the free end. The damped (here undamped) eigenvalues of the first-order form of
M q'' + Omega G q' + K q = 0 (`tpjb.linear.rotordynamics.state_matrix`) give the whirl frequencies;
`whirl_ratio` classifies them forward/backward. Reference: the quartic of the disk on the tip
stiffness of a Timoshenko cantilever (exact for the massless shaft, since a Timoshenko element
reproduces the static solution exactly).

Metrics and tolerances
* max relative frequency error over both forward and both backward branches and all speeds:
  <= 1e-5 (the only model difference is the residual shaft mass, ~1e-6 relative);
* whirl misclassifications (FE forward/backward label vs the analytic branch): 0.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import eig

from tpjb.linear.rotordynamics import state_matrix, whirl_ratio
from tpjb.nonlinear.rotor import Disk, Material, Rotor, ShaftElement, assemble, section_properties
from tpjb.reference import analytic_rotor as ar
from tpjb.validation.registry import StudyResult, check, study

L, D, N_EL = 0.4, 0.05, 4
MASS, I_D, I_P = 20.0, 0.2, 0.35


def overhung_rotor() -> Rotor:
    mat = Material(density=1e-3)
    return Rotor("overhung", tuple(ShaftElement(L / N_EL, D, material=mat) for _ in range(N_EL)),
                 disks=(Disk(N_EL, MASS, I_D, I_P, name="disk"),))


def fe_whirl(rotor: Rotor, speed: float):
    """(frequencies (4,) [rad/s], whirl ratios (4,)) of the 4 lowest modes of the clamped rotor."""
    m = assemble(rotor)
    M, K, G = m.M[4:, 4:], m.K[4:, 4:], m.G[4:, 4:]
    lam, vec = eig(state_matrix(M, speed * G, K))
    pos = np.nonzero(lam.imag > 0)[0]
    pos = pos[np.argsort(lam[pos].imag)][:4]
    n = M.shape[0]
    w = [whirl_ratio(np.concatenate([np.zeros(4), vec[:n, j]]), m.n_dof) for j in pos]
    return lam[pos].imag, np.array(w)


@study("rotor-gyroscopic", "Overhung disk forward/backward whirl vs analytic over a speed range")
def rotor_gyroscopic(quick: bool = False) -> StudyResult:
    rotor = overhung_rotor()
    sp = section_properties(rotor.elements[0])
    mat = rotor.elements[0].material
    kt = ar.cantilever_tip_stiffness(L, D, mat.youngs_modulus,
                                     shear_stiffness=sp["kappa"] * mat.shear_modulus * sp["area"])
    speeds = np.linspace(0.0, 4000.0, 5 if quick else 21)
    table, worst, wrong = [], 0.0, 0
    for s in speeds:
        fwd, bwd = ar.overhung_whirl(kt, MASS, I_D, I_P, s)
        fe, wr = fe_whirl(rotor, s)
        for branch, refs in (("forward", fwd), ("backward", bwd)):
            for k, ref in enumerate(refs):
                j = int(np.argmin(np.abs(fe - ref)))
                err = fe[j] / ref - 1.0
                worst = max(worst, abs(err))
                if s > 0 and (wr[j] > 0) != (branch == "forward"):
                    wrong += 1
                table.append({"speed_rad_s": s, "branch": branch, "mode": k + 1, "analytic_rad_s": ref,
                              "fe_rad_s": fe[j], "rel_error": err, "whirl_ratio": wr[j]})
    metrics = {"max_rel_error": worst, "whirl_misclassified": float(wrong)}
    tol = {"max_rel_error": 1e-5, "whirl_misclassified": 0.0}
    targets = {}
    ok, msg = check(metrics, tol, targets)
    return StudyResult(name="rotor-gyroscopic", passed=ok, metrics=metrics, tolerances=tol, targets=targets,
                       table=table, message=msg)
