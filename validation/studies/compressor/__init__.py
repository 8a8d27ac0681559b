"""tpjb.validation.studies.compressor --
the reconstructed compressor against the published numbers, and the film-suction what-if.

| module           | study                       | job |
|------------------|-----------------------------|-----|
| `linear_1987`    | `compressor-linear-1987`    | the 1987 linear comparison: bearing dynamic loads vs speed of the original and reduced shafts, 4.5 oz in |
| `redesign_sweep` | `redesign-sweep`             | the paper's parametric study as a sweep: rank of the alternate bearings, local pool vs Dask cluster |
| `reconstruction` | `compressor-reconstruction` | the reconstructed rotor against the published weight, statics and critical-speed shifts |
| `suction`        | `compressor-suction`        | what film suction (p_cav < 0) does to the original compressor |
"""
