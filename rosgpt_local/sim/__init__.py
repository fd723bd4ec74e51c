"""The simulated robot: a pymunk differential-drive base in a house, and the ROSParser that
executes ROSGPT command lists on it. No torch here: the simulator runs without the model."""
