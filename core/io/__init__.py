"""Font files in and out of the model: UFO sources (ufo), OTF/TTF import (binary)."""
