"""The configuration: defaults, the resolved document, the built-in scenarios."""

import json

from . import _dctsync
from ._request import config_request


def dump(config=None, set=None, scenario=None):
    """Returns the full resolved configuration (defaults, scenario, ``config``, ``set``) as a dict,
    every field present, as ``dctsync config --dump`` prints it. Raises InputError on bad input."""
    return json.loads(dump_text(config, set, scenario))


def dump_text(config=None, set=None, scenario=None):
    """Returns the text ``dctsync config --dump`` prints for the same input."""
    return _dctsync.dump(config_request(config, set, scenario))


def defaults():
    """Returns the built-in thesis baseline configuration as a dict."""
    return dump()


def scenarios():
    """Returns the built-in scenarios as a dict name -> one-line summary, in the CLI's order."""
    return dict(_dctsync.scenarios())
