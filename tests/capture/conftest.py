import cv2
import numpy as np
import pytest


def disc_image(radius: float, size: int = 160, centre=(80.3, 79.6), antialias: bool = False) -> np.ndarray:
    """Black disc on white, rasterised by pixel-centre sampling (or 8x8 supersampled coverage)."""
    ss = 8 if antialias else 1
    ys, xs = np.mgrid[0 : size * ss, 0 : size * ss]
    inside = ((xs + 0.5) / ss - centre[0]) ** 2 + ((ys + 0.5) / ss - centre[1]) ** 2 <= radius**2
    cov = inside.reshape(size, ss, size, ss).mean(axis=(1, 3))
    return np.rint(255 * (1 - cov)).astype(np.uint8)


@pytest.fixture
def disc():
    return disc_image


@pytest.fixture
def write_png(tmp_path):
    def _write(name: str, image: np.ndarray):
        path = tmp_path / name
        cv2.imwrite(str(path), image)
        return path

    return _write
