"""tpjb.validation.studies.film --
the 1-D film against closed forms, its own refinement and the 2-D reference.

| module        | study              | job |
|---------------|--------------------|-----|
| `convergence` | `film-convergence` | the 1-D film's force error against its cell count |
| `film_2d`     | `film-2d`          | the 1-D parabolic-profile film against the 2-D Reynolds reference |
| `limits`      | `film-limits`      | the 1-D film in its two closed-form limits |
"""
