"""Fonts for the I/O tests: the real fonts of the round-trip tests (Debian fonts-dejavu-core,
fonts-texgyre). The UFO that uses every part of the format (``rich_ufo``) is in tests/conftest.py, shared
with the app tests."""

from pathlib import Path

import pytest

DEJAVU = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
TEXGYRE_DIRS = [
    Path("/usr/share/texmf/fonts/opentype/public/tex-gyre"),
    Path("/usr/share/fonts/opentype/texgyre"),
]


@pytest.fixture(scope="session")
def dejavu() -> Path:
    if not DEJAVU.exists():
        pytest.skip(f"{DEJAVU} missing (Debian package fonts-dejavu-core)")
    return DEJAVU


@pytest.fixture(scope="session")
def texgyre_cff() -> Path:
    for folder in TEXGYRE_DIRS:
        if (folder / "texgyreheros-regular.otf").exists():
            return folder / "texgyreheros-regular.otf"
    pytest.skip("texgyreheros-regular.otf missing (Debian package fonts-texgyre)")


@pytest.fixture(scope="session")
def dejavu_import(dejavu):
    """DejaVu Sans imported once for the session, with the import's warnings; tests that change the font
    work on a copy."""
    from core.io.binary import import_font

    warnings: list[str] = []
    return import_font(dejavu, warnings), warnings


@pytest.fixture(scope="session")
def dejavu_font(dejavu_import):
    return dejavu_import[0]


@pytest.fixture(scope="session")
def heros_font(texgyre_cff):
    from core.io.binary import import_font

    return import_font(texgyre_cff, [])
