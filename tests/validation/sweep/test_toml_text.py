"""toml_text.dumps is the inverse of tomllib.loads: every built-in case document (with its
extends chain merged) and arbitrary generated documents read back equal."""

import math
import tomllib

from hypothesis import example, given, settings
from hypothesis import strategies as st

from tpjb.reference import cases
from tpjb.validation.pipeline.toml_text import dumps


def test_every_builtin_case_reads_back_equal():
    for name, _ in cases.available():
        doc, _ = cases.read(name)
        assert tomllib.loads(dumps(doc)) == doc, name


def test_strings_with_quotes_escapes_and_odd_keys():
    doc = {"a b": 'say "hi" \\ \n\t\u0001 é', "x": {"1.5": [1, 2.5, -0.0, True],
                                                      "cited": {"value": "4 in", "source": "s"}},
           "t": [{"k": 1}, {"k": 2, "sub": {"z": "q"}}], "empty": {}, "list": []}
    assert tomllib.loads(dumps(doc)) == doc


def test_non_finite_floats():
    back = tomllib.loads(dumps({"a": math.inf, "b": -math.inf, "c": math.nan}))
    assert back["a"] == math.inf and back["b"] == -math.inf and math.isnan(back["c"])


_keys = st.text(alphabet=st.characters(blacklist_categories=("Cs",)), min_size=1, max_size=8)
_scalars = st.one_of(st.booleans(), st.integers(-2**63, 2**63 - 1),
                     st.floats(allow_nan=False), st.text(alphabet=st.characters(blacklist_categories=("Cs",)), max_size=12))
_values = st.recursive(_scalars, lambda inner: st.one_of(st.lists(inner, max_size=3),
                                                         st.dictionaries(_keys, inner, max_size=3)),
                       max_leaves=12)
_docs = st.recursive(st.dictionaries(_keys, _values, max_size=4),
                     lambda inner: st.dictionaries(_keys, st.one_of(inner, st.lists(inner, min_size=1, max_size=2)),
                                                   max_size=3), max_leaves=8)


# Found on CI: a key ending in a newline passed the bare-key test ("$" matches before a final
# newline) and was written unquoted.
@settings(max_examples=60, deadline=None)
@given(_docs)
@example({"0\n": [{}]})
@example({"0\n": {}})
@example({"0\n": []})
def test_generated_documents_read_back_equal(doc):
    assert tomllib.loads(dumps(doc)) == doc
