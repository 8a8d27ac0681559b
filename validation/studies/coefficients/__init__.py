"""tpjb.validation.studies.coefficients --
linearised bearing coefficients against independent routes.

| module           | study                  | job |
|------------------|------------------------|-----|
| `consistency`    | `coeff-consistency`    | the reduced coefficients against two independent routes |
| `fixed_geometry` | `coeff-fixed-geometry` | a plain short journal (no pad DOFs: the tilt-locked limit) against closed-form short-bearing (Ocvirk) coefficients |
| `frequency`      | `coeff-frequency`      | Table-1 reduced K(omega), C(omega) against whirl ratio, and why Cxx < 0 |
| `tilting_pad`    | `coeff-tilting-pad`    | symmetry properties of a 4-pad load-between-pad bearing, centred pivots |
| `vs_2d`          | `coeff-vs-2d`          | Table-1 synchronous coefficients from the 1-D film vs the 2-D reference film |
"""
