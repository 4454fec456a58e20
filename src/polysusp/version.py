"""The package version (one place; the root package and every layer read it here)."""

__version__ = "0.1.0"
