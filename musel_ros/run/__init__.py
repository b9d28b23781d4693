"""One run of Algorithm 1: its configuration, the backends it runs on, the loop, resume, and its run folder; and,
after it, the model it learned: `from musel_ros.run import load_run` (musel_ros.run.trained_model)."""


def __getattr__(name: str):
    """`load_run` on first use, so that the light modules of this package (config, failures) load no torch."""
    if name == "load_run":
        from musel_ros.run.trained_model import load_run

        return load_run
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
