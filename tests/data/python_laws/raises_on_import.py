"""A module that cannot be imported: it needs what the scenario does not give."""

raise RuntimeError("no calibration file next to this law")
