"""Tool geometry: parametric cultivator sweeps and CAD import (issue 4)."""
