"""How the Python arguments become what the command line would say: --config, --set, --scenario."""

import json
import os


def config_request(config=None, set=None, scenario=None, extra_sets=()):
    """Returns (scenario, config file, config JSON text, ["PATH=VALUE", ...]) for the native module.

    ``config`` is a dict (merged onto the baseline like a --config file) or a path; ``set`` maps
    config paths to values, applied in order after it, then ``extra_sets`` (the command's options).
    """
    config_file = config_text = None
    if isinstance(config, (str, os.PathLike)):
        config_file = os.fspath(config)
    elif isinstance(config, dict):
        config_text = json.dumps(config)
    elif config is not None:
        raise TypeError(f"config must be a dict or a path, not {type(config).__name__}")
    sets = [f"{path}={json.dumps(value)}" for path, value in (set or {}).items()]
    sets.extend(extra_sets)
    return (scenario, config_file, config_text, sets)
