"""Every corner detector drives the trace pipeline: `CaptureOptions(corner_method=...)` (`--corners`)."""

import dataclasses

import cv2
import numpy as np
import pytest

from core.capture.corners import BOOK_DETECTORS
from core.capture.options import CaptureOptions
from core.capture.trace import trace_pieces

L_SHAPE = [(40, 30), (80, 30), (80, 130), (150, 130), (150, 170), (40, 170)]


@pytest.fixture(scope="module")
def l_image():
    img = np.full((200, 200), 255, np.uint8)
    cv2.fillPoly(img, [np.array(L_SHAPE, np.int32)], 0)
    return img


@pytest.mark.parametrize("method", sorted(BOOK_DETECTORS))
def test_each_detector_traces_the_corners_of_an_l(method, l_image):
    contours, _ = trace_pieces(l_image, dataclasses.replace(CaptureOptions(), corner_method=method))
    assert len(contours) == 1
    nodes = np.array([piece.start for piece in contours[0]])
    # fillPoly inks pixels 40..80 (x) and 30..170 (y): in the pixel frame the ink spans x 40..81, y 30..171
    truth = np.array(L_SHAPE, float) + np.array([[0, 0], [1, 0], [1, 0], [1, 0], [1, 1], [0, 1]])
    gaps = np.hypot(*(nodes[:, None, :] - truth[None, :, :]).transpose(2, 0, 1))
    assert len(nodes) == len(truth)
    assert np.all(gaps.min(axis=0) <= 0.75), gaps.min(axis=0)
