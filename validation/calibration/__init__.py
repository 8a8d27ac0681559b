"""tpjb.validation.calibration -- tools that choose the inputs the sources do not give, from the
evidence they do give, and write the case files that carry them.

| module           | job |
|------------------|-----|
| `compressor_fit` | the overhung compressor rotor of Armentrout 2022 (Table 2): layout, fit to the published weight, statics and 1987 critical shifts, and the generator of `reference/cases/compressor_*.toml` (`python -m tpjb.validation.calibration.compressor_fit`) |

A calibration tool is checked by a study (`studies/compressor/reconstruction.py`) and its
generated files by a test that regenerates them.
"""
