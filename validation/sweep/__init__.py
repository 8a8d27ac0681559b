"""tpjb.validation.sweep -- bearing redesign search: a design space in, a ranked table out.

| module            | job |
|-------------------|-----|
| `space`           | the design-space file: base machine, varied bearings, axes -> the grid of `Design`s |
| `variant`         | design + base machine -> one self-contained case file (written by `pipeline.toml_text`), read and checked by the case parser; its run request |
| `settings`        | what the two stages compute, as the space file gives it: `ScreenSettings`, `StartupSettings` |
| `linear_stage`    | stage 1, (design, case) -> `LinearRecord`: equilibria, min film, power loss, least log decrement, unbalance response |
| `nonlinear_stage` | stage 2, (design, case) -> `StartupRecord`: startup ramps, pivot loads, unloading, jumps, film |
| `cache`           | what of a design goes into its record key, and its record store (both `pipeline.store`'s) |
| `engine`          | where the stages run: the local worker pool (`pipeline.jobs`) or a Dask cluster; cache look-up, progress, interruption |
| `ranking`         | screen gates, linear score, the designs sent to the startups, Pareto layers, the final order |
| `table`           | one row per design with units: sweep.csv, sweep.json; bit-for-bit comparison of tables |
| `run`             | `run_sweep`: the steps above in order, `SweepCase`, `SweepResult` |

Built-in spaces live in `tpjb/reference/cases/spaces/` (`compressor_redesign`). The sweep uses the
models, the references and the pipeline; no study, plot or command (tests/test_layering.py).
"""
