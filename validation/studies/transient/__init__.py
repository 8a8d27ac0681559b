"""tpjb.validation.studies.transient --
the transient model: pivot law and impacts, orbits, step and integrator checks, linear limits,
stiffening or softening with amplitude, branches of periodic orbits and their folds.

| module                 | study                  | job |
|------------------------|------------------------|-----|
| `backbone`             | `backbone`             | effective stiffness and damping vs whirl amplitude, film and pivot parts: does each bearing, per model reading, harden or soften? |
| `hertz`                | `hertz`                | invariants of the Hertz pivot law and of the pad equation of motion on it |
| `jump_map`             | `jump-map`             | branches of synchronous orbits (shooting + continuation): folds, stability, the hysteresis loop of slow ramps, the direction of bending |
| `jump_map_runs`        | (shared numerics)      | the branch jobs of `jump-map` (resumable files), their summaries, the ramps, their departures and the slow-passage extrapolation to the fold |
| `jump_map_readme`      | (README figure)        | the jump case's figure redrawn from a branch file and ramp files (nothing run) |
| `linear_vs_nonlinear`  | `linear-vs-nonlinear`  | small-amplitude transient orbits against the linear frequency response |
| `solve_ivp_crosscheck` | `solve-ivp-crosscheck` | the compiled integrator against scipy's implicit Radau IIA |
| `startup_vs_linear`    | `startup-vs-linear`    | is a startup ramp quasi-steady, and does it converge to the linear unbalance response as the ramp rate goes to zero? |
| `step_convergence`     | `step-convergence`     | the Table-1 orbit does not change when the integration step is halved |
| `table1_orbits`        | `table1-orbits`        | steady orbits of the Table-1 bearing under 1000, 2000, 3000 lbf rotating load |
"""
