"""tpjb.validation.studies.rotor -- the FE rotor and the state-space response against closed forms.

| module       | study              | job |
|--------------|--------------------|-----|
| `beam`       | `rotor-beam`       | FE beam frequencies against the analytic Euler-Bernoulli and Timoshenko values |
| `gyroscopic` | `rotor-gyroscopic` | overhung disk on a massless cantilever: forward and backward whirl vs spin speed against the closed form |
| `jeffcott`   | `rotor-jeffcott`   | Jeffcott rotor unbalance response through `tpjb.linear.statespace` against the closed form |
"""
