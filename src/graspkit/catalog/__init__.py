"""Objects to grasp: typed specs and the catalog data file."""

from graspkit.catalog.loader import Catalog, load_catalog, override_object, parse_catalog
from graspkit.catalog.spec import SHAPES, ObjectSpec

__all__ = ["SHAPES", "Catalog", "ObjectSpec", "load_catalog", "override_object", "parse_catalog"]
