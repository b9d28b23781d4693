"""One run of Algorithm 1: its configuration, the backends it runs on, the loop, resume, and its run folder."""
