"""Stage 2's despeckle (potrace's turdsize): ink specks and paper holes under the area go, the background
and everything larger stay."""

import numpy as np

from core.capture.binarize import despeckle


def test_small_specks_and_holes_go_and_the_rest_stays():
    ink = np.zeros((20, 20), bool)
    ink[2, 2:4] = True  # a 2-px speck
    ink[5:15, 5:15] = True  # a square with a 2-px hole and a 9-px hole
    ink[8, 8:10] = False
    ink[11:14, 11:14] = False
    ink[0:4, 15:20] = True
    ink[0, 18:19] = False  # 1 px of paper at the border: background, however small
    field = np.where(ink, 0.5, -0.5).astype(np.float32)
    f, out = despeckle(field, ink, 4)
    assert not out[2, 2:4].any()
    assert out[8, 8:10].all()
    assert not out[11:14, 11:14].any()
    assert not out[0, 18] and out[0:4, 15:18].all()
    np.testing.assert_array_equal(f > 0, out)
    assert despeckle(field, ink, 1)[1] is ink  # off: nothing is touched
