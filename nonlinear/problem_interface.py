"""The problem interface of the step loop (`tpjb.nonlinear.integrate`): the hook stubs and their
dispatch, at compile time, on the problem's namedtuple class.

A problem kind is a namedtuple class registered with its compiled hooks
(`register_problem(cls, ProblemHooks(...))`); the loop (and the fast path's stage function,
`tpjb.nonlinear.tableau_step`) call the stubs below, which numba resolves, per problem type, to
direct calls of that kind's kernels (numba overloads). The contract of every hook is in
`tpjb.nonlinear.integrate`'s module docstring.
"""

from __future__ import annotations

from collections import namedtuple

from numba.extending import overload

from tpjb.nonlinear.errors import InputError

ProblemHooks = namedtuple("ProblemHooks",
                          "begin rhs contact step_stats record tangent_forcing begin_fast "
                          "jacobian_fast", defaults=(None, None, None))
ProblemHooks.__doc__ = ("The compiled hooks of a problem kind (module docstring), each "
                        "taking the problem first: begin(problem, t, y, jac, f0, dfdt, counters), "
                        "rhs(problem, t, y, dy), contact(problem, counters), "
                        "step_stats(problem, t, h, y) -> int (0: go on), record(problem, i, t, y), "
                        "and optionally tangent_forcing(problem, t, y, G) (None: G = 0) and "
                        "begin_fast (begin's signature: the fast path's Jacobian, any accurate "
                        "approximation; None: begin) and jacobian_fast (begin's signature: J "
                        "only, where f0 already holds f(t, y); None: begin_fast).")
_PROBLEMS: dict = {}


def register_problem(cls, hooks: ProblemHooks) -> None:
    """Make `rosenbrock` integrate problems of the namedtuple class cls with these hooks."""
    if not (isinstance(cls, type) and issubclass(cls, tuple) and hasattr(cls, "_fields")):
        raise InputError("cls", cls, "a namedtuple class (the problem kind)")
    if not isinstance(hooks, ProblemHooks):
        raise InputError("hooks", hooks, "an integrate.ProblemHooks of compiled functions")
    _PROBLEMS[cls] = hooks


def _hook(problem, name):
    """The registered hook `name` for the numba type of `problem`, or None."""
    hooks = _PROBLEMS.get(getattr(problem, "instance_class", None))
    return None if hooks is None else getattr(hooks, name)


def problem_begin(problem, t, y, jac, f0, dfdt, counters):
    """Hook stub (compiled code only): J, F0, T at a step start (module docstring)."""
    raise NotImplementedError("problem hooks are called from compiled code")


def problem_rhs(problem, t, y, dy):
    """Hook stub (compiled code only): dy = f(t, y), returns the film status."""
    raise NotImplementedError("problem hooks are called from compiled code")


def problem_contact(problem, counters):
    """Hook stub (compiled code only): locate a contact met in a stage."""
    raise NotImplementedError("problem hooks are called from compiled code")


def problem_step_stats(problem, t, h, y):
    """Hook stub (compiled code only): statistics after an accepted step; returns 0 to go on,
    nonzero to stop the run after this step (RUN_DAMAGE)."""
    raise NotImplementedError("problem hooks are called from compiled code")


def problem_record(problem, i, t, y):
    """Hook stub (compiled code only): record i at an output time; False when full."""
    raise NotImplementedError("problem hooks are called from compiled code")


def problem_tangent_forcing(problem, t, y, G):
    """Hook stub (compiled code only): write the tangent forcing G (n_y, n_t) at (t, y); returns
    True, or False (G untouched, taken as zero) for a kind without the optional hook."""
    raise NotImplementedError("problem hooks are called from compiled code")


def problem_begin_fast(problem, t, y, jac, f0, dfdt, counters):
    """Hook stub (compiled code only): `problem_begin` for the fast path (a W-method needs an
    accurate approximation of J only); the kind's optional begin_fast, else its begin."""
    raise NotImplementedError("problem hooks are called from compiled code")


def problem_jacobian_fast(problem, t, y, jac, f0, dfdt, counters):
    """Hook stub (compiled code only): the fast path's J at (t, y) where f0 already holds
    f(t, y) (an accepted step's end evaluation) and T is not used (a W-method): the kind's
    optional jacobian_fast (J alone), else its begin_fast (which also recomputes f0, the same
    values, and T)."""
    raise NotImplementedError("problem hooks are called from compiled code")


def _first_begin_hook(problem, names):
    """The implementation of a begin-like stub (signature of `problem_begin`): the first of the
    hooks `names` that the kind of `problem` registered (None: no implementation)."""
    for name in names:
        fn = _hook(problem, name)
        if fn is not None:
            return lambda problem, t, y, jac, f0, dfdt, counters: fn(problem, t, y, jac, f0,
                                                                     dfdt, counters)
    return None


@overload(problem_jacobian_fast)
def _ol_jacobian_fast(problem, t, y, jac, f0, dfdt, counters):
    return _first_begin_hook(problem, ("jacobian_fast", "begin_fast", "begin"))


@overload(problem_begin_fast)
def _ol_begin_fast(problem, t, y, jac, f0, dfdt, counters):
    return _first_begin_hook(problem, ("begin_fast", "begin"))


@overload(problem_begin)
def _ol_begin(problem, t, y, jac, f0, dfdt, counters):
    return _first_begin_hook(problem, ("begin",))


@overload(problem_rhs)
def _ol_rhs(problem, t, y, dy):
    fn = _hook(problem, "rhs")
    if fn is not None:
        return lambda problem, t, y, dy: fn(problem, t, y, dy)


@overload(problem_contact)
def _ol_contact(problem, counters):
    fn = _hook(problem, "contact")
    if fn is not None:
        return lambda problem, counters: fn(problem, counters)


@overload(problem_step_stats)
def _ol_step_stats(problem, t, h, y):
    fn = _hook(problem, "step_stats")
    if fn is not None:
        return lambda problem, t, h, y: fn(problem, t, h, y)


@overload(problem_record)
def _ol_record(problem, i, t, y):
    fn = _hook(problem, "record")
    if fn is not None:
        return lambda problem, i, t, y: fn(problem, i, t, y)


@overload(problem_tangent_forcing)
def _ol_tangent_forcing(problem, t, y, G):
    if getattr(problem, "instance_class", None) not in _PROBLEMS:
        return None
    fn = _hook(problem, "tangent_forcing")
    if fn is None:
        return lambda problem, t, y, G: False

    def impl(problem, t, y, G):
        fn(problem, t, y, G)
        return True
    return impl
