"""ANFIS: first-order Takagi–Sugeno fuzzy models trained by Jang's hybrid learning (seed 003).

``seed003_model()`` is the paper's trained grip-force controller (sec. 2.4, eq. 2);
``fit_anfis`` builds one from data by subtractive clustering and hybrid learning.
"""

from graspkit.control.anfis.clustering import Clusters, subtractive_clustering
from graspkit.control.anfis.io import (
    FORMAT,
    ModelFileError,
    from_dict,
    load_model,
    save_model,
    to_dict,
)
from graspkit.control.anfis.membership import (
    gaussian,
    gaussian_array,
    gaussian_log_partials,
    gaussian_partials,
)
from graspkit.control.anfis.model import AnfisModel, AnfisRule, RuleArrays
from graspkit.control.anfis.preset import (
    SEED003_INPUTS,
    SEED003_OUTPUT,
    SEED003_RULES,
    seed003_model,
)
from graspkit.control.anfis.training import TrainingHistory, fit_anfis

__all__ = [
    "FORMAT",
    "SEED003_INPUTS",
    "SEED003_OUTPUT",
    "SEED003_RULES",
    "AnfisModel",
    "AnfisRule",
    "Clusters",
    "ModelFileError",
    "RuleArrays",
    "TrainingHistory",
    "fit_anfis",
    "from_dict",
    "gaussian",
    "gaussian_array",
    "gaussian_log_partials",
    "gaussian_partials",
    "load_model",
    "save_model",
    "seed003_model",
    "subtractive_clustering",
    "to_dict",
]
