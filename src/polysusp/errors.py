"""User-facing errors: one clear line, non-zero exit, never a traceback."""


class UserError(Exception):
    """A mistake in the user's input (config, command-line option, input file).

    The message must name the offending thing and say what to do, in one sentence.
    The CLI prints ``polysusp: error: <message>`` and exits with status 2.
    """


class SimulationError(Exception):
    """Numerical trouble during a run (NaN, runaway overlap, solver failure).

    The message names the step, the strain and the particles involved. Exit status 3.
    """
