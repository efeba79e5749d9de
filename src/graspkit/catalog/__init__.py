"""Objects to grasp: typed specs and the catalog data file."""

from graspkit.catalog.loader import (
    Catalog,
    extend_catalog,
    load_catalog,
    override_object,
    parse_catalog,
)
from graspkit.catalog.spec import SHAPES, ObjectSpec

__all__ = [
    "SHAPES",
    "Catalog",
    "ObjectSpec",
    "extend_catalog",
    "load_catalog",
    "override_object",
    "parse_catalog",
]
