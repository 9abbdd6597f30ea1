"""The pipeline's medians and percentiles are numpy's, to the last bit and in the same precision (the traced
outlines depend on them), without importing numpy.ma."""

import subprocess
import sys

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from core.capture.quantiles import median, percentile

values = st.one_of(
    arrays(np.float32, st.integers(1, 300), elements=st.floats(0, 1, width=32)),
    arrays(np.float64, st.integers(1, 300), elements=st.floats(-1e6, 1e6)),
    arrays(np.uint8, st.integers(1, 300)),
)


@settings(max_examples=150, derandomize=True, deadline=None)
@given(values, st.floats(0, 100))
def test_median_and_percentile_equal_numpys(a, q):
    assert median(a) == float(np.median(a))
    mine, theirs = percentile(a, q), np.percentile(a, q)
    assert mine == theirs and mine.dtype == theirs.dtype
    assert median(list(a)) == float(np.median(list(a)))


def test_they_do_not_import_numpy_ma():
    code = (
        "import sys, numpy as np; from core.capture.quantiles import median, percentile; "
        "a = np.random.default_rng(1).random(101).astype(np.float32); median(a); percentile(a, 75); "
        "print('numpy.ma' in sys.modules)"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.stdout.strip() == "False"
