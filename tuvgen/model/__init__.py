"""The model: parameters and cases (data), the generated code of order n, equilibria, cable state layout."""
from tuvgen.model.loader import GENERATOR_VERSION, Model, cache_dir, generated_dir, load_model, model_hash
from tuvgen.model.params import CASES, NAMES, Params, case, load_params_file, resolve

__all__ = ["GENERATOR_VERSION", "Model", "load_model", "model_hash", "generated_dir", "cache_dir",
           "Params", "case", "load_params_file", "resolve", "CASES", "NAMES"]
