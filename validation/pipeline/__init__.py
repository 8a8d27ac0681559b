"""tpjb.validation.pipeline -- from a case file to a transient run, the steps every command and
study shares.

| module         | job |
|----------------|-----|
| `bearing_runs` | bearing-only case -> `nonlinear.system.BearingSystem` -> static equilibrium (linear solve, then a damped settle for the pad weight) -> orbit |
| `machine_runs` | machine case -> `MachineSystem` (modal cut-off) -> static equilibrium (Newton on the transient's statics) -> speed ramp or constant-speed run |
| `branch_runs`  | case -> system -> linear synchronous start -> continuation of periodic orbits (branch file, resumable); the linear response beside it |
| `branch_lookup` | a computed branch for a run: the branch files of a folder matched to a case, unbalance and speed range by their recorded identity |
| `request`      | a run request: one case and its ordered changes (model options, inlet values, cavitation pressure, inlet), parsed and applied once, passed down whole; its TOML form for workers and commands that read a file |
| `toml_text`    | TOML text of a parsed document (the serialised form of a request, a sweep design's case file) |
| `what_if`      | the same machine with some bearing models changed (`with_bearings`), e.g. another film cavitation pressure |
| `machine_modes` | the least-stable mode by the transient's own equations: rightmost Jacobian eigenvalue at the Newton statics |
| `synchronous`  | a machine's synchronous response by the transient and by the linear model about the same equilibrium, per bearing |
| `jobs`         | where runs execute and what their outcome is called: the one worker pool (spawn, one thread each, ends with its parent), the run statuses and the mapping of every record's words to them |
| `store`        | results stored by content: the one code version and content key, checksummed JSON records, run files reused only when their checksum holds, checkpoints by key |

tpjb.nonlinear does not import tpjb.linear, so the "start from the static equilibrium" step,
which needs the linear solvers, lives here.

Every run function takes a run request or a case name or path (made a request at the boundary).

Public names (imported on first use): `RunRequest`, `as_request`; `bearing_case`, `table1_system` (a bearing-only case ->
`BearingSystem`), `static_equilibrium`, `orbit_from_equilibrium`; `machine_case`,
`machine_system`, `machine_equilibrium`, `startup_run`, `steady_run`.
"""

from tpjb.nonlinear._lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "request": ("RunRequest", "as_request"),
    "bearing_runs": ("bearing_case", "table1_system", "static_equilibrium",
                     "orbit_from_equilibrium"),
    "machine_runs": ("machine_case", "machine_system", "machine_equilibrium", "startup_run",
                     "steady_run"),
})
del lazy_exports
