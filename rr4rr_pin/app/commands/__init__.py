"""The commands of ``rr4rr``, one module each: parse the options, call the library, print.

Each module holds ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``, and imports the science it needs only when it runs (so
``rr4rr --help`` loads none of it). :data:`COMMANDS` lists them in the order
``rr4rr --help`` shows.
"""

COMMANDS = ("reproduce", "tune", "simulate", "energy", "map", "design", "view")
