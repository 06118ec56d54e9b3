"""The user's face: the ``rr4rr`` command line, parameter files and the meshcat viewer."""
