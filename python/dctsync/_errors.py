"""The exception dctsync raises for bad input."""


class InputError(ValueError):
    """Bad input (a config field, a --set, an option): the message names the field, value, unit and rule.

    ``field``, ``value``, ``unit`` and ``rule`` hold those parts (None where the error names none),
    e.g. ``"plant.fork.mass_kg"``, ``"-0.4"``, ``"kg"``, ``"must be > 0"``.
    """

    def __init__(self, message, field=None, value=None, unit=None, rule=None):
        super().__init__(message)
        self.field = field
        self.value = value
        self.unit = unit
        self.rule = rule
